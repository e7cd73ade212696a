"""The synthetic roundabout's geometry and its SUMO network.

Local metres in the INTERACTION frame (UTM zone 31N minus the UTM of lat 0, lon 0): the ring, the
four arms, their speed limits, the projection to lat/lon, and the netconvert plain-XML network
built from them. The SUMO tools run as subprocesses (no libsumo, no traci).
"""

from __future__ import annotations

import math
import subprocess
from pathlib import Path

import numpy as np
from pyproj import Transformer

from converters.errors import ConversionError
from converters.sumo_home import sumo_binary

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


def run_tool(cmd: list[str], what: str) -> None:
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
    run_tool(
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
