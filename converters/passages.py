"""Junction passages of a planned network: dead-end U-turn shapes, lane-change passages inside
junctions, and the right of way of the map's regulatory elements as edge priorities (steps 4 and 5 of
:mod:`converters.network`). They work on the plan's edge and connection records."""

from __future__ import annotations

from collections import defaultdict

import numpy as np

from converters.geometry import cumulative_length, simplify_keep
from converters.lanelet2 import LaneletMap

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
