"""Training and evaluation time of the paper's protocol (issue: baselines and evaluation).

Measures, on a converted DR_USA_Roundabout_FT scenario (``shail-sumo convert-scenario --scene
DR_USA_Roundabout_FT --recordings 0-4 --out out/FT``):

* ``--gail``: one full GAIL training seed through the CLI users run
  (``shail-sumo train --model gail --experiment A --seed 1``), wall time (target: <= 20 min on two
  cores). ``--gail-steps`` shortens it; the report then also gives the time projected to the
  configured number of steps from the steady rollout rate.
* ``--idm``: one IDM evaluation of a test recording (``shail-sumo evaluate --model idm``), wall time
  (target: <= 60 s).
* ``--collection 2,8``: steady-state GAIL sample collection (samples/s, ms per 2048-sample rollout
  and per PPO update) for each number of SubprocVecEnv workers, from a short in-process training run
  (the first two rollouts, which include start-up, are left out).

Example::

    python benchmarks/training_time.py --scenario out/FT --idm --collection 2,8 --gail \
        --json benchmarks/results/training_time.json
"""

from __future__ import annotations

import argparse
import json
import os
import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]


def cli() -> list[str]:
    exe = Path(sys.executable).with_name("shail-sumo")
    return [str(exe)] if exe.exists() else [sys.executable, "-m", "shail_sumo.cli"]


def timed(cmd: list[str]) -> float:
    t0 = time.perf_counter()
    proc = subprocess.run(cmd, capture_output=True, text=True)
    if proc.returncode != 0:
        raise SystemExit(f"benchmark command failed ({proc.returncode}): {' '.join(cmd)}\n{proc.stderr[-2000:]}")
    return time.perf_counter() - t0


def idm_eval_time(scenario: Path, experiment: str) -> dict:
    with tempfile.TemporaryDirectory() as tmp:
        wall = timed(cli() + ["evaluate", "--experiment", experiment, "--model", "idm", "--scenario", str(scenario),
                              "--out", str(Path(tmp) / "eval")])
    return {"experiment": experiment, "wall_s": round(wall, 2), "target_s": 60.0, "passed": wall <= 60.0}


def collection_rate(scenario: Path, n_envs: int, steps: int, seed: int = 1) -> dict:
    """Steady GAIL rollout collection and PPO update times with ``n_envs`` workers (2048-sample rollouts)."""
    import numpy as np
    import stable_baselines3.common.on_policy_algorithm as opa
    import stable_baselines3.ppo.ppo as ppo

    from shail_sumo.training.expert_data import expert_data
    from shail_sumo.training.gail import GAILConfig, train_gail

    data = expert_data(str(scenario), 0)
    cfg = GAILConfig(seed=seed, recordings=(0,), total_steps=steps, n_envs=n_envs, n_steps=2048 // n_envs)
    collect_s: list[float] = []
    train_s: list[float] = []
    orig_collect, orig_train = opa.OnPolicyAlgorithm.collect_rollouts, ppo.PPO.train

    def collect(self, *a, **k):
        t = time.perf_counter()
        out = orig_collect(self, *a, **k)
        collect_s.append(time.perf_counter() - t)
        return out

    def train(self, *a, **k):
        t = time.perf_counter()
        out = orig_train(self, *a, **k)
        train_s.append(time.perf_counter() - t)
        return out

    opa.OnPolicyAlgorithm.collect_rollouts, ppo.PPO.train = collect, train
    try:
        with tempfile.TemporaryDirectory() as tmp:
            train_gail(str(scenario), data, cfg, Path(tmp))
    finally:
        opa.OnPolicyAlgorithm.collect_rollouts, ppo.PPO.train = orig_collect, orig_train
    c, t = np.array(collect_s[2:]), np.array(train_s[2:])
    rollout = cfg.n_envs * cfg.n_steps
    per_step = (c.mean() + t.mean()) / rollout
    return {"n_envs": n_envs, "rollouts_measured": int(len(c)), "collect_ms_per_rollout": round(float(1000 * c.mean()), 1),
            "samples_per_s": round(float(rollout / c.mean()), 1), "ppo_update_ms": round(float(1000 * t.mean()), 1),
            "projected_1M_min": round(float(per_step * 1e6 / 60), 2)}


def gail_time(scenario: Path, steps: int | None, seed: int) -> dict:
    from shail_sumo.training.gail import GAILConfig

    total = steps or GAILConfig().total_steps
    out = Path(tempfile.mkdtemp(prefix="gail_bench_"))
    try:
        cmd = cli() + ["train", "--model", "gail", "--experiment", "A", "--scenario", str(scenario), "--seed", str(seed),
                       "--out", str(out / "run")] + (["--steps", str(steps)] if steps else [])
        wall = timed(cmd)
    finally:
        shutil.rmtree(out, ignore_errors=True)
    full = GAILConfig().total_steps
    projected = wall * full / total
    return {"steps": total, "wall_s": round(wall, 1), "projected_full_min": round(projected / 60, 2),
            "full_steps": full, "target_min": 20.0, "passed": projected / 60 <= 20.0}


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--scenario", type=Path, required=True, help="converted FT scenario (recordings 0-4)")
    ap.add_argument("--idm", action="store_true", help="time one IDM evaluation per experiment (A and B)")
    ap.add_argument("--collection", default="", help="comma-separated worker counts, e.g. 2,8")
    ap.add_argument("--collection-steps", type=int, default=40_960)
    ap.add_argument("--gail", action="store_true", help="time one GAIL training seed through the CLI")
    ap.add_argument("--gail-steps", type=int, default=None, help="environment steps (default: the full config)")
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--json", type=Path)
    args = ap.parse_args()
    if not (args.scenario / "manifest.json").is_file():
        print(f"error: {args.scenario} is not a converted scenario (no manifest.json); run shail-sumo "
              "convert-scenario --scene DR_USA_Roundabout_FT --recordings 0-4 --out DIR first", file=sys.stderr)
        return 2
    report: dict = {"cpus": os.cpu_count(), "scenario": args.scenario.name}
    if args.idm:
        report["idm_eval"] = [idm_eval_time(args.scenario, e) for e in ("A", "B")]
        print("IDM evaluation:", report["idm_eval"], flush=True)
    if args.collection:
        report["gail_collection"] = [collection_rate(args.scenario, int(n), args.collection_steps, args.seed)
                                     for n in args.collection.split(",")]
        for r in report["gail_collection"]:
            print("GAIL collection:", r, flush=True)
    if args.gail:
        report["gail_train"] = gail_time(args.scenario, args.gail_steps, args.seed)
        print("GAIL training:", report["gail_train"], flush=True)
    if args.json:
        args.json.parent.mkdir(parents=True, exist_ok=True)
        args.json.write_text(json.dumps(report, indent=1) + "\n")
    return 0


if __name__ == "__main__":
    sys.exit(main())
