"""Where things are: the dataset root, the embedded synthetic scene, the committed SUMO scenario."""

from __future__ import annotations

import os
from pathlib import Path

from shail_sumo.errors import InputError

REPO_ROOT = Path(__file__).resolve().parents[1]
#: The embedded synthetic scene, laid out as a data root (maps/, recorded_trackfiles/).
SYNTHETIC_ROOT = REPO_ROOT / "scenarios" / "synthetic"
SYNTHETIC_SCENE = "SYN_Roundabout"
#: Its converted scenario, committed.
SYNTHETIC_SCENARIO = REPO_ROOT / "sumo_nets" / SYNTHETIC_SCENE
DATA_ROOT_ENV = "SHAIL_SUMO_DATA_ROOT"


def default_data_root() -> Path:
    """``$SHAIL_SUMO_DATA_ROOT``, else ``../shared/interaction`` relative to the repository root."""
    env = os.environ.get(DATA_ROOT_ENV)
    if env:
        return Path(env)
    return REPO_ROOT.parent / "shared" / "interaction"


def resolve_data_root(arg: str | os.PathLike[str] | None) -> Path:
    """The data root from ``--data-root``, the environment, or the default; it must exist."""
    root = Path(arg) if arg else default_data_root()
    if not root.is_dir():
        source = "--data-root" if arg else (f"${DATA_ROOT_ENV}" if os.environ.get(DATA_ROOT_ENV) else "the default")
        raise InputError(
            f"data root {root} (from {source}) is not a directory; pass --data-root DIR or set {DATA_ROOT_ENV}"
        )
    return root


def parse_recordings(text: str) -> list[int]:
    """``"0-4"``, ``"0,2,3"``, ``"1"`` -> sorted unique recording numbers."""
    out: set[int] = set()
    for part in text.split(","):
        part = part.strip()
        if not part:
            continue
        try:
            if "-" in part:
                a, b = part.split("-", 1)
                lo, hi = int(a), int(b)
                if hi < lo:
                    raise ValueError
                out.update(range(lo, hi + 1))
            else:
                out.add(int(part))
        except ValueError:
            raise InputError(f"--recordings {text!r}: {part!r} is not a number or range; use e.g. 0-4 or 0,2,3") from None
    if not out or min(out) < 0 or max(out) > 999:
        raise InputError(f"--recordings {text!r}: give recording numbers between 0 and 999, e.g. 0-4")
    return sorted(out)
