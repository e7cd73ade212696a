"""One run of a sweep as a Ray task: :func:`execute` runs the ordinary ``shail-sumo`` command of a
:class:`Job` in a process of its own, resumes an interrupted training run from its checkpoint, and
records every attempt (``attempts.jsonl``, the log) and the run's ``status``.

The command runs as ``python -m shail_sumo.cli ARGS`` through :mod:`shail_sumo.training.sweep.child`,
which ties that process to the task's: libsumo runs one simulation per process, and a crash, SUMO's
or anything else, costs that run only.
"""

from __future__ import annotations

import json
import os
import socket
import subprocess
import sys
import threading
import time
from pathlib import Path
from typing import Any, Sequence

from shail_sumo.training.sweep.jobs import Job
from shail_sumo.training.sweep.state import (
    CLI_ERROR,
    EXCEPTION_LINE,
    attempts_started,
    checkpoint_steps,
    clean,
    failure_reason,
    is_done,
    write_status,
)

#: the module a task's command runs as (``python -m shail_sumo.cli ARGS`` is ``shail-sumo ARGS``)
CLI_MODULE = "shail_sumo.cli"
#: the module that runs it in a process tied to the task's (:mod:`shail_sumo.training.sweep.child`)
CHILD_MODULE = "shail_sumo.training.sweep.child"


def _child_argv(argv: Sequence[str]) -> list[str]:
    """The command line of ``shail-sumo ARGS`` in a child process that dies with this one."""
    return [sys.executable, "-m", CHILD_MODULE, str(os.getpid()), CLI_MODULE, *argv]


def execute(job: Job) -> dict[str, Any]:
    """Run one job here (inside a Ray task): skip it when done, resume or start it, record its status.

    The command runs in a child process that dies with this one (``PR_SET_PDEATHSIG``), so a
    killed driver, whose Ray workers die with it, leaves no training behind."""
    run_dir = Path(job.dir)
    if is_done(job):
        return {"status": "done", "mode": "skipped", "seconds": 0.0}
    run_dir.mkdir(parents=True, exist_ok=True)
    argv = list(job.argv)
    steps = checkpoint_steps(run_dir) if job.resumable else None
    if steps is not None and (run_dir / "config.json").is_file():
        mode = f"resume from checkpoint at {steps} low-level steps"
        argv = ["train", "--resume", str(run_dir)]
    else:
        mode = "fresh"
        clean(run_dir)
    write_status(run_dir, "running")
    attempts = run_dir / "attempts.jsonl"
    n = attempts_started(attempts) + 1
    log_path = run_dir / f"{job.kind}.log"
    t0 = time.time()
    resumed_from = steps if mode != "fresh" else None
    with attempts.open("a", encoding="utf-8") as fh:  # a start line now: a killed attempt still counts
        fh.write(json.dumps({"event": "start", "attempt": n, "mode": mode, "resumed_from": resumed_from,
                             "host": socket.gethostname(), "node": _ray_node(), "start": round(t0, 3)}) + "\n")
    stderr_tail: list[str] = []
    exception_lines: list[str] = []
    with log_path.open("a", encoding="utf-8") as log:
        log.write(f"=== sweep attempt {n} on {socket.gethostname()} at {time.strftime('%Y-%m-%d %H:%M:%S')}: {mode}: "
                  f"shail-sumo {' '.join(argv)}\n")
        log.flush()
        env = {**os.environ, "PYTHONUNBUFFERED": "1"}
        proc = subprocess.Popen(_child_argv(argv), stdout=log, stderr=subprocess.PIPE, stdin=subprocess.DEVNULL,
                                env=env, text=True, errors="replace", bufsize=1)
        lock = threading.Lock()

        def pump() -> None:  # the log gets every line; the reason is picked from the last lines and exceptions
            for line in proc.stderr:
                with lock:
                    log.write(line)
                    log.flush()
                keep = EXCEPTION_LINE.match(line.strip()) or CLI_ERROR.match(line.strip())
                (exception_lines if keep else stderr_tail).append(line)
                del stderr_tail[:-20], exception_lines[:-50]

        reader = threading.Thread(target=pump, daemon=True)
        reader.start()
        rc = proc.wait()
        reader.join()
        seconds = time.time() - t0
        if rc == 0 and job.kind == "eval" and not (run_dir / "summary.json").is_file():
            rc, stderr_tail = 1, ["evaluate exited without writing summary.json"]
        reason = None if rc == 0 else failure_reason(exception_lines + stderr_tail[-1:], rc)
        log.write(f"=== sweep attempt {n}: {'done' if rc == 0 else 'failed: ' + reason} in {seconds:.1f} s\n")
    with attempts.open("a", encoding="utf-8") as fh:
        fh.write(json.dumps({"event": "end", "attempt": n, "seconds": round(seconds, 2), "rc": rc,
                             "reason": reason}) + "\n")
    write_status(run_dir, "done" if rc == 0 else f"failed: {reason}")
    return {"status": "done" if rc == 0 else "failed", "reason": reason, "mode": mode, "seconds": seconds}


def _ray_node() -> str | None:
    """The Ray node this task runs on (None outside Ray)."""
    try:
        import ray

        return ray.get_runtime_context().get_node_id() if ray.is_initialized() else None
    except Exception:  # noqa: BLE001 - only a label
        return None
