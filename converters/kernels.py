"""Compiled (numba) loops of the traffic lane fit (:mod:`converters.traffic_lanes`).

The fit asks, for every track and every edge of its route, which of the track's points lie in each
lane of that edge (FT 000-004: about 11,600 such calls, each over ~100 points and ~100 lane
segments). With numpy each call costs tens of array operations of about a microsecond each whatever
their size; :func:`lane_points` does the same arithmetic in one compiled loop, and :func:`thin` the
point thinning in another. ``tests/test_traffic_lanes.py`` checks both against the
numpy computations (``converters.geometry.project_onto_polyline`` and ``numpy.interp``); the
interpolation is :func:`converters.numeric._interp`, the simulator's as well.

Compiled on first use (about 2 s) and cached on disk next to this module (``cache=True``).
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit

from converters.numeric import _interp  # numpy's interp arithmetic, bit for bit


@njit(cache=True, nogil=True)
def lane_points(xy: np.ndarray, head: np.ndarray, dense: np.ndarray, s: np.ndarray, normal: np.ndarray,
                width: np.ndarray, spacing: float, cos_tol: float, k: int, best: np.ndarray, best_k: np.ndarray,
                best_off: np.ndarray, best_s: np.ndarray) -> None:
    """One lane's part of ``traffic_lanes._edge_points``: each point (``xy``, unit heading ``head``)
    projected onto the lane's centre line ``dense`` (arc positions ``s``, normals, lanelet widths); a
    point counts for lane ``k`` where it lies within half the width, not in the first or last
    ``spacing``, heads the lane's way (cosine >= ``cos_tol``) and is nearer than its ``best`` so far.
    Then ``best``, ``best_k``, ``best_off`` (lateral offset along the normal) and ``best_s`` (arc
    position) take this lane's values, in place."""
    m = len(dense) - 1
    total = s[len(s) - 1]
    for i in range(len(xy)):
        px, py = xy[i, 0], xy[i, 1]
        d_min, u_min, j_min = math.inf, 0.0, 0
        if m < 1:
            d_min = math.hypot(px - dense[0, 0], py - dense[0, 1])
        for j in range(m):
            ax, ay = dense[j, 0], dense[j, 1]
            abx, aby = dense[j + 1, 0] - ax, dense[j + 1, 1] - ay
            den = abx * abx + aby * aby
            if den <= 0.0:
                den = 1.0
            u = ((px - ax) * abx + (py - ay) * aby) / den
            u = min(max(u, 0.0), 1.0)
            d = math.hypot(px - (ax + u * abx), py - (ay + u * aby))
            if d < d_min:
                d_min, u_min, j_min = d, u, j
        pos = s[j_min] + u_min * (s[j_min + 1] - s[j_min]) if m >= 1 else 0.0
        jj = min(np.searchsorted(s, pos), len(s) - 1)
        if not (d_min <= width[jj] / 2.0 and pos > spacing and pos < total - spacing):
            continue
        if head[i, 0] * normal[jj, 1] - head[i, 1] * normal[jj, 0] < cos_tol:
            continue
        if not d_min < best[i]:
            continue
        cx = _interp(pos, s, dense[:, 0])
        cy = _interp(pos, s, dense[:, 1])
        best[i] = d_min
        best_k[i] = k
        best_off[i] = (px - cx) * normal[jj, 0] + (py - cy) * normal[jj, 1]
        best_s[i] = pos


@njit(cache=True, nogil=True)
def thin(xy: np.ndarray, spacing: float) -> np.ndarray:
    """Indices of the points of a polyline kept at least ``spacing`` apart (from the last kept one),
    starting with the first."""
    keep = np.empty(len(xy), np.int64)
    keep[0] = 0
    n = 1
    for i in range(1, len(xy)):
        j = keep[n - 1]
        if math.hypot(xy[i, 0] - xy[j, 0], xy[i, 1] - xy[j, 1]) >= spacing:
            keep[n] = i
            n += 1
    return keep[:n]
