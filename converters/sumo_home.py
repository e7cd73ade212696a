"""Locate the SUMO installation that came from PyPI (eclipse-sumo); never ask the user for SUMO_HOME.

This module does not import libsumo (only ``shail_sumo.sim`` does). Shared by both packages;
:mod:`converters.sumo_home` re-exports it.
"""

from __future__ import annotations

import os
import shutil
from functools import lru_cache
from pathlib import Path

from converters.errors import ShailSumoError


@lru_cache(maxsize=1)
def sumo_home() -> Path:
    """The SUMO_HOME of the installed ``eclipse-sumo`` package (set in ``os.environ`` as well)."""
    try:
        import sumo  # the eclipse-sumo wheel
    except ImportError as exc:  # pragma: no cover - only without the dependency
        raise ShailSumoError(
            "SUMO is not installed (python package 'eclipse-sumo' missing); run 'make install'"
        ) from exc
    home = Path(getattr(sumo, "SUMO_HOME", Path(sumo.__file__).parent))
    os.environ["SUMO_HOME"] = str(home)
    return home


@lru_cache(maxsize=None)
def sumo_binary(name: str) -> str:
    """Absolute path of a SUMO tool (``netconvert``, ``sumo``, ``sumo-gui``) of the installed package."""
    home = sumo_home()
    candidate = home / "bin" / name
    if candidate.exists():
        return str(candidate)
    found = shutil.which(name)
    if found:
        return found
    raise ShailSumoError(f"SUMO tool {name!r} not found under {home / 'bin'}; reinstall with 'make install'")
