"""Small vectorised 2-D geometry helpers (numpy only)."""

from __future__ import annotations

import numpy as np


def polyline_length(xy: np.ndarray) -> float:
    """Total length of an (n, 2) polyline."""
    if len(xy) < 2:
        return 0.0
    return float(np.hypot(*np.diff(xy, axis=0).T).sum())


def cumulative_length(xy: np.ndarray) -> np.ndarray:
    """Arc length at every vertex of an (n, 2) polyline, starting at 0."""
    seg = np.hypot(*np.diff(xy, axis=0).T) if len(xy) > 1 else np.zeros(0)
    return np.concatenate([[0.0], np.cumsum(seg)])


def resample_normalised(xy: np.ndarray, t: np.ndarray) -> np.ndarray:
    """Points at normalised arc-length positions ``t`` in [0, 1] along the polyline ``xy``."""
    s = cumulative_length(xy)
    total = s[-1]
    if total <= 0.0:
        return np.repeat(xy[:1], len(t), axis=0)
    u = np.asarray(t) * total
    return np.column_stack([np.interp(u, s, xy[:, 0]), np.interp(u, s, xy[:, 1])])


def point_in_polygon(px: np.ndarray, py: np.ndarray, poly: np.ndarray) -> np.ndarray:
    """Even-odd rule point-in-polygon test for arrays of points against one closed (m, 2) polygon."""
    px = np.asarray(px, float)[:, None]
    py = np.asarray(py, float)[:, None]
    x0, y0 = poly[:, 0][None, :], poly[:, 1][None, :]
    x1, y1 = np.roll(poly[:, 0], -1)[None, :], np.roll(poly[:, 1], -1)[None, :]
    cond = (y0 > py) != (y1 > py)
    with np.errstate(divide="ignore", invalid="ignore"):
        xint = x0 + (py - y0) * (x1 - x0) / (y1 - y0)
    crossing = cond & (px < xint)
    return (np.count_nonzero(crossing, axis=1) % 2) == 1


def point_segment_distance(p: np.ndarray, a: np.ndarray, b: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Distances of points ``p`` (n, 2) to segments ``a``-``b`` (m, 2) -> (n, m) distances and parameters."""
    ab = b - a
    denom = np.einsum("ij,ij->i", ab, ab)
    denom = np.where(denom <= 0.0, 1.0, denom)
    ap = p[:, None, :] - a[None, :, :]
    u = np.clip(np.einsum("nmk,mk->nm", ap, ab) / denom[None, :], 0.0, 1.0)
    proj = a[None, :, :] + u[..., None] * ab[None, :, :]
    d = np.hypot(p[:, None, 0] - proj[..., 0], p[:, None, 1] - proj[..., 1])
    return d, u


def point_segment_distance_pairs(p: np.ndarray, a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Distance of each point ``p[i]`` (n, 2) to its own segment ``a[i]``-``b[i]`` (n, 2): the diagonal of
    :func:`point_segment_distance`, by the same arithmetic, without the (n, m) table."""
    ab = b - a
    denom = np.einsum("ij,ij->i", ab, ab)
    denom = np.where(denom <= 0.0, 1.0, denom)
    u = np.clip(np.einsum("ij,ij->i", p - a, ab) / denom, 0.0, 1.0)
    proj = a + u[:, None] * ab
    return np.hypot(p[:, 0] - proj[:, 0], p[:, 1] - proj[:, 1])


def project_onto_polyline(p: np.ndarray, xy: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Closest point on a polyline: (distance, arc-length position, segment index) for each point."""
    if len(xy) < 2:
        d = np.hypot(p[:, 0] - xy[0, 0], p[:, 1] - xy[0, 1])
        return d, np.zeros(len(p)), np.zeros(len(p), dtype=int)
    d, u = point_segment_distance(p, xy[:-1], xy[1:])
    k = np.argmin(d, axis=1)
    s = cumulative_length(xy)
    seg = np.diff(s)
    rows = np.arange(len(p))
    return d[rows, k], s[k] + u[rows, k] * seg[k], k


def heading_at(xy: np.ndarray, seg_index: np.ndarray) -> np.ndarray:
    """Heading (radians, math convention) of the polyline's segments ``seg_index``."""
    if len(xy) < 2:
        return np.zeros(len(seg_index))
    d = np.diff(xy, axis=0)
    return np.arctan2(d[seg_index, 1], d[seg_index, 0])


def wrap_angle(a: np.ndarray) -> np.ndarray:
    """Wrap angles to (-pi, pi]."""
    return -((-np.asarray(a) + np.pi) % (2 * np.pi) - np.pi)


def simplify_keep(xy: np.ndarray, tol: float = 0.05) -> np.ndarray:
    """Douglas-Peucker simplification keeping end points (tolerance in metres)."""
    if len(xy) <= 2:
        return xy
    keep = np.zeros(len(xy), dtype=bool)
    keep[0] = keep[-1] = True
    stack = [(0, len(xy) - 1)]
    while stack:
        i, j = stack.pop()
        if j <= i + 1:
            continue
        a, b = xy[i], xy[j]
        ab = b - a
        n = np.hypot(*ab)
        pts = xy[i + 1 : j]
        if n <= 1e-12:
            dist = np.hypot(*(pts - a).T)
        else:
            dist = np.abs(ab[0] * (pts[:, 1] - a[1]) - ab[1] * (pts[:, 0] - a[0])) / n
        k = int(np.argmax(dist))
        if dist[k] > tol:
            m = i + 1 + k
            keep[m] = True
            stack.append((i, m))
            stack.append((m, j))
    return xy[keep]
