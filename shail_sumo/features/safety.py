"""Collision geometry on oriented vehicle rectangles, and at-fault classification.

Every vehicle is an oriented rectangle: the dataset's ``length`` x ``width``, centred at the
vehicle's centre and turned by its heading (radians, counter-clockwise from +x). This replaces
the reference simulator's shapely ``Polygon.intersects`` over all pairs (reference §1.7) with a
vectorised separating-axis test (SAT) behind a cheap circumscribed-circle prefilter.

Touching
    Two rectangles collide only when their interiors overlap by more than
    :data:`PENETRATION_TOL` (1e-6 m = 1 µm) along *every* one of the four candidate separating
    axes (the two edge normals of each rectangle). Rectangles that share only a boundary (an edge,
    part of an edge or a corner) are *not* a collision; neither is an overlap of 1 µm or less,
    which only absorbs floating-point noise on exactly touching poses. Shapely's ``intersects``
    (what the reference uses) counts touching as intersecting: this module deliberately does not.

Counting (reference B6)
    The reference's success metric counts a collision between *any* two vehicles of the scene.
    :func:`collision_report` keeps that flag (:attr:`CollisionReport.any_collision`, the info key
    ``"collision"``) but reports the ego's own collisions, who was at fault, and the number of
    collisions between two non-ego vehicles separately.

At fault
    See :func:`classify_fault`: the vehicle whose front edge does the hitting is at fault.

Everything is plain numpy; nothing imports libsumo.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike

from shail_sumo.features.snapshot import Snapshot

__all__ = [
    "FAULT_TIE_TOL",
    "PENETRATION_TOL",
    "CollisionReport",
    "box_corners",
    "classify_fault",
    "collision_report",
    "front_depths",
    "overlaps_one_to_many",
    "overlaps_pairs",
]

PENETRATION_TOL: float = 1e-6
"""Minimum overlap (m) along every separating axis for two rectangles to count as colliding."""

FAULT_TIE_TOL: float = 1e-3
"""Front depths (m) closer than this are a tie in :func:`classify_fault`; ties blame the ego."""

# Corner order of box_corners: front-left, rear-left, rear-right, front-right (counter-clockwise).
_CORNER_SIGNS_U = np.array([1.0, -1.0, -1.0, 1.0])
_CORNER_SIGNS_V = np.array([1.0, 1.0, -1.0, -1.0])

_EMPTY_INDEX = np.zeros(0, dtype=np.intp)


def box_corners(xy: ArrayLike, heading: ArrayLike, length: ArrayLike, width: ArrayLike) -> np.ndarray:
    """Corners of n oriented rectangles, shape ``(n, 4, 2)``.

    Corners run counter-clockwise: front-left, rear-left, rear-right, front-right, where "front"
    is along the heading and "left" is 90° counter-clockwise from it. ``heading``, ``length`` and
    ``width`` are ``(n,)`` or scalars (broadcast to all n).
    """
    xy = np.asarray(xy, dtype=float).reshape(-1, 2)
    n = len(xy)
    heading = np.broadcast_to(np.asarray(heading, dtype=float), (n,))
    half_l = np.broadcast_to(0.5 * np.asarray(length, dtype=float), (n,))
    half_w = np.broadcast_to(0.5 * np.asarray(width, dtype=float), (n,))
    c, s = np.cos(heading), np.sin(heading)
    u = np.stack([c, s], axis=-1) * half_l[:, None]  # (n, 2) half-length along heading
    v = np.stack([-s, c], axis=-1) * half_w[:, None]  # (n, 2) half-width to the left
    return (
        xy[:, None, :]
        + _CORNER_SIGNS_U[None, :, None] * u[:, None, :]
        + _CORNER_SIGNS_V[None, :, None] * v[:, None, :]
    )


def _min_penetration(
    dx: np.ndarray,
    dy: np.ndarray,
    ha: np.ndarray | float,
    hla: np.ndarray | float,
    hwa: np.ndarray | float,
    hb: np.ndarray | float,
    hlb: np.ndarray | float,
    hwb: np.ndarray | float,
) -> np.ndarray:
    """Smallest overlap (m) of rectangles A and B over the four SAT axes (broadcasting).

    ``(dx, dy)`` is B's centre minus A's; ``h*`` headings, ``hl*``/``hw*`` half-length and
    half-width. Positive iff the interiors intersect; ``<= 0`` means separated or touching (then
    its negative is the gap along the best separating axis).
    """
    ca, sa = np.cos(ha), np.sin(ha)
    cb, sb = np.cos(hb), np.sin(hb)
    cos_rel = np.abs(ca * cb + sa * sb)  # |cos(hb - ha)|
    sin_rel = np.abs(sb * ca - cb * sa)  # |sin(hb - ha)|
    # Axis u_A (A's heading) and v_A (A's left normal): B's projected half-extent + A's.
    p1 = hla + hlb * cos_rel + hwb * sin_rel - np.abs(dx * ca + dy * sa)
    p2 = hwa + hlb * sin_rel + hwb * cos_rel - np.abs(dy * ca - dx * sa)
    # Axis u_B and v_B.
    p3 = hlb + hla * cos_rel + hwa * sin_rel - np.abs(dx * cb + dy * sb)
    p4 = hwb + hla * sin_rel + hwa * cos_rel - np.abs(dy * cb - dx * sb)
    return np.minimum(np.minimum(p1, p2), np.minimum(p3, p4))


def _as_complex(xy: np.ndarray) -> np.ndarray:
    """``(n, 2)`` float positions as an ``(n,)`` complex view (x + iy), copying only if needed."""
    return np.ascontiguousarray(xy, dtype=np.float64).reshape(-1, 2).view(np.complex128).reshape(-1)


def overlaps_one_to_many(
    ego_xy: ArrayLike,
    ego_heading: float,
    ego_length: float,
    ego_width: float,
    xy: ArrayLike,
    heading: ArrayLike,
    length: ArrayLike,
    width: ArrayLike,
    *,
    tol: float = PENETRATION_TOL,
) -> np.ndarray:
    """Which of n rectangles overlap one rectangle (the "ego"), bool ``(n,)``.

    Separating-axis test, vectorised over the n others, run only on those whose circumscribed
    circle meets the ego's. Overlap means penetration ``> tol`` (m) on every axis, so touching
    rectangles do not overlap (module docstring).
    """
    xy = np.asarray(xy, dtype=float).reshape(-1, 2)
    n = len(xy)
    out = np.zeros(n, dtype=bool)
    if n == 0:
        return out
    heading = np.broadcast_to(np.asarray(heading, dtype=float), (n,))
    half_l = np.broadcast_to(0.5 * np.asarray(length, dtype=float), (n,))
    half_w = np.broadcast_to(0.5 * np.asarray(width, dtype=float), (n,))
    ex, ey = (float(c) for c in np.asarray(ego_xy, dtype=float).reshape(2))
    e_hl, e_hw = 0.5 * float(ego_length), 0.5 * float(ego_width)
    dx = xy[:, 0] - ex
    dy = xy[:, 1] - ey
    reach = np.hypot(half_l, half_w) + math.hypot(e_hl, e_hw)
    near = np.flatnonzero(dx * dx + dy * dy <= reach * reach)
    if near.size:
        pen = _min_penetration(
            dx[near], dy[near], float(ego_heading), e_hl, e_hw, heading[near], half_l[near], half_w[near]
        )
        out[near] = pen > tol
    return out


def _pairs_from_candidates(
    cand: np.ndarray,
    xy: np.ndarray,
    heading: np.ndarray,
    half_l: np.ndarray,
    half_w: np.ndarray,
    tol: float,
) -> tuple[np.ndarray, np.ndarray]:
    """Exact SAT on the upper-triangle candidate pairs of a boolean ``(n, n)`` prefilter mask."""
    i, j = np.nonzero(np.triu(cand, 1))
    if i.size == 0:
        return _EMPTY_INDEX, _EMPTY_INDEX
    pen = _min_penetration(
        xy[j, 0] - xy[i, 0],
        xy[j, 1] - xy[i, 1],
        heading[i],
        half_l[i],
        half_w[i],
        heading[j],
        half_l[j],
        half_w[j],
    )
    keep = pen > tol
    return i[keep], j[keep]


def overlaps_pairs(
    xy: ArrayLike,
    heading: ArrayLike,
    length: ArrayLike,
    width: ArrayLike,
    *,
    tol: float = PENETRATION_TOL,
) -> tuple[np.ndarray, np.ndarray]:
    """All overlapping pairs among n rectangles, as index arrays ``(i, j)`` with ``i < j``.

    Pairs come in row-major order (by i, then j). An ``(n, n)`` circumscribed-circle prefilter
    selects candidate pairs; the SAT then runs vectorised over the candidates only. Meant for
    scenes of up to a few dozen vehicles (memory and time are O(n²)). Same overlap rule as
    :func:`overlaps_one_to_many`.
    """
    xy = np.asarray(xy, dtype=float).reshape(-1, 2)
    n = len(xy)
    if n < 2:
        return _EMPTY_INDEX, _EMPTY_INDEX
    heading = np.broadcast_to(np.asarray(heading, dtype=float), (n,))
    half_l = np.broadcast_to(0.5 * np.asarray(length, dtype=float), (n,))
    half_w = np.broadcast_to(0.5 * np.asarray(width, dtype=float), (n,))
    radius = np.hypot(half_l, half_w)
    z = _as_complex(xy)
    cand = np.abs(z[:, None] - z[None, :]) <= radius[:, None] + radius[None, :]
    return _pairs_from_candidates(cand, xy, heading, half_l, half_w, tol)


def _signed_depth(
    px: np.ndarray,
    py: np.ndarray,
    cx: np.ndarray | float,
    cy: np.ndarray | float,
    heading: np.ndarray | float,
    half_l: np.ndarray | float,
    half_w: np.ndarray | float,
) -> np.ndarray:
    """Signed Euclidean distance (m) of points to rectangles' boundaries: > 0 inside, < 0 outside."""
    dx = px - cx
    dy = py - cy
    c, s = np.cos(heading), np.sin(heading)
    over_u = np.abs(dx * c + dy * s) - half_l  # > 0: beyond the front/rear edge
    over_v = np.abs(dy * c - dx * s) - half_w  # > 0: beyond a side
    inside = np.maximum(-np.maximum(over_u, over_v), 0.0)
    outside = np.hypot(np.maximum(over_u, 0.0), np.maximum(over_v, 0.0))
    return inside - outside


def front_depths(
    ego_xy: ArrayLike,
    ego_heading: float,
    ego_length: float,
    ego_width: float,
    xy: ArrayLike,
    heading: ArrayLike,
    length: ArrayLike,
    width: ArrayLike,
) -> tuple[np.ndarray, np.ndarray]:
    """How deep each front lies in the other vehicle: ``(ego_front_in_other, other_front_in_ego)``.

    A vehicle's front point is the midpoint of its front edge (centre + length/2 along the
    heading). Depth is the signed Euclidean distance of that point to the other rectangle's
    boundary, positive inside, negative outside (so "less negative" is "closer"). Both ``(n,)``.
    """
    xy = np.asarray(xy, dtype=float).reshape(-1, 2)
    n = len(xy)
    heading = np.broadcast_to(np.asarray(heading, dtype=float), (n,))
    half_l = np.broadcast_to(0.5 * np.asarray(length, dtype=float), (n,))
    half_w = np.broadcast_to(0.5 * np.asarray(width, dtype=float), (n,))
    ex, ey = (float(c) for c in np.asarray(ego_xy, dtype=float).reshape(2))
    e_h = float(ego_heading)
    e_hl, e_hw = 0.5 * float(ego_length), 0.5 * float(ego_width)
    ego_front_x = ex + e_hl * math.cos(e_h)
    ego_front_y = ey + e_hl * math.sin(e_h)
    other_front_x = xy[:, 0] + half_l * np.cos(heading)
    other_front_y = xy[:, 1] + half_l * np.sin(heading)
    ego_in_other = _signed_depth(
        np.full(n, ego_front_x), np.full(n, ego_front_y), xy[:, 0], xy[:, 1], heading, half_l, half_w
    )
    other_in_ego = _signed_depth(other_front_x, other_front_y, ex, ey, e_h, e_hl, e_hw)
    return ego_in_other, other_in_ego


def classify_fault(
    ego_xy: ArrayLike,
    ego_heading: float,
    ego_length: float,
    ego_width: float,
    xy: ArrayLike,
    heading: ArrayLike,
    length: ArrayLike,
    width: ArrayLike,
    *,
    tie_tol: float = FAULT_TIE_TOL,
) -> np.ndarray:
    """Whether the ego is at fault in its collision with each of n others, bool ``(n,)``.

    Rule (purely geometric, one pose): the vehicle whose *front* does the hitting is at fault.
    With ``d_ego`` = signed depth of the ego's front-edge midpoint in the other's rectangle and
    ``d_other`` = that of the other's front-edge midpoint in the ego's rectangle
    (:func:`front_depths`; positive inside, negative = minus the distance outside), the ego is
    at fault unless ``d_other > d_ego + tie_tol``. Consequences:

    * rear-end: the follower's front is in the leader's rear, the leader's front is a vehicle
      length away from the follower, so the follower is at fault;
    * side impact (T-bone) or cutting in: the vehicle whose front is in (or nearest to) the
      other's side is at fault; a vehicle turning into another's lane points its front at it;
    * tie (``|d_ego - d_other| <= tie_tol``, 1 mm by default), e.g. a symmetric head-on crash,
      perfectly parallel side-swipe or identical poses: the **ego is at fault** (conservative:
      the evaluated policy is never excused by geometry that cannot tell).

    Meant for pairs that overlap (:func:`overlaps_one_to_many`); for others the answer is
    computed the same way but means nothing.
    """
    d_ego, d_other = front_depths(ego_xy, ego_heading, ego_length, ego_width, xy, heading, length, width)
    return ~(d_other > d_ego + tie_tol)


@dataclass(frozen=True)
class CollisionReport:
    """Collisions at one time step, from :func:`collision_report`.

    ``with_ids`` lists the others that overlap the ego, in the snapshot's order;
    ``at_fault_ids``/``not_at_fault_ids`` split them by :func:`classify_fault`. ``other_pairs``
    counts overlapping pairs of two *non-ego* vehicles (reference B6 counts these too).
    """

    ego_collided: bool = False
    with_ids: tuple[int, ...] = ()
    ego_at_fault: bool = False
    at_fault_ids: tuple[int, ...] = ()
    not_at_fault_ids: tuple[int, ...] = ()
    other_pairs: int = 0

    @property
    def any_collision(self) -> bool:
        """The reference's flag (§1.7, B6): any two vehicles of the scene overlap, ego or not."""
        return self.ego_collided or self.other_pairs > 0

    def as_info(self) -> dict[str, bool | int | list[int]]:
        """Plain-python, JSON-serialisable entries for a Gymnasium ``info`` dict.

        ``collision`` is the reference's any-pair flag; ``ego_collision``, ``ego_at_fault``,
        ``collision_ids``, ``at_fault_ids``, ``not_at_fault_ids`` and ``other_collision_pairs``
        the split reporting.
        """
        return {
            "collision": bool(self.any_collision),
            "ego_collision": bool(self.ego_collided),
            "ego_at_fault": bool(self.ego_at_fault),
            "collision_ids": [int(i) for i in self.with_ids],
            "at_fault_ids": [int(i) for i in self.at_fault_ids],
            "not_at_fault_ids": [int(i) for i in self.not_at_fault_ids],
            "other_collision_pairs": int(self.other_pairs),
        }


_NO_COLLISION = CollisionReport()


def collision_report(snapshot: Snapshot, *, tol: float = PENETRATION_TOL) -> CollisionReport:
    """Ego collisions (with fault) and non-ego collision pairs in one snapshot.

    Cheap when nothing is close: one circle test of the ego against all others and one ``(n, n)``
    circle test among the others; the SAT and the fault rule run only on circle candidates.
    """
    n = snapshot.n
    if n == 0:
        return _NO_COLLISION
    xy = snapshot.xy
    z = _as_complex(xy)
    half_l = 0.5 * np.asarray(snapshot.length, dtype=float)
    half_w = 0.5 * np.asarray(snapshot.width, dtype=float)
    radius = np.hypot(half_l, half_w)
    e_hl = 0.5 * float(snapshot.ego_length)
    e_hw = 0.5 * float(snapshot.ego_width)
    ze = complex(float(snapshot.ego_xy[0]), float(snapshot.ego_xy[1]))

    # Non-ego pairs: the diagonal always passes the circle test, so more than n hits = candidates.
    other_pairs = 0
    if n >= 2:
        cand = np.abs(z[:, None] - z[None, :]) <= radius[:, None] + radius[None, :]
        if np.count_nonzero(cand) > n:
            heading = np.asarray(snapshot.heading, dtype=float)
            pi, _ = _pairs_from_candidates(cand, np.asarray(xy, dtype=float), heading, half_l, half_w, tol)
            other_pairs = int(pi.size)

    near = np.flatnonzero(np.abs(z - ze) <= radius + math.hypot(e_hl, e_hw))
    if near.size == 0:
        return _NO_COLLISION if other_pairs == 0 else CollisionReport(other_pairs=other_pairs)

    xy_n = np.asarray(xy, dtype=float)[near]
    heading_n = np.asarray(snapshot.heading, dtype=float)[near]
    ego_h = float(snapshot.ego_heading)
    ex, ey = ze.real, ze.imag
    pen = _min_penetration(
        xy_n[:, 0] - ex, xy_n[:, 1] - ey, ego_h, e_hl, e_hw, heading_n, half_l[near], half_w[near]
    )
    hit = pen > tol
    if not hit.any():
        return _NO_COLLISION if other_pairs == 0 else CollisionReport(other_pairs=other_pairs)
    idx = near[hit]
    fault = classify_fault(
        (ex, ey),
        ego_h,
        snapshot.ego_length,
        snapshot.ego_width,
        xy_n[hit],
        heading_n[hit],
        2.0 * half_l[idx],
        2.0 * half_w[idx],
    )
    ids = np.asarray(snapshot.ids)[idx]
    return CollisionReport(
        ego_collided=True,
        with_ids=tuple(int(i) for i in ids.tolist()),
        ego_at_fault=bool(fault.any()),
        at_fault_ids=tuple(int(i) for i in ids[fault].tolist()),
        not_at_fault_ids=tuple(int(i) for i in ids[~fault].tolist()),
        other_pairs=other_pairs,
    )
