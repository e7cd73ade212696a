"""A converted scenario's recordings as replay tables (pure numpy; no libsumo).

Reads the converter's output contract (``manifest.json``, ``recordings/NNN.rou.xml``,
``recordings/NNN.tracks.npz``) into per-frame arrays so that a simulation step reads the scene at a
frame by slicing, and into one :class:`RecordedPath` per vehicle.
"""

from __future__ import annotations

import functools
import json
import os
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
from lxml import etree

from shail_sumo.errors import InputError
from shail_sumo.sim.path import RecordedPath, expert_accelerations


@dataclass(frozen=True)
class VehicleInfo:
    """One vehicle of a recording: its SUMO vType attributes and route."""

    track_id: int
    vtype: dict[str, str]
    route: tuple[str, ...]
    depart_lane: int
    depart_pos: float


@dataclass(frozen=True, eq=False)
class RecordingData:
    """All tracks of one recording, frame-indexed.

    Rows are sorted by (frame, track): ``frame_start[f - frame0]`` .. ``frame_start[f - frame0 + 1]``
    are the rows present at frame ``f``. ``frame`` = ``round(t / 0.1)``.
    """

    scenario: Path
    recording: int
    net_file: Path
    track_ids: np.ndarray  # (m,) every vehicle track of the recording
    length: np.ndarray  # (m,)
    width: np.ndarray  # (m,)
    first_frame: np.ndarray  # (m,)
    last_frame: np.ndarray  # (m,)
    vehicles: dict[int, VehicleInfo] = field(repr=False)  # only tracks with a route
    # row tables (sorted by frame then track)
    row_track: np.ndarray = field(repr=False)  # index into track_ids
    frame0: int = 0
    frame_start: np.ndarray = field(default=None, repr=False)  # (frames + 1,)
    #: (N, 6) per row: x, y (centre), heading, speed, length, width (the snapshot's columns)
    row_table: np.ndarray = field(default=None, repr=False)
    row_ids: np.ndarray = field(default=None, repr=False)  # (N,) track id of every row
    # per row, as Python lists for the per-step SUMO calls: front bumper x, y, SUMO angle (deg), id
    row_front: tuple[list, list, list, list, list] = field(default=None, repr=False)
    # per track samples in track order: rows trk_start[k] .. trk_start[k] + trk_n[k]
    trk_start: np.ndarray = field(default=None, repr=False)
    trk_n: np.ndarray = field(default=None, repr=False)
    trk_x: np.ndarray = field(default=None, repr=False)
    trk_y: np.ndarray = field(default=None, repr=False)
    trk_h: np.ndarray = field(default=None, repr=False)
    trk_v: np.ndarray = field(default=None, repr=False)  # recorded speed of every sample
    # per track raw samples (for paths)
    _samples: dict[int, tuple[np.ndarray, ...]] = field(default_factory=dict, repr=False)
    _paths: dict[int, RecordedPath] = field(default_factory=dict, repr=False)
    #: recorded vehicles overlapping each other, per frame: (k, 2) track-index pairs (filled lazily)
    frame_pairs: dict[int, np.ndarray] = field(default_factory=dict, repr=False)
    _expert: dict[int, tuple[np.ndarray, float]] = field(default_factory=dict, repr=False)

    @property
    def row_xy(self) -> np.ndarray:
        """(N, 2) centre of every row (a view of :attr:`row_table`)."""
        return self.row_table[:, :2]

    @functools.cached_property
    def unrouted(self) -> frozenset[int]:
        """Indices of the tracks without a route (map matching failed): never replayed in SUMO."""
        return frozenset(k for k, tid in enumerate(self.track_ids.tolist()) if tid not in self.vehicles)

    @property
    def frame_end(self) -> int:
        """One past the last frame with data."""
        return self.frame0 + len(self.frame_start) - 1

    def rows_at(self, frame: int) -> slice:
        k = frame - self.frame0
        if k < 0 or k >= len(self.frame_start) - 1:
            return slice(0, 0)
        return slice(int(self.frame_start[k]), int(self.frame_start[k + 1]))

    def index_of(self, track_id: int) -> int:
        k = np.flatnonzero(self.track_ids == track_id)
        if len(k) == 0:
            raise InputError(
                f"track {track_id} is not in recording {self.recording:03d} of {self.scenario}; "
                f"pick one of {self.track_ids.min()}..{self.track_ids.max()}"
            )
        return int(k[0])

    def path(self, track_id: int) -> RecordedPath:
        """The track's recorded path (built on first use)."""
        p = self._paths.get(track_id)
        if p is None:
            p = self._paths[track_id] = RecordedPath.from_samples(track_id, *self._samples[track_id])
        return p

    def expert_for(self, track_id: int) -> tuple[np.ndarray, float]:
        """The track's expert accelerations (one per frame transition) and initial speed."""
        e = self._expert.get(track_id)
        if e is None:
            e = self._expert[track_id] = expert_accelerations(self.path(track_id))
        return e

    @functools.cached_property
    def flat_paths(self) -> tuple[np.ndarray, np.ndarray]:
        """Every track's :class:`RecordedPath` (track index order) packed for compiled code:
        ``offsets`` (m + 1,) and ``points`` (4, P): arc length, x, y, heading; path k is
        ``points[:, offsets[k]:offsets[k + 1]]``."""
        paths = [self.path(int(tid)) for tid in self.track_ids]
        n = np.array([len(p.s) for p in paths], np.int64)
        offsets = np.concatenate([[0], np.cumsum(n)]).astype(np.int64)
        points = np.vstack([np.concatenate([getattr(p, a) for p in paths]) for a in ("s", "x", "y", "heading")])
        return offsets, np.ascontiguousarray(points, np.float64)

    @functools.cached_property
    def flat_schedules(self) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Every track's recorded schedule (track index order) packed for compiled code: ``offsets``
        (m + 1,), arc lengths and speeds at its frames (``RecordedPath.s_at_frame`` and
        ``speed_at_frame``); track k's are ``[offsets[k]:offsets[k + 1]]``."""
        paths = [self.path(int(tid)) for tid in self.track_ids]
        n = np.array([len(p.s_at_frame) for p in paths], np.int64)
        offsets = np.concatenate([[0], np.cumsum(n)]).astype(np.int64)
        return (offsets, np.concatenate([p.s_at_frame for p in paths]).astype(np.float64),
                np.concatenate([p.speed_at_frame for p in paths]).astype(np.float64))

    @functools.cached_property
    def desired_speed(self) -> np.ndarray:
        """(M,) per track: the speed it drives at where nothing holds it up, taken as the 95th
        percentile of its recorded speeds (m/s; at least 1 m/s): SUMO-driven traffic's desired speed."""
        return np.array([max(float(np.percentile(self.trk_v[a:a + m], 95)), 1.0)
                         for a, m in zip(self.trk_start.tolist(), self.trk_n.tolist())])

    @functools.cached_property
    def row_s(self) -> np.ndarray:
        """(N,) per row: the arc length of its track's recorded path at the row's frame."""
        frame = np.repeat(np.arange(self.frame0, self.frame_end), np.diff(self.frame_start))
        out = np.empty(len(self.row_track))
        for k, tid in enumerate(self.track_ids.tolist()):
            rows = np.flatnonzero(self.row_track == k)
            s_at = self.path(int(tid)).s_at_frame
            out[rows] = s_at[np.minimum(frame[rows] - int(self.first_frame[k]), len(s_at) - 1)]
        return out

    def egos(self, min_frames: int = 10) -> np.ndarray:
        """Track ids that can be the ego: routed, and present for at least ``min_frames`` frames."""
        ok = [tid for tid, f0, f1 in zip(self.track_ids, self.first_frame, self.last_frame)
              if int(tid) in self.vehicles and f1 - f0 + 1 >= min_frames]
        return np.array(ok, dtype=np.int64)


def scenario_manifest(scenario: str | os.PathLike[str]) -> dict:
    """The scenario's ``manifest.json``; :class:`InputError` if it is not a converted scenario."""
    d = Path(scenario)
    mf = d / "manifest.json"
    if not mf.is_file():
        raise InputError(f"{d}: not a converted scenario (no manifest.json); run 'shail-sumo convert-scenario' first")
    return json.loads(mf.read_text())


def load_recording(scenario: str | os.PathLike[str], recording: int) -> RecordingData:
    """Load recording ``recording`` of a converted scenario directory."""
    d = Path(scenario)
    manifest = scenario_manifest(d)
    tag = f"{recording:03d}"
    if tag not in manifest.get("recordings", {}):
        have = ", ".join(manifest.get("recordings", {})) or "none"
        raise InputError(f"{d}: recording {tag} is not in this scenario (it has: {have}); convert it first")
    net_file = d / manifest["network"]["file"]
    tracks = np.load(d / manifest["recordings"][tag]["tracks"])
    routes_xml = etree.parse(str(d / manifest["recordings"][tag]["routes"])).getroot()
    vtypes = {vt.get("id"): dict(vt.attrib) for vt in routes_xml.iterfind("vType")}
    vehicles: dict[int, VehicleInfo] = {}
    for v in routes_xml.iterfind("vehicle"):
        tid = int(v.get("id"))
        vt = dict(vtypes[v.get("type")])
        vehicles[tid] = VehicleInfo(tid, vt, tuple(v.find("route").get("edges").split()),
                                    int(v.get("departLane", "0")), float(v.get("departPos", "0")))
    ids = tracks["track_id"].astype(np.int64)
    off = tracks["offsets"]
    frames = np.round(tracks["t"] / 0.1).astype(np.int64)
    counts = np.diff(off)
    row_track_all = np.repeat(np.arange(len(ids)), counts)
    order = np.lexsort((row_track_all, frames))
    f_sorted = frames[order]
    frame0 = int(f_sorted[0]) if len(f_sorted) else 0
    nframes = int(f_sorted[-1]) - frame0 + 1 if len(f_sorted) else 0
    frame_start = np.searchsorted(f_sorted, np.arange(frame0, frame0 + nframes + 1))
    rx, ry, rh = tracks["x"][order], tracks["y"][order], tracks["heading"][order]
    rk = row_track_all[order]
    rl = tracks["length"].astype(float)[rk]
    fx = rx + 0.5 * rl * np.cos(rh)
    fy = ry + 0.5 * rl * np.sin(rh)
    ang = np.mod(90.0 - np.degrees(rh), 360.0)
    rw = tracks["width"].astype(float)[rk]
    row_table = np.column_stack([rx, ry, rh, tracks["speed"][order], rl, rw])
    row_front = (fx.tolist(), fy.tolist(), ang.tolist(), [str(int(ids[k])) for k in rk], rk.tolist())
    samples = {}
    for k, tid in enumerate(ids):
        a, b = off[k], off[k + 1]
        samples[int(tid)] = (tracks["x"][a:b], tracks["y"][a:b], tracks["heading"][a:b], tracks["speed"][a:b])
    return RecordingData(
        scenario=d, recording=recording, net_file=net_file, track_ids=ids,
        length=tracks["length"].astype(float), width=tracks["width"].astype(float),
        first_frame=frames[off[:-1]], last_frame=frames[off[1:] - 1], vehicles=vehicles,
        row_track=rk, frame0=frame0, frame_start=frame_start, row_table=row_table, row_ids=ids[rk], row_front=row_front,
        trk_start=off[:-1].astype(np.int64), trk_n=counts.astype(np.int64), trk_x=tracks["x"], trk_y=tracks["y"],
        trk_h=tracks["heading"], trk_v=np.asarray(tracks["speed"], np.float64), _samples=samples,
    )
