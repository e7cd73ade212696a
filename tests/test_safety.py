"""Tests of ``shail_sumo.features.safety``: oriented-rectangle collisions, pairs, fault, report.

Hand-placed rectangles pin down the edge cases (touching is no collision, 1 cm is, rotations
that fool axis-aligned boxes); a slow exact reference (Sutherland-Hodgman clipping of one
rectangle by the other, then the shoelace area) checks the vectorised separating-axis test on
thousands of seeded random pairs and scenes.
"""

from __future__ import annotations

import dataclasses
import json
import math
from collections.abc import Sequence

import numpy as np
import pytest

from shail_sumo.features.safety import (
    FAULT_TIE_TOL,
    PENETRATION_TOL,
    CollisionReport,
    box_corners,
    classify_fault,
    collision_report,
    collision_report_on_pairs,
    front_depths,
    overlaps_one_to_many,
    overlaps_pairs,
)
from shail_sumo.features.snapshot import Snapshot

Pose = tuple[float, float, float, float, float]  # x, y, heading, length, width
Point = tuple[float, float]

CAR_L, CAR_W = 4.5, 1.8
REF_AREA_EPS = 1e-10  # m²: the reference's "positive intersection area"


# --------------------------------------------------------------------------- slow exact reference


def ref_rect(pose: Pose) -> list[Point]:
    """Counter-clockwise corners of a rectangle, written independently of ``box_corners``."""
    x, y, h, length, width = pose
    c, s = math.cos(h), math.sin(h)
    hl, hw = length / 2, width / 2
    local = [(hl, hw), (-hl, hw), (-hl, -hw), (hl, -hw)]
    return [(x + a * c - b * s, y + a * s + b * c) for a, b in local]


def ref_clip(subject: Sequence[Point], clipper: Sequence[Point]) -> list[Point]:
    """Sutherland-Hodgman: ``subject`` polygon clipped by the convex, counter-clockwise ``clipper``."""
    out = list(subject)
    for k in range(len(clipper)):
        if not out:
            break
        (ax, ay), (bx, by) = clipper[k], clipper[(k + 1) % len(clipper)]

        def side(p: Point) -> float:
            return (bx - ax) * (p[1] - ay) - (by - ay) * (p[0] - ax)  # >= 0: inside (left of edge)

        src, out = out, []
        for idx, p in enumerate(src):
            q = src[(idx + 1) % len(src)]
            sp, sq = side(p), side(q)
            if sp >= 0:
                out.append(p)
            if (sp >= 0) != (sq >= 0):
                t = sp / (sp - sq)
                out.append((p[0] + t * (q[0] - p[0]), p[1] + t * (q[1] - p[1])))
    return out


def ref_area(poly: Sequence[Point]) -> float:
    rolled = [*poly[1:], *poly[:1]]
    return 0.5 * abs(sum(p[0] * q[1] - q[0] * p[1] for p, q in zip(poly, rolled, strict=True)))


def ref_overlap(a: Pose, b: Pose) -> bool:
    """Exact: the two rectangles' intersection has positive area."""
    return ref_area(ref_clip(ref_rect(a), ref_rect(b))) > REF_AREA_EPS


# --------------------------------------------------------------------------- helpers


def overlap(a: Pose, b: Pose) -> bool:
    """``a`` as the ego against the single other ``b``, through the public API."""
    res = overlaps_one_to_many((a[0], a[1]), a[2], a[3], a[4], [(b[0], b[1])], [b[2]], [b[3]], [b[4]])
    assert res.shape == (1,) and res.dtype == bool
    return bool(res[0])


def both_ways(a: Pose, b: Pose) -> bool:
    """Overlap must be symmetric and agree with the reference on every hand-placed case."""
    ab, ba = overlap(a, b), overlap(b, a)
    assert ab == ba
    assert ab == ref_overlap(a, b) == ref_overlap(b, a)
    return ab


def ego_at_fault(ego: Pose, other: Pose) -> bool:
    res = classify_fault(ego[:2], ego[2], ego[3], ego[4], [other[:2]], [other[2]], [other[3]], [other[4]])
    assert res.shape == (1,) and res.dtype == bool
    return bool(res[0])


def depths(ego: Pose, other: Pose) -> tuple[float, float]:
    """``front_depths`` for one other: (ego's front in other, other's front in ego)."""
    o_xy, o_h, o_l, o_w = [other[:2]], [other[2]], [other[3]], [other[4]]
    d_ego, d_other = front_depths(ego[:2], ego[2], ego[3], ego[4], o_xy, o_h, o_l, o_w)
    return float(d_ego[0]), float(d_other[0])


def make_snapshot(ego: Pose, others: Sequence[Pose], ids: Sequence[int] | None = None) -> Snapshot:
    n = len(others)
    arr = np.asarray(others, dtype=float).reshape(n, 5)
    return Snapshot(
        t=0.0,
        ego_id=-1,
        ego_xy=np.array([ego[0], ego[1]]),
        ego_heading=ego[2],
        ego_speed=5.0,
        ego_yaw_rate=0.0,
        ego_accel=0.0,
        ego_length=ego[3],
        ego_width=ego[4],
        ids=np.asarray(ids if ids is not None else range(100, 100 + n), dtype=np.int64),
        xy=arr[:, :2].copy(),
        heading=arr[:, 2].copy(),
        speed=np.full(n, 5.0),
        length=arr[:, 3].copy(),
        width=arr[:, 4].copy(),
        reactive=np.zeros(n, bool),
    )


def aabb_overlap(a: Pose, b: Pose) -> bool:
    ca, cb = box_corners([a[:2]], a[2], a[3], a[4])[0], box_corners([b[:2]], b[2], b[3], b[4])[0]
    return bool(np.all(ca.min(0) < cb.max(0)) and np.all(cb.min(0) < ca.max(0)))


def random_pose(rng: np.random.Generator, spread: float) -> Pose:
    heading = rng.uniform(-math.pi, math.pi)
    if rng.random() < 0.25:  # exactly parallel / perpendicular edges are a special case for the SAT
        heading = rng.integers(-2, 3) * math.pi / 2
    return (
        float(rng.uniform(-spread, spread)),
        float(rng.uniform(-spread, spread)),
        float(heading),
        float(rng.uniform(2.5, 12.0)),
        float(rng.uniform(0.8, 2.6)),
    )


def rigid(pose: Pose, angle: float, shift: Point) -> Pose:
    """``pose`` rotated by ``angle`` about the origin, then shifted."""
    x, y, h, length, width = pose
    c, s = math.cos(angle), math.sin(angle)
    return (c * x - s * y + shift[0], s * x + c * y + shift[1], h + angle, length, width)


# --------------------------------------------------------------------------- reference sanity


def test_reference_itself() -> None:
    unit = (0.0, 0.0, 0.0, 2.0, 2.0)
    assert ref_area(ref_clip(ref_rect(unit), ref_rect(unit))) == pytest.approx(4.0)
    assert ref_area(ref_clip(ref_rect(unit), ref_rect((1.0, 1.0, 0.0, 2.0, 2.0)))) == pytest.approx(1.0)
    assert ref_area(ref_clip(ref_rect(unit), ref_rect((5.0, 0.0, 0.0, 2.0, 2.0)))) == 0.0
    # 45° square over the unit one: the overlap is an octagon of area 8(√2 - 1).
    diamond = (0.0, 0.0, math.pi / 4, 2.0, 2.0)
    assert ref_area(ref_clip(ref_rect(unit), ref_rect(diamond))) == pytest.approx(8 * (math.sqrt(2) - 1))


# --------------------------------------------------------------------------- box_corners


def test_box_corners_layout_and_orientation() -> None:
    c = box_corners([(1.0, 2.0), (0.0, 0.0)], [0.0, math.pi / 2], [4.0, 4.0], [2.0, 2.0])
    assert c.shape == (2, 4, 2)
    # front-left, rear-left, rear-right, front-right
    np.testing.assert_allclose(c[0], [(3, 3), (-1, 3), (-1, 1), (3, 1)], atol=1e-12)
    np.testing.assert_allclose(c[1], [(-1, 2), (-1, -2), (1, -2), (1, 2)], atol=1e-12)
    rng = np.random.default_rng(3)
    poses = [random_pose(rng, 50.0) for _ in range(50)]
    arr = np.array(poses)
    got = box_corners(arr[:, :2], arr[:, 2], arr[:, 3], arr[:, 4])
    np.testing.assert_allclose(got, np.array([ref_rect(p) for p in poses]), atol=1e-9)
    x, y = got[..., 0], got[..., 1]
    signed_area = 0.5 * np.sum(x * np.roll(y, -1, axis=1) - np.roll(x, -1, axis=1) * y, axis=1)
    np.testing.assert_allclose(signed_area, arr[:, 3] * arr[:, 4])  # counter-clockwise


def test_box_corners_broadcasts_scalars() -> None:
    c = box_corners(np.zeros((3, 2)), 0.0, 4.0, 2.0)
    assert c.shape == (3, 4, 2)
    np.testing.assert_allclose(c[2], [(2, 1), (-2, 1), (-2, -1), (2, -1)])


# --------------------------------------------------------------------------- hand-placed overlaps


A: Pose = (0.0, 0.0, 0.0, CAR_L, CAR_W)


def test_separated() -> None:
    assert not both_ways(A, (10.0, 0.0, 0.0, CAR_L, CAR_W))
    assert not both_ways(A, (0.0, 3.0, 0.3, CAR_L, CAR_W))
    assert not both_ways(A, (CAR_L + 0.01, 0.0, 0.0, CAR_L, CAR_W))  # 1 cm gap nose to tail


def test_touching_edge_to_edge_is_no_collision() -> None:
    assert not both_ways(A, (CAR_L, 0.0, 0.0, CAR_L, CAR_W))  # nose to tail
    assert not both_ways(A, (0.0, CAR_W, 0.0, CAR_L, CAR_W))  # side by side
    assert not both_ways(A, (1.3, -CAR_W, math.pi, CAR_L, CAR_W))  # opposite directions, sides touch
    assert not both_ways(A, (CAR_L / 2 + 1.0, 0.4, math.pi / 2, 4.0, 2.0))  # crossing car's side on my nose
    # Touching along a rotated edge: the offset is rounded, only the tolerance keeps it "touching".
    h = 0.523
    rotated = (0.0, 0.0, h, CAR_L, CAR_W)
    touching = (CAR_L * math.cos(h), CAR_L * math.sin(h), h, CAR_L, CAR_W)
    assert not both_ways(rotated, touching)


def test_touching_corner_to_corner_is_no_collision() -> None:
    assert not both_ways(A, (CAR_L, CAR_W, 0.0, CAR_L, CAR_W))
    assert not both_ways(A, (-CAR_L, -CAR_W, math.pi, CAR_L, CAR_W))
    # The corner of a 45° square exactly on my front edge: touching, not overlapping.
    half_diag = math.sqrt(2.0)  # of a 2 x 2 square
    assert not overlap(A, (CAR_L / 2 + half_diag, 0.0, math.pi / 4, 2.0, 2.0))
    assert overlap(A, (CAR_L / 2 + half_diag - 0.01, 0.0, math.pi / 4, 2.0, 2.0))


def test_overlapping_by_one_centimetre() -> None:
    assert both_ways(A, (CAR_L - 0.01, 0.0, 0.0, CAR_L, CAR_W))  # rear-end
    assert both_ways(A, (0.0, CAR_W - 0.01, 0.0, CAR_L, CAR_W))  # side-swipe
    assert both_ways(A, (CAR_L - 0.01, CAR_W - 0.01, 0.0, CAR_L, CAR_W))  # corners
    assert both_ways(A, (CAR_L / 2 + 1.0 - 0.01, 0.4, math.pi / 2, 4.0, 2.0))  # T-bone


def test_penetration_tolerance_is_one_micrometre() -> None:
    assert PENETRATION_TOL == 1e-6
    assert not overlap(A, (CAR_L - 1e-7, 0.0, 0.0, CAR_L, CAR_W))
    assert not overlap(A, (CAR_L - 0.9e-6, 0.0, 0.0, CAR_L, CAR_W))
    assert overlap(A, (CAR_L - 1e-5, 0.0, 0.0, CAR_L, CAR_W))
    stricter = overlaps_one_to_many(
        (0, 0), 0.0, CAR_L, CAR_W, [(CAR_L - 1e-5, 0.0)], 0.0, CAR_L, CAR_W, tol=1e-4
    )
    assert stricter.tolist() == [False]


def test_fully_contained() -> None:
    bus = (0.0, 0.0, 0.2, 12.0, 2.6)
    bike = (1.0, 0.3, 1.0, 1.8, 0.6)
    assert both_ways(bus, bike)
    assert both_ways(bike, bus)


def test_identical_pose() -> None:
    assert both_ways(A, A)
    p = (3.0, -7.0, 2.1, 5.0, 2.0)
    assert both_ways(p, p)


def test_rotated_45_aabbs_overlap_but_boxes_do_not() -> None:
    a = (0.0, 0.0, math.pi / 4, 2.0, 2.0)  # diamond |x| + |y| <= √2
    b = (1.5, 1.5, math.pi / 4, 2.0, 2.0)  # parallel diamond, a 0.17 m wide gap between them
    assert aabb_overlap(a, b)
    assert not both_ways(a, b)
    assert both_ways(a, (1.2, 1.2, math.pi / 4, 2.0, 2.0))


def test_rotated_boxes_overlap_where_unrotated_ones_do_not() -> None:
    a = (0.0, 0.0, 0.0, 4.0, 2.0)
    assert not both_ways(a, (0.0, 2.5, 0.0, 4.0, 2.0))
    assert both_ways(a, (0.0, 2.5, math.pi / 2, 4.0, 2.0))
    assert not both_ways(a, (0.0, 2.2, 0.0, 4.0, 2.0))
    assert both_ways(a, (0.0, 2.2, math.pi / 4, 4.0, 2.0))


def test_only_the_other_boxs_axis_separates() -> None:
    # The axes of the square at the origin overlap; only the 45° square's own diagonal axis separates.
    a = (0.0, 0.0, 0.0, 2.0, 2.0)
    b = (1.8, 1.8, math.pi / 4, 2.0, 2.0)
    assert aabb_overlap(a, b)
    assert not both_ways(a, b)
    assert both_ways(a, (1.6, 1.6, math.pi / 4, 2.0, 2.0))


def test_one_to_many_shapes_and_empty() -> None:
    assert overlaps_one_to_many((0, 0), 0.0, 4.0, 2.0, np.zeros((0, 2)), [], [], []).shape == (0,)
    res = overlaps_one_to_many(
        (0, 0), 0.0, 4.0, 2.0, [(0.0, 0.0), (50.0, 0.0), (3.9, 0.0), (4.0, 0.0)], 0.0, 4.0, 2.0
    )
    assert res.tolist() == [True, False, True, False]


# --------------------------------------------------------------------------- random vs reference


def test_random_pairs_match_exact_reference() -> None:
    rng = np.random.default_rng(20240611)
    n_overlap = 0
    for _ in range(2000):
        a, b = random_pose(rng, 1.0), random_pose(rng, 1.0)
        b = (a[0] + rng.uniform(-8, 8), a[1] + rng.uniform(-5, 5), *b[2:])
        expected = ref_overlap(a, b)
        assert overlap(a, b) == expected, (a, b)
        assert overlap(b, a) == expected, (a, b)
        n_overlap += expected
    assert 500 < n_overlap < 1500  # both outcomes well represented


def test_one_ego_against_many_in_one_call_matches_reference() -> None:
    rng = np.random.default_rng(7)
    ego = (0.3, -0.2, 0.7, CAR_L, CAR_W)
    others = [random_pose(rng, 7.0) for _ in range(2000)]
    arr = np.array(others)
    got = overlaps_one_to_many(ego[:2], ego[2], ego[3], ego[4], arr[:, :2], arr[:, 2], arr[:, 3], arr[:, 4])
    expected = np.array([ref_overlap(ego, o) for o in others])
    np.testing.assert_array_equal(got, expected)
    assert 300 < expected.sum() < 1700


def test_overlap_is_invariant_under_rigid_motion() -> None:
    rng = np.random.default_rng(11)
    for _ in range(300):
        a, b = random_pose(rng, 4.0), random_pose(rng, 4.0)
        angle, shift = rng.uniform(-math.pi, math.pi), (rng.uniform(-1e3, 1e3), rng.uniform(-1e3, 1e3))
        if abs(ref_area(ref_clip(ref_rect(a), ref_rect(b)))) < 1e-6 and ref_overlap(a, b):
            continue  # grazing contact: rounding after moving may decide either way
        assert overlap(rigid(a, angle, shift), rigid(b, angle, shift)) == overlap(a, b)


# --------------------------------------------------------------------------- pairs


def brute_pairs(poses: Sequence[Pose]) -> list[tuple[int, int]]:
    n = len(poses)
    return [(i, j) for i in range(n) for j in range(i + 1, n) if ref_overlap(poses[i], poses[j])]


@pytest.mark.parametrize("seed", range(8))
def test_pairs_match_brute_force(seed: int) -> None:
    rng = np.random.default_rng(100 + seed)
    n = int(rng.integers(2, 41))
    poses = [random_pose(rng, 14.0) for _ in range(n)]
    arr = np.array(poses)
    i, j = overlaps_pairs(arr[:, :2], arr[:, 2], arr[:, 3], arr[:, 4])
    assert i.shape == j.shape and np.issubdtype(i.dtype, np.integer)
    got = list(zip(i.tolist(), j.tolist(), strict=True))
    assert got == brute_pairs(poses)  # same pairs, i < j, row-major order


def test_pairs_dense_scene_has_pairs_and_sparse_has_none() -> None:
    rng = np.random.default_rng(5)
    poses = [random_pose(rng, 8.0) for _ in range(30)]
    arr = np.array(poses)
    i, _ = overlaps_pairs(arr[:, :2], arr[:, 2], arr[:, 3], arr[:, 4])
    assert len(i) == len(brute_pairs(poses)) > 5
    grid = np.array([(20.0 * (k % 6), 20.0 * (k // 6)) for k in range(30)])
    i, j = overlaps_pairs(grid, arr[:, 2], arr[:, 3], arr[:, 4])
    assert i.size == j.size == 0


def test_pairs_small_inputs_and_touching() -> None:
    assert [a.size for a in overlaps_pairs(np.zeros((0, 2)), [], [], [])] == [0, 0]
    assert [a.size for a in overlaps_pairs([(0.0, 0.0)], [0.0], [4.0], [2.0])] == [0, 0]
    xy = [(0.0, 0.0), (4.0, 0.0), (8.0, 0.0), (8.0, 1.5)]  # a touching chain, then one real overlap
    i, j = overlaps_pairs(xy, 0.0, 4.0, 2.0)
    assert list(zip(i.tolist(), j.tolist(), strict=True)) == [(2, 3)]


# --------------------------------------------------------------------------- fault


EGO: Pose = (0.0, 0.0, 0.0, CAR_L, CAR_W)


def test_ego_rear_ends_leader_is_at_fault() -> None:
    leader = (CAR_L - 0.3, 0.2, 0.05, CAR_L, CAR_W)
    assert overlap(EGO, leader)
    assert ego_at_fault(EGO, leader)
    truck = (CAR_L / 2 + 6.0 - 0.2, -0.9, 0.0, 12.0, 2.5)  # laterally offset: my corner clips its tail
    assert overlap(EGO, truck)
    assert ego_at_fault(EGO, truck)


def test_ego_rear_ended_is_not_at_fault() -> None:
    follower = (-(CAR_L - 0.3), -0.2, -0.05, CAR_L, CAR_W)
    assert overlap(EGO, follower)
    assert not ego_at_fault(EGO, follower)
    assert ego_at_fault(follower, EGO)


def test_ego_t_bones_other_is_at_fault() -> None:
    crossing = (CAR_L / 2 + 1.0 - 0.3, 0.5, math.pi / 2, 4.0, 2.0)  # my nose 0.3 m into its side
    assert overlap(EGO, crossing)
    assert ego_at_fault(EGO, crossing)
    assert not ego_at_fault(crossing, EGO)


def test_ego_t_boned_is_not_at_fault() -> None:
    from_below = (0.5, -(CAR_W / 2 + 2.0 - 0.3), math.pi / 2, 4.0, 2.0)  # its nose 0.3 m into my side
    assert overlap(EGO, from_below)
    assert not ego_at_fault(EGO, from_below)
    assert ego_at_fault(from_below, EGO)


def test_lane_change_into_neighbour() -> None:
    # Ego steers 15° left into the neighbour on its left; its front-left corner enters the neighbour.
    ego = (0.0, 0.0, math.radians(15), CAR_L, CAR_W)
    neighbour = (1.0, 2.2, 0.0, CAR_L, CAR_W)
    assert overlap(ego, neighbour)
    assert ego_at_fault(ego, neighbour)
    assert not ego_at_fault(neighbour, ego)


def test_head_on_and_identical_pose_are_ties_that_blame_the_ego() -> None:
    assert FAULT_TIE_TOL == 1e-3
    oncoming = (CAR_L - 0.4, 0.3, math.pi, CAR_L, CAR_W)  # point-symmetric: both fronts equally deep
    d_ego, d_other = depths(EGO, oncoming)
    assert d_ego == pytest.approx(d_other, abs=1e-9) and d_ego > 0
    assert ego_at_fault(EGO, oncoming) and ego_at_fault(oncoming, EGO)
    assert ego_at_fault(EGO, EGO)
    # Nearly head-on (0.06°): my front is 0.3 mm deeper, inside the 1 mm tie band: both blamed.
    near_tie = (CAR_L - 0.4, 0.3, math.pi - 0.001, CAR_L, CAR_W)
    d_ego, d_other = depths(EGO, near_tie)
    assert 1e-4 < d_ego - d_other < FAULT_TIE_TOL
    assert ego_at_fault(EGO, near_tie) and ego_at_fault(near_tie, EGO)
    # Past the tie band (0.3°, 1.6 mm) only the car whose front is deeper in the other is at fault.
    skewed = (CAR_L - 0.4, 0.3, math.pi - 0.005, CAR_L, CAR_W)
    assert overlap(EGO, skewed)
    assert ego_at_fault(EGO, skewed) and not ego_at_fault(skewed, EGO)
    wide = (CAR_L - 0.4, 0.3, math.pi - 0.3, CAR_L, CAR_W)
    assert overlap(EGO, wide)
    d_ego, d_other = depths(EGO, wide)
    assert abs(d_ego - d_other) > FAULT_TIE_TOL
    assert ego_at_fault(EGO, wide) != ego_at_fault(wide, EGO)


def test_front_depths_are_signed_distances() -> None:
    # Leader 0.3 m overlapped: my nose is 0.3 m inside it; its nose is 4.5 - 0.3 = 4.2 m beyond my nose.
    d_ego, d_other = front_depths((0, 0), 0.0, 4.0, 2.0, [(3.7, 0.0)], [0.0], [4.0], [2.0])
    assert d_ego[0] == pytest.approx(0.3)
    assert d_other[0] == pytest.approx(-(3.7 + 2.0 - 2.0))
    d_ego, _ = front_depths((0, 0), 0.0, 4.0, 2.0, [(5.0, 4.0)], [0.0], [4.0], [2.0])
    assert d_ego[0] == pytest.approx(-math.hypot(1.0, 3.0))  # to the other's rear-right corner


def test_fault_is_exclusive_except_ties_on_random_collisions() -> None:
    rng = np.random.default_rng(99)
    checked = 0
    for _ in range(600):
        a, b = random_pose(rng, 3.0), random_pose(rng, 3.0)
        if not overlap(a, b):
            continue
        checked += 1
        da, db = depths(a, b)
        ab, ba = ego_at_fault(a, b), ego_at_fault(b, a)
        assert ab or ba  # someone is always at fault
        if abs(da - db) > FAULT_TIE_TOL:
            assert ab != ba
            assert ab == (da > db)
        angle, shift = rng.uniform(-math.pi, math.pi), (rng.uniform(-100, 100), rng.uniform(-100, 100))
        assert ego_at_fault(rigid(a, angle, shift), rigid(b, angle, shift)) == ab
    assert checked > 150


# --------------------------------------------------------------------------- collision_report


def test_report_empty_and_no_one_near() -> None:
    empty = collision_report(make_snapshot(EGO, []))
    assert empty == CollisionReport() and not empty.any_collision
    grid = [(20.0 * (k % 5) + 30.0, 20.0 * (k // 5), 0.3 * k, CAR_L, CAR_W) for k in range(15)]
    rep = collision_report(make_snapshot(EGO, grid))
    assert rep == CollisionReport()
    assert rep.as_info() == {
        "collision": False,
        "ego_collision": False,
        "ego_at_fault": False,
        "collision_ids": [],
        "at_fault_ids": [],
        "not_at_fault_ids": [],
        "other_collision_pairs": 0,
    }


def test_report_touching_ego_is_clear() -> None:
    touching = [(CAR_L, 0.0, 0.0, CAR_L, CAR_W), (0.0, -CAR_W, 0.0, CAR_L, CAR_W)]
    rep = collision_report(make_snapshot(EGO, touching))
    assert rep == CollisionReport()


def test_report_sees_corner_clips_far_from_the_centres() -> None:
    # Centres 4.8 m apart, more than the two half-lengths: the circle prefilter must use half-diagonals.
    corner = (CAR_L - 0.01, CAR_W - 0.01, 0.0, CAR_L, CAR_W)
    rep = collision_report(make_snapshot(EGO, [corner, (30.0, 0.0, 0.0, CAR_L, CAR_W)], ids=[1, 2]))
    assert rep.with_ids == (1,) and rep.ego_at_fault
    far_pair = [(30.0, 0.0, 0.0, CAR_L, CAR_W), (30.0 + CAR_L - 0.01, CAR_W - 0.01, 0.0, CAR_L, CAR_W)]
    pair = collision_report(make_snapshot(EGO, far_pair))
    assert pair.other_pairs == 1 and not pair.ego_collided


def test_report_splits_fault_and_counts_other_pairs_apart() -> None:
    others = [
        (50.0, 50.0, 0.0, CAR_L, CAR_W),  # 7: far away
        (-(CAR_L - 0.3), 0.0, 0.0, CAR_L, CAR_W),  # 8: rear-ends the ego -> not at fault
        (80.0, 0.0, 0.0, CAR_L, CAR_W),  # 9: overlaps 10, no ego
        (CAR_L - 0.3, 0.0, 0.0, CAR_L, CAR_W),  # 3: ego rear-ends it -> at fault
        (80.0 + CAR_L - 0.5, 0.1, 0.0, CAR_L, CAR_W),  # 10
    ]
    rep = collision_report(make_snapshot(EGO, others, ids=[7, 8, 9, 3, 10]))
    assert rep.ego_collided and rep.ego_at_fault and rep.any_collision
    assert rep.with_ids == (8, 3)  # snapshot order
    assert rep.at_fault_ids == (3,)
    assert rep.not_at_fault_ids == (8,)
    assert rep.other_pairs == 1
    with pytest.raises(dataclasses.FrozenInstanceError):
        rep.ego_collided = False  # type: ignore[misc]


def test_report_only_rear_ended_is_not_at_fault() -> None:
    rep = collision_report(make_snapshot(EGO, [(-(CAR_L - 0.3), 0.0, 0.0, CAR_L, CAR_W)], ids=[42]))
    assert rep.ego_collided and not rep.ego_at_fault
    assert rep.with_ids == (42,) and rep.not_at_fault_ids == (42,) and rep.at_fault_ids == ()


def test_report_non_ego_collision_only_is_the_reference_flag() -> None:
    # Three mutually overlapping cars far from the ego: three pairs.
    others = [(30.0, 0.0, 0.0, CAR_L, CAR_W), (31.0, 0.5, 0.2, CAR_L, CAR_W), (30.5, -0.3, 0.0, CAR_L, CAR_W)]
    rep = collision_report(make_snapshot(EGO, others))
    assert not rep.ego_collided and rep.with_ids == ()
    assert rep.other_pairs == 3
    assert rep.any_collision and rep.as_info()["collision"] is True


def test_as_info_is_plain_and_json_serialisable() -> None:
    others = [
        (CAR_L - 0.3, 0.0, 0.0, CAR_L, CAR_W),
        (-(CAR_L - 0.3), 0.0, 0.0, CAR_L, CAR_W),
        (40.0, 0.0, 0.0, 4.0, 2.0),
        (41.0, 0.0, 0.0, 4.0, 2.0),
    ]
    info = collision_report(make_snapshot(EGO, others, ids=[np.int64(5), np.int64(6), 7, 8])).as_info()
    assert json.loads(json.dumps(info)) == info
    assert info == {
        "collision": True,
        "ego_collision": True,
        "ego_at_fault": True,
        "collision_ids": [5, 6],
        "at_fault_ids": [5],
        "not_at_fault_ids": [6],
        "other_collision_pairs": 1,
    }
    for key, value in info.items():
        assert type(value) in (bool, int, list), key
        if isinstance(value, list):
            assert all(type(v) is int for v in value), key


@pytest.mark.parametrize("seed", range(6))
def test_report_agrees_with_the_public_functions(seed: int) -> None:
    rng = np.random.default_rng(1000 + seed)
    ego = random_pose(rng, 2.0)
    others = [random_pose(rng, 9.0) for _ in range(int(rng.integers(10, 35)))]
    arr = np.array(others)
    ids = rng.permutation(1000)[: len(others)]
    rep = collision_report(make_snapshot(ego, others, ids=ids.tolist()))
    hit = overlaps_one_to_many(ego[:2], ego[2], ego[3], ego[4], arr[:, :2], arr[:, 2], arr[:, 3], arr[:, 4])
    assert hit.tolist() == [ref_overlap(ego, o) for o in others]
    fault = classify_fault(ego[:2], ego[2], ego[3], ego[4], arr[:, :2], arr[:, 2], arr[:, 3], arr[:, 4])
    assert rep.with_ids == tuple(ids[hit].tolist())
    assert rep.at_fault_ids == tuple(ids[hit & fault].tolist())
    assert rep.not_at_fault_ids == tuple(ids[hit & ~fault].tolist())
    assert rep.ego_collided == bool(hit.any()) and rep.ego_at_fault == bool((hit & fault).any())
    assert rep.other_pairs == len(brute_pairs(others))
    assert hit.any() and rep.other_pairs > 0  # seeds chosen so that both paths are exercised


@pytest.mark.parametrize("seed", range(6))
def test_report_on_candidate_pairs_equals_the_full_report(seed: int) -> None:
    rng = np.random.default_rng(2000 + seed)
    ego = random_pose(rng, 2.0)
    others = [random_pose(rng, 9.0) for _ in range(int(rng.integers(10, 35)))]
    ids = rng.permutation(1000)[: len(others)]
    snap = make_snapshot(ego, others, ids=ids.tolist())
    full = collision_report(snap)
    assert full.ego_collided and full.other_pairs > 0  # seeds chosen so that both kinds occur
    n = len(others)
    every_i, every_j = np.triu_indices(n + 1, 1)
    assert collision_report_on_pairs(snap, every_i, every_j) == full
    # the ego's pairs as candidates, the others' overlaps counted by the caller
    ego_i = np.arange(n)
    assert collision_report_on_pairs(snap, ego_i, np.full(n, n), full.other_pairs) == full
    # candidates in any order; only candidates are tested
    perm = rng.permutation(n)
    assert collision_report_on_pairs(snap, perm, np.full(n, n), full.other_pairs) == full
    first_hit = int(np.flatnonzero(np.isin(ids, full.with_ids))[0])
    rest = collision_report_on_pairs(snap, np.delete(ego_i, first_hit), np.full(n - 1, n), 7)
    assert rest.with_ids == full.with_ids[1:] and rest.other_pairs == 7
    assert collision_report_on_pairs(snap, [], [], 0) == CollisionReport()
    assert collision_report_on_pairs(snap, [], [], 3) == CollisionReport(other_pairs=3)
