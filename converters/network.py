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

from collections import defaultdict
from dataclasses import dataclass, field
from pathlib import Path
from typing import Callable, Iterable, Mapping, Sequence

import numpy as np
from lxml import etree

from converters.geometry import cumulative_length, simplify_keep
from converters.lanelet2 import LaneletMap
# the names of the moved sections are imported back: other modules and the tests import them from here
from converters.netxml import (
    NETCONVERT_OPTIONS, InferredConnection, MidRoadTurn, _finish_net_file, _own_internal_lengths, add_inferred_connections,
    run_netconvert, write_plain_xml,
)
from converters.passages import U_TURN_BULGE, _assign_right_of_way, _dedup, _is_u_turn, _lane_change_passages, _u_turn
from converters.request_table import HOLDS
from converters.right_of_way import Prohibition, carry_right_of_way
from converters.units import (
    DEFAULT_SPEED, NetworkConfig, Unit, _pad_and_close, _runs, _sample_unit, build_units, dead_end_turnarounds,
    find_overlaps, lanelet_successors,
)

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
    #: lanelets whose short road pieces ``join_short_roads`` made part of a junction
    short_joined: frozenset[int] = frozenset()
    #: lanelets kept as roads, against ``join_short_roads``, so that the junctions they joined stay
    #: apart and carry the right of way (:func:`build_network`; empty where none was needed)
    kept_roads: tuple[int, ...] = ()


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
                       turns: Sequence[MidRoadTurn] = (), stretches: JunctionStretches | None = None,
                       keep_roads: frozenset[int] = frozenset()) -> NetworkBuild:
    """Compute units, junction runs, edges, nodes and connections (no I/O); lanelets in ``apart`` are
    not bundled with their neighbours; ``turns`` cut roads and join them where traffic turned mid-road;
    ``stretches`` of units become junction; the road pieces of lanelets in ``keep_roads`` are never
    joined into a junction for being short (``join_short_roads``)."""
    return _plan(m, cfg, apart, turns, stretches, keep_roads)


def _plan(m: LaneletMap, cfg: NetworkConfig, apart: frozenset[int], turns: Sequence["MidRoadTurn"] = (),
          stretches: JunctionStretches | None = None, keep_roads: frozenset[int] = frozenset()) -> NetworkBuild:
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
    kept = {where[lid][0] for lid in keep_roads if lid in where}
    short_joined: set[int] = set()
    for _ in range(3 if cfg.join_short_roads <= 0 else 8):
        loop = False
        for ui, lst in enumerate(pieces):
            for p in lst:
                if not p.junction:
                    a, b = _piece_keys(m, units, pieces, p)
                    ra, rb = uf.find(a), uf.find(b)
                    short = (units[ui].s[p.last] - units[ui].s[p.first] < cfg.join_short_roads
                             and not units[ui].forced_road[p.first : p.last + 1].any() and ui not in kept)
                    if (ra == rb or short) and _is_junction_root(ra, uf, pieces) and _is_junction_root(rb, uf, pieces):
                        units[ui].mark[p.first : p.last + 1] = True
                        loop = True
                        if short:
                            short_joined.update(units[ui].lanelets)
        if not loop:
            break
        pieces = _make_pieces(units, cfg, cuts)
        uf, jpiece = _assign_nodes(m, units, where, pieces, overlaps, succ)
        done = _join_cuts(pieces, joins, uf)
    build = _emit(m, units, where, pieces, uf, succ, cfg.junction_lane_changes)
    build.short_joined = frozenset(short_joined)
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
    for stop in m.all_way_stops:
        for nid in _all_way_stop_nodes(stop.lanelets, where, pieces, edges, nodes, node_id):
            nodes[nid]["type"] = "allway_stop"
            nodes[nid].setdefault("all_way_stop", []).append(stop.id)
    return NetworkBuild(units, where, pieces, node_of, edges, connections, nodes, row_out, succ)


#: an all-way stop's junction lies at most this far (m) past a stop line whose own junction only
#: splits the approach (one incoming edge: nothing to stop for there)
ALL_WAY_STOP_REACH = 30.0


def _all_way_stop_nodes(lanelets: Sequence[int], where: dict[int, tuple[int, int]], pieces: list[list[Piece]],
                        edges: dict[str, dict], nodes: dict[str, dict], node_id: Callable[[object], str]) -> set[str]:
    """The junctions an all-way stop governs: where each of its ``lanelets`` (the approaches with a
    stop line) ends, or, where that junction only splits the approach (one incoming edge), the first
    junctions downstream where streams meet (two or more incoming edges), within
    :data:`ALL_WAY_STOP_REACH` of the stop line."""
    incoming: dict[str, set[str]] = defaultdict(set)
    outgoing: dict[str, list[str]] = defaultdict(list)
    for eid, e in edges.items():
        incoming[e["to"]].add(eid)
        outgoing[e["from"]].append(eid)

    def length(eid: str) -> float:
        return float(np.sum(np.hypot(*np.diff(edges[eid]["shape"], axis=0).T)))

    found: set[str] = set()
    for lid in lanelets:
        if lid not in where:
            continue
        ui = where[lid][0]
        last = pieces[ui][-1]
        start = node_id(("J", ui, last.index)) if last.junction else edges[last.edge_id]["to"]
        meeting: set[str] = set()
        frontier, seen = [(start, 0.0)], {start}
        while frontier:
            nid, dist = frontier.pop()
            if len(incoming[nid]) > 1 or nid == start and not outgoing[nid]:
                meeting.add(nid)
                continue
            for eid in outgoing[nid]:
                to, d = edges[eid]["to"], dist + length(eid)
                if d <= ALL_WAY_STOP_REACH and to not in seen:
                    seen.add(to)
                    frontier.append((to, d))
        found.update(n for n in (meeting or {start}) if nodes[n]["kind"] == "junction")
    return found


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
    prefix = net_path.parent / (net_path.name.removesuffix(".net.xml") + ".plain")

    def attempt(keep_roads: frozenset[int]) -> tuple[NetworkBuild, list[str]]:
        apart: frozenset[int] = frozenset()

        def compile_net(prohibitions: Sequence[Prohibition] = ()) -> list[str]:
            paths = write_plain_xml(build, prefix, prohibitions)
            try:
                return run_netconvert(paths, net_path)
            finally:
                if not keep_plain:
                    for p in paths.values():
                        p.unlink(missing_ok=True)

        for _ in range(4):  # same-direction neighbours too different in length for one edge: plan them apart
            build = build_network_plan(m, cfg, apart, turns, stretches, keep_roads)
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

    build, warnings = attempt(frozenset())
    failing = _failing_pairs(build)
    if failing and build.short_joined:
        # short roads joined junctions that one request table cannot order as the map does (e.g. a
        # ring's passages meeting twice): split them again, keeping those roads, where that carries more
        split, split_warnings = attempt(build.short_joined)
        if _failing_pairs(split) < failing:
            split.kept_roads = tuple(sorted(build.short_joined))
            return split, split_warnings
        build, warnings = attempt(frozenset())  # the first plan again, written as it was
    return build, warnings


def _failing_pairs(build: NetworkBuild) -> int:
    """How many of the build's right_of_way pairs SUMO does not apply as the map says."""
    return sum(p["verdict"] != HOLDS for rec in build.right_of_way for p in rec.get("pairs", []))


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
