"""SHAIL's safety layer on real traffic: its cost per decision, and what it does for a simple selector.

Every ego of the given recordings is driven once through the options env (reactive traffic on,
100 s) by the *oracle selector*: at each decision, the safe option whose target speed is nearest
the ego's recorded speed 0.5 s ahead. That isolates the mask and the options from learning. The
script prints (and with ``--json`` writes):

* the predictor's cost: microseconds per decision (plans of every option + their safety check,
  ``ShailOptionsEnv._decide``) and per early-termination check, median and p99;
* the selector's success rate, at-fault collision rate, share of decisions where each option was
  masked, how often early termination fired, and the acceleration JSD against the expert.

Used to calibrate the predictor on training recordings only (B trains on 000-003; 004 is never
used to choose anything)::

    python benchmarks/safety_layer.py --scenario out/FT --recordings 1,2,3 --family constant --hold 1.0
"""

from __future__ import annotations

import argparse
import json
import sys
import time
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from shail_sumo.envs.options_env import ShailOptionsEnv  # noqa: E402
from shail_sumo.envs.shail_env import ShailSumoEnv  # noqa: E402
from shail_sumo.evaluation.metrics import EpisodeRecord, summarize  # noqa: E402
from shail_sumo.features.option_safety import PredictorConfig  # noqa: E402
from shail_sumo.features.options import OptionSet  # noqa: E402
from shail_sumo.paths import parse_recordings  # noqa: E402


class TimedOptionsEnv(ShailOptionsEnv):
    """Records the time of every decision's masks and of every early-termination check."""

    decide_s: list[float]
    check_s: list[float]

    def _decide(self, info):
        t0 = time.perf_counter()
        super()._decide(info)
        self.decide_s.append(time.perf_counter() - t0)


def run(scenario: str, recording: int, options: OptionSet, predictor: PredictorConfig, max_egos: int | None):
    base = ShailSumoEnv(scenario, [recording], reactive=True, time_limit_s=100.0)
    env = TimedOptionsEnv(base, options, predictor)
    env.decide_s, env.check_s = [], []
    import shail_sumo.envs.options_env as oe

    real_check = oe.plan_is_safe

    def timed_check(*a):
        t0 = time.perf_counter()
        out = real_check(*a)
        env.check_s.append(time.perf_counter() - t0)
        return out

    oe.plan_is_safe = timed_check
    targets = np.array([v for v, _ in options.options])
    rec = base.sim.data[recording]
    end_t = (rec.frame_end - 1) * 0.1
    egos = [int(e) for e in rec.egos(base.config.min_ego_frames)][:max_egos]
    episodes, experts, masks, aborted = [], [], [], 0
    try:
        for ego in egos:
            for expert in (False, True):
                obs, info = base.reset(options={"ego": ego, "recording": recording}) if expert else \
                    env.reset(options={"ego": ego, "recording": recording})
                infos, done = [info], False
                while not done:
                    if expert:
                        obs, _, te, tr, info = base.step(np.array([base.sim.expert_accel() / 10.0]))
                        infos.append(info)
                    else:
                        sim = base.sim
                        sp = sim.ego_path.speed_at_frame
                        want = sp[min(sim.frame - int(rec.first_frame[sim.ego_k]) + 5, len(sp) - 1)]
                        m = env.action_masks()
                        masks.append(m)
                        safe = np.flatnonzero(m)
                        obs, _, te, tr, info = env.step(int(safe[np.argmin(np.abs(targets[safe] - want))]))
                        infos.extend(info["ll_infos"])
                        aborted += info["aborted"]
                    done = te or tr
                (experts if expert else episodes).append(EpisodeRecord.from_steps(
                    infos, recording_end_t=end_t, success_end=bool(base.sim.last.reached_end)))
    finally:
        oe.plan_is_safe = real_check
        env.close()
    s = summarize(episodes, experts)
    masked = 1.0 - np.mean(masks, axis=0)
    return {
        "recording": recording, "egos": len(egos), "decisions": len(masks),
        "success_rate": s["success_rate"], "ego_at_fault_collision_rate": s["ego_at_fault_collision_rate"],
        "accel_jsd": s["accel_jsd"], "travel_distance": s["travel_distance"],
        "early_termination_per_decision": aborted / max(len(masks), 1),
        "masked_share": dict(zip(options.names(), masked.round(4).tolist())),
        "decision_us": {"median": 1e6 * float(np.median(env.decide_s)),
                        "p99": 1e6 * float(np.percentile(env.decide_s, 99))},
        "_episodes": (episodes, experts),
        "check_us": {"median": 1e6 * float(np.median(env.check_s)) if env.check_s else None,
                     "p99": 1e6 * float(np.percentile(env.check_s, 99)) if env.check_s else None},
    }


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--scenario", required=True, help="converted scenario, e.g. out/FT")
    ap.add_argument("--recordings", default="0", help="e.g. 1,2,3 or 0-3")
    ap.add_argument("--family", choices=("constant", "smooth"), default="constant")
    ap.add_argument("--predictor", choices=("fixed", "no_tail", "reference"), default="fixed")
    ap.add_argument("--hold", type=float, default=None, help="override PredictorConfig.hold_s (s)")
    ap.add_argument("--margin", type=float, default=None, help="override PredictorConfig.margin (m)")
    ap.add_argument("--speeds", default=None, help="option target speeds, e.g. 0,1,2,4,6,8,10 (default: the paper's)")
    ap.add_argument("--max-egos", type=int, default=None)
    ap.add_argument("--json", type=Path, default=None)
    args = ap.parse_args(argv)
    from dataclasses import replace

    from shail_sumo.training.hail import PREDICTORS

    pred = PREDICTORS[args.predictor]
    if args.hold is not None:
        pred = replace(pred, hold_s=args.hold)
    if args.margin is not None:
        pred = replace(pred, margin=args.margin)
    options = OptionSet(family=args.family) if args.speeds is None else \
        OptionSet(tuple(float(v) for v in args.speeds.split(",")), family=args.family)
    results = []
    for r in parse_recordings(args.recordings):
        res = run(args.scenario, r, options, pred, args.max_egos)
        res.pop("_episodes")
        results.append(res)
        print(f"rec {r:03d}: {res['egos']} egos, success {100 * res['success_rate']:.1f} %, at-fault "
              f"{100 * res['ego_at_fault_collision_rate']:.1f} %, JSD {res['accel_jsd']:.3f}, early termination "
              f"{res['early_termination_per_decision']:.3f}/decision; decision {res['decision_us']['median']:.1f} us "
              f"(p99 {res['decision_us']['p99']:.1f}), check {res['check_us']['median'] or 0:.1f} us", flush=True)
    n = sum(r["egos"] for r in results)
    pooled = {k: sum(r[k] * r["egos"] for r in results) / n for k in ("success_rate", "ego_at_fault_collision_rate")}
    print(f"all: {n} egos, success {100 * pooled['success_rate']:.1f} %, at-fault "
          f"{100 * pooled['ego_at_fault_collision_rate']:.1f} %")
    if args.json:
        from dataclasses import asdict

        args.json.parent.mkdir(parents=True, exist_ok=True)
        args.json.write_text(json.dumps({"command": " ".join(sys.argv), "family": args.family,
                                         "predictor": asdict(pred), "pooled": pooled, "recordings": results},
                                        indent=1) + "\n")
    return 0


if __name__ == "__main__":
    sys.exit(main())
