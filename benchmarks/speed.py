"""Simulation speed: bare libsumo replay vs the Gymnasium env (reactive traffic off and on, SUMO-driven
traffic), and a soak.

    python benchmarks/speed.py --scenario DIR [--recording 0] [--steps 20000] [--repeat 3] [--warmup 2000]
                               [--soak 200000] [--json OUT]

Single process, random actions (seeded). ``bare`` is the floor: the same recording replayed in the
same SUMO session settings (vehicles added, placed with moveToXY every step, removed) with no
features, collision checks or ego. ``env`` is ``ShailSumoEnv`` stepped directly; ``env (gym.make)``
adds Gymnasium's default wrappers (order enforcing, passive checker). Resets are included.

Timings on a shared machine drift by several per cent between runs (tens of per cent when its
neighbours are busy), so after a discarded warm-up run per mode, every env run follows a bare run
of its own, ``--repeat`` times per mode: ``time_per_step_vs_bare`` is the median of these paired
ratios (env time per step / bare's), steps/s are medians. Every run of a mode does the same work
(same seed); ``fastest_vs_fastest_bare`` compares the fastest runs (timeit's rule: the slower ones
met more interference). One env per mode serves all its runs, warm-up included, as one env serves a
long training run; between runs only its SUMO session is closed, for the bare runs' own.
``sumo_calls_alone``: every libsumo call of one env run per mode is recorded, then replayed alone in
a fresh session (``--repeat`` times, each after a bare run): what SUMO itself costs the env per
step without the env's Python work, next to the bare replay, with the mean SUMO vehicles per step.
``sumo_traffic``: the env in SUMO-driven traffic (``traffic="sumo"``; every episode starts a SUMO
session of its own, which the rate includes).
"""

from __future__ import annotations

import argparse
import json
import os
import statistics
import sys
import time
import types
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from shail_sumo.sim.cosim import KEEP_ROUTE, CoSimConfig, CoSimulation  # noqa: E402


def rss_mb() -> float:
    with open("/proc/self/statm") as f:
        pages = int(f.read().split()[1])
    return pages * os.sysconf("SC_PAGE_SIZE") / 1e6


def bare_replay(scenario: Path, recording: int, steps: int, keep_route: int = KEEP_ROUTE,
                radius: float | None = None, lane_check_every: int = 0) -> float | tuple[float, float]:
    """Steps/s of a plain replay of every routed vehicle (no ego, no features), placed with
    moveToXY ``keep_route`` and ``radius`` (default: the env's). ``lane_check_every`` > 0: also the
    share of vehicles without a lane, sampled every that many steps (returns ``(steps/s, share)``)."""
    sim = CoSimulation(scenario, [recording], CoSimConfig(reactive=False))
    radius = sim.config.match_threshold if radius is None else radius
    rec = sim.data[recording]
    sim._start()
    t = sim.t
    prefix = f"r{recording}_"
    fx, fy, ang, vids, rk = rec.row_front
    routed = {k for k, tid in enumerate(rec.track_ids) if int(tid) in rec.vehicles}
    n = held = off = 0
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
                    t.vehicle.moveToXY(vids[i], "", -1, fx[i], fy[i], ang[i], keep_route, radius)
            for k in present - now:
                t.vehicle.remove(str(int(rec.track_ids[k])))
            present = now
            t.simulationStep()
            n += 1
            if lane_check_every and n % lane_check_every == 0:  # its getters cost time of their own
                ids = t.vehicle.getIDList()
                held += len(ids)
                off += sum(1 for v in ids if not t.vehicle.getLaneID(v))
            if n >= steps:
                break
        for vid in t.vehicle.getIDList():
            t.vehicle.remove(vid)
    rate = n / (time.perf_counter() - t0)
    sim.close()
    return (rate, off / max(held, 1)) if lane_check_every else rate


def make_env(scenario: Path, recording: int, reactive: bool | str, wrapped: bool):
    """The env of a mode: ``reactive`` True / False, or a traffic mode's name (``"sumo"``)."""
    import gymnasium as gym

    import shail_sumo  # noqa: F401
    from shail_sumo.envs.shail_env import ShailSumoEnv

    traffic = reactive if isinstance(reactive, str) else ("reactive" if reactive else "replay")
    if wrapped:
        return gym.make("ShailSumo-v0", scenario=str(scenario), recordings=[recording], traffic=traffic)
    return ShailSumoEnv(scenario, [recording], traffic=traffic)


def env_rate(scenario: Path, recording: int, reactive: bool | str, steps: int, wrapped: bool, seed: int = 0,
             env=None) -> dict:
    """Steps/s of ``steps`` seeded random-action steps (resets included). With ``env``, that env
    is stepped (its caches warm from earlier runs, as in a long training run) and only its SUMO
    session is closed afterwards; else a new env is made and closed."""
    own = env is None
    if own:
        env = make_env(scenario, recording, reactive, wrapped)
    env.reset(seed=seed)
    rng = np.random.default_rng(seed)
    actions = rng.uniform(-1, 1, (steps, 1)).astype(np.float32)
    episodes = handovers = 0
    t0 = time.perf_counter()
    for i in range(steps):
        _, _, te, tr, info = env.step(actions[i])
        if te or tr:
            episodes += 1
            handovers += info["handovers_total"]
            env.reset()
    rate = steps / (time.perf_counter() - t0)
    if own:
        env.close()
    else:  # libsumo: one SUMO session per process, and the bare runs need theirs; the next reset restarts it
        env.unwrapped.sim.close()
    return {"steps_per_s": rate, "episodes": episodes, "handovers": handovers}


def soak(scenario: Path, recording: int, steps: int) -> dict:
    from shail_sumo.envs.shail_env import ShailSumoEnv

    env = ShailSumoEnv(scenario, [recording], reactive=True)
    env.reset(seed=1)
    rng = np.random.default_rng(1)
    warm = min(20_000, steps // 10)
    start = None
    samples = []
    for i in range(steps):
        _, _, te, tr, _ = env.step(rng.uniform(-1, 1, 1))
        if te or tr:
            env.reset()
        if i == warm:
            start = rss_mb()
        if i % 20_000 == 0:
            samples.append((i, rss_mb()))
    end = rss_mb()
    env.close()
    return {"steps": steps, "rss_after_warmup_mb": start, "rss_end_mb": end, "growth_mb": end - start,
            "samples": samples}


def record_sumo_calls(scenario: Path, recording: int, steps: int, reactive: bool, seed: int = 0) -> tuple[list, float]:
    """Every libsumo call the env makes over ``steps`` random-action steps (as in :func:`env_rate`),
    in order, and the mean number of SUMO vehicles per step."""
    import libsumo

    from shail_sumo.envs.shail_env import ShailSumoEnv

    calls: list[tuple[str, tuple, dict]] = []
    vehicles = [0]
    real = libsumo.vehicle

    class Vehicle:
        def __getattr__(self, name):
            f = getattr(real, name)

            def g(*a, **k):
                calls.append((name, a, k))
                return f(*a, **k)
            return g

    def step(*a):
        calls.append(("", a, {}))
        libsumo.simulationStep(*a)
        vehicles[0] += real.getIDCount()

    # lane lengths are read once per lane and cached by the simulation: not recorded
    proxy = types.SimpleNamespace(vehicle=Vehicle(), simulation=libsumo.simulation, lane=libsumo.lane,
                                  simulationStep=step)
    env = ShailSumoEnv(scenario, [recording], reactive=reactive)
    env.sim._start()
    env.sim.t = proxy  # from the first reset on
    env.reset(seed=seed)
    rng = np.random.default_rng(seed)
    actions = rng.uniform(-1, 1, (steps, 1)).astype(np.float32)
    for i in range(steps):
        _, _, te, tr, _ = env.step(actions[i])
        if te or tr:
            env.reset()
    env.close()
    return calls, vehicles[0] / steps


def replay_sumo_calls(scenario: Path, recording: int, calls: list) -> float:
    """µs per step of recorded libsumo calls replayed alone, in a fresh session with the same
    settings: what SUMO itself costs the env per step, without the env's Python work."""
    import libsumo

    sim = CoSimulation(scenario, [recording], CoSimConfig(reactive=False))
    sim._start()
    fns = {name: getattr(libsumo.vehicle, name) for name, _, _ in calls if name}
    step = libsumo.simulationStep
    n = 0
    t0 = time.perf_counter()
    for name, a, k in calls:
        if name:
            fns[name](*a, **k)
        else:
            step(*a)
            n += 1
    dt = time.perf_counter() - t0
    sim.close()
    return 1e6 * dt / n


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--scenario", type=Path, required=True)
    ap.add_argument("--recording", type=int, default=0)
    ap.add_argument("--steps", type=int, default=20_000)
    ap.add_argument("--repeat", type=int, default=3, help="runs per mode, each after a bare run of its own (median of the paired ratios)")
    ap.add_argument("--warmup", type=int, default=2000, help="steps of a discarded first run per mode")
    ap.add_argument("--soak", type=int, default=0, help="steps of the memory soak (0: skip)")
    ap.add_argument("--json", type=Path)
    args = ap.parse_args()
    res: dict = {"scenario": str(args.scenario), "recording": args.recording, "steps": args.steps,
                 "repeat": args.repeat, "warmup": args.warmup}
    runs: dict[str, list[dict]] = {k: [] for k in ("reactive_off", "reactive_off_gym_make", "reactive_on",
                                                    "reactive_on_gym_make", "sumo_traffic")}
    if args.soak:  # first, in a process that holds no other env or call recording
        res["soak"] = soak(args.scenario, args.recording, args.soak)
    bare = []
    modes = {"reactive_off": (False, False), "reactive_on": (True, False), "reactive_off_gym_make": (False, True),
             "reactive_on_gym_make": (True, True), "sumo_traffic": ("sumo", False)}
    envs = {key: make_env(args.scenario, args.recording, *mode) for key, mode in modes.items()}
    if args.warmup:  # the first SUMO run of a process is slow (cold caches), and so are the envs': discarded
        bare_replay(args.scenario, args.recording, args.warmup)
        for key, (reactive, wrapped) in modes.items():
            env_rate(args.scenario, args.recording, reactive, args.warmup, wrapped, env=envs[key])
    paired: dict[str, list[float]] = {k: [] for k in runs}
    for _ in range(args.repeat):  # every env run right after a bare run of its own: drift hits both alike
        for key, (reactive, wrapped) in modes.items():
            bare.append(bare_replay(args.scenario, args.recording, args.steps))
            runs[key].append(env_rate(args.scenario, args.recording, reactive, args.steps, wrapped, env=envs[key]))
            paired[key].append(bare[-1] / runs[key][-1]["steps_per_s"])  # env time per step / bare's
    for env in envs.values():
        env.close()
    res["bare_steps_per_s"] = statistics.median(bare)
    res["bare_runs"] = bare
    for key, rs in runs.items():
        rates = [r["steps_per_s"] for r in rs]
        res[key] = {**rs[0], "steps_per_s": statistics.median(rates), "runs": rates,
                    "time_per_step_vs_bare": statistics.median(paired[key]), "paired_ratios": paired[key],
                    # the fastest runs of the same work (timeit's rule: slower runs met more interference)
                    "fastest_vs_fastest_bare": max(bare) / max(rates)}
    bare_us = 1e6 / res["bare_steps_per_s"]
    recorded = {key: record_sumo_calls(args.scenario, args.recording, args.steps, reactive)
                for key, reactive in (("reactive_off", False), ("reactive_on", True))}
    replays: dict[str, list[float]] = {key: [] for key in recorded}
    replay_bare: list[float] = []
    for _ in range(args.repeat):  # interleaved with a bare run each, as above
        replay_bare.append(1e6 / bare_replay(args.scenario, args.recording, args.steps))
        for key, (calls, _) in recorded.items():
            replays[key].append(replay_sumo_calls(args.scenario, args.recording, calls))
    res["sumo_calls_alone"] = {
        "bare_us_per_step": statistics.median(replay_bare), "bare_runs_us": replay_bare,
        **{key: {"us_per_step": statistics.median(replays[key]), "runs_us": replays[key],
                 "vehicles_per_step": recorded[key][1]} for key in recorded},
    }
    alone = res["sumo_calls_alone"]
    print(f"medians of {args.repeat} runs of {args.steps} steps, each env run paired with a bare run just before it")
    print(f"bare libsumo replay      {res['bare_steps_per_s']:8.0f} steps/s  ({bare_us:.0f} us/step)")
    for key in ("reactive_off", "reactive_on"):
        r, g = res[key], res[key + "_gym_make"]
        lo, hi = min(r["paired_ratios"]), max(r["paired_ratios"])
        print(f"env {key:<20} {r['steps_per_s']:8.0f} steps/s  ({r['time_per_step_vs_bare']:.2f} x bare, pairs "
              f"{lo:.2f}-{hi:.2f}, fastest runs {r['fastest_vs_fastest_bare']:.2f} x; gym.make "
              f"{g['steps_per_s']:.0f}, {g['time_per_step_vs_bare']:.2f} x; "
              f"{r['episodes']} episodes, {r['handovers']} handovers)")
    print(f"libsumo calls alone: bare {alone['bare_us_per_step']:.0f} us/step; " + "; ".join(
        f"{key} {alone[key]['us_per_step']:.0f} us/step ({alone[key]['vehicles_per_step']:.2f} vehicles)"
        for key in ("reactive_off", "reactive_on")))
    r = res["sumo_traffic"]
    print(f"env sumo_traffic         {r['steps_per_s']:8.0f} steps/s  ({r['time_per_step_vs_bare']:.2f} x bare; "
          f"{r['episodes']} episodes; each in a SUMO session of its own)")
    if args.soak:
        s = res["soak"]
        print(f"soak {s['steps']} steps: RSS {s['rss_after_warmup_mb']:.1f} -> {s['rss_end_mb']:.1f} MB "
              f"(growth {s['growth_mb']:.1f} MB)")
    if args.json:
        args.json.parent.mkdir(parents=True, exist_ok=True)
        args.json.write_text(json.dumps(res, indent=1) + "\n")
    return 0


if __name__ == "__main__":
    sys.exit(main())
