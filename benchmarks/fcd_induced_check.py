"""An independent check of the induced-collision metric on exported FCD traces.

    python benchmarks/fcd_induced_check.py --fcd DIR --tracks vehicle_tracks_NNN.csv [--json OUT]

``DIR`` is an ``export-fcd --egos`` directory (one trace per ego and ``summary.csv``), ``--tracks``
the recording's INTERACTION CSV it was exported from. Nothing of the package is used: the traces are
read with the standard library's XML parser, vehicle sizes and recorded poses come from the CSV, and
boxes are tested with a separating-axis test of their own. Per trace: does some pair of non-ego
vehicles overlap (by more than 1e-6 m along every axis) at a timestep where the recording has the same
two apart (or one of them not recorded then)? That is the episode's induced collision; the script
compares it with the ``induced_collision`` column ``export-fcd`` wrote (the simulator's metric) and
prints both rates and every disagreement. FCD rounds positions to 0.01 m, so a contact within a
centimetre of touching can read differently: an episode whose deepest induced overlap in the traces
is below :data:`ROUNDING` (or that the simulator flags and the traces show within it) is listed
under ``within_rounding``, not as a disagreement; the exit code is 1 if any disagreement remains.
"""

from __future__ import annotations

import argparse
import csv
import json
import math
import sys
import xml.etree.ElementTree as ET
from pathlib import Path

TOL = 1e-6
#: FCD's position rounding (m): overlaps shallower than this can be the rounding's
ROUNDING = 0.01


def _corners(x: float, y: float, h: float, length: float, width: float) -> list[tuple[float, float]]:
    c, s = math.cos(h), math.sin(h)
    out = []
    for a, b in ((1, 1), (1, -1), (-1, -1), (-1, 1)):
        dx, dy = 0.5 * length * a, 0.5 * width * b
        out.append((x + dx * c - dy * s, y + dx * s + dy * c))
    return out


def depth(p: tuple, q: tuple) -> float:
    """The smallest overlap of the two boxes' projections over the four axes (<= 0: apart)."""
    ca, cb = _corners(*p), _corners(*q)
    best = math.inf
    for h in (p[2], p[2] + math.pi / 2, q[2], q[2] + math.pi / 2):
        ax, ay = math.cos(h), math.sin(h)
        pa = [x * ax + y * ay for x, y in ca]
        pb = [x * ax + y * ay for x, y in cb]
        best = min(best, min(max(pa), max(pb)) - max(min(pa), min(pb)))
    return best


def read_tracks(path: Path) -> tuple[dict[int, tuple[float, float]], dict[tuple[int, int], tuple[float, float, float]]]:
    """Sizes per track, and recorded centre poses per (track, time in 0.1 s)."""
    sizes, poses = {}, {}
    with open(path, newline="") as fh:
        for row in csv.DictReader(fh):
            if row["agent_type"] != "car":
                continue
            tid = int(row["track_id"])
            sizes[tid] = (float(row["length"]), float(row["width"]))
            poses[(tid, round(int(row["timestamp_ms"]) / 100))] = (float(row["x"]), float(row["y"]), float(row["psi_rad"]))
    return sizes, poses


def induced_in_trace(trace: Path, ego: int, sizes: dict, poses: dict) -> tuple[bool, float]:
    """Whether the trace has an induced collision, and the deepest such overlap (m)."""
    found, deepest = False, 0.0
    for _, elem in ET.iterparse(trace, events=("end",)):
        if elem.tag != "timestep":
            continue
        tick = round(float(elem.get("time")) * 10)
        boxes = []
        for v in elem.iter("vehicle"):
            tid = int(v.get("id"))
            if tid == ego or tid not in sizes:
                continue
            length, width = sizes[tid]
            h = math.radians(90.0 - float(v.get("angle")))
            x = float(v.get("x")) - 0.5 * length * math.cos(h)
            y = float(v.get("y")) - 0.5 * length * math.sin(h)
            boxes.append((tid, (x, y, h, length, width)))
        for i in range(len(boxes)):
            for j in range(i + 1, len(boxes)):
                (a, pa), (b, pb) = boxes[i], boxes[j]
                if math.dist(pa[:2], pb[:2]) > 0.5 * (math.hypot(*pa[3:]) + math.hypot(*pb[3:])):
                    continue
                d = depth(pa, pb)
                if d <= TOL:
                    continue
                ra, rb = poses.get((a, tick)), poses.get((b, tick))
                if ra is not None and rb is not None and depth((*ra, *sizes[a]), (*rb, *sizes[b])) > TOL:
                    continue  # the recording has them touching too
                found, deepest = True, max(deepest, d)
        elem.clear()
    return found, deepest


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--fcd", type=Path, required=True, help="an export-fcd --egos directory")
    ap.add_argument("--tracks", type=Path, required=True, help="the recording's vehicle_tracks_NNN.csv")
    ap.add_argument("--json", type=Path, default=None, help="write the result here")
    args = ap.parse_args(argv)
    sizes, poses = read_tracks(args.tracks)
    with open(args.fcd / "summary.csv", newline="") as fh:
        rows = [r for r in csv.DictReader(fh) if r["status"] == "ok"]
    mine, theirs, disagree, marginal = 0, 0, [], []
    for r in rows:
        ego = int(r["ego"])
        found, d = induced_in_trace(args.fcd / r["file"], ego, sizes, poses)
        sim = r["induced_collision"] == "True"
        mine += found
        theirs += sim
        if found != sim:
            (marginal if d < ROUNDING else disagree).append({"ego": ego, "check": found, "simulator": sim,
                                                               "depth_m": round(d, 4)})
    out = {"fcd": args.fcd.name, "episodes": len(rows), "check_induced_rate": mine / max(len(rows), 1),
           "simulator_induced_rate": theirs / max(len(rows), 1), "disagreements": disagree,
           "within_rounding": marginal}
    print(json.dumps(out, indent=1))
    if args.json:
        args.json.parent.mkdir(parents=True, exist_ok=True)
        args.json.write_text(json.dumps(out, indent=1) + "\n")
    return 0 if not disagree else 1


if __name__ == "__main__":
    sys.exit(main())
