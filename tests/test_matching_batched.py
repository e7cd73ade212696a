"""The matcher's batched searches give what a plain per-point search gives.

``Matcher._candidates_all`` scores every (point, lane segment) pair of a track in one vectorised pass,
through the grid index; ``Matcher._positions`` places many points on one edge at once. With them
FT 000-004 convert in 5.3-5.9 s of CPU, against 9.7-10.3 s with per-point loops. Here they are checked
against a brute-force reference written out point by point over *every* segment (no grid), on a
hand-made roundabout with junction passages: the same candidate states, costs and distances, the
same lanes and positions.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

import maps_factory as mf
from converters.geometry import wrap_angle
from converters.lanelet2 import read_lanelet_map
from converters.matching import Matcher
from converters.network import build_network
from converters.sumonet import read_sumo_net


@pytest.fixture(scope="session")
def matcher(tmp_path_factory: pytest.TempPathFactory) -> Matcher:
    tmp = tmp_path_factory.mktemp("batched")
    osm = mf.roundabout().write(tmp)
    net_path = tmp / "roundabout.net.xml"
    build_network(read_lanelet_map(osm), net_path)
    return Matcher(read_sumo_net(net_path))


def reference_candidates(m: Matcher, p: np.ndarray, psi: float, moving: bool) -> dict[int, tuple[float, float]]:
    """Per candidate state of one point: (emission cost, distance outside the lane), the lowest cost of
    its segments, from every segment of the network."""
    out: dict[int, tuple[float, float]] = {}
    for k in range(len(m.seg_a)):
        a, b = m.seg_a[k], m.seg_b[k]
        ab = b - a
        u = float(np.clip(np.dot(p - a, ab) / max(float(np.dot(ab, ab)), 1e-300), 0.0, 1.0))
        d = float(np.hypot(*(p - (a + u * ab))))
        half = m.seg_w[k] / 2
        outside = max(0.0, d - half)
        if outside > m.cfg.search_radius:
            continue
        cost = (outside / m.cfg.sigma_out) ** 2 + 0.05 * (d / max(half, 0.5)) ** 2
        if moving:
            cost += m.cfg.heading_weight * (1.0 - np.cos(wrap_angle(m.seg_heading[k] - psi)))
        st = int(m.seg_state[k])
        if st not in out or cost < out[st][0]:
            out[st] = (cost, outside)
    return out


def test_candidates_of_a_whole_track_match_a_point_by_point_search(matcher: Matcher) -> None:
    rng = np.random.default_rng(7)
    lo = np.minimum(matcher.seg_a, matcher.seg_b).min(axis=0) - 10.0
    hi = np.maximum(matcher.seg_a, matcher.seg_b).max(axis=0) + 10.0
    xy = rng.uniform(lo, hi, size=(400, 2))
    psi = rng.uniform(-np.pi, np.pi, size=400)
    moving = rng.random(400) < 0.7
    got = matcher._candidates_all(xy, psi, moving)
    assert len(got) == len(xy)
    n_empty = 0
    for i, (st, cost, outside) in enumerate(got):
        ref = reference_candidates(matcher, xy[i], psi[i], bool(moving[i]))
        assert sorted(ref) == list(st), i  # each state once, in state order
        n_empty += not ref
        for s, c, o in zip(st, cost, outside):
            assert c == pytest.approx(ref[int(s)][0], rel=1e-9, abs=1e-12)
            assert o == pytest.approx(ref[int(s)][1], rel=1e-9, abs=1e-12)
    assert 0 < n_empty < len(xy)  # points near lanes and points off the network both occur


@pytest.mark.integration
def test_candidates_of_points_off_the_network_are_empty(matcher: Matcher) -> None:
    far = np.array([[1e5, 1e5], [-1e5, 3.0]])
    for st, cost, outside in matcher._candidates_all(far, np.zeros(2), np.array([True, False])):
        assert len(st) == len(cost) == len(outside) == 0
    # a track whose points all lie in cells of the grid index, none near enough to a lane (a recording
    # of another scene): no candidates, not an error
    rng = np.random.default_rng(11)
    lo = np.minimum(matcher.seg_a, matcher.seg_b).min(axis=0) - 10.0
    hi = np.maximum(matcher.seg_a, matcher.seg_b).max(axis=0) + 10.0
    near_cells = []
    for p in rng.uniform(lo, hi, size=(2000, 2)):
        cell = tuple(np.floor((p - matcher.origin) / matcher.cfg.cell).astype(int))
        if cell in matcher.grid and not reference_candidates(matcher, p, 0.0, False):
            near_cells.append(p)
    assert len(near_cells) >= 3, "the map has no grid cell with points out of every lane's reach"
    pts = np.array(near_cells[:3])
    got = matcher._candidates_all(pts, np.zeros(3), np.ones(3, bool))
    assert [len(st) for st, _, _ in got] == [0, 0, 0]


def test_positions_of_many_points_match_one_at_a_time(matcher: Matcher) -> None:
    rng = np.random.default_rng(3)
    for edge, lanes in list(matcher.net.edges.items())[:6]:
        shape = lanes[0].shape
        pts = shape[rng.integers(0, len(shape), 25)] + rng.normal(0.0, 2.0, size=(25, 2))
        batched = matcher._positions(edge, pts)
        for p, (lane, pos) in zip(pts, batched):
            best = None
            for ln in lanes:  # reference: nearest lane, arc position of the nearest point, scaled to length
                seg = np.hypot(*np.diff(ln.shape, axis=0).T)
                dist, at = [], []
                for k in range(len(seg)):
                    a, b = ln.shape[k], ln.shape[k + 1]
                    u = float(np.clip(np.dot(p - a, b - a) / max(float(np.dot(b - a, b - a)), 1e-300), 0.0, 1.0))
                    dist.append(float(np.hypot(*(p - (a + u * (b - a))))))
                    at.append(seg[:k].sum() + u * seg[k])
                k = int(np.argmin(dist))
                if best is None or dist[k] < best[0]:
                    pos = at[k] * ln.length / max(seg.sum(), 1e-9)
                    best = (dist[k], ln.index, min(max(pos, 0.0), ln.length))
            assert lane == best[1] and pos == pytest.approx(best[2], abs=1e-9)
            one_lane, one_pos = matcher._position(edge, p)  # numpy may round a 1-row product differently
            assert one_lane == lane and one_pos == pytest.approx(pos, abs=1e-9)
