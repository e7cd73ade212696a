"""Lanelet2 map -> SUMO network (plain XML written here, compiled by the packaged netconvert).

How the map becomes a network
-----------------------------
1. *Units.* Same-direction lanelets that share a whole boundary way are bundled into one multi-lane
   unit (lane 0 = rightmost); every other lanelet is a unit of its own. Lane changes are allowed
   only across dashed boundaries.
2. *Conflict zones.* Each unit is sampled every ~0.5 m along normalised arc length (lane centre
   lines and widths from the two bounds). Where a unit's centre line runs inside another unit's
   lanelet (merges, diverges, crossings; never its own predecessor or successor) both are marked as
   junction samples there. Marks are padded and small gaps closed.
3. *Pieces and nodes.* Each unit is cut into runs: junction runs become internal lanes of a SUMO
   junction, road runs become edges (split again where a lane's width varies by more than
   ``width_tolerance``, since SUMO has one width per lane). Junction runs that overlap or follow one
   another form one junction (union-find); a lanelet that merges into the middle of another cuts it.
4. *Right of way.* For every ``right_of_way`` regulatory element, the junction where a road piece of
   the yielding lanelet and one of the priority lanelet both end is found (junction runs are grown
   along the priority/yield chains until such a junction exists) and the edge priorities there make
   the yielding connections minor. Where edge priorities cannot say what the map says (priority
   streams that cross, relations that go round, several of the map's conflict zones in one junction),
   the compiled net's request tables are checked pair by pair and netconvert prohibitions
   (``<prohibition>``) are written for the link pairs resolved the wrong way
   (:mod:`converters.right_of_way`).
5. *Connections* follow lanelet successors through the junction runs; their internal-lane shapes are
   the lanelet centre lines. SUMO x, y equal dataset x, y (no offset normalisation).
Every non-internal lane carries ``<param key="lanelet" value="ID"/>``.
"""

from __future__ import annotations

import math
import os
import re
import subprocess
from collections import defaultdict
from dataclasses import dataclass, field
from pathlib import Path
from typing import Callable, Iterable, Mapping, Sequence

import numpy as np
from lxml import etree

from converters.checks import check_number
from converters.errors import ConversionError
from converters.geometry import cumulative_length, point_in_polygon, resample_normalised, simplify_keep
from converters.lanelet2 import Lanelet, LaneletMap
from converters.right_of_way import Prohibition, carry_right_of_way
from converters.sumo_home import sumo_binary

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


# --------------------------------------------------------------------------------------------
# pieces, nodes, edges


class _UnionFind:
    def __init__(self) -> None:
        self.parent: dict[object, object] = {}

    def find(self, x: object) -> object:
        self.parent.setdefault(x, x)
        root = x
        while self.parent[root] != root:
            root = self.parent[root]
        while self.parent[x] != root:
            self.parent[x], x = root, self.parent[x]
        return root

    def union(self, a: object, b: object) -> None:
        ra, rb = self.find(a), self.find(b)
        if ra != rb:
            self.parent[rb] = ra


@dataclass
class Piece:
    unit: int
    index: int  # position within the unit's piece list
    first: int  # first sample (inclusive)
    last: int  # last sample (inclusive)
    junction: bool
    edge_id: str = ""


@dataclass
class NetworkBuild:
    """Everything produced for netconvert, kept for diagnostics and tests."""

    units: list[Unit]
    where: dict[int, tuple[int, int]]
    pieces: list[list[Piece]]
    node_of: dict[object, str]
    edges: dict[str, dict]
    connections: list[dict]
    nodes: dict[str, dict]
    right_of_way: list[dict]
    successors: dict[int, list[int]]
    #: netconvert prohibitions written where the edge priorities do not carry the map's right of way
    #: (see :mod:`converters.right_of_way`)
    prohibitions: tuple[Prohibition, ...] = ()
    #: one line per right_of_way pair that SUMO does not apply as the map says, or that no link follows
    right_of_way_warnings: list[str] = field(default_factory=list)


def _split_road(u: Unit, first: int, last: int, cfg: NetworkConfig) -> list[tuple[int, int]]:
    """Split a road run where any lane's width varies by more than ``width_tolerance``."""
    out = []
    start = first
    lo = u.widths[:, start].copy()
    hi = lo.copy()
    for i in range(first + 1, last + 1):
        w = u.widths[:, i]
        nlo, nhi = np.minimum(lo, w), np.maximum(hi, w)
        if np.any(nhi - nlo > cfg.width_tolerance) and u.s[i] - u.s[start] >= cfg.min_width_piece and u.s[last] - u.s[i] >= cfg.min_width_piece:
            out.append((start, i))
            start = i
            lo, hi = w.copy(), w.copy()
        else:
            lo, hi = nlo, nhi
    out.append((start, last))
    return out


def _make_pieces(units: list[Unit], cfg: NetworkConfig, cuts: dict[int, set[int]] | None = None) -> list[list[Piece]]:
    """Junction runs and road pieces of every unit; road runs are also cut at the samples in ``cuts``
    (unit -> samples: where traffic turned round mid-road, see :class:`MidRoadTurn`)."""
    pieces: list[list[Piece]] = []
    for ui, u in enumerate(units):
        lst: list[Piece] = []
        for first, last, val in _runs(u.mark):
            if val:
                lst.append(Piece(ui, len(lst), first, last, True))
            else:
                # road pieces share their boundary samples with neighbouring junction runs
                a = first - 1 if first > 0 else first
                b = last + 1 if last < len(u.s) - 1 else last
                for p0, p1 in _split_road(u, a, b, cfg):
                    at = sorted(c for c in (cuts or {}).get(ui, ()) if p0 < c < p1)
                    for q0, q1 in zip([p0] + at, at + [p1]):
                        lst.append(Piece(ui, len(lst), q0, q1, False))
        pieces.append(lst)
    return pieces


def _join_cuts(pieces: list[list[Piece]], joins: Sequence[tuple[int, int, int, int]], uf: "_UnionFind") -> list[tuple[int, int, int, int]]:
    """Make the road-piece boundaries at two cut samples one node; returns the joins that took effect as
    (unit a, piece of a ending there, unit b, piece of b starting there)."""
    out = []
    for ua, sa, ub, sb in joins:
        pa = next((p for p in pieces[ua] if not p.junction and p.last == sa and p.index + 1 < len(pieces[ua])
                   and not pieces[ua][p.index + 1].junction), None)
        pb = next((p for p in pieces[ub] if not p.junction and p.last == sb and p.index + 1 < len(pieces[ub])
                   and not pieces[ub][p.index + 1].junction), None)
        if pa is None or pb is None:
            continue
        uf.union(("S", ua, pa.index), ("S", ub, pb.index))
        out.append((ua, pa.index, ub, pb.index + 1))
    return out


def _assign_nodes(
    m: LaneletMap, units: list[Unit], where: dict[int, tuple[int, int]], pieces: list[list[Piece]],
    overlaps: list[tuple[int, int, int, int]], succ: dict[int, list[int]],
) -> tuple[_UnionFind, dict[tuple[int, int], int]]:
    """Union-find over junction runs and cross-sections; returns it and (unit, sample) -> piece index of junction runs."""
    uf = _UnionFind()
    jpiece: dict[tuple[int, int], int] = {}
    for ui, lst in enumerate(pieces):
        for p in lst:
            if p.junction:
                for i in range(p.first, p.last + 1):
                    jpiece[(ui, i)] = p.index
    for ui, u in enumerate(units):
        lst = pieces[ui]
        start_key = ("X", m.lanelets[u.lanelets[0]].start_nodes)
        end_key = ("X", m.lanelets[u.lanelets[0]].end_nodes)
        for lid in u.lanelets[1:]:
            uf.union(start_key, ("X", m.lanelets[lid].start_nodes))
            uf.union(end_key, ("X", m.lanelets[lid].end_nodes))
        if lst[0].junction:
            uf.union(("J", ui, 0), start_key)
        if lst[-1].junction:
            uf.union(("J", ui, lst[-1].index), end_key)
        for p in lst:
            uf.find(("J", ui, p.index) if p.junction else ("S", ui, p.index))
    for lid, ss in succ.items():
        for s in ss:
            uf.union(("X", m.lanelets[lid].end_nodes), ("X", m.lanelets[s].start_nodes))
    for a, i, b, j in overlaps:
        pa, pb = jpiece.get((a, i)), jpiece.get((b, j))
        if pa is not None and pb is not None:
            uf.union(("J", a, pa), ("J", b, pb))
    return uf, jpiece


def _piece_keys(m: LaneletMap, units: list[Unit], pieces: list[list[Piece]], p: Piece) -> tuple[object, object]:
    """Union-find keys of a road piece's start and end."""
    u = units[p.unit]
    lst = pieces[p.unit]
    if p.index == 0:
        start = ("X", m.lanelets[u.lanelets[0]].start_nodes)
    else:
        prev = lst[p.index - 1]
        start = ("J", p.unit, prev.index) if prev.junction else ("S", p.unit, prev.index)
    if p.index == len(lst) - 1:
        end = ("X", m.lanelets[u.lanelets[0]].end_nodes)
    else:
        nxt = lst[p.index + 1]
        end = ("J", p.unit, nxt.index) if nxt.junction else ("S", p.unit, p.index)
    return start, end


def lane_length_tolerance(length: float) -> float:
    """How far a lane's ``length`` may be from its shape's: max(0.5 m, 5 %)."""
    return max(0.5, 0.05 * length)


def _lanes_off_length(net_path: Path) -> set[int]:
    """Lanelets of the compiled net's multi-lane edges where a lane's ``length`` (SUMO gives every lane
    of an edge the same) is off its shape's length by more than :func:`lane_length_tolerance`."""
    out: set[int] = set()
    for e in etree.parse(str(net_path)).getroot().iterfind("edge"):
        lanes = e.findall("lane")
        if e.get("function", "normal") != "normal" or len(lanes) < 2:
            continue
        for ln in lanes:
            pts = np.array([[float(v) for v in q.split(",")[:2]] for q in ln.get("shape").split()])
            own = float(cumulative_length(pts)[-1])
            if abs(own - float(ln.get("length"))) > lane_length_tolerance(own):
                out.update(int(prm.get("value")) for x in lanes for prm in x.iterfind("param")
                           if prm.get("key") == "lanelet")
                break
    return out


#: Stretches of units (unit id -> (from, to) metres along the unit) that become junction: where recorded
#: streams part or meet inside one lanelet (:func:`converters.traffic_lanes.stream_partings`).
JunctionStretches = Mapping[str, Sequence[tuple[float, float]]]


def build_network_plan(m: LaneletMap, cfg: NetworkConfig = NetworkConfig(), apart: frozenset[int] = frozenset(),
                       turns: Sequence[MidRoadTurn] = (), stretches: JunctionStretches | None = None) -> NetworkBuild:
    """Compute units, junction runs, edges, nodes and connections (no I/O); lanelets in ``apart`` are
    not bundled with their neighbours; ``turns`` cut roads and join them where traffic turned mid-road;
    ``stretches`` of units become junction."""
    return _plan(m, cfg, apart, turns, stretches)


def _plan(m: LaneletMap, cfg: NetworkConfig, apart: frozenset[int], turns: Sequence["MidRoadTurn"] = (),
          stretches: JunctionStretches | None = None) -> NetworkBuild:
    succ = lanelet_successors(m, cfg.successor_tolerance)
    units, where = build_units(m, cfg, apart)
    related: set[tuple[int, int]] = set()
    for lid, ss in succ.items():
        for s in ss:
            a, b = where[lid][0], where[s][0]
            related.add((a, b))
            related.add((b, a))
    overlaps = find_overlaps(units, related, cfg)
    for a, i, b, j in overlaps:
        units[a].mark[i] = True
        units[b].mark[j] = True
    for u in units:
        for lo, hi in (stretches or {}).get(u.id, ()):
            free = ~u.mark
            u.mark |= (u.s >= lo - 1e-9) & (u.s <= hi + 1e-9)
            # the road left beside a stretch (min_road_piece of it) stays road: not padded over, and not
            # joined into a junction by join_short_roads, which would merge two junctions through it
            if lo > u.s[0] + 1e-9:
                u.forced_road |= free & (u.s >= lo - cfg.min_road_piece - 1e-9) & (u.s < lo - 1e-9)
            if hi < u.s[-1] - 1e-9:
                u.forced_road |= free & (u.s > hi + 1e-9) & (u.s <= hi + cfg.min_road_piece + 1e-9)
        _pad_and_close(u, cfg)
    cuts: dict[int, set[int]] = defaultdict(set)
    joins: list[tuple[int, int, int, int]] = []
    for t in turns:  # mid-road turns: both roads cut where the traffic turned, at one node
        if t.from_lanelet not in where or t.to_lanelet not in where:
            continue
        ua, ub = where[t.from_lanelet][0], where[t.to_lanelet][0]
        sa = int(round(t.from_t * (len(units[ua].s) - 1)))
        sb = int(round(t.to_t * (len(units[ub].s) - 1)))
        if ua == ub or units[ua].mark[sa] or units[ub].mark[sb]:
            continue
        cuts[ua].add(sa)
        cuts[ub].add(sb)
        joins.append((ua, sa, ub, sb))

    for _ in range(4):  # grow junctions until every right-of-way element meets at one junction
        pieces = _make_pieces(units, cfg, cuts)
        uf, jpiece = _assign_nodes(m, units, where, pieces, overlaps, succ)
        _join_cuts(pieces, joins, uf)
        changed = _enforce_right_of_way(m, units, where, pieces, uf, succ, cfg)
        if not changed:
            break
    pieces = _make_pieces(units, cfg, cuts)
    uf, jpiece = _assign_nodes(m, units, where, pieces, overlaps, succ)
    done = _join_cuts(pieces, joins, uf)
    # self-loops (a road piece starting and ending at one junction) become part of that junction, and so
    # do road pieces shorter than join_short_roads between two junctions
    for _ in range(3 if cfg.join_short_roads <= 0 else 8):
        loop = False
        for ui, lst in enumerate(pieces):
            for p in lst:
                if not p.junction:
                    a, b = _piece_keys(m, units, pieces, p)
                    ra, rb = uf.find(a), uf.find(b)
                    short = (units[ui].s[p.last] - units[ui].s[p.first] < cfg.join_short_roads
                             and not units[ui].forced_road[p.first : p.last + 1].any())
                    if (ra == rb or short) and _is_junction_root(ra, uf, pieces) and _is_junction_root(rb, uf, pieces):
                        units[ui].mark[p.first : p.last + 1] = True
                        loop = True
        if not loop:
            break
        pieces = _make_pieces(units, cfg, cuts)
        uf, jpiece = _assign_nodes(m, units, where, pieces, overlaps, succ)
        done = _join_cuts(pieces, joins, uf)
    build = _emit(m, units, where, pieces, uf, succ, cfg.junction_lane_changes)
    if turns:
        by_piece = {(e["unit"], e["piece"]): eid for eid, e in build.edges.items()}
        wanted = {(where[t.from_lanelet][0], where[t.to_lanelet][0]): t for t in turns
                  if t.from_lanelet in where and t.to_lanelet in where}
        extra = []
        for ua, ka, ub, kb in done:
            t = wanted.get((ua, ub))
            if t is not None and (ua, ka) in by_piece and (ub, kb) in by_piece:
                extra.append(InferredConnection(by_piece[(ua, ka)], where[t.from_lanelet][1], by_piece[(ub, kb)],
                                                where[t.to_lanelet][1], t.xy))
        add_inferred_connections(build, extra)
        for ic in extra:  # the joined node spans both roads: a junction with its own shape
            build.nodes[build.edges[ic.from_edge]["to"]]["kind"] = "junction"
    return build


def _road_ends(units: list[Unit], pieces: list[list[Piece]], m: LaneletMap, uf: _UnionFind, ui: int) -> list[tuple[Piece, object]]:
    """(road piece, root of its end node) for every road piece of unit ``ui``."""
    out = []
    for p in pieces[ui]:
        if not p.junction:
            _, end = _piece_keys(m, units, pieces, p)
            out.append((p, uf.find(end)))
    return out


def _enforce_right_of_way(
    m: LaneletMap, units: list[Unit], where: dict[int, tuple[int, int]], pieces: list[list[Piece]],
    uf: _UnionFind, succ: dict[int, list[int]], cfg: NetworkConfig,
) -> bool:
    """Grow junction runs so that, where the geometry allows, a road piece of the yield lanelet and
    one of the priority lanelet of each element end in one common junction. Returns whether marks
    changed. (Which junction finally carries each element is decided on the connections, in
    :func:`_assign_right_of_way`.)"""
    changed = False
    for row in m.right_of_way:
        if not row.yield_ or not row.priority:
            continue
        met = False
        for y in row.yield_:
            for pr in row.priority:
                ends_p = {root for _, root in _road_ends(units, pieces, m, uf, where[pr][0])}
                met = met or any(root in ends_p and _is_junction_root(root, uf, pieces)
                                 for _, root in _road_ends(units, pieces, m, uf, where[y][0]))
        if not met:
            changed |= _grow_towards_meeting(m, units, where, succ, row.yield_[0], row.priority[0], cfg)
    return changed


def _is_junction_root(root: object, uf: _UnionFind, pieces: list[list[Piece]]) -> bool:
    for ui, lst in enumerate(pieces):
        for p in lst:
            if p.junction and uf.find(("J", ui, p.index)) == root:
                return True
    return False


def _downstream(succ: dict[int, list[int]], start: int, depth: int) -> dict[int, list[int]]:
    """Lanelets reachable from ``start`` within ``depth`` successor steps -> the path (excl. start)."""
    paths = {start: []}
    frontier = [start]
    for _ in range(depth):
        nxt = []
        for x in frontier:
            for s in succ.get(x, []):
                if s not in paths:
                    paths[s] = paths[x] + [s]
                    nxt.append(s)
        frontier = nxt
    return paths


def _grow_towards_meeting(
    m: LaneletMap, units: list[Unit], where: dict[int, tuple[int, int]], succ: dict[int, list[int]],
    y: int, p: int, cfg: NetworkConfig,
) -> bool:
    """Mark the lanelets between the yield/priority lanelets and their meeting point as junction.

    The meeting point is the first lanelet reached from both (a merge) or the first pair of lanelets
    downstream of each that overlap. The yield and priority lanelets keep a road piece at their start.
    """
    dy, dp = _downstream(succ, y, 3), _downstream(succ, p, 3)
    best = None
    common = set(dy) & set(dp)
    for c in common:
        if c in (y, p):
            continue
        cost = len(dy[c]) + len(dp[c])
        if best is None or cost < best[0]:
            best = (cost, dy[c][:-1], dp[c][:-1])
    if best is None:
        for a in dy:
            for b in dp:
                ua, ub = units[where[a][0]], units[where[b][0]]
                if ua.mark.any() and ub.mark.any():
                    cost = len(dy[a]) + len(dp[b])
                    if best is None or cost < best[0]:
                        best = (cost, dy[a], dp[b])
    if best is None:
        return False
    changed = False
    for lid in best[1] + best[2]:
        u = units[where[lid][0]]
        if lid in (y, p):
            continue
        if not u.mark.all():
            u.mark[:] = True
            changed = True
    for lid in (y, p):
        u = units[where[lid][0]]
        # the tail of the yield/priority lanelet belongs to the junction, its start stays road
        keep = max(cfg.min_road_piece, 0.25 * u.length)
        n_keep = int(np.searchsorted(u.s, keep))
        tail = np.zeros_like(u.mark)
        tail[n_keep:] = u.mark[n_keep:] | (u.s[n_keep:] >= u.length - cfg.junction_pad)
        if u.mark[:n_keep].any() or not u.forced_road[:n_keep].all():
            u.mark[:n_keep] = False
            u.forced_road[:n_keep] = True
            changed = True
        if (tail & ~u.mark).any():
            u.mark |= tail
            changed = True
    return changed


def _emit(
    m: LaneletMap, units: list[Unit], where: dict[int, tuple[int, int]], pieces: list[list[Piece]],
    uf: _UnionFind, succ: dict[int, list[int]], junction_lane_changes: bool = True,
) -> NetworkBuild:
    # node ids
    node_of: dict[object, str] = {}
    node_pts: dict[str, list[np.ndarray]] = defaultdict(list)
    node_kind: dict[str, str] = {}

    def node_id(key: object) -> str:
        root = uf.find(key)
        if root not in node_of:
            node_of[root] = f"n{len(node_of)}"
        return node_of[root]

    for ui, lst in enumerate(pieces):
        for p in lst:
            if p.junction:
                nid = node_id(("J", ui, p.index))
                u = units[ui]
                node_pts[nid].append(np.concatenate([u.lefts[:, p.first : p.last + 1].reshape(-1, 2),
                                                     u.rights[:, p.first : p.last + 1].reshape(-1, 2)]))
                node_kind[nid] = "junction"
    edges: dict[str, dict] = {}
    for ui, lst in enumerate(pieces):
        u = units[ui]
        roads = [p for p in lst if not p.junction]
        for k, p in enumerate(roads):
            p.edge_id = u.id if len(roads) == 1 else f"{u.id}#{k}"
            a, b = _piece_keys(m, units, pieces, p)
            fr, to = node_id(a), node_id(b)
            sl = slice(p.first, p.last + 1)
            for nid, idx in ((fr, p.first), (to, p.last)):
                node_pts[nid].append(np.concatenate([u.lefts[:, idx], u.rights[:, idx]]).reshape(-1, 2))
                node_kind.setdefault(nid, "simple")
            lanes = []
            for k_lane, lid in enumerate(u.lanelets):
                lt = m.lanelets[lid]
                change_left = k_lane < len(u.lanelets) - 1 and lt.left.dashed
                change_right = k_lane > 0 and lt.right.dashed
                lanes.append({
                    "lanelet": lid,
                    "shape": simplify_keep(u.centres[k_lane, sl], 0.02),
                    "width": float(np.mean(u.widths[k_lane, sl])),
                    "speed": lt.speed_limit or DEFAULT_SPEED,
                    "change_left": change_left,
                    "change_right": change_right,
                })
            edges[p.edge_id] = {
                "from": fr, "to": to, "unit": ui, "piece": p.index,
                "shape": simplify_keep(u.middle[sl], 0.02), "lanes": lanes, "priority": 2,
                "speed": max(ln["speed"] for ln in lanes),
            }
    # connections: follow lanelet successors through junction runs
    connections = []
    for ui, lst in enumerate(pieces):
        u = units[ui]
        for p in lst:
            if p.junction:
                continue
            for k_lane, lid in enumerate(u.lanelets):
                for to_piece, to_lane, pts, via in _trace(m, units, where, pieces, succ, ui, p.index, lid, k_lane):
                    start = u.centres[k_lane, p.last]
                    end = units[to_piece.unit].centres[to_lane, to_piece.first]
                    internal = bool(pts)
                    if not pts and p.index == len(lst) - 1 and to_piece.index == 0:
                        tail = u.centres[k_lane, max(p.first, p.last - 4)]
                        if _is_u_turn(start - tail, units[to_piece.unit].centres[to_lane, min(to_piece.last, to_piece.first + 4)] - end):
                            pts, internal = [_u_turn(start, end, start - tail)], True
                    shape = np.vstack([start[None, :]] + pts + [end[None, :]])
                    connections.append({"from": p.edge_id, "fromLane": k_lane, "to": to_piece.edge_id,
                                        "toLane": to_lane, "shape": simplify_keep(shape, 0.02), "internal": internal,
                                        "from_lanelet": lid, "via": via, "node": edges[p.edge_id]["to"]})
    if junction_lane_changes:
        connections += _lane_change_passages(m, edges, connections)
    row_out = _assign_right_of_way(m, edges, connections)
    nodes: dict[str, dict] = {}
    for nid, pts_list in node_pts.items():
        pts = np.concatenate(pts_list)
        centre = pts.mean(axis=0)
        nodes[nid] = {"x": float(centre[0]), "y": float(centre[1]), "kind": node_kind[nid], "points": pts}
    return NetworkBuild(units, where, pieces, node_of, edges, connections, nodes, row_out, succ)


#: How far a dead-end U-turn reaches beyond the end of its lanelets (m): its internal lane stays within
#: 1 m of them, where netconvert's own U-turn bulges 1.3-2.7 m out.
U_TURN_BULGE = 0.8


def _is_u_turn(d_in: np.ndarray, d_out: np.ndarray) -> bool:
    """Whether leaving along ``d_in`` and going on along ``d_out`` is a U-turn (opposite directions)."""
    n_in, n_out = float(np.hypot(*d_in)), float(np.hypot(*d_out))
    return n_in > 1e-6 and n_out > 1e-6 and float(np.dot(d_in, d_out)) / (n_in * n_out) < -0.7


def _u_turn(start: np.ndarray, end: np.ndarray, heading: np.ndarray, n: int = 9) -> np.ndarray:
    """Inner points of a flat half ellipse from ``start`` to ``end`` (a dead-end U-turn) that reaches
    ``U_TURN_BULGE`` beyond them along ``heading``."""
    across = end - start
    half = float(np.hypot(*across)) / 2.0
    e = across / max(2.0 * half, 1e-9)
    d = heading / max(float(np.hypot(*heading)), 1e-9)
    mid = (start + end) / 2.0
    th = np.linspace(0.0, np.pi, n)[1:-1]
    return mid - half * np.cos(th)[:, None] * e + U_TURN_BULGE * np.sin(th)[:, None] * d


def _lane_change_passages(m: LaneletMap, edges: dict[str, dict], connections: list[dict]) -> list[dict]:
    """Lane changes inside junctions: where a junction passage into lane k of a road runs beside a
    lanelet across a passable line (virtual or dashed), and that lanelet's own passage ends in lane
    k +- 1 of the same road, the passage also reaches lane k +- 1 (unless a connection exists). Its
    shape is the passage's, moved sideways onto that lane with a smooth blend along its length;
    right of way follows the original (same incoming edge and lanelets passed)."""
    by_bound: dict[int, list[int]] = defaultdict(list)  # boundary way -> lanelets it bounds
    for lid, ll in m.lanelets.items():
        for way in (ll.left, ll.right):
            if way.virtual or way.dashed:
                by_bound[way.id].append(lid)
    beside: dict[int, set[int]] = defaultdict(set)  # lanelet -> lanelets across a passable line
    for lids in by_bound.values():
        for a in lids:
            beside[a].update(b for b in lids if b != a)
    ends_in: dict[tuple[str, int], set[int]] = defaultdict(set)  # (road, lane) -> lanelets of passages into it
    for c in connections:
        if c["internal"]:
            ends_in[(c["to"], c["toLane"])].update(c["via"])
    have = {(c["from"], c["fromLane"], c["to"], c["toLane"]) for c in connections}
    extra = []
    for c in connections:
        if not c["internal"]:
            continue
        lanes = edges[c["to"]]["lanes"]
        k = c["toLane"]
        near = set().union(*(beside[v] for v in c["via"]))
        for k2 in (k - 1, k + 1):
            key = (c["from"], c["fromLane"], c["to"], k2)
            if not 0 <= k2 < len(lanes) or key in have or not near & ends_in[(c["to"], k2)]:
                continue
            have.add(key)
            shape = np.asarray(c["shape"], float)
            s = cumulative_length(shape)
            u = s / s[-1] if s[-1] > 0 else np.ones_like(s)
            w = u * u * (3.0 - 2.0 * u)  # smoothstep: leaves along the passage, arrives on the new lane
            shift = np.asarray(lanes[k2]["shape"][0], float) - np.asarray(lanes[k]["shape"][0], float)
            extra.append({**c, "toLane": k2, "shape": simplify_keep(shape + w[:, None] * shift, 0.02)})
    return extra


def _trace(
    m: LaneletMap, units: list[Unit], where: dict[int, tuple[int, int]], pieces: list[list[Piece]],
    succ: dict[int, list[int]], ui: int, index: int, lid: int, k_lane: int, depth: int = 0,
) -> Iterable[tuple[Piece, int, list[np.ndarray], list[int]]]:
    """From the end of piece ``index`` of unit ``ui`` along lanelet ``lid``: reachable road pieces.

    Yields (road piece, lane index, centre-line points inside the junction, lanelets traversed there).
    """
    if depth > 12:
        return
    lst = pieces[ui]
    if index + 1 < len(lst):
        nxt = lst[index + 1]
        if not nxt.junction:
            yield nxt, k_lane, [], []
            return
        pts = units[ui].centres[k_lane, nxt.first + 1 : nxt.last + 1]
        for piece, lane, rest, via in _trace(m, units, where, pieces, succ, ui, nxt.index, lid, k_lane, depth + 1):
            yield piece, lane, [pts] + rest, _dedup([lid] + via)
        return
    for s in succ.get(lid, []):
        vi, k2 = where[s]
        first = pieces[vi][0]
        if not first.junction:
            yield first, k2, [], []
            continue
        pts = units[vi].centres[k2, first.first : first.last + 1]
        for piece, lane, rest, via in _trace(m, units, where, pieces, succ, vi, first.index, s, k2, depth + 1):
            yield piece, lane, [pts] + rest, _dedup([s] + via)


def _dedup(xs: list[int]) -> list[int]:
    out: list[int] = []
    for x in xs:
        if not out or out[-1] != x:
            out.append(x)
    return out


def _assign_right_of_way(m: LaneletMap, edges: dict[str, dict], connections: list[dict]) -> list[dict]:
    """Give each right_of_way element its junction and make the yielding connections minor there.

    A connection *follows* a lanelet when its lane carries it or its junction passage runs through it.
    The element's junction is the one where a connection following the yield lanelet and one following
    the priority lanelet meet; their incoming edges get low and high priority (netconvert's
    ``rightOfWay="edgePriority"``). ``lane_level`` says whether both incoming lanes carry the lanelets.
    """
    by_node: dict[str, list[dict]] = defaultdict(list)
    for c in connections:
        by_node[c["node"]].append(c)

    def follows(c: dict, lid: int) -> bool:
        return c["from_lanelet"] == lid or lid in c["via"]

    out = []
    low: set[str] = set()
    high: set[str] = set()
    for row in m.right_of_way:
        best = None
        for node, cs in by_node.items():
            ys = [c for c in cs if any(follows(c, y) for y in row.yield_)]
            ps = [c for c in cs if any(follows(c, p) for p in row.priority)]
            ys = [c for c in ys if not any(c is q for q in ps)]
            if not ys or not ps:
                continue
            lane_level = any(c["from_lanelet"] in row.yield_ for c in ys) and any(c["from_lanelet"] in row.priority for c in ps)
            score = (lane_level, -sum(len(c["via"]) for c in ys + ps))
            if best is None or score > best[0]:
                best = (score, node, ys, ps, lane_level)
        rec = {"id": row.id, "yield": list(row.yield_), "priority": list(row.priority), "junction": None,
               "yield_edges": [], "priority_edges": [], "lane_level": False}
        if best is not None:
            _, node, ys, ps, lane_level = best
            rec.update(junction=node, lane_level=lane_level,
                       yield_edges=sorted({c["from"] for c in ys}), priority_edges=sorted({c["from"] for c in ps}))
            low.update(rec["yield_edges"])
            high.update(rec["priority_edges"])
        out.append(rec)
    # priorities as levels of the "yields to" order, so chains (a yields to b, b yields to c) hold too
    yields_to: dict[str, set[str]] = defaultdict(set)
    for rec in out:
        for y in rec["yield_edges"]:
            yields_to[y].update(p for p in rec["priority_edges"] if p != y)
    rank: dict[str, int] = {}

    def depth(e: str, stack: frozenset[str] = frozenset()) -> int:
        """Longest chain of edges yielding to ``e`` (cycles are cut)."""
        if e in rank:
            return rank[e]
        below = [y for y, ps in yields_to.items() if e in ps and y not in stack]
        rank[e] = 1 + max((depth(y, stack | {e}) for y in below), default=-1)
        return rank[e]

    for eid in sorted(low | high):  # sorted: where the order has cycles, the cut is the same every run
        r = depth(eid)
        edges[eid]["priority"] = 1 if (r == 0 and eid in low) else 2 + r
    return out


# --------------------------------------------------------------------------------------------
# plain XML + netconvert


def _fmt_shape(xy: np.ndarray) -> str:
    return " ".join(f"{x:.3f},{y:.3f}" for x, y in xy)


def _hull(points: np.ndarray) -> np.ndarray:
    """Convex hull (monotone chain) of (n, 2) points, counter-clockwise."""
    pts = np.unique(np.round(points, 3), axis=0)
    if len(pts) < 3:
        return pts
    pts = pts[np.lexsort((pts[:, 1], pts[:, 0]))]

    def cross(o, a, b):
        return (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0])

    lower: list = []
    for p in pts:
        while len(lower) >= 2 and cross(lower[-2], lower[-1], p) <= 0:
            lower.pop()
        lower.append(p)
    upper: list = []
    for p in pts[::-1]:
        while len(upper) >= 2 and cross(upper[-2], upper[-1], p) <= 0:
            upper.pop()
        upper.append(p)
    return np.array(lower[:-1] + upper[:-1])


def write_plain_xml(build: NetworkBuild, prefix: Path, prohibitions: Sequence[Prohibition] = ()) -> dict[str, Path]:
    """Write ``prefix.nod.xml``, ``.edg.xml``, ``.con.xml`` (with ``prohibitions`` as ``<prohibition>``
    elements after the connections); returns the paths."""
    nod = etree.Element("nodes")
    for nid, n in build.nodes.items():
        attrs = {"id": nid, "x": f"{n['x']:.3f}", "y": f"{n['y']:.3f}", "type": "priority"}
        if n["kind"] == "junction":
            attrs["shape"] = _fmt_shape(_hull(n["points"]))
            attrs["rightOfWay"] = "edgePriority"
        else:
            c = np.array([n["x"], n["y"]])
            sq = c + 0.3 * np.array([[-1, -1], [1, -1], [1, 1], [-1, 1]])
            attrs["shape"] = _fmt_shape(sq)
        etree.SubElement(nod, "node", attrs)
    edg = etree.Element("edges")
    for eid, e in build.edges.items():
        el = etree.SubElement(edg, "edge", {
            "id": eid, "from": e["from"], "to": e["to"], "priority": str(e["priority"]),
            "numLanes": str(len(e["lanes"])), "speed": f"{e['speed']:.2f}", "spreadType": "center",
            "shape": _fmt_shape(e["shape"]),
        })
        for k, ln in enumerate(e["lanes"]):
            la = {"index": str(k), "width": f"{ln['width']:.2f}", "speed": f"{ln['speed']:.2f}"}
            if len(e["lanes"]) > 1:
                la["shape"] = _fmt_shape(ln["shape"])
                # permitted classes; an empty set does not survive netconvert, so a solid line lets
                # only emergency vehicles across
                la["changeLeft"] = "all" if ln["change_left"] else "emergency"
                la["changeRight"] = "all" if ln["change_right"] else "emergency"
            lane = etree.SubElement(el, "lane", la)
            etree.SubElement(lane, "param", {"key": "lanelet", "value": str(ln["lanelet"])})
        etree.SubElement(el, "param", {"key": "lanelets", "value": " ".join(str(ln["lanelet"]) for ln in e["lanes"])})
    con = etree.Element("connections")
    for c in build.connections:
        attrs = {"from": c["from"], "to": c["to"], "fromLane": str(c["fromLane"]), "toLane": str(c["toLane"])}
        if c["internal"]:
            attrs["shape"] = _fmt_shape(c["shape"])
        el = etree.SubElement(con, "connection", attrs)
        if c["via"]:
            etree.SubElement(el, "param", {"key": "via", "value": " ".join(str(v) for v in c["via"])})
    for pr in prohibitions:
        etree.SubElement(con, "prohibition", pr.attrs())
    paths = {"nod": prefix.with_suffix(".nod.xml"), "edg": prefix.with_suffix(".edg.xml"), "con": prefix.with_suffix(".con.xml")}
    for key, tree in (("nod", nod), ("edg", edg), ("con", con)):
        etree.ElementTree(tree).write(str(paths[key]), pretty_print=True, xml_declaration=True, encoding="UTF-8")
    return paths


NETCONVERT_OPTIONS = (
    "--offset.disable-normalization", "true",
    "--no-turnarounds", "true",
    "--junctions.corner-detail", "5",
    "--junctions.internal-link-detail", "20",
    "--default.junctions.radius", "0.1",
    "--junctions.limit-turn-speed", "-1",
    "--geometry.avoid-overlap", "false",
    "--check-lane-foes.all", "true",
    "--no-warnings", "false",
)


def run_netconvert(paths: dict[str, Path], net_path: Path) -> list[str]:
    """Compile plain XML into ``net_path``; returns netconvert's warnings, raises on errors."""
    cmd = [sumo_binary("netconvert"), "-n", str(paths["nod"]), "-e", str(paths["edg"]), "-x", str(paths["con"]),
           "-o", str(net_path), *NETCONVERT_OPTIONS]
    proc = subprocess.run(cmd, capture_output=True, text=True, env={**os.environ, "LC_ALL": "C"})
    text = proc.stdout + proc.stderr
    errors = [ln for ln in text.splitlines() if ln.startswith("Error")]
    if proc.returncode != 0 or errors:
        first = errors[0] if errors else text.strip().splitlines()[-1] if text.strip() else f"exit {proc.returncode}"
        raise ConversionError(f"netconvert failed on {paths['edg'].name}: {first}; report the map that triggers it")
    return [re.sub(r"\s+", " ", ln.strip()) for ln in text.splitlines() if ln.startswith("Warning")]


def _finish_net_file(build: NetworkBuild, net_path: Path) -> None:
    """Add ``<param key="via">`` (lanelets a connection passes inside its junction) to the net.xml;
    netconvert drops connection params from plain XML. Also drops netconvert's leading comment (its
    run time and the temporary input paths), so that a conversion is reproducible byte for byte and
    names no folder of the machine that ran it."""
    via = {(c["from"], c["to"], str(c["fromLane"]), str(c["toLane"])): c["via"] for c in build.connections if c["via"]}
    inferred = {(c["from"], c["to"], str(c["fromLane"]), str(c["toLane"])) for c in build.connections if c.get("inferred")}
    root = etree.parse(str(net_path)).getroot()
    for el in root.iterfind("connection"):
        key = (el.get("from"), el.get("to"), el.get("fromLane"), el.get("toLane"))
        if key in via:
            etree.SubElement(el, "param", {"key": "via", "value": " ".join(str(v) for v in via[key])})
        if key in inferred:
            etree.SubElement(el, "param", {"key": "inferred", "value": "traffic"})
    _own_internal_lengths(root)
    # the root alone: the comment before it is left out
    net_path.write_bytes(etree.tostring(root, xml_declaration=True, encoding="UTF-8") + b"\n")


@dataclass(frozen=True)
class MidRoadTurn:
    """Recorded traffic turned from lanelet ``from_lanelet`` (at normalised position ``from_t`` of its
    unit) onto ``to_lanelet`` (at ``to_t``) in the middle of both, e.g. a U-turn across a two-way road.
    Both roads are cut there at one node and a connection inferred from traffic added between them;
    ``xy`` are the recorded points of the turn."""

    from_lanelet: int
    from_t: float
    to_lanelet: int
    to_t: float
    xy: np.ndarray = field(repr=False, compare=False)


@dataclass(frozen=True)
class InferredConnection:
    """A connection the map lacks, inferred from recorded traffic: a vehicle left lane ``from_lane`` of
    ``from_edge`` at its end and entered ``to_lane`` of ``to_edge`` at its start through one junction.
    ``xy`` are its recorded points in between (the internal lane's shape runs through them)."""

    from_edge: str
    from_lane: int
    to_edge: str
    to_lane: int
    xy: np.ndarray = field(repr=False, compare=False)


def add_inferred_connections(build: NetworkBuild, inferred: Sequence[InferredConnection]) -> list[dict]:
    """Append ``inferred`` to the plan's connections (each once; both edges must meet at one junction);
    returns the records for the manifest (``junction`` is the SUMO node)."""
    have = {(c["from"], c["fromLane"], c["to"], c["toLane"]) for c in build.connections}
    out = []
    for ic in inferred:
        key = (ic.from_edge, ic.from_lane, ic.to_edge, ic.to_lane)
        a, b = build.edges.get(ic.from_edge), build.edges.get(ic.to_edge)
        if key in have or a is None or b is None or a["to"] != b["from"]:
            continue
        if not (0 <= ic.from_lane < len(a["lanes"]) and 0 <= ic.to_lane < len(b["lanes"])):
            continue
        have.add(key)
        start = np.asarray(a["lanes"][ic.from_lane]["shape"], float)[-1]
        end = np.asarray(b["lanes"][ic.to_lane]["shape"], float)[0]
        shape = np.vstack([start[None, :], np.asarray(ic.xy, float).reshape(-1, 2), end[None, :]])
        build.connections.append({"from": ic.from_edge, "fromLane": ic.from_lane, "to": ic.to_edge,
                                  "toLane": ic.to_lane, "shape": simplify_keep(shape, 0.05), "internal": True,
                                  "from_lanelet": a["lanes"][ic.from_lane]["lanelet"], "via": [], "node": a["to"],
                                  "inferred": True})
        out.append({"from": ic.from_edge, "fromLane": ic.from_lane, "to": ic.to_edge, "toLane": ic.to_lane,
                    "junction": a["to"]})
    return out


def _own_internal_lengths(root: etree._Element) -> None:
    """netconvert puts straight junction passages from one edge to the same next edge on one internal
    edge and gives all its lanes their average length, however different their shapes (a passage drawn
    out through a neighbouring lanelet and back). SUMO moves vehicles by ``length``, so each internal
    lane of such an edge gets its own shape's length (lane changes never happen inside a junction)."""
    for e in root.iterfind("edge"):
        if e.get("function") != "internal":
            continue
        lanes = e.findall("lane")
        if len(lanes) < 2:
            continue
        for ln in lanes:
            pts = np.array([[float(v) for v in p.split(",")[:2]] for p in ln.get("shape").split()])
            own = float(cumulative_length(pts)[-1]) if len(pts) > 1 else 0.0
            if abs(own - float(ln.get("length"))) > 0.01:
                ln.set("length", f"{max(own, 0.1):.2f}")


def build_network(m: LaneletMap, net_path: Path, cfg: NetworkConfig = NetworkConfig(), keep_plain: bool = False,
                  inferred: Sequence[InferredConnection] = (), lanes: "Callable[[NetworkBuild], None] | None" = None,
                  turns: Sequence[MidRoadTurn] = (), stretches: JunctionStretches | None = None
                  ) -> tuple[NetworkBuild, list[str]]:
    """Plan, write plain XML next to ``net_path`` and compile; returns the plan and netconvert's warnings.
    ``inferred`` connections (from recorded traffic) are added where both edges meet at one junction;
    they carry ``<param key="inferred" value="traffic"/>`` in the net. ``lanes`` may move the plan's
    lane and passage shapes before it is written (the ``traffic`` lane geometry). Every right_of_way
    pair is then judged on the compiled request tables; where the edge priorities do not carry one, the
    plan is compiled again with explicit prohibitions (:func:`_carry_right_of_way`): the verdicts go to
    ``build.right_of_way`` (``pairs``, ``explicit``, ``prohibitions``), what cannot be carried to
    ``build.right_of_way_warnings``."""
    apart: frozenset[int] = frozenset()
    prefix = net_path.parent / (net_path.name.removesuffix(".net.xml") + ".plain")

    def compile_net(prohibitions: Sequence[Prohibition] = ()) -> list[str]:
        paths = write_plain_xml(build, prefix, prohibitions)
        try:
            return run_netconvert(paths, net_path)
        finally:
            if not keep_plain:
                for p in paths.values():
                    p.unlink(missing_ok=True)

    for _ in range(4):  # same-direction neighbours too different in length for one edge: plan them apart
        build = build_network_plan(m, cfg, apart, turns, stretches)
        add_inferred_connections(build, inferred)
        if lanes is not None:
            lanes(build)
        warnings = compile_net()
        more = _lanes_off_length(net_path) - apart
        if not more:
            break
        apart = apart | more
    _finish_net_file(build, net_path)
    if m.right_of_way:
        warnings = _carry_right_of_way(m, build, net_path, compile_net, warnings)
    return build, warnings


def _carry_right_of_way(m: LaneletMap, build: NetworkBuild, net_path: Path,
                        compile_net: Callable[[Sequence[Prohibition]], list[str]], warnings: list[str]) -> list[str]:
    """Judge the compiled net's right of way from its request tables and, where the edge priorities do
    not carry a pair, compile it again with explicit prohibitions (:func:`converters.right_of_way.
    carry_right_of_way`); records the verdicts on ``build.right_of_way`` and returns netconvert's
    warnings of the last compilation."""
    last = [warnings]

    def again(prohibitions: Sequence[Prohibition]) -> None:
        last[0] = compile_net(prohibitions)
        _finish_net_file(build, net_path)

    carried = carry_right_of_way(m, net_path, again)
    records = carried.element_records()
    for rec in build.right_of_way:
        rec.update(records.get(rec["id"], {"pairs": [], "explicit": [], "prohibitions": []}))
    build.prohibitions = carried.prohibitions
    build.right_of_way_warnings = list(carried.warnings)
    return last[0]
