"""The embedded synthetic default scene ``SYN_Roundabout``.

A single-lane, four-arm roundabout written as an INTERACTION-style Lanelet2 map plus recordings in
the INTERACTION CSV layout, produced by simulating traffic on it with SUMO (10 Hz, heterogeneous
drivers, real yielding at the entries). It is what a fresh machine without the licensed dataset
runs, and a round-trip target for the converter (``ground_truth_NNN.json`` holds the lanelet
sequence every simulated vehicle drove on).

Map and traffic are consistent by construction: the SUMO network is built first (plain XML +
``netconvert``), and every lanelet is derived from one SUMO lane -- a normal lane, or the chain of
internal lanes of one junction connection (the "passage" lanelets). A lanelet's centre line is the
SUMO lane shape; its bounds are that shape offset by +-``LANE_WIDTH``/2, with the end nodes shared
between predecessor and successor (Lanelet2 connectivity).

Regenerate the committed copy with::

    python -m converters.synthetic --out scenarios/synthetic

The module runs the ``sumo``/``netconvert`` binaries as subprocesses (no libsumo, no traci).
"""

from __future__ import annotations

import argparse
import math
import shutil
import subprocess
import sys
import tempfile
import time
from dataclasses import dataclass, field
from pathlib import Path
from typing import Iterator, Sequence

import numpy as np
from lxml import etree
from pyproj import Transformer

from shail_sumo.errors import ConversionError, InputError
from shail_sumo.sumo_home import sumo_binary

__all__ = [
    "SCENE_NAME",
    "CENTER",
    "RING_RADIUS",
    "LANE_WIDTH",
    "ARM_NAMES",
    "FRAME_MS",
    "CSV_HEADER",
    "SceneMap",
    "Lanelet",
    "Way",
    "RightOfWay",
    "build_network",
    "build_scene_map",
    "generate_synthetic_scene",
    "local_to_latlon",
    "latlon_to_local",
    "osm_text",
]

SCENE_NAME = "SYN_Roundabout"
"""Scene name; the files are ``maps/SYN_Roundabout.osm`` and ``recorded_trackfiles/SYN_Roundabout/``."""

# ----------------------------------------------------------------------------------------------
# Geometry (local metres, the INTERACTION frame: UTM zone 31N minus the UTM of lat 0, lon 0)
# ----------------------------------------------------------------------------------------------
CENTER: tuple[float, float] = (1000.0, 1000.0)
"""Centre of the ring in local metres (INTERACTION scenes sit around (1000, 1000))."""
RING_RADIUS = 24.0
"""Radius of the ring's lane centre line in metres."""
LANE_WIDTH = 4.0
"""Width of every lane (and lanelet) in metres."""
ARM_NAMES: tuple[str, ...] = ("E", "N", "W", "S")
"""The four arms in counter-clockwise order (traffic circulates counter-clockwise)."""
ARM_ANGLES_DEG: tuple[float, ...] = (-4.0, 87.0, 183.0, 268.0)
"""Direction of each arm's axis from the centre (math convention, degrees): slightly non-orthogonal."""
ARM_LENGTH = 90.0
"""Distance from the ring centre line to the far end of each arm, in metres."""
LANE_OFFSET = 3.0
"""Lateral offset of each arm lane's centre line from the arm axis (2 m painted median)."""
APPROACH_DISTANCE = RING_RADIUS + 14.0
"""Distance from the centre where the straight arm lanes start to curve into/out of the ring."""
SPLIT_ANGLE_DEG = 22.0
"""Entries join the ring at arm angle + this, exits leave it at arm angle - this."""
ENTRY_ANGLE_DEG = 45.0
"""Angle between an entry's (exit's) direction and the ring tangent where they meet."""
JUNCTION_RADIUS = 1.5
"""netconvert corner radius of the ring junctions (smaller = more compact junctions)."""
ARM_SPEED = 11.176
"""Arm speed limit in m/s (25 mph, the map's ``speed_limit`` element, as in DR_USA_Roundabout_FT)."""
RING_SPEED = 8.5
"""Simulation speed on the ring in m/s (models curvature; the legal limit stays 25 mph)."""

# ----------------------------------------------------------------------------------------------
# Recordings
# ----------------------------------------------------------------------------------------------
STEP_S = 0.1
"""Simulation step and recording period (10 Hz, like INTERACTION)."""
FRAME_MS = 100
"""Milliseconds per frame."""
CSV_HEADER = "track_id,frame_id,timestamp_ms,agent_type,x,y,vx,vy,psi_rad,length,width"
"""The INTERACTION track CSV header."""
ARRIVAL_RATE = 0.5
"""Mean total arrival rate over all four entries in vehicles per second (about 150 per 300 s)."""
MIN_HEADWAY_S = 1.2
"""Minimum time between two arrivals on the same entry (shifted-exponential headways)."""
TURN_SHARES: dict[int, float] = {1: 0.30, 2: 0.42, 3: 0.24, 0: 0.04}
"""Mean share of each movement by arm offset: 1 right, 2 through, 3 left, 0 U-turn."""

_SALT = 0x5A4E  # separates the demand RNG stream from plain seeds
_REGION = "us-ca"
_ORIGIN_CRS = "EPSG:4326"
_UTM_CRS = "EPSG:32631"  # WGS84 / UTM zone 31N: the zone of lat 0, lon 0


# ==============================================================================================
# Projection
# ==============================================================================================
_FWD = Transformer.from_crs(_ORIGIN_CRS, _UTM_CRS, always_xy=True)
_INV = Transformer.from_crs(_UTM_CRS, _ORIGIN_CRS, always_xy=True)
_E0, _N0 = _FWD.transform(0.0, 0.0)


def local_to_latlon(x: float, y: float) -> tuple[float, float]:
    """Local metres -> (lat, lon) in degrees: inverse UTM 31N of (x + E0, y + N0)."""
    lon, lat = _INV.transform(x + _E0, y + _N0)
    return float(lat), float(lon)


def latlon_to_local(lat: float, lon: float) -> tuple[float, float]:
    """(lat, lon) in degrees -> local metres: UTM 31N minus the UTM of (lat 0, lon 0)."""
    e, n = _FWD.transform(lon, lat)
    return float(e - _E0), float(n - _N0)


def _fmt_deg(v: float) -> str:
    """A latitude/longitude with 12 significant digits (about 1e-9 m at this scene's coordinates)."""
    return format(v, ".12g")


def _fmt3(v: float) -> str:
    """A number the way INTERACTION CSVs write it: 3 decimals, trailing zeros and dot stripped."""
    s = f"{v:.3f}".rstrip("0").rstrip(".")
    return s if s else "0"


def _fmt2(v: float) -> str:
    """Length/width style (2 decimals, trailing zeros stripped)."""
    s = f"{v:.2f}".rstrip("0").rstrip(".")
    return s if s else "0"


# ==============================================================================================
# SUMO network
# ==============================================================================================
def _arm_vectors(i: int) -> tuple[np.ndarray, np.ndarray, float]:
    """Outward unit vector, its counter-clockwise normal and the angle (rad) of arm ``i``."""
    th = math.radians(ARM_ANGLES_DEG[i])
    u = np.array([math.cos(th), math.sin(th)])
    return u, np.array([-u[1], u[0]]), th


def _ring_point(angle: float) -> np.ndarray:
    """The point of the ring centre line at ``angle`` (rad)."""
    return np.array(CENTER) + RING_RADIUS * np.array([math.cos(angle), math.sin(angle)])


def _rotate(v: np.ndarray, angle: float) -> np.ndarray:
    """``v`` rotated counter-clockwise by ``angle`` (rad)."""
    c, s = math.cos(angle), math.sin(angle)
    return np.array([c * v[0] - s * v[1], s * v[0] + c * v[1]])


def _bezier(p0: np.ndarray, p1: np.ndarray, p2: np.ndarray, p3: np.ndarray, n: int = 14) -> np.ndarray:
    """``n`` points of the cubic Bezier curve p0..p3."""
    t = np.linspace(0.0, 1.0, n)[:, None]
    return (1 - t) ** 3 * p0 + 3 * (1 - t) ** 2 * t * p1 + 3 * (1 - t) * t**2 * p2 + t**3 * p3


def _arc(a0: float, a1: float, step_deg: float = 3.0) -> np.ndarray:
    """Ring centre-line points from angle ``a0`` counter-clockwise to ``a1`` (rad)."""
    while a1 <= a0:
        a1 += 2 * math.pi
    n = max(2, int(math.ceil((a1 - a0) / math.radians(step_deg))) + 1)
    return np.array([_ring_point(a) for a in np.linspace(a0, a1, n)])


def _shape(pts: np.ndarray) -> str:
    """A SUMO ``shape`` attribute (mm precision)."""
    return " ".join(f"{x:.3f},{y:.3f}" for x, y in pts)


def _plain_network_xml() -> tuple[str, str]:
    """The netconvert plain-XML inputs (nodes, edges) of the roundabout.

    Per arm ``i``: entry edge ``entry{i}`` (``in{i}`` -> merge node ``m{i}``), exit edge ``exit{i}``
    (diverge node ``d{i}`` -> ``out{i}``); on the ring the short edge ``ringS{i}`` (``d{i}`` ->
    ``m{i}``, beside the splitter island) and the long edge ``ringL{i}`` (``m{i}`` -> ``d{i+1}``).
    Ring edges have priority 3, exits 2, entries 1, and a ``<roundabout>`` element, so entering
    vehicles yield to circulating ones.
    """
    split = math.radians(SPLIT_ANGLE_DEG)
    phi = math.radians(ENTRY_ANGLE_DEG)
    centre = np.array(CENTER)
    nodes: list[tuple[str, np.ndarray]] = []
    edges: list[tuple[str, str, str, np.ndarray, int, float]] = []
    for i in range(4):
        u, n, th = _arm_vectors(i)
        a_m, a_d = th + split, th - split
        merge, diverge = _ring_point(a_m), _ring_point(a_d)
        tan_m = np.array([-math.sin(a_m), math.cos(a_m)])
        tan_d = np.array([-math.sin(a_d), math.cos(a_d)])
        arrive = _rotate(tan_m, phi)  # entering direction at the merge (points inwards)
        leave = _rotate(tan_d, -phi)  # leaving direction at the diverge (points outwards)
        far_in = centre + (RING_RADIUS + ARM_LENGTH) * u + LANE_OFFSET * n
        near_in = centre + APPROACH_DISTANCE * u + LANE_OFFSET * n
        k = 0.45 * float(np.linalg.norm(merge - near_in))
        entry = np.vstack([far_in[None], _bezier(near_in, near_in - k * u, merge - k * arrive, merge)])
        near_out = centre + APPROACH_DISTANCE * u - LANE_OFFSET * n
        far_out = centre + (RING_RADIUS + ARM_LENGTH) * u - LANE_OFFSET * n
        k = 0.45 * float(np.linalg.norm(near_out - diverge))
        exit_ = np.vstack([_bezier(diverge, diverge + k * leave, near_out - k * u, near_out), far_out[None]])
        nodes += [(f"in{i}", far_in), (f"out{i}", far_out), (f"d{i}", diverge), (f"m{i}", merge)]
        edges += [
            (f"entry{i}", f"in{i}", f"m{i}", entry, 1, ARM_SPEED),
            (f"exit{i}", f"d{i}", f"out{i}", exit_, 2, ARM_SPEED),
            (f"ringS{i}", f"d{i}", f"m{i}", _arc(a_d, a_m), 3, RING_SPEED),
        ]
    for i in range(4):
        j = (i + 1) % 4
        a0 = math.radians(ARM_ANGLES_DEG[i]) + split
        a1 = math.radians(ARM_ANGLES_DEG[j]) - split
        edges.append((f"ringL{i}", f"m{i}", f"d{j}", _arc(a0, a1), 3, RING_SPEED))

    nod = ["<nodes>"]
    for name, p in nodes:
        ring = name[0] in "dm"
        typ = "priority" if ring else "dead_end"
        radius = f' radius="{JUNCTION_RADIUS}"' if ring else ""
        nod.append(f'    <node id="{name}" x="{p[0]:.3f}" y="{p[1]:.3f}" type="{typ}"{radius}/>')
    nod.append("</nodes>")
    edg = ["<edges>"]
    for eid, a, b, pts, prio, speed in edges:
        edg.append(
            f'    <edge id="{eid}" from="{a}" to="{b}" priority="{prio}" numLanes="1" speed="{speed}" '
            f'width="{LANE_WIDTH}" spreadType="center" shape="{_shape(pts)}"/>'
        )
    ring_nodes = " ".join(f"d{i} m{i}" for i in range(4))
    ring_edges = " ".join(f"ringS{i} ringL{i}" for i in range(4))
    edg.append(f'    <roundabout nodes="{ring_nodes}" edges="{ring_edges}"/>')
    edg.append("</edges>")
    return "\n".join(nod) + "\n", "\n".join(edg) + "\n"


def _run(cmd: list[str], what: str) -> None:
    """Run a SUMO tool; raise :class:`ConversionError` with its stderr tail on failure."""
    proc = subprocess.run(cmd, capture_output=True, text=True)
    if proc.returncode != 0:
        tail = (proc.stderr or proc.stdout).strip().splitlines()[-3:]
        raise ConversionError(f"{what} failed (exit {proc.returncode}): {' | '.join(tail)}")


def build_network(work_dir: Path) -> Path:
    """Write the plain-XML network into ``work_dir``, run netconvert, return the ``.net.xml`` path."""
    work_dir.mkdir(parents=True, exist_ok=True)
    nod, edg = _plain_network_xml()
    (work_dir / "syn.nod.xml").write_text(nod)
    (work_dir / "syn.edg.xml").write_text(edg)
    net = work_dir / "syn.net.xml"
    _run(
        [
            sumo_binary("netconvert"),
            "--node-files", str(work_dir / "syn.nod.xml"),
            "--edge-files", str(work_dir / "syn.edg.xml"),
            "--output-file", str(net),
            "--offset.disable-normalization", "true",
            "--no-turnarounds", "true",
            "--junctions.internal-link-detail", "16",
            "--no-warnings", "true",
        ],
        "netconvert",
    )
    return net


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


# ==============================================================================================
# Demand
# ==============================================================================================
@dataclass(frozen=True)
class _Vehicle:
    """One simulated vehicle: departure, movement, dimensions and its own vType."""

    id: str
    depart: float
    origin: int
    destination: int
    length: float
    width: float
    vtype: str  # the <vType .../> element text


def _route_edges(origin: int, destination: int) -> list[str]:
    """SUMO edges from entry ``origin`` to exit ``destination`` (counter-clockwise)."""
    edges = [f"entry{origin}", f"ringL{origin}"]
    k = (origin + 1) % 4
    while k != destination:
        edges += [f"ringS{k}", f"ringL{k}"]
        k = (k + 1) % 4
    edges.append(f"exit{destination}")
    return edges


def _demand(seed: int, duration_s: float) -> list[_Vehicle]:
    """Vehicles (arrival times, movements, individual driver/vehicle parameters) of one recording."""
    rng = np.random.default_rng([seed, _SALT])
    shares = rng.uniform(0.7, 1.3, size=4)
    rates = ARRIVAL_RATE * shares / shares.sum()
    offsets = np.array(sorted(TURN_SHARES))
    arrivals: list[tuple[float, int]] = []
    for arm in range(4):
        mean_gap = 1.0 / rates[arm] - MIN_HEADWAY_S
        t = float(rng.uniform(0.0, 4.0))
        while t < duration_s - 1.0:
            arrivals.append((round(t, 1), arm))
            t += MIN_HEADWAY_S + float(rng.exponential(mean_gap))
    arrivals.sort()
    turn_p = np.array([TURN_SHARES[o] for o in offsets])
    vehicles = []
    for idx, (t, arm) in enumerate(arrivals):
        vid = f"v{idx:04d}"
        offset = int(rng.choice(offsets, p=turn_p))
        length = round(float(np.clip(rng.normal(4.6, 0.35), 3.8, 5.5)), 2)
        width = round(float(np.clip(1.62 + 0.26 * (length - 3.8) + rng.normal(0.0, 0.05), 1.6, 2.1)), 2)
        params = {
            "accel": rng.uniform(1.5, 3.5),
            "decel": rng.uniform(3.5, 5.0),
            "tau": rng.uniform(0.8, 2.0),
            "minGap": rng.uniform(1.5, 3.0),
            "sigma": rng.uniform(0.2, 0.6),
            "speedFactor": float(np.clip(rng.normal(1.0, 0.08), 0.8, 1.2)),
            "jmTimegapMinor": rng.uniform(0.6, 1.8),
            "impatience": rng.uniform(0.0, 0.3),
        }
        attrs = " ".join(f'{k}="{v:.3f}"' for k, v in params.items())
        vtype = (f'<vType id="t{vid}" vClass="passenger" length="{length:.2f}" width="{width:.2f}" '
                 f'speedDev="0" emergencyDecel="9" {attrs}/>')
        vehicles.append(_Vehicle(vid, t, arm, (arm + offset) % 4, length, width, vtype))
    return vehicles


def _routes_xml(vehicles: Sequence[_Vehicle]) -> str:
    """The SUMO route file: one vType and one vehicle with an explicit route per vehicle."""
    out = ["<routes>"]
    for v in vehicles:
        out.append("    " + v.vtype)
        out.append(f'    <vehicle id="{v.id}" type="t{v.id}" depart="{v.depart:.1f}" departLane="0" '
                   f'departPos="base" departSpeed="max">')
        out.append(f'        <route edges="{" ".join(_route_edges(v.origin, v.destination))}"/>')
        out.append("    </vehicle>")
    out.append("</routes>")
    return "\n".join(out) + "\n"


def _simulate(net: Path, vehicles: Sequence[_Vehicle], work: Path, seed: int, duration_s: float) -> Path:
    """Run SUMO headless; return the FCD output path."""
    routes = work / f"syn_{seed}.rou.xml"
    routes.write_text(_routes_xml(vehicles))
    fcd = work / f"syn_{seed}.fcd.xml"
    _run(
        [
            sumo_binary("sumo"),
            "--net-file", str(net),
            "--route-files", str(routes),
            "--begin", "0",
            "--end", f"{duration_s:.1f}",
            "--step-length", f"{STEP_S}",
            "--seed", str(seed),
            "--time-to-teleport", "-1",
            "--collision.action", "warn",
            "--fcd-output", str(fcd),
            "--fcd-output.attributes", "x,y,angle,speed,lane,pos",
            "--precision", "6",
            "--threads", "1",
            "--no-step-log", "true",
            "--duration-log.disable", "true",
            "--no-warnings", "true",
            "--log", str(work / f"syn_{seed}.log"),
        ],
        "sumo",
    )
    return fcd


# ==============================================================================================
# FCD -> INTERACTION CSV + ground truth
# ==============================================================================================
def _iter_fcd(fcd: Path) -> Iterator[tuple[float, list[etree._Element]]]:
    """(time, vehicle elements) per FCD time step, streaming."""
    for _, step in etree.iterparse(str(fcd), tag="timestep"):
        yield float(step.get("time")), list(step.iter("vehicle"))
        step.clear()


@dataclass
class _Track:
    """A vehicle's recorded rows and its progress along its route's lanelets."""

    vehicle: _Vehicle
    rows: list[str] = field(default_factory=list)
    first_frame: int = 0
    order: int = 0
    sequence: list[int] = field(default_factory=list)  # lanelets along the route
    offsets: dict[str, float] = field(default_factory=dict)  # SUMO lane -> distance of its start
    bounds: list[float] = field(default_factory=list)  # cumulative lanelet end distances
    last_index: int = 0


def _route_layout(scene: SceneMap, edges: Sequence[str]) -> tuple[list[int], dict[str, float], list[float]]:
    """Lanelet sequence, lane start distances and lanelet end distances along a route."""
    sequence: list[int] = []
    offsets: dict[str, float] = {}
    ends: list[float] = []
    dist = 0.0
    for k, edge in enumerate(edges):
        items = [scene.edge_lanelet[edge]]
        if k + 1 < len(edges):
            items.append(scene.passage_lanelet[(edge, edges[k + 1])])
        for lid in items:
            sequence.append(lid)
            for lane in scene.lanelets[lid].sumo_lanes:
                offsets[lane] = dist
                dist += scene.lane_length[lane]
            ends.append(dist)
    return sequence, offsets, ends


def _tracks(fcd: Path, vehicles: Sequence[_Vehicle], scene: SceneMap, duration_s: float) -> tuple[str, str, int]:
    """The CSV text, the ground-truth JSON text and the number of tracks of one recording."""
    by_id = {v.id: v for v in vehicles}
    tracks: dict[str, _Track] = {}
    last_frame = int(round(duration_s / STEP_S))
    seen = 0
    for t, vehs in _iter_fcd(fcd):
        frame = int(round(t / STEP_S)) + 1
        if frame > last_frame:
            break
        for el in vehs:
            vid = el.get("id")
            tr = tracks.get(vid)
            if tr is None:
                v = by_id[vid]
                seq, offs, ends = _route_layout(scene, _route_edges(v.origin, v.destination))
                tr = tracks[vid] = _Track(v, first_frame=frame, order=seen, sequence=seq, offsets=offs, bounds=ends)
                seen += 1
            v = tr.vehicle
            speed = float(el.get("speed"))
            psi = math.radians(90.0 - float(el.get("angle")))
            psi = math.atan2(math.sin(psi), math.cos(psi))
            if psi <= -math.pi:
                psi += 2 * math.pi
            c, s = math.cos(psi), math.sin(psi)
            x = float(el.get("x")) - 0.5 * v.length * c
            y = float(el.get("y")) - 0.5 * v.length * s
            tr.rows.append(
                f"{frame},{frame * FRAME_MS},car,{_fmt3(x)},{_fmt3(y)},{_fmt3(speed * c)},{_fmt3(speed * s)},"
                f"{_fmt3(psi)},{_fmt2(v.length)},{_fmt2(v.width)}"
            )
            # lanelet of the vehicle centre: distance along the route minus half the length
            centre_dist = tr.offsets[el.get("lane")] + float(el.get("pos")) - 0.5 * v.length
            idx = int(np.searchsorted(tr.bounds, centre_dist, side="left"))
            tr.last_index = max(tr.last_index, min(idx, len(tr.sequence) - 1))
    ordered = sorted(tracks.values(), key=lambda tr: (tr.first_frame, tr.order))
    csv_lines = [CSV_HEADER]
    gt_lines = []
    for track_id, tr in enumerate(ordered, start=1):
        csv_lines += [f"{track_id},{row}" for row in tr.rows]
        ids = ", ".join(str(lid) for lid in tr.sequence[: tr.last_index + 1])
        gt_lines.append(f'  "{track_id}": [{ids}]')
    gt = "{\n" + ",\n".join(gt_lines) + "\n}\n"
    return "\n".join(csv_lines) + "\n", gt, len(ordered)


# ==============================================================================================
# Scene generation
# ==============================================================================================
def _readme(summary: dict) -> str:
    """The data root's README (deterministic: no timings, no paths)."""
    rec_rows = "\n".join(
        f"| {r:03d} | {info['seed']} | {info['vehicles']} | {info['frames']} |"
        for r, info in summary["recordings"].items()
    )
    arms = ", ".join(f"{n} {a:g}" for n, a in zip(ARM_NAMES, ARM_ANGLES_DEG))
    shares = " / ".join(f"{TURN_SHARES[k]:g}" for k in (1, 2, 3, 0))
    return f"""# {SCENE_NAME}: the embedded synthetic default scene

A synthetic single-lane four-arm roundabout written as an INTERACTION-style Lanelet2 map, plus
recordings in the INTERACTION CSV layout made by simulating traffic on it with SUMO. It is what a
machine without the licensed INTERACTION dataset runs (`--data-root scenarios/synthetic --scene
{SCENE_NAME}`), and a round-trip target for the converter. Everything here is generated by
`converters/synthetic.py`; nothing comes from the dataset.

- Ring: centre-line radius {RING_RADIUS:g} m around local ({CENTER[0]:g}, {CENTER[1]:g}), one lane of
  {LANE_WIDTH:g} m, counter-clockwise traffic.
- Arms (direction from the centre, degrees): {arms}; each a two-way road of about {ARM_LENGTH:g} m
  with one entry and one exit lane ({LANE_OFFSET:g} m either side of the axis).

```
maps/{SCENE_NAME}.osm                                     Lanelet2 map (lat/lon)
recorded_trackfiles/{SCENE_NAME}/vehicle_tracks_NNN.csv  INTERACTION track CSV
recorded_trackfiles/{SCENE_NAME}/ground_truth_NNN.json   {{"track_id": [lanelet ids in driving order]}}
```

## How it was generated

```
python -m converters.synthetic --out scenarios/synthetic
```

Defaults: `--recordings 0 1 2 3 4 --duration 300 --seed-base 0`. Recording NNN uses seed
`seed_base + NNN`, both for the demand (numpy) and for SUMO's `--seed`. The same seeds with the
same SUMO (eclipse-sumo 1.28) and numpy give byte-identical files; all five take a few seconds.

| recording | seed | vehicles | frames (10 Hz) |
|---|---|---|---|
{rec_rows}

1. Network: plain-XML nodes and edges (`spreadType="center"`, ring priority 3, exits 2, entries
   1, a `<roundabout>` element), built with `netconvert --offset.disable-normalization true
   --no-turnarounds true --junctions.internal-link-detail 16` (corner radius {JUNCTION_RADIUS:g} m at
   the ring junctions).
2. Map: derived from that network. One lanelet per SUMO lane and one passage lanelet per junction
   connection (its internal lanes); centre line = SUMO lane shape, bounds = centre line offset by
   {LANE_WIDTH / 2:g} m to either side, end nodes shared with the successor. Every simulated
   vehicle is therefore inside its lanelets. Projection: local x, y = UTM zone 31N (WGS84) of the
   node minus the UTM of (lat 0, lon 0), lat/lon written with 12 significant digits.
3. Demand: Poisson arrivals per entry (minimum headway {MIN_HEADWAY_S:g} s, about
   {ARRIVAL_RATE * 300:.0f} vehicles per 300 s, arm shares drawn per seed); movements right /
   through / left / U-turn = {shares}; an individual vType per vehicle (accel 1.5-3.5, decel
   3.5-5, tau 0.8-2, minGap 1.5-3, sigma 0.2-0.6, speedFactor N(1, 0.08) within 0.8-1.2,
   jmTimegapMinor 0.6-1.8, impatience 0-0.3, length 3.8-5.5 m, width 1.6-2.1 m). Speeds:
   arms {ARM_SPEED:g} m/s (25 mph, the map's speed limit), ring {RING_SPEED:g} m/s.
4. Simulation: SUMO, step 0.1 s, `--time-to-teleport -1`, FCD output every step; entering
   vehicles yield to circulating ones.
5. CSV: x, y = vehicle centre (SUMO's front position minus half the length along the heading);
   psi_rad = radians(90 - SUMO angle) in (-pi, pi]; vx, vy = speed (cos psi, sin psi);
   frame_id = time / 0.1 s + 1, timestamp_ms = 100 frame_id; track ids in order of appearance;
   each vehicle from its insertion until it leaves the network or the recording ends (the scene
   starts empty). All agents are `car`.
6. Ground truth: the vehicle's route expanded with its junction passages, up to the lanelet its
   centre reached last.

## Lanelets and regulatory elements

Lanelet ids for arm i (E=0, N=1, W=2, S=3), base 30000 + 8 i:

| offset | lanelet |
|---|---|
| +0 | entry (arm approach) |
| +1 | entry passage (junction, yields) |
| +2 | exit passage (junction, diverges from the ring) |
| +3 | exit |
| +4 | ring passage at the exit diverge |
| +5 | ring beside the splitter island |
| +6 | ring passage at the entry merge (right of way) |
| +7 | ring up to the next arm |

Regulatory elements: 50000 speed limit 25 mph (referenced by all lanelets); 50001 + i right of way
at arm i: `yield` = entry passage 30000 + 8 i + 1, `right_of_way` = ring passage 30000 + 8 i + 6
(both end on the start nodes of ring lanelet 30000 + 8 i + 7), `ref_line` = the dashed yield line
at the start of the entry passage, `refers` = a YIELD sign (`traffic_sign`, `usR1-2`).
"""


def _prepare_target(out_root: Path) -> None:
    """Refuse to replace a folder that is not a previous synthetic output."""
    if out_root.exists():
        if not out_root.is_dir():
            raise InputError(f"--out {out_root} exists and is not a folder; pass a folder for the scene")
        extra = sorted(p.name for p in out_root.iterdir() if p.name not in {"maps", "recorded_trackfiles", "README.md"})
        if extra:
            raise InputError(
                f"--out {out_root} holds {', '.join(extra)}, not a synthetic scene; pass an empty or synthetic folder"
            )


def generate_synthetic_scene(
    out_root: Path,
    *,
    recordings: Sequence[int] = (0, 1, 2, 3, 4),
    duration_s: float = 300.0,
    seed_base: int = 0,
) -> dict:
    """Build the map, simulate the recordings and write the data root ``out_root`` atomically.

    ``out_root`` is laid out like the INTERACTION dataset (``maps/``, ``recorded_trackfiles/``) plus
    a README. Recording ``r`` uses seed ``seed_base + r``. Everything is built in a temporary folder
    next to ``out_root`` that then replaces it. Returns a summary: scene name, lanelet count, per
    recording its seed, vehicles and frames, and the wall time in seconds.
    """
    out_root = Path(out_root)
    if duration_s <= 0:
        raise InputError(f"duration_s={duration_s} must be positive")
    if not recordings or len(set(recordings)) != len(recordings) or min(recordings) < 0:
        raise InputError(f"recordings={list(recordings)} must be distinct non-negative numbers")
    _prepare_target(out_root)
    started = time.perf_counter()
    out_root.parent.mkdir(parents=True, exist_ok=True)
    staging = Path(tempfile.mkdtemp(prefix=f".{out_root.name}.", dir=out_root.parent))
    try:
        with tempfile.TemporaryDirectory(prefix="syn_sumo_") as tmp:
            work = Path(tmp)
            net = build_network(work)
            scene = build_scene_map(net)
            (staging / "maps").mkdir()
            (staging / "maps" / f"{SCENE_NAME}.osm").write_text(osm_text(scene))
            rec_dir = staging / "recorded_trackfiles" / SCENE_NAME
            rec_dir.mkdir(parents=True)
            summary: dict = {"scene": SCENE_NAME, "lanelets": len(scene.lanelets), "duration_s": duration_s,
                             "recordings": {}}
            for rec in sorted(recordings):
                seed = seed_base + rec
                vehicles = _demand(seed, duration_s)
                fcd = _simulate(net, vehicles, work, seed, duration_s)
                csv_text, gt_text, count = _tracks(fcd, vehicles, scene, duration_s)
                (rec_dir / f"vehicle_tracks_{rec:03d}.csv").write_text(csv_text)
                (rec_dir / f"ground_truth_{rec:03d}.json").write_text(gt_text)
                summary["recordings"][rec] = {"seed": seed, "vehicles": count,
                                              "frames": int(round(duration_s / STEP_S))}
                fcd.unlink()
        (staging / "README.md").write_text(_readme(summary))
        staging.chmod(0o755)  # mkdtemp makes it private
        backup = None
        if out_root.exists():
            backup = out_root.with_name(f".{out_root.name}.old-{staging.name.rsplit('.', 1)[-1]}")
            out_root.rename(backup)
        staging.rename(out_root)
        if backup is not None:
            shutil.rmtree(backup)
    except BaseException:
        shutil.rmtree(staging, ignore_errors=True)
        raise
    summary["seconds"] = round(time.perf_counter() - started, 2)
    return summary


def main(argv: Sequence[str] | None = None) -> int:
    """``python -m converters.synthetic --out scenarios/synthetic``: regenerate the scene."""
    parser = argparse.ArgumentParser(prog="python -m converters.synthetic", description=__doc__.splitlines()[0])
    parser.add_argument("--out", type=Path, required=True, help="data root to (re)write, e.g. scenarios/synthetic")
    parser.add_argument("--recordings", type=int, nargs="+", default=[0, 1, 2, 3, 4], help="recording numbers")
    parser.add_argument("--duration", type=float, default=300.0, help="seconds per recording (default 300)")
    parser.add_argument("--seed-base", type=int, default=0, help="recording r uses seed seed_base + r")
    args = parser.parse_args(argv)
    try:
        summary = generate_synthetic_scene(args.out, recordings=args.recordings, duration_s=args.duration,
                                           seed_base=args.seed_base)
    except (InputError, ConversionError) as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 2
    per = ", ".join(f"{r:03d}: {info['vehicles']}" for r, info in summary["recordings"].items())
    print(f"{SCENE_NAME}: {summary['lanelets']} lanelets; vehicles per recording {per}; "
          f"{summary['seconds']} s -> {args.out}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
