"""Lanelets -> units (same-direction lanelets bundled into multi-lane units, sampled along arc length)
and the conflict zones between them (steps 1 and 2 of :mod:`converters.network`)."""

from __future__ import annotations

import math
from collections import defaultdict
from dataclasses import dataclass, field
from typing import Sequence

import numpy as np

from converters.checks import check_number
from converters.geometry import cumulative_length, point_in_polygon, resample_normalised
from converters.lanelet2 import Lanelet, LaneletMap

DEFAULT_SPEED = 13.89  # m/s where the map has no speed limit


@dataclass(frozen=True)
class NetworkConfig:
    """Tunable geometry of the conversion (metres)."""

    sample_spacing: float = 0.5
    junction_pad: float = 0.75
    min_road_piece: float = 2.0
    width_tolerance: float = 1.0
    min_width_piece: float = 3.0
    overlap_margin: float = 0.3
    successor_tolerance: float = 0.3
    #: lane changes inside junctions: a passage that runs beside a lanelet across a virtual or dashed
    #: line also reaches the neighbouring lane that lanelet leads to (see _lane_change_passages)
    junction_lane_changes: bool = True
    #: road pieces shorter than this (m) between two junctions become part of them (one junction): where
    #: recorded streams cross a short piece at different places, its passages can then follow each stream
    join_short_roads: float = 0.0

    def __post_init__(self) -> None:
        for name in ("sample_spacing", "min_road_piece", "width_tolerance", "min_width_piece"):
            check_number("NetworkConfig", name, getattr(self, name), minimum=0.0, hint="use a positive length")
        for name in ("junction_pad", "overlap_margin", "successor_tolerance", "join_short_roads"):
            check_number("NetworkConfig", name, getattr(self, name), minimum=0.0, strict=False,
                         hint="use a non-negative length")


# --------------------------------------------------------------------------------------------
# topology


def lanelet_successors(m: LaneletMap, tol: float = 0.3) -> dict[int, list[int]]:
    """Successors by shared end/start nodes, falling back to coincident end/start cross-sections."""
    by_start: dict[tuple[int, int], list[int]] = defaultdict(list)
    for lt in m.lanelets.values():
        by_start[lt.start_nodes].append(lt.id)
    succ: dict[int, list[int]] = {}
    starts = {lt.id: (lt.left.xy[0], lt.right.xy[0]) for lt in m.lanelets.values()}
    def heading(xy: np.ndarray, at_end: bool) -> np.ndarray:
        d = xy[-1] - xy[-2] if at_end else xy[1] - xy[0]
        return d / max(float(np.hypot(*d)), 1e-9)

    for lt in m.lanelets.values():
        end_dir = heading((lt.left.xy + 0) if len(lt.left.xy) > 1 else lt.right.xy, True)
        s = [x for x in by_start.get(lt.end_nodes, []) if x != lt.id
             and float(np.dot(end_dir, heading(m.lanelets[x].left.xy, False))) > -0.3]
        if not s:
            el, er = lt.left.xy[-1], lt.right.xy[-1]
            for oid, (sl, sr) in starts.items():
                if oid != lt.id and np.hypot(*(el - sl)) < tol and np.hypot(*(er - sr)) < tol:
                    s.append(oid)
        succ[lt.id] = sorted(s)
    for a, b in dead_end_turnarounds(m, succ):
        succ[a].append(b)
    return succ


def dead_end_turnarounds(m: LaneletMap, succ: dict[int, list[int]]) -> list[tuple[int, int]]:
    """U-turns at dead ends: lanelet A without successor whose end touches the start of B driven the
    opposite way (they share a boundary node). Recorded traffic turns there (e.g. out of driveways at
    the edge of the mapped area), and Lanelet2 has no relation for it."""
    out = []
    for lt in m.lanelets.values():
        if succ.get(lt.id):
            continue
        d = (lt.left.xy[-1] + lt.right.xy[-1]) / 2 - (lt.left.xy[-2] + lt.right.xy[-2]) / 2 \
            if len(lt.left.xy) > 1 and len(lt.right.xy) > 1 else None
        if d is None:
            continue
        d = d / max(float(np.hypot(*d)), 1e-9)
        for o in m.lanelets.values():
            if o.id == lt.id or not (set(lt.end_nodes) & set(o.start_nodes)):
                continue
            od = (o.left.xy[1] + o.right.xy[1]) / 2 - (o.left.xy[0] + o.right.xy[0]) / 2
            od = od / max(float(np.hypot(*od)), 1e-9)
            if float(np.dot(d, od)) < -0.7:
                out.append((lt.id, o.id))
    return out


@dataclass
class Unit:
    """A bundle of parallel same-direction lanelets sampled on a common normalised parameter."""

    id: str
    lanelets: tuple[int, ...]  # right -> left
    centres: np.ndarray  # (K, M, 2)
    widths: np.ndarray  # (K, M)
    lefts: np.ndarray  # (K, M, 2)
    rights: np.ndarray  # (K, M, 2)
    s: np.ndarray  # (M,) arc length along the unit's middle line
    mark: np.ndarray = field(default=None)  # (M,) bool junction samples
    forced_road: np.ndarray = field(default=None)  # (M,) bool samples that must stay road

    @property
    def length(self) -> float:
        return float(self.s[-1])

    @property
    def middle(self) -> np.ndarray:
        return self.centres.mean(axis=0)


def build_units(m: LaneletMap, cfg: NetworkConfig, apart: frozenset[int] = frozenset()
                ) -> tuple[list[Unit], dict[int, tuple[int, int]]]:
    """Bundle lanelets into units; returns the units and lanelet id -> (unit index, lane index).
    Lanelets in ``apart`` stay units of their own (neighbours whose lengths differ too much for one
    SUMO edge, see :func:`_lanes_off_length`)."""
    left_of: dict[int, int] = {}  # lanelet -> lanelet on its left sharing the whole boundary
    by_right_way: dict[tuple[int, ...], int] = {}
    for lt in m.lanelets.values():
        by_right_way[lt.right.nodes] = lt.id
    for lt in m.lanelets.values():
        other = by_right_way.get(lt.left.nodes)
        if other is not None and other != lt.id and lt.id not in apart and other not in apart:
            left_of[lt.id] = other
    has_right = set(left_of.values())
    units: list[Unit] = []
    where: dict[int, tuple[int, int]] = {}
    seen: set[int] = set()
    for lid in sorted(m.lanelets):
        if lid in seen or lid in has_right:
            continue
        chain = [lid]
        while chain[-1] in left_of and left_of[chain[-1]] not in chain:
            chain.append(left_of[chain[-1]])
        units.append(_sample_unit([m.lanelets[x] for x in chain], cfg))
        for k, x in enumerate(chain):
            where[x] = (len(units) - 1, k)
            seen.add(x)
    for lid in sorted(m.lanelets):  # cycles of neighbours (should not happen) become single units
        if lid not in seen:
            units.append(_sample_unit([m.lanelets[lid]], cfg))
            where[lid] = (len(units) - 1, 0)
    return units, where


def _closest_points(p: np.ndarray, xy: np.ndarray) -> np.ndarray:
    """The closest point of polyline ``xy`` to each point of ``p``."""
    from converters.geometry import point_segment_distance

    if len(xy) < 2:
        return np.repeat(xy[:1], len(p), axis=0)
    a, b = xy[:-1], xy[1:]
    d, u = point_segment_distance(p, a, b)
    k = np.argmin(d, axis=1)
    rows = np.arange(len(p))
    return a[k] + u[rows, k][:, None] * (b[k] - a[k])


def _sample_unit(lanes: Sequence[Lanelet], cfg: NetworkConfig) -> Unit:
    from converters.geometry import polyline_length

    length = max(max(polyline_length(lt.left.xy), polyline_length(lt.right.xy)) for lt in lanes)
    n = max(3, int(math.ceil(length / cfg.sample_spacing)) + 1)
    t = np.linspace(0.0, 1.0, n)
    lefts, rights = [], []
    for lt in lanes:
        # pair the bounds at equal length fractions, then project that midpoint onto both bounds, so
        # that width is measured across the lane even where the bounds differ in length (curves)
        mid = (resample_normalised(lt.left.xy, t) + resample_normalised(lt.right.xy, t)) / 2.0
        left = _closest_points(mid, lt.left.xy)
        right = _closest_points(mid, lt.right.xy)
        left[[0, -1]] = lt.left.xy[[0, -1]]  # the ends stay on the shared cross-sections
        right[[0, -1]] = lt.right.xy[[0, -1]]
        lefts.append(left)
        rights.append(right)
    lefts, rights = np.stack(lefts), np.stack(rights)
    centres = (lefts + rights) / 2.0
    widths = np.hypot(*(lefts - rights).transpose(2, 0, 1))
    s = cumulative_length(centres.mean(axis=0))
    uid = "+".join(str(lt.id) for lt in lanes)
    u = Unit(uid, tuple(lt.id for lt in lanes), centres, widths, lefts, rights, s)
    u.mark = np.zeros(n, dtype=bool)
    u.forced_road = np.zeros(n, dtype=bool)
    return u


# --------------------------------------------------------------------------------------------
# conflict zones


def _lane_polygon(u: Unit, k: int, margin: float) -> np.ndarray:
    """Lane k's polygon shrunk by ``margin`` towards its centre line."""
    c, left, right, w = u.centres[k], u.lefts[k], u.rights[k], u.widths[k]
    f = np.clip(1.0 - 2.0 * margin / np.maximum(w, 1e-6), 0.1, 1.0)[:, None]
    return np.vstack([c + (left - c) * f, (c + (right - c) * f)[::-1]])


def find_overlaps(units: list[Unit], related: set[tuple[int, int]], cfg: NetworkConfig) -> list[tuple[int, int, int, int]]:
    """Samples (unit a, sample i) whose lane centre lies inside unit b's lanes, with b's nearest sample j."""
    boxes = []
    for u in units:
        pts = np.concatenate([u.lefts.reshape(-1, 2), u.rights.reshape(-1, 2)])
        boxes.append((pts.min(axis=0), pts.max(axis=0)))
    polys = [[_lane_polygon(u, k, cfg.overlap_margin) for k in range(len(u.lanelets))] for u in units]
    out: list[tuple[int, int, int, int]] = []
    for a, ua in enumerate(units):
        for b, ub in enumerate(units):
            if a == b or (a, b) in related:
                continue
            (alo, ahi), (blo, bhi) = boxes[a], boxes[b]
            if np.any(ahi < blo) or np.any(bhi < alo):
                continue
            inside = np.zeros(len(ua.s), dtype=bool)
            for k in range(len(ua.lanelets)):
                c = ua.centres[k]
                for poly in polys[b]:
                    inside |= point_in_polygon(c[:, 0], c[:, 1], poly)
            if not inside.any():
                continue
            idx = np.flatnonzero(inside)
            mid_b = ub.middle
            pa = ua.middle[idx]
            d = np.hypot(pa[:, None, 0] - mid_b[None, :, 0], pa[:, None, 1] - mid_b[None, :, 1])
            js = np.argmin(d, axis=1)
            out.extend((a, int(i), b, int(j)) for i, j in zip(idx, js))
    return out


def _runs(mask: np.ndarray) -> list[tuple[int, int, bool]]:
    """Runs of equal values as (first, last, value), inclusive sample indices."""
    out = []
    start = 0
    for i in range(1, len(mask) + 1):
        if i == len(mask) or mask[i] != mask[start]:
            out.append((start, i - 1, bool(mask[start])))
            start = i
    return out


def _pad_and_close(u: Unit, cfg: NetworkConfig) -> None:
    """Dilate junction marks by ``junction_pad`` and absorb road runs shorter than ``min_road_piece``."""
    mark = u.mark.copy()
    if mark.any():
        idx = np.flatnonzero(u.mark)
        for i in idx:
            lo = np.searchsorted(u.s, u.s[i] - cfg.junction_pad, side="left")
            hi = np.searchsorted(u.s, u.s[i] + cfg.junction_pad, side="right")
            mark[lo:hi] = True
    for first, last, val in _runs(mark):
        if val:
            continue
        run_len = u.s[last] - u.s[first] + (cfg.sample_spacing if (first == 0 or last == len(mark) - 1) else 0)
        touches_j = (first > 0 and mark[first - 1]) or (last < len(mark) - 1 and mark[last + 1])
        if touches_j and run_len < cfg.min_road_piece and not u.forced_road[first : last + 1].any():
            mark[first : last + 1] = True
    mark &= ~u.forced_road
    u.mark = mark
