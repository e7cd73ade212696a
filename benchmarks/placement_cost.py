"""What the placement of issue 12 costs SUMO: a bare replay of one recording (every routed vehicle
added, placed with moveToXY every step, removed; no ego, no features) with the old placement
(keepRoute 2, 5 m radius, no sublane model) against the new one (keepRoute 1, 100 m, sublane model at
1 m), alternating, each in a fresh process; medians of steps/s and of the paired ratios.

    python benchmarks/placement_cost.py --scenario out/FT --recording 0 --steps 20000 --repeat 5
"""

from __future__ import annotations

import argparse
import json
import statistics
import sys
import time
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(REPO))

from shail_sumo.isolation import run_isolated  # noqa: E402

PLACEMENTS = {"old": (2, 5.0, None), "new": (1, 100.0, 1.0)}


def replay(scenario: str, recording: int, steps: int, placement: str) -> dict:
    from lxml import etree  # noqa: F401 - CoSimulation writes its vTypes with it

    from shail_sumo.sim.cosim import CoSimulation
    from shail_sumo.sim.session import SumoSession

    keep, radius, lat = PLACEMENTS[placement]
    sim = CoSimulation(scenario, [recording])
    if lat is None:  # the old session: SumoSession without --lateral-resolution
        orig = SumoSession.args
        SumoSession.args = lambda self: [a for i, a in enumerate(orig(self))
                                         if a != "--lateral-resolution" and orig(self)[i - 1] != "--lateral-resolution"]
    sim._start()
    t = sim.t
    rec = sim.data[recording]
    fx, fy, ang, vids, rk = rec.row_front
    routed = {k for k, tid in enumerate(rec.track_ids) if int(tid) in rec.vehicles}
    prefix = f"r{recording}_"
    n = off = held = 0
    t0 = time.perf_counter()
    while n < steps:
        present: set[int] = set()
        for f in range(rec.frame0, rec.frame_end):
            sl = rec.rows_at(f)
            now = set(rk[sl.start:sl.stop]) & routed
            for k in now - present:
                tid = int(rec.track_ids[k])
                t.vehicle.add(str(tid), f"{prefix}{tid}", typeID=f"{prefix}t{tid}", depart="now",
                              departLane="first", departPos="base", departSpeed="0")
                t.vehicle.setSpeedMode(str(tid), 0)
                t.vehicle.setLaneChangeMode(str(tid), 0)
            for i in range(sl.start, sl.stop):
                if rk[i] in routed:
                    t.vehicle.moveToXY(vids[i], "", -1, fx[i], fy[i], ang[i], keep, radius)
            for k in present - now:
                t.vehicle.remove(str(int(rec.track_ids[k])))
            present = now
            t.simulationStep()
            n += 1
            if n % 50 == 0:  # a sample of the lane check (its getters cost time of their own)
                ids = t.vehicle.getIDList()
                held += len(ids)
                off += sum(1 for v in ids if not t.vehicle.getLaneID(v))
            if n >= steps:
                break
        for v in t.vehicle.getIDList():
            t.vehicle.remove(v)
    wall = time.perf_counter() - t0
    sim.close()
    return {"steps_per_s": steps / wall, "off_lane_share": off / max(held, 1)}


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--scenario", default="out/FT")
    ap.add_argument("--recording", type=int, default=0)
    ap.add_argument("--steps", type=int, default=20000)
    ap.add_argument("--repeat", type=int, default=5)
    ap.add_argument("--json", type=Path)
    args = ap.parse_args()
    runs = {"old": [], "new": []}
    for _ in range(args.repeat):
        for name in ("old", "new"):
            out = run_isolated(replay, args.scenario, args.recording, args.steps, name)
            if not out.ok:
                print(f"{name}: {out.error}")
                return 1
            runs[name].append(out.value)
    ratios = [o["steps_per_s"] / n["steps_per_s"] for o, n in zip(runs["old"], runs["new"])]
    res = {k: {"steps_per_s": statistics.median(r["steps_per_s"] for r in v),
               "off_lane_share": statistics.median(r["off_lane_share"] for r in v),
               "runs": [round(r["steps_per_s"]) for r in v]} for k, v in runs.items()}
    res["new_time_per_step_vs_old"] = statistics.median(ratios)
    for k in ("old", "new"):
        print(f"{k}: {res[k]['steps_per_s']:.0f} steps/s ({1e6 / res[k]['steps_per_s']:.0f} us per step), "
              f"vehicles without a lane {100 * res[k]['off_lane_share']:.2f} % (sampled every 50 steps)")
    print(f"new placement: {res['new_time_per_step_vs_old']:.2f}x the time per step of the old (median of "
          f"{args.repeat} paired runs)")
    if args.json:
        args.json.write_text(json.dumps(res, indent=1) + "\n")
    return 0


if __name__ == "__main__":
    sys.exit(main())
