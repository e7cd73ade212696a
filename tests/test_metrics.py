"""Tests of ``shail_sumo.evaluation.metrics`` on hand-computed episodes.

Every expected value below is worked out by hand in the comment next to it (constant speeds,
straight lines along x, offsets of whole metres), so a changed definition (survivor bias back,
left sums instead of trapezoids, ddof=1, a JSD estimator that goes negative, ...) fails a test.
"""

from __future__ import annotations

import json
import math
from pathlib import Path

import numpy as np
import pytest

from shail_sumo.errors import InputError
from shail_sumo.evaluation.metrics import (
    CSV_COLUMNS,
    DEFAULT_ACCEL_BINS,
    SUMMARY_KEYS,
    EpisodeRecord,
    accel_histogram,
    accel_jsd,
    aggregate_seeds,
    delta_v_avg,
    ego_at_fault_collision_rate,
    episode_distance,
    episodes_to_rows,
    handover_episode_rate,
    hard_brake_rate,
    induced_collision_rate,
    js_divergence,
    match_expert,
    mean_abs_jerk,
    mean_handovers,
    mean_speed,
    read_episodes_csv,
    rmse_10s,
    rmse_10s_survivors,
    rmse_at_horizon,
    scene_collision_rate,
    success_rate,
    summarize,
    travel_distance,
    write_episodes_csv,
)

DT = 0.1
LN2 = math.log(2.0)


def make_episode(
    ego: int = 1,
    *,
    n_steps: int = 100,
    speed: float | np.ndarray = 10.0,
    accel: np.ndarray | None = None,
    x0: float = 0.0,
    y0: float = 0.0,
    x: np.ndarray | None = None,
    start_t: float = 0.0,
    recording_end_t: float | None = None,
    recording: int = 0,
    collided: bool = False,
    ego_at_fault: bool = False,
    scene_collision: bool | None = None,
    success_end: bool = False,
    dt: float = DT,
) -> EpisodeRecord:
    """A straight drive along +x: ``n_steps + 1`` samples on a ``dt`` grid from ``start_t``.

    With a constant ``speed`` the position is ``x0 + speed * (t - start_t)`` unless ``x`` is given.
    """
    t = start_t + dt * np.arange(n_steps + 1)
    v = np.broadcast_to(np.asarray(speed, dtype=float), t.shape).copy()
    xs = x0 + v * (t - start_t) if x is None else np.asarray(x, dtype=float)
    a = np.zeros_like(t) if accel is None else np.asarray(accel, dtype=float)
    return EpisodeRecord(
        t=t, x=xs, y=np.full_like(t, y0), speed=v, accel=a, ego=ego, recording=recording,
        collided=collided, ego_at_fault=ego_at_fault,
        scene_collision=collided if scene_collision is None else scene_collision,
        success_end=success_end, start_t=start_t,
        recording_end_t=(start_t + 60.0) if recording_end_t is None else recording_end_t,
    )


def js_reference(p: np.ndarray, q: np.ndarray) -> float:
    """JSD as an entropy difference, H(m) - (H(p) + H(q)) / 2: an independent formula."""

    def h(d: np.ndarray) -> float:
        d = d[d > 0]
        return float(-np.sum(d * np.log(d)))

    p, q = p / p.sum(), q / q.sum()
    return h(0.5 * (p + q)) - 0.5 * (h(p) + h(q))


# ------------------------------------------------------------------------------------ records
def test_from_steps_builds_arrays_and_any_step_flags() -> None:
    infos = [
        {"t": 3.0, "x": 0.0, "y": 1.0, "speed": 5.0, "accel": 0.0, "ego_collision": False,
         "ego_at_fault": False, "collision": False, "ego": 7, "recording": 2},
        {"t": 3.1, "x": 0.5, "y": 1.0, "speed": 5.0, "accel": 0.0, "ego_collision": False,
         "ego_at_fault": False, "collision": True, "ego": 7, "recording": 2},
        {"t": 3.2, "x": 1.0, "y": 1.0, "speed": 4.0, "accel": -10.0, "ego_collision": True,
         "ego_at_fault": True, "collision": True, "ego": 7, "recording": 2, "success": False},
    ]
    rec = EpisodeRecord.from_steps(infos, recording_end_t=50.0)
    assert (rec.ego, rec.recording, rec.start_t, rec.recording_end_t) == (7, 2, 3.0, 50.0)
    assert rec.collided and rec.ego_at_fault and rec.scene_collision and not rec.success_end
    assert rec.n_steps == 2
    np.testing.assert_array_equal(rec.x, [0.0, 0.5, 1.0])
    np.testing.assert_array_equal(rec.step_accel, [0.0, -10.0])
    assert rec.duration == pytest.approx(0.2)
    # a scene collision alone (two non-ego vehicles) is no ego collision
    quiet = [dict(d, ego_collision=False, ego_at_fault=False) for d in infos]
    rec2 = EpisodeRecord.from_steps(quiet, recording_end_t=50.0, ego=9, recording=4, success_end=True)
    assert (rec2.ego, rec2.recording) == (9, 4)
    assert rec2.scene_collision and not rec2.collided and not rec2.ego_at_fault and rec2.success_end


def test_from_steps_names_a_missing_key() -> None:
    with pytest.raises(InputError, match="ego_collision"):
        EpisodeRecord.from_steps([{"t": 0.0, "x": 0.0, "y": 0.0, "speed": 0.0, "accel": 0.0,
                                   "ego_at_fault": False, "collision": False}], recording_end_t=1.0, ego=1,
                                 recording=0)
    with pytest.raises(InputError, match="no info dicts"):
        EpisodeRecord.from_steps([], recording_end_t=1.0)


def test_record_validation() -> None:
    with pytest.raises(InputError, match="at-fault"):
        make_episode(collided=False, ego_at_fault=True)
    with pytest.raises(InputError, match="scene collision"):
        make_episode(collided=True, scene_collision=False)
    with pytest.raises(InputError, match="increase strictly"):
        make_episode(x=None, dt=0.0)
    with pytest.raises(InputError, match="start_t"):
        EpisodeRecord(t=np.array([1.0, 1.1]), x=np.zeros(2), y=np.zeros(2), speed=np.zeros(2),
                      accel=np.zeros(2), ego=1, recording=0, collided=False, ego_at_fault=False,
                      scene_collision=False, success_end=False, start_t=0.0, recording_end_t=5.0)
    with pytest.raises(InputError, match="recording_end_t"):
        make_episode(n_steps=100, recording_end_t=5.0)
    with pytest.raises(InputError, match="not finite"):
        make_episode(speed=np.r_[np.full(100, 1.0), np.nan])
    rec = make_episode()
    with pytest.raises(ValueError):
        rec.x[0] = 1.0  # read-only arrays


def test_match_expert_needs_the_same_ego() -> None:
    with pytest.raises(InputError, match="no expert episode"):
        match_expert([make_episode(ego=1)], [make_episode(ego=2)])
    with pytest.raises(InputError, match="twice"):
        match_expert([make_episode(ego=1)], [make_episode(ego=1), make_episode(ego=1)])
    with pytest.raises(InputError, match="same frame"):
        match_expert([make_episode(ego=1)], [make_episode(ego=1, start_t=0.5)])
    pairs = match_expert([make_episode(ego=2), make_episode(ego=1)],
                         [make_episode(ego=1, speed=1.0), make_episode(ego=2, speed=2.0), make_episode(ego=3)])
    assert [(p.ego, e.ego) for p, e in pairs] == [(2, 2), (1, 1)]


# -------------------------------------------------------------------------------- collisions
def test_success_rate_one_collided_of_four() -> None:
    eps = [
        make_episode(ego=1),
        make_episode(ego=2, collided=True, ego_at_fault=True),
        make_episode(ego=3, scene_collision=True),  # two other vehicles collided: still a success
        make_episode(ego=4, success_end=True),
    ]
    assert success_rate(eps) == 0.75
    assert ego_at_fault_collision_rate(eps) == 0.25
    assert scene_collision_rate(eps) == 0.5  # the reference's (B6) success would be 50 %
    not_at_fault = [make_episode(ego=1, collided=True), make_episode(ego=2)]
    assert success_rate(not_at_fault) == 0.5
    assert ego_at_fault_collision_rate(not_at_fault) == 0.0
    with pytest.raises(InputError):
        success_rate([])


# ----------------------------------------------------------------------------------- distance
def test_travel_distance_of_constant_speed_episodes() -> None:
    # 10 m/s for 10 s = 100 m; 5 m/s for 4 s = 20 m (a short, collided one counts too): mean 60 m
    eps = [make_episode(ego=1, n_steps=100, speed=10.0),
           make_episode(ego=2, n_steps=40, speed=5.0, collided=True)]
    assert episode_distance(eps[0]) == pytest.approx(100.0, abs=1e-9)
    assert episode_distance(eps[1]) == pytest.approx(20.0, abs=1e-9)
    assert travel_distance(eps) == pytest.approx(60.0, abs=1e-9)
    assert travel_distance(eps, method="left") == pytest.approx(60.0, abs=1e-9)
    # a single sample travelled nothing
    assert episode_distance(make_episode(n_steps=0)) == 0.0


def test_travel_distance_trapezoid_vs_left_sum() -> None:
    # speeds 0, 1, 2 m/s one second apart: trapezoids 0.5 + 1.5 = 2 m; the left sum 0 + 1 = 1 m
    ep = make_episode(n_steps=2, speed=np.array([0.0, 1.0, 2.0]), dt=1.0)
    assert episode_distance(ep) == 2.0
    assert episode_distance(ep, "left") == 1.0
    assert mean_speed(ep) == 1.0  # 2 m in 2 s
    with pytest.raises(InputError, match="unknown"):
        episode_distance(ep, "simpson")  # type: ignore[arg-type]


# --------------------------------------------------------------------------------------- RMSE
def test_rmse_10s_offset_by_3m() -> None:
    expert = [make_episode(ego=1, n_steps=150)]
    policy = [make_episode(ego=1, n_steps=150, y0=3.0)]  # 3 m to the side all the time
    assert rmse_10s(policy, expert) == pytest.approx(3.0, abs=1e-12)
    assert rmse_10s_survivors(policy, expert) == pytest.approx(3.0, abs=1e-12)
    # two episodes, 3 m and 4 m off: sqrt((9 + 16) / 2)
    expert2 = expert + [make_episode(ego=2, n_steps=150)]
    policy2 = policy + [make_episode(ego=2, n_steps=150, x0=4.0)]
    assert rmse_10s(policy2, expert2) == pytest.approx(math.sqrt(12.5), abs=1e-12)
    assert rmse_10s(expert2, expert2) == 0.0


def test_rmse_10s_is_at_10s_not_elsewhere() -> None:
    # the policy matches the expert at 10 s but is 5 m ahead at every other sample
    expert = make_episode(ego=1, n_steps=150)
    x = expert.x.copy() + 5.0
    x[100] = expert.x[100]
    policy = make_episode(ego=1, n_steps=150, x=x)
    assert rmse_10s([policy], [expert]) == pytest.approx(0.0, abs=1e-12)
    # 9.9 s (the reference's row index 99) would give 5 m
    assert rmse_at_horizon([policy], [expert], 9.9).rmse == pytest.approx(5.0, abs=1e-9)


def test_rmse_collided_episode_is_held_where_it_stopped() -> None:
    # both run at 10 m/s along x; policy ego 1 crashes at 4 s (x = 40 m) and stays there, while
    # the expert is at 100 m at 10 s: error 60 m. Ego 2 runs to 12 s, 3 m off.
    expert = [make_episode(ego=1, n_steps=120), make_episode(ego=2, n_steps=120)]
    crashed = make_episode(ego=1, n_steps=40, collided=True, ego_at_fault=True)
    running = make_episode(ego=2, n_steps=120, y0=3.0)
    policy = [crashed, running]
    hold = rmse_at_horizon(policy, expert)
    assert hold.n == 2
    assert hold.rmse == pytest.approx(math.sqrt((60.0**2 + 3.0**2) / 2.0), abs=1e-9)
    assert rmse_10s(policy, expert) == hold.rmse
    # survivors only (the reference, B16): the crash is dropped and the method looks better
    surv = rmse_at_horizon(policy, expert, survivors_only=True)
    assert surv.n == 1
    assert surv.rmse == pytest.approx(3.0, abs=1e-12)
    assert rmse_10s_survivors(policy, expert) == surv.rmse
    s = summarize(policy, expert)
    assert s["rmse_10s"] == hold.rmse and s["rmse_10s_survivors"] == surv.rmse
    assert s["n_rmse_episodes"] == 2


def test_rmse_excludes_episodes_starting_less_than_10s_before_the_recording_ends() -> None:
    # ego 1 starts 9.9 s before the end of its recording: excluded (even with a huge error);
    # ego 2 starts at 12.3 s, exactly 10 s before the end (float sums: within tolerance), 3 m off.
    expert = [make_episode(ego=1, n_steps=99, start_t=5.0, recording_end_t=14.9),
              make_episode(ego=2, n_steps=100, start_t=12.3, recording_end_t=22.3)]
    policy = [make_episode(ego=1, n_steps=99, start_t=5.0, recording_end_t=14.9, y0=1000.0),
              make_episode(ego=2, n_steps=100, start_t=12.3, recording_end_t=22.3, y0=3.0)]
    r = rmse_at_horizon(policy, expert)
    assert r.n == 1
    assert r.rmse == pytest.approx(3.0, abs=1e-9)
    # nothing eligible: nan and n = 0
    none = rmse_at_horizon(policy[:1], expert[:1])
    assert none.n == 0 and math.isnan(none.rmse)
    assert summarize(policy[:1], expert[:1])["n_rmse_episodes"] == 0


def test_rmse_when_the_expert_path_ends_before_10s() -> None:
    # the expert reaches its path end at 6 s (x = 60 m); the recording goes on.
    expert = [make_episode(ego=1, n_steps=60, success_end=True, recording_end_t=30.0)]
    # a slower policy (8 m/s), still driving: compared at 6 s, 60 - 48 = 12 m
    slow = [make_episode(ego=1, n_steps=150, speed=8.0, recording_end_t=30.0)]
    assert rmse_10s(slow, expert) == pytest.approx(12.0, abs=1e-9)
    # ... excluded by the survivors-only definition (the expert has no 10 s)
    assert rmse_at_horizon(slow, expert, survivors_only=True).n == 0
    # a policy that crashed at 3 s (x = 24 m) is held there and compared at 6 s: 36 m
    crashed = [make_episode(ego=1, n_steps=30, speed=8.0, collided=True, recording_end_t=30.0)]
    assert rmse_10s(crashed, expert) == pytest.approx(36.0, abs=1e-9)


# -------------------------------------------------------------------------------------- speed
def test_delta_v_avg_by_hand() -> None:
    expert = [make_episode(ego=1, speed=10.0), make_episode(ego=2, speed=10.0, n_steps=50),
              make_episode(ego=3, n_steps=2, speed=np.array([0.0, 1.0, 2.0]), dt=1.0)]
    policy = [make_episode(ego=1, speed=8.0),                  # |10 - 8| = 2
              make_episode(ego=2, speed=13.0, n_steps=20),     # |10 - 13| = 3 (own, shorter duration)
              make_episode(ego=3, n_steps=1, speed=np.array([0.0, 6.0]), dt=1.0)]  # mean 3 vs 1: 2
    assert delta_v_avg(policy, expert) == pytest.approx((2.0 + 3.0 + 2.0) / 3.0, abs=1e-12)
    assert delta_v_avg(expert, expert) == 0.0
    assert mean_speed(make_episode(n_steps=0, speed=4.5)) == 4.5


# ---------------------------------------------------------------------------------------- JSD
def test_default_bins_are_the_documented_ones() -> None:
    assert DEFAULT_ACCEL_BINS.size == 81
    assert DEFAULT_ACCEL_BINS[0] == -10.0 and DEFAULT_ACCEL_BINS[-1] == 10.0
    np.testing.assert_allclose(np.diff(DEFAULT_ACCEL_BINS), 0.25, rtol=0, atol=1e-12)
    assert not DEFAULT_ACCEL_BINS.flags.writeable


def test_accel_histogram_clips_out_of_range_values_into_the_end_bins() -> None:
    h = accel_histogram([-50.0, -10.0, -9.9, 0.0, 0.1, 9.9, 10.0, 12.0])
    assert h.size == 80 and h.sum() == pytest.approx(1.0)
    assert h[0] == 3 / 8  # -50 (clipped), -10, -9.9 in [-10, -9.75)
    assert h[-1] == 3 / 8  # 9.9, 10 (closed last edge), 12 (clipped)
    assert h[40] == 2 / 8  # 0.0 and 0.1 in [0, 0.25)
    # clipped values are indistinguishable from the edge bins ...
    assert js_divergence(accel_histogram([15.0, 30.0]), accel_histogram([9.8, 10.0])) == 0.0
    # ... and far-out values on opposite sides are disjoint
    assert js_divergence(accel_histogram([-40.0]), accel_histogram([40.0])) == pytest.approx(LN2, abs=1e-12)
    with pytest.raises(InputError):
        accel_histogram([])
    with pytest.raises(InputError):
        accel_histogram([0.0], bins=[1.0, 0.0])


def test_jsd_identical_disjoint_and_by_hand() -> None:
    rng = np.random.default_rng(0)
    a = rng.normal(0.0, 2.0, 500)
    assert js_divergence(accel_histogram(a), accel_histogram(a.copy())) == 0.0
    # disjoint: all mass below 0 vs all above
    jd = js_divergence(accel_histogram(-np.abs(a) - 0.3), accel_histogram(np.abs(a) + 0.3))
    assert abs(jd - LN2) <= 1e-12
    # p = (1/2, 1/2, 0), q = (0, 1/2, 1/2): m = (1/4, 1/2, 1/4), each KL = (1/2) ln 2, JSD = (1/2) ln 2
    assert js_divergence([0.5, 0.5, 0.0], [0.0, 0.5, 0.5]) == pytest.approx(0.5 * LN2, abs=1e-15)
    # unnormalised counts are normalised
    assert js_divergence([1.0, 1.0, 0.0], [0.0, 3.0, 3.0]) == pytest.approx(0.5 * LN2, abs=1e-15)
    with pytest.raises(InputError):
        js_divergence([0.0, 0.0], [1.0, 0.0])
    with pytest.raises(InputError):
        js_divergence([1.0, -0.1], [1.0, 0.0])


def test_jsd_symmetric_bounded_and_never_negative_on_random_samples() -> None:
    rng = np.random.default_rng(1234)
    for trial in range(300):
        n, m = int(rng.integers(1, 400)), int(rng.integers(1, 400))
        scale = float(rng.uniform(0.01, 8.0))
        a = rng.normal(rng.uniform(-3, 3), scale, n)
        b = rng.normal(rng.uniform(-3, 3), scale * rng.uniform(0.5, 2.0), m)
        if trial % 3 == 0:
            b = a[: max(1, n // 2)] + rng.normal(0, 1e-3, max(1, n // 2))  # nearly identical
        p, q = accel_histogram(a), accel_histogram(b)
        d_pq, d_qp = js_divergence(p, q), js_divergence(q, p)
        assert 0.0 <= d_pq <= LN2
        assert d_pq == pytest.approx(d_qp, abs=1e-15)
        assert d_pq == pytest.approx(max(js_reference(p, q), 0.0), abs=1e-12)


def test_accel_jsd_pools_executed_steps_of_matched_episodes() -> None:
    # accel[0] belongs to no step: only accel[1:] enters. Policy steps all at +2, expert at -2.
    pol = [make_episode(ego=i, n_steps=10, accel=np.r_[-2.0, np.full(10, 2.0)]) for i in (1, 2)]
    exp = [make_episode(ego=i, n_steps=10, accel=np.r_[2.0, np.full(10, -2.0)]) for i in (1, 2)]
    assert accel_jsd(pol, exp) == pytest.approx(LN2, abs=1e-12)
    assert accel_jsd(pol, pol) == 0.0
    # half of the policy's steps in the expert's bin: p = (1/2 at -2, 1/2 at +2), q = (1 at -2)
    # JSD = 1/2 [1/2 ln(2·½/(3/2)) + 1/2 ln 2] + 1/2 [ln(2/(3/2))] = 1/2 [½ ln(2/3) + ½ ln 2 + ln(4/3)]
    mixed = [make_episode(ego=1, n_steps=10, accel=np.r_[0.0, np.full(10, 2.0)]),
             make_episode(ego=2, n_steps=10, accel=np.r_[0.0, np.full(10, -2.0)])]
    hand = 0.5 * (0.5 * math.log(2 / 3) + 0.5 * LN2 + math.log(4 / 3))
    assert accel_jsd(mixed, exp) == pytest.approx(hand, abs=1e-15)
    with pytest.raises(InputError, match="no executed step"):
        accel_jsd([make_episode(ego=1, n_steps=0)], [make_episode(ego=1, n_steps=0)])


# -------------------------------------------------------------------------------- jerk, brake
def test_mean_abs_jerk_by_hand() -> None:
    # executed steps a = 0, 1, -1, -1 (accel[0] = 99 is ignored), dt 0.1:
    # |Δa| / dt = 10, 20, 0 -> mean 10; a constant episode -> 0; mean over episodes 5
    e1 = make_episode(ego=1, n_steps=4, accel=np.array([99.0, 0.0, 1.0, -1.0, -1.0]))
    e2 = make_episode(ego=2, n_steps=4, accel=np.full(5, 2.0))
    one_step = make_episode(ego=3, n_steps=1, accel=np.array([0.0, 5.0]))  # no jerk: left out
    assert mean_abs_jerk([e1]) == pytest.approx(10.0, abs=1e-9)
    assert mean_abs_jerk([e1, e2, one_step]) == pytest.approx(5.0, abs=1e-9)
    assert math.isnan(mean_abs_jerk([one_step]))


def test_hard_brake_rate_by_hand() -> None:
    # steps: -4, -3 (not strictly below -3), -2, -5 and 0, -3.5: 3 of 6 steps; accel[0] ignored
    e1 = make_episode(ego=1, n_steps=4, accel=np.array([-9.0, -4.0, -3.0, -2.0, -5.0]))
    e2 = make_episode(ego=2, n_steps=2, accel=np.array([-9.0, 0.0, -3.5]))
    assert hard_brake_rate([e1]) == 0.5
    assert hard_brake_rate([e1, e2]) == 0.5
    assert hard_brake_rate([e2]) == 0.5
    assert hard_brake_rate([e1], threshold=-4.5) == 0.25


# ------------------------------------------------------------------------------------ summary
def test_summarize_keys_types_and_json() -> None:
    expert = [make_episode(ego=i, n_steps=120, accel=np.r_[0.0, np.full(120, 0.5 * i)]) for i in range(1, 5)]
    policy = [make_episode(ego=1, n_steps=120, y0=3.0),
              make_episode(ego=2, n_steps=40, collided=True, ego_at_fault=True, accel=np.full(41, -4.0)),
              make_episode(ego=3, n_steps=120, scene_collision=True),
              make_episode(ego=4, n_steps=120, speed=9.0)]
    s = summarize(policy, expert)
    assert tuple(s.keys()) == SUMMARY_KEYS
    assert set(s.keys()) == {
        "success_rate", "travel_distance", "rmse_10s", "rmse_10s_survivors", "delta_v_avg", "accel_jsd",
        "ego_at_fault_collision_rate", "scene_collision_rate", "induced_collision_rate", "handover_episode_rate",
        "mean_handovers", "mean_abs_jerk", "hard_brake_rate", "n_episodes", "n_rmse_episodes"}
    for k, v in s.items():
        assert type(v) is (int if k.startswith("n_") else float), k
    json.loads(json.dumps(s))
    assert s["success_rate"] == 0.75
    assert s["ego_at_fault_collision_rate"] == 0.25
    assert s["scene_collision_rate"] == 0.5
    assert s["n_episodes"] == 4 and s["n_rmse_episodes"] == 4
    assert s["travel_distance"] == pytest.approx((120 + 40 + 120 + 108) / 4, abs=1e-9)
    assert s["hard_brake_rate"] == pytest.approx(40 / (3 * 120 + 40))
    # the expert against itself
    se = summarize(expert, expert)
    assert se["rmse_10s"] == 0.0 and se["accel_jsd"] == 0.0 and se["delta_v_avg"] == 0.0
    assert se["success_rate"] == 1.0
    with pytest.raises(InputError):
        summarize([], expert)
    with pytest.raises(InputError, match="no expert episode"):
        summarize(policy, expert[:2])


def test_aggregate_seeds_mean_and_two_sigma_by_hand() -> None:
    # success 0.6, 0.8: mean 0.7, population std 0.1 -> 2σ = 0.2 (ddof=1 would give 0.2828)
    # travel 1, 2, 3, 4 (4 seeds below): mean 2.5, std sqrt(1.25)
    two = aggregate_seeds([{"success_rate": 0.6, "n_episodes": 151}, {"success_rate": 0.8, "n_episodes": 151}])
    assert two["success_rate"]["mean"] == pytest.approx(0.7, abs=1e-15)
    assert two["success_rate"]["two_sigma"] == pytest.approx(0.2, abs=1e-15)
    assert two["success_rate"]["n_seeds"] == 2
    assert two["n_episodes"] == {"mean": 151.0, "two_sigma": 0.0, "n_seeds": 2}
    four = aggregate_seeds([{"travel_distance": float(v)} for v in (1, 2, 3, 4)])
    assert four["travel_distance"]["mean"] == 2.5
    assert four["travel_distance"]["two_sigma"] == pytest.approx(2.0 * math.sqrt(1.25), abs=1e-15)
    assert type(four["travel_distance"]["mean"]) is float and type(four["travel_distance"]["n_seeds"]) is int
    one = aggregate_seeds([{"rmse_10s": 3.0}])
    assert one["rmse_10s"] == {"mean": 3.0, "two_sigma": 0.0, "n_seeds": 1}
    with pytest.raises(InputError, match="different keys"):
        aggregate_seeds([{"a": 1.0}, {"b": 1.0}])
    with pytest.raises(InputError):
        aggregate_seeds([])


def test_aggregate_seeds_of_real_summaries_is_json() -> None:
    expert = [make_episode(ego=1, n_steps=120)]
    summaries = [summarize([make_episode(ego=1, n_steps=120, y0=float(k))], expert) for k in (1, 2, 3)]
    agg = aggregate_seeds(summaries)
    assert set(agg) == set(SUMMARY_KEYS)
    assert agg["rmse_10s"]["mean"] == pytest.approx(2.0, abs=1e-12)
    assert agg["rmse_10s"]["two_sigma"] == pytest.approx(2.0 * math.sqrt(2.0 / 3.0), abs=1e-12)
    json.loads(json.dumps(agg))


# ---------------------------------------------------------------------------------------- CSV
def test_csv_round_trip_is_bit_exact(tmp_path: Path) -> None:
    rng = np.random.default_rng(7)
    n = 37
    t = 0.1 * np.arange(n) + (0.1 + 0.2)  # non-representable decimals
    awkward = np.array([-0.0, 1e-300, 5e-324, 1.0 / 3.0, -2.0 / 7.0, 1e300, 0.1 + 0.2])
    eps = [
        EpisodeRecord(t=t, x=rng.normal(0, 1e3, n), y=rng.normal(0, 1e-3, n),
                      speed=np.r_[awkward, rng.uniform(0, 30, n - awkward.size)],
                      accel=rng.normal(0, 3, n), ego=11, recording=3, collided=True, ego_at_fault=True,
                      scene_collision=True, success_end=False, start_t=float(t[0]),
                      recording_end_t=float(t[-1]) + 1.0 / 3.0),
        make_episode(ego=12, n_steps=0, recording=3, success_end=True),
        make_episode(ego=11, n_steps=5, recording=4, scene_collision=True),  # same ego, other recording
    ]
    path = write_episodes_csv(tmp_path / "episodes.csv", eps)
    back = read_episodes_csv(path)
    assert len(back) == len(eps)
    for a, b in zip(eps, back):
        assert a == b
        for name in ("t", "x", "y", "speed", "accel"):
            assert getattr(a, name).tobytes() == getattr(b, name).tobytes()
        assert np.float64(a.recording_end_t).tobytes() == np.float64(b.recording_end_t).tobytes()
    assert np.signbit(back[0].speed[0])  # -0.0 survives
    # the rows: one per sample, documented columns
    rows = episodes_to_rows(eps)
    assert len(rows) == n + 1 + 6
    assert tuple(rows[0].keys()) == CSV_COLUMNS
    assert path.read_text(encoding="utf-8").splitlines()[0] == ",".join(CSV_COLUMNS)
    # a second write of what was read is byte-identical
    path2 = write_episodes_csv(tmp_path / "again.csv", back)
    assert path2.read_bytes() == path.read_bytes()


def test_record_equality_is_bit_exact() -> None:
    a = make_episode(ego=1)
    assert a == make_episode(ego=1)
    assert a != make_episode(ego=1, y0=1e-15)
    assert a != make_episode(ego=1, success_end=True)
    assert a != make_episode(ego=2)


def test_read_episodes_csv_rejects_other_files(tmp_path: Path) -> None:
    bad = tmp_path / "bad.csv"
    bad.write_text("a,b\n1,2\n", encoding="utf-8")
    with pytest.raises(InputError, match="header"):
        read_episodes_csv(bad)
    with pytest.raises(InputError, match="does not exist"):
        read_episodes_csv(tmp_path / "missing.csv")


def test_induced_collisions_and_handovers_come_from_the_steps_and_survive_the_csv(tmp_path: Path) -> None:
    from dataclasses import replace

    base = make_episode(ego=1, n_steps=3)
    steps = [{"t": t, "x": 0.0, "y": 0.0, "speed": 1.0, "accel": 0.0, "ego_collision": False, "ego_at_fault": False,
              "collision": k == 2, "ego": 1, "recording": 0, "induced_collision": k == 2, "handovers_total": min(k, 2)}
             for k, t in enumerate((0.0, 0.1, 0.2, 0.3))]
    got = EpisodeRecord.from_steps(steps, recording_end_t=10.0)
    assert got.induced_collision and got.scene_collision and got.handovers == 2
    plain = EpisodeRecord.from_steps([{k: v for k, v in d.items() if k not in ("induced_collision", "handovers_total")}
                                      for d in steps], recording_end_t=10.0)
    assert not plain.induced_collision and plain.handovers == 0
    eps = [replace(base, ego=1, induced_collision=True, handovers=3), replace(base, ego=2, handovers=1),
           replace(base, ego=3), replace(base, ego=4)]
    assert induced_collision_rate(eps) == 0.25
    assert handover_episode_rate(eps) == 0.5 and mean_handovers(eps) == 1.0
    write_episodes_csv(tmp_path / "e.csv", eps)
    assert read_episodes_csv(tmp_path / "e.csv") == eps
