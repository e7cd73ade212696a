"""The reactive world against the recording: handovers, induced collisions, and Expert = replay.

    python benchmarks/reactive_world.py --scenario out/FT [--scenario out/EP ...] [--recordings 0-4]
                                        [--models expert,idm,sumo] [--max-egos N] [--workers 2]
                                        [--json benchmarks/results/reactive_world.json]

For every scenario, recording and model, every routed ego once (the evaluation's egos), with
reactive traffic (``--traffic reactive``): the share of episodes with a handover, the mean number of
vehicles handed over, the induced-collision rate (two non-ego vehicles overlapping at a frame where
the recording has the same two apart), the any-collision (scene) rate and the ego's collisions,
at fault and not. For the Expert the same egos also run in pure replay (``--traffic replay``), and
``expert_equals_replay`` says whether every episode record is bit-identical between the two modes
(the Expert's world must be the recording). One worker process per (scenario, recording, model):
libsumo runs one simulation per process.
"""

from __future__ import annotations

import argparse
import json
import sys
import time
from concurrent.futures import ProcessPoolExecutor
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))


def _episodes(scenario: str, recording: int, model: str, reactive: bool, max_egos: int | None) -> list:
    from shail_sumo.envs.shail_env import EnvConfig
    from shail_sumo.evaluation.evaluate import EvalConfig, episode_setup
    from shail_sumo.sim.data import load_recording

    egos = [int(e) for e in load_recording(scenario, recording).egos(EnvConfig().min_ego_frames)][:max_egos]
    cfg = EvalConfig(scenario=scenario, model=model, reactive=reactive, test_recordings=(recording,))
    env, run = episode_setup(cfg, model)
    try:
        return [run(e)[0] for e in egos]
    finally:
        env.close()


def measure(job: tuple[str, int, str, int | None]) -> dict:
    """One (scenario, recording, model): the rates over its egos (reactive traffic)."""
    from shail_sumo.evaluation import metrics as M

    scenario, recording, model, max_egos = job
    t0 = time.perf_counter()
    eps = _episodes(scenario, recording, model, True, max_egos)
    out = {"scenario": Path(scenario).name, "recording": recording, "model": model, "egos": len(eps),
           "handover_episode_rate": M.handover_episode_rate(eps), "mean_handovers": M.mean_handovers(eps),
           "induced_collision_rate": M.induced_collision_rate(eps),
           "scene_collision_rate": M.scene_collision_rate(eps),
           "ego_collision_rate": 1.0 - M.success_rate(eps),
           "ego_at_fault_collision_rate": M.ego_at_fault_collision_rate(eps),
           "ego_not_at_fault_collision_rate": sum(e.collided and not e.ego_at_fault for e in eps) / len(eps)}
    if model == "expert":
        replay = _episodes(scenario, recording, model, False, max_egos)
        out["expert_equals_replay"] = all(a == b for a, b in zip(eps, replay)) and len(eps) == len(replay)
        out["replay_scene_collision_rate"] = M.scene_collision_rate(replay)
    out["seconds"] = round(time.perf_counter() - t0, 1)
    return out


def _recordings(text: str) -> list[int]:
    out: list[int] = []
    for part in text.split(","):
        a, _, b = part.partition("-")
        out += list(range(int(a), int(b or a) + 1))
    return out


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--scenario", action="append", required=True, help="converted scenario dir (repeatable)")
    ap.add_argument("--recordings", default="0-4", help="recordings of each scenario (default 0-4)")
    ap.add_argument("--models", default="expert,idm,sumo", help="models (default expert,idm,sumo)")
    ap.add_argument("--max-egos", type=int, default=None, help="first N egos per recording (default all)")
    ap.add_argument("--workers", type=int, default=2, help="worker processes (default 2)")
    ap.add_argument("--json", type=Path, default=None, help="write the rows here")
    args = ap.parse_args(argv)
    jobs = [(s, r, m, args.max_egos) for s in args.scenario for r in _recordings(args.recordings)
            for m in args.models.split(",")]
    rows = []
    with ProcessPoolExecutor(args.workers, max_tasks_per_child=1) as pool:
        for row in pool.map(measure, jobs):
            rows.append(row)
            print(" ".join(f"{k}={v:.4f}" if isinstance(v, float) else f"{k}={v}" for k, v in row.items()), flush=True)
    if args.json:
        args.json.parent.mkdir(parents=True, exist_ok=True)
        args.json.write_text(json.dumps({"command": "python " + " ".join(["benchmarks/reactive_world.py", *(argv or sys.argv[1:])]),
                                         "rows": rows}, indent=1) + "\n")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
