"""The compiled per-step kernels against the numpy computations they replace (random inputs)."""

from __future__ import annotations

import math

import numpy as np
import pytest

from shail_sumo.features import kernels as K
from shail_sumo.features.safety import overlaps_one_to_many, overlaps_pairs
from shail_sumo.features.snapshot import trailing_mask
from shail_sumo.sim.path import RecordedPath


def _random_path(rng: np.random.Generator, n: int = 60) -> RecordedPath:
    steps = rng.uniform(0.0, 1.5, n)
    steps[rng.random(n) < 0.1] = 0.0  # standing still now and then
    h = np.cumsum(rng.normal(0.0, 0.05, n))
    x = np.cumsum(steps * np.cos(h))
    y = np.cumsum(steps * np.sin(h))
    return RecordedPath.from_samples(1, x, y, h, steps * 10.0)


def test_interp_is_numpys_interp_bit_for_bit() -> None:
    rng = np.random.default_rng(0)
    for _ in range(200):
        p = _random_path(rng)
        s = np.concatenate([rng.uniform(0.0, p.length, 50), p.s[:5], [0.0, p.length]])
        for fp in (p.x, p.y, p.heading):
            expect = np.interp(s, p.s, fp)
            got = np.array([K._interp(float(v), p.s, fp) for v in s])
            assert np.array_equal(got, expect)


def _first_touch_numpy(path: RecordedPath, s0: float, ahead: np.ndarray, width: float, o: np.ndarray,
                       ol: np.ndarray, ow: np.ndarray, skip: int, margin: float = 0.3) -> tuple[int, int, float]:
    """The numpy computation the kernel compiles (poses along the path, then the first touch)."""
    qx, qy, qh = path.poses(s0 + ahead)
    ow = ow.copy()
    if skip >= 0:
        ow[skip] = -1e9
    c, s = np.cos(o[:, 2]), np.sin(o[:, 2])
    dx = qx[None, :] - o[:, 0:1]
    dy = qy[None, :] - o[:, 1:2]
    u = np.abs(dx * c[:, None] + dy * s[:, None]) - 0.5 * ol[:, None]
    w = np.abs(-dx * s[:, None] + dy * c[:, None]) - 0.5 * ow[:, None]
    touch = np.hypot(np.maximum(u, 0.0), np.maximum(w, 0.0)) < 0.5 * width + margin
    if not touch.any():
        return -1, -1, 0.0
    first = np.where(touch.any(axis=1), touch.argmax(axis=1), touch.shape[1])
    m = int(np.argmin(first))
    return m, int(first[m]), float(qh[first[m]])


def _boxes(rng: np.random.Generator, n: int, spread: float) -> tuple[np.ndarray, ...]:
    return (rng.uniform(-spread, spread, (n, 2)), rng.uniform(-np.pi, np.pi, n), rng.uniform(3, 6, n),
            rng.uniform(1.5, 2.5, n))


def _ego(rng: np.random.Generator) -> tuple[float, float, float, float, float]:
    """An ego near the origin: x, y, heading, length, width."""
    return float(rng.uniform(-3, 3)), float(rng.uniform(-3, 3)), float(rng.uniform(-3, 3)), 4.5, 1.8


def _scene(rng: np.random.Generator, n_min: int, spread: float, p_row: float) -> tuple:
    """Up to 11 boxes, an ego among them and a random subset of them as the screen's extra rows."""
    n = int(rng.integers(n_min, 12))
    xy, h, length, width = _boxes(rng, n, spread)
    return n, xy, h, length, width, _ego(rng), np.flatnonzero(rng.random(n) < p_row).astype(np.int64)


@pytest.mark.parametrize("seed", range(4))
def test_touch_pairs_never_misses_an_overlap(seed: int) -> None:
    rng = np.random.default_rng(10 + seed)
    counts = {"returned": 0, "overlapping": 0}
    for _ in range(400):
        n, xy, h, length, width, ego, rows = _scene(rng, 0, 12.0, 0.3)
        ci, cj, pen = K.touch_pairs(rows, *ego, xy, h, length, width, K.SCREEN_MARGIN)
        got = set(zip(ci.tolist(), cj.tolist()))
        assert len(got) == len(ci) and all(a < b for a, b in got)  # no pair twice, i < j
        assert ci[cj == n].tolist() == sorted(ci[cj == n].tolist())  # ego pairs by ascending i
        assert all(b == n or a in rows or b in rows for a, b in got)  # only the ego's and rows' pairs
        hit = overlaps_one_to_many(ego[:2], ego[2], ego[3], ego[4], xy, h, length, width)
        want = {(int(k), n) for k in np.flatnonzero(hit)}
        i, j = overlaps_pairs(xy, h, length, width)
        want |= {(int(a), int(b)) for a, b in zip(i, j) if a in rows or b in rows}
        assert want <= got
        counts["returned"] += len(got)
        counts["overlapping"] += len(want)
    assert counts["overlapping"] > 20 and counts["returned"] >= counts["overlapping"]


def test_touch_pairs_sees_boxes_that_only_nearly_touch() -> None:
    ego = (0.0, 0.0, 0.0, 4.0, 2.0)
    one = np.ones(1)
    for gap, expect in ((1e-4, 1), (5e-3, 0)):  # SCREEN_MARGIN is 1e-3 m
        xy = np.array([[4.0 + gap, 0.0]])
        i, _, _ = K.touch_pairs(np.zeros(0, np.int64), *ego, xy, np.zeros(1), 4.0 * one, 2.0 * one, K.SCREEN_MARGIN)
        assert len(i) == expect


def test_gather_scene_and_has_neighbour_equal_numpy() -> None:
    rng = np.random.default_rng(3)
    table = rng.normal(size=(50, 7))
    ids = rng.integers(0, 1000, 50)
    track = rng.integers(0, 12, 50)
    hidden = rng.random(12) < 0.3
    extra, extra_ids = rng.normal(size=(3, 7)), rng.integers(0, 1000, 3)
    for more, more_ids in ((extra, extra_ids), (np.zeros((0, 7)), np.zeros(0, np.int64))):
        out, out_ids = K.gather_scene(10, 40, track, hidden, table, ids, more, more_ids)
        keep = ~hidden[track[10:40]]
        assert np.array_equal(out, np.concatenate([table[10:40][keep], more]))
        assert np.array_equal(out_ids, np.concatenate([ids[10:40][keep], more_ids]))
        assert np.array_equal(trailing_mask(len(out), len(more)), np.arange(len(out)) >= keep.sum())
    o = rng.uniform(-30, 30, (6, 3))
    d2 = (o[:, None, 0] - o[None, :, 0]) ** 2 + (o[:, None, 1] - o[None, :, 1]) ** 2
    np.fill_diagonal(d2, np.inf)
    for reach in (5.0, 20.0, 60.0):
        assert np.array_equal(K.has_neighbour(o, reach), (d2 < reach * reach).any(axis=1))


def test_touch_pairs_penetrations_and_the_decided_count_equal_the_exact_test() -> None:
    from shail_sumo.features.safety import PENETRATION_TOL, _min_penetration, _unit

    rng = np.random.default_rng(7)
    decided = undecided = 0
    for _ in range(400):
        n, xy, h, length, width, ego, rows = _scene(rng, 1, 8.0, 0.5)
        i, j, pen = K.touch_pairs(rows, *ego, xy, h, length, width, K.SCREEN_MARGIN)
        ax = np.vstack([xy, ego[:2]])
        ah = np.append(h, ego[2])
        half = 0.5 * np.column_stack([np.append(length, ego[3]), np.append(width, ego[4])])
        z = ax[:, 0] + 1j * ax[:, 1]
        exact = _min_penetration(z[j] - z[i], _unit(ah[i]), _unit(ah[j]), half[i], half[j])
        assert np.allclose(pen, exact, rtol=0.0, atol=1e-12)
        got = K.decided_other_overlaps(j, pen, n, PENETRATION_TOL, K.DECISION_BAND)
        if got < 0:  # the exact test decides: an ego pair may overlap (or a tie within rounding)
            assert (exact[j == n] > PENETRATION_TOL - K.DECISION_BAND).any()
            undecided += 1
        else:
            assert got == int(np.count_nonzero(exact[j < n] > PENETRATION_TOL))
            decided += got > 0
    assert decided > 20 and undecided > 20


def test_path_poses_equal_numpy_poses() -> None:
    rng = np.random.default_rng(5)
    t = np.arange(1, 21) * 0.1
    for _ in range(100):
        p = _random_path(rng)
        s0, v = float(rng.uniform(0, p.length)), float(rng.uniform(0, 15))
        got = K.path_poses(p.s, p.x, p.y, p.heading, s0, v, t)
        for a, b in zip(got, p.poses(s0 + v * t)):
            assert np.array_equal(a, b)


def test_pair_gap_and_fault_margin_decide_as_the_numpy_tests() -> None:
    from shail_sumo.features.safety import FAULT_TIE_TOL, PENETRATION_TOL, classify_fault, overlaps_one_to_many

    rng = np.random.default_rng(8)
    n = 3000
    a, b = rng.uniform(-4, 4, (n, 2)), rng.uniform(-4, 4, (n, 2))
    ah, bh = rng.uniform(-4, 4, n), rng.uniform(-4, 4, n)
    hit = np.array([overlaps_one_to_many(a[i], ah[i], 4.6, 1.9, b[i:i + 1], bh[i:i + 1], np.array([4.0]),
                                         np.array([1.7]))[0] for i in range(n)])
    gap = np.array([K._penetration(*a[i], ah[i], 4.6, 1.9, *b[i], bh[i], 4.0, 1.7) - PENETRATION_TOL
                    for i in range(n)])
    assert hit.any() and (~hit).any()
    assert np.array_equal(gap > 0, hit)
    fault = np.array([classify_fault(a[i], ah[i], 4.6, 1.9, b[i:i + 1], bh[i:i + 1], np.array([4.0]),
                                     np.array([1.7]))[0] for i in range(n)])
    margin = np.array([K.fault_margin(*a[i], ah[i], 4.6, 1.9, *b[i], bh[i], 4.0, 1.7, FAULT_TIE_TOL)
                       for i in range(n)])
    assert fault[hit].any() and (~fault[hit]).any()
    assert np.array_equal(margin > 0, ~fault)


def test_any_pair_may_touch_never_misses_an_overlap() -> None:
    rng = np.random.default_rng(6)
    seen = set()
    for _ in range(500):
        n = int(rng.integers(0, 10))
        xy, h, length, width = _boxes(rng, n, 15.0)
        overlap = len(overlaps_pairs(xy, h, length, width)[0]) > 0
        screen = K.any_pair_may_touch(xy, h, length, width, K.SCREEN_MARGIN)
        assert screen or not overlap
        seen.add((overlap, screen))
    assert (True, True) in seen and (False, False) in seen


def test_scene_contacts_is_the_gather_then_the_screen_and_the_count() -> None:
    from shail_sumo.features.observations import SHAIL_CONSTS, SHAIL_SIZE, shail_observation
    from shail_sumo.features.safety import PENETRATION_TOL
    from shail_sumo.features.snapshot import Snapshot

    rng = np.random.default_rng(11)
    seen = {"undecided": 0, "overlaps": 0, "short buffer": 0}
    for trial in range(200):
        n_rows, m = int(rng.integers(1, 12)), int(rng.integers(0, 3))
        xy, h, length, width = _boxes(rng, n_rows + m, 8.0)
        table = np.column_stack([xy, h, rng.uniform(0, 10, n_rows + m), length, width])
        ids = np.arange(n_rows + m, dtype=np.int64)
        track = np.arange(n_rows, dtype=np.int64)
        hidden = rng.random(n_rows) < 0.2
        ego = _ego(rng)
        v, w = float(rng.uniform(0, 15)), float(rng.uniform(-0.5, 0.5))
        buffer = np.zeros((int(rng.integers(0, 4)), 2), np.int64)  # sometimes too short for every pair
        obs = np.empty(SHAIL_SIZE if trial % 2 else 0, np.float32)  # with and without the observation
        got = K.scene_contacts(0, n_rows, track, hidden, table[:n_rows], ids[:n_rows], table[n_rows:].copy(),
                               ids[n_rows:].copy(), *ego, K.SCREEN_MARGIN, PENETRATION_TOL, K.DECISION_BAND, buffer,
                               v, w, SHAIL_CONSTS, obs)
        out, out_ids = K.gather_scene(0, n_rows, track, hidden, table[:n_rows], ids[:n_rows],
                                      table[n_rows:].copy(), ids[n_rows:].copy())
        assert np.array_equal(trailing_mask(len(out), m), np.arange(len(out)) >= len(out) - m)
        rows = np.arange(len(out) - m, len(out))
        i, j, pen = K.touch_pairs(rows, *ego, out[:, :2].copy(), out[:, 2].copy(), out[:, 4].copy(),
                                  out[:, 5].copy(), K.SCREEN_MARGIN)
        others = K.decided_other_overlaps(j, pen, len(out), PENETRATION_TOL, K.DECISION_BAND) if len(i) else 0
        for a, b in zip(got, (out, out_ids, len(i), others)):
            assert np.array_equal(a, b)
        kept = min(len(i), len(buffer))
        assert np.array_equal(buffer[:kept], np.column_stack([i, j])[:kept])
        if len(obs):
            snap = Snapshot(0.0, 0, np.array(ego[:2]), ego[2], v, w, 0.0, ego[3], ego[4], ids=out_ids,
                            xy=out[:, :2], heading=out[:, 2], speed=out[:, 3], length=out[:, 4], width=out[:, 5])
            assert np.array_equal(obs, shail_observation(snap))
        seen["undecided"] += others < 0
        seen["overlaps"] += others > 0
        seen["short buffer"] += len(i) > len(buffer)
    assert min(seen.values()) > 5, seen

def test_the_on_schedule_prediction_is_the_recorded_future() -> None:
    """An ego at its recorded place and speed (within the bands) is predicted exactly on its
    recorded schedule; one that lags is predicted behind it, never backwards nor past its path."""
    from shail_sumo.features.reactive import DV_BAND, LAG_BAND, predict_on_path

    rng = np.random.default_rng(3)
    hf = np.arange(0, 21)
    for _ in range(100):
        p = _random_path(rng)
        sched = np.maximum.accumulate(np.sort(rng.uniform(0.0, p.length, 21)))
        s_now = float(sched[0])
        pose, on = predict_on_path(p.s, p.x, p.y, p.heading, s_now + 0.5 * LAG_BAND, 3.0, s_now, 3.0 + 0.5 * DV_BAND,
                                   sched, hf, 0.1, LAG_BAND, DV_BAND)
        want = np.column_stack(p.poses(np.maximum(sched, s_now + 0.5 * LAG_BAND)))  # never behind where it is
        assert np.allclose(pose[1:], want[1:], atol=1e-9)
        s_lag = max(s_now - 5.0, 0.0)  # 5 m behind its schedule (less at the path's start)
        pose, on = predict_on_path(p.s, p.x, p.y, p.heading, s_lag, 3.0, s_now, 3.0, sched, hf, 0.1, LAG_BAND, DV_BAND)
        lag = max(s_now - s_lag - LAG_BAND, 0.0)
        s_pred = np.maximum.accumulate(np.clip(sched - lag, s_lag, p.length))
        assert np.allclose(pose[1:], np.column_stack(p.poses(s_pred))[1:], atol=1e-9)
        assert on[-1] == (s_pred[-1] < p.length - 1e-6)


def test_the_free_prediction_is_how_the_simulation_moves_a_handed_over_vehicle() -> None:
    from shail_sumo.features.reactive import free_speed, predict_free, schedule_step

    rng = np.random.default_rng(4)
    for _ in range(50):
        p = _random_path(rng)
        j0 = int(rng.integers(0, len(p.s_at_frame)))
        s, v = float(p.s_at_frame[j0]) * rng.uniform(0.5, 1.0), float(rng.uniform(0, 8))
        hf = np.arange(1, 21)
        pose, on = predict_free(p.s, p.x, p.y, p.heading, s, v, p.s_at_frame, p.speed_at_frame, j0, hf, 0.1)
        path = []
        for n in range(20):
            jj = j0 + n + 1
            cap = float(p.s_at_frame[jj]) if jj < len(p.s_at_frame) else math.inf
            s_new, v = schedule_step(s, v, free_speed(s, v, p.s_at_frame, p.speed_at_frame, 0.1), cap, 0.1)
            assert s_new <= max(cap, s) and s_new >= s  # never ahead of the schedule, never backwards
            s = s_new
            path.append(min(s, p.length))
        assert np.array_equal(pose, np.column_stack(p.poses(np.array(path))))  # bit for bit


def test_the_forward_search_finds_the_binary_searchs_segment_and_path_pose_is_recorded_path_pose() -> None:
    from shail_sumo.features.reactive import _walk, path_pose

    rng = np.random.default_rng(5)
    for _ in range(100):
        p = _random_path(rng)
        xs = np.sort(rng.uniform(-1.0, p.length + 1.0, 40))
        j = K._locate(float(xs[0]), p.s)
        for x in xs.tolist():
            j = _walk(j, x, p.s)
            assert j == K._locate(x, p.s)
            assert path_pose(p.s, p.x, p.y, p.heading, x) == p.pose(x)


def test_path_conflicts_see_leaders_and_crossers_but_not_followers() -> None:
    from shail_sumo.features.reactive import path_conflicts

    xs = np.linspace(0.0, 100.0, 201)
    p = RecordedPath.from_samples(1, xs, np.zeros_like(xs), np.zeros_like(xs), np.full_like(xs, 10.0))
    ahead = np.arange(0.0, 40.0, 0.5)
    ht = np.arange(0, 11) * 0.2
    n_h = len(ht)

    def other(x0: float, y0: float, h: float, v: float) -> np.ndarray:
        t = ht
        return np.stack([np.column_stack([x0 + v * t * math.cos(h), y0 + v * t * math.sin(h), np.full(n_h, h)])])

    # row 0: the vehicle itself; a leader 20 m ahead, a follower 10 m behind, a crosser arriving at x=30
    me = other(10.0, 0.0, 0.0, 5.0)
    lead = other(30.0, 0.0, 0.0, 3.0)
    follow = other(0.0, 0.0, 0.0, 8.0)
    cross = other(30.0, -12.0, math.pi / 2, 8.0)  # reaches the path at t = 1.5 s
    o_pose = np.concatenate([me, lead, follow, cross])
    ok = np.ones((4, n_h), bool)
    speed = np.array([[5.0] * n_h, [3.0] * n_h, [8.0] * n_h, [8.0] * n_h])
    size = np.full(4, 4.5), np.full(4, 1.8)
    out = path_conflicts(p.s, p.x, p.y, p.heading, 10.0, 5.0, 4.5, 1.8, ahead, o_pose, ok, speed, *size, ht, 0, 0.3,
                         0.0, 0.5, True)
    assert math.isinf(out[0, 0]) and math.isinf(out[2, 0])  # itself, the follower
    assert 14.0 < out[1, 0] < 16.0 and out[1, 1] == pytest.approx(3.0)  # the leader: bumper gap, its speed
    assert out[3, 0] < 20.0 and out[3, 1] == pytest.approx(0.0, abs=1e-6)  # the crosser binds; no speed along
    far = other(30.0, -30.0, math.pi / 2, 8.0)  # reaches the path after 3.5 s: beyond the horizon
    out = path_conflicts(p.s, p.x, p.y, p.heading, 10.0, 5.0, 4.5, 1.8, ahead, np.concatenate([me, far]), ok[:2],
                         speed[:2], size[0][:2], size[1][:2], ht, 0, 0.3, 0.0, 0.5, True)
    assert math.isinf(out[1, 0])
    fast = path_conflicts(p.s, p.x, p.y, p.heading, 24.0, 12.0, 4.5, 1.8, ahead, np.concatenate([me, cross]), ok[:2],
                          speed[:2], size[0][:2], size[1][:2], ht, 0, 0.3, 0.0, 0.5, True)
    assert math.isinf(fast[1, 0])  # 6 m before the crossing at 12 m/s: it passes first
    minor = path_conflicts(p.s, p.x, p.y, p.heading, 24.0, 12.0, 4.5, 1.8, ahead, np.concatenate([me, cross]), ok[:2],
                           speed[:2], size[0][:2], size[1][:2], ht, 0, 0.3, 0.0, 0.5, False)
    assert np.isfinite(minor[1, 0])  # on a minor link it yields
    from shail_sumo.features.reactive import _centre_boxes, _path_conflicts

    pair = np.concatenate([me, cross])
    for may_pass, passed in ((True, True), (False, False)):  # only passing first makes the right of way count
        res, was_passed = _path_conflicts(p.s, p.x, p.y, p.heading, 24.0, 12.0, 4.5, 1.8, ahead, pair, ok[:2],
                                          speed[:2], size[0][:2], size[1][:2], _centre_boxes(pair, ok[:2]), ht, 0,
                                          0.3, 0.0, 0.5, may_pass)
        assert was_passed == passed and np.array_equal(res, fast if may_pass else minor)
    res, was_passed = _path_conflicts(p.s, p.x, p.y, p.heading, 10.0, 5.0, 4.5, 1.8, ahead, o_pose, ok, speed, *size,
                                      _centre_boxes(o_pose, ok), ht, 0, 0.3, 0.0, 0.5, True)
    assert not was_passed  # the crosser binds: the same with or without the right of way
