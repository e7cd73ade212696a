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
#: The pretrained SHAIL run shipped with the package (``--run pretrained``): its config.json, the
#: policy, and README.md with how it was trained and how it scores per scene.
PRETRAINED_RUN = Path(__file__).resolve().parent / "pretrained" / "shail"
PRETRAINED_NAME = "pretrained"


def run_path(text: str) -> Path:
    """A ``--run`` argument: a training run directory, or ``pretrained`` for :data:`PRETRAINED_RUN`
    (a directory of that name is given as ``./pretrained``)."""
    return PRETRAINED_RUN if text == PRETRAINED_NAME else Path(text)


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


def parse_numbers(text: str, option: str, hi: int, example: str) -> list[int]:
    """``"0-4"``, ``"0,2,3"``, ``"1"``, ``"1-3,7"`` -> sorted unique numbers in ``0..hi``; an
    :class:`InputError` naming ``option`` otherwise."""
    out: set[int] = set()
    for part in text.split(","):
        part = part.strip()
        if not part:
            continue
        try:
            if "-" in part:
                a, b = part.split("-", 1)
                lo, top = int(a), int(b)
                if top < lo:
                    raise ValueError
                out.update(range(lo, top + 1))
            else:
                out.add(int(part))
        except ValueError:
            raise InputError(f"{option} {text!r}: {part!r} is not a number or range; use e.g. {example}") from None
    if not out or min(out) < 0 or max(out) > hi:
        raise InputError(f"{option} {text!r}: give numbers between 0 and {hi}, e.g. {example}")
    return sorted(out)


def parse_recordings(text: str) -> list[int]:
    """``"0-4"``, ``"0,2,3"``, ``"1"`` -> sorted unique recording numbers."""
    return parse_numbers(text, "--recordings", 999, "0-4 or 0,2,3")
