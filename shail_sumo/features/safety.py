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
    "collision_report_on_pairs",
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


def _unit(heading: np.ndarray | float) -> np.ndarray:
    """Heading(s) as unit complex numbers ``cos h + i sin h``."""
    return np.exp(1j * np.asarray(heading, dtype=float))


def _half_sizes(length: ArrayLike, width: ArrayLike, n: int) -> np.ndarray:
    """``(n, 2)`` half-length, half-width (scalars broadcast)."""
    half = np.empty((n, 2))
    half[:, 0] = length
    half[:, 1] = width
    half *= 0.5
    return half


def _as_complex(xy: ArrayLike) -> np.ndarray:
    """``(n, 2)`` positions as an ``(n,)`` complex view (x + iy), copying only if needed."""
    return np.ascontiguousarray(xy, dtype=np.float64).reshape(-1, 2).view(np.complex128).reshape(-1)


def _min_penetration(
    d: np.ndarray,
    ea: np.ndarray | complex,
    eb: np.ndarray | complex,
    half_a: np.ndarray,
    half_b: np.ndarray,
) -> np.ndarray:
    """Smallest overlap (m) of rectangles A and B over the four SAT axes, ``(m,)``.

    ``d`` is B's centre minus A's as complex ``(m,)``; ``ea``/``eb`` the unit headings
    (:func:`_unit`, ``(m,)`` or scalar); ``half_a``/``half_b`` the half sizes ``(m, 2)`` or ``(2,)``.
    Positive iff the interiors intersect; ``<= 0`` means separated or touching (then its negative
    is the gap along the best separating axis). The four axes are A's heading and left normal, then
    B's; on each, the overlap is the two projected half-extents minus the projected centre distance.
    """
    m = d.shape[0]
    ea_conj = np.conj(ea)
    rot = np.empty((3, m), dtype=np.complex128)
    rot[0] = eb * ea_conj  # B's heading in A's frame: (cos, sin) of the relative angle
    rot[1] = d * ea_conj  # centre offset in A's frame
    rot[2] = d * np.conj(eb)  # centre offset in B's frame
    a = np.abs(rot.view(np.float64).reshape(3, m, 2))
    cs = a[0]  # |cos|, |sin| of the relative angle
    sc = cs[:, ::-1]
    pen_a = half_a + half_b[..., 0:1] * cs + half_b[..., 1:2] * sc - a[1]
    pen_b = half_b + half_a[..., 0:1] * cs + half_a[..., 1:2] * sc - a[2]
    return np.minimum(pen_a, pen_b).min(axis=1)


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
    z = _as_complex(xy)
    n = z.shape[0]
    out = np.zeros(n, dtype=bool)
    if n == 0:
        return out
    half = _half_sizes(length, width, n)
    ego_half = 0.5 * np.array([float(ego_length), float(ego_width)])
    ze = complex(*np.asarray(ego_xy, dtype=float).reshape(2))
    d = z - ze
    near = np.flatnonzero(np.abs(d) <= np.hypot(half[:, 0], half[:, 1]) + math.hypot(*ego_half))
    if near.size:
        eb = _unit(np.broadcast_to(np.asarray(heading, dtype=float), (n,))[near])
        pen = _min_penetration(d[near], _unit(float(ego_heading)), eb, ego_half, half[near])
        out[near] = pen > tol
    return out


_UPPER: dict[int, np.ndarray] = {}


def _upper(n: int) -> np.ndarray:
    """Cached strict upper-triangle mask ``(n, n)`` (read-only)."""
    mask = _UPPER.get(n)
    if mask is None:
        mask = np.triu(np.ones((n, n), dtype=bool), 1)
        mask.flags.writeable = False
        if n <= 256:
            _UPPER[n] = mask
    return mask


def _circle_candidates(z: np.ndarray, radius: np.ndarray) -> np.ndarray:
    """Strict upper triangle ``(n, n)`` of the pairs whose circumscribed circles meet."""
    cand = np.abs(z[:, None] - z[None, :]) <= radius[:, None] + radius[None, :]
    cand &= _upper(z.shape[0])
    return cand


def _pairs_from_candidates(
    cand: np.ndarray, z: np.ndarray, e: np.ndarray, half: np.ndarray, tol: float
) -> tuple[np.ndarray, np.ndarray]:
    """Exact SAT on the candidates (an upper-triangle ``(n, n)`` bool mask): overlapping ``(i, j)``."""
    i, j = np.nonzero(cand)
    if i.size == 0:
        return _EMPTY_INDEX, _EMPTY_INDEX
    keep = _min_penetration(z[j] - z[i], e[i], e[j], half[i], half[j]) > tol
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
    z = _as_complex(xy)
    n = z.shape[0]
    if n < 2:
        return _EMPTY_INDEX, _EMPTY_INDEX
    half = _half_sizes(length, width, n)
    radius = np.hypot(half[:, 0], half[:, 1])
    cand = _circle_candidates(z, radius)
    if not cand.any():
        return _EMPTY_INDEX, _EMPTY_INDEX
    e = _unit(np.broadcast_to(np.asarray(heading, dtype=float), (n,)))
    return _pairs_from_candidates(cand, z, e, half, tol)


def _signed_depth(
    p: np.ndarray | complex, c: np.ndarray | complex, e: np.ndarray | complex, half: np.ndarray
) -> np.ndarray:
    """Signed Euclidean distance (m) of points ``p`` to rectangles' boundaries: > 0 inside, < 0 outside.

    ``p``/``c`` complex points and centres, ``e`` unit headings, ``half`` ``(m, 2)`` or ``(2,)``.
    """
    local = np.atleast_1d((p - c) * np.conj(e))
    over = np.abs(local.view(np.float64).reshape(-1, 2)) - half  # > 0: beyond front/rear, side
    inside = np.maximum(-over.max(axis=1), 0.0)
    beyond = np.maximum(over, 0.0)
    return inside - np.hypot(beyond[:, 0], beyond[:, 1])


def _front_depths(
    ze: complex, ee: complex, ego_half: np.ndarray, z: np.ndarray, e: np.ndarray, half: np.ndarray
) -> tuple[np.ndarray, np.ndarray]:
    """Kernel of :func:`front_depths` on complex centres and unit headings."""
    ze, ee = complex(ze), complex(ee)  # Python scalars: numpy scalar arithmetic is slow
    ego_front = ze + float(ego_half[0]) * ee
    other_front = z + half[:, 0] * e
    return _signed_depth(ego_front, z, e, half), _signed_depth(other_front, ze, ee, ego_half)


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
    z = _as_complex(xy)
    n = z.shape[0]
    e = _unit(np.broadcast_to(np.asarray(heading, dtype=float), (n,)))
    ze = complex(*np.asarray(ego_xy, dtype=float).reshape(2))
    ego_half = 0.5 * np.array([float(ego_length), float(ego_width)])
    ee = complex(math.cos(ego_heading), math.sin(ego_heading))
    return _front_depths(ze, ee, ego_half, z, e, _half_sizes(length, width, n))


def _fault_from_depths(d_ego: np.ndarray, d_other: np.ndarray, tie_tol: float) -> np.ndarray:
    """The rule of :func:`classify_fault` on front depths."""
    return ~(d_other > d_ego + tie_tol)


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
      a perfectly parallel side-swipe or identical poses: the **ego is at fault** (conservative:
      the evaluated policy is never excused by geometry that cannot tell).

    Meant for pairs that overlap (:func:`overlaps_one_to_many`); for others the answer is
    computed the same way but means nothing.
    """
    d_ego, d_other = front_depths(ego_xy, ego_heading, ego_length, ego_width, xy, heading, length, width)
    return _fault_from_depths(d_ego, d_other, tie_tol)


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
            "collision_ids": list(map(int, self.with_ids)),
            "at_fault_ids": list(map(int, self.at_fault_ids)),
            "not_at_fault_ids": list(map(int, self.not_at_fault_ids)),
            "other_collision_pairs": int(self.other_pairs),
        }


_NO_COLLISION = CollisionReport()


def _with_ego(snapshot: Snapshot) -> tuple[np.ndarray, np.ndarray]:
    """Centres (complex) and half sizes ``(n + 1, 2)`` of the others with the ego appended (index n)."""
    n = snapshot.n
    m = n + 1
    z = np.empty(m, dtype=np.complex128)
    zf = z.view(np.float64).reshape(m, 2)
    zf[:n] = snapshot.xy
    zf[n] = snapshot.ego_xy
    half = np.empty((m, 2))
    half[:n, 0] = snapshot.length
    half[:n, 1] = snapshot.width
    half[n] = (snapshot.ego_length, snapshot.ego_width)
    half *= 0.5
    return z, half


def _headings_with_ego(snapshot: Snapshot) -> np.ndarray:
    """Unit headings (complex) of the others with the ego appended."""
    heading = np.empty(snapshot.n + 1)
    heading[:-1] = snapshot.heading
    heading[-1] = snapshot.ego_heading
    return np.exp(1j * heading)


def collision_report(
    snapshot: Snapshot, *, tol: float = PENETRATION_TOL, tie_tol: float = FAULT_TIE_TOL
) -> CollisionReport:
    """Ego collisions (with fault) and non-ego collision pairs in one snapshot.

    The ego is appended to the others as vehicle ``n`` and one ``(n+1, n+1)`` circumscribed-circle
    test finds every candidate pair; when no two circles meet (the usual case) that is all it
    costs. Otherwise one vectorised SAT runs over the candidate pairs and the fault rule over the
    ego's overlaps. ``with_ids`` keep the snapshot's order. ``tol``: :data:`PENETRATION_TOL`;
    ``tie_tol``: :data:`FAULT_TIE_TOL`.
    """
    n = snapshot.n
    if n == 0:
        return _NO_COLLISION
    z, half = _with_ego(snapshot)
    radius = np.hypot(half[:, 0], half[:, 1])
    cand = _circle_candidates(z, radius)
    if not cand.any():
        return _NO_COLLISION
    i, j = np.nonzero(cand)
    return _report_on_pairs(snapshot, z, half, i, j, 0, tol, tie_tol)


def _report_on_pairs(snapshot: Snapshot, z: np.ndarray, half: np.ndarray, i: np.ndarray, j: np.ndarray,
                     other_pairs: int, tol: float, tie_tol: float) -> CollisionReport:
    """The exact test on candidate pairs ``(i, j)`` (``i < j``, index n the ego) of the others with
    the ego appended (:func:`_with_ego`), plus ``other_pairs`` counted elsewhere."""
    n = snapshot.n
    e = _headings_with_ego(snapshot)
    keep = _min_penetration(z[j] - z[i], e[i], e[j], half[i], half[j]) > tol
    i, j = i[keep], j[keep]
    with_ego = j == n
    n_ego = int(np.count_nonzero(with_ego))
    other_pairs += int(i.size) - n_ego
    if n_ego == 0:
        return _NO_COLLISION if other_pairs == 0 else CollisionReport(other_pairs=other_pairs)
    k = np.sort(i[with_ego])  # snapshot order
    d_ego, d_other = _front_depths(z[n], e[n], half[n], z[k], e[k], half[k])
    fault = _fault_from_depths(d_ego, d_other, tie_tol)
    ids = np.asarray(snapshot.ids)[k]
    return CollisionReport(
        ego_collided=True,
        with_ids=tuple(ids.tolist()),
        ego_at_fault=bool(fault.any()),
        at_fault_ids=tuple(ids[fault].tolist()),
        not_at_fault_ids=tuple(ids[~fault].tolist()),
        other_pairs=other_pairs,
    )


def collision_report_on_pairs(
    snapshot: Snapshot, i: ArrayLike, j: ArrayLike, other_pairs: int = 0, *, tol: float = PENETRATION_TOL,
    tie_tol: float = FAULT_TIE_TOL,
) -> CollisionReport:
    """:func:`collision_report` with the separating-axis test run on the candidate pairs ``(i, j)``
    only (``i < j``; index n is the ego), plus ``other_pairs`` overlapping non-ego pairs that the
    caller counted itself (a replay fixes those between recorded vehicles).

    Equals :func:`collision_report` (same arithmetic; tested) when every overlapping pair is either
    a candidate or among the ``other_pairs``, and no pair is both: for a simulator with a cheap
    screen (:func:`shail_sumo.features.kernels.touch_pairs`) and a per-frame count.
    """
    i = np.asarray(i, dtype=np.intp)
    j = np.asarray(j, dtype=np.intp)
    if i.size == 0:
        return _NO_COLLISION if other_pairs == 0 else CollisionReport(other_pairs=other_pairs)
    z, half = _with_ego(snapshot)
    return _report_on_pairs(snapshot, z, half, i, j, other_pairs, tol, tie_tol)
