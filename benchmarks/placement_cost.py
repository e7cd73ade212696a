"""What the simulator's vehicle placement costs SUMO: a bare replay of one recording (every routed
vehicle added, placed with moveToXY every step, removed; no ego, no features) with a plain placement
(``old`` in the JSON: keepRoute 2, 5 m radius, no sublane model) against the simulator's (``new``:
keepRoute 1, 100 m, sublane model at 1 m), alternating, each in a fresh process; medians of steps/s
and of the paired ratios.

    python benchmarks/placement_cost.py --scenario out/FT --recording 0 --steps 20000 --repeat 5
"""

from __future__ import annotations

import argparse
import json
import statistics
import sys
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(REPO))
sys.path.insert(0, str(REPO / "benchmarks"))

from shail_sumo.isolation import run_isolated  # noqa: E402

PLACEMENTS = {"old": (2, 5.0, None), "new": (1, 100.0, 1.0)}


def replay(scenario: str, recording: int, steps: int, placement: str) -> dict:
    from shail_sumo.sim.session import SumoSession
    from speed import bare_replay

    keep, radius, lat = PLACEMENTS[placement]
    if lat is None:  # the plain placement: SumoSession without --lateral-resolution (this child process only)
        orig = SumoSession.args

        def args(self):
            a = orig(self)
            i = a.index("--lateral-resolution")
            return a[:i] + a[i + 2:]

        SumoSession.args = args
    rate, off = bare_replay(Path(scenario), recording, steps, keep, radius, lane_check_every=50)
    return {"steps_per_s": rate, "off_lane_share": off}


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
    print(f"the simulator's placement (new): {res['new_time_per_step_vs_old']:.2f}x the time per step of the "
          f"plain one (old; median of {args.repeat} paired runs)")
    if args.json:
        args.json.write_text(json.dumps(res, indent=1) + "\n")
    return 0


if __name__ == "__main__":
    sys.exit(main())
