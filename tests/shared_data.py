"""The INTERACTION data root of the tests, the mark of the tests that read it, and what a test run makes once."""

from __future__ import annotations

import fcntl
import os
import shutil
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
