"""What a sweep reports: the results table of its finished evaluations (:func:`write_table`) and the
state of every run and evaluation (:func:`status_rows`, :func:`print_status`: ``shail-sumo sweep
--status OUT``)."""

from __future__ import annotations

import json
import os
from pathlib import Path
from typing import TYPE_CHECKING, Any, Sequence

from shail_sumo.errors import InputError
from shail_sumo.training.sweep.config import TEST_RECORDING, SweepConfig
from shail_sumo.training.sweep.jobs import Job
from shail_sumo.training.sweep.state import checkpoint_steps, one_line, read_status, write_if_changed

if TYPE_CHECKING:
    from rich.console import Console


def write_table(cfg: SweepConfig, out: Path, evals: Sequence[Job], con: Console) -> bool:
    """``OUT/table.md`` (or ``.tex``), ``table.json`` and ``table.png`` from the finished evaluations."""
    if not evals:
        return True
    from shail_sumo.evaluation.table import collect, render

    dirs = [Path(j.dir) for j in evals]
    results = collect(dirs)
    text = render(results, cfg.table_format)
    write_if_changed(out / ("table.md" if cfg.table_format == "md" else "table.tex"), text)
    table_json = json.dumps(results, indent=1, sort_keys=True) + "\n"
    changed = not (out / "table.json").is_file() or (out / "table.json").read_text(encoding="utf-8") != table_json
    write_if_changed(out / "table.json", table_json)
    print(text, end="", file=con.file, flush=True)
    if cfg.table_figure and (changed or not (out / "table.png").is_file()):
        try:
            from shail_sumo.evaluation.figures import results_figure

            results_figure(results, dirs, out / "table.png")
        except Exception as exc:  # noqa: BLE001 - the table stands without its figure
            from rich.markup import escape

            con.print(f"[red]table figure failed:[/] {type(exc).__name__}: {escape(one_line(str(exc)))}")
            return False
    return True


def tested_on(job: Job) -> str:
    """What an evaluation tests: ``FT 000`` (A), ``FT 004`` (B), ``EP 004`` (C), ``EP 000-004 (zero-shot)``."""
    if job.test:
        return job.test
    try:
        scenario = job.argv[job.argv.index("--scenario") + 1]
        return f"{Path(scenario).name} {TEST_RECORDING[job.experiment]:03d}"
    except (ValueError, IndexError, KeyError):
        return "?"


def status_rows(out: str | os.PathLike[str]) -> list[dict[str, Any]]:
    """One row per evaluation of the sweep in ``OUT`` (``test``: what it tests; ``own_test``: whether
    that is its experiment's one test, A's or B's), and one per training run without any; a training
    run's state and steps are in the first of its rows only."""
    out = Path(out)
    f = out / "sweep.json"
    if not f.is_file():
        raise InputError(f"{out}: not a sweep directory (no sweep.json); pass the --out of 'shail-sumo sweep'")
    try:
        jobs = [Job(**{**j, "argv": tuple(j["argv"])}) for j in json.loads(f.read_text())["jobs"]]
    except (ValueError, KeyError, TypeError):
        raise InputError(f"{f}: unreadable; run the sweep again to rewrite it") from None
    order = {m["name"]: k for k, m in enumerate(json.loads(f.read_text()).get("models", []))}
    jobs.sort(key=lambda j: (j.experiment, order.get(j.name, 99), -1 if j.seed is None else j.seed))
    evals: dict[str, list[Job]] = {}
    for j in jobs:
        if j.kind == "eval" and j.train_dir:
            evals.setdefault(j.train_dir, []).append(j)
    rows = []
    for j in jobs:
        if j.kind == "eval" and j.train_dir:
            continue
        train: str | None = None
        steps: str | None = None
        if j.kind == "train":
            train = read_status(j.dir) or "pending"
            s = checkpoint_steps(j.dir)
            steps = f"{s:,}/{j.steps:,}" if j.steps and s is not None else (f"0/{j.steps:,}" if j.steps else None)
        for k, ev in enumerate([j] if j.kind == "eval" else evals.get(j.dir) or [None]):
            row = {"experiment": j.experiment, "model": j.name, "seed": j.seed,
                   "train": train if k == 0 else None, "steps": steps if train and k == 0 else None,
                   "test": None, "own_test": True, "eval": None, "success": None}
            if ev is not None:
                row["test"], row["own_test"] = tested_on(ev), ev.test is None
                # not started: pending while what it waits for (its training run, the expert evaluation
                # it reuses) may still come; not run once one of those failed
                waits = [read_status(d) or "pending" for d in ev.deps]
                row["eval"] = read_status(ev.dir) or \
                    ("pending" if all(w in ("done", "running", "pending") for w in waits) else "not run")
                try:
                    row["success"] = 100.0 * json.loads((Path(ev.dir) / "summary.json").read_text())["success_rate"]
                except (OSError, ValueError, KeyError, TypeError):
                    pass
            rows.append(row)
    return rows


def print_status(out: str | os.PathLike[str], console: Console | None = None) -> int:
    """Print the table of :func:`status_rows` and the counts of each state; 0."""
    from rich.console import Console
    from rich.markup import escape
    from rich.table import Table

    rows = status_rows(out)
    tests = not all(r["own_test"] for r in rows)  # the column only where C or zero-shot tests are
    t = Table(title=f"sweep {out}")
    for col, just in (("exp", "left"), ("model", "left"), ("seed", "right"), ("train", "left"),
                      ("steps", "right"), *((("tested on", "left"),) if tests else ()), ("eval", "left"),
                      ("success %", "right")):
        if not tests:
            t.add_column(col, justify=just)
        else:  # narrow terminals: the extra column folds rather than cut the model names short
            t.add_column(col, justify=just, min_width=max(len(r["model"]) for r in rows) if col == "model" else None,
                         overflow="fold" if col == "tested on" else "ellipsis")

    def fmt(s: str | None) -> str:
        if s is None:
            return "-"
        colour = {"done": "green", "running": "yellow"}.get(s, "red" if s.startswith("failed") else "")
        return f"[{colour}]{escape(s)}[/]" if colour else escape(s)

    for r in rows:
        t.add_row(r["experiment"], escape(r["model"]), "-" if r["seed"] is None else str(r["seed"]),
                  fmt(r["train"]) if r["train"] or r["test"] is None or r["seed"] is None else '"',
                  r["steps"] or "-", *((escape(r["test"] or "-"),) if tests else ()), fmt(r["eval"]),
                  "-" if r["success"] is None else f"{r['success']:.1f}")
    con = console or Console()
    con.print(t)
    counts: dict[str, int] = {}
    for r in rows:
        for k in ("train", "eval"):
            if r[k]:
                key = "failed" if r[k].startswith("failed") else r[k]
                counts[key] = counts.get(key, 0) + 1
    con.print(", ".join(f"{v} {k}" for k, v in sorted(counts.items())) + " (training runs and evaluations)")
    return 0
