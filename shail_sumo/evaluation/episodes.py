"""Episode records of the evaluation (:mod:`shail_sumo.evaluation.metrics` imports them back): the
validated per-episode time series (:class:`EpisodeRecord`) and its CSV form, one row per sample, which
:func:`write_episodes_csv` / :func:`read_episodes_csv` round-trip bit-exactly."""

from __future__ import annotations

import csv
import math
from collections.abc import Iterable, Mapping, Sequence
from dataclasses import dataclass, fields
from pathlib import Path
from typing import Any

import numpy as np

from shail_sumo.errors import InputError

#: Tolerance (s) for comparing times that come from sums of 0.1 s steps.
TIME_TOL: float = 1e-6

#: The array fields of :class:`EpisodeRecord`, in CSV order.
ARRAY_FIELDS: tuple[str, ...] = ("t", "x", "y", "speed", "accel")
_SCALAR_BOOL_FIELDS: tuple[str, ...] = ("collided", "ego_at_fault", "scene_collision", "success_end",
                                         "induced_collision")
_SCALAR_FLOAT_FIELDS: tuple[str, ...] = ("start_t", "recording_end_t")
_SCALAR_INT_FIELDS: tuple[str, ...] = ("handovers",)

#: Columns of :func:`episodes_to_rows` / the episodes CSV: one row per sample; the per-episode
#: scalars are repeated on every row of their episode.
CSV_COLUMNS: tuple[str, ...] = (
    "episode", "recording", "ego", "step", *ARRAY_FIELDS, *_SCALAR_BOOL_FIELDS, *_SCALAR_FLOAT_FIELDS,
    *_SCALAR_INT_FIELDS,
)

_STEP_KEYS: tuple[str, ...] = ("t", "x", "y", "speed", "accel", "ego_collision", "ego_at_fault", "collision")


# --------------------------------------------------------------------------------------- records
@dataclass(frozen=True, eq=False)
class EpisodeRecord:
    """One episode of one ego: per-sample arrays and per-episode flags (see the module docstring).

    The arrays are copied to read-only ``float64`` arrays. Equality (``==``) is bit-exact on
    every array and scalar (so ``-0.0 != 0.0`` and two NaNs are equal); records are unhashable.
    """

    t: np.ndarray
    x: np.ndarray
    y: np.ndarray
    speed: np.ndarray
    accel: np.ndarray
    ego: int
    recording: int
    collided: bool
    ego_at_fault: bool
    scene_collision: bool
    success_end: bool
    start_t: float
    recording_end_t: float
    #: two *non-ego* vehicles overlapped on some step at a frame where the recording has the same
    #: two apart (``info["induced_collision"]``): a collision the simulation made, not the dataset
    induced_collision: bool = False
    #: vehicles handed over from replay to reactive driving during the episode
    handovers: int = 0

    def __post_init__(self) -> None:
        where = f"episode of ego {self.ego!r} (recording {self.recording!r})"
        n = None
        for name in ARRAY_FIELDS:
            arr = np.array(getattr(self, name), dtype=np.float64, copy=True)
            if arr.ndim != 1:
                raise InputError(f"{where}: {name} has shape {arr.shape}; give a 1-D array over samples")
            if n is None:
                n = arr.size
                if n < 1:
                    raise InputError(f"{where}: no samples; a record needs at least the reset state")
            elif arr.size != n:
                raise InputError(f"{where}: {name} has {arr.size} samples but t has {n}; give equal lengths")
            if not np.all(np.isfinite(arr)):
                k = int(np.flatnonzero(~np.isfinite(arr))[0])
                raise InputError(f"{where}: {name}[{k}] = {arr[k]!r} is not finite")
            arr.setflags(write=False)
            object.__setattr__(self, name, arr)
        if n is not None and n > 1 and not np.all(np.diff(self.t) > 0):
            k = int(np.flatnonzero(np.diff(self.t) <= 0)[0])
            raise InputError(f"{where}: t[{k + 1}] = {self.t[k + 1]!r} <= t[{k}] = {self.t[k]!r}; "
                             "times must increase strictly")
        for name in ("ego", "recording"):
            v = getattr(self, name)
            if isinstance(v, (bool, np.bool_)) or not isinstance(v, (int, np.integer)):
                raise InputError(f"{where}: {name} = {v!r} must be an integer")
            object.__setattr__(self, name, int(v))
        for name in _SCALAR_BOOL_FIELDS:
            v = getattr(self, name)
            if not isinstance(v, (bool, np.bool_)):
                raise InputError(f"{where}: {name} = {v!r} must be a bool")
            object.__setattr__(self, name, bool(v))
        for name in _SCALAR_FLOAT_FIELDS:
            v = float(getattr(self, name))
            if not math.isfinite(v):
                raise InputError(f"{where}: {name} = {v!r} is not finite")
            object.__setattr__(self, name, v)
        for name in _SCALAR_INT_FIELDS:
            v = getattr(self, name)
            if isinstance(v, (bool, np.bool_)) or not isinstance(v, (int, np.integer)) or v < 0:
                raise InputError(f"{where}: {name} = {v!r} must be a non-negative integer")
            object.__setattr__(self, name, int(v))
        if abs(self.t[0] - self.start_t) > TIME_TOL:
            raise InputError(f"{where}: t[0] = {self.t[0]!r} differs from start_t = {self.start_t!r}; "
                             "sample 0 must be the reset state")
        if self.t[-1] > self.recording_end_t + TIME_TOL:
            raise InputError(f"{where}: last t = {self.t[-1]!r} is after recording_end_t = "
                             f"{self.recording_end_t!r}; give the recording's real end time")
        if self.ego_at_fault and not self.collided:
            raise InputError(f"{where}: ego_at_fault is True but collided is False; an at-fault ego collided")
        if self.collided and not self.scene_collision:
            raise InputError(f"{where}: collided is True but scene_collision is False; an ego collision "
                             "is a scene collision")

    # ------------------------------------------------------------------------------ equality
    def __eq__(self, other: object) -> bool:
        if not isinstance(other, EpisodeRecord):
            return NotImplemented
        for f in fields(self):
            a, b = getattr(self, f.name), getattr(other, f.name)
            if isinstance(a, np.ndarray):
                if a.shape != b.shape or a.tobytes() != b.tobytes():
                    return False
            elif isinstance(a, float):
                if np.float64(a).tobytes() != np.float64(b).tobytes():
                    return False
            elif a != b or type(a) is not type(b):
                return False
        return True

    __hash__ = None  # type: ignore[assignment]

    # ---------------------------------------------------------------------------- properties
    @property
    def key(self) -> tuple[int, int]:
        """``(recording, ego)``, what pairs a policy episode with its expert replay."""
        return (self.recording, self.ego)

    @property
    def n_steps(self) -> int:
        """Executed steps: samples minus the reset state."""
        return int(self.t.size - 1)

    @property
    def duration(self) -> float:
        """``t[-1] - start_t`` (s)."""
        return float(self.t[-1] - self.start_t)

    @property
    def step_accel(self) -> np.ndarray:
        """The executed acceleration of each step, ``accel[1:]`` (m/s²)."""
        return self.accel[1:]

    # ---------------------------------------------------------------------------- builders
    @classmethod
    def from_steps(
        cls,
        steps: Sequence[Mapping[str, Any]],
        *,
        recording_end_t: float,
        ego: int | None = None,
        recording: int | None = None,
        start_t: float | None = None,
        success_end: bool | None = None,
    ) -> EpisodeRecord:
        """Build a record from the env's ``info`` dicts: the reset ``info`` first, then one per step.

        Each dict needs the keys ``t``, ``x``, ``y``, ``speed``, ``accel``, ``ego_collision``,
        ``ego_at_fault`` and ``collision``; the episode flags are the "any step" of the last three
        (``collided``, ``ego_at_fault``, ``scene_collision``; an ego collision also counts as a
        scene collision, as :class:`shail_sumo.features.safety.CollisionReport` defines it). ``ego`` / ``recording`` default to
        the dicts' ``"ego"`` / ``"recording"`` entries (the env writes them), ``start_t`` to the
        first ``t``, and ``success_end`` to the last dict's ``"reached_end"`` entry, else its
        ``"success"`` entry (the env's: reached the end without collision), else False.
        ``recording_end_t`` (s) is not in the ``info`` and must be given. ``induced_collision`` is
        the "any step" of the dicts' ``"induced_collision"`` entries, ``handovers`` the last dict's
        ``"handovers_total"`` (both absent: False, 0).
        """
        if len(steps) == 0:
            raise InputError("from_steps got no info dicts; pass the reset info and one per step")
        for k, d in enumerate(steps):
            missing = [key for key in _STEP_KEYS if key not in d]
            if missing:
                raise InputError(f"from_steps: info dict {k} lacks {', '.join(missing)}; "
                                 f"every dict needs {', '.join(_STEP_KEYS)}")
        first, last = steps[0], steps[-1]

        def _ident(name: str, given: int | None) -> int:
            if given is not None:
                return given
            if name not in first:
                raise InputError(f"from_steps: no {name!r} argument and no {name!r} key in the info dicts")
            return first[name]

        if success_end is None:
            success_end = bool(last.get("reached_end", last.get("success", False)))
        arrays = {name: np.array([float(d[name]) for d in steps], dtype=np.float64) for name in ARRAY_FIELDS}
        return cls(
            **arrays,
            ego=_ident("ego", ego),
            recording=_ident("recording", recording),
            collided=any(bool(d["ego_collision"]) for d in steps),
            ego_at_fault=any(bool(d["ego_at_fault"]) for d in steps),
            scene_collision=any(bool(d["collision"]) or bool(d["ego_collision"]) for d in steps),
            success_end=bool(success_end),
            start_t=float(arrays["t"][0]) if start_t is None else float(start_t),
            recording_end_t=float(recording_end_t),
            induced_collision=any(bool(d.get("induced_collision", False)) for d in steps),
            handovers=int(last.get("handovers_total", 0)),
        )


# ---------------------------------------------------------------------------------------- CSV
def _fmt_float(v: float) -> str:
    return repr(float(v))  # shortest string that round-trips the float64 exactly


def episodes_to_rows(episodes: Sequence[EpisodeRecord]) -> list[dict[str, int | float | bool]]:
    """One row per sample (:data:`CSV_COLUMNS`): ``episode`` (index in ``episodes``), ``recording``,
    ``ego``, ``step`` (sample index, 0 = reset state), the array values, and the episode's scalars
    repeated on every row. Values are Python ints, floats and bools."""
    rows: list[dict[str, int | float | bool]] = []
    for i, e in enumerate(episodes):
        if not isinstance(e, EpisodeRecord):
            raise InputError(f"episodes_to_rows: item {i} is a {type(e).__name__}, not an EpisodeRecord")
        scalars: dict[str, int | float | bool] = {name: bool(getattr(e, name)) for name in _SCALAR_BOOL_FIELDS}
        scalars.update({name: float(getattr(e, name)) for name in _SCALAR_FLOAT_FIELDS})
        scalars.update({name: int(getattr(e, name)) for name in _SCALAR_INT_FIELDS})
        for k in range(e.t.size):
            row: dict[str, int | float | bool] = {"episode": i, "recording": e.recording, "ego": e.ego, "step": k}
            row.update({name: float(getattr(e, name)[k]) for name in ARRAY_FIELDS})
            row.update(scalars)
            rows.append(row)
    return rows


def rows_to_episodes(rows: Iterable[Mapping[str, Any]]) -> list[EpisodeRecord]:
    """Inverse of :func:`episodes_to_rows` (rows of one episode must be consecutive, steps 0, 1, ...).

    Accepts typed values or the strings of the CSV (bools as ``0``/``1``/``True``/``False``).
    """

    def _bool(v: Any, where: str) -> bool:
        if isinstance(v, (bool, np.bool_)):
            return bool(v)
        s = str(v).strip()
        if s in ("1", "True", "true"):
            return True
        if s in ("0", "False", "false"):
            return False
        raise InputError(f"{where}: {v!r} is not a bool; write 0/1")

    groups: list[list[Mapping[str, Any]]] = []
    last_ep: Any = None
    for r_i, row in enumerate(rows):
        missing = [c for c in CSV_COLUMNS if c not in row]
        if missing:
            raise InputError(f"row {r_i}: missing columns {', '.join(missing)}")
        ep = int(row["episode"])
        if ep != last_ep:
            if last_ep is not None and ep < last_ep:
                raise InputError(f"row {r_i}: episode {ep} after episode {last_ep}; rows must be in episode order")
            groups.append([])
            last_ep = ep
        groups[-1].append(row)
    episodes = []
    for g in groups:
        first = g[0]
        where = f"episode {first['episode']}"
        for k, row in enumerate(g):
            if int(row["step"]) != k:
                raise InputError(f"{where}: step {row['step']!r} where {k} was expected; rows must be consecutive")
            for c in ("recording", "ego", *_SCALAR_BOOL_FIELDS, *_SCALAR_FLOAT_FIELDS, *_SCALAR_INT_FIELDS):
                if str(row[c]) != str(first[c]):
                    raise InputError(f"{where}, step {k}: {c} = {row[c]!r} differs from {first[c]!r} on step 0")
        episodes.append(EpisodeRecord(
            **{name: np.array([float(r[name]) for r in g], dtype=np.float64) for name in ARRAY_FIELDS},
            ego=int(first["ego"]),
            recording=int(first["recording"]),
            **{name: _bool(first[name], f"{where}: {name}") for name in _SCALAR_BOOL_FIELDS},
            **{name: float(first[name]) for name in _SCALAR_FLOAT_FIELDS},
            **{name: int(first[name]) for name in _SCALAR_INT_FIELDS},
        ))
    return episodes


def write_episodes_csv(path: str | Path, episodes: Sequence[EpisodeRecord]) -> Path:
    """Write ``episodes`` to ``path`` (header :data:`CSV_COLUMNS`, one row per sample; floats as
    ``repr`` so that :func:`read_episodes_csv` restores them bit-exactly, bools as 0/1)."""
    p = Path(path)
    rows = episodes_to_rows(episodes)
    with p.open("w", newline="", encoding="utf-8") as fh:
        w = csv.writer(fh)
        w.writerow(CSV_COLUMNS)
        for row in rows:
            w.writerow([
                (str(int(row[c])) if isinstance(row[c], bool)
                 else _fmt_float(row[c]) if isinstance(row[c], float) else str(row[c]))
                for c in CSV_COLUMNS
            ])
    return p


def read_episodes_csv(path: str | Path) -> list[EpisodeRecord]:
    """Read a file written by :func:`write_episodes_csv` back into records (bit-exact)."""
    p = Path(path)
    if not p.is_file():
        raise InputError(f"episodes CSV {p} does not exist; write it with write_episodes_csv")
    with p.open(newline="", encoding="utf-8") as fh:
        reader = csv.DictReader(fh)
        header = tuple(reader.fieldnames or ())
        if header != CSV_COLUMNS:
            raise InputError(f"{p}: header {header} is not {CSV_COLUMNS}; not an episodes CSV")
        return rows_to_episodes(list(reader))
