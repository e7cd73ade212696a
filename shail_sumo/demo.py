"""``make demo`` / ``shail-sumo demo``: the whole pipeline on the embedded synthetic roundabout.

Convert the scene (map + five recordings), replay recording 000 headless in SUMO, train GAIL and
SHAIL for a short budget on experiment A's training recording, evaluate them against the Expert and
IDM (and the SUMO driver) on the first test egos, print the table, and write the table, its figure,
the training curves, SHAIL's safety-layer figure and one rendered episode into ``OUT``
(default ``demo_out/``). Every step is a ``shail-sumo`` command run as a child process, so each shows
its own progress and a crash in one is reported, not fatal to the terminal.
"""

from __future__ import annotations

import subprocess
import sys
import time
from pathlib import Path

from shail_sumo.errors import InputError


def _run(step: str, args: list[str], log: list[tuple[str, float]]) -> None:
    from rich.console import Console

    Console().rule(f"[bold]{step}")
    t0 = time.perf_counter()
    proc = subprocess.run([sys.executable, "-m", "shail_sumo.cli", *args])
    log.append((step, time.perf_counter() - t0))
    if proc.returncode != 0:
        raise InputError(f"demo step '{step}' failed (exit {proc.returncode}): shail-sumo {' '.join(args)}")


def run_demo(out: Path, steps: int = 30_000, egos: int = 20, seed: int = 1, envs: int | None = None) -> int:
    """The demo into ``out`` (replaced piece by piece); returns 0. ``envs``: the training environments
    of GAIL and SHAIL (None: train's default)."""
    from rich.console import Console
    from rich.table import Table

    from shail_sumo.paths import SYNTHETIC_ROOT, SYNTHETIC_SCENE

    if steps < 2048 or egos < 1:
        raise InputError(f"demo --steps {steps} / --egos {egos}: train at least 2048 steps on at least one ego")
    if envs is not None and envs < 1:
        raise InputError(f"demo --envs {envs}: give a positive number of training environments, e.g. 8")
    workers = ["--envs", str(envs)] if envs is not None else []
    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    scen = out / "scenario"
    log: list[tuple[str, float]] = []
    t0 = time.perf_counter()
    _run("convert the synthetic roundabout", ["convert-scenario", "--scene", SYNTHETIC_SCENE, "--data-root",
                                              str(SYNTHETIC_ROOT), "--out", str(scen)], log)
    _replay(scen, log)
    runs = {"gail": out / "runs" / "gail_A", "shail": out / "runs" / "shail_A"}
    _run(f"train GAIL ({steps} steps)", ["train", "--model", "gail", "--experiment", "A", "--scenario", str(scen),
                                         "--seed", str(seed), "--steps", str(steps), *workers, "--out", str(runs["gail"])], log)
    _run(f"train SHAIL, smooth options ({steps} low-level steps)",
         ["train", "--model", "shail", "--options", "smooth", "--experiment", "A", "--scenario", str(scen),
          "--seed", str(seed), "--steps", str(steps), *workers, "--out", str(runs["shail"])], log)
    evals = []
    for name in ("expert", "idm", "sumo", "gail", "shail"):
        ev = out / "eval" / f"A_{name}"
        src = ["--model", name] if name in ("expert", "idm", "sumo") else ["--run", str(runs[name])]
        _run(f"evaluate {name} on the first {egos} test egos", ["evaluate", "--experiment", "A", *src, "--scenario",
                                                               str(scen), "--max-egos", str(egos), "--out", str(ev)], log)
        evals.append(str(ev))
    figs = out / "figures"
    _run("the table and its figure", ["table", *evals, "--json", str(out / "table.json"), "--figure",
                                      str(figs / "results.png")], log)
    _run("training curves", ["curves", str(runs["gail"]), str(runs["shail"]), "--out", str(figs / "training_curves.png")], log)
    _run("SHAIL's safety layer", ["safety-figure", evals[-1], "--scenario", str(scen), "--out", str(figs / "shail_safety.png")], log)
    ego = _an_ego(Path(evals[0]))
    _run(f"one episode rendered (ego {ego})", ["render", "--scenario", str(scen), "--ego", str(ego), "--models",
                                              "expert,idm", "--run", str(runs["gail"]), "--run", str(runs["shail"]),
                                              "--out", str(figs / f"episode_ego{ego}.gif")], log)
    t = Table(title=f"demo: {time.perf_counter() - t0:.0f} s in all; everything is in {out}")
    t.add_column("step")
    t.add_column("seconds", justify="right")
    for step, sec in log:
        t.add_row(step, f"{sec:.1f}")
    Console().print(t)
    return 0


def _replay(scenario: Path, log: list[tuple[str, float]]) -> None:
    """Recording 000 replayed headless by the SUMO binary, with SUMO's own statistics."""
    from rich.console import Console
    from rich.table import Table

    from shail_sumo.replay import replay_headless

    Console().rule("[bold]replay recording 000 headless in SUMO")
    t0 = time.perf_counter()
    stats = replay_headless(scenario, 0)
    log.append(("replay recording 000 headless", time.perf_counter() - t0))
    t = Table(title="headless SUMO replay of recording 000")
    t.add_column("quantity")
    t.add_column("value", justify="right")
    for k, v in stats.items():
        t.add_row(k, str(v))
    Console().print(t)


def _an_ego(eval_dir: Path) -> int:
    """The first ego of an evaluation (its episodes.csv)."""
    import csv

    with (eval_dir / "episodes.csv").open(newline="") as fh:
        for row in csv.DictReader(fh):
            return int(row["ego"])
    raise InputError(f"{eval_dir}/episodes.csv has no episode")
