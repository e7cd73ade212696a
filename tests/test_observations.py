"""Tests of ``shail_sumo/features/observations.py`` on hand-built snapshots.

Scenes are placed in the ego frame (bearing, distance) and then mapped to the world with an
arbitrary ego pose, so every check also exercises the rotation. A loop-based transcription of
the reference's lidar (``np.digitize`` on ``linspace(-pi, pi, 6)``) cross-checks the
vectorised sector table on random scenes.
"""

from __future__ import annotations

import math
from collections.abc import Sequence

import numpy as np
import pytest

from shail_sumo.errors import ConfigError
from shail_sumo.features.observations import (
    shail_observation_fast,
    DV_MAX,
    LIDAR_RANGE,
    OBSERVATIONS,
    REF_PSIDOT_RANGE,
    SECTOR_CENTRES,
    SECTOR_EDGES,
    SHAIL_HIGH,
    SHAIL_LOW,
    SHAIL_SIZE,
    SPEED_MAX,
    YAW_RATE_MAX,
    ObservationSpec,
    get_observation,
    reference12_observation,
    register_observation,
    sector_index,
    sector_table,
    shail_observation,
)
from shail_sumo.features.snapshot import Snapshot

DEG = math.pi / 180.0
HEADINGS = [0.0, 0.3, 1.7, -2.9, math.pi, -math.pi / 2]


# --- helpers ------------------------------------------------------------------------------
def make_snapshot(
    others: Sequence[tuple[float, float, float, float]] = (),
    *,
    ego_xy: tuple[float, float] = (0.0, 0.0),
    ego_heading: float = 0.0,
    ego_speed: float = 5.0,
    ego_yaw_rate: float = 0.0,
) -> Snapshot:
    """Snapshot with others given as (x, y, heading, speed) in the *world* frame."""
    arr = np.array(others, dtype=float).reshape(-1, 4)
    n = len(arr)
    return Snapshot(
        t=0.0,
        ego_id=0,
        ego_xy=np.array(ego_xy, dtype=float),
        ego_heading=ego_heading,
        ego_speed=ego_speed,
        ego_yaw_rate=ego_yaw_rate,
        ego_accel=0.0,
        ego_length=4.5,
        ego_width=1.8,
        ids=np.arange(1, n + 1, dtype=np.int64),
        xy=arr[:, :2].copy(),
        heading=arr[:, 2].copy(),
        speed=arr[:, 3].copy(),
        length=np.full(n, 4.5),
        width=np.full(n, 1.8),
        reactive=np.zeros(n, bool),
    )


def ego_scene(
    others: Sequence[tuple[float, float, float, float]],
    *,
    ego_xy: tuple[float, float] = (12.0, -7.0),
    ego_heading: float = 0.0,
    ego_speed: float = 5.0,
    ego_yaw_rate: float = 0.0,
) -> Snapshot:
    """Snapshot with others given as (bearing, distance, relative heading, speed) w.r.t. the ego."""
    world = []
    for bearing, dist, rel_heading, speed in others:
        a = ego_heading + bearing
        world.append(
            (ego_xy[0] + dist * math.cos(a), ego_xy[1] + dist * math.sin(a), ego_heading + rel_heading, speed)
        )
    return make_snapshot(
        world, ego_xy=ego_xy, ego_heading=ego_heading, ego_speed=ego_speed, ego_yaw_rate=ego_yaw_rate
    )


def shail_rows(obs: np.ndarray) -> np.ndarray:
    """The (5, 5) per-sector block of a "shail" observation."""
    return obs[2:].reshape(5, 5)


def rotate_scene(snap: Snapshot, angle: float, shift: tuple[float, float]) -> Snapshot:
    """The same scene rotated by ``angle`` about the origin and then translated."""
    c, s = math.cos(angle), math.sin(angle)
    rot = np.array([[c, -s], [s, c]])
    return Snapshot(
        t=snap.t,
        ego_id=snap.ego_id,
        ego_xy=rot @ snap.ego_xy + shift,
        ego_heading=snap.ego_heading + angle,
        ego_speed=snap.ego_speed,
        ego_yaw_rate=snap.ego_yaw_rate,
        ego_accel=snap.ego_accel,
        ego_length=snap.ego_length,
        ego_width=snap.ego_width,
        ids=snap.ids,
        xy=snap.xy @ rot.T + shift,
        heading=snap.heading + angle,
        speed=snap.speed,
        length=snap.length,
        width=snap.width,
        reactive=snap.reactive,
    )


def random_scene(rng: np.random.Generator, n: int | None = None, extreme: bool = False) -> Snapshot:
    """A random scene; ``extreme`` draws speeds and yaw rates well outside the nominal ranges."""
    n = int(rng.integers(0, 25)) if n is None else n
    vmax = 45.0 if extreme else 15.0
    ego_xy = rng.uniform(-500, 500, 2)
    others = np.column_stack(
        [
            ego_xy + rng.uniform(-80, 80, (n, 2)),
            rng.uniform(-math.pi, math.pi, n),
            rng.uniform(0, vmax, n),
        ]
    )
    return make_snapshot(
        [tuple(r) for r in others],
        ego_xy=(float(ego_xy[0]), float(ego_xy[1])),
        ego_heading=float(rng.uniform(-math.pi, math.pi)),
        ego_speed=float(rng.uniform(0, vmax)),
        ego_yaw_rate=float(rng.uniform(-4, 4) if extreme else rng.uniform(-0.8, 0.8)),
    )


def brute_force_table(snap: Snapshot) -> dict[str, np.ndarray]:
    """Loop-based transcription of the reference lidar, to cross-check :func:`sector_table`."""
    bins = np.linspace(-np.pi, np.pi, 6)
    centres = (bins[:-1] + bins[1:]) / 2
    out = {
        "index": np.full(5, -1),
        "distance": np.full(5, 50.0),
        "bearing": centres.copy(),
        "dv_fwd": np.zeros(5),
        "dv_lat": np.zeros(5),
    }
    c, s = math.cos(snap.ego_heading), math.sin(snap.ego_heading)
    best = [math.inf] * 5
    for i in range(snap.n):
        dx, dy = snap.xy[i] - snap.ego_xy
        x, y = c * dx + s * dy, -s * dx + c * dy
        bearing = math.atan2(y, x)
        k = min(int(np.digitize(bearing, bins)) - 1, 4)
        d = math.hypot(x, y)
        if d < best[k]:
            best[k] = d
            dvx = snap.speed[i] * math.cos(snap.heading[i]) - snap.ego_speed * c
            dvy = snap.speed[i] * math.sin(snap.heading[i]) - snap.ego_speed * s
            out["index"][k] = i
            out["distance"][k] = d
            out["bearing"][k] = bearing
            out["dv_fwd"][k] = c * dvx + s * dvy
            out["dv_lat"][k] = -s * dvx + c * dvy
    for k in range(5):
        if best[k] > 50.0:
            out["index"][k] = -1
            out["distance"][k] = 50.0
            out["bearing"][k] = centres[k]
            out["dv_fwd"][k] = 0.0
            out["dv_lat"][k] = 0.0
    return out


# --- sector geometry ----------------------------------------------------------------------
def test_constants_mirror_the_reference() -> None:
    np.testing.assert_allclose(SECTOR_EDGES, np.linspace(-np.pi, np.pi, 6))
    np.testing.assert_allclose(SECTOR_CENTRES / DEG, [-144, -72, 0, 72, 144], atol=1e-9)
    assert LIDAR_RANGE == 50.0
    assert (SPEED_MAX, YAW_RATE_MAX, DV_MAX) == (20.0, 1.0, 20.0)


@pytest.mark.parametrize("heading", HEADINGS)
def test_vehicle_straight_ahead_at_10m(heading: float) -> None:
    snap = ego_scene([(0.0, 10.0, 0.0, 5.0)], ego_heading=heading)
    table = sector_table(snap)
    assert table["index"].tolist() == [-1, -1, 0, -1, -1]
    assert table["distance"][2] == pytest.approx(10.0)
    assert table["bearing"][2] == pytest.approx(0.0, abs=1e-9)
    rows = shail_rows(shail_observation(snap))
    np.testing.assert_allclose(rows[2], [0.2, 1.0, 0.0, 0.0, 0.0], atol=1e-6)


@pytest.mark.parametrize("heading", HEADINGS)
def test_vehicle_behind_left_at_150_degrees_real_cos_sin(heading: float) -> None:
    snap = ego_scene([(150 * DEG, 20.0, 0.0, 5.0)], ego_heading=heading)
    table = sector_table(snap)
    assert table["index"].tolist() == [-1, -1, -1, -1, 0]
    assert table["bearing"][4] == pytest.approx(150 * DEG)
    rows = shail_rows(shail_observation(snap))
    # real angle (B3 fixed): cos 150 deg = -0.866, sin 150 deg = 0.5
    np.testing.assert_allclose(rows[4, :3], [0.4, -math.sqrt(3) / 2, 0.5], atol=1e-6)
    theta_n = (150 * DEG + math.pi) / (2 * math.pi)  # what the reference (B3) would feed cos/sin
    assert abs(rows[4, 1] - math.cos(theta_n)) > 1.0


def test_sector_index_matches_digitize_including_edges() -> None:
    rng = np.random.default_rng(3)
    edges_and_neighbours = np.concatenate(
        [SECTOR_EDGES, np.nextafter(SECTOR_EDGES, -np.inf), np.nextafter(SECTOR_EDGES, np.inf)]
    )
    b = np.clip(np.concatenate([edges_and_neighbours, rng.uniform(-np.pi, np.pi, 2000)]), -np.pi, np.pi)
    expected = np.minimum(np.digitize(b, SECTOR_EDGES) - 1, 4)
    np.testing.assert_array_equal(sector_index(b), expected)
    # left-closed bins: each inner edge belongs to the sector above it; +pi folds into 4
    assert sector_index(SECTOR_EDGES).tolist() == [0, 1, 2, 3, 4, 4]
    assert int(sector_index(-36 * DEG)) == 2
    assert int(sector_index(np.nextafter(SECTOR_EDGES[2], -np.inf))) == 1
    assert int(sector_index(36 * DEG)) == 3
    assert int(sector_index(np.nextafter(SECTOR_EDGES[3], -np.inf))) == 2


@pytest.mark.parametrize(
    ("bearing_deg", "sector"),
    [(-36.0 + 1e-7, 2), (-36.0 - 1e-7, 1), (36.0 - 1e-7, 2), (36.0 + 1e-7, 3), (-108.0 + 1e-7, 1),
     (-108.0 - 1e-7, 0), (108.0 - 1e-7, 3), (108.0 + 1e-7, 4), (179.9, 4), (-179.9, 0)],
)
def test_sector_boundaries_in_a_scene(bearing_deg: float, sector: int) -> None:
    for heading in HEADINGS:
        snap = ego_scene([(bearing_deg * DEG, 30.0, 0.0, 3.0)], ego_heading=heading)
        index = sector_table(snap)["index"]
        assert index[sector] == 0 and (index >= 0).sum() == 1, (heading, index)


def _point_at_exact_bearing(edge: float, dist: float = 30.0) -> tuple[float, float]:
    """(x, y) whose ``atan2`` is bit-for-bit ``edge`` (found by nudging y one ulp at a time)."""
    x, y = dist * math.cos(edge), dist * math.sin(edge)
    for _ in range(200):
        b = math.atan2(y, x)
        if b == edge:
            return x, y
        y = float(np.nextafter(y, math.inf if b < edge else -math.inf))
    raise AssertionError(f"no point found at bearing {edge!r}")


@pytest.mark.parametrize("k", [1, 2, 3, 4])
def test_vehicle_exactly_on_an_edge_goes_to_the_sector_above(k: int) -> None:
    # like np.digitize with the linspace bins: exactly -36 deg is sector 2, exactly 36 deg is 3
    x, y = _point_at_exact_bearing(float(SECTOR_EDGES[k]))
    snap = make_snapshot([(x, y, 0.0, 5.0)], ego_heading=0.0)  # ego frame == world frame
    table = sector_table(snap)
    assert table["bearing"][k] == SECTOR_EDGES[k]
    assert table["index"].tolist() == [0 if j == k else -1 for j in range(5)]
    assert shail_rows(shail_observation(snap))[k, 0] == pytest.approx(30.0 / 50.0)


def test_closest_of_two_in_one_sector_wins() -> None:
    # the farther one listed first and with a smaller bearing: only distance may decide
    snap = ego_scene([(5 * DEG, 30.0, 0.0, 9.0), (-20 * DEG, 12.0, 0.0, 2.0)], ego_heading=0.8)
    table = sector_table(snap)
    assert table["index"].tolist() == [-1, -1, 1, -1, -1]
    assert table["distance"][2] == pytest.approx(12.0)
    assert table["bearing"][2] == pytest.approx(-20 * DEG)
    assert table["dv_fwd"][2] == pytest.approx(2.0 - 5.0)
    rows = shail_rows(shail_observation(snap))
    assert rows[2, 0] == pytest.approx(12.0 / 50.0)


def test_empty_sectors_read_centre_angle_and_full_range() -> None:
    snap = ego_scene([(0.0, 10.0, 0.0, 5.0)], ego_heading=2.0)
    rows = shail_rows(shail_observation(snap))
    for k in (0, 1, 3, 4):
        np.testing.assert_allclose(
            rows[k], [1.0, math.cos(SECTOR_CENTRES[k]), math.sin(SECTOR_CENTRES[k]), 0.0, 0.0], atol=1e-6
        )
    np.testing.assert_allclose(SECTOR_CENTRES[[0, 4]] / DEG, [-144, 144])


def test_no_other_vehicles_at_all() -> None:
    snap = make_snapshot([], ego_speed=10.0, ego_yaw_rate=0.25)
    obs = shail_observation(snap)
    assert obs.shape == (SHAIL_SIZE,) and obs.dtype == np.float32
    assert obs[:2].tolist() == [0.5, 0.25]
    expected = np.column_stack([np.ones(5), np.cos(SECTOR_CENTRES), np.sin(SECTOR_CENTRES), np.zeros((5, 2))])
    np.testing.assert_allclose(shail_rows(obs), expected, atol=1e-7)
    table = sector_table(snap)
    assert table["index"].tolist() == [-1] * 5
    table["bearing"][0] = 99.0  # fresh arrays: mutating one result leaves the next intact
    assert sector_table(snap)["bearing"][0] == pytest.approx(SECTOR_CENTRES[0])


def test_beyond_50m_counts_as_empty_and_50m_exactly_does_not() -> None:
    snap = ego_scene([(10 * DEG, 50.5, 0.0, 5.0), (80 * DEG, 49.99, 0.5, 7.0)], ego_heading=-1.0)
    table = sector_table(snap)
    assert table["index"].tolist() == [-1, -1, -1, 1, -1]
    rows = shail_rows(shail_observation(snap))
    np.testing.assert_allclose(rows[2], [1.0, 1.0, 0.0, 0.0, 0.0], atol=1e-7)
    assert rows[3, 1] == pytest.approx(math.cos(80 * DEG), abs=1e-6)
    # the closest vehicle of a sector decides: one at 60 m does not hide behind one at 55 m
    far = ego_scene([(0.0, 60.0, 0.0, 5.0), (3 * DEG, 55.0, 0.0, 5.0)])
    assert sector_table(far)["index"][2] == -1
    exact = make_snapshot([(50.0, 0.0, 0.0, 8.0)], ego_speed=5.0)
    t = sector_table(exact)
    assert t["index"][2] == 0 and t["dv_fwd"][2] == pytest.approx(3.0)


# --- relative velocity ----------------------------------------------------------------------
@pytest.mark.parametrize("heading", HEADINGS)
def test_faster_leader_has_positive_dv_fwd(heading: float) -> None:
    snap = ego_scene([(0.0, 15.0, 0.0, 8.0)], ego_heading=heading, ego_speed=5.0)
    table = sector_table(snap)
    assert table["dv_fwd"][2] == pytest.approx(3.0)
    assert table["dv_lat"][2] == pytest.approx(0.0, abs=1e-9)
    rows = shail_rows(shail_observation(snap))
    assert rows[2, 3] == pytest.approx(3.0 / 20.0) and rows[2, 4] == pytest.approx(0.0, abs=1e-7)
    slower = ego_scene([(0.0, 15.0, 0.0, 2.0)], ego_heading=heading, ego_speed=5.0)
    assert sector_table(slower)["dv_fwd"][2] == pytest.approx(-3.0)


@pytest.mark.parametrize("heading", HEADINGS)
def test_vehicle_crossing_right_to_left_has_positive_dv_lat(heading: float) -> None:
    # ahead-right, heading +90 deg relative to the ego: it moves towards the ego's left
    snap = ego_scene([(-50 * DEG, 20.0, 90 * DEG, 4.0)], ego_heading=heading, ego_speed=6.0)
    table = sector_table(snap)
    assert table["index"][1] == 0
    assert table["dv_lat"][1] == pytest.approx(4.0)
    assert table["dv_fwd"][1] == pytest.approx(-6.0)
    rows = shail_rows(shail_observation(snap))
    np.testing.assert_allclose(rows[1, 3:], [-6.0 / 20.0, 4.0 / 20.0], atol=1e-6)
    left_to_right = ego_scene([(50 * DEG, 20.0, -90 * DEG, 4.0)], ego_heading=heading, ego_speed=6.0)
    assert sector_table(left_to_right)["dv_lat"][3] == pytest.approx(-4.0)


def test_oncoming_vehicle_relative_velocity() -> None:
    snap = ego_scene([(0.0, 30.0, math.pi, 7.0)], ego_heading=1.2, ego_speed=5.0)
    assert sector_table(snap)["dv_fwd"][2] == pytest.approx(-12.0)


def test_rotating_and_translating_the_scene_leaves_the_observation_unchanged() -> None:
    rng = np.random.default_rng(11)
    checked = 0
    for _ in range(60):
        snap = random_scene(rng, n=int(rng.integers(1, 20)))
        rel = snap.xy - snap.ego_xy
        c, s = math.cos(snap.ego_heading), math.sin(snap.ego_heading)
        bearing = np.arctan2(-s * rel[:, 0] + c * rel[:, 1], c * rel[:, 0] + s * rel[:, 1])
        gaps = np.abs(bearing[:, None] - SECTOR_EDGES[None, :]).min()
        if gaps < 1e-6:  # a vehicle on a sector edge may legitimately switch sectors
            continue
        base = {name: spec.fn(snap) for name, spec in OBSERVATIONS.items()}
        base_table = sector_table(snap)
        for angle in (0.7, -2.2, math.pi):
            moved = rotate_scene(snap, angle, (float(rng.uniform(-1e3, 1e3)), float(rng.uniform(-1e3, 1e3))))
            table = sector_table(moved)
            np.testing.assert_array_equal(table["index"], base_table["index"])
            for name, spec in OBSERVATIONS.items():
                np.testing.assert_allclose(spec.fn(moved), base[name], atol=2e-5, err_msg=name)
        checked += 1
    assert checked > 50


def test_sector_table_matches_a_loop_transcription_of_the_reference() -> None:
    rng = np.random.default_rng(5)
    for _ in range(300):
        snap = random_scene(rng)
        fast, slow = sector_table(snap), brute_force_table(snap)
        assert set(fast) == set(slow)
        np.testing.assert_array_equal(fast["index"], slow["index"])
        assert fast["index"].dtype.kind == "i"
        for key in ("distance", "bearing", "dv_fwd", "dv_lat"):
            np.testing.assert_allclose(fast[key], slow[key], atol=1e-9, err_msg=key)


# --- normalisation and clipping -------------------------------------------------------------
def test_ego_features_true_yaw_rate_and_speed() -> None:
    obs = shail_observation(make_snapshot([], ego_speed=7.0, ego_yaw_rate=-0.4))
    assert obs[0] == pytest.approx(0.35)
    assert obs[1] == pytest.approx(-0.4)  # rad/s, not curvature (B4 fixed): -0.4 / 7 would be -0.057


@pytest.mark.parametrize(
    ("speed", "yaw_rate", "expected"),
    [(30.0, 2.5, (1.0, 1.0)), (-1.0, -3.0, (0.0, -1.0)), (20.0, 1.0, (1.0, 1.0)), (0.0, 0.0, (0.0, 0.0))],
)
def test_ego_features_are_clipped(speed: float, yaw_rate: float, expected: tuple[float, float]) -> None:
    obs = shail_observation(make_snapshot([], ego_speed=speed, ego_yaw_rate=yaw_rate))
    assert tuple(obs[:2].tolist()) == expected


def test_relative_velocity_is_clipped() -> None:
    snap = ego_scene(
        [(0.0, 20.0, math.pi, 25.0), (90 * DEG, 10.0, 90 * DEG, 30.0), (-90 * DEG, 10.0, 0.0, 40.0)],
        ego_heading=0.4,
        ego_speed=10.0,
    )
    table = sector_table(snap)
    assert table["dv_fwd"][2] == pytest.approx(-35.0)  # physical units are not clipped
    rows = shail_rows(shail_observation(snap))
    assert rows[2, 3] == -1.0
    assert rows[3, 4] == 1.0 and rows[3, 3] == pytest.approx(-0.5)
    assert rows[1, 3] == 1.0


# --- reference12 ----------------------------------------------------------------------------
def test_reference12_values_by_hand() -> None:
    snap = ego_scene(
        [(0.0, 10.0, 0.0, 14.0), (-150 * DEG, 25.0, 0.0, 4.0)], ego_heading=-0.6, ego_speed=10.0, ego_yaw_rate=0.05
    )
    obs = reference12_observation(snap)
    assert obs.shape == (12,) and obs.dtype == np.float32
    expected = [
        0.5,  # v 10 / 20
        (0.05 * 0.1 + 0.1) / 0.2,  # true yaw rate mapped onto [-0.1, 0.1]: 0.525
        25.0 / 50.0, (4.0 - 10.0 + 20.0) / 40.0,  # sector 0
        1.0, 0.5,  # sector 1 empty
        0.2, (4.0 + 20.0) / 40.0,  # sector 2: 10 m, dv +4
        1.0, 0.5,
        1.0, 0.5,
    ]
    np.testing.assert_allclose(obs, expected, atol=1e-6)
    np.testing.assert_array_equal(get_observation("reference12").fn(snap), obs)


@pytest.mark.parametrize(
    ("speed", "yaw_rate", "psidot_n"),
    [
        (10.0, 0.5, (-0.05 + 0.1) / 0.2),  # curvature 0.05 1/m, sign flipped: 0.25
        (10.0, -0.5, (0.05 + 0.1) / 0.2),
        (0.05, 0.5, 0.5),  # too slow for a curvature: 0
        (1.0, 0.5, (-0.5 + 0.1) / 0.2),  # -2.0: outside [0, 1], not clipped (as the reference)
    ],
)
def test_reference12_b4_curvature_option(speed: float, yaw_rate: float, psidot_n: float) -> None:
    snap = make_snapshot([], ego_speed=speed, ego_yaw_rate=yaw_rate)
    obs = reference12_observation(snap, reference_curvature=True)
    assert obs[1] == pytest.approx(psidot_n, abs=1e-6)
    np.testing.assert_array_equal(get_observation("reference12_curvature").fn(snap), obs)
    clipped = reference12_observation(snap, reference_curvature=True, clip=True)
    assert clipped[1] == pytest.approx(min(max(psidot_n, 0.0), 1.0), abs=1e-6)


def test_reference12_clip_option() -> None:
    snap = ego_scene([(0.0, 10.0, math.pi, 20.0)], ego_speed=30.0, ego_yaw_rate=2.0)
    raw = reference12_observation(snap)
    assert raw[0] == pytest.approx(1.5)
    assert raw[1] == pytest.approx(1.5)  # (2.0 * 0.1 + 0.1) / 0.2
    assert raw[7] == pytest.approx((-50.0 + 20.0) / 40.0)
    clipped = reference12_observation(snap, clip=True)
    assert clipped[0] == 1.0 and clipped[1] == 1.0 and clipped[7] == 0.0
    np.testing.assert_array_equal(get_observation("reference12_clipped").fn(snap), clipped)
    assert REF_PSIDOT_RANGE == (-0.1, 0.1)


def test_reference12_and_shail_agree_on_shared_quantities() -> None:
    rng = np.random.default_rng(8)
    for _ in range(50):
        snap = random_scene(rng)
        sh = shail_rows(shail_observation(snap))
        ref = reference12_observation(snap)[2:].reshape(5, 2)
        np.testing.assert_allclose(ref[:, 0], sh[:, 0], atol=1e-6)
        dv = np.clip(sector_table(snap)["dv_fwd"], -20, 20)
        np.testing.assert_allclose(sh[:, 3], dv / 20, atol=1e-6)
        np.testing.assert_allclose(ref[:, 1], (sector_table(snap)["dv_fwd"] + 20) / 40, atol=1e-5)


# --- registry -----------------------------------------------------------------------------
def test_registered_names_and_sizes() -> None:
    assert {"shail", "reference12", "reference12_curvature", "reference12_clipped"} <= set(OBSERVATIONS)
    assert get_observation("shail").size == 27
    assert get_observation("shail").fn is shail_observation_fast
    np.testing.assert_array_equal(get_observation("shail").low, SHAIL_LOW)
    np.testing.assert_array_equal(get_observation("shail").high, SHAIL_HIGH)
    for name in ("reference12", "reference12_curvature", "reference12_clipped"):
        assert get_observation(name).size == 12
    assert all(spec.name == name and spec.description for name, spec in OBSERVATIONS.items())


def test_unknown_observation_is_a_one_line_config_error() -> None:
    with pytest.raises(ConfigError) as info:
        get_observation("lidar9")
    msg = str(info.value)
    assert "\n" not in msg and "'lidar9'" in msg
    for name in OBSERVATIONS:
        assert name in msg


def test_register_rejects_a_duplicate_name(monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setattr("shail_sumo.features.observations.OBSERVATIONS", dict(OBSERVATIONS))
    from shail_sumo.features import observations as mod

    spec = ObservationSpec("shail", 1, np.zeros(1), np.ones(1), lambda s: np.zeros(1, np.float32), "dup")
    with pytest.raises(ConfigError, match="'shail'"):
        register_observation(spec)
    assert mod.OBSERVATIONS["shail"].fn is shail_observation_fast
    new = ObservationSpec("speed_only", 1, np.zeros(1), np.ones(1), lambda s: np.array([s.ego_speed / 20], np.float32))
    assert register_observation(new) is new
    assert get_observation("speed_only").fn(make_snapshot([], ego_speed=10.0)).tolist() == [0.5]
    with pytest.raises(ConfigError, match="'speed_only'"):
        register_observation(new)
    with pytest.raises(ConfigError):
        register_observation("shail")  # type: ignore[arg-type]


def test_registry_is_restored_after_monkeypatch() -> None:
    assert "speed_only" not in OBSERVATIONS


@pytest.mark.parametrize(
    "kwargs",
    [
        {"low": np.zeros(2), "high": np.ones(3)},
        {"low": np.ones(3), "high": np.zeros(3)},
        {"size": 0, "low": np.zeros(0), "high": np.zeros(0)},
        {"name": ""},
        {"fn": "not callable"},
    ],
)
def test_spec_validation(kwargs: dict[str, object]) -> None:
    base: dict[str, object] = {
        "name": "x", "size": 3, "low": np.zeros(3), "high": np.ones(3), "fn": lambda s: np.zeros(3, np.float32),
    }
    base.update(kwargs)
    with pytest.raises(ConfigError):
        ObservationSpec(**base)  # type: ignore[arg-type]


def test_spec_bounds_are_float32_and_read_only() -> None:
    spec = get_observation("shail")
    assert spec.low.dtype == np.float32 and spec.high.dtype == np.float32
    with pytest.raises(ValueError):
        spec.low[0] = -5.0
    with pytest.raises(AttributeError):
        spec.size = 3  # type: ignore[misc]
    ref = get_observation("reference12")
    assert np.isinf(ref.high[0]) and ref.low[0] == 0.0 and ref.low[2] == 0.0 and ref.high[2] == 1.0


def test_gymnasium_space() -> None:
    spec = get_observation("shail")
    space = spec.space()
    assert space.shape == (27,) and space.dtype == np.float32
    assert space.contains(spec.fn(ego_scene([(0.0, 10.0, 0.0, 5.0)])))


# --- bounds property ------------------------------------------------------------------------
@pytest.mark.parametrize("name", ["shail", "reference12", "reference12_curvature", "reference12_clipped"])
def test_every_value_lies_inside_the_spec_bounds(name: str) -> None:
    spec = get_observation(name)
    rng = np.random.default_rng(2024)
    hits_low = np.zeros(spec.size, bool)
    hits_high = np.zeros(spec.size, bool)
    for i in range(400):
        snap = random_scene(rng, extreme=i % 2 == 1)
        obs = spec.fn(snap)
        assert obs.shape == (spec.size,) and obs.dtype == np.float32
        assert not np.isnan(obs).any()
        assert np.all(obs >= spec.low) and np.all(obs <= spec.high), (i, obs)
        hits_low |= obs == spec.low
        hits_high |= obs == spec.high
    if name in ("shail", "reference12_clipped"):  # clipped layouts reach their bounds
        assert hits_high[0] and hits_high[1] and hits_low[1]
    if name == "shail":
        assert hits_high[5] and hits_low[5]  # sector 0 dv_fwd saturates both ways


def test_unclipped_reference12_really_leaves_the_unit_box() -> None:
    rng = np.random.default_rng(1)
    values = np.array([reference12_observation(random_scene(rng, extreme=True)) for _ in range(200)])
    assert values.max() > 1.0 and values.min() < 0.0


def test_fast_path_equals_the_numpy_implementation() -> None:
    from shail_sumo.features.observations import shail_observation, shail_observation_fast

    rng = np.random.default_rng(42)
    for _ in range(2000):
        n = int(rng.integers(0, 30))
        snap = Snapshot(0.0, 1, rng.uniform(-5, 5, 2), float(rng.uniform(-4, 4)), float(rng.uniform(0, 25)),
                        float(rng.uniform(-2, 2)), 0.0, 4.5, 1.8, ids=np.arange(n), xy=rng.uniform(-70, 70, (n, 2)),
                        heading=rng.uniform(-4, 4, n), speed=rng.uniform(0, 25, n), length=np.full(n, 4.5),
                        width=np.full(n, 1.8))
        assert np.array_equal(shail_observation(snap), shail_observation_fast(snap))
    assert get_observation("shail").fn(snap).dtype == np.float32


def test_snapshot_of_arrays_equals_the_keyword_constructor() -> None:
    import dataclasses

    table = np.random.default_rng(0).normal(size=(4, 6))
    common = dict(t=1.5, ego_id=7, ego_xy=np.array([1.0, 2.0]), ego_heading=0.3, ego_speed=4.0, ego_yaw_rate=0.1,
                  ego_accel=-0.5, ego_length=4.5, ego_width=1.8, ids=np.arange(4), reactive=np.array([0, 0, 1, 1], bool))
    fast = Snapshot.of_arrays(  # the mask given as how many of the last rows are handed over
        **{k: v for k, v in common.items() if k != "reactive"}, table=table, n_reactive=2)
    slow = Snapshot(**common, xy=table[:, :2], heading=table[:, 2], speed=table[:, 3], length=table[:, 4],
                    width=table[:, 5])
    import pickle

    for snap in (fast, pickle.loads(pickle.dumps(fast)), dataclasses.replace(fast, t=1.5)):
        for f in dataclasses.fields(Snapshot):
            a, b = getattr(snap, f.name), getattr(slow, f.name)
            assert (np.array_equal(a, b) if isinstance(a, np.ndarray) else a == b), f.name
            assert type(a) is type(b) and (a.dtype == b.dtype if isinstance(a, np.ndarray) else True), f.name
    with pytest.raises(dataclasses.FrozenInstanceError):
        fast.t = 0.0  # type: ignore[misc]
    with pytest.raises(AttributeError, match="no attribute 'speeds'"):
        fast.speeds  # noqa: B018 (a typo is still an error, not a column)
