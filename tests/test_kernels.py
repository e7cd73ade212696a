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
    from shail_sumo.features.safety import FAULT_TIE_TOL, PENETRATION_TOL, classify_fault
    from shail_sumo.sim.cosim import _overlap_paired

    rng = np.random.default_rng(8)
    n = 3000
    a, b = rng.uniform(-4, 4, (n, 2)), rng.uniform(-4, 4, (n, 2))
    ah, bh = rng.uniform(-4, 4, n), rng.uniform(-4, 4, n)
    hit = _overlap_paired(a[:, 0], a[:, 1], ah, 4.6, 1.9, b[:, 0], b[:, 1], bh, 4.0, 1.7)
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


def test_handover_contacts_equal_the_numpy_test() -> None:
    """The vehicles the kernel hands over (status 1), or defers (3) to the numpy test which then
    hands them over, are exactly those the numpy test hands over."""
    from shail_sumo.features.safety import FAULT_TIE_TOL, PENETRATION_TOL
    from shail_sumo.sim.cosim import unprovoked_contact

    rng = np.random.default_rng(4)
    ks = np.arange(1, 21)
    handed = seen = 0
    for _ in range(400):
        m = int(rng.integers(1, 6))
        n_samples = rng.integers(5, 40, m)
        trk_start = np.concatenate([[0], np.cumsum(n_samples)[:-1]]).astype(np.int64)
        # vehicles drive straight lines through the area around the ego
        trk_x = np.concatenate([rng.uniform(-20, 20) + np.arange(c) * rng.uniform(-1.5, 1.5) for c in n_samples])
        trk_y = np.concatenate([rng.uniform(-20, 20) + np.arange(c) * rng.uniform(-1.5, 1.5) for c in n_samples])
        trk_h = rng.uniform(-np.pi, np.pi, int(n_samples.sum()))
        first = rng.integers(0, 5, m).astype(np.int64)
        frame = int(first.max())
        length, width = rng.uniform(3.5, 5.5, m), rng.uniform(1.6, 2.2, m)
        px, py = np.linspace(0, rng.uniform(-15, 15), 20), np.linspace(0, rng.uniform(-15, 15), 20)
        ph = np.full(20, float(rng.uniform(-np.pi, np.pi)))
        at = trk_start + np.minimum(frame - first, n_samples - 1)
        rows_xy = np.column_stack([trk_x[at], trk_y[at]])
        skip = rng.random(m) < 0.2
        tracks = (first, trk_start, n_samples.astype(np.int64), trk_x, trk_y, trk_h, length, width, ks)
        found = K.handover_contacts(0.0, 0.0, 30.0, px, py, ph, 4.5, 1.8, rows_xy, np.arange(m), skip, frame,
                                    *tracks, PENETRATION_TOL, FAULT_TIE_TOL, K.DECISION_BAND)
        kk, status = found[:, 0], found[:, 1]

        def numpy_test(k: int) -> bool:
            return unprovoked_contact(0.0, 0.0, 30.0, px, py, ph, 4.5, 1.8, rows_xy[k], k, frame, *tracks)

        got = [int(k) for k, st in zip(kk, status) if st == 1 or (st == 3 and numpy_test(int(k)))]
        assert got == [k for k in range(m) if not skip[k] and numpy_test(k)]
        handed += len(got)
        seen += m
    assert 20 < handed < seen // 2


def test_handover_on_path_is_the_prediction_then_the_contacts() -> None:
    """The simulator's one-call check equals the ego's path prediction followed by the kernel on
    the frame's rows."""
    from shail_sumo.features.safety import FAULT_TIE_TOL, PENETRATION_TOL

    rng = np.random.default_rng(14)
    ks = np.arange(1, 21)
    kt = ks * 0.1
    found_any = 0
    for _ in range(200):
        ego = _random_path(rng)
        s0, v = float(rng.uniform(0, ego.length)), float(rng.uniform(0, 15))
        ex, ey, _ = ego.pose(s0)
        m = int(rng.integers(1, 8))
        n_samples = rng.integers(5, 40, m)
        trk_start = np.concatenate([[0], np.cumsum(n_samples)[:-1]]).astype(np.int64)
        trk_x = np.concatenate([ex + rng.uniform(-8, 8) + np.arange(c) * rng.uniform(-1.5, 1.5) for c in n_samples])
        trk_y = np.concatenate([ey + rng.uniform(-8, 8) + np.arange(c) * rng.uniform(-1.5, 1.5) for c in n_samples])
        trk_h = rng.uniform(-np.pi, np.pi, int(n_samples.sum()))
        first = rng.integers(0, 5, m).astype(np.int64)
        frame = int(first.max())
        at = trk_start + np.minimum(frame - first, n_samples - 1)
        row_xy = np.column_stack([trk_x[at], trk_y[at]])
        row_track = np.arange(m, dtype=np.int64)
        start, stop = sorted(int(x) for x in rng.integers(0, m + 1, 2))
        skip = rng.random(m) < 0.2
        tracks = (first, trk_start, n_samples.astype(np.int64), trk_x, trk_y, trk_h, rng.uniform(3.5, 5.5, m),
                  rng.uniform(1.6, 2.2, m), ks, PENETRATION_TOL, FAULT_TIE_TOL, K.DECISION_BAND)
        px, py, ph = K.path_poses(ego.s, ego.x, ego.y, ego.heading, s0, v, kt)
        expect = K.handover_contacts(ex, ey, 40.0, px, py, ph, 4.5, 1.8, row_xy[start:stop].copy(),
                                     row_track[start:stop].copy(), skip, frame, *tracks)
        got = K.handover_on_path(ex, ey, 40.0, ego.s, ego.x, ego.y, ego.heading, s0, v, kt, 4.5, 1.8, start, stop,
                                 row_xy, row_track, skip, frame, *tracks)
        assert np.array_equal(got, expect)
        found_any += len(expect) > 0
    assert 10 < found_any < 190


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


def test_reactive_leaders_equal_the_per_vehicle_computation() -> None:
    """The handed-over cars' look-ahead on flat path arrays equals the per-path computation
    (recorded speed at the place, free-road speed, first touch along the path) it replaced."""
    rng = np.random.default_rng(9)
    ahead = np.arange(0.0, 40.0, 0.5)
    leaders = 0
    for _ in range(200):
        m = int(rng.integers(1, 5))
        paths = [_random_path(rng) for _ in range(m)]
        s = np.array([float(rng.uniform(0, p.length)) for p in paths])
        poses = [p.pose(si) for p, si in zip(paths, s)]
        ego = (float(rng.uniform(-5, 40)), float(rng.uniform(-10, 10)), float(rng.uniform(-3, 3)))
        table = np.array([(*ego, float(rng.uniform(0, 10)), 4.5, 1.8)]
                         + [(*q, float(rng.uniform(0, 12)), 4.2, 1.8) for q in poses])
        c, sn = np.cos(table[:, 2]), np.sin(table[:, 2])
        n_pts = np.array([len(p.s) for p in paths], np.int64)
        n_fr = np.array([len(p.s_at_frame) for p in paths], np.int64)
        offsets = np.stack([np.cumsum(n_pts) - n_pts, n_pts, np.cumsum(n_fr) - n_fr, n_fr]).astype(np.int64)
        cat = np.concatenate
        points = np.vstack([cat([p.s for p in paths]), cat([p.x for p in paths]), cat([p.y for p in paths]),
                            cat([p.heading for p in paths])])
        frames = np.vstack([cat([p.s_at_frame for p in paths]), cat([p.speed_at_frame for p in paths])])
        got = K.reactive_leaders(table, s, ahead, 40.0, 0.1, offsets, points, frames, 0.3)
        v_max = float(table[:, 3].max())
        near = K.has_neighbour(table, min(40.0, v_max ** 2 / 5.0 + 15.0) + 10.0)
        for n, p in enumerate(paths):
            v = table[n + 1, 3]
            v_free = max(p.recorded_speed_at(float(s[n])), 0.5)
            v_road = min(v_free, v + 3.0 * 0.1) if v_free > v else max(v_free, v - 2.5 * 0.1)
            gap, lead_v = np.inf, 0.0
            if near[n + 1]:
                k, i, qh = K.path_first_touch(p.s, p.x, p.y, p.heading, float(s[n]), ahead, 1.8, table, c, sn,
                                              table[:, 4], table[:, 5], n + 1, 0.3)
                if k >= 0:
                    gap = float(ahead[i]) - 0.5 * 4.2
                    lead_v = max(0.0, float(table[k, 3]) * math.cos(float(table[k, 2]) - qh))
                    leaders += 1
            assert tuple(got[n]) == (v_free, v_road, gap, lead_v)
    assert leaders > 20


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