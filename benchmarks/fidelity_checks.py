"""Scene-level checks of the fidelity benchmark: lane lengths, internal lanes inside their junction's
lanelets (metric 6) and right of way (metric 4)."""

from __future__ import annotations

import math
import re
from collections.abc import Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from fidelity_targets import (
    BenchmarkError, INTERNAL_STEP_M, INTERNAL_TOLERANCE_M, LANE_LENGTH_TOLERANCE_M,
    LANE_LENGTH_TOLERANCE_REL, MAJOR_LINK_STATES, MINOR_LINK_STATES,
)
from fidelity_inputs import RightOfWayElement
from fidelity_lanes import NetIndex, densify_polyline, distance_outside_polygons, polyline_length

# --------------------------------------------------------------------------------------------------
# Scene-level lane checks: lane lengths, internal lanes inside their junction's lanelets
# --------------------------------------------------------------------------------------------------


def lane_length_tolerance(shape_length: float) -> float:
    """Largest accepted ``|length - shape length|`` of a lane: max(0.5 m, 5 %)."""
    return max(LANE_LENGTH_TOLERANCE_M, LANE_LENGTH_TOLERANCE_REL * shape_length)


def lanes_off_length(net: Any) -> tuple[int, list[tuple[str, float, float]]]:
    """``(lanes, [(lane id, length, shape length), ...])``: every lane of the net (normal and internal)
    and those whose ``length`` differs from their shape's polyline length by more than
    :func:`lane_length_tolerance`, worst (largest difference) first. Same rule as ``lane_lengths.py``."""
    n = 0
    bad: list[tuple[str, float, float]] = []
    for edge in net.getEdges(withInternal=True):
        for lane in edge.getLanes():
            n += 1
            own = polyline_length(lane.getShape())
            if abs(lane.getLength() - own) > lane_length_tolerance(own):
                bad.append((lane.getID(), float(lane.getLength()), own))
    return n, sorted(bad, key=lambda b: -abs(b[1] - b[2]))


def _lanelet_ids(value: str | None) -> list[str]:
    """Lanelet ids of a ``lanelet`` / ``via`` param (separated by spaces, commas or semicolons)."""
    if value is None:
        return []
    return [ll for ll in re.split(r"[\s,;]+", str(value).strip()) if ll]


def is_inferred(connection: Any) -> bool:
    """Whether the converter inferred this connection from recorded traffic (param ``inferred``)."""
    return connection.getParam("inferred") is not None


@dataclass
class InternalLaneCheck:
    """Internal lanes against the lanelet polygons of their junction (see :func:`check_internal_lanes`)."""

    internal_lanes: int = 0  # internal lanes checked (of connections the map has lanelets for)
    outside: list[dict[str, Any]] = field(default_factory=list)  # worst first
    inferred_connections: list[str] = field(default_factory=list)  # "from_lane->to_lane@junction"
    unchecked_lanes: int = 0  # internal lanes that only inferred connections use


def check_internal_lanes(
    index: NetIndex,
    polygons: dict[str, np.ndarray],
    tolerance: float = INTERNAL_TOLERANCE_M,
    step: float = INTERNAL_STEP_M,
) -> InternalLaneCheck:
    """Every internal lane's shape, densified every ``step`` m, against the union of its junction's
    lanelet polygons grown by ``tolerance``.

    A junction's lanelets: for every connection at the junction (from a non-internal edge ending there),
    the lanelets of its from-lane and to-lane (lane param ``lanelet``) and those it passes inside
    (connection param ``via``). The internal lanes of a connection are its via chain. A lane is outside
    when some point lies more than ``tolerance`` outside every one of those polygons. Internal lanes used
    only by inferred connections (param ``inferred``: the converter added them from recorded traffic,
    where the map has no lanelet) are not checked; the inferred connections are listed.
    """
    res = InternalLaneCheck()
    junction_lanelets: dict[str, set[str]] = {}
    lane_uses: dict[str, dict[str, Any]] = {}  # internal lane id -> lane, junction, connections
    for edge in index.net.getEdges(withInternal=False):
        jid = edge.getToNode().getID()
        for lane in edge.getLanes():
            for conn in lane.getOutgoing():
                lls = junction_lanelets.setdefault(jid, set())
                lls.update(_lanelet_ids(conn.getFromLane().getParam("lanelet")))
                lls.update(_lanelet_ids(conn.getToLane().getParam("lanelet")))
                lls.update(_lanelet_ids(conn.getParam("via")))
                inferred = is_inferred(conn)
                label = f"{conn.getFromLane().getID()}->{conn.getToLane().getID()}"
                if inferred:
                    res.inferred_connections.append(f"{label}@{jid}")
                for il in index.via_chain(conn):
                    use = lane_uses.setdefault(il.getID(), {"lane": il, "junction": jid, "held": [], "inferred": []})
                    use["inferred" if inferred else "held"].append(label)
    for lid in sorted(lane_uses):
        use = lane_uses[lid]
        if not use["held"]:
            res.unchecked_lanes += 1
            continue
        res.internal_lanes += 1
        jid = use["junction"]
        rings = [polygons[ll] for ll in sorted(junction_lanelets.get(jid, ())) if ll in polygons]
        pts = densify_polyline(use["lane"].getShape(), step)
        if not rings:
            res.outside.append({"lane": lid, "junction": jid, "connections": use["held"],
                                "max_outside_m": None, "reason": "no lanelet polygon of the junction in the map"})
            continue
        dist = distance_outside_polygons(pts, rings)
        worst = float(dist.max()) if len(dist) else 0.0
        if worst > tolerance:
            k = int(dist.argmax())
            res.outside.append({
                "lane": lid, "junction": jid, "connections": use["held"],
                "max_outside_m": round(worst, 3), "at": [round(float(pts[k, 0]), 2), round(float(pts[k, 1]), 2)],
                "points_outside": int((dist > tolerance).sum()), "points": int(len(pts)),
                "lanelets": sorted(ll for ll in junction_lanelets.get(jid, ()) if ll in polygons),
            })
    res.outside.sort(key=lambda d: -(math.inf if d["max_outside_m"] is None else d["max_outside_m"]))
    return res


# --------------------------------------------------------------------------------------------------
# Metric 4: right of way
# --------------------------------------------------------------------------------------------------


@dataclass
class RightOfWayResult:
    """Outcome of one right_of_way element: ``passed``, the junction it was checked at and why it failed.

    ``pairs`` (metric 4, :func:`check_right_of_way_pairs`): per (yield, priority) lanelet pair its
    ``verdict``, the ``junctions`` judged and the ``reason``. ``absorbed`` (the link-state view,
    :func:`check_right_of_way`) lists the member lanelets that no lane carries and that were checked
    through the connections from their predecessors' lanes to their successors' lanes instead.
    """

    element_id: str
    passed: bool
    reason: str
    junction: str | None = None
    absorbed: list[str] = field(default_factory=list)
    pairs: list[dict[str, Any]] = field(default_factory=list)


def check_right_of_way_pairs(
    net_path: Path, osm_path: Path, elements: Sequence[RightOfWayElement],
    edge_lanelets: dict[str, list[int]] | None = None,
) -> list[RightOfWayResult]:
    """Metric 4: every (yield, priority) pair of every element judged from the junctions' request tables
    (:func:`converters.request_table.check_pairs`, lanelets matched by the converter's records). An
    element passes when it has pairs and none fails (inverted, unordered, not foes, missing); one the
    map reader dropped has no pairs and fails. ``edge_lanelets``: the manifest's ``network.edges``, for
    nets whose lanes name no lanelet. Raises :class:`BenchmarkError` on a net or map that cannot be read."""
    from converters.lanelet2 import read_lanelet_map
    from converters.request_table import check_pairs, read_request_net
    from shail_sumo.errors import ShailSumoError

    try:
        pairs = check_pairs(read_request_net(net_path, edge_lanelets), read_lanelet_map(osm_path))
    except ShailSumoError as exc:
        raise BenchmarkError(f"right of way: {exc}") from exc
    by_element: dict[str, list[Any]] = {}
    for p in pairs:
        by_element.setdefault(str(p.element), []).append(p)
    out: list[RightOfWayResult] = []
    for el in elements:
        judged = by_element.get(el.element_id, [])
        failing = [p for p in judged if p.failing]
        if not judged:
            reason = "no pair judged: the map reader dropped the element or its members"
        else:
            reason = "; ".join(f"{p.yield_lanelet}/{p.priority_lanelet} {p.verdict}: {p.reason}" for p in failing)
        junctions = sorted({j for p in judged for j in p.junctions})
        out.append(RightOfWayResult(
            el.element_id, bool(judged) and not failing, reason, junctions[0] if len(junctions) == 1 else None,
            pairs=[{"yield": p.yield_lanelet, "priority": p.priority_lanelet, "verdict": p.verdict,
                    "junctions": list(p.junctions), "reason": p.reason} for p in judged]))
    return out


def _conn_label(conn: Any) -> str:
    """``from_lane->to_lane=state`` of a connection, for failure reasons."""
    return f"{conn.getFromLane().getID()}->{conn.getToLane().getID()}={conn.getState()}"


#: An entry of a right-of-way role: an incoming lane and the target lanes its relevant connections
#: lead to (``None``: all its connections).
_RoleEntry = tuple[Any, "frozenset[str] | None"]


def _neighbours_in_net(
    index: NetIndex, lanelet: str, graph: dict[str, list[str]], depth: int = 3
) -> list[str]:
    """Lanelets reachable from ``lanelet`` in ``graph`` (successors or predecessors) that some lane
    carries, walking through lanelets no lane carries (up to ``depth`` steps)."""
    found: list[str] = []
    frontier, seen = [lanelet], {lanelet}
    for _ in range(depth):
        nxt: list[str] = []
        for ll in frontier:
            for nb in graph.get(ll, []):
                if nb in seen:
                    continue
                seen.add(nb)
                (found if index.lanelet_lanes.get(nb) else nxt).append(nb)
        frontier = nxt
    return found


def _role_entries(
    index: NetIndex,
    lanelets: Sequence[str],
    successors: dict[str, list[str]] | None,
    predecessors: dict[str, list[str]] | None,
    absorbed: list[str],
) -> list[_RoleEntry]:
    """Incoming lanes standing for the lanelets of one role (see :func:`check_right_of_way`)."""
    entries: list[_RoleEntry] = []
    for ll in lanelets:
        lanes = index.lanelet_lanes.get(ll, [])
        if lanes:
            entries.extend((lane, None) for lane in lanes)
            continue
        if successors is None or predecessors is None:
            continue
        preds = _neighbours_in_net(index, ll, predecessors)
        succs = _neighbours_in_net(index, ll, successors)
        targets = frozenset(lane.getID() for s in succs for lane in index.lanelet_lanes[s])
        if preds and targets:
            absorbed.append(ll)
            entries.extend((lane, targets) for p in preds for lane in index.lanelet_lanes[p])
    return entries


def _conflict_verdict(node: Any, y_conns: list[Any], r_conns: list[Any]) -> str | None:
    """None when every conflicting (yield, priority) pair at ``node`` has the yield link waiting and the
    priority link not; otherwise the reason. Pairs that do not conflict say nothing about priority."""
    pairs = 0
    for cy in y_conns:
        for cr in r_conns:
            if cy is cr:
                continue
            iy, ir = node.getLinkIndex(cy), node.getLinkIndex(cr)
            if iy < 0 or ir < 0:
                continue
            if not (node.forbids(cr, cy) or node.forbids(cy, cr)):
                continue
            pairs += 1
            if not node.forbids(cr, cy):
                return f"{_conn_label(cy)} does not yield to {_conn_label(cr)}"
            if node.forbids(cy, cr):
                return f"{_conn_label(cr)} also yields to {_conn_label(cy)}"
    if pairs == 0:
        return "the yield and priority streams never conflict there"
    return None


def check_right_of_way(
    index: NetIndex,
    element: RightOfWayElement,
    successors: dict[str, list[str]] | None = None,
) -> RightOfWayResult:
    """Check one right_of_way element against the network's link states.

    It holds when some junction J has, among its incoming lanes (lanes whose edge ends at J), a lane of a
    yield lanelet and a lane of a right_of_way lanelet, and at J every connection leaving a yield-lanelet
    lane is minor (:data:`MINOR_LINK_STATES`) and every connection leaving a right_of_way-lanelet lane is
    major (:data:`MAJOR_LINK_STATES`). Where the letters disagree (a link has one state for all its
    foes, so a lanelet that yields in one element and has priority in another cannot show both), it
    still holds when the junction's request table makes every conflicting (yield, priority) pair
    resolve the right way: the yield link waits for the priority link and not the reverse.
    Junctions where the yield lanes (or the priority lanes) have no connection at all do not hold.

    A member lanelet that no lane carries (a converter may turn a lanelet inside a junction area into
    junction-internal lanes) is checked, when the map's lanelet ``successors`` are given, through the
    connections from the lanes of its predecessor lanelets to the lanes of its successor lanelets.

    When no junction holds, the failure closest to holding is reported (priority not major, then yield
    not minor, then missing connections; ties: first junction by id).
    """
    eid = element.element_id
    predecessors: dict[str, list[str]] | None = None
    if successors is not None:
        predecessors = {}
        for a, bs in successors.items():
            for b in bs:
                predecessors.setdefault(b, []).append(a)
    absorbed: list[str] = []
    yl = _role_entries(index, element.yield_lanelets, successors, predecessors, absorbed)
    rl = _role_entries(index, element.right_of_way_lanelets, successors, predecessors, absorbed)
    if not yl:
        return RightOfWayResult(
            eid, False, f"no lane carries yield lanelet(s) {list(element.yield_lanelets)}", None, absorbed
        )
    if not rl:
        return RightOfWayResult(
            eid, False, f"no lane carries right_of_way lanelet(s) {list(element.right_of_way_lanelets)}",
            None, absorbed,
        )

    def end_junction(lane: Any) -> str:
        return lane.getEdge().getToNode().getID()

    def conns_at(entries: list[_RoleEntry], jid: str) -> list[Any]:
        out: list[Any] = []
        for lane, targets in entries:
            if end_junction(lane) != jid:
                continue
            out.extend(c for c in lane.getOutgoing() if targets is None or c.getToLane().getID() in targets)
        return out

    candidates = sorted({end_junction(x) for x, _ in yl} & {end_junction(x) for x, _ in rl})
    if not candidates:
        return RightOfWayResult(eid, False, "no common junction", None, absorbed)
    best: tuple[int, RightOfWayResult] | None = None
    for jid in candidates:
        y_conns, r_conns = conns_at(yl, jid), conns_at(rl, jid)
        bad_y = [c for c in y_conns if c.getState() not in MINOR_LINK_STATES]
        bad_r = [c for c in r_conns if c.getState() not in MAJOR_LINK_STATES]
        if not y_conns:
            rank, reason = 0, "yield lanes have no connection at the junction"
        elif not r_conns:
            rank, reason = 0, "priority lanes have no connection at the junction"
        elif not bad_y and not bad_r:
            return RightOfWayResult(eid, True, "", jid, absorbed)
        else:
            # A link's state is one letter for all its foes: where a yield lanelet is also the priority
            # side of another element, or a yield link crosses no priority link, the letters alone
            # cannot say it. Then the junction's request table decides: every conflicting pair of a
            # yield and a priority connection must have the yield one wait and the priority one not.
            verdict = _conflict_verdict(index.net.getNode(jid), y_conns, r_conns)
            if verdict is None:
                return RightOfWayResult(eid, True, "by conflicts (link letters: " + ", ".join(
                    _conn_label(c) for c in bad_y + bad_r) + ")", jid, absorbed)
            if bad_y:
                rank, reason = 1, "yield connection not minor (" + ", ".join(_conn_label(c) for c in bad_y) + "); " + verdict
            else:
                rank, reason = 2, "priority connection not major (" + ", ".join(_conn_label(c) for c in bad_r) + "); " + verdict
        if best is None or rank > best[0]:
            best = (rank, RightOfWayResult(eid, False, reason, jid, absorbed))
    assert best is not None
    return best[1]


