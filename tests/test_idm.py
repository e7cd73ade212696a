"""Tests of ``shail_sumo.policies.idm``: the paper's IDM baseline (reference section 3, B21).

Hand-built scenes on a straight and a quarter-circle recorded path pin down the leader search
(2 m / 30° match, earliest path point, 20 m horizon, straight extension past the path's end), the gap
(reference definition and the bumper-gap fix) and the control law. A slow, loop-based reference
written independently from the reference's description checks the vectorised search on seeded
random curved paths and scenes.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from shail_sumo.errors import ConfigError
from shail_sumo.features.snapshot import Snapshot
from shail_sumo.policies.idm import IDMConfig, IDMPolicy, find_leader, idm_acceleration, planned_path
from shail_sumo.sim.path import RecordedPath

CAR_L, CAR_W = 4.5, 1.8
CFG = IDMConfig()
R = 10.0  # m, radius of the quarter-circle path
Vehicle = tuple[float, float, float]  # x, y, heading


# --------------------------------------------------------------------------- builders


def straight_path(length: float = 100.0, step: float = 0.5) -> RecordedPath:
    """Recorded path along +x from the origin."""
    x = np.arange(0.0, length + step / 2, step)
    return RecordedPath.from_samples(1, x, np.zeros_like(x), np.zeros_like(x), np.full_like(x, 5.0))


def quarter_circle(n: int = 400) -> RecordedPath:
    """Counter-clockwise quarter circle of radius R about the origin: (R, 0) heading +y to (0, R) heading -x."""
    th = np.linspace(0.0, math.pi / 2, n)
    return RecordedPath.from_samples(2, R * np.cos(th), R * np.sin(th), th + math.pi / 2, np.full(n, 5.0))


def on_circle(arc: float, radius: float = R, dh: float = 0.0) -> Vehicle:
    """A vehicle at arc length ``arc`` of the quarter circle's angle, at ``radius``, tangent heading + dh."""
    th = arc / R
    return radius * math.cos(th), radius * math.sin(th), th + math.pi / 2 + dh


def scene(path: RecordedPath, s: float, vehicles: list[Vehicle], ego_speed: float = 5.0,
          speeds: list[float] | None = None, lengths: list[float] | None = None) -> Snapshot:
    """Ego at arc length ``s`` of ``path`` and the given other vehicles."""
    x, y, h = path.pose(s)
    n = len(vehicles)
    arr = np.array(vehicles, float).reshape(n, 3)
    return Snapshot(t=0.0, ego_id=0, ego_xy=np.array([x, y]), ego_heading=h, ego_speed=ego_speed, ego_yaw_rate=0.0,
                    ego_accel=0.0, ego_length=CAR_L, ego_width=CAR_W, ids=np.arange(1, n + 1),
                    xy=arr[:, :2].copy(), heading=arr[:, 2].copy(),
                    speed=np.array(speeds if speeds is not None else [0.0] * n, float),
                    length=np.array(lengths if lengths is not None else [CAR_L] * n, float),
                    width=np.full(n, CAR_W), reactive=np.zeros(n, bool))


def ref_gap(ahead: float, lateral: float = 0.0) -> float:
    """The reference's gap for a centre ``ahead`` m along a straight path and ``lateral`` m off it:
    the first 0.1 m path point strictly within 2 m, i.e. just past ``ahead - sqrt(4 - lateral^2)``."""
    return (math.floor(round((ahead - math.sqrt(4.0 - lateral**2)) / 0.1, 6)) + 1) * 0.1


# --------------------------------------------------------------------------- slow reference


def slow_planned(path: RecordedPath, s: float, n: int = 200, ds: float = 0.1) -> list[tuple[float, float, float]]:
    """(x, y, heading) of the planned points, point-by-point with ``RecordedPath.pose`` and an
    explicit straight extension along the last recorded chord."""
    L = path.length
    ex, ey = path.x[-1] - path.x[-2], path.y[-1] - path.y[-2]
    h_end = math.atan2(ey, ex)

    def point(sk: float) -> tuple[float, float]:
        if sk <= L:
            x, y, _ = path.pose(sk)
            return x, y
        return path.x[-1] + (sk - L) * math.cos(h_end), path.y[-1] + (sk - L) * math.sin(h_end)

    pts = [point(s + ds * k) for k in range(n + 1)]
    return [(pts[k][0], pts[k][1], math.atan2(pts[k][1] - pts[k - 1][1], pts[k][0] - pts[k - 1][0]))
            for k in range(1, n + 1)]


def slow_leader(snap: Snapshot, path: RecordedPath, s: float) -> tuple[int, float]:
    """Loops over vehicles and path points: earliest point within 2 m and 30°, gap 0.1 (k + 1)."""
    best, best_k = -1, None
    pts = slow_planned(path, s)
    for i in range(snap.n):
        for k, (x, y, h) in enumerate(pts):
            diff = abs((snap.heading[i] - h + math.pi) % (2 * math.pi) - math.pi)
            if math.hypot(snap.xy[i, 0] - x, snap.xy[i, 1] - y) < 2.0 and diff < math.radians(30.0):
                if best_k is None or k < best_k:
                    best, best_k = i, k
                break
    return (best, math.inf) if best_k is None else (best, 0.1 * (best_k + 1))


# --------------------------------------------------------------------------- planned path


def test_planned_path_points_and_headings() -> None:
    px, py, ux, uy = planned_path(straight_path(), 7.0, CFG)
    assert len(px) == 200
    np.testing.assert_allclose(px, 7.0 + 0.1 * np.arange(1, 201), atol=1e-9)
    np.testing.assert_allclose(py, 0.0, atol=1e-12)
    np.testing.assert_allclose(ux, 1.0, atol=1e-12)
    # on the circle, each point's heading is the chord direction, close to the tangent
    path = quarter_circle()
    px, py, ux, uy = planned_path(path, 2.0, CFG)
    on_arc = 2.0 + 0.1 * np.arange(1, 201) <= path.length
    assert on_arc.sum() == 137
    th = np.arctan2(py[on_arc], px[on_arc])
    np.testing.assert_allclose(np.hypot(px[on_arc], py[on_arc]), R, atol=1e-3)
    np.testing.assert_allclose(th * R, 2.0 + 0.1 * np.arange(1, 138), atol=1e-3)
    np.testing.assert_allclose(np.arctan2(uy[on_arc], ux[on_arc]), th + math.pi / 2, atol=0.01)


def test_planned_path_extends_straight_beyond_the_end() -> None:
    path = quarter_circle()
    s = path.length - 5.0
    px, py, ux, uy = planned_path(path, s, CFG)
    # the last 15 m lie on the end tangent y = R, heading -x
    tail = slice(55, None)
    # (the end tangent is the last recorded chord, 0.002 rad off the true tangent here)
    np.testing.assert_allclose(py[tail], R, atol=0.05)
    np.testing.assert_allclose(px[tail], -(0.1 * np.arange(56, 201) - 5.0), atol=1e-3)
    np.testing.assert_allclose(ux[tail], -1.0, atol=1e-5)
    np.testing.assert_allclose(np.diff(py[tail]) / np.diff(px[tail]), np.diff(py[tail])[0] / np.diff(px[tail])[0])
    # an ego already past the end drives on the extension
    px, py, _, _ = planned_path(path, path.length + 3.0, CFG)
    np.testing.assert_allclose(px, -(3.0 + 0.1 * np.arange(1, 201)), atol=1e-3)
    np.testing.assert_allclose(py, R, atol=0.05)


# --------------------------------------------------------------------------- leader search


def test_vehicle_straight_ahead_is_leader_with_reference_gap() -> None:
    path = straight_path()
    idx, gap = find_leader(scene(path, 0.0, [(15.0, 0.0, 0.0)]), path, 0.0, CFG)
    assert idx == 0
    # the reference's gap: path distance to the first point strictly within 2 m of its centre
    # (about 2 m short of the 15 m centre distance: the match radius)
    assert 13.0 < gap <= 13.1 + 1e-9
    assert gap == pytest.approx(ref_gap(15.0))
    # same at another arc length
    idx, gap = find_leader(scene(path, 30.0, [(45.0, 0.0, 0.0)]), path, 30.0, CFG)
    assert idx == 0 and gap == pytest.approx(ref_gap(15.0))


def test_lateral_offset() -> None:
    path = straight_path()
    assert find_leader(scene(path, 0.0, [(15.0, 3.0, 0.0)]), path, 0.0, CFG) == (-1, math.inf)
    assert find_leader(scene(path, 0.0, [(15.0, -2.05, 0.0)]), path, 0.0, CFG) == (-1, math.inf)
    idx, gap = find_leader(scene(path, 0.0, [(15.0, 1.9, 0.0)]), path, 0.0, CFG)
    assert idx == 0 and gap == pytest.approx(ref_gap(15.0, 1.9))


@pytest.mark.parametrize(("dh_deg", "is_leader"), [(0.0, True), (29.0, True), (-29.0, True), (31.0, False),
                                                   (45.0, False), (-45.0, False), (180.0, False), (90.0, False),
                                                   (360.0 + 10.0, True), (-360.0 + 10.0, True)])
def test_heading_condition(dh_deg: float, is_leader: bool) -> None:
    path = straight_path()
    idx, gap = find_leader(scene(path, 0.0, [(15.0, 0.0, math.radians(dh_deg))]), path, 0.0, CFG)
    assert (idx == 0) is is_leader
    assert math.isfinite(gap) is is_leader


def test_heading_condition_across_the_pi_wrap() -> None:
    """Path heading +pi (driving along -x); a vehicle with heading -pi + 0.1 is aligned with it."""
    x = -np.arange(0.0, 50.0, 0.5)
    path = RecordedPath.from_samples(3, x, np.zeros_like(x), np.full_like(x, math.pi), np.ones_like(x))
    idx, gap = find_leader(scene(path, 0.0, [(-15.0, 0.0, -math.pi + 0.1)]), path, 0.0, CFG)
    assert idx == 0 and gap == pytest.approx(ref_gap(15.0))


def test_nearer_along_straight_path_wins_in_any_order() -> None:
    path = straight_path()
    vehicles = [(18.0, 0.0, 0.0), (9.0, 0.5, 0.0), (12.0, -1.0, 0.0)]
    idx, gap = find_leader(scene(path, 0.0, vehicles), path, 0.0, CFG)
    assert idx == 1 and gap == pytest.approx(ref_gap(9.0, 0.5))
    idx, _ = find_leader(scene(path, 0.0, vehicles[::-1]), path, 0.0, CFG)
    assert idx == 1


def test_tie_on_earliest_point_goes_to_first_in_snapshot_order() -> None:
    path = straight_path()
    pair = [(15.0, 1.0, 0.0), (15.0, -1.0, 0.0)]
    assert find_leader(scene(path, 0.0, pair), path, 0.0, CFG)[0] == 0
    assert find_leader(scene(path, 0.0, pair[::-1]), path, 0.0, CFG)[0] == 0


def test_dataset_scale_coordinates() -> None:
    """Shifting the whole scene to INTERACTION-like coordinates (~1 km) changes nothing."""
    base = quarter_circle()
    shift = np.array([1012.5, 987.25])
    th = np.linspace(0.0, math.pi / 2, 400)
    moved = RecordedPath.from_samples(2, R * np.cos(th) + shift[0], R * np.sin(th) + shift[1], th + math.pi / 2,
                                      np.full(400, 5.0))
    vehicles = [on_circle(8.0, radius=R + 1.8), on_circle(9.0, radius=R - 1.8), on_circle(3.0, dh=math.pi)]
    far = [(50.0, -40.0, 0.0)]
    want = find_leader(scene(base, 0.0, vehicles + far), base, 0.0, CFG)
    got = find_leader(scene(moved, 0.0, [(x + shift[0], y + shift[1], h) for x, y, h in vehicles + far]), moved,
                      0.0, CFG)
    assert got[0] == want[0] == 0 and got[1] == pytest.approx(want[1])


def test_path_nearer_beats_euclidean_nearer_on_curve() -> None:
    """On the quarter circle, A (inside, further along) is nearer to the ego in a straight line
    than B (outside, earlier along the path); the leader is B."""
    path = quarter_circle()
    a = on_circle(9.0, radius=R - 1.8)
    b = on_circle(8.0, radius=R + 1.8)
    snap = scene(path, 0.0, [a, b])
    dist = np.hypot(*(snap.xy - snap.ego_xy).T)
    assert dist[0] < dist[1] - 0.3  # A is the Euclidean-nearest
    idx, gap = find_leader(snap, path, 0.0, CFG)
    assert idx == 1
    _, gap_a = find_leader(scene(path, 0.0, [a]), path, 0.0, CFG)
    assert gap < gap_a
    assert (idx, gap) == slow_leader(snap, path, 0.0)


def test_vehicle_behind_is_not_leader() -> None:
    path = straight_path()
    for x in (-5.0, -2.2, -15.0):
        assert find_leader(scene(path, 30.0, [(30.0 + x, 0.0, 0.0)]), path, 30.0, CFG) == (-1, math.inf)


def test_overlapping_vehicle_just_behind_matches_like_the_reference() -> None:
    """A centre 1 m behind the ego's (the two would overlap) is within 2 m of the 0.1 m point."""
    path = straight_path()
    idx, gap = find_leader(scene(path, 30.0, [(29.0, 0.0, 0.0)]), path, 30.0, CFG)
    assert idx == 0 and gap == pytest.approx(0.1)


def test_horizon_of_20_m() -> None:
    path = straight_path()
    assert find_leader(scene(path, 0.0, [(22.5, 0.0, 0.0)]), path, 0.0, CFG) == (-1, math.inf)
    idx, gap = find_leader(scene(path, 0.0, [(21.8, 0.0, 0.0)]), path, 0.0, CFG)
    assert idx == 0 and gap == pytest.approx(ref_gap(21.8))
    # a shorter horizon drops it
    short = IDMConfig(look_ahead=10.0)
    assert find_leader(scene(path, 0.0, [(15.0, 0.0, 0.0)]), path, 0.0, short) == (-1, math.inf)


def test_beyond_the_end_of_straight_path() -> None:
    path = straight_path(length=10.0)
    idx, gap = find_leader(scene(path, 5.0, [(17.0, 0.0, 0.0)]), path, 5.0, CFG)
    assert idx == 0 and gap == pytest.approx(ref_gap(12.0))
    # still bounded by the 20 m horizon on the extension
    assert find_leader(scene(path, 5.0, [(27.5, 0.0, 0.0)]), path, 5.0, CFG) == (-1, math.inf)


def test_beyond_the_end_of_curved_path_follows_end_tangent() -> None:
    path = quarter_circle()
    s = path.length - 5.0
    on_tangent = (-8.0, R, math.pi)  # 5 m of arc + 8 m of straight extension ahead
    snap = scene(path, s, [on_tangent])
    idx, gap = find_leader(snap, path, s, CFG)
    assert idx == 0 and gap == pytest.approx(ref_gap(13.0), abs=0.05)
    assert (idx, gap) == slow_leader(snap, path, s)
    # where the circle would have continued is off the (straight) planned path
    th = math.pi / 2 + 8.0 / R
    on_circle_continued = (R * math.cos(th), R * math.sin(th), th + math.pi / 2)
    assert find_leader(scene(path, s, [on_circle_continued]), path, s, CFG) == (-1, math.inf)
    # an ego past the end still sees vehicles on the extension
    s2 = path.length + 3.0
    snap = scene(path, s2, [(-15.0, R, math.pi)])
    idx, gap = find_leader(snap, path, s2, CFG)
    assert idx == 0 and gap == pytest.approx(ref_gap(12.0), abs=0.05)
    assert (idx, gap) == slow_leader(snap, path, s2)


def test_empty_and_far_scenes() -> None:
    path = straight_path()
    assert find_leader(scene(path, 0.0, []), path, 0.0, CFG) == (-1, math.inf)
    assert find_leader(scene(path, 0.0, [(500.0, 0.0, 0.0)]), path, 0.0, CFG) == (-1, math.inf)


def test_bumper_gap_option() -> None:
    path = straight_path()
    fix = IDMConfig(subtract_lengths=True)
    snap = scene(path, 0.0, [(15.0, 0.0, 0.0)], lengths=[5.0])
    idx, gap = find_leader(snap, path, 0.0, fix)
    assert idx == 0 and gap == pytest.approx(15.0 - (CAR_L + 5.0) / 2, abs=0.1)
    # the faithful default ignores the lengths
    assert find_leader(snap, path, 0.0, CFG)[1] == pytest.approx(ref_gap(15.0))
    # same leader choice as the default; overlapping bumpers give gap 0 (maximal braking)
    idx, gap = find_leader(scene(path, 0.0, [(3.0, 0.0, 0.0)]), path, 0.0, fix)
    assert idx == 0 and gap == 0.0
    a = IDMPolicy(fix).act(scene(path, 0.0, [(3.0, 0.0, 0.0)], ego_speed=0.0), path, 0.0)
    assert a == -10.0
    # on the curve, the bumper gap is measured to the centre's projection
    cpath = quarter_circle()
    _, gap = find_leader(scene(cpath, 0.0, [on_circle(12.0, radius=R + 1.0)]), cpath, 0.0, fix)
    assert gap == pytest.approx(12.0 - CAR_L, abs=0.15)


@pytest.mark.parametrize("seed", range(6))
def test_vectorised_search_matches_slow_reference(seed: int) -> None:
    rng = np.random.default_rng(seed)
    # random smooth curved path, 40 m at 0.5 m steps
    curv = np.cumsum(rng.normal(0.0, 0.02, 80))
    h = rng.uniform(-math.pi, math.pi) + np.concatenate([[0.0], np.cumsum(curv[:-1] * 0.5)])
    x = np.concatenate([[0.0], np.cumsum(0.5 * np.cos(h[:-1]))])
    y = np.concatenate([[0.0], np.cumsum(0.5 * np.sin(h[:-1]))])
    path = RecordedPath.from_samples(9, x, y, h, np.ones_like(x))
    hits = 0
    for _ in range(40):
        s = float(rng.uniform(0.0, path.length + 5.0))
        pts = slow_planned(path, s, n=250)
        vehicles = []
        for _ in range(15):
            k = int(rng.integers(0, 250))
            px, py, ph = pts[k]
            off = rng.uniform(-3.0, 3.0)
            dh = rng.choice([rng.uniform(-0.9, 0.9), math.pi + rng.uniform(-0.5, 0.5)])
            vehicles.append((px - off * math.sin(ph), py + off * math.cos(ph), ph + dh))
        snap = scene(path, min(s, path.length), vehicles)
        got = find_leader(snap, path, s, CFG)
        want = slow_leader(snap, path, s)
        assert got[0] == want[0]
        assert got[1] == pytest.approx(want[1])
        hits += got[0] >= 0
    assert hits > 10  # the scenes do exercise leaders


# --------------------------------------------------------------------------- control law


def test_free_road() -> None:
    assert idm_acceleration(0.0, 0.0, math.inf, CFG) == pytest.approx(CFG.a_max)
    assert idm_acceleration(CFG.v0, 0.0, math.inf, CFG) == pytest.approx(0.0, abs=1e-12)
    assert idm_acceleration(2 * CFG.v0, 0.0, math.inf, CFG) == pytest.approx(CFG.a_max * (1 - 16))
    pol = IDMPolicy()
    path = straight_path()
    assert pol.act(scene(path, 0.0, [], ego_speed=0.0), path, 0.0) == pytest.approx(3.0)
    assert pol.act(scene(path, 0.0, [(15.0, 3.0, 0.0)], ego_speed=CFG.v0), path, 0.0) == pytest.approx(0.0, abs=1e-12)


def test_standing_leader_at_s0_brakes_hard() -> None:
    v = 5.0
    d_star = CFG.s0 + CFG.T * v + v * v / (2 * math.sqrt(CFG.a_max * CFG.b))
    want = CFG.a_max * (1 - (v / CFG.v0) ** 4 - (d_star / CFG.s0) ** 2)
    assert idm_acceleration(v, 0.0, CFG.s0, CFG) == pytest.approx(want)
    assert want < -25.0
    # at standstill, a standing leader exactly s0 ahead is the equilibrium
    assert idm_acceleration(0.0, 0.0, CFG.s0, CFG) == pytest.approx(0.0, abs=1e-12)
    # through the policy: leader matched 3 m ahead along the path, clipped to -10
    path = straight_path()
    snap = scene(path, 0.0, [(5.0, 0.0, 0.0)], ego_speed=v, speeds=[0.0])
    gap = find_leader(snap, path, 0.0, CFG)[1]
    assert gap == pytest.approx(ref_gap(5.0)) and abs(gap - CFG.s0) <= 0.1 + 1e-9
    pol = IDMPolicy()
    assert pol.act(snap, path, 0.0) == -10.0
    assert pol.normalised_action(snap, path, 0.0) == -1.0


def test_desired_gap_lower_bound_is_s0() -> None:
    v, vl, gap = 2.0, 20.0, 10.0
    raw = CFG.s0 + CFG.T * v + v * (v - vl) / (2 * math.sqrt(CFG.a_max * CFG.b))
    assert raw < CFG.s0
    want = CFG.a_max * (1 - (v / CFG.v0) ** 4 - (CFG.s0 / gap) ** 2)
    assert idm_acceleration(v, vl, gap, CFG) == pytest.approx(want)
    assert float(idm_acceleration(np.array([v]), np.array([vl]), np.array([gap]), CFG)[0]) == pytest.approx(want)


def test_speed_difference_is_not_projected() -> None:
    """The leader's speed enters as a plain speed even when its heading is 25° off the path."""
    path = straight_path()
    snap = scene(path, 0.0, [(15.0, 0.0, math.radians(25.0))], ego_speed=6.0, speeds=[4.0])
    idx, gap = find_leader(snap, path, 0.0, CFG)
    assert IDMPolicy().act(snap, path, 0.0) == pytest.approx(idm_acceleration(6.0, 4.0, gap, CFG))


def test_vectorised_acceleration_matches_scalar() -> None:
    rng = np.random.default_rng(3)
    v = rng.uniform(0, 15, 50)
    vl = rng.uniform(0, 15, 50)
    gap = np.where(rng.random(50) < 0.2, np.inf, rng.uniform(0.5, 40, 50))
    out = idm_acceleration(v, vl, gap, CFG)
    assert isinstance(out, np.ndarray) and out.shape == (50,)
    want = [idm_acceleration(float(a), float(b), float(c), CFG) for a, b, c in zip(v, vl, gap)]
    np.testing.assert_allclose(out, want, rtol=1e-12)
    # broadcasting a scalar gap over a speed grid
    assert idm_acceleration(np.linspace(0, 9, 4), 0.0, math.inf, CFG).shape == (4,)
    # non-positive gaps brake enormously but stay finite
    assert np.isfinite(idm_acceleration(np.array([1.0]), 0.0, np.array([0.0]), CFG)).all()


def test_act_is_clipped_and_normalised() -> None:
    path = straight_path()
    pol = IDMPolicy()
    for ego_v, lead_x in [(0.0, 30.0), (8.0, 12.0), (12.0, 8.0), (3.0, 6.0), (20.0, 50.0)]:
        snap = scene(path, 0.0, [(lead_x, 0.0, 0.0)], ego_speed=ego_v, speeds=[2.0])
        a = pol.act(snap, path, 0.0)
        assert -10.0 <= a <= 10.0
        assert pol.normalised_action(snap, path, 0.0) == pytest.approx(a / 10.0)
    # a closer leader means harder braking
    a_far = pol.act(scene(path, 0.0, [(18.0, 0.0, 0.0)], ego_speed=5.0), path, 0.0)
    a_near = pol.act(scene(path, 0.0, [(10.0, 0.0, 0.0)], ego_speed=5.0), path, 0.0)
    assert a_near < a_far < pol.act(scene(path, 0.0, [], ego_speed=5.0), path, 0.0)


# --------------------------------------------------------------------------- configuration


def test_defaults_are_the_papers() -> None:
    assert (CFG.v0, CFG.s0, CFG.T, CFG.a_max, CFG.b, CFG.delta) == (8.94, 3.0, 0.5, 3.0, 2.5, 4.0)
    assert (CFG.look_ahead, CFG.spacing, CFG.match_radius, CFG.max_heading_diff_deg) == (20.0, 0.1, 2.0, 30.0)
    assert CFG.subtract_lengths is False and CFG.n_points == 200


@pytest.mark.parametrize("kwargs", [dict(v0=0.0), dict(v0=-8.94), dict(s0=math.nan), dict(T=math.inf),
                                    dict(a_max=-3.0), dict(b=0.0), dict(delta=0.0), dict(spacing=0.0),
                                    dict(look_ahead=20.05), dict(look_ahead=0.05), dict(match_radius=-2.0),
                                    dict(max_heading_diff_deg=0.0), dict(max_heading_diff_deg=200.0),
                                    dict(v0="fast"), dict(T=True), dict(subtract_lengths="yes")])
def test_config_validation(kwargs: dict) -> None:
    with pytest.raises(ConfigError) as err:
        IDMConfig(**kwargs)
    msg = str(err.value)
    name, value = next(iter(kwargs.items()))
    assert "\n" not in msg and name in msg and repr(value) in msg


def test_config_is_frozen() -> None:
    with pytest.raises(AttributeError):
        CFG.v0 = 1.0  # type: ignore[misc]
