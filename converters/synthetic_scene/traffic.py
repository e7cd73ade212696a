"""The traffic of the synthetic roundabout's recordings: the demand of one recording, its SUMO
simulation, and the FCD output written as an INTERACTION track CSV plus the ground truth (the
lanelet sequence every simulated vehicle drove on)."""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from pathlib import Path
from typing import Iterator, Sequence

import numpy as np
from lxml import etree

from converters.sumo_home import sumo_binary
from converters.synthetic_scene.geometry import run_tool
from converters.synthetic_scene.lanelets import SceneMap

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


def _fmt3(v: float) -> str:
    """A number the way INTERACTION CSVs write it: 3 decimals, trailing zeros and dot stripped."""
    s = f"{v:.3f}".rstrip("0").rstrip(".")
    return s if s else "0"


def _fmt2(v: float) -> str:
    """Length/width style (2 decimals, trailing zeros stripped)."""
    s = f"{v:.2f}".rstrip("0").rstrip(".")
    return s if s else "0"


# ==============================================================================================
# Demand
# ==============================================================================================
@dataclass(frozen=True)
class Vehicle:
    """One simulated vehicle: departure, movement, dimensions and its own vType."""

    id: str
    depart: float
    origin: int
    destination: int
    length: float
    width: float
    vtype: str  # the <vType .../> element text


def route_edges(origin: int, destination: int) -> list[str]:
    """SUMO edges from entry ``origin`` to exit ``destination`` (counter-clockwise)."""
    edges = [f"entry{origin}", f"ringL{origin}"]
    k = (origin + 1) % 4
    while k != destination:
        edges += [f"ringS{k}", f"ringL{k}"]
        k = (k + 1) % 4
    edges.append(f"exit{destination}")
    return edges


def demand(seed: int, duration_s: float) -> list[Vehicle]:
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
        vehicles.append(Vehicle(vid, t, arm, (arm + offset) % 4, length, width, vtype))
    return vehicles


def _routes_xml(vehicles: Sequence[Vehicle]) -> str:
    """The SUMO route file: one vType and one vehicle with an explicit route per vehicle."""
    out = ["<routes>"]
    for v in vehicles:
        out.append("    " + v.vtype)
        out.append(f'    <vehicle id="{v.id}" type="t{v.id}" depart="{v.depart:.1f}" departLane="0" '
                   f'departPos="base" departSpeed="max">')
        out.append(f'        <route edges="{" ".join(route_edges(v.origin, v.destination))}"/>')
        out.append("    </vehicle>")
    out.append("</routes>")
    return "\n".join(out) + "\n"


def simulate(net: Path, vehicles: Sequence[Vehicle], work: Path, seed: int, duration_s: float) -> Path:
    """Run SUMO headless; return the FCD output path."""
    routes = work / f"syn_{seed}.rou.xml"
    routes.write_text(_routes_xml(vehicles))
    fcd = work / f"syn_{seed}.fcd.xml"
    run_tool(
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

    vehicle: Vehicle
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


def recording_texts(fcd: Path, vehicles: Sequence[Vehicle], scene: SceneMap, duration_s: float) -> tuple[str, str, int]:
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
                seq, offs, ends = _route_layout(scene, route_edges(v.origin, v.destination))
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
