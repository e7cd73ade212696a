"""The sweep's driver: :func:`run_sweep` plans the runs of a config, skips what is done, submits the
others as Ray tasks (:func:`shail_sumo.training.sweep.tasks.execute`) on a local Ray or a cluster,
each evaluation once what it waits for is done, shows the progress, and writes the table."""

from __future__ import annotations

import json
import os
import re
import socket
import time
from dataclasses import asdict
from pathlib import Path
from types import ModuleType
from typing import TYPE_CHECKING, Any, Sequence, TextIO

from shail_sumo.errors import ConfigError, InputError
from shail_sumo.training.sweep.config import load_config
from shail_sumo.training.sweep.jobs import Job, plan
from shail_sumo.training.sweep.report import write_table
from shail_sumo.training.sweep.state import (
    STATUS,
    check_spec,
    checkpoint_steps,
    is_done,
    one_line,
    read_status,
    write_if_changed,
    write_status,
)
from shail_sumo.training.sweep.tasks import execute

if TYPE_CHECKING:
    from rich.console import Console

LOCK = ".sweep.lock"


def _lock(out: Path) -> TextIO:
    """``OUT/.sweep.lock``, held (with this driver's pid in it) until it is closed."""
    import fcntl

    fh = (out / LOCK).open("a+")
    try:
        fcntl.flock(fh, fcntl.LOCK_EX | fcntl.LOCK_NB)
    except OSError:
        fh.seek(0)
        raise InputError(f"{out}: another sweep driver is running on it (pid {fh.read().strip() or '?'}); wait for it "
                         "or use another --out") from None
    fh.seek(0)
    fh.truncate()
    fh.write(f"{os.getpid()}\n")
    fh.flush()
    return fh


def _check_reachable(address: str) -> None:
    """A ``host:port`` address must accept a TCP connection (Ray itself retries for minutes)."""
    m = re.fullmatch(r"(?:\w+://)?\[?([^\]]+?)\]?:(\d+)", address.strip())
    if not m:
        return  # 'auto', or a form Ray resolves itself
    try:
        socket.create_connection((m.group(1), int(m.group(2))), timeout=10).close()
    except OSError as exc:
        raise InputError(f"--address {address}: nothing answers there ({exc.strerror or type(exc).__name__}); give "
                         "the head node's address (ray start --head prints it) or leave out --address") from None


def _start_ray(address: str | None, cpus: int | None) -> ModuleType:
    """``ray``, joined to the cluster at ``address`` or started locally with ``cpus`` CPUs."""
    import logging

    os.environ.setdefault("RAY_USAGE_STATS_ENABLED", "0")
    import ray

    kw: dict[str, Any] = {"include_dashboard": False, "log_to_driver": False, "logging_level": logging.WARNING,
                          "configure_logging": True}
    if address:
        try:
            ray.init(address=address, **kw)
        except Exception as exc:  # noqa: BLE001 - any failure to join is the address's
            first = str(exc).strip().splitlines()[0] if str(exc).strip() else type(exc).__name__
            raise InputError(f"--address {address}: cannot join a Ray cluster there ({first}); start one with "
                             "'ray start --head' or leave out --address for a local Ray") from None
    else:
        # "local": a Ray of its own, even where another one (a "ray start" cluster) runs on this machine
        ray.init(address="local", num_cpus=cpus or os.cpu_count() or 1, object_store_memory=128 * 2**20, **kw)
    return ray


def _largest_node_cpus(ray: ModuleType) -> float:
    """The CPUs of the largest live Ray node (a task needs them on one node)."""
    return max((n.get("Resources", {}).get("CPU", 0.0) for n in ray.nodes() if n.get("Alive")), default=0.0)


def run_sweep(config: str | os.PathLike[str], out: str | os.PathLike[str], address: str | None = None,
              cpus: int | None = None, console: Console | None = None) -> int:
    """Run (or continue) a sweep; 0 when every run and evaluation is done, 1 when any failed."""
    from rich.console import Console
    from rich.markup import escape
    from rich.progress import BarColumn, MofNCompleteColumn, Progress, TextColumn, TimeElapsedColumn

    cfg = load_config(config)
    if address and cpus is not None:
        raise InputError("--cpus sets the CPUs of the local Ray the sweep starts; a cluster (--address) has its own")
    if cpus is not None and cpus < 1:
        raise InputError(f"--cpus {cpus}: give at least 1")
    if address:
        _check_reachable(address)
    out = Path(out).resolve()
    jobs = plan(cfg, out)
    for j in jobs:
        check_spec(j)
    out.mkdir(parents=True, exist_ok=True)
    lock = _lock(out)
    con = console or Console(soft_wrap=True)
    sweep: dict[str, Any] = {"config": cfg.path, "scenario": cfg.scenario}
    if cfg.c_scenarios:
        sweep["c_scenarios"] = list(cfg.c_scenarios)
    sweep["table"] = {"format": cfg.table_format, "figure": cfg.table_figure}
    sweep["models"] = [asdict(m) for m in cfg.models]
    if cfg.zero_shot:
        sweep["zero_shot"] = [asdict(z) for z in cfg.zero_shot]
    sweep["jobs"] = [j.record() for j in jobs]
    write_if_changed(out / "sweep.json", json.dumps(sweep, indent=1) + "\n")

    trains = [j for j in jobs if j.kind == "train"]
    evals = [j for j in jobs if j.kind == "eval"]
    done = {j.dir for j in jobs if is_done(j)}
    todo = [j for j in jobs if j.dir not in done]
    failed: dict[str, str] = {}
    con.print(f"sweep {Path(cfg.path).name} -> {out}: {len(trains)} training runs, {len(evals)} evaluations; "
              f"{len(done)} already done, {len(todo)} to run")
    if todo:
        ray = _start_ray(address, cpus)
        try:
            need = max(j.cpus for j in todo)
            have = _largest_node_cpus(ray)
            if need > have:
                raise ConfigError(f"a task asks for {need:g} CPUs but the largest Ray node has {have:g}; lower "
                                  "[train] cpus / [eval] cpus (or the model's cpus) or give the sweep more (--cpus)")
            t_start = time.time()
            remote = ray.remote(max_retries=2)(execute)
            running: dict[Any, Job] = {}

            def submit(job: Job) -> None:
                spec = Path(job.dir) / "sweep_run.json"
                if not spec.is_file():
                    spec.parent.mkdir(parents=True, exist_ok=True)
                    spec.write_text(json.dumps(job.spec(), indent=1) + "\n")
                running[remote.options(num_cpus=job.cpus, name=job.key).remote(job)] = job

            waiting = []  # evaluations whose training run (or expert evaluation) is not done yet
            for j in todo:
                if any(d not in done for d in j.deps):
                    waiting.append(j)
                else:
                    submit(j)
            columns = (TextColumn("{task.description}"), BarColumn(), MofNCompleteColumn(), TimeElapsedColumn())
            with Progress(*columns, console=con) as bar:
                task = bar.add_task("sweep", total=len(todo))
                finished = 0
                while running:
                    bar.update(task, completed=finished, description=_describe(list(running.values()), t_start))
                    ready, _ = ray.wait(list(running), num_returns=1, timeout=1.0)
                    for ref in ready:
                        job = running.pop(ref)
                        finished += 1
                        try:
                            res = ray.get(ref)
                        except Exception as exc:  # the task itself died (its worker or node): recorded as failed
                            why = str(exc).strip().splitlines()[0] if str(exc).strip() else type(exc).__name__
                            res = {"status": "failed", "mode": "?", "seconds": 0.0,
                                   "reason": f"the Ray task died: {one_line(why)}"}
                            Path(job.dir).mkdir(parents=True, exist_ok=True)
                            write_status(Path(job.dir), f"failed: {res['reason']}")
                        if res["status"] == "done":
                            done.add(job.dir)
                            bar.console.print(f"[green]done[/] {escape(job.key)} ({escape(res['mode'])}, "
                                              f"{res['seconds']:.0f} s)")
                        else:
                            failed[job.dir] = res["reason"]
                            bar.console.print(f"[red]failed[/] {escape(job.key)}: {escape(res['reason'])}")
                        for w in [w for w in waiting if job.dir in w.deps]:
                            if job.dir not in done:  # what it waits for failed: not run
                                waiting.remove(w)
                                finished += 1
                            elif all(d in done for d in w.deps):
                                waiting.remove(w)
                                submit(w)
                bar.update(task, completed=finished, description="sweep")
        finally:
            ray.shutdown()
    n_failed_eval = sum(1 for j in evals if j.dir in failed or any(d in failed for d in j.deps))
    ok = write_table(cfg, out, [j for j in evals if j.dir in done], con)
    lock.close()
    n_train_failed = sum(1 for j in trains if j.dir in failed)
    con.print(f"{sum(1 for j in trains if j.dir in done)}/{len(trains)} training runs and "
              f"{sum(1 for j in evals if j.dir in done)}/{len(evals)} evaluations done"
              + (f"; [red]{n_train_failed} training run(s) and {n_failed_eval} evaluation(s) failed or not run[/] "
                 f"(shail-sumo sweep --status {out})" if failed else ""))
    return 1 if failed or not ok else 0


def _describe(jobs: Sequence[Job], since: float) -> str:
    """The progress bar's text: what runs now (status ``running`` written since ``since``), with steps."""
    now = []
    for j in jobs:
        try:
            if read_status(j.dir) == "running" and (Path(j.dir) / STATUS).stat().st_mtime >= since - 1:
                s = checkpoint_steps(j.dir) if j.kind == "train" and j.steps else None
                now.append(j.key + (f" {s:,}/{j.steps:,}" if s is not None else ""))
        except OSError:
            continue
    shown = "; ".join(now[:3]) + ("; ..." if len(now) > 3 else "")
    return f"sweep: {len(now)} running, {len(jobs) - len(now)} queued" + (f" ({shown})" if shown else "")
