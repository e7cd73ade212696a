"""One episode drawn on the map: the same ego driven by several models side by side, with the other
vehicles, and for options models (HAIL, SHAIL) the option executed and the options masked at every
decision. A PNG strip of frames (rows: times, columns: models) and an animated GIF, both made of the
env's own frames (:class:`~shail_sumo.evaluation.drawing.SceneDrawer`: a view following each
model's ego, its recorded path and where it has driven), put side by side and written by Pillow.

``shail-sumo render --scenario DIR --recording N --ego ID [--models expert,idm] [--run RUN ...] --out f.gif``

Each model's episode runs in a fresh worker process (libsumo: one simulation per process), with the
evaluation's settings (reactive traffic on, deterministic policy, 100 s of low-level time).
:func:`watch_gui` (``shail-sumo render --gui``) runs one such episode in this process in sumo-gui.
"""

from __future__ import annotations

import json
from dataclasses import dataclass
from pathlib import Path
from typing import Sequence

import numpy as np
from PIL import Image, ImageDraw

from shail_sumo.errors import InputError
from shail_sumo.evaluation.drawing import (BACKGROUND, LEGEND, OUTLINE, PALETTE, ROAD, TEXT, TEXT_BOX, SceneDrawer,
                                           ViewConfig, drawer_for)


@dataclass(frozen=True)
class Frame:
    """One low-level step: the ego's and the others' poses; for options models the executed option and
    the options masked at the decision that started it."""

    t: float
    ego: tuple[float, float, float, float, float, float]  # x, y, heading, length, width, speed
    others: np.ndarray  # (n, 6): x, y, heading, speed, length, width
    reactive: np.ndarray  # (n,) handed over to SUMO
    collided: bool
    option: str | None = None
    masked: tuple[str, ...] = ()


def _record(scenario: str, recording: int, ego: int, model: str, run_dir: str | None, time_limit_s: float) -> dict:
    """In a worker: run the episode and return its frames (plain data, picklable)."""
    from shail_sumo.evaluation.evaluate import EvalConfig, episode_setup

    cfg = EvalConfig(scenario, "A", model, run_dir=run_dir, time_limit_s=time_limit_s, test_recordings=(recording,))
    env, run = episode_setup(cfg, model)
    snaps: list[tuple] = []

    def grab(info: dict) -> None:
        s = env.sim.last.snapshot
        snaps.append((s.t, (float(s.ego_xy[0]), float(s.ego_xy[1]), float(s.ego_heading), float(s.ego_length),
                            float(s.ego_width), float(s.ego_speed)), np.array(s.table, float), np.array(s.reactive, bool),
                      bool(info.get("ego_collision", False))))

    reset, step = env.reset, env.step

    def reset_and_grab(*a, **k):
        obs, info = reset(*a, **k)
        grab(info)
        return obs, info

    def step_and_grab(action):
        out = step(action)
        grab(out[4])
        return out

    env.reset, env.step = reset_and_grab, step_and_grab  # the options env calls these too
    _, decisions = run(ego)
    names = None
    if decisions:
        run_cfg = json.loads((Path(run_dir) / "config.json").read_text())
        from shail_sumo.features.options import OptionSet

        o = run_cfg["options_env"]["options"]
        names = OptionSet(speeds=tuple(o["speeds"]), durations=tuple(o["durations"])).names()
    return {"snaps": snaps, "decisions": decisions, "names": names}


def record_episode(scenario: Path, recording: int, ego: int, model: str, run_dir: Path | None = None,
                   time_limit_s: float = 100.0) -> list[Frame]:
    """The frames of one deterministic episode of ``model`` (expert, idm, sumo, or a run's learned
    model) for ``ego``, recorded in a worker process."""
    from shail_sumo.isolation import run_isolated

    out = run_isolated(_record, str(scenario), int(recording), int(ego), model,
                       None if run_dir is None else str(run_dir), float(time_limit_s))
    if not out.ok:
        raise InputError(f"episode of {model} (recording {recording:03d}, ego {ego}) failed: {out.error}")
    data = out.value
    frames = []
    decisions = sorted(data["decisions"], key=lambda d: d[2])
    names = data["names"]
    k = 0
    current: tuple[str | None, tuple[str, ...]] = (None, ())
    for t, ego_pose, table, reactive, collided in data["snaps"]:
        while names and k < len(decisions) and decisions[k][2] <= t - 0.05:
            _, _, _, option, executed, _, _, mask = decisions[k]
            current = (names[executed], tuple(names[i] for i, m in enumerate(mask) if m == "0"))
            k += 1
        frames.append(Frame(t, ego_pose, table, reactive, collided, *current))
    return frames


@dataclass(frozen=True, eq=False)
class _Episode:
    """One model's frames with their times and the ego's positions as arrays."""

    label: str
    frames: list[Frame]
    t: np.ndarray
    xy: np.ndarray

    @classmethod
    def of(cls, label: str, frames: list[Frame]) -> "_Episode":
        return cls(label, frames, np.array([f.t for f in frames]), np.array([f.ego[:2] for f in frames]))

    def at(self, t: float) -> int:
        """The index of the first frame at or after ``t`` (the last frame past the end)."""
        return min(int(np.searchsorted(self.t, t - 1e-6)), len(self.frames) - 1)


def _panel(drawer: SceneDrawer, ep: _Episode, t: float, t0: float, path: np.ndarray | None) -> np.ndarray:
    """One model's frame at time ``t`` as :class:`SceneDrawer` draws it, its label on top."""
    i = ep.at(t)
    f = ep.frames[i]
    x, y, h, length, width, v = f.ego
    lines = [ep.label, f"t {f.t - t0:.1f} s   v {v:.1f} m/s"]
    if f.option is not None:
        lines.append(f"option {f.option.split(' ')[0]}")
        lines.append("masked: " + (", ".join(m.split(" ")[0] for m in f.masked) or "none"))
    return drawer.draw((x, y, h, length, width), f.others, f.reactive, lines, path=path, trail=ep.xy[: i + 1],
                       collided=f.collided)


def _quantise(frame: np.ndarray, palette: Image.Image) -> Image.Image:
    return Image.fromarray(frame).quantize(palette=palette, dither=Image.Dither.NONE)


def _ramp(a: tuple[int, int, int], b: tuple[int, int, int], n: int) -> list[tuple[int, int, int]]:
    return [tuple(int(round(a[k] + (b[k] - a[k]) * i / (n - 1))) for k in range(3)) for i in range(n)]


def _gif_palette(drawer: SceneDrawer) -> Image.Image:
    """A GIF palette that holds every colour a frame is drawn with: the drawing's own, the static
    map's (its anti-aliased borders included), then the text's anti-aliased edges as ramps."""
    colours: list[tuple[int, int, int]] = list(PALETTE)
    map_colours = drawer.raster.getcolors(maxcolors=64) or []
    colours += [c for _, c in sorted(map_colours, reverse=True)]
    colours += _ramp(TEXT, TEXT_BOX, 48) + _ramp(TEXT, BACKGROUND, 24) + _ramp(TEXT, ROAD, 16)
    unique = list(dict.fromkeys(colours))[:256]
    unique += [unique[0]] * (256 - len(unique))
    pal = Image.new("P", (1, 1))
    pal.putpalette([c for rgb in unique for c in rgb])
    return pal


def render(episodes: dict[str, list[Frame]], scenario: Path, out_gif: Path, strip_frames: int = 6,
           gif_step_s: float = 0.5, path: np.ndarray | None = None, size: tuple[int, int] = (400, 400),
           view_m: float = 100.0) -> tuple[Path, Path]:
    """Draw ``episodes`` (model label -> frames) side by side with :class:`SceneDrawer` (frames of
    ``size`` pixels, ``view_m`` metres across, following each model's ego): a PNG strip (``out_gif``
    with suffix .png; rows at ``strip_frames`` evenly spaced times, under a legend) and a GIF (a
    frame every ``gif_step_s``; each its models' frames side by side). ``path``: the ego's
    recorded path, drawn in every panel."""
    if not episodes or any(not f for f in episodes.values()):
        raise InputError("render needs at least one model with at least one recorded step")
    if strip_frames < 1 or gif_step_s <= 0:
        raise InputError(f"strip_frames={strip_frames} and gif_step_s={gif_step_s} must be >= 1 and > 0")
    drawer = drawer_for(scenario, ViewConfig(tuple(size), float(view_m)))
    w, h = drawer.view.size
    labels = list(episodes)
    eps = [_Episode.of(lb, episodes[lb]) for lb in labels]
    t0 = min(f[0].t for f in episodes.values())
    t1 = max(f[-1].t for f in episodes.values())
    out_gif = Path(out_gif)
    out_gif.parent.mkdir(parents=True, exist_ok=True)

    def row(t: float) -> np.ndarray:
        return np.concatenate([_panel(drawer, ep, t, t0, path) for ep in eps], axis=1)

    legend = drawer.wrap([LEGEND], width_px=w * len(labels) - 20)
    head_h = 8 + drawer.line_height * len(legend)
    strip = Image.new("RGB", (w * len(labels), head_h + h * strip_frames), TEXT_BOX)
    draw = ImageDraw.Draw(strip)
    for k, s in enumerate(legend):
        draw.text((8, 4 + k * drawer.line_height), s, fill=TEXT, font=drawer.font)
    for i, t in enumerate(np.linspace(t0, t1, strip_frames)):
        strip.paste(Image.fromarray(row(float(t))), (0, head_h + i * h))
    for j in range(1, len(labels)):  # a thin rule between the models' columns
        draw.line((j * w, head_h, j * w, strip.height), fill=OUTLINE, width=1)
    png = out_gif.with_suffix(".png")
    strip.save(png)
    palette = _gif_palette(drawer)
    gif = [_quantise(row(float(t)), palette) for t in np.arange(t0, t1 + 1e-9, gif_step_s)]
    gif[0].save(out_gif, save_all=True, append_images=gif[1:], duration=int(round(gif_step_s * 1000)), loop=0,
                optimize=False)
    return png, out_gif


def render_models(scenario: Path, recording: int, ego: int, models: Sequence[str], runs: Sequence[Path],
                  out_gif: Path) -> tuple[Path, Path]:
    """Record ``models`` (expert, idm, sumo) and the learned models of ``runs`` for one ego and draw them."""
    from shail_sumo.evaluation.evaluate import options_label
    from shail_sumo.sim.data import load_recording

    episodes: dict[str, list[Frame]] = {}
    for m in models:
        if m not in ("expert", "idm", "sumo"):
            raise InputError(f"--models {m!r}: use expert, idm or sumo (learned models come with --run)")
        episodes[{"expert": "Expert", "idm": "IDM", "sumo": "SUMO driver"}[m]] = record_episode(scenario, recording, ego, m)
    for run in runs:
        cfg_path = Path(run) / "config.json"
        if not cfg_path.is_file():
            raise InputError(f"--run {run}: no config.json; pass a run directory of 'shail-sumo train'")
        cfg = json.loads(cfg_path.read_text())
        model = cfg.get("model")
        label = options_label(cfg) if model in ("hail", "shail") else str(model)
        episodes[label.upper()] = record_episode(scenario, recording, ego, model, Path(run))
    recorded = load_recording(Path(scenario), int(recording)).path(int(ego))
    return render(episodes, scenario, out_gif, path=np.column_stack([recorded.x, recorded.y]))


def watch_gui(scenario: Path, recording: int, ego: int, model: str, run_dir: Path | None = None,
              delay_ms: int = 100) -> None:
    """One deterministic evaluation episode of ``model`` (expert, idm, sumo, or a run's learned
    model) for ``ego``, shown live in sumo-gui (``delay_ms`` per step, the view tracking the ego),
    in this process; sumo-gui closes when the episode ends."""
    from shail_sumo.evaluation.evaluate import EvalConfig, episode_setup

    cfg = EvalConfig(str(scenario), "A", model, run_dir=None if run_dir is None else str(run_dir),
                     test_recordings=(int(recording),))
    env, run = episode_setup(cfg, model)
    try:
        env.configure_render("human", human_backend="sumo-gui", gui_delay_ms=int(delay_ms))
        run(int(ego))
    finally:
        env.close()
