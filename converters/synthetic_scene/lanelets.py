"""The Lanelet2 map of the synthetic roundabout, derived from its SUMO network, and its OSM text.

Every lanelet comes from one SUMO lane -- a normal lane, or the chain of internal lanes of one
junction connection (the "passage" lanelets). A lanelet's centre line is the SUMO lane shape; its
bounds are that shape offset by +-``LANE_WIDTH``/2, with the end nodes shared between predecessor
and successor (Lanelet2 connectivity).
"""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
from lxml import etree

from converters.errors import ConversionError
from converters.synthetic_scene.geometry import LANE_WIDTH, local_to_latlon

_REGION = "us-ca"


def _fmt_deg(v: float) -> str:
    """A latitude/longitude with 12 significant digits (about 1e-9 m at this scene's coordinates)."""
    return format(v, ".12g")


# ==============================================================================================
# Lanelet map derived from the SUMO network
# ==============================================================================================
@dataclass(frozen=True)
class Way:
    """An OSM way: node ids and (sorted) tags."""

    id: int
    nodes: tuple[int, ...]
    tags: tuple[tuple[str, str], ...]


@dataclass(frozen=True)
class Lanelet:
    """A lanelet and the SUMO lane(s) it was derived from.

    ``role`` is one of ``entry`` (arm approach), ``entry_passage`` (junction lane entry -> ring),
    ``ring``, ``ring_passage`` (junction lane ring -> ring), ``exit_passage`` (ring -> exit) and
    ``exit``; ``arm`` is the arm index the lanelet belongs to (for the ring: the arm at its start).
    """

    id: int
    role: str
    arm: int
    sumo_lanes: tuple[str, ...]
    left: int
    right: int
    regulatory_elements: tuple[int, ...]
    centre: np.ndarray = field(compare=False, repr=False)
    length: float = field(compare=False)


@dataclass(frozen=True)
class RightOfWay:
    """A ``right_of_way`` regulatory element: ``yield_`` lanelets give way to ``right_of_way`` ones."""

    id: int
    arm: int
    right_of_way: tuple[int, ...]
    yield_: tuple[int, ...]
    ref_line: int
    refers: int


@dataclass
class SceneMap:
    """The Lanelet2 map (ids, local geometry) and its link to the SUMO network."""

    nodes: dict[int, tuple[float, float]]
    ways: dict[int, Way]
    lanelets: dict[int, Lanelet]
    right_of_way: dict[int, RightOfWay]
    speed_limit_id: int
    edge_lanelet: dict[str, int]
    """Normal SUMO edge id -> lanelet id."""
    passage_lanelet: dict[tuple[str, str], int]
    """(from edge, to edge) of a junction connection -> passage lanelet id."""
    lane_lanelet: dict[str, int]
    """Every SUMO lane id (normal and internal) -> lanelet id."""
    lane_length: dict[str, float]
    """SUMO lane lengths (the ``pos`` scale of FCD output)."""

    def lanelet_of(self, role: str, arm: int) -> list[int]:
        """Ids of the lanelets with ``role`` at ``arm``."""
        return [ll.id for ll in self.lanelets.values() if ll.role == role and ll.arm == arm]


@dataclass
class _NetLane:
    """One lane of the SUMO network."""

    id: str
    shape: np.ndarray
    length: float


@dataclass
class _Net:
    """What the map derivation needs of a SUMO network."""

    lanes: dict[str, _NetLane]
    edge_lane: dict[str, str]  # normal edge -> its (single) lane
    connections: list[tuple[str, str, tuple[str, ...]]]  # (from edge, to edge, internal lane chain)


def _parse_shape(text: str) -> np.ndarray:
    """A SUMO ``shape`` attribute as an (n, 2) array."""
    return np.array([[float(c) for c in p.split(",")] for p in text.split()])


def _read_net(net_path: Path) -> _Net:
    """Lanes, shapes and junction connections (with their internal lane chains) of a SUMO net."""
    root = etree.parse(str(net_path)).getroot()
    lanes: dict[str, _NetLane] = {}
    edge_lane: dict[str, str] = {}
    for edge in root.iter("edge"):
        for lane in edge.iter("lane"):
            lanes[lane.get("id")] = _NetLane(lane.get("id"), _parse_shape(lane.get("shape")), float(lane.get("length")))
        if edge.get("function") != "internal":
            lane_ids = [ln.get("id") for ln in edge.iter("lane")]
            if len(lane_ids) != 1:
                raise ConversionError(
                    f"edge {edge.get('id')!r} of {net_path.name} has {len(lane_ids)} lanes, expected 1"
                )
            edge_lane[edge.get("id")] = lane_ids[0]
    via_next: dict[str, str] = {}
    normal_conns: list[tuple[str, str, str]] = []
    for con in root.iter("connection"):
        frm, to, via = con.get("from"), con.get("to"), con.get("via")
        if frm.startswith(":"):
            if via:  # an internal lane continuing on another internal lane (internal junction)
                via_next[f"{frm}_{con.get('fromLane')}"] = via
        elif via:
            normal_conns.append((frm, to, via))
    connections = []
    for frm, to, via in normal_conns:
        chain = [via]
        while chain[-1] in via_next:
            chain.append(via_next[chain[-1]])
        connections.append((frm, to, tuple(chain)))
    return _Net(lanes, edge_lane, connections)


def _point_along(shape: np.ndarray, dist: float, from_end: bool) -> np.ndarray:
    """The point ``dist`` metres along ``shape`` from its start (or end)."""
    pts = shape[::-1] if from_end else shape
    seg = np.linalg.norm(np.diff(pts, axis=0), axis=1)
    cum = np.concatenate([[0.0], np.cumsum(seg)])
    dist = min(dist, float(cum[-1]))
    k = int(np.searchsorted(cum, dist, side="right") - 1)
    k = min(k, len(seg) - 1)
    t = (dist - cum[k]) / seg[k] if seg[k] > 0 else 0.0
    return pts[k] + t * (pts[k + 1] - pts[k])


def _end_tangent(shape: np.ndarray, at_end: bool) -> np.ndarray:
    """Unit driving direction at the start or end of ``shape`` (from the point 1 m inside)."""
    if at_end:
        d = shape[-1] - _point_along(shape, 1.0, from_end=True)
    else:
        d = _point_along(shape, 1.0, from_end=False) - shape[0]
    return d / np.linalg.norm(d)


def _simplify(pts: np.ndarray, min_gap: float = 0.5) -> np.ndarray:
    """Drop interior vertices closer than ``min_gap`` to the previous kept one or to the end."""
    kept = [pts[0]]
    for p in pts[1:-1]:
        if np.linalg.norm(p - kept[-1]) >= min_gap and np.linalg.norm(p - pts[-1]) >= min_gap:
            kept.append(p)
    kept.append(pts[-1])
    return np.array(kept)


def _vertex_normals(pts: np.ndarray) -> np.ndarray:
    """Left normals at the vertices of a polyline, miter-scaled at interior vertices."""
    seg = np.diff(pts, axis=0)
    seg = seg / np.linalg.norm(seg, axis=1)[:, None]
    nrm = np.column_stack([-seg[:, 1], seg[:, 0]])
    out = np.empty_like(pts)
    out[0], out[-1] = nrm[0], nrm[-1]
    if len(pts) > 2:
        mid = nrm[:-1] + nrm[1:]
        mid = mid / np.linalg.norm(mid, axis=1)[:, None]
        cos = np.clip((mid * nrm[1:]).sum(axis=1), 0.5, 1.0)
        out[1:-1] = mid / cos[:, None]
    return out


class _IdPool:
    """Consecutive ids from ``first``."""

    def __init__(self, first: int) -> None:
        self.next = first

    def take(self) -> int:
        value = self.next
        self.next += 1
        return value


def _lanelet_plan(net: _Net) -> list[tuple[str, int, tuple[str, ...], str, str]]:
    """Lanelets in id order: (role, arm, SUMO lanes, from edge, to edge) -- edges only for passages."""
    conn = {(f, t): chain for f, t, chain in net.connections}
    plan: list[tuple[str, int, tuple[str, ...], str, str]] = []

    def passage(role: str, arm: int, frm: str, to: str) -> None:
        if (frm, to) not in conn:
            raise ConversionError(f"netconvert built no connection {frm} -> {to}")
        plan.append((role, arm, conn[(frm, to)], frm, to))

    for i in range(4):
        prev = (i - 1) % 4
        plan.append(("entry", i, (net.edge_lane[f"entry{i}"],), "", ""))
        passage("entry_passage", i, f"entry{i}", f"ringL{i}")
        passage("exit_passage", i, f"ringL{prev}", f"exit{i}")
        plan.append(("exit", i, (net.edge_lane[f"exit{i}"],), "", ""))
        passage("ring_passage", i, f"ringL{prev}", f"ringS{i}")
        plan.append(("ring", i, (net.edge_lane[f"ringS{i}"],), "", ""))
        passage("ring_passage", i, f"ringS{i}", f"ringL{i}")
        plan.append(("ring", i, (net.edge_lane[f"ringL{i}"],), "", ""))
    if len(plan) != len(net.edge_lane) + len(net.connections):
        raise ConversionError("the SUMO network has lanes or connections the lanelet plan does not cover")
    return plan


def _bound_tags(role: str, side: str) -> tuple[tuple[str, str], ...]:
    """Tags of a lanelet bound: virtual in junctions, curbs outside and around the island, lines at the median."""
    if role.endswith("passage"):
        return (("type", "virtual"),)
    if role == "ring" or side == "right":
        return (("subtype", "low"), ("type", "curbstone"))
    return (("subtype", "solid"), ("type", "line_thin"))


def build_scene_map(net_path: Path) -> SceneMap:
    """Derive the Lanelet2 map from the SUMO network at ``net_path`` (deterministic ids).

    Lanelet ids per arm ``i`` (base ``30000 + 8 i``): +0 entry, +1 entry passage (yields),
    +2 exit passage, +3 exit, +4 ring passage at the diverge, +5 ring beside the splitter island,
    +6 ring passage at the merge (has right of way), +7 ring to the next arm. Regulatory
    elements: 50000 speed limit (25 mph, on every lanelet), 50001 + i right of way at arm ``i``.
    """
    net = _read_net(net_path)
    plan = _lanelet_plan(net)
    node_ids, way_ids, lanelet_ids, reg_ids = _IdPool(1000), _IdPool(10000), _IdPool(30000), _IdPool(50000)
    nodes: dict[int, tuple[float, float]] = {}
    ways: dict[int, Way] = {}
    half = LANE_WIDTH / 2.0

    def new_node(p: np.ndarray) -> int:
        nid = node_ids.take()
        nodes[nid] = (float(p[0]), float(p[1]))
        return nid

    # Cut lines: where one lanelet ends and the next begins (left node, right node), keyed by the
    # normal SUMO lane and which end of it; computed from the normal lane's direction there.
    cuts: dict[tuple[str, str], tuple[int, int]] = {}

    def cut(lane_id: str, end: str) -> tuple[int, int]:
        key = (lane_id, end)
        if key not in cuts:
            shape = net.lanes[lane_id].shape
            p = shape[-1] if end == "end" else shape[0]
            t = _end_tangent(shape, at_end=(end == "end"))
            n = np.array([-t[1], t[0]])
            cuts[key] = (new_node(p + half * n), new_node(p - half * n))
        return cuts[key]

    speed_limit_id = reg_ids.take()
    row_ids = {i: reg_ids.take() for i in range(4)}
    lanelets: dict[int, Lanelet] = {}
    edge_lanelet: dict[str, int] = {}
    passage_lanelet: dict[tuple[str, str], int] = {}
    lane_lanelet: dict[str, int] = {}
    lane_to_edge = {lane: edge for edge, lane in net.edge_lane.items()}
    for role, arm, lanes, frm, to in plan:
        lid = lanelet_ids.take()
        shapes = [net.lanes[ln].shape for ln in lanes]
        centre = shapes[0]
        for s in shapes[1:]:
            centre = np.vstack([centre, s[1:]])
        if role.endswith("passage"):
            start, end = cut(net.edge_lane[frm], "end"), cut(net.edge_lane[to], "start")
        else:
            start, end = cut(lanes[0], "start"), cut(lanes[0], "end")
        simple = _simplify(centre)
        normals = _vertex_normals(simple)
        left_nodes = [start[0]] + [new_node(p + half * n) for p, n in zip(simple[1:-1], normals[1:-1])] + [end[0]]
        right_nodes = [start[1]] + [new_node(p - half * n) for p, n in zip(simple[1:-1], normals[1:-1])] + [end[1]]
        left = Way(way_ids.take(), tuple(left_nodes), _bound_tags(role, "left"))
        right = Way(way_ids.take(), tuple(right_nodes), _bound_tags(role, "right"))
        ways[left.id] = left
        ways[right.id] = right
        regs: tuple[int, ...] = (speed_limit_id,)
        if role == "entry_passage" or (role == "ring_passage" and frm.startswith("ringS")):
            regs = (speed_limit_id, row_ids[arm])
        length = float(sum(net.lanes[ln].length for ln in lanes))
        lanelets[lid] = Lanelet(lid, role, arm, lanes, left.id, right.id, regs, centre, length)
        for ln in lanes:
            lane_lanelet[ln] = lid
        if role.endswith("passage"):
            passage_lanelet[(frm, to)] = lid
        else:
            edge_lanelet[lane_to_edge[lanes[0]]] = lid

    # Right of way at each entry: the entry passage yields to the ring passage it merges with.
    right_of_way: dict[int, RightOfWay] = {}
    for i in range(4):
        entry_pass = passage_lanelet[(f"entry{i}", f"ringL{i}")]
        ring_pass = passage_lanelet[(f"ringS{i}", f"ringL{i}")]
        yl = lanelets[entry_pass]
        lnode, rnode = ways[yl.left].nodes[0], ways[yl.right].nodes[0]
        ref_line = Way(way_ids.take(), (lnode, rnode), (("subtype", "dashed"), ("type", "line_thin")))
        ways[ref_line.id] = ref_line
        # YIELD sign (usR1-2) 1.5 m to the right of the yield line, facing the entering traffic
        lp, rp = np.array(nodes[lnode]), np.array(nodes[rnode])
        across = (rp - lp) / np.linalg.norm(rp - lp)
        along = np.array([across[1], -across[0]])  # driving direction
        base = rp + 1.5 * across - 0.5 * along
        sign_nodes = tuple(new_node(base + k * 0.3 * across) for k in (-1, 0, 1))
        sign = Way(way_ids.take(), sign_nodes, (("subtype", "usR1-2"), ("type", "traffic_sign")))
        ways[sign.id] = sign
        right_of_way[row_ids[i]] = RightOfWay(row_ids[i], i, (ring_pass,), (entry_pass,), ref_line.id, sign.id)

    lane_length = {ln.id: ln.length for ln in net.lanes.values()}
    return SceneMap(nodes, ways, lanelets, right_of_way, speed_limit_id, edge_lanelet, passage_lanelet,
                    lane_lanelet, lane_length)


def osm_text(scene: SceneMap) -> str:
    """The map as Lanelet2/INTERACTION OSM XML text (lat/lon nodes, ids in order)."""
    out = ['<?xml version="1.0"?>', '<osm version="0.6" generator="lanelet2">']
    for nid in sorted(scene.nodes):
        lat, lon = local_to_latlon(*scene.nodes[nid])
        out.append(f'  <node id="{nid}" visible="true" version="1" lat="{_fmt_deg(lat)}" lon="{_fmt_deg(lon)}" />')
    for wid in sorted(scene.ways):
        way = scene.ways[wid]
        out.append(f'  <way id="{wid}" visible="true" version="1">')
        out += [f'    <nd ref="{n}" />' for n in way.nodes]
        out += [f'    <tag k="{k}" v="{v}" />' for k, v in way.tags]
        out.append("  </way>")
    for lid in sorted(scene.lanelets):
        ll = scene.lanelets[lid]
        out.append(f'  <relation id="{lid}" visible="true" version="1">')
        out.append(f'    <member type="way" ref="{ll.left}" role="left" />')
        out.append(f'    <member type="way" ref="{ll.right}" role="right" />')
        out += [f'    <member type="relation" ref="{r}" role="regulatory_element" />' for r in ll.regulatory_elements]
        for k, v in (("location", "urban"), ("one_way", "yes"), ("region", _REGION), ("subtype", "road"),
                     ("type", "lanelet")):
            out.append(f'    <tag k="{k}" v="{v}" />')
        out.append("  </relation>")
    out.append(f'  <relation id="{scene.speed_limit_id}" visible="true" version="1">')
    out += ['    <tag k="sign_type" v="25mph" />', '    <tag k="subtype" v="speed_limit" />',
            '    <tag k="type" v="regulatory_element" />', "  </relation>"]
    for rid in sorted(scene.right_of_way):
        row = scene.right_of_way[rid]
        out.append(f'  <relation id="{rid}" visible="true" version="1">')
        out.append(f'    <member type="way" ref="{row.ref_line}" role="ref_line" />')
        out.append(f'    <member type="way" ref="{row.refers}" role="refers" />')
        out += [f'    <member type="relation" ref="{r}" role="right_of_way" />' for r in row.right_of_way]
        out += [f'    <member type="relation" ref="{r}" role="yield" />' for r in row.yield_]
        out += ['    <tag k="subtype" v="right_of_way" />', '    <tag k="type" v="regulatory_element" />',
                "  </relation>"]
    out.append("</osm>")
    return "\n".join(out) + "\n"
