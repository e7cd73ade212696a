"""Lanes where the recorded traffic drives (the ``traffic`` lane geometry of ``convert-scenario``).

INTERACTION lanelets can be far wider than a lane (FT's ring: 8-18 m) and people do not drive on their
centre lines (FT: 3-7 m inside them), so lanes on lanelet centre lines make routes longer than what was
driven. Given a network plan (lanelet geometry) and the tracks matched on it, this module moves lanes
to the traffic without touching the network's topology (edges, junctions, connections stay):

* **edge lanes**: a recorded point counts for a lane of an edge on its track's route when it lies
  within the lanelet's band there, projects inside the lane and follows its direction (within
  ``heading_tol_deg``); of an edge's lanes, the nearest. Per lane, the median lateral offset from the
  centre line in bins of ``bin_length``, and a polynomial of degree ``degree`` through those medians
  (held constant beyond the traffic). Lanes with fewer than ``min_points`` points or ``min_tracks``
  tracks keep their centre line. The offset is limited so that a lane of ``min_width`` stays inside
  its lanelet, and the lane's width becomes the lanelet's minus twice the offset: the lane never
  leaves its lanelet. Where lanes join road to road (no junction between), their end offsets are
  blended to a common value over ``end_blend``.
* **junction passages**: the recorded paths between leaving a lane and entering the next, of every
  track that drove that connection (at least ``min_tracks``), resampled to ``samples`` points by arc
  length; their point-wise median is the passage's shape. Every passage, fitted or not, is pinned to
  the moved lane ends (the displacement blended linearly along it).

Everything is a pure function of the plan and the tracks; the manifest records what was fitted.
"""

from __future__ import annotations

import math
from collections import defaultdict
from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Iterable, Sequence

import numpy as np

from converters import kernels
from converters.checks import check_number
from converters.errors import ConfigError
from converters.geometry import cumulative_length, simplify_keep
from converters.tracks import Track

if TYPE_CHECKING:
    from converters.network import NetworkBuild

LaneKey = tuple[str, int]  # (edge id, lane index)
PassageKey = tuple[str, int, str, int]  # (from edge, from lane, to edge, to lane)


@dataclass(frozen=True)
class TrafficLaneConfig:
    """How lanes are fitted to the recorded traffic (metres, degrees, counts)."""

    bin_length: float = 2.0
    degree: int = 3
    min_points: int = 30
    min_tracks: int = 3
    min_width: float = 3.0
    heading_tol_deg: float = 45.0
    spacing: float = 0.5  # resampling of lane shapes and thinning of recorded points
    samples: int = 24  # points of a fitted junction passage
    end_blend: float = 5.0
    max_gap: float = 5.0  # a lane end counts as crossed between two recorded points at most this far apart
    #: move lane ends to the median of where the traffic crosses them (off by default: on FT it halves the
    #: route length error, 6 -> 3.5 % median, but where streams part the lane follows the larger one,
    #: fewer recorded points lie in their lanes, 99.4 -> 97.9 %, and the SUMO driver fails more often,
    #: B 77.8 -> 68.3 % success; see README "Lane geometry")
    end_anchors: bool = False
    #: streams through one lane whose median lines differ by more than this (m) do not share it there: that
    #: stretch of the lane becomes junction, each stream with its own passage (0: off; see stream_partings)
    stream_tolerance: float = 0.0
    min_road: float = 2.0  # of a lane cut by stream_tolerance, at least this much stays road

    def __post_init__(self) -> None:
        for name in ("stream_tolerance", "min_road"):
            check_number("TrafficLaneConfig", name, getattr(self, name), minimum=0.0, strict=False,
                         hint="use a non-negative length")
        for name in ("bin_length", "min_width", "spacing", "end_blend", "max_gap"):
            check_number("TrafficLaneConfig", name, getattr(self, name), minimum=0.0, hint="use a positive length")
        for name in ("degree", "min_points", "min_tracks"):
            check_number("TrafficLaneConfig", name, getattr(self, name), minimum=0, strict=False,
                         hint="use a non-negative count")
        if not 0.0 < self.heading_tol_deg <= 90.0:
            raise ConfigError(f"TrafficLaneConfig.heading_tol_deg={self.heading_tol_deg!r} must be in (0, 90]; "
                              "use an angle in degrees, e.g. 45")
        if not isinstance(self.end_anchors, bool):
            raise ConfigError(f"TrafficLaneConfig.end_anchors={self.end_anchors!r} must be True or False")
        if self.samples < 3:
            raise ConfigError(f"TrafficLaneConfig.samples={self.samples!r} must be >= 3; use e.g. 24")


@dataclass(frozen=True)
class LaneFit:
    """What was fitted: per edge lane its offset profile (normalised arc, metres) and the point and
    track counts; per junction passage its median traffic path and track count."""

    lanes: dict[LaneKey, tuple[np.ndarray, np.ndarray, int, int]] = field(default_factory=dict)
    passages: dict[PassageKey, tuple[np.ndarray, int]] = field(default_factory=dict)

    def manifest(self) -> dict:
        return {
            "lanes": {f"{e}_{k}": {"points": p, "tracks": t, "max_offset_m": round(float(np.abs(off).max()), 3)}
                      for (e, k), (_, off, p, t) in sorted(self.lanes.items())},
            "passages": {f"{a}_{i}->{b}_{j}": {"tracks": n} for (a, i, b, j), (_, n) in sorted(self.passages.items())},
        }


# ---- geometry helpers ---------------------------------------------------------------------------------
def _resample(xy: np.ndarray, n: int) -> np.ndarray:
    """``n`` points evenly spaced by arc length along a polyline."""
    xy = np.asarray(xy, float)
    s = cumulative_length(xy)
    if s[-1] <= 0:
        return np.repeat(xy[:1], n, axis=0)
    u = np.linspace(0.0, s[-1], n)
    return np.column_stack([np.interp(u, s, xy[:, 0]), np.interp(u, s, xy[:, 1])])


def _normals(xy: np.ndarray, half_window: int = 4) -> np.ndarray:
    """Unit normals towards the left, from the tangent averaged over +-``half_window`` samples."""
    d = np.gradient(xy, axis=0)
    if len(d) > 2 * half_window + 1:
        pad = np.vstack([np.repeat(d[:1], half_window, 0), d, np.repeat(d[-1:], half_window, 0)])
        k = np.ones(2 * half_window + 1)
        d = np.column_stack([np.convolve(pad[:, 0], k, "valid"), np.convolve(pad[:, 1], k, "valid")])
    d = d / np.maximum(np.hypot(d[:, 0], d[:, 1]), 1e-9)[:, None]
    return np.column_stack([-d[:, 1], d[:, 0]])


def _pin(xy: np.ndarray, start: np.ndarray, end: np.ndarray) -> np.ndarray:
    """Move a polyline's ends onto ``start`` and ``end``, the displacement blended along its arc."""
    xy = np.asarray(xy, float)
    s = cumulative_length(xy)
    u = (s / s[-1])[:, None] if s[-1] > 0 else np.linspace(0.0, 1.0, len(xy))[:, None]
    return xy + (1.0 - u) * (start - xy[0]) + u * (end - xy[-1])


@dataclass
class _Lane:
    dense: np.ndarray  # (n, 2) lane centre line every ``spacing``
    s: np.ndarray
    normal: np.ndarray
    width: np.ndarray  # lanelet width along it


def _lanes(build: "NetworkBuild", spacing: float) -> dict[LaneKey, _Lane]:
    out = {}
    for eid, e in build.edges.items():
        u = build.units[e["unit"]]
        piece = next(p for p in build.pieces[e["unit"]] if p.edge_id == eid)
        for k, ln in enumerate(e["lanes"]):
            shape = np.asarray(ln["shape"], float)
            n = max(3, int(math.ceil(cumulative_length(shape)[-1] / spacing)) + 1)
            dense = _resample(shape, n)
            w = u.widths[k, piece.first : piece.last + 1]
            width = np.interp(np.linspace(0, 1, n), np.linspace(0, 1, len(w)), w)
            out[(eid, k)] = _Lane(dense, cumulative_length(dense), _normals(dense), width)
    return out


def _crossing(xy: np.ndarray, origin: np.ndarray, tangent: np.ndarray, normal: np.ndarray, half_width: float,
              after: float, max_gap: float) -> tuple[float, float] | None:
    """Where a polyline first crosses (forwards, after fractional index ``after``) the cross-section of a
    lane at ``origin`` (the line through it along ``normal``, ``half_width`` to each side): (fractional
    index, lateral offset along ``normal``), or ``None``."""
    a = (xy - origin) @ tangent
    lat = (xy - origin) @ normal
    start = max(0, int(math.floor(after)))
    for i in np.flatnonzero((a[start:-1] < 0.0) & (a[start + 1:] >= 0.0)) + start:
        if i + 1 <= after:
            continue
        f = float(-a[i] / (a[i + 1] - a[i]))
        lateral = float(lat[i] + f * (lat[i + 1] - lat[i]))
        if abs(lateral) <= half_width and math.dist(xy[i], xy[i + 1]) <= max_gap:
            return i + f, lateral
    return None


def _at(xy: np.ndarray, f: float) -> np.ndarray:
    """The point at fractional index ``f`` of a polyline."""
    i = min(int(math.floor(f)), len(xy) - 2)
    return xy[i] + (f - i) * (xy[i + 1] - xy[i])


def _section(ln: _Lane, s: float) -> tuple[np.ndarray, np.ndarray, np.ndarray, float]:
    """A lane's cross-section at arc position ``s``: (point, tangent, left normal, lanelet width)."""
    j = int(np.clip(np.searchsorted(ln.s, s), 0, len(ln.s) - 1))
    point = np.array([np.interp(s, ln.s, ln.dense[:, 0]), np.interp(s, ln.s, ln.dense[:, 1])])
    normal = ln.normal[j]
    return point, np.array([normal[1], -normal[0]]), normal, float(ln.width[j])


Crossing = tuple[float, float]  # (fractional index into the track's points, lateral offset at the section)


def _route_crossings(xy: np.ndarray, route: Sequence[str], build: "NetworkBuild", lanes: dict[LaneKey, _Lane],
                     max_gap: float) -> list[tuple[int, Crossing | None, Crossing | None]]:
    """Per route edge (in order along the track): the lane driven (of a multi-lane edge, the one crossed
    nearest its centre line) and where the track crossed that lane's start and end cross-sections, each
    ``None`` when it did not (the track began or ended on that edge, or left its lanelet there)."""
    out: list[tuple[int, Crossing | None, Crossing | None]] = []
    cursor = 0.0
    for eid in route:
        best: tuple[float, int, Crossing | None, Crossing | None] = (math.inf, 0, None, None)
        for k in range(len(build.edges[eid]["lanes"])):
            ln = lanes[(eid, k)]
            ends: list[Crossing | None] = []
            for pos in (0.0, float(ln.s[-1])):
                after = ends[0][0] if ends and ends[0] else cursor
                point, tangent, normal, width = _section(ln, pos)
                ends.append(_crossing(xy, point, tangent, normal, width / 2.0, after, max_gap))
            score = min((abs(c[1]) for c in ends if c), default=math.inf)
            if k == 0 or score < best[0]:
                best = (score, k, ends[0], ends[1])
        _, k, c0, c1 = best
        out.append((k, c0, c1))
        cursor = c1[0] if c1 else (c0[0] if c0 else cursor)
    return out


def _thin(xy: np.ndarray, spacing: float) -> np.ndarray:
    """Indices of the points kept at least ``spacing`` apart (:func:`converters.kernels.thin`)."""
    return kernels.thin(np.ascontiguousarray(xy, dtype=float), float(spacing))


def _edge_points(xy: np.ndarray, head: np.ndarray, eid: str, build: "NetworkBuild", lanes: dict[LaneKey, _Lane],
                 spacing: float, cos_tol: float) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Which recorded points count for a lane of edge ``eid``: within its lanelet's band, inside the lane
    (not its first or last ``spacing``) and heading its way; of several lanes, the nearest. Per point
    (lane index or -1, lateral offset from the centre line, arc position on it)."""
    best = np.full(len(xy), np.inf)
    best_k = np.full(len(xy), -1)
    best_off = np.zeros(len(xy))
    best_s = np.zeros(len(xy))
    for k in range(len(build.edges[eid]["lanes"])):
        ln = lanes[(eid, k)]
        kernels.lane_points(xy, head, ln.dense, ln.s, ln.normal, ln.width, float(spacing), float(cos_tol), k,
                            best, best_k, best_off, best_s)
    return best_k, best_off, best_s


def _thinned(tr: Track, spacing: float) -> tuple[np.ndarray, np.ndarray]:
    """A track's points thinned to ``spacing`` and their unit headings."""
    xy_all = np.column_stack([tr.x, tr.y])
    keep = _thin(xy_all, spacing)
    psi = np.asarray(tr.psi)[keep]
    return xy_all[keep], np.column_stack([np.cos(psi), np.sin(psi)])


# ---- where streams part ---------------------------------------------------------------------------------
def stream_partings(build: "NetworkBuild", routed: Iterable[tuple[Track, Sequence[str]]],
                    cfg: TrafficLaneConfig = TrafficLaneConfig()) -> dict[str, list[tuple[float, float]]]:
    """Where the streams of traffic through one edge lane do not share a line: the stretches (unit id ->
    (from, to) metres along the unit) that should be junction, so that each stream gets its own passage.

    The tracks on a lane are grouped by the edge they go on to (and, apart, by the edge they came from);
    per ``bin_length`` bin, each group's median lateral offset. Streams are together in a bin when those
    medians lie within ``stream_tolerance`` of each other and every stream still has points there. Past
    the last bin where the streams going on to different edges are together (before the first where
    those coming from different edges are), the lane is junction. At least ``min_road`` of each edge
    stays road; where both ends would leave less, only the longer stretch is taken. (The network keeps
    the road beside a stretch out of junctions joined by ``NetworkConfig.join_short_roads``, so that a
    stretch cannot merge two junctions through a short edge.) Only groups of at least ``min_tracks``
    tracks and ``min_points`` points count."""
    if cfg.stream_tolerance <= 0:
        return {}
    lanes = _lanes(build, cfg.spacing)
    cos_tol = math.cos(math.radians(cfg.heading_tol_deg))
    groups: dict[tuple[LaneKey, int], dict[str, list[tuple[np.ndarray, np.ndarray, int]]]] = defaultdict(
        lambda: defaultdict(list))
    for n_tr, (tr, route) in enumerate(routed):
        xy, head = _thinned(tr, cfg.spacing)
        for ri, eid in enumerate(route):
            best_k, best_off, best_s = _edge_points(xy, head, eid, build, lanes, cfg.spacing, cos_tol)
            for k in np.unique(best_k[best_k >= 0]):
                sel = best_k == k
                if ri + 1 < len(route):
                    groups[((eid, int(k)), 1)][route[ri + 1]].append((best_s[sel], best_off[sel], n_tr))
                if ri > 0:
                    groups[((eid, int(k)), 0)][route[ri - 1]].append((best_s[sel], best_off[sel], n_tr))
    cuts: dict[str, list[float]] = {}
    for (key, end), by_edge in sorted(groups.items()):
        streams = [parts for parts in by_edge.values()
                   if len({t for _, _, t in parts}) >= cfg.min_tracks and sum(len(p[0]) for p in parts) >= cfg.min_points]
        if len(streams) < 2:
            continue
        length = float(lanes[key].s[-1])
        n_bins = max(1, int(math.ceil(length / cfg.bin_length)))
        med = np.full((len(streams), n_bins), np.nan)
        for g, parts in enumerate(streams):
            s_all = np.concatenate([p[0] for p in parts])
            off = np.concatenate([p[1] for p in parts])
            b = np.minimum((s_all / max(length, 1e-9) * n_bins).astype(int), n_bins - 1)
            for k in range(n_bins):
                if np.count_nonzero(b == k) >= 3:
                    med[g, k] = float(np.median(off[b == k]))
        full = ~np.isnan(med).any(axis=0)
        spread = np.full(n_bins, np.inf)  # where every stream has a median (no all-NaN reductions)
        spread[full] = med[:, full].max(axis=0) - med[:, full].min(axis=0)
        together = np.flatnonzero(spread <= cfg.stream_tolerance)
        cut = cuts.setdefault(key[0], [length, 0.0, length])  # [junction from (diverge), to (merge), length]
        if end == 1:  # going on to different edges: junction from where they part to the lane's end
            cut[0] = min(cut[0], (int(together.max()) + 1) * length / n_bins if len(together) else 0.0)
        else:  # coming from different edges: junction from the lane's start to where they meet
            cut[1] = max(cut[1], int(together.min()) * length / n_bins if len(together) else length)
    out: dict[str, list[tuple[float, float]]] = defaultdict(list)
    for eid, (lo, hi, length) in sorted(cuts.items()):
        stretches = [(lo, length)] if length - lo >= cfg.bin_length else []
        if hi >= cfg.bin_length:
            stretches.append((0.0, hi))
        if len(stretches) == 2 and lo - hi < cfg.min_road:  # keep the longer one
            stretches = [max(stretches, key=lambda ab: ab[1] - ab[0])]
        e = build.edges[eid]
        u = build.units[e["unit"]]
        piece = next(p for p in build.pieces[e["unit"]] if p.edge_id == eid)
        a, z = float(u.s[piece.first]), float(u.s[piece.last])
        scale = (z - a) / max(length, 1e-9)
        for x0, x1 in stretches:  # at least min_road stays road
            x0, x1 = (max(x0, cfg.min_road), x1) if x1 >= length else (x0, min(x1, length - cfg.min_road))
            if x1 - x0 >= cfg.bin_length:
                out[u.id].append((a + x0 * scale, a + x1 * scale))
    return dict(out)


# ---- fitting --------------------------------------------------------------------------------------------
def fit_lanes(build: "NetworkBuild", routed: Iterable[tuple[Track, Sequence[str]]],
              cfg: TrafficLaneConfig = TrafficLaneConfig()) -> LaneFit:
    """Fit lane offsets, lane ends and junction passages to the tracks, each with its matched route (edge
    ids of ``build``)."""
    lanes = _lanes(build, cfg.spacing)
    internal = {(c["from"], c["fromLane"], c["to"], c["toLane"]) for c in build.connections if c["internal"]}
    cos_tol = math.cos(math.radians(cfg.heading_tol_deg))
    lane_pts: dict[LaneKey, list[tuple[np.ndarray, np.ndarray, int]]] = defaultdict(list)
    end_offsets: dict[tuple[LaneKey, int], list[tuple[float, int]]] = defaultdict(list)
    passage_paths: dict[PassageKey, list[np.ndarray]] = defaultdict(list)
    for n_tr, (tr, route) in enumerate(routed):
        xy, head = _thinned(tr, cfg.spacing)
        on_edge: dict[int, list[int]] = defaultdict(list)  # route index -> points on it
        for ri, eid in enumerate(route):
            best_k, best_off, best_s = _edge_points(xy, head, eid, build, lanes, cfg.spacing, cos_tol)
            for k in np.unique(best_k[best_k >= 0]):
                sel = best_k == k
                length = lanes[(eid, int(k))].s[-1]
                lane_pts[(eid, int(k))].append((best_s[sel] / max(length, 1e-9), best_off[sel], n_tr))  # tracks of several recordings share ids
            on_edge[ri] = [int(i) for i in np.flatnonzero(best_k >= 0)]
        # lane ends: where the track crossed them; junction passages: from crossing the end of route edge
        # i to crossing the start of edge i + 1 (else from its last point on edge i to its first on i + 1)
        crossings = _route_crossings(xy, route, build, lanes, cfg.max_gap)
        for ri, (k, c0, c1) in enumerate(crossings):
            for end, c in ((0, c0), (1, c1)):
                if c is not None:
                    end_offsets[((route[ri], k), end)].append((c[1], n_tr))
        for ri in range(len(route) - 1):
            (k0, _, c_out), (k1, c_in, _) = crossings[ri], crossings[ri + 1]
            key = (route[ri], k0, route[ri + 1], k1)
            if c_out is not None and c_in is not None and c_in[0] > c_out[0]:
                if key in internal:
                    inner = xy[int(math.floor(c_out[0])) + 1 : int(math.ceil(c_in[0]))]
                    passage_paths[key].append(np.vstack([_at(xy, c_out[0]), inner, _at(xy, c_in[0])]))
                continue
            if not on_edge.get(ri) or not on_edge.get(ri + 1) or key not in internal:
                continue
            i0, i1 = max(on_edge[ri]), min(on_edge[ri + 1])
            if i1 > i0:
                passage_paths[key].append(xy[i0 : i1 + 1])
    fit = LaneFit()
    for key, parts in lane_pts.items():
        n_tracks = len({t for _, _, t in parts})
        u = np.concatenate([p[0] for p in parts])
        off = np.concatenate([p[1] for p in parts])
        if len(u) < cfg.min_points or n_tracks < cfg.min_tracks:
            continue
        ln = lanes[key]
        grid = ln.s / max(ln.s[-1], 1e-9)
        prof = _profile(grid, u, off, ln.s[-1], cfg)
        fit.lanes[key] = (grid, _limit(prof, ln.width, cfg.min_width), len(u), n_tracks)
    if cfg.end_anchors:
        _anchor_ends(lanes, fit, end_offsets, cfg)
    _blend_road_joins(build, lanes, fit, cfg)
    for key, paths in passage_paths.items():
        if len(paths) >= cfg.min_tracks:
            stack = np.stack([_resample(p, cfg.samples) for p in paths])
            fit.passages[key] = (np.median(stack, axis=0), len(paths))
    return fit


def _profile(grid: np.ndarray, u: np.ndarray, off: np.ndarray, length: float, cfg: TrafficLaneConfig) -> np.ndarray:
    """Median offsets per bin along the lane, then a polynomial through them (held beyond the traffic)."""
    n_bins = max(1, int(math.ceil(length / cfg.bin_length)))
    b = np.minimum((u * n_bins).astype(int), n_bins - 1)
    centres = (np.arange(n_bins) + 0.5) / n_bins
    med = np.array([np.median(off[b == k]) if np.count_nonzero(b == k) >= 3 else np.nan for k in range(n_bins)])
    good = ~np.isnan(med)
    if not good.any():
        return np.full_like(grid, float(np.median(off)))
    deg = min(cfg.degree, int(good.sum()) - 1)
    if deg <= 0:
        return np.full_like(grid, float(np.median(med[good])))
    coef = np.polyfit(centres[good], med[good], deg)
    return np.polyval(coef, np.clip(grid, centres[good].min(), centres[good].max()))


def _anchor_ends(lanes: dict[LaneKey, _Lane], fit: LaneFit, end_offsets: dict[tuple[LaneKey, int], list[tuple[float, int]]],
                 cfg: TrafficLaneConfig) -> None:
    """Move each lane end to the median of where the traffic crossed it (at least ``min_tracks`` tracks),
    blended over ``end_blend`` into the fitted profile; a lane without a fitted profile (too short, or
    too little traffic inside it) runs straight between its anchored ends."""
    anchors: dict[LaneKey, dict[int, float]] = defaultdict(dict)
    for (key, end), values in end_offsets.items():
        if len({t for _, t in values}) >= cfg.min_tracks:
            anchors[key][end] = float(np.median([v for v, _ in values]))
    for key, ends in sorted(anchors.items()):
        ln = lanes[key]
        grid = ln.s / max(ln.s[-1], 1e-9)
        f = fit.lanes.get(key)
        if f is None:
            a0, a1 = ends.get(0, ends.get(1, 0.0)), ends.get(1, ends.get(0, 0.0))
            off = (1.0 - grid) * a0 + grid * a1
            pts, trk = 0, max(len({t for _, t in end_offsets.get((key, e), [])}) for e in ends)
        else:
            off, pts, trk = f[1], f[2], f[3]
            for end, value in ends.items():
                off = _blend_end(off, ln.s, end, value, cfg.end_blend)
        fit.lanes[key] = (grid, _limit(off, ln.width, cfg.min_width), pts, trk)


def _limit(off: np.ndarray, width: np.ndarray, min_width: float) -> np.ndarray:
    room = np.maximum(0.0, (width - min_width) / 2.0)
    return np.clip(off, -room, room)


def _blend_road_joins(build: "NetworkBuild", lanes: dict[LaneKey, _Lane], fit: LaneFit, cfg: TrafficLaneConfig) -> None:
    """Lanes that continue road to road (a connection without junction passage) meet at one offset."""
    joins = [(c["from"], c["fromLane"], c["to"], c["toLane"]) for c in build.connections if not c["internal"]]
    target: dict[tuple[LaneKey, int], float] = {}
    for a, i, b, j in joins:
        fa, fb = fit.lanes.get((a, i)), fit.lanes.get((b, j))
        if fa is None and fb is None:
            continue
        va = fa[1][-1] if fa else 0.0
        vb = fb[1][0] if fb else 0.0
        room = min(max(0.0, (lanes[(a, i)].width[-1] - cfg.min_width) / 2.0),
                   max(0.0, (lanes[(b, j)].width[0] - cfg.min_width) / 2.0))
        mean = float(np.clip((va + vb) / 2.0, -room, room))
        target[((a, i), 1)] = mean
        target[((b, j), 0)] = mean
    for (key, end), value in sorted(target.items()):
        ln = lanes[key]
        grid, off, pts, trk = fit.lanes.get(key, (ln.s / max(ln.s[-1], 1e-9), np.zeros(len(ln.s)), 0, 0))
        fit.lanes[key] = (grid, _blend_end(off, ln.s, end, value, cfg.end_blend), pts, trk)


def _blend_end(off: np.ndarray, s: np.ndarray, end: int, value: float, blend: float) -> np.ndarray:
    """An offset profile (arc positions ``s``) moved to ``value`` at its start (``end`` 0) or end (1),
    the change fading out (smoothstep) over ``blend`` metres, at most half the lane."""
    dist = s if end == 0 else s[-1] - s
    span = min(blend, s[-1] / 2.0)
    w = np.clip(1.0 - dist / max(span, 1e-9), 0.0, 1.0)
    w = w * w * (3.0 - 2.0 * w)
    return off + w * (value - off[0 if end == 0 else -1])


# ---- applying ---------------------------------------------------------------------------------------------
def apply_lanes(build: "NetworkBuild", fit: LaneFit, cfg: TrafficLaneConfig = TrafficLaneConfig()) -> None:
    """Move the plan's lanes and junction passages onto the fitted traffic (in place)."""
    if not fit.lanes and not fit.passages:
        return
    lanes = _lanes(build, cfg.spacing)
    moved: dict[LaneKey, np.ndarray] = {}
    for eid, e in build.edges.items():
        dense_all = []
        for k, ln in enumerate(e["lanes"]):
            lane = lanes[(eid, k)]
            f = fit.lanes.get((eid, k))
            if f is None:
                dense = lane.dense
            else:
                grid, off = f[0], f[1]
                d = np.interp(lane.s / max(lane.s[-1], 1e-9), grid, off)
                dense = lane.dense + d[:, None] * lane.normal
                ln["width"] = float(max(cfg.min_width if lane.width.mean() >= cfg.min_width else lane.width.mean(),
                                        np.mean(lane.width - 2.0 * np.abs(d))))
            moved[(eid, k)] = dense
            ln["shape"] = simplify_keep(dense, 0.02)
            dense_all.append(_resample(dense, 64))
        e["shape"] = simplify_keep(np.mean(dense_all, axis=0), 0.02)
    for c in build.connections:
        if not c["internal"]:
            continue
        start = moved[(c["from"], c["fromLane"])][-1]
        end = moved[(c["to"], c["toLane"])][0]
        f = fit.passages.get((c["from"], c["fromLane"], c["to"], c["toLane"]))
        shape = f[0] if f is not None and not c.get("inferred") else np.asarray(c["shape"], float)
        c["shape"] = simplify_keep(_pin(shape, start, end), 0.02)
