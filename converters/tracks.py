"""Read and validate INTERACTION ``vehicle_tracks_NNN.csv`` recordings.

The INTERACTION drone dataset stores one recording per CSV file, one row per agent and frame
(10 Hz). Two layouts exist, told apart by the header names (column order does not matter, extra
columns are ignored)::

    track_id,frame_id,timestamp_ms,agent_type,x,y,vx,vy,psi_rad,length,width
    track_id,frame_id,timestamp_ms,x,y,vx,vy,psi_rad,length,width      (older: every track is a car)

Vehicles (``car``, ``truck``) are kept; pedestrians and bicycles (``pedestrian/bicycle``,
``pedestrian``, ``bicycle``) are skipped and counted per agent type. Their rows may leave
``psi_rad``, ``length`` and ``width`` empty. Any other agent type is an error.

Validation is strict and every failure is a :class:`~converters.errors.TracksError` whose message is
one line, ``"<file>:<line>: <problem>; <how to fix>"`` (1-based line numbers, the header is line 1)
or ``"<file>: <problem>; <how to fix>"`` when the problem is not tied to one line.

Parsing is done in bulk with numpy: the file is read once, split into columns, and each numeric
column is converted with one ``np.array(..., dtype=float)`` call. Offending rows are located one by
one only after a bulk step has failed, so valid files take a few tens of milliseconds.
"""

from __future__ import annotations

import os
from itertools import repeat
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from types import MappingProxyType
from typing import Final

import numpy as np

from converters.errors import TracksError

__all__ = [
    "EXPECTED_HEADER",
    "SKIPPED_AGENT_TYPES",
    "VEHICLE_AGENT_TYPES",
    "Recording",
    "Track",
    "read_tracks",
]

#: Agent types whose tracks are kept.
VEHICLE_AGENT_TYPES: Final[frozenset[str]] = frozenset({"car", "truck"})
#: Agent types whose tracks are skipped (and counted in :attr:`Recording.skipped`).
SKIPPED_AGENT_TYPES: Final[frozenset[str]] = frozenset({"pedestrian/bicycle", "pedestrian", "bicycle"})
#: The agent type given to every track of the older layout without an ``agent_type`` column.
DEFAULT_AGENT_TYPE: Final[str] = "car"

#: The full header of the current layout, in the dataset's order.
EXPECTED_HEADER: Final[tuple[str, ...]] = (
    "track_id",
    "frame_id",
    "timestamp_ms",
    "agent_type",
    "x",
    "y",
    "vx",
    "vy",
    "psi_rad",
    "length",
    "width",
)
_AGENT_TYPE: Final[str] = "agent_type"
#: Numeric columns every row must hold a finite number in.
_ALL_ROWS_NUMERIC: Final[tuple[str, ...]] = ("track_id", "frame_id", "timestamp_ms", "x", "y", "vx", "vy")
#: Numeric columns only vehicle rows must fill (pedestrian/bicycle rows may leave them empty).
_VEHICLE_NUMERIC: Final[tuple[str, ...]] = ("psi_rad", "length", "width")
_INTEGER_COLUMNS: Final[frozenset[str]] = frozenset({"track_id", "frame_id"})
#: Largest magnitude an integer column may hold so that float64 represents it exactly.
_MAX_EXACT_INT: Final[float] = float(2**53)

_EXPECTED_HEADER_TEXT: Final[str] = ",".join(EXPECTED_HEADER)
_HEADER_HINT: Final[str] = (
    f"the header must be {_EXPECTED_HEADER_TEXT} (any order; agent_type may be absent, "
    "then every track is a car)"
)


# --------------------------------------------------------------------------------------------------
# Data model
# --------------------------------------------------------------------------------------------------


def _frozen_array(values: object, dtype: type[np.generic]) -> np.ndarray:
    """Return ``values`` as a read-only 1-D array of ``dtype`` (a view: the caller's array stays writable)."""
    arr = np.asarray(values, dtype=dtype).view()
    arr.setflags(write=False)
    return arr


@dataclass(frozen=True, eq=False)
class Track:
    """One vehicle's trajectory, ordered by frame.

    All arrays have the same length, are one-dimensional and read-only. Equality is identity
    (numpy arrays have no single truth value), so tracks can be used as dict keys and set members.

    Attributes:
        track_id: The dataset's track id (unique within a recording).
        agent_type: ``"car"`` or ``"truck"``; ``"car"`` when the file has no ``agent_type`` column.
        length: Vehicle length in metres (the value on the track's first frame; the dataset repeats it).
        width: Vehicle width in metres (first frame's value).
        frame: Frame ids, int64, strictly increasing.
        t: Time in seconds (``timestamp_ms / 1000``), float64, strictly increasing.
        x: Position x in metres in the map's projected frame, float64.
        y: Position y in metres, float64.
        vx: Velocity x in m/s, float64.
        vy: Velocity y in m/s, float64.
        psi: Heading in radians (the CSV's ``psi_rad``), float64.
    """

    track_id: int
    agent_type: str
    length: float
    width: float
    frame: np.ndarray = field(repr=False)
    t: np.ndarray = field(repr=False)
    x: np.ndarray = field(repr=False)
    y: np.ndarray = field(repr=False)
    vx: np.ndarray = field(repr=False)
    vy: np.ndarray = field(repr=False)
    psi: np.ndarray = field(repr=False)

    def __post_init__(self) -> None:
        """Coerce the arrays to read-only int64/float64 views and check that their lengths agree."""
        object.__setattr__(self, "frame", _frozen_array(self.frame, np.int64))
        if self.frame.ndim != 1:
            raise TracksError(
                f"track {self.track_id}: frame has shape {self.frame.shape}; give 1-D per-frame arrays"
            )
        n = self.frame.shape[0]
        for name in ("t", "x", "y", "vx", "vy", "psi"):
            arr = _frozen_array(getattr(self, name), np.float64)
            if arr.ndim != 1 or arr.shape[0] != n:
                raise TracksError(
                    f"track {self.track_id}: array {name} has shape {arr.shape} but frame has "
                    f"shape {self.frame.shape}; give every per-frame array the same 1-D length"
                )
            object.__setattr__(self, name, arr)

    @property
    def speed(self) -> np.ndarray:
        """Speed in m/s per frame, ``hypot(vx, vy)``."""
        return np.hypot(self.vx, self.vy)

    def __len__(self) -> int:
        """Number of frames (rows) of the track."""
        return int(self.frame.shape[0])


@dataclass(frozen=True, eq=False)
class Recording:
    """One validated recording file.

    Attributes:
        path: The file that was read, as given to :func:`read_tracks`.
        tracks: Vehicle tracks only, sorted by ``track_id``.
        skipped: Agent type -> number of skipped (non-vehicle) tracks; read-only, sorted by name.
        has_agent_type: Whether the file has an ``agent_type`` column (False: the older layout).
        n_rows: Number of data rows read, all agent types included.
    """

    path: Path
    tracks: tuple[Track, ...]
    skipped: Mapping[str, int]
    has_agent_type: bool
    n_rows: int
    _by_id: Mapping[int, Track] = field(init=False, repr=False)

    def __post_init__(self) -> None:
        """Freeze ``tracks``/``skipped`` and index the tracks by id."""
        object.__setattr__(self, "tracks", tuple(self.tracks))
        object.__setattr__(self, "skipped", MappingProxyType(dict(sorted(dict(self.skipped).items()))))
        object.__setattr__(self, "_by_id", MappingProxyType({tr.track_id: tr for tr in self.tracks}))

    def track(self, track_id: int) -> Track:
        """Return the vehicle track with ``track_id``.

        Raises:
            TracksError: There is no vehicle track with that id (the message names the id and file).
        """
        try:
            return self._by_id[int(track_id)]
        except (KeyError, TypeError, ValueError):
            pass
        if self.tracks:
            ids = f"vehicle track ids run from {self.tracks[0].track_id} to {self.tracks[-1].track_id}"
        else:
            ids = "the recording has no vehicle tracks"
        raise TracksError(f"{self.path}: no vehicle track with track_id={track_id!r}; {ids}")

    @property
    def t_min(self) -> float:
        """Earliest time in seconds over all vehicle tracks.

        Raises:
            TracksError: The recording has no vehicle tracks.
        """
        self._require_tracks("t_min")
        return float(min(tr.t[0] for tr in self.tracks))

    @property
    def t_max(self) -> float:
        """Latest time in seconds over all vehicle tracks.

        Raises:
            TracksError: The recording has no vehicle tracks.
        """
        self._require_tracks("t_max")
        return float(max(tr.t[-1] for tr in self.tracks))

    def _require_tracks(self, what: str) -> None:
        """Raise :class:`TracksError` when there is no vehicle track to compute ``what`` from."""
        if not self.tracks:
            raise TracksError(
                f"{self.path}: {what} is undefined, the recording has no vehicle tracks "
                f"(skipped: {dict(self.skipped)}); use a recording with at least one car or truck"
            )


# --------------------------------------------------------------------------------------------------
# Reading
# --------------------------------------------------------------------------------------------------


def _fail(where: str, line: int | None, problem: str, fix: str) -> TracksError:
    """Build the one-line error ``"<file>[:<line>]: <problem>; <fix>"``."""
    loc = where if line is None else f"{where}:{line}"
    return TracksError(f"{loc}: {problem}; {fix}".replace("\n", " ").replace("\r", " "))


def _show(value: str, limit: int = 40) -> str:
    """Quote a CSV field for an error message, shortened to ``limit`` characters."""
    text = value if len(value) <= limit else value[: limit - 3] + "..."
    return repr(text)


def _read_lines(path: Path, where: str) -> list[str]:
    """Read the file as UTF-8 (BOM tolerated, any newline style) and return its lines."""
    try:
        text = path.read_text(encoding="utf-8-sig")
    except FileNotFoundError:
        raise _fail(where, None, "file not found", "check the path to the vehicle_tracks_NNN.csv file") from None
    except IsADirectoryError:
        raise _fail(where, None, "is a directory, not a CSV file", "pass the path of a vehicle_tracks_NNN.csv file") from None
    except UnicodeDecodeError as exc:
        raise _fail(where, None, f"not UTF-8 text ({exc.reason} at byte {exc.start})",
                    "pass a plain-text CSV file") from None
    except OSError as exc:
        raise _fail(where, None, f"cannot be read ({exc.strerror or exc})", "check the file's permissions") from None
    lines = text.split("\n")
    # Trailing blank lines (including the final newline) are not rows.
    while lines and not lines[-1].strip():
        lines.pop()
    return lines


def _parse_header(header_line: str, where: str) -> dict[str, int]:
    """Map column name -> field index, checking for duplicates and missing required columns."""
    names = [name.strip() for name in header_line.split(",")]
    index: dict[str, int] = {}
    for i, name in enumerate(names):
        if name in index and name in EXPECTED_HEADER:
            raise _fail(where, 1, f"column {name!r} appears twice in the header (fields {index[name] + 1} and {i + 1})",
                        "keep one column of each name")
        index.setdefault(name, i)
    missing = [name for name in EXPECTED_HEADER if name != _AGENT_TYPE and name not in index]
    if missing:
        raise _fail(where, 1, f"missing column{'s' if len(missing) > 1 else ''} {', '.join(missing)} "
                    f"(header is {header_line.strip()!r})", _HEADER_HINT)
    return index


def _split_columns(lines: list[str], n_fields: int, where: str) -> list[list[str]]:
    """Split the data lines (``lines[1:]``) into columns, requiring ``n_fields`` fields on each line.

    Valid files take the fast path: one comma count per line (a C-level ``map``), then a single
    ``split`` of all rows joined, sliced into columns.
    """
    data = lines[1:]
    if set(map(str.count, data, repeat(","))) != {n_fields - 1}:
        for i, line in enumerate(data):
            n = line.count(",") + 1
            if n != n_fields:
                if not line.strip():
                    raise _fail(where, i + 2, "empty line between data rows", "remove blank lines inside the file")
                raise _fail(where, i + 2, f"{n} fields, expected {n_fields} as in the header",
                            "give every row one value per header column, separated by commas")
    flat = ",".join(data).split(",")
    return [flat[k::n_fields] for k in range(n_fields)]


def _first_bad_float(values: Sequence[str]) -> tuple[int, str]:
    """Return the index and text of the first value that does not parse as a float."""
    for i, value in enumerate(values):
        try:
            float(value)
        except ValueError:
            return i, value
    raise AssertionError("bulk float conversion failed but every value parses")  # pragma: no cover


class _CellError(Exception):
    """A bad value in one column: where it is and the finished :class:`TracksError`."""

    def __init__(self, line: int, error: TracksError) -> None:
        super().__init__(str(error))
        self.line = line
        self.error = error


def _parse_columns(
    names: Sequence[str], values_of: Mapping[str, Sequence[str]], lines_of: np.ndarray, where: str
) -> dict[str, np.ndarray]:
    """Convert each named column with :func:`_to_float`; on failure report the earliest bad line."""
    out: dict[str, np.ndarray] = {}
    failures: list[_CellError] = []
    for name in names:
        try:
            out[name] = _to_float(values_of[name], name, lines_of, where)
        except _CellError as exc:
            failures.append(exc)
    if failures:
        raise min(failures, key=lambda exc: exc.line).error  # min is stable: ties keep column order
    return out


def _cell(where: str, line: int, problem: str, fix: str) -> _CellError:
    """Build a :class:`_CellError` for ``line`` (see :func:`_fail`)."""
    return _CellError(line, _fail(where, line, problem, fix))


def _to_float(values: Sequence[str], name: str, lines_of: np.ndarray, where: str) -> np.ndarray:
    """Convert one column to float64, rejecting non-numbers, NaN and inf (and non-integers for ids).

    ``lines_of[i]`` is the file line number of ``values[i]``, used in error messages. Failures raise
    :class:`_CellError` so that :func:`_parse_columns` can pick the earliest one over all columns.
    """
    try:
        arr = np.array(values, dtype=np.float64)
    except ValueError:
        i, bad = _first_bad_float(values)
        what = "empty" if not bad.strip() else f"{_show(bad)} is not a number"
        raise _cell(where, int(lines_of[i]), f"{name} {what}", f"write a decimal number in column {name}") from None
    bad_mask = ~np.isfinite(arr)
    if bad_mask.any():
        i = int(np.flatnonzero(bad_mask)[0])
        raise _cell(where, int(lines_of[i]), f"{name} is {_show(values[i].strip())} (NaN/inf)",
                    f"write a finite number in column {name}")
    if name in _INTEGER_COLUMNS:
        bad_mask = (arr != np.round(arr)) | (np.abs(arr) > _MAX_EXACT_INT)
        if bad_mask.any():
            i = int(np.flatnonzero(bad_mask)[0])
            raise _cell(where, int(lines_of[i]), f"{name} {_show(values[i].strip())} is not an integer",
                        f"write a whole number in column {name}")
    return arr


def read_tracks(path: str | os.PathLike[str]) -> Recording:
    """Read and validate one INTERACTION ``vehicle_tracks_NNN.csv`` file.

    Checks, in this order: the file exists and is UTF-8 text; it has a header and at least one
    data row; the header names every required column; each row has as many fields as the header;
    agent types are known; ``track_id``, ``frame_id``, ``timestamp_ms``, ``x``, ``y``, ``vx``,
    ``vy`` are finite numbers on every row (ids whole numbers); no ``(track_id, frame_id)`` appears
    twice; each track keeps one agent type; timestamps increase strictly with ``frame_id`` within
    each track (rows may come in any order in the file); ``psi_rad``, ``length``, ``width`` are
    finite numbers on every vehicle row and ``length``, ``width`` are positive there. Within one
    kind of check the problem on the earliest line is reported.

    Args:
        path: The CSV file.

    Returns:
        The recording, vehicle tracks sorted by ``track_id`` and each track by ``frame_id``.

    Raises:
        TracksError: Any of the checks above fails. The message is one line,
            ``"<file>:<line>: <problem>; <how to fix>"``.
    """
    where = str(path)
    file_path = Path(path)
    lines = _read_lines(file_path, where)
    if len(lines) < 2:
        detail = "empty file" if not lines else "header only"
        raise _fail(where, None, f"no data rows ({detail})",
                    f"a recording needs the header {_EXPECTED_HEADER_TEXT} and at least one data row")
    columns = _parse_header(lines[0], where)
    n_fields = len(lines[0].split(","))
    fields = _split_columns(lines, n_fields, where)
    n_rows = len(lines) - 1
    line_no = np.arange(2, n_rows + 2, dtype=np.int64)

    # ---- agent types ------------------------------------------------------------------------------
    has_agent_type = _AGENT_TYPE in columns
    if has_agent_type:
        agent_col = [value.strip() for value in fields[columns[_AGENT_TYPE]]]
        kinds = sorted(set(agent_col))
        known = VEHICLE_AGENT_TYPES | SKIPPED_AGENT_TYPES
        unknown = [kind for kind in kinds if kind not in known]
        if unknown:
            i = next(i for i, value in enumerate(agent_col) if value not in known)
            raise _fail(where, i + 2, f"unknown agent_type {_show(agent_col[i])}",
                        f"use one of {', '.join(sorted(known))}")
        code_of = {kind: k for k, kind in enumerate(kinds)}
        if len(kinds) == 1:
            agent_code = np.zeros(n_rows, dtype=np.int64)
        else:
            agent_code = np.fromiter((code_of[value] for value in agent_col), dtype=np.int64, count=n_rows)
        vehicle_codes = [code_of[kind] for kind in kinds if kind in VEHICLE_AGENT_TYPES]
        is_vehicle = np.isin(agent_code, vehicle_codes)
    else:
        kinds = [DEFAULT_AGENT_TYPE]
        agent_code = np.zeros(n_rows, dtype=np.int64)
        is_vehicle = np.ones(n_rows, dtype=bool)

    # ---- numbers on every row ---------------------------------------------------------------------
    num = _parse_columns(_ALL_ROWS_NUMERIC, {name: fields[columns[name]] for name in _ALL_ROWS_NUMERIC},
                         line_no, where)
    track_id = num["track_id"].astype(np.int64)
    frame_id = num["frame_id"].astype(np.int64)

    # ---- order, duplicates, agent type per track, timestamps --------------------------------------
    order = np.lexsort((frame_id, track_id))  # stable: equal keys keep file order
    s_track = track_id[order]
    s_frame = frame_id[order]
    s_line = line_no[order]
    same_track = s_track[1:] == s_track[:-1]

    dup = same_track & (s_frame[1:] == s_frame[:-1])
    if dup.any():
        k = _earliest(dup, s_line[1:])
        raise _fail(where, int(s_line[k + 1]),
                    f"duplicate (track_id={s_track[k]}, frame_id={s_frame[k]}), first seen on line {s_line[k]}",
                    "each (track_id, frame_id) must appear once")

    s_code = agent_code[order]
    mixed = same_track & (s_code[1:] != s_code[:-1])
    if mixed.any():
        k = _earliest(mixed, np.maximum(s_line[1:], s_line[:-1]))
        a, b = (k, k + 1) if s_line[k] < s_line[k + 1] else (k + 1, k)
        raise _fail(where, int(s_line[b]),
                    f"track_id={s_track[k]} has agent_type {kinds[s_code[b]]!r} but {kinds[s_code[a]]!r} "
                    f"on line {s_line[a]}", "give all rows of a track the same agent_type")

    s_ts = num["timestamp_ms"][order]
    not_increasing = same_track & (s_ts[1:] <= s_ts[:-1])
    if not_increasing.any():
        k = _earliest(not_increasing, s_line[1:])
        raise _fail(where, int(s_line[k + 1]),
                    f"timestamp_ms {_fmt(s_ts[k + 1])} at (track_id={s_track[k]}, frame_id={s_frame[k + 1]}) "
                    f"is not after {_fmt(s_ts[k])} at frame_id={s_frame[k]} (line {s_line[k]})",
                    "timestamps must increase strictly with frame_id within a track")

    # ---- vehicle rows -----------------------------------------------------------------------------
    all_vehicles = bool(is_vehicle.all())
    v_order = order if all_vehicles else order[is_vehicle[order]]
    if all_vehicles:
        v_fields = {name: fields[columns[name]] for name in _VEHICLE_NUMERIC}
        v_lines = line_no
    else:
        v_rows = np.flatnonzero(is_vehicle)
        v_fields = {name: [fields[columns[name]][i] for i in v_rows] for name in _VEHICLE_NUMERIC}
        v_lines = line_no[v_rows]
    v_num = _parse_columns(_VEHICLE_NUMERIC, v_fields, v_lines, where)
    bad_size = (v_num["length"] <= 0.0) | (v_num["width"] <= 0.0)
    if bad_size.any():
        i = int(np.flatnonzero(bad_size)[0])
        name = "length" if v_num["length"][i] <= 0.0 else "width"
        raise _fail(where, int(v_lines[i]), f"{name} {_fmt(v_num[name][i])} is not positive",
                    f"give every car and truck a {name} > 0 in metres")
    # Scatter the vehicle-only columns back to full length so one permutation sorts every column.
    for name in _VEHICLE_NUMERIC:
        full = np.zeros(n_rows, dtype=np.float64)
        full[is_vehicle] = v_num[name]
        num[name] = full

    tracks = _build_tracks(v_order, track_id, frame_id, agent_code, kinds, num)

    skipped: dict[str, int] = {}
    if not all_vehicles:
        skip_order = order[~is_vehicle[order]]
        ids = track_id[skip_order]
        starts = np.flatnonzero(np.r_[True, ids[1:] != ids[:-1]])
        for code in agent_code[skip_order][starts]:
            skipped[kinds[code]] = skipped.get(kinds[code], 0) + 1

    return Recording(path=file_path, tracks=tracks, skipped=skipped, has_agent_type=has_agent_type, n_rows=n_rows)


def _earliest(mask: np.ndarray, lines: np.ndarray) -> int:
    """Index of the True entry of ``mask`` whose line number is smallest (report the file's first problem)."""
    hits = np.flatnonzero(mask)
    return int(hits[np.argmin(lines[hits])])


def _fmt(value: float) -> str:
    """Format a number for a message: integers without a trailing ``.0``."""
    return str(int(value)) if float(value).is_integer() else repr(float(value))


def _build_tracks(
    v_order: np.ndarray,
    track_id: np.ndarray,
    frame_id: np.ndarray,
    agent_code: np.ndarray,
    kinds: Sequence[str],
    num: Mapping[str, np.ndarray],
) -> tuple[Track, ...]:
    """Cut the vehicle rows (already sorted by track then frame via ``v_order``) into tracks."""
    if v_order.size == 0:
        return ()
    ids = track_id[v_order]
    frames = frame_id[v_order]
    t = num["timestamp_ms"][v_order] / 1000.0
    cols = {name: num[name][v_order] for name in ("x", "y", "vx", "vy", "psi_rad", "length", "width")}
    codes = agent_code[v_order]
    for arr in (frames, t, *cols.values()):
        arr.setflags(write=False)
    bounds = np.flatnonzero(ids[1:] != ids[:-1]) + 1
    starts = np.r_[0, bounds]
    ends = np.r_[bounds, ids.size]
    tracks = []
    for a, b in zip(starts.tolist(), ends.tolist()):
        tracks.append(
            Track(
                track_id=int(ids[a]),
                agent_type=kinds[codes[a]],
                length=float(cols["length"][a]),
                width=float(cols["width"][a]),
                frame=frames[a:b],
                t=t[a:b],
                x=cols["x"][a:b],
                y=cols["y"][a:b],
                vx=cols["vx"][a:b],
                vy=cols["vy"][a:b],
                psi=cols["psi_rad"][a:b],
            )
        )
    return tuple(tracks)
