"""The state of a sweep's runs, kept in their directories: ``status`` (``running``, ``done``,
``failed: <reason>``), the checkpoint an interrupted run resumes from, ``attempts.jsonl``, and what
a fresh attempt clears; the reason of a failed command, read off its stderr."""

from __future__ import annotations

import json
import os
import re
import shutil
from pathlib import Path
from typing import Any, Sequence

from shail_sumo.errors import ConfigError
from shail_sumo.training.sweep.jobs import Job

STATUS = "status"
KEEP = ("train.log", "eval.log", "attempts.jsonl", "sweep_run.json", STATUS)


def read_status(run_dir: str | os.PathLike[str]) -> str | None:
    """``done``, ``running``, ``failed: ...`` or None (never started)."""
    try:
        return (Path(run_dir) / STATUS).read_text(encoding="utf-8").strip() or None
    except OSError:
        return None


def is_done(job: Job) -> bool:
    """Whether ``job`` is done: its status says so (and an evaluation has its ``summary.json``)."""
    if read_status(job.dir) != "done":
        return False
    return job.kind == "train" or (Path(job.dir) / "summary.json").is_file()


def checkpoint_steps(run_dir: str | os.PathLike[str]) -> int | None:
    """Low-level steps of the run's checkpoint (``checkpoint/state.json``), or None without one."""
    for sub in ("checkpoint", ".checkpoint.old"):  # .old: killed between the checkpoint's two renames
        try:
            return int(json.loads((Path(run_dir) / sub / "state.json").read_text())["steps"])
        except (OSError, ValueError, KeyError, TypeError):
            continue
    return None


def write_status(run_dir: Path, text: str) -> None:
    """Replace ``RUN/status`` with ``text`` at once (a reader never sees half of it)."""
    tmp = run_dir / f".{STATUS}.tmp"
    tmp.write_text(text + "\n", encoding="utf-8")
    os.replace(tmp, run_dir / STATUS)


def one_line(text: str) -> str:
    """``text`` on one line, blanks collapsed, at most 500 characters."""
    text = " ".join(text.split())
    return text[:500]


#: a Python exception's last traceback line, ``OSError: Error reading file ...``
EXCEPTION_LINE = re.compile(r"^(?:[A-Za-z_][\w.]*\.)?[A-Z]\w*(?:Error|Exception|Exit|Interrupt)\b(?::.*)?$")
#: what a process says when another one, the one with the real error, has died
SECONDARY = ("BrokenPipeError", "EOFError", "ConnectionResetError", "ConnectionRefusedError")
CLI_ERROR = re.compile(r"^shail-sumo [\w-]+: error: ")


def failure_reason(stderr_lines: Sequence[str], rc: int) -> str:
    """One line for a failed command's status, from its stderr: the CLI's own ``shail-sumo train:
    error: ...`` message if there is one, else the last exception that is not a broken pipe (a
    training env's, when the trainer only saw its worker's pipe break), else the last line."""
    lines = [ln.strip() for ln in stderr_lines if ln.strip()]
    cli = [ln for ln in lines if CLI_ERROR.match(ln)]
    exceptions = [ln for ln in lines if EXCEPTION_LINE.match(ln)]
    primary = [ln for ln in exceptions if not ln.startswith(SECONDARY)]
    if cli:
        reason = CLI_ERROR.sub("", cli[-1])
    elif primary or exceptions:
        reason = (primary or exceptions)[-1]
    elif lines:
        reason = lines[-1]
    else:
        reason = ""
    if rc < 0:
        import signal

        try:
            sig = signal.Signals(-rc).name
        except ValueError:
            sig = f"signal {-rc}"
        return f"the command was killed by {sig}" + (f"; last: {one_line(reason)}" if reason else "")
    return one_line(reason) if reason else f"the command exited with code {rc} and no message"


def clean(run_dir: Path) -> None:
    """Before a fresh attempt: remove what an earlier, unfinished attempt left (its logs stay)."""
    for p in run_dir.iterdir():
        if p.name in KEEP:
            continue
        shutil.rmtree(p) if p.is_dir() and not p.is_symlink() else p.unlink()


def read_attempts(path: str | os.PathLike[str]) -> list[dict[str, Any]]:
    """The lines of a run's ``attempts.jsonl`` (``event``: start, then end unless it was killed)."""
    try:
        lines = Path(path).read_text(encoding="utf-8").splitlines()
    except OSError:
        return []
    out = []
    for ln in lines:
        try:
            out.append(json.loads(ln))
        except ValueError:  # a line cut by a kill
            continue
    return out


def attempts_started(path: Path) -> int:
    """How many attempts the ``attempts.jsonl`` at ``path`` records as started."""
    return sum(1 for a in read_attempts(path) if a.get("event") == "start")


def check_spec(job: Job) -> None:
    """A run directory started under another spec (its ``sweep_run.json``) is a :class:`ConfigError`:
    the sweep does not take over a run it did not ask for."""
    f = Path(job.dir) / "sweep_run.json"
    if not f.is_file():
        return
    try:
        old = json.loads(f.read_text())
    except ValueError:
        return
    if old != job.spec():
        diff = [a for a in old.get("argv", []) if a not in job.spec()["argv"]] or old.get("argv", [])
        raise ConfigError(f"{job.dir} was started by another config (its sweep_run.json has {' '.join(diff)}); "
                          "sweep into another --out, or delete that run directory to start it anew")


def write_if_changed(path: Path, text: str) -> None:
    """Write ``text`` to ``path`` unless it holds it already (its mtime then stays)."""
    if not path.is_file() or path.read_text(encoding="utf-8") != text:
        path.write_text(text, encoding="utf-8")
