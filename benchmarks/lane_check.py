"""Whole Expert episodes of every routed ego of the given scenario recordings (reactive traffic on),
counting SUMO vehicles without a lane after every step; each recording in its own process, so that
a native crash is reported, not fatal.

    python benchmarks/lane_check.py out/FT:0-4 out/EP:0-4 out/EP0:0 out/MA:0

It prints the count per recording (vehicles without a lane, crashed recordings) and writes no JSON.
"""

from __future__ import annotations

import sys
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(REPO))

from shail_sumo.isolation import run_isolated  # noqa: E402
from shail_sumo.paths import parse_recordings  # noqa: E402


def check(scenario: str, recording: int) -> dict:
    from shail_sumo.sim.cosim import CoSimConfig, CoSimulation

    sim = CoSimulation(Path(scenario), [recording], CoSimConfig())
    rec = sim.data[recording]
    egos = [int(e) for e in rec.egos(min_frames=2)]
    steps = vehicle_steps = off = 0
    try:
        for ego in egos:
            res = sim.reset(recording, ego)
            while True:
                off += len(sim.vehicles_without_lane())
                vehicle_steps += len(sim.t.vehicle.getIDList())
                res = sim.step(sim.expert_accel())
                steps += 1
                if res.collision.ego_collided or res.reached_end or sim.frame + 1 >= rec.frame_end:
                    break
    finally:
        sim.close()
    return {"egos": len(egos), "steps": steps, "vehicle_steps": vehicle_steps, "without_lane": off}


def main(specs: list[str]) -> int:
    bad = 0
    for spec in specs:
        scen, _, recs = spec.partition(":")
        for r in parse_recordings(recs or "0"):
            out = run_isolated(check, scen, r)
            if not out.ok:
                bad += 1
                print(f"{scen} {r:03d}: FAILED: {out.error}", flush=True)
                continue
            v = out.value
            bad += v["without_lane"] > 0
            print(f"{scen} {r:03d}: {v['egos']} egos, {v['steps']} steps, {v['vehicle_steps']} vehicle-steps, "
                  f"{v['without_lane']} without a lane", flush=True)
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
