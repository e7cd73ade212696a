"""Top-down frames of the co-simulation, drawn with numpy and Pillow (no matplotlib).

The static map (the network's lanes at their widths, its junction shapes, thin lane centre lines)
is rasterised once per scenario and view, at the frame's pixels per metre; a frame is the crop of
that raster centred on the ego (a window of ``view_m`` metres across, north up), with the recorded
path of the ego, the ego and the other vehicles as boxes to scale with their headings (a darker
front quarter shows where each one points), vehicles handed over to SUMO in their own colour, a
10 m scale bar and a text overlay.

``ShailSumoEnv.render()`` (``render_mode="rgb_array"`` and the matplotlib ``"human"`` window) and
``shail-sumo render`` (:mod:`shail_sumo.evaluation.render`) draw with :class:`SceneDrawer`, so both
show the same picture. :func:`drawer_for` keeps the last few drawers, one per (scenario, view).
"""

from __future__ import annotations

import json
import math
from dataclasses import dataclass
from functools import lru_cache
from pathlib import Path
from typing import Sequence

import numpy as np
from PIL import Image, ImageDraw, ImageFont

from shail_sumo.errors import ConfigError, InputError

RGB = tuple[int, int, int]

BACKGROUND: RGB = (244, 243, 236)
ROAD: RGB = (196, 196, 192)
LANE_LINE: RGB = (224, 224, 220)
PATH: RGB = (44, 160, 44)  # the ego's recorded path
TRAIL: RGB = (120, 170, 215)  # where the ego has driven (``shail-sumo render``)
EGO: RGB = (31, 119, 180)
EGO_COLLIDED: RGB = (214, 39, 40)
OTHER: RGB = (95, 95, 95)  # replayed from the recording
REACTIVE: RGB = (255, 127, 14)  # handed over to SUMO car following
OUTLINE: RGB = (0, 0, 0)
TEXT: RGB = (20, 20, 20)
TEXT_BOX: RGB = (255, 255, 255)


def _darker(c: RGB) -> RGB:
    """The shade of a vehicle's front quarter."""
    return (int(c[0] * 0.55), int(c[1] * 0.55), int(c[2] * 0.55))


#: every colour a frame is drawn with (a GIF's fixed palette starts with these)
PALETTE: tuple[RGB, ...] = (BACKGROUND, ROAD, LANE_LINE, PATH, TRAIL, EGO, EGO_COLLIDED, OTHER, REACTIVE,
                            OUTLINE, TEXT, TEXT_BOX) + tuple(_darker(c) for c in (EGO, EGO_COLLIDED, OTHER, REACTIVE))
LEGEND = ("ego blue (red: in a collision), replayed cars grey, cars handed over to SUMO orange; the ego's recorded "
          "path green, where it has driven light blue")

#: the largest static raster (pixels) a drawer makes; a map beyond it needs fewer pixels per metre
MAX_RASTER_PX = 60_000_000
_DEFAULT_LANE_WIDTH = 3.2  # SUMO's default lane width (m), for lanes without a width attribute
_FRONT = 0.25  # share of a box's length drawn darker at its front


@dataclass(frozen=True)
class ViewConfig:
    """A frame: ``size`` = (width, height) pixels, ``view_m`` metres across its width."""

    size: tuple[int, int] = (600, 600)
    view_m: float = 80.0
    font_px: int = 14

    def __post_init__(self) -> None:
        try:
            size = tuple(self.size)
        except TypeError:
            size = ()
        if len(size) != 2 or not all(isinstance(v, (int, np.integer)) and 32 <= v <= 4096 for v in size):
            raise ConfigError(f"render size {self.size!r}: give (width, height) in whole pixels, each 32..4096, "
                              "e.g. (600, 600)")
        object.__setattr__(self, "size", (int(size[0]), int(size[1])))
        if isinstance(self.view_m, bool) or not isinstance(self.view_m, (int, float)) or \
                not (math.isfinite(self.view_m) and 5.0 <= self.view_m <= 5000.0):
            raise ConfigError(f"render view {self.view_m!r} m: give the metres across the frame, 5..5000, e.g. 80")
        object.__setattr__(self, "view_m", float(self.view_m))
        if not 6 <= self.font_px <= 64:
            raise ConfigError(f"font_px={self.font_px}: give a text size of 6..64 pixels, e.g. 14")

    @property
    def px_per_m(self) -> float:
        return self.size[0] / float(self.view_m)


@dataclass(frozen=True, eq=False)
class RoadMap:
    """The network's drawable geometry: lane centre lines (k, 2) with their widths, junction polygons,
    and whether each lane is internal (inside a junction)."""

    lanes: tuple[np.ndarray, ...]
    widths: tuple[float, ...]
    internal: tuple[bool, ...]
    junctions: tuple[np.ndarray, ...]

    def bounds(self) -> tuple[np.ndarray, np.ndarray]:
        """(lower-left, upper-right) corners of everything drawn, lanes' widths included (m)."""
        pts = [p for p in self.lanes] + [p for p in self.junctions]
        if not pts:
            raise InputError("the network has no lanes to draw; pass a converted scenario (convert-scenario)")
        allp = np.concatenate(pts)
        pad = max(self.widths, default=0.0)
        return allp.min(axis=0) - pad, allp.max(axis=0) + pad


def _points(shape: str) -> np.ndarray:
    return np.array([[float(v) for v in p.split(",")[:2]] for p in shape.split()], dtype=np.float64)


def read_road_map(scenario: Path) -> RoadMap:
    """The lanes and junction shapes of ``scenario``'s SUMO network (``manifest.json``'s file)."""
    from lxml import etree

    scenario = Path(scenario)
    manifest_file = scenario / "manifest.json"
    if not manifest_file.is_file():
        raise InputError(f"{scenario}: no manifest.json; pass a directory written by convert-scenario")
    manifest = json.loads(manifest_file.read_text())
    net = scenario / manifest["network"]["file"]
    root = etree.parse(str(net)).getroot()
    lanes, widths, internal = [], [], []
    for edge in root.iter("edge"):
        is_internal = edge.get("function") == "internal"
        for lane in edge.iter("lane"):
            shape = lane.get("shape")
            if not shape:
                continue
            lanes.append(_points(shape))
            widths.append(float(lane.get("width", _DEFAULT_LANE_WIDTH)))
            internal.append(is_internal)
    junctions = tuple(_points(j.get("shape")) for j in root.iter("junction")
                      if j.get("type") != "internal" and j.get("shape") and len(j.get("shape").split()) >= 3)
    return RoadMap(tuple(lanes), tuple(widths), tuple(internal), junctions)


def box_corners(xy: np.ndarray, heading: np.ndarray, length: np.ndarray, width: np.ndarray,
                rear: float = -0.5) -> np.ndarray:
    """(n, 4, 2) corners of boxes centred at ``xy`` (n, 2) with ``heading`` (rad), from the front
    bumper back to ``rear`` * length from the centre (-0.5: the whole box): front left, rear left,
    rear right, front right."""
    c, s = np.cos(heading)[:, None], np.sin(heading)[:, None]
    length, width = np.asarray(length, np.float64), np.asarray(width, np.float64)
    along = np.outer(length, [0.5, rear, rear, 0.5])
    across = np.outer(0.5 * width, [1.0, 1.0, -1.0, -1.0])
    return np.stack([xy[:, 0:1] + along * c - across * s, xy[:, 1:2] + along * s + across * c], axis=2)


class SceneDrawer:
    """Frames of one scenario's map at one :class:`ViewConfig` (the map rasterised on construction)."""

    def __init__(self, road: RoadMap | Path | str, view: ViewConfig = ViewConfig()) -> None:
        self.view = view
        self.road = road if isinstance(road, RoadMap) else read_road_map(Path(road))
        w, h = view.size
        ppm = view.px_per_m
        lo, hi = self.road.bounds()
        self._pad = pad = int(math.ceil(max(w, h) / 2)) + 2  # every ego within the map crops inside the raster
        rw = int(math.ceil((hi[0] - lo[0]) * ppm)) + 2 * pad
        rh = int(math.ceil((hi[1] - lo[1]) * ppm)) + 2 * pad
        if rw * rh > MAX_RASTER_PX:
            raise ConfigError(f"render view {view.view_m:g} m over {view.size[0]} px makes the {hi[0] - lo[0]:.0f} x "
                              f"{hi[1] - lo[1]:.0f} m map a {rw * rh / 1e6:.0f} Mpx raster (most "
                              f"{MAX_RASTER_PX / 1e6:.0f}); widen render_view_m or shrink render_size")
        self._x0, self._y1 = float(lo[0]), float(hi[1])
        self._ppm = ppm
        self.raster = self._rasterise(rw, rh)  # the static map, RGB
        self.font = ImageFont.load_default(size=view.font_px)
        self.line_height = int(round(view.font_px * 1.25))

    # ------------------------------------------------------------------------------------------
    def to_raster(self, xy: np.ndarray) -> np.ndarray:
        """World metres (n, 2) -> raster pixels (n, 2) as (column, row), floats."""
        out = np.empty_like(xy, dtype=np.float64)
        out[:, 0] = (xy[:, 0] - self._x0) * self._ppm + self._pad
        out[:, 1] = (self._y1 - xy[:, 1]) * self._ppm + self._pad
        return out

    def _rasterise(self, rw: int, rh: int) -> Image.Image:
        """The static map at 2x (where it fits), box-filtered down to the frame's pixels per metre."""
        ss = 2 if rw * rh * 4 <= MAX_RASTER_PX else 1
        img = Image.new("RGB", (rw * ss, rh * ss), BACKGROUND)
        d = ImageDraw.Draw(img)
        for poly in self.road.junctions:
            d.polygon((self.to_raster(poly) * ss).ravel().tolist(), fill=ROAD)
        for pts, width in zip(self.road.lanes, self.road.widths):
            px = self.to_raster(pts) * ss
            lw = max(1, int(round(width * self._ppm * ss)))
            if len(px) >= 2:
                d.line(px.ravel().tolist(), fill=ROAD, width=lw, joint="curve")
            r = lw / 2.0
            for u, v in (px[0], px[-1]):  # round ends: no wedges where lanes meet at an angle
                d.ellipse((u - r, v - r, u + r, v + r), fill=ROAD)
        mark = max(1, int(round(0.15 * self._ppm * ss)))
        for pts, inner in zip(self.road.lanes, self.road.internal):
            if not inner and len(pts) >= 2:
                d.line((self.to_raster(pts) * ss).ravel().tolist(), fill=LANE_LINE, width=mark)
        return img.resize((rw, rh), Image.Resampling.BOX) if ss > 1 else img

    def _crop(self, cu: float, cv: float) -> tuple[Image.Image, int, int]:
        """The raster's window of the frame's size centred at raster pixel (cu, cv), its origin."""
        w, h = self.view.size
        u0, v0 = int(round(cu - w / 2)), int(round(cv - h / 2))
        rw, rh = self.raster.size
        if 0 <= u0 and u0 + w <= rw and 0 <= v0 and v0 + h <= rh:
            return self.raster.crop((u0, v0, u0 + w, v0 + h)), u0, v0
        out = Image.new("RGB", (w, h), BACKGROUND)  # an ego off the map: what of the map is in view
        a0, a1, b0, b1 = max(u0, 0), min(u0 + w, rw), max(v0, 0), min(v0 + h, rh)
        if a0 < a1 and b0 < b1:
            out.paste(self.raster.crop((a0, b0, a1, b1)), (a0 - u0, b0 - v0))
        return out, u0, v0

    # ------------------------------------------------------------------------------------------
    def draw(self, ego: Sequence[float], others: np.ndarray, reactive: np.ndarray | None = None,
             lines: Sequence[str] = (), path: np.ndarray | None = None, trail: np.ndarray | None = None,
             collided: bool = False) -> np.ndarray:
        """One frame, uint8 (height, width, 3), centred on the ego.

        ``ego``: x, y, heading (rad), length, width; ``others``: (n, 6) x, y, heading, speed,
        length, width (a snapshot's ``table``); ``reactive``: (n,) handed over to SUMO; ``lines``:
        the text overlay (top left, wrapped to the frame); ``path`` (k, 2): the ego's recorded
        path; ``trail`` (j, 2): where it has driven; ``collided``: the ego drawn in red."""
        ex, ey, eh, el, ew = (float(v) for v in ego[:5])
        w, h = self.view.size
        centre = self.to_raster(np.array([[ex, ey]]))[0]
        img, u0, v0 = self._crop(centre[0], centre[1])
        d = ImageDraw.Draw(img)
        shift = np.array([u0, v0], np.float64)
        lw = max(2, int(round(0.4 * self._ppm)))
        if trail is not None and len(trail) >= 2:
            d.line((self.to_raster(np.asarray(trail, np.float64)) - shift).ravel().tolist(), fill=TRAIL,
                   width=lw + 2, joint="curve")
        if path is not None and len(path) >= 2:
            d.line((self.to_raster(np.asarray(path, np.float64)) - shift).ravel().tolist(), fill=PATH, width=lw)
        others = np.asarray(others, np.float64).reshape(-1, 6)
        if len(others):
            react = np.zeros(len(others), bool) if reactive is None else np.asarray(reactive, bool)
            reach = 0.5 * math.hypot(w, h) / self._ppm + 10.0
            near = (np.abs(others[:, 0] - ex) <= reach) & (np.abs(others[:, 1] - ey) <= reach)
            if near.any():
                rows = others[near]
                self._boxes(d, rows[:, 0:2], rows[:, 2], rows[:, 4], rows[:, 5],
                            [REACTIVE if r else OTHER for r in react[near]], shift, outline=False)
        self._boxes(d, np.array([[ex, ey]]), np.array([eh]), np.array([el]), np.array([ew]),
                    [EGO_COLLIDED if collided else EGO], shift, outline=True)
        self._scale_bar(d)
        if lines:
            self._text(d, lines)
        return np.asarray(img, dtype=np.uint8).copy()

    def _boxes(self, d: ImageDraw.ImageDraw, xy: np.ndarray, heading: np.ndarray, length: np.ndarray,
               width: np.ndarray, colours: Sequence[RGB], shift: np.ndarray, outline: bool) -> None:
        n = len(xy)
        body = (self.to_raster(box_corners(xy, heading, length, width).reshape(-1, 2)) - shift).reshape(n, 4, 2)
        nose = box_corners(xy, heading, length, width, rear=0.5 - _FRONT)
        fq = (self.to_raster(nose.reshape(-1, 2)) - shift).reshape(n, 4, 2)
        for i in range(n):
            col = colours[i]
            d.polygon(body[i].ravel().tolist(), fill=col)
            d.polygon(fq[i].ravel().tolist(), fill=_darker(col))
            if outline:
                d.polygon(body[i].ravel().tolist(), outline=OUTLINE)

    def _scale_bar(self, d: ImageDraw.ImageDraw) -> None:
        w, h = self.view.size
        n = max(1, int(round(10.0 * self._ppm)))
        x0, y0 = 10, h - 12
        d.line((x0, y0, x0 + n, y0), fill=TEXT, width=2)
        d.line((x0, y0 - 4, x0, y0 + 1), fill=TEXT, width=1)
        d.line((x0 + n, y0 - 4, x0 + n, y0 + 1), fill=TEXT, width=1)
        d.text((x0 + n + 5, y0 - self.view.font_px + 2), "10 m", fill=TEXT, font=self.font)

    def wrap(self, lines: Sequence[str], width_px: int | None = None) -> list[str]:
        """``lines`` broken at spaces so that each fits ``width_px`` (default: the frame's width
        less its margins) in the drawer's font."""
        limit = self.view.size[0] - 20 if width_px is None else width_px
        length = self.font.getlength
        out: list[str] = []
        for line in lines:
            line = str(line)
            if length(line) <= limit:
                out.append(line)
                continue
            cur = ""
            for word in line.split(" "):
                cand = word if not cur else f"{cur} {word}"
                if cur and length(cand) > limit:
                    out.append(cur)
                    cur = "  " + word
                else:
                    cur = cand
            out.append(cur)
        return out

    def _layout(self, lines: Sequence[str]) -> tuple[list[str], tuple[int, int, int, int]]:
        wrapped = self.wrap(lines)
        width = max(int(math.ceil(self.font.getlength(s))) for s in wrapped)
        return wrapped, (4, 4, 4 + width + 10, 4 + self.line_height * len(wrapped) + 6)

    def _text(self, d: ImageDraw.ImageDraw, lines: Sequence[str]) -> None:
        wrapped, box = self._layout(lines)
        d.rectangle(box, fill=TEXT_BOX)
        for i, s in enumerate(wrapped):
            d.text((9, 7 + i * self.line_height), s, fill=TEXT, font=self.font)

    def text_box(self, lines: Sequence[str]) -> tuple[int, int, int, int]:
        """(left, top, right, bottom) pixels the overlay of ``lines`` covers (the rest of the frame
        does not depend on them)."""
        return self._layout(lines)[1]


@lru_cache(maxsize=4)
def _cached(scenario: str, view: ViewConfig) -> SceneDrawer:
    return SceneDrawer(Path(scenario), view)


def drawer_for(scenario: Path | str, view: ViewConfig = ViewConfig()) -> SceneDrawer:
    """The :class:`SceneDrawer` of ``scenario`` at ``view``, rasterised on first use and kept."""
    return _cached(str(Path(scenario).resolve()), view)
