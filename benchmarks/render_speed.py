"""Rendering speed: milliseconds per ``env.render()`` of ``ShailSumo-v0`` in ``render_mode="rgb_array"``.

    python benchmarks/render_speed.py [--scenario DIR] [--steps 300] [--size 600x600] [--view-m 80]
                                      [--json benchmarks/results/render_speed.json]

One env (reactive traffic on, random actions with a fixed seed), one ``render()`` after every step,
timed alone (``time.perf_counter`` around the call; the step is not counted), over ``--steps`` steps
(resets included, an episode ends at its time limit of 30 s). The first frame of the run, which
rasterises the static map, is reported on its own (``first_frame_ms``); ``ms_per_frame`` is the
median of the others, with their 90th percentile and the CPU time per frame. The default scenario
is the embedded synthetic scene.
"""

from __future__ import annotations

import argparse
import json
import platform
import statistics
import sys
import time
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from shail_sumo.envs.shail_env import ShailSumoEnv  # noqa: E402
from shail_sumo.paths import SYNTHETIC_SCENARIO  # noqa: E402


def measure(scenario: Path, steps: int, size: tuple[int, int], view_m: float, seed: int = 0) -> dict:
    env = ShailSumoEnv(scenario, [0], reactive=True, time_limit_s=30.0, render_mode="rgb_array",
                       render_size=size, render_view_m=view_m)
    rng = np.random.default_rng(seed)
    wall: list[float] = []
    cpu: list[float] = []
    vehicles: list[int] = []
    try:
        env.reset(seed=seed)
        t = time.perf_counter()
        frame = env.render()
        first = time.perf_counter() - t
        if frame.shape != (size[1], size[0], 3):
            raise RuntimeError(f"frame of shape {frame.shape}, asked for {size}")
        for _ in range(steps):
            *_, te, tr, _ = env.step(rng.uniform(-1.0, 1.0, 1).astype(np.float32))
            if te or tr:
                env.reset()
            t, c = time.perf_counter(), time.process_time()
            env.render()
            wall.append(time.perf_counter() - t)
            cpu.append(time.process_time() - c)
            vehicles.append(env.sim.last.snapshot.n)
    finally:
        env.close()
    ms = np.array(wall) * 1e3
    return {
        "scenario": str(scenario), "steps": steps, "size": list(size), "view_m": view_m,
        "first_frame_ms": round(first * 1e3, 2),
        "ms_per_frame": round(float(np.median(ms)), 3),
        "p90_ms": round(float(np.percentile(ms, 90)), 3),
        "cpu_ms_per_frame": round(statistics.median(cpu) * 1e3, 3),
        "mean_other_vehicles": round(float(np.mean(vehicles)), 1),
    }


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--scenario", type=Path, default=SYNTHETIC_SCENARIO)
    ap.add_argument("--steps", type=int, default=300)
    ap.add_argument("--size", default="600x600", help="WIDTHxHEIGHT pixels")
    ap.add_argument("--view-m", type=float, default=80.0)
    ap.add_argument("--json", type=Path, default=None, help="write the result here")
    args = ap.parse_args()
    w, h = (int(v) for v in args.size.lower().split("x"))
    result = measure(args.scenario, args.steps, (w, h), args.view_m)
    scen = args.scenario
    try:
        scen = scen.resolve().relative_to(Path(__file__).resolve().parents[1])
    except ValueError:
        pass
    out = {
        "description": "median milliseconds per env.render() (rgb_array) of ShailSumo-v0, one render after "
                       "every step of random actions; the first frame (which rasterises the map) apart",
        "command": "python " + " ".join(["benchmarks/render_speed.py", *sys.argv[1:]]),
        "machine": f"{platform.machine()}, {platform.python_implementation()} {platform.python_version()}",
        **result, "scenario": str(scen),
    }
    text = json.dumps(out, indent=1)
    print(text)
    if args.json is not None:
        args.json.parent.mkdir(parents=True, exist_ok=True)
        args.json.write_text(text + "\n")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
