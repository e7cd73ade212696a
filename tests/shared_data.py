"""The INTERACTION data root of the tests, the mark of the tests that read it, what a test run makes
once, and the command line run in the test's own process."""

from __future__ import annotations

import contextlib
import fcntl
import io
import os
import shutil
import subprocess
import traceback
from pathlib import Path
from typing import Callable, TypeVar

import pytest

from shail_sumo.paths import default_data_root

DATA = default_data_root()
HAVE_DATA = (DATA / "maps").is_dir() and (DATA / "recorded_trackfiles").is_dir()
SKIP_REASON = (f"INTERACTION data not found at {DATA} (set SHAIL_SUMO_DATA_ROOT to the folder holding maps/ "
               "and recorded_trackfiles/)")

F = TypeVar("F", bound=Callable[..., object])


def needs_data(fn: F) -> F:
    """Marks a test ``dataset`` and skips it, with the reason, where the data root is absent."""
    return pytest.mark.dataset(pytest.mark.skipif(not HAVE_DATA, reason=SKIP_REASON)(fn))


def made_once(tmp_path_factory: pytest.TempPathFactory, name: str, make: Callable[[Path], None]) -> Path:
    """The directory ``name`` under the run's temporary root, made by ``make(directory)`` once per
    test run: with pytest-xdist the first worker to ask makes it under a file lock while the others
    wait, then all read it (a make that raised is tried again by the next one)."""
    base = tmp_path_factory.getbasetemp()
    if os.environ.get("PYTEST_XDIST_WORKER"):
        base = base.parent  # the workers' common root (pytest-N/, each worker has pytest-N/popen-gwK/)
    d = base / "made_once" / name
    d.parent.mkdir(parents=True, exist_ok=True)
    with open(d.parent / f"{name}.lock", "w") as lock:
        fcntl.flock(lock, fcntl.LOCK_EX)
        if not (d.parent / f"{name}.done").exists():
            shutil.rmtree(d, ignore_errors=True)
            d.mkdir()
            make(d)
            (d.parent / f"{name}.done").touch()
    return d


def cli_in_process(*args: str | Path) -> subprocess.CompletedProcess:
    """``shail-sumo ARGS`` run by :func:`shail_sumo.cli.main` in this process, its stdout and stderr
    captured, as :func:`subprocess.run` would report the console script (argparse's exit code on a
    bad option; an uncaught exception's traceback on stderr with exit code 1). For commands that
    stop at their input checks, where a child process would spend its time importing."""
    from shail_sumo.cli import main

    argv = [str(a) for a in args]
    out, err = io.StringIO(), io.StringIO()
    with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
        try:
            code = main(argv)
        except SystemExit as exc:
            code = exc.code if isinstance(exc.code, int) else (0 if exc.code is None else 1)
        except Exception:  # noqa: BLE001 - reported as the console script would report it
            traceback.print_exc()
            code = 1
    return subprocess.CompletedProcess(["shail-sumo", *argv], code, out.getvalue(), err.getvalue())
