"""Tests of :mod:`converters.tracks`: reading and validating INTERACTION vehicle-track CSVs."""

from __future__ import annotations

import random
from pathlib import Path

import numpy as np
import pytest

from converters.tracks import EXPECTED_HEADER, Recording, Track, read_tracks
from shail_sumo.errors import InputError, TracksError

from shared_data import DATA as SHARED_DATA

DATA = Path(__file__).resolve().parent / "data" / "tracks"
HEADER = ",".join(EXPECTED_HEADER)
OLD_HEADER = ",".join(name for name in EXPECTED_HEADER if name != "agent_type")


def _write(tmp_path: Path, text: str, name: str = "vehicle_tracks_000.csv") -> Path:
    """Write ``text`` verbatim (no newline translation) to ``tmp_path / name``."""
    path = tmp_path / name
    path.write_bytes(text.encode("utf-8"))
    return path


def _csv(*rows: str, header: str = HEADER) -> str:
    """A CSV text: ``header`` then ``rows``, newline-terminated."""
    return "\n".join((header, *rows)) + "\n"


def _error(path: Path, *, line: int | None, fragments: tuple[str, ...]) -> str:
    """Read ``path``, expect a one-line TracksError at ``line`` containing every fragment; return it."""
    with pytest.raises(TracksError) as info:
        read_tracks(path)
    message = str(info.value)
    prefix = f"{path}:{line}: " if line is not None else f"{path}: "
    assert message.startswith(prefix), message
    assert "\n" not in message and "\r" not in message, message
    assert "; " in message[len(prefix):], f"no '; <how to fix>' part: {message}"
    for fragment in fragments:
        assert fragment in message, f"{fragment!r} not in {message!r}"
    return message


CAR1 = "1,1,100,car,10.0,20.0,1.0,0.0,0.0,4.5,1.8"
CAR1B = "1,2,200,car,10.1,20.0,1.0,0.0,0.0,4.5,1.8"
CAR2 = "2,1,100,car,30.0,40.0,0.0,1.0,1.57,4.0,1.7"


# --------------------------------------------------------------------------------------------------
# Layouts and contents
# --------------------------------------------------------------------------------------------------


def test_agent_type_layout_keeps_vehicles_and_counts_skipped_tracks() -> None:
    rec = read_tracks(DATA / "mixed_agents.csv")
    assert isinstance(rec, Recording)
    assert rec.has_agent_type is True
    assert rec.n_rows == 10
    assert [tr.track_id for tr in rec.tracks] == [1, 3]
    assert [tr.agent_type for tr in rec.tracks] == ["car", "truck"]
    # Tracks 2 and 5 are pedestrian/bicycle (2 tracks, 3 rows), 4 is a bicycle, 6 a pedestrian.
    assert dict(rec.skipped) == {"bicycle": 1, "pedestrian": 1, "pedestrian/bicycle": 2}
    car = rec.track(1)
    assert len(car) == 3
    assert car.length == 4.5 and car.width == 1.8
    np.testing.assert_array_equal(car.frame, [1, 2, 3])
    np.testing.assert_array_equal(car.t, [0.1, 0.2, 0.3])
    np.testing.assert_array_equal(car.x, [1000.5, 1000.7, 1000.9])
    np.testing.assert_array_equal(car.psi, [0.0, 0.01, 0.02])
    truck = rec.track(3)
    assert (truck.length, truck.width) == (9.2, 2.5)
    np.testing.assert_array_equal(truck.vy, [-3.0, -3.0])
    np.testing.assert_array_equal(truck.speed, [3.0, 3.0])
    # Time range over vehicle tracks only (the pedestrians also end at 0.3 s, the truck at 0.2 s).
    assert rec.t_min == 0.1 and rec.t_max == 0.3


def test_layout_without_agent_type_makes_every_track_a_car() -> None:
    rec = read_tracks(DATA / "no_agent_type.csv")
    assert rec.has_agent_type is False
    assert rec.n_rows == 3
    assert dict(rec.skipped) == {}
    assert [(tr.track_id, tr.agent_type, len(tr)) for tr in rec.tracks] == [(7, "car", 2), (9, "car", 1)]
    tr = rec.track(7)
    np.testing.assert_array_equal(tr.frame, [10, 11])
    np.testing.assert_array_equal(tr.t, [1.0, 1.1])
    np.testing.assert_array_equal(tr.y, [-2.25, -1.85])
    np.testing.assert_array_equal(tr.speed, [5.0, 5.0])  # hypot(3, 4)
    assert (tr.length, tr.width) == (4.1, 1.7)
    assert rec.t_min == 1.0 and rec.t_max == 1.1


def test_column_order_does_not_matter(tmp_path: Path) -> None:
    original = read_tracks(DATA / "mixed_agents.csv")
    lines = (DATA / "mixed_agents.csv").read_text().splitlines()
    perm = [10, 3, 5, 0, 8, 2, 7, 1, 9, 4, 6]  # a fixed shuffle of the 11 columns
    shuffled = "\n".join(",".join(line.split(",")[i] for i in perm) for line in lines) + "\n"
    assert shuffled.splitlines()[0] != lines[0]
    rec = read_tracks(_write(tmp_path, shuffled))
    assert dict(rec.skipped) == dict(original.skipped)
    assert [tr.track_id for tr in rec.tracks] == [tr.track_id for tr in original.tracks]
    for a, b in zip(rec.tracks, original.tracks):
        assert (a.agent_type, a.length, a.width) == (b.agent_type, b.length, b.width)
        for name in ("frame", "t", "x", "y", "vx", "vy", "psi"):
            np.testing.assert_array_equal(getattr(a, name), getattr(b, name), err_msg=name)


def test_extra_columns_are_ignored(tmp_path: Path) -> None:
    path = _write(tmp_path, _csv("x1," + CAR1 + ",note", header="case," + HEADER + ",comment"))
    rec = read_tracks(path)
    assert [tr.track_id for tr in rec.tracks] == [1]
    assert rec.track(1).x[0] == 10.0


def test_interleaved_rows_are_sorted_by_track_then_frame(tmp_path: Path) -> None:
    path = _write(
        tmp_path,
        _csv(
            "5,3,300,car,3.0,0,0,0,0,4,2",
            "2,1,100,car,-1.0,0,0,0,0,4,2",
            "5,1,100,car,1.0,0,0,0,0,4,2",
            "2,2,200,car,-2.0,0,0,0,0,4,2",
            "5,2,200,car,2.0,0,0,0,0,4,2",
        ),
    )
    rec = read_tracks(path)
    assert [tr.track_id for tr in rec.tracks] == [2, 5]
    np.testing.assert_array_equal(rec.track(5).frame, [1, 2, 3])
    np.testing.assert_array_equal(rec.track(5).x, [1.0, 2.0, 3.0])
    np.testing.assert_array_equal(rec.track(2).x, [-1.0, -2.0])


def test_length_and_width_come_from_the_first_frame(tmp_path: Path) -> None:
    path = _write(tmp_path, _csv("1,2,200,car,0,0,0,0,0,5.0,2.0", "1,1,100,car,0,0,0,0,0,4.0,1.5"))
    tr = read_tracks(path).track(1)
    assert (tr.length, tr.width) == (4.0, 1.5)


def test_values_round_trip_exactly(tmp_path: Path) -> None:
    rnd = random.Random(1234)
    rows, expected = [], []
    for frame in range(1, 51):
        values = [rnd.uniform(-1e4, 1e4) for _ in range(4)] + [rnd.uniform(-np.pi, np.pi)]
        ts = frame * 100 + rnd.randint(0, 99)  # strictly increasing, not a multiple of 100
        rows.append(f"42,{frame},{ts},car,{','.join(repr(v) for v in values)},4.725,1.905")
        expected.append((frame, ts, *values))
    rec = read_tracks(_write(tmp_path, _csv(*rows)))
    tr = rec.track(42)
    exp = np.array(expected)
    assert tr.frame.dtype == np.int64 and tr.t.dtype == np.float64
    for name in ("x", "y", "vx", "vy", "psi"):
        assert getattr(tr, name).dtype == np.float64
    assert tr.frame.tolist() == [int(v) for v in exp[:, 0]]
    assert tr.t.tolist() == [ts / 1000 for ts in exp[:, 1]]
    assert tr.x.tolist() == exp[:, 2].tolist()
    assert tr.y.tolist() == exp[:, 3].tolist()
    assert tr.vx.tolist() == exp[:, 4].tolist()
    assert tr.vy.tolist() == exp[:, 5].tolist()
    assert tr.psi.tolist() == exp[:, 6].tolist()
    assert (tr.length, tr.width) == (4.725, 1.905)


def test_crlf_bom_whitespace_and_no_final_newline_are_tolerated(tmp_path: Path) -> None:
    text = "\ufeff" + HEADER.replace(",", ", ") + "\r\n" + CAR1.replace(",car,", ", car ,") + "\r\n" + CAR1B
    rec = read_tracks(_write(tmp_path, text))
    assert rec.n_rows == 2
    tr = rec.track(1)
    assert tr.agent_type == "car"
    np.testing.assert_array_equal(tr.x, [10.0, 10.1])


def test_trailing_blank_lines_are_not_rows(tmp_path: Path) -> None:
    rec = read_tracks(_write(tmp_path, _csv(CAR1, CAR2) + "\n\n"))
    assert rec.n_rows == 2


def test_arrays_are_read_only(tmp_path: Path) -> None:
    tr = read_tracks(_write(tmp_path, _csv(CAR1, CAR1B))).track(1)
    with pytest.raises(ValueError):
        tr.x[0] = 0.0
    with pytest.raises(AttributeError):
        tr.track_id = 3  # type: ignore[misc]


def test_track_lookup_of_a_missing_id_raises_tracks_error(tmp_path: Path) -> None:
    path = _write(tmp_path, _csv(CAR1, CAR2))
    rec = read_tracks(path)
    with pytest.raises(TracksError) as info:
        rec.track(99)
    assert "track_id=99" in str(info.value) and str(path) in str(info.value)
    assert not isinstance(info.value, KeyError)


def test_only_pedestrians_gives_no_tracks_and_no_time_range(tmp_path: Path) -> None:
    path = _write(tmp_path, _csv("1,1,100,pedestrian,0,0,0,0,,,", "1,2,200,pedestrian,0,0,0,0,,,"))
    rec = read_tracks(path)
    assert rec.tracks == () and dict(rec.skipped) == {"pedestrian": 1}
    with pytest.raises(TracksError, match="no vehicle tracks"):
        _ = rec.t_min


def test_track_coerces_lists_and_rejects_mismatched_lengths() -> None:
    tr = Track(1, "car", 4.0, 1.8, frame=[1, 2], t=[0.1, 0.2], x=[0, 1], y=[0, 0], vx=[3, 3], vy=[4, 4], psi=[0, 0])
    assert tr.frame.dtype == np.int64 and tr.x.dtype == np.float64
    np.testing.assert_array_equal(tr.speed, [5.0, 5.0])
    with pytest.raises(TracksError, match="same 1-D length"):
        Track(1, "car", 4.0, 1.8, frame=[1, 2], t=[0.1], x=[0, 1], y=[0, 0], vx=[3, 3], vy=[4, 4], psi=[0, 0])


def test_tracks_error_is_an_input_error() -> None:
    assert issubclass(TracksError, InputError)


# --------------------------------------------------------------------------------------------------
# Validation errors
# --------------------------------------------------------------------------------------------------


def test_missing_file(tmp_path: Path) -> None:
    _error(tmp_path / "nope.csv", line=None, fragments=("file not found",))


def test_empty_file(tmp_path: Path) -> None:
    _error(_write(tmp_path, ""), line=None, fragments=("no data rows", "empty file", HEADER))


def test_header_only(tmp_path: Path) -> None:
    _error(_write(tmp_path, HEADER + "\n"), line=None, fragments=("no data rows", "header only"))


def test_missing_columns_are_named_with_the_expected_header(tmp_path: Path) -> None:
    header = "track_id,frame_id,timestamp_ms,agent_type,x,y,vx,vy,length"
    msg = _error(_write(tmp_path, _csv("1,1,100,car,0,0,0,0,4", header=header)), line=1,
                 fragments=("missing columns psi_rad, width", HEADER))
    assert "agent_type" not in msg.split(";")[0].split("(")[0]  # agent_type is not reported missing


def test_duplicate_column_name(tmp_path: Path) -> None:
    _error(_write(tmp_path, _csv(CAR1 + ",5", header=HEADER + ",x")), line=1, fragments=("'x' appears twice",))


def test_wrong_number_of_fields(tmp_path: Path) -> None:
    path = _write(tmp_path, _csv(CAR1, CAR1B, "2,1,100,car,30.0,40.0,0.0,1.0,1.57,4.0"))
    _error(path, line=4, fragments=("10 fields, expected 11",))


def test_blank_line_between_rows(tmp_path: Path) -> None:
    _error(_write(tmp_path, _csv(CAR1, "", CAR2)), line=3, fragments=("empty line",))


@pytest.mark.parametrize(
    ("row", "fragments"),
    [
        ("2,1,100,car,abc,40,0,1,1.57,4,1.7", ("x 'abc' is not a number",)),
        ("2,1,100,car,30,40,0,1,1.57,4,", ("width empty",)),
        ("2,1,1e2x,car,30,40,0,1,1.57,4,1.7", ("timestamp_ms '1e2x' is not a number",)),
        ("2,1,100,car,30,nan,0,1,1.57,4,1.7", ("y is 'nan'", "NaN/inf")),
        ("2,1,100,car,30,40,inf,1,1.57,4,1.7", ("vx is 'inf'", "NaN/inf")),
        ("2,1,100,car,30,40,0,1,-Infinity,4,1.7", ("psi_rad is '-Infinity'",)),
        ("2.5,1,100,car,30,40,0,1,1.57,4,1.7", ("track_id '2.5' is not an integer",)),
        ("2,x,100,car,30,40,0,1,1.57,4,1.7", ("frame_id 'x' is not a number",)),
    ],
)
def test_bad_numbers_are_located(tmp_path: Path, row: str, fragments: tuple[str, ...]) -> None:
    path = _write(tmp_path, _csv(CAR1, CAR1B, row, "3,1,100,car,0,0,0,0,0,4,1.7"))
    _error(path, line=4, fragments=fragments)


def test_earliest_bad_number_is_reported_across_rows(tmp_path: Path) -> None:
    path = _write(tmp_path, _csv(CAR1, "2,1,100,car,30,40,0,1,1.57,4,1.7", "3,1,100,car,30,40,0,zz,1.57,4,1.7",
                                 "4,1,100,car,yy,40,0,1,1.57,4,1.7"))
    # x is bad on line 5 and vy on line 4: the earlier line wins whatever the column order.
    _error(path, line=4, fragments=("vy 'zz' is not a number",))


def test_skipped_rows_still_need_numeric_positions(tmp_path: Path) -> None:
    path = _write(tmp_path, _csv(CAR1, "2,1,100,pedestrian,,0,0,0,,,"))
    _error(path, line=3, fragments=("x empty",))


def test_duplicate_track_and_frame(tmp_path: Path) -> None:
    path = _write(tmp_path, _csv(CAR1, CAR2, CAR1B, "1,1,150,car,11.0,20.0,1.0,0.0,0.0,4.5,1.8"))
    _error(path, line=5, fragments=("duplicate (track_id=1, frame_id=1), first seen on line 2",
                                    "each (track_id, frame_id) must appear once"))


def test_timestamps_must_increase_along_frames_even_when_rows_are_interleaved(tmp_path: Path) -> None:
    # Track 1's rows are in file order frame 3, frame 1, frame 2; frame 2's timestamp (150) is
    # not after frame 1's (200). The error points at frame 2's line.
    path = _write(tmp_path, _csv("1,3,300,car,0,0,0,0,0,4,2", CAR2, "1,1,200,car,0,0,0,0,0,4,2",
                                 "1,2,150,car,0,0,0,0,0,4,2"))
    _error(path, line=5, fragments=("timestamp_ms 150", "frame_id=2", "not after 200 at frame_id=1 (line 4)",
                                    "increase strictly"))


def test_equal_timestamps_are_rejected(tmp_path: Path) -> None:
    path = _write(tmp_path, _csv(CAR1, "1,2,100,car,0,0,0,0,0,4.5,1.8"))
    _error(path, line=3, fragments=("timestamp_ms 100", "not after 100"))


@pytest.mark.parametrize(("column", "value"), [("length", "0"), ("width", "-1.7")])
def test_vehicle_size_must_be_positive(tmp_path: Path, column: str, value: str) -> None:
    fields = CAR1B.split(",")
    fields[EXPECTED_HEADER.index(column)] = value
    path = _write(tmp_path, _csv(CAR1, ",".join(fields)))
    _error(path, line=3, fragments=(f"{column} {value} is not positive",))


def test_earliest_bad_size_is_reported(tmp_path: Path) -> None:
    path = _write(tmp_path, _csv(CAR1, "2,1,100,car,0,0,0,0,0,4,0", "3,1,100,car,0,0,0,0,0,-4,2"))
    _error(path, line=3, fragments=("width 0 is not positive",))


def test_unknown_agent_type(tmp_path: Path) -> None:
    path = _write(tmp_path, _csv(CAR1, "2,1,100,motorcycle,0,0,0,0,0,2,0.8"))
    _error(path, line=3, fragments=("unknown agent_type 'motorcycle'", "car", "truck", "pedestrian/bicycle"))


def test_track_with_two_agent_types(tmp_path: Path) -> None:
    path = _write(tmp_path, _csv(CAR1, CAR2, "1,2,200,truck,0,0,0,0,0,9,2.5"))
    _error(path, line=4, fragments=("track_id=1 has agent_type 'truck' but 'car' on line 2",))


# --------------------------------------------------------------------------------------------------
# Real data
# --------------------------------------------------------------------------------------------------

_FT_000 = SHARED_DATA / "recorded_trackfiles" / "DR_USA_Roundabout_FT" / "vehicle_tracks_000.csv"


@pytest.mark.dataset
@pytest.mark.skipif(not _FT_000.is_file(), reason=f"INTERACTION data not found at {_FT_000} "
                    "(set SHAIL_SUMO_DATA_ROOT to the folder holding recorded_trackfiles/)")
def test_real_roundabout_ft_000() -> None:
    rec = read_tracks(_FT_000)
    assert rec.has_agent_type is True
    assert len(rec.tracks) == 151
    assert dict(rec.skipped) == {}
    assert rec.n_rows == sum(len(tr) for tr in rec.tracks)
    assert [tr.track_id for tr in rec.tracks] == sorted(tr.track_id for tr in rec.tracks)
    first = rec.track(1)
    assert (first.length, first.width) == (4.61, 1.81)  # first data row of the file
    assert first.x[0] == 1000.485 and first.psi[0] == -2.516
    for tr in rec.tracks:
        assert np.all(np.diff(tr.t) > 0) and np.all(np.diff(tr.frame) > 0)
    assert rec.t_min == pytest.approx(0.1)
