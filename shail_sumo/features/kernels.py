"""Compiled (numba) kernels for the few-vehicle loops of every simulation step.

Every step of the env loops over the ~10 vehicles of the scene: for the observation sectors, the
collision test and the safety layer's predictions. With numpy each array operation costs about a
microsecond whatever its size, and plain Python costs about as much per vehicle; these kernels do
the same arithmetic in one compiled loop (about a microsecond per call). They are pure functions of
arrays, like the rest of ``shail_sumo.features``, and are tested against the equivalent numpy
computations (``tests/test_kernels.py``), which they match bit for bit:

* :func:`shail_sectors` fills the ``"shail"`` observation (same values as
  :func:`shail_sumo.features.observations.shail_observation`);
* :func:`touch_pairs` and :func:`any_pair_may_touch` are *conservative screens* for the
  separating-axis test of :mod:`shail_sumo.features.safety`: the pairs they leave out do not
  overlap, so the exact test run on the pairs they return gives exactly the exact result;
  :func:`decided_other_overlaps` counts the returned pairs that overlap where no rounding can
  change the answer, and hands the rest (any ego contact) back to the exact test;
* :func:`path_poses` walks a recorded path with numpy's ``interp`` arithmetic (:func:`_interp`,
  bit for bit, from :mod:`converters.numeric`, which the converter shares); :func:`fault_margin` is the safety module's fault test for one pair; the reactive
  world's kernels live in :mod:`shail_sumo.features.reactive`;
* :func:`gather_scene` and :func:`has_neighbour` are small helpers, :func:`scene_contacts` one
  step's gather, collision screen and (when asked) ``"shail"`` observation in one call.

Calling a kernel costs about 0.05 µs per scalar and 0.1 µs per array argument, and about 0.4 µs
per array it returns (boxing): kernels called every step take packed arrays, return one array
where they can, and write scratch results (candidate pairs) to a buffer the caller owns.
Trigonometry inside kernels uses ``math.cos``/``math.sin``, the same libm functions numpy's float64
``cos``/``sin`` call here (the tests compare against numpy and would catch a platform where they
differ).

Compiled on first use (about 8 s for all of them) and cached on disk next to this module
(``cache=True``), so later processes (SubprocVecEnv workers, test runs) load them in milliseconds.
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit

from converters.numeric import _interp, _interp_at, _locate  # noqa: F401  (re-exported: reactive, tests)

#: Overlap (m) below which :func:`touch_pairs` rules a pair out; the exact test needs > 1e-6 m of
#: overlap, and the two computations differ by float rounding (~1e-12 m), far less than this.
SCREEN_MARGIN = 1e-3
#: Half-width (m) of the band around a threshold inside which a kernel leaves the decision to the
#: exact numpy test it stands in for: the two computations of one length differ by float rounding
#: (~1e-13 m on this scale), so outside the band both decide the same.
DECISION_BAND = 1e-9


@njit(cache=True, nogil=True)
def _clip(x: float, lo: float, hi: float) -> float:
    return lo if x < lo else (hi if x > hi else x)


@njit(cache=True, nogil=True)
def shail_sectors(ex: float, ey: float, h: float, v: float, yaw_rate: float, xy: np.ndarray,
                  heading: np.ndarray, speed: np.ndarray, consts: np.ndarray, out: np.ndarray) -> None:
    """The ``"shail"`` layout into ``out`` (float32, 2 + 5 * 5): see
    :mod:`shail_sumo.features.observations`. ``consts`` (19,): the 4 inner sector edges (rad), the
    cos and sin of the 5 sector centres, the lidar range, then the inverse normalisation ranges of
    speed, yaw rate, distance and relative speed (one array: every argument costs the caller)."""
    edges, centres_cos, centres_sin = consts[0:4], consts[4:9], consts[9:14]
    lidar_range, inv_speed, inv_yaw, inv_d, inv_dv = consts[14], consts[15], consts[16], consts[17], consts[18]
    c, s = math.cos(h), math.sin(h)
    best_d = np.full(5, np.inf)
    best_i = np.full(5, -1, np.int64)
    best_b = np.zeros(5)
    for i in range(xy.shape[0]):
        dx = xy[i, 0] - ex
        dy = xy[i, 1] - ey
        f = dx * c + dy * s
        lft = -dx * s + dy * c
        d = math.hypot(f, lft)
        if d > lidar_range:  # out of range: never shown, whatever else is in its sector
            continue
        b = math.atan2(lft, f)
        k = 4
        for j in range(4):
            if b < edges[j]:
                k = j
                break
        if d < best_d[k]:
            best_d[k] = d
            best_i[k] = i
            best_b[k] = b
    out[0] = _clip(v * inv_speed, 0.0, 1.0)
    out[1] = _clip(yaw_rate * inv_yaw, -1.0, 1.0)
    for k in range(5):
        o = 2 + 5 * k
        if best_i[k] >= 0:
            i = best_i[k]
            b = best_b[k]
            dh = heading[i] - h
            spd = speed[i]
            out[o] = best_d[k] * inv_d
            out[o + 1] = math.cos(b)
            out[o + 2] = math.sin(b)
            out[o + 3] = _clip((spd * math.cos(dh) - v) * inv_dv, -1.0, 1.0)
            out[o + 4] = _clip(spd * math.sin(dh) * inv_dv, -1.0, 1.0)
        else:
            out[o] = 1.0
            out[o + 1] = centres_cos[k]
            out[o + 2] = centres_sin[k]
            out[o + 3] = 0.0
            out[o + 4] = 0.0


@njit(cache=True, nogil=True)
def _penetration(ax: float, ay: float, ah: float, al: float, aw: float,
                 bx: float, by: float, bh: float, bl: float, bw: float) -> float:
    """Smallest overlap (m) of two rectangles over the four separating axes (> 0: interiors meet)."""
    ca, sa, cb, sb = math.cos(ah), math.sin(ah), math.cos(bh), math.sin(bh)
    dx, dy = bx - ax, by - ay
    cr = abs(ca * cb + sa * sb)  # |cos| and |sin| of the relative angle
    sr = abs(ca * sb - sa * cb)
    return min(  # on a's heading and left normal, then on b's
        0.5 * al + 0.5 * bl * cr + 0.5 * bw * sr - abs(dx * ca + dy * sa),
        0.5 * aw + 0.5 * bl * sr + 0.5 * bw * cr - abs(-dx * sa + dy * ca),
        0.5 * bl + 0.5 * al * cr + 0.5 * aw * sr - abs(dx * cb + dy * sb),
        0.5 * bw + 0.5 * al * sr + 0.5 * aw * cr - abs(-dx * sb + dy * cb),
    )


@njit(cache=True, nogil=True)
def _screened_penetration(ax: float, ay: float, ah: float, al: float, aw: float, bx: float, by: float, bh: float,
                          bl: float, bw: float, margin: float) -> float:
    """:func:`_penetration` of two rectangles whose circumscribed circles come within ``margin``, else -inf."""
    dx, dy = bx - ax, by - ay
    r = 0.5 * math.hypot(al, aw) + 0.5 * math.hypot(bl, bw) + margin
    if dx * dx + dy * dy >= r * r:
        return -math.inf
    return _penetration(ax, ay, ah, al, aw, bx, by, bh, bl, bw)


@njit(cache=True, nogil=True)
def touch_pairs(rows: np.ndarray, ex: float, ey: float, eh: float, el: float, ew: float, xy: np.ndarray,
                heading: np.ndarray, length: np.ndarray, width: np.ndarray,
                margin: float) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Candidate overlapping pairs ``(i, j)``, ``i < j``, among the n others (``xy``/``heading``/
    ``length``/``width``) and the ego (index n: ``ex``, ``ey``, ``eh``, ``el``, ``ew``): every pair
    of the ego with another, and of one of the others ``rows`` (int64, ascending) with any other,
    that may overlap, with the pair's penetration (m, :func:`_penetration`). Pairs not returned
    overlap by less than ``-margin`` (they stay ``margin`` apart on some separating axis): a
    conservative screen for the exact test. Ego pairs come first, by ascending i."""
    n = xy.shape[0]
    out_i = []
    out_j = []
    out_p = []
    for j in range(n):
        p = _screened_penetration(xy[j, 0], xy[j, 1], heading[j], length[j], width[j], ex, ey, eh, el, ew, margin)
        if p > -margin:
            out_i.append(j)
            out_j.append(n)
            out_p.append(p)
    is_row = np.zeros(n, np.bool_)
    for a in rows:
        is_row[a] = True
    for a in rows:
        for j in range(n):
            if j == a or (is_row[j] and j < a):  # a pair of two rows: taken once, from the lower
                continue
            p = _screened_penetration(xy[a, 0], xy[a, 1], heading[a], length[a], width[a], xy[j, 0], xy[j, 1],
                                      heading[j], length[j], width[j], margin)
            if p > -margin:
                out_i.append(min(a, j))
                out_j.append(max(a, j))
                out_p.append(p)
    return np.array(out_i, np.int64), np.array(out_j, np.int64), np.array(out_p, np.float64)


@njit(cache=True, nogil=True)
def decided_other_overlaps(j: np.ndarray, pen: np.ndarray, ego: int, tol: float, band: float) -> int:
    """How many of the pairs of :func:`touch_pairs` (``j``, ``pen``) that leave out the ego (index
    ``ego``) overlap by more than ``tol`` (the exact test's rule), or -1 when the exact test must
    decide: a pair with the ego may overlap, or a penetration lies within ``band`` of ``tol``."""
    count = 0
    for a in range(j.shape[0]):
        d = _pair_decision(pen[a], j[a] == ego, tol, band)
        if d < 0:
            return -1
        count += d
    return count


@njit(cache=True, nogil=True)
def _rect_gap(qx: float, qy: float, cx: float, cy: float, c: float, s: float, hl: float, hw: float) -> float:
    """Distance from point q to a rectangle (centre, heading cos/sin, half sizes); 0 inside."""
    dx = qx - cx
    dy = qy - cy
    u = abs(dx * c + dy * s) - hl
    w = abs(-dx * s + dy * c) - hw
    return math.hypot(max(u, 0.0), max(w, 0.0))


@njit(cache=True, nogil=True)
def path_poses(ps: np.ndarray, px: np.ndarray, py: np.ndarray, ph: np.ndarray, s0: float, v: float,
               t: np.ndarray) -> np.ndarray:
    """Poses of a path (arc lengths ``ps``, points ``px``/``py``, headings ``ph``) at ``s0 + v * t``
    clipped to it, as rows x, y, heading of one (3, len(t)) array:
    :meth:`shail_sumo.sim.path.RecordedPath.poses`, bit for bit."""
    s_end = ps[ps.shape[0] - 1]
    out = np.empty((3, t.shape[0]))
    for k in range(t.shape[0]):
        s = min(max(s0 + v * t[k], 0.0), s_end)
        out[0, k] = _interp(s, ps, px)
        out[1, k] = _interp(s, ps, py)
        out[2, k] = _interp(s, ps, ph)
    return out


@njit(cache=True, nogil=True)
def _signed_depth(qx: float, qy: float, cx: float, cy: float, c: float, s: float, hl: float, hw: float) -> float:
    """Signed distance of point q to the boundary of a rectangle (centre, heading cos/sin, half
    sizes): > 0 inside (``shail_sumo.features.safety._signed_depth``)."""
    dx, dy = qx - cx, qy - cy
    ox = abs(dx * c + dy * s) - hl
    oy = abs(dy * c - dx * s) - hw
    return max(-max(ox, oy), 0.0) - math.hypot(max(ox, 0.0), max(oy, 0.0))


@njit(cache=True, nogil=True)
def fault_margin(ax: float, ay: float, ah: float, al: float, aw: float, bx: float, by: float, bh: float,
                 bl: float, bw: float, tie_tol: float) -> float:
    """``d_b - (d_a + tie_tol)`` of :func:`shail_sumo.features.safety.classify_fault` with a the
    ego: > 0 where a is *not* at fault (b's front lies deeper in a than a's front in b)."""
    ca, sa, cb, sb = math.cos(ah), math.sin(ah), math.cos(bh), math.sin(bh)
    d_a = _signed_depth(ax + 0.5 * al * ca, ay + 0.5 * al * sa, bx, by, cb, sb, 0.5 * bl, 0.5 * bw)
    d_b = _signed_depth(bx + 0.5 * bl * cb, by + 0.5 * bl * sb, ax, ay, ca, sa, 0.5 * al, 0.5 * aw)
    return d_b - (d_a + tie_tol)


@njit(cache=True, nogil=True)
def gather_scene(start: int, stop: int, row_track: np.ndarray, hidden: np.ndarray, table: np.ndarray,
                 ids: np.ndarray, extra: np.ndarray, extra_ids: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Rows ``start:stop`` of ``table``/``ids`` whose track (``row_track``) is not ``hidden``, then
    the rows of ``extra``/``extra_ids`` (the snapshot marks those last rows:
    :func:`shail_sumo.features.snapshot.trailing_mask`)."""
    n = 0
    for i in range(start, stop):
        if not hidden[row_track[i]]:
            n += 1
    m = extra.shape[0]
    out = np.empty((n + m, table.shape[1]))
    out_ids = np.empty(n + m, ids.dtype)
    n = 0
    for i in range(start, stop):
        if not hidden[row_track[i]]:
            out[n] = table[i]
            out_ids[n] = ids[i]
            n += 1
    for i in range(m):
        out[n + i] = extra[i]
        out_ids[n + i] = extra_ids[i]
    return out, out_ids


@njit(cache=True, nogil=True)
def _pair_decision(p: float, with_ego: bool, tol: float, band: float) -> int:
    """One pair's part in :func:`decided_other_overlaps`: -1 the exact test must decide, 1 an
    overlap without the ego, 0 none."""
    if with_ego:
        return -1 if p > tol - band else 0
    if abs(p - tol) <= band:
        return -1
    return 1 if p > tol else 0


@njit(cache=True, nogil=True)
def _scene_pairs(o: np.ndarray, m: int, ex: float, ey: float, eh: float, el: float, ew: float, margin: float,
                 tol: float, band: float, pairs: np.ndarray) -> tuple[int, int]:
    """:func:`touch_pairs` of the ego and of the last ``m`` rows of the scene ``o`` (n, 6), written
    to ``pairs`` as far as it holds them, then :func:`decided_other_overlaps` of them, in one pass
    with no allocation: (number of pairs, others). Same pairs in the same order (tested)."""
    n = o.shape[0]
    k = 0
    others = 0
    for j in range(n):
        p = _screened_penetration(o[j, 0], o[j, 1], o[j, 2], o[j, 4], o[j, 5], ex, ey, eh, el, ew, margin)
        if p > -margin:
            if k < pairs.shape[0]:
                pairs[k, 0] = j
                pairs[k, 1] = n
            k += 1
            if _pair_decision(p, True, tol, band) < 0:
                others = -1
    for a in range(n - m, n):
        for j in range(n):
            if j == a or (j >= n - m and j < a):  # a pair of two rows: taken once, from the lower
                continue
            p = _screened_penetration(o[a, 0], o[a, 1], o[a, 2], o[a, 4], o[a, 5], o[j, 0], o[j, 1], o[j, 2],
                                      o[j, 4], o[j, 5], margin)
            if p > -margin:
                if k < pairs.shape[0]:
                    pairs[k, 0] = min(a, j)
                    pairs[k, 1] = max(a, j)
                k += 1
                d = _pair_decision(p, False, tol, band)
                if d < 0:
                    others = -1
                elif others >= 0:
                    others += d
    return k, others


@njit(cache=True, nogil=True)
def scene_contacts(start: int, stop: int, row_track: np.ndarray, hidden: np.ndarray, table: np.ndarray,
                   ids: np.ndarray, extra: np.ndarray, extra_ids: np.ndarray, ex: float, ey: float, eh: float,
                   el: float, ew: float, margin: float, tol: float, band: float,
                   pairs: np.ndarray, v: float, yaw_rate: float, consts: np.ndarray,
                   obs: np.ndarray) -> tuple[np.ndarray, np.ndarray, int, int]:
    """One step's scene and its contacts in one call: :func:`gather_scene` (the rows ``extra`` being
    the handed-over vehicles, after the others), then :func:`touch_pairs` of the ego (``ex``,
    ``ey``, ``eh``, ``el``, ``ew``) and of the ``extra`` rows with everyone, written to the first
    rows of ``pairs`` (k, 2) as far as they fit, then :func:`decided_other_overlaps` of those pairs
    (0 when there are none). Returns (table, ids, number of pairs, others); the number may exceed
    ``pairs``' rows (then call :func:`touch_pairs` itself). Every returned array costs the caller
    about half a microsecond, so the pairs are not returned.
    Unless ``obs`` is empty, it also receives the ``"shail"`` observation of the scene
    (:func:`shail_sectors` with the ego's speed ``v``, ``yaw_rate`` and ``consts``): one call
    less per step for the simulator's default observation."""
    out, out_ids = gather_scene(start, stop, row_track, hidden, table, ids, extra, extra_ids)
    k, others = _scene_pairs(out, extra.shape[0], ex, ey, eh, el, ew, margin, tol, band, pairs)
    if obs.shape[0]:
        shail_sectors(ex, ey, eh, v, yaw_rate, out[:, :2], out[:, 2], out[:, 3], consts, obs)
    return out, out_ids, k, others


@njit(cache=True, nogil=True)
def has_neighbour(o: np.ndarray, reach: float) -> np.ndarray:
    """Per row of ``o`` (centres in columns 0, 1): whether another row lies closer than ``reach``."""
    m = o.shape[0]
    out = np.zeros(m, np.bool_)
    r2 = reach * reach
    for i in range(m):
        for j in range(m):
            if i != j:
                dx = o[i, 0] - o[j, 0]
                dy = o[i, 1] - o[j, 1]
                if dx * dx + dy * dy < r2:
                    out[i] = True
                    break
    return out


@njit(cache=True, nogil=True)
def any_pair_may_touch(xy: np.ndarray, heading: np.ndarray, length: np.ndarray, width: np.ndarray,
                       margin: float) -> bool:
    """Whether any two of the n rectangles may overlap (the screen of :func:`touch_pairs`)."""
    n = xy.shape[0]
    for a in range(n):
        for b in range(a + 1, n):
            if _screened_penetration(xy[a, 0], xy[a, 1], heading[a], length[a], width[a], xy[b, 0], xy[b, 1],
                                     heading[b], length[b], width[b], margin) > -margin:
                return True
    return False
