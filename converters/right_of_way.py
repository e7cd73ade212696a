"""The map's right of way written into the network where SUMO's priority-road heuristic cannot express it.

netconvert resolves the conflicts of a junction from its incoming edges' priorities (``rightOfWay=
"edgePriority"``, set by :func:`converters.passages._assign_right_of_way`): a link from a higher-priority
edge goes first. One number per edge cannot say what a Lanelet2 map says where several priority streams
cross, where relations go round (a yields to b at one place, b to a at another) or where one SUMO
junction holds several of the map's conflict zones (GL's single junction, a roundabout joined into one
junction with its entries): some link of a priority lanelet then waits for a link of a yield lanelet.

After netconvert has compiled the plain XML, every (yield lanelet, priority lanelet) pair of every
``right_of_way`` element is judged from the junction's request table (:mod:`converters.request_table`).
For each conflicting link pair that SUMO resolves the wrong way or not at all, a netconvert
``<prohibition>`` is written (the priority link's ``from->to`` edges prohibit the yield link's; netconvert
then makes the yield link wait there and clears the reverse), and the network is compiled again, for at
most :data:`MAX_ROUNDS` rounds. A prohibition names edges, not lanes: where one edge pair carries
passages of lanelets whose roles differ (one yields, one has priority over the same other edge pair),
the reverse of an earlier prohibition is refused and the pair is reported.

:func:`carry_right_of_way` returns, per element, the final verdict of every pair, the pairs that needed
explicit prohibitions and the prohibitions written for them, and one warning per pair that still fails
(or that no link follows), naming the element, the pair and why.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path
from typing import Callable, Mapping, Sequence

from converters.lanelet2 import LaneletMap
from converters.request_table import (
    INVERTED, MISSING, NOT_FOES, UNORDERED, Link, PairCheck, RequestNet, check_pairs, read_request_net,
)

#: Compile-and-check rounds with explicit prohibitions at most (each adds the prohibitions the last
#: check asked for).
MAX_ROUNDS = 3
#: Verdicts a prohibition can mend: the links exist and meet at one junction.
MENDABLE = frozenset({INVERTED, UNORDERED, NOT_FOES})

EdgePair = tuple[str, str]
PairKey = tuple[int, int, int]  # (element, yield lanelet, priority lanelet)


@dataclass(frozen=True, order=True)
class Prohibition:
    """At their common junction, the links from edge ``prohibitor[0]`` to ``prohibitor[1]`` go before
    those from ``prohibited[0]`` to ``prohibited[1]`` (netconvert's ``<prohibition>`` of a connections
    file)."""

    prohibitor: EdgePair
    prohibited: EdgePair

    @property
    def reverse(self) -> "Prohibition":
        return Prohibition(self.prohibited, self.prohibitor)

    def attrs(self) -> dict[str, str]:
        """The ``<prohibition>`` element's attributes."""
        return {"prohibitor": "->".join(self.prohibitor), "prohibited": "->".join(self.prohibited)}

    def label(self) -> str:
        return f"{'->'.join(self.prohibitor)} before {'->'.join(self.prohibited)}"


@dataclass(frozen=True)
class CarriedRightOfWay:
    """The outcome of :func:`carry_right_of_way`: the final ``pairs``, the ``prohibitions`` written
    (sorted; empty where the heuristic already held everywhere), per pair the prohibitions it needed
    (``needed``), and one-line ``warnings`` for pairs that still fail or that no link follows."""

    pairs: tuple[PairCheck, ...]
    prohibitions: tuple[Prohibition, ...]
    needed: Mapping[PairKey, tuple[Prohibition, ...]]
    warnings: tuple[str, ...]

    def element_records(self) -> dict[int, dict[str, object]]:
        """Per element id: ``pairs`` (yield, priority, verdict), ``explicit`` ([yield, priority] pairs
        that needed prohibitions) and ``prohibitions`` (``[prohibitor, prohibited]`` as ``from->to``)."""
        pairs: dict[int, list[dict[str, object]]] = {}
        explicit: dict[int, list[list[int]]] = {}
        written: dict[int, set[tuple[str, str]]] = {}
        for p in self.pairs:
            pairs.setdefault(p.element, []).append({"yield": p.yield_lanelet, "priority": p.priority_lanelet,
                                                    "verdict": p.verdict})
            needed = self.needed.get((p.element, p.yield_lanelet, p.priority_lanelet), ())
            if needed:
                explicit.setdefault(p.element, []).append([p.yield_lanelet, p.priority_lanelet])
                written.setdefault(p.element, set()).update(
                    (pr.attrs()["prohibitor"], pr.attrs()["prohibited"]) for pr in needed)
        return {e: {"pairs": v, "explicit": explicit.get(e, []),
                    "prohibitions": [list(x) for x in sorted(written.get(e, set()))]} for e, v in pairs.items()}


def wrong_link_pairs(net: RequestNet, pair: PairCheck) -> list[tuple[Link, Link]]:
    """The (yield link, priority link) pairs of ``pair`` that SUMO does not resolve as the map says:
    conflicting pairs where the yield link does not wait or the priority link waits too, and pairs whose
    shapes cross or merge although they are no foes."""
    by_label = {lk.label: lk for lk in net.links}
    out: list[tuple[Link, Link]] = []
    for y_label, p_label in pair.foe_pairs:
        y, p = by_label[y_label], by_label[p_label]
        jl = net.junctions[y.junction]
        if not jl.waits_for(y.index, p.index) or jl.waits_for(p.index, y.index):
            out.append((y, p))
    out += [(by_label[a], by_label[b]) for a, b in pair.unguarded]
    return out


def _roles(net: RequestNet, pairs: Sequence[PairCheck], edges: EdgePair) -> str:
    """Which of the judged lanelets the links of an edge pair follow, by role, and whether its passages
    from different lanes have different roles (one prohibition covers them all; for warnings)."""
    by_label = {lk.label: lk for lk in net.links}
    found: dict[str, set[int]] = {"yield": set(), "priority": set()}
    by_lane: dict[str, set[str]] = {}
    for p in pairs:
        for role, labels, lanelet in (("yield", p.yield_links, p.yield_lanelet),
                                      ("priority", p.priority_links, p.priority_lanelet)):
            for lk in (by_label.get(x) for x in labels):
                if lk is not None and (lk.from_edge, lk.to_edge) == edges:
                    found[role].add(lanelet)
                    by_lane.setdefault(lk.from_lane_id, set()).add(role)
    text = "; ".join(f"{role} lanelets {', '.join(str(x) for x in sorted(ids))}" for role, ids in found.items() if ids)
    if len({frozenset(r) for r in by_lane.values()}) > 1:
        text += f"; its passages from lanes {', '.join(sorted(by_lane))} have different roles"
    return text or "none of the pairs' lanelets"


def carry_right_of_way(m: LaneletMap, net_path: Path, compile_net: Callable[[Sequence[Prohibition]], None],
                       max_rounds: int = MAX_ROUNDS) -> CarriedRightOfWay:
    """Judge every right_of_way pair on the compiled ``net_path`` and, where SUMO resolves a pair the
    wrong way, write explicit prohibitions: ``compile_net(prohibitions)`` compiles the same plain XML
    with them into ``net_path`` again. A network whose pairs all hold is left as it is."""
    net = read_request_net(net_path)
    pairs = check_pairs(net, m)
    written: dict[Prohibition, set[PairKey]] = {}
    refused: dict[Prohibition, set[PairKey]] = {}
    same_edges: dict[PairKey, list[str]] = {}
    for _ in range(max_rounds):
        added = False
        for pc in pairs:
            if pc.verdict not in MENDABLE:
                continue
            key = (pc.element, pc.yield_lanelet, pc.priority_lanelet)
            for y, p in wrong_link_pairs(net, pc):
                if y.from_edge == p.from_edge:
                    # links from one edge never prohibit each other in netconvert (lanes of one road)
                    same_edges.setdefault(key, []).append(f"{y.label} and {p.label}")
                    continue
                pr = Prohibition((p.from_edge, p.to_edge), (y.from_edge, y.to_edge))
                if pr.reverse in written:
                    refused.setdefault(pr, set()).add(key)
                    continue
                if pr not in written:
                    added = True
                written.setdefault(pr, set()).add(key)
        if not added:
            break
        compile_net(sorted(written))
        net = read_request_net(net_path)
        pairs = check_pairs(net, m)
    needed: dict[PairKey, list[Prohibition]] = {}
    for pr in sorted(written):
        for key in sorted(written[pr]):
            needed.setdefault(key, []).append(pr)
    warnings = [_warning(net, pairs, pc, written, refused, same_edges) for pc in pairs if pc.failing]
    return CarriedRightOfWay(tuple(pairs), tuple(sorted(written)), {k: tuple(v) for k, v in needed.items()},
                             tuple(warnings))


def _warning(net: RequestNet, pairs: Sequence[PairCheck], pc: PairCheck, written: Mapping[Prohibition, set[PairKey]],
             refused: Mapping[Prohibition, set[PairKey]], same_edges: Mapping[PairKey, list[str]]) -> str:
    """One line: the element, the pair, its verdict, why it could not be carried and what to do."""
    key = (pc.element, pc.yield_lanelet, pc.priority_lanelet)
    pair = f"right_of_way {pc.element}: yield lanelet {pc.yield_lanelet} / priority lanelet {pc.priority_lanelet}"
    if pc.verdict == MISSING:
        return (f"{pair} is not carried: {pc.reason} (no connection of the network); give the lanelet a "
                "predecessor or successor in the map, or drop it from the element")
    head = f"{pair} is {pc.verdict.replace('_', ' ')} in SUMO ({pc.reason})"
    why: list[str] = []
    clashes = sorted(p for p, keys in refused.items() if key in keys)
    if clashes:
        pr = clashes[0]
        others = sorted({k[0] for k in written.get(pr.reverse, set())})
        more = f" (and {len(clashes) - 1} more edge pairs)" if len(clashes) > 1 else ""
        why.append(f"edge pair {'->'.join(pr.prohibited)} ({_roles(net, pairs, pr.prohibited)}) would have to "
                   f"wait for {'->'.join(pr.prohibitor)} ({_roles(net, pairs, pr.prohibitor)}){more}, but "
                   f"element {', '.join(str(e) for e in others)} orders them the other way, and a prohibition orders "
                   "a pair of edge pairs one way only")
    if key in same_edges:
        why.append(f"links {same_edges[key][0]} leave one edge, whose lanes netconvert orders among themselves")
    if not why and pc.verdict == NOT_FOES:
        why.append("netconvert finds no conflict between the links' shapes, so a prohibition does not make them foes")
    if not why:
        why.append(f"explicit prohibitions did not change the request table within {MAX_ROUNDS} rounds")
    return (head + "; " + "; ".join(why) + "; keep these conflict zones in separate junctions (a smaller "
            "--join-short-roads) or check the elements' lanelets")
