"""The compiled per-step kernels against the numpy computations they replace (random inputs)."""

from __future__ import annotations

import numpy as np
import pytest

from shail_sumo.features import kernels as K
from shail_sumo.features.safety import overlaps_one_to_many, overlaps_pairs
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
    """The numpy computation the kernel replaced (poses along the path, then the first touch)."""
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


def test_path_first_touch_equals_the_numpy_search() -> None:
    rng = np.random.default_rng(1)
    ahead = np.arange(0.0, 40.0, 0.5)
    found = 0
    for _ in range(300):
        p = _random_path(rng)
        m = int(rng.integers(1, 5))
        centres = np.column_stack([rng.uniform(-5, 60, m), rng.uniform(-20, 20, m), rng.uniform(-3, 3, m)])
        ol, ow = rng.uniform(3, 6, m), rng.uniform(1.5, 2.5, m)
        s0 = float(rng.uniform(0, p.length))
        skip = int(rng.integers(-1, m))
        expect = _first_touch_numpy(p, s0, ahead, 1.8, centres, ol, ow, skip)
        got = K.path_first_touch(p.s, p.x, p.y, p.heading, s0, ahead, 1.8, centres, np.cos(centres[:, 2]),
                                 np.sin(centres[:, 2]), ol, ow, skip, 0.3)
        assert got == expect
        found += expect[0] >= 0
    assert 30 < found < 270  # both outcomes exercised


def _boxes(rng: np.random.Generator, n: int, spread: float) -> tuple[np.ndarray, ...]:
    return (rng.uniform(-spread, spread, (n, 2)), rng.uniform(-np.pi, np.pi, n), rng.uniform(3, 6, n),
            rng.uniform(1.5, 2.5, n))


@pytest.mark.parametrize("seed", range(4))
def test_touch_pairs_never_misses_an_overlap(seed: int) -> None:
    rng = np.random.default_rng(10 + seed)
    counts = {"returned": 0, "overlapping": 0}
    for _ in range(400):
        n = int(rng.integers(0, 12))
        xy, h, length, width = _boxes(rng, n, 12.0)
        ego = (float(rng.uniform(-3, 3)), float(rng.uniform(-3, 3)), float(rng.uniform(-3, 3)), 4.5, 1.8)
        rows = np.flatnonzero(rng.random(n) < 0.3).astype(np.int64)
        ci, cj = K.touch_pairs(rows, *ego, xy, h, length, width, K.SCREEN_MARGIN)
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
        i, _ = K.touch_pairs(np.zeros(0, np.int64), *ego, xy, np.zeros(1), 4.0 * one, 2.0 * one, K.SCREEN_MARGIN)
        assert len(i) == expect


def test_gather_rows_and_has_neighbour_equal_numpy() -> None:
    rng = np.random.default_rng(3)
    table = rng.normal(size=(50, 7))
    ids = rng.integers(0, 1000, 50)
    track = rng.integers(0, 12, 50)
    hidden = rng.random(12) < 0.3
    out, out_ids = K.gather_rows(10, 40, track, hidden, table, ids)
    keep = ~hidden[track[10:40]]
    assert np.array_equal(out, table[10:40][keep]) and np.array_equal(out_ids, ids[10:40][keep])
    o = rng.uniform(-30, 30, (6, 3))
    d2 = (o[:, None, 0] - o[None, :, 0]) ** 2 + (o[:, None, 1] - o[None, :, 1]) ** 2
    np.fill_diagonal(d2, np.inf)
    for reach in (5.0, 20.0, 60.0):
        assert np.array_equal(K.has_neighbour(o, reach), (d2 < reach * reach).any(axis=1))


def test_predicted_contact_screens_the_numpy_test() -> None:
    rng = np.random.default_rng(4)
    ks = np.arange(1, 21)
    outcomes = set()
    for _ in range(300):
        m = int(rng.integers(1, 6))
        n_samples = rng.integers(5, 40, m)
        trk_start = np.concatenate([[0], np.cumsum(n_samples)[:-1]]).astype(np.int64)
        trk_x = rng.uniform(-40, 40, int(n_samples.sum()))
        trk_y = rng.uniform(-40, 40, int(n_samples.sum()))
        first = rng.integers(0, 5, m).astype(np.int64)
        frame = int(first.max())
        radius = rng.uniform(2.0, 3.5, m)
        px, py = rng.uniform(-10, 10, 20), rng.uniform(-10, 10, 20)
        rows_k = np.arange(m, dtype=np.int64)
        rows_xy = np.column_stack([trk_x[trk_start + frame - first], trk_y[trk_start + frame - first]])
        skip = rng.random(m) < 0.2
        # the numpy test of CoSimulation._check_handover (near prefilter, then centre distances)
        ex, ey, reach = 0.0, 0.0, 30.0
        near = (np.hypot(rows_xy[:, 0] - ex, rows_xy[:, 1] - ey) < reach) & ~skip
        kk = rows_k[near]
        idx = trk_start[kk, None] + np.minimum((frame - first[kk])[:, None] + ks[None, :], n_samples[kk, None] - 1)
        close = np.hypot(trk_x[idx] - px, trk_y[idx] - py) < (2.4 + radius[kk])[:, None]
        screen = K.predicted_contact(ex, ey, reach, px, py, 2.4, rows_xy, rows_k, skip, frame, first, trk_start,
                                     n_samples.astype(np.int64), trk_x, trk_y, radius, ks, 1e-3)
        if close.any():
            assert screen
        outcomes.add((bool(close.any()), bool(screen)))
    assert (True, True) in outcomes and (False, False) in outcomes


def test_path_xy_equals_numpy_poses() -> None:
    rng = np.random.default_rng(5)
    t = np.arange(1, 21) * 0.1
    for _ in range(100):
        p = _random_path(rng)
        s0, v = float(rng.uniform(0, p.length)), float(rng.uniform(0, 15))
        x, y = K.path_xy(p.s, p.x, p.y, s0, v, t)
        ex, ey, _ = p.poses(s0 + v * t)
        assert np.array_equal(x, ex) and np.array_equal(y, ey)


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
