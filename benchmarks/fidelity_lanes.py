"""Geometry, network access and the lane metrics 1-3 of the fidelity benchmark (connectivity, points
in route lanes, route length along lanes)."""

from __future__ import annotations

import math
import re
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np
import sumolib

from fidelity_targets import (
    BenchmarkError, LANE_MARGIN_M, MAX_PROJECTION_POINTS, MIN_PATH_LENGTH_M, _INTERNAL_CHAIN_MAX,
)

# --------------------------------------------------------------------------------------------------
# Geometry (numpy, vectorised)
# --------------------------------------------------------------------------------------------------


def polyline_segments(shape: Sequence[Sequence[float]]) -> tuple[np.ndarray, np.ndarray]:
    """Segment start and end points ``(M, 2)`` of a polyline; a one-point shape gives one degenerate
    segment so that the distance to it is the distance to the point."""
    pts = np.asarray(shape, dtype=float)[:, :2]
    if len(pts) == 0:
        return np.zeros((0, 2)), np.zeros((0, 2))
    if len(pts) == 1:
        return pts.copy(), pts.copy()
    return pts[:-1], pts[1:]


def point_segment_distances(
    points: np.ndarray, seg_a: np.ndarray, seg_b: np.ndarray
) -> tuple[np.ndarray, np.ndarray]:
    """Distances ``(N, M)`` of N points to M segments and the projection parameter ``t`` in [0, 1]."""
    p = np.asarray(points, dtype=float)
    px, py = p[:, 0:1], p[:, 1:2]  # (N, 1)
    ax, ay = seg_a[:, 0][None, :], seg_a[:, 1][None, :]  # (1, M)
    abx, aby = (seg_b[:, 0] - seg_a[:, 0])[None, :], (seg_b[:, 1] - seg_a[:, 1])[None, :]
    len2 = abx * abx + aby * aby
    safe = np.where(len2 > 0.0, len2, 1.0)
    dx, dy = px - ax, py - ay  # (N, M)
    t = np.clip((dx * abx + dy * aby) / safe, 0.0, 1.0)
    t = np.where(len2 > 0.0, t, 0.0)
    ex, ey = dx - t * abx, dy - t * aby
    return np.sqrt(ex * ex + ey * ey), t


def distances_to_polyline(points: np.ndarray, shape: Sequence[Sequence[float]]) -> np.ndarray:
    """Distance ``(N,)`` of each point to a polyline."""
    a, b = polyline_segments(shape)
    if len(a) == 0:
        return np.full(len(points), np.inf)
    d, _ = point_segment_distances(points, a, b)
    return d.min(axis=1)


def points_in_ring(points: np.ndarray, ring: np.ndarray) -> np.ndarray:
    """Boolean mask ``(N,)``: point inside the polygon ``ring`` (``(K, 2)``, not closed; even-odd rule).
    Points exactly on the boundary may fall either way (the checks using it add a tolerance)."""
    pts = np.asarray(points, dtype=float)
    r = np.asarray(ring, dtype=float)[:, :2]
    if len(pts) == 0 or len(r) < 3:
        return np.zeros(len(pts), dtype=bool)
    xa, ya = r[:, 0][None, :], r[:, 1][None, :]
    xb, yb = np.roll(r[:, 0], -1)[None, :], np.roll(r[:, 1], -1)[None, :]
    inside = np.zeros(len(pts), dtype=bool)
    chunk = max(1, 2_000_000 // len(r))
    for s in range(0, len(pts), chunk):
        px, py = pts[s : s + chunk, 0:1], pts[s : s + chunk, 1:2]
        straddles = (ya > py) != (yb > py)
        dy = np.where(yb != ya, yb - ya, 1.0)
        x_cross = xa + (py - ya) * (xb - xa) / dy
        inside[s : s + chunk] = (np.count_nonzero(straddles & (px < x_cross), axis=1) % 2) == 1
    return inside


def _ring_bbox(ring: np.ndarray) -> np.ndarray:
    """``[xmin, ymin, xmax, ymax]`` of a ring."""
    r = np.asarray(ring, dtype=float)
    return np.r_[r.min(axis=0)[:2], r.max(axis=0)[:2]]


def points_in_polygons(points: np.ndarray, polygons: dict[str, np.ndarray] | Sequence[np.ndarray]) -> np.ndarray:
    """Boolean mask ``(N,)``: point inside at least one of the polygons (no tolerance). A bounding box
    test selects the candidate points of each polygon first."""
    pts = np.asarray(points, dtype=float).reshape(-1, 2)
    rings = list(polygons.values()) if isinstance(polygons, dict) else list(polygons)
    inside = np.zeros(len(pts), dtype=bool)
    for ring in rings:
        if len(ring) < 3:
            continue
        x0, y0, x1, y1 = _ring_bbox(ring)
        cand = np.flatnonzero(
            ~inside & (pts[:, 0] >= x0) & (pts[:, 0] <= x1) & (pts[:, 1] >= y0) & (pts[:, 1] <= y1)
        )
        if len(cand):
            inside[cand[points_in_ring(pts[cand], ring)]] = True
    return inside


def distance_outside_polygons(points: np.ndarray, rings: Sequence[np.ndarray]) -> np.ndarray:
    """Per point: 0 inside any ring, else the distance to the nearest ring boundary (``inf`` without
    rings). A point is within ``d`` of the union of the rings grown by ``d`` exactly when this is <= d."""
    pts = np.asarray(points, dtype=float).reshape(-1, 2)
    out = np.full(len(pts), np.inf)
    if not len(pts):
        return out
    inside = points_in_polygons(pts, rings)
    for ring in rings:
        r = np.asarray(ring, dtype=float)[:, :2]
        if len(r) == 0:
            continue
        a, b = r, np.roll(r, -1, axis=0)
        d, _ = point_segment_distances(pts, a, b)
        out = np.minimum(out, d.min(axis=1))
    out[inside] = 0.0
    return out


def densify_polyline(shape: Sequence[Sequence[float]], step: float) -> np.ndarray:
    """The polyline's points plus points every ``step`` metres (at most) along each segment."""
    pts = np.asarray(shape, dtype=float)
    if pts.ndim != 2 or len(pts) == 0:
        return np.zeros((0, 2))
    pts = pts[:, :2]
    if len(pts) < 2:
        return pts
    out = [pts[:1]]
    for a, b in zip(pts[:-1], pts[1:]):
        n = max(1, int(math.ceil(float(np.linalg.norm(b - a)) / step)))
        t = np.arange(1, n + 1, dtype=float)[:, None] / n
        out.append(a[None, :] + t * (b - a)[None, :])
    return np.vstack(out)


def polyline_length(shape: Sequence[Sequence[float]]) -> float:
    """Length of a polyline (x, y only)."""
    pts = np.asarray(shape, dtype=float)
    if len(pts) < 2:
        return 0.0
    return float(np.linalg.norm(np.diff(pts[:, :2], axis=0), axis=1).sum())


def recorded_path_length(points: np.ndarray) -> float:
    """Sum of the chord lengths between consecutive recorded points."""
    if len(points) < 2:
        return 0.0
    return float(np.linalg.norm(np.diff(points, axis=0), axis=1).sum())


# --------------------------------------------------------------------------------------------------
# Network access
# --------------------------------------------------------------------------------------------------


class NetIndex:
    """A sumolib network (read with internal lanes) plus the lookups the metrics need.

    ``lanelet_lanes`` maps a Lanelet2 lanelet id to the non-internal lanes whose ``lanelet`` param
    names it (a param value may list several ids separated by spaces or commas).
    """

    def __init__(self, net: Any) -> None:
        self.net = net
        self.lanelet_lanes: dict[str, list[Any]] = {}
        for edge in net.getEdges(withInternal=False):
            for lane in edge.getLanes():
                value = lane.getParam("lanelet")
                if value is None:
                    continue
                for ll in re.split(r"[\s,;]+", str(value).strip()):
                    if ll:
                        self.lanelet_lanes.setdefault(ll, []).append(lane)
        self._seg_cache: dict[str, tuple[np.ndarray, np.ndarray]] = {}

    @classmethod
    def read(cls, net_path: Path) -> NetIndex:
        """Read a ``.net.xml`` with internal lanes."""
        if not net_path.is_file():
            raise BenchmarkError(f"network {net_path} not found")
        return cls(sumolib.net.readNet(str(net_path), withInternal=True))

    def has_edge(self, edge_id: str) -> bool:
        """Whether the network has a (non-internal or internal) edge of this id."""
        return bool(self.net.hasEdge(edge_id))

    def edge(self, edge_id: str) -> Any:
        """The sumolib edge of this id."""
        return self.net.getEdge(edge_id)

    def segments(self, lane: Any) -> tuple[np.ndarray, np.ndarray]:
        """Cached segments of a lane's shape."""
        lid = lane.getID()
        seg = self._seg_cache.get(lid)
        if seg is None:
            seg = polyline_segments(lane.getShape())
            self._seg_cache[lid] = seg
        return seg

    def via_chain(self, connection: Any) -> list[Any]:
        """The internal lanes a connection runs over: its ``via`` lane, then the ``via`` lanes of the
        internal lane's own connection towards the same target lane (internal junctions), in order."""
        chain: list[Any] = []
        target = connection.getToLane()
        via = connection.getViaLaneID()
        while via and len(chain) < _INTERNAL_CHAIN_MAX:
            try:
                lane = self.net.getLane(via)
            except (KeyError, IndexError, ValueError):
                break
            chain.append(lane)
            nxt = ""
            outs = lane.getOutgoing()
            for c in outs:
                if c.getToLane() is target:
                    nxt = c.getViaLaneID()
                    break
            else:
                if outs:
                    nxt = outs[0].getViaLaneID()
            via = nxt
        return chain

    def connections(self, from_edge_id: str, to_edge_id: str) -> list[Any]:
        """All connections from one (non-internal) edge to another."""
        if not (self.has_edge(from_edge_id) and self.has_edge(to_edge_id)):
            return []
        return list(self.edge(from_edge_id).getConnections(self.edge(to_edge_id)))


# --------------------------------------------------------------------------------------------------
# Metric 1: route connectivity
# --------------------------------------------------------------------------------------------------


def route_connectivity(index: NetIndex, edges: Sequence[str]) -> tuple[bool, str]:
    """Whether each consecutive pair of route edges is connected; ``(ok, reason)``.

    An empty route, an unknown edge, an internal edge in the route or a missing connection fails.
    A one-edge route is connected.
    """
    if not edges:
        return False, "empty route"
    for e in edges:
        if not index.has_edge(e):
            return False, f"unknown edge {e}"
        if index.edge(e).getFunction() == "internal":
            return False, f"internal edge {e} in route"
    for a, b in zip(edges[:-1], edges[1:]):
        if index.edge(b) not in index.edge(a).getOutgoing():
            return False, f"no connection {a} -> {b}"
    return True, ""


# --------------------------------------------------------------------------------------------------
# Metric 2: points in route lanes
# --------------------------------------------------------------------------------------------------


def route_lanes(index: NetIndex, edges: Sequence[str]) -> list[Any]:
    """The lanes of a route: every lane of its (known) edges plus the internal lanes of every
    connection from edge i to edge i+1, via chains included. Unknown edges are skipped."""
    lanes: list[Any] = []
    seen: set[str] = set()

    def add(lane: Any) -> None:
        if lane.getID() not in seen:
            seen.add(lane.getID())
            lanes.append(lane)

    known = [e for e in edges if index.has_edge(e)]
    for e in known:
        for lane in index.edge(e).getLanes():
            add(lane)
    for a, b in zip(edges[:-1], edges[1:]):
        for conn in index.connections(a, b):
            for lane in index.via_chain(conn):
                add(lane)
    return lanes


def lane_distances(index: NetIndex, points: np.ndarray, lanes: Sequence[Any]) -> tuple[np.ndarray, np.ndarray]:
    """Per point: the smallest ``distance to centre line - width / 2`` over the lanes (negative inside a
    lane) and the smallest plain distance to a centre line. ``inf`` without lanes."""
    pts = np.asarray(points, dtype=float)
    if not len(lanes) or not len(pts):
        return np.full(len(pts), np.inf), np.full(len(pts), np.inf)
    seg_a, seg_b, half = [], [], []
    for lane in lanes:
        a, b = index.segments(lane)
        seg_a.append(a)
        seg_b.append(b)
        half.append(np.full(len(a), lane.getWidth() / 2.0))
    a_all, b_all, h_all = np.concatenate(seg_a), np.concatenate(seg_b), np.concatenate(half)
    excess = np.empty(len(pts))
    centre = np.empty(len(pts))
    chunk = max(1, 2_000_000 // max(1, len(a_all)))  # bound the (N, M) matrix
    for s in range(0, len(pts), chunk):
        d, _ = point_segment_distances(pts[s : s + chunk], a_all, b_all)
        excess[s : s + chunk] = (d - h_all[None, :]).min(axis=1)
        centre[s : s + chunk] = d.min(axis=1)
    return excess, centre


def points_in_lanes(
    index: NetIndex, points: np.ndarray, lanes: Sequence[Any], margin: float = LANE_MARGIN_M
) -> np.ndarray:
    """Boolean mask ``(N,)``: point within ``width / 2 + margin`` of the centre line of any lane."""
    excess, _ = lane_distances(index, points, lanes)
    return excess <= margin


# --------------------------------------------------------------------------------------------------
# Metric 3: route length along lanes vs recorded path length
# --------------------------------------------------------------------------------------------------


@dataclass
class LaneChain:
    """The lane polylines a track follows along its route, as one list of segments.

    ``seg_start`` is the arc length at each segment's start. Consecutive pieces (edge lane, internal
    lanes, next edge lane) are joined without a connecting segment, so a lateral jump between two lanes
    (lane change at a connection) adds no length.
    """

    lane_ids: list[str]
    seg_a: np.ndarray
    seg_b: np.ndarray
    seg_len: np.ndarray
    seg_start: np.ndarray
    #: number of segments of each lane of ``lane_ids`` (they follow each other in ``seg_a``/``seg_b``)
    piece_sizes: tuple[int, ...] = ()

    @property
    def length(self) -> float:
        """Total arc length of the chain."""
        return float(self.seg_len.sum())

    def piece_lengths(self) -> np.ndarray:
        """Arc length of each lane of ``lane_ids``, in order (``piece_sizes`` segments each; without
        them, one piece holding every segment)."""
        if not self.piece_sizes:
            return np.array([self.length])
        return np.add.reduceat(self.seg_len, np.concatenate([[0], np.cumsum(self.piece_sizes)[:-1]]).astype(int))


def choose_lane(index: NetIndex, edge: Any, points: np.ndarray, margin: float = LANE_MARGIN_M) -> Any:
    """The lane of a (multi-lane) edge closest to a track.

    Points within ``max half width + margin`` of the edge vote for their nearest lane (ties: smaller mean
    distance of those points); with no such point, the lane nearest to any point wins.
    """
    lanes = edge.getLanes()
    if len(lanes) == 1:
        return lanes[0]
    dist = np.vstack([distances_to_polyline(points, lane.getShape()) for lane in lanes])  # (L, N)
    near = dist.min(axis=0) <= max(lane.getWidth() for lane in lanes) / 2.0 + margin
    if near.any():
        dn = dist[:, near]
        votes = np.bincount(dn.argmin(axis=0), minlength=len(lanes))
        best = np.flatnonzero(votes == votes.max())
        return lanes[int(best[np.argmin(dn[best].mean(axis=1))])]
    return lanes[int(dist.min(axis=1).argmin())]


def build_lane_chain(index: NetIndex, edges: Sequence[str], points: np.ndarray) -> LaneChain:
    """Chain of lane shapes along a route for one track: per edge the lane closest to the track, then the
    internal lanes of the connection to the next edge (preferring the connection between the chosen
    lanes, then any from the chosen lane, then any to the chosen next lane, then any between the edges).
    Unknown edges are skipped."""
    known = [e for e in edges if index.has_edge(e)]
    chosen = [choose_lane(index, index.edge(e), points) for e in known]
    pieces: list[Any] = []
    for i, lane in enumerate(chosen):
        pieces.append(lane)
        if i + 1 == len(chosen):
            break
        nxt = chosen[i + 1]
        conns = index.connections(known[i], known[i + 1])
        if not conns:
            continue
        ranked = sorted(
            conns,
            key=lambda c: (c.getFromLane() is not lane, c.getToLane() is not nxt),
        )
        pieces.extend(index.via_chain(ranked[0]))
    seg_a, seg_b = [], []
    for lane in pieces:
        a, b = index.segments(lane)
        seg_a.append(a)
        seg_b.append(b)
    a_all = np.concatenate(seg_a) if seg_a else np.zeros((0, 2))
    b_all = np.concatenate(seg_b) if seg_b else np.zeros((0, 2))
    seg_len = np.linalg.norm(b_all - a_all, axis=1)
    seg_start = np.concatenate([[0.0], np.cumsum(seg_len)[:-1]]) if len(seg_len) else np.zeros(0)
    return LaneChain([p.getID() for p in pieces], a_all, b_all, seg_len, seg_start, tuple(len(a) for a in seg_a))


def monotone_projection(chain: LaneChain, points: np.ndarray) -> np.ndarray:
    """Arc positions of the points on the chain, with segment indices non-decreasing along the track.

    Minimises the summed point-to-segment distance over monotone segment assignments (dynamic
    programming, O(N*M)); this keeps a roundabout's entry and exit, or any loop, from being confused
    with each other the way an unconstrained nearest projection would.
    """
    pts = np.asarray(points, dtype=float)
    if len(chain.seg_len) == 0:
        raise ValueError("empty lane chain")
    d, t = point_segment_distances(pts, chain.seg_a, chain.seg_b)
    n, m = d.shape
    back = np.zeros((n, m), dtype=np.int64)
    cost = d[0].copy()
    idx = np.arange(m)
    for k in range(1, n):
        pmin = np.minimum.accumulate(cost)
        back[k] = np.maximum.accumulate(np.where(cost <= pmin, idx, 0))
        cost = d[k] + pmin
    j = np.empty(n, dtype=np.int64)
    j[-1] = int(cost.argmin())
    for k in range(n - 1, 0, -1):
        j[k - 1] = back[k, j[k]]
    rows = np.arange(n)
    return chain.seg_start[j] + t[rows, j] * chain.seg_len[j]


def _project_on_route(index: NetIndex, edges: Sequence[str], points: np.ndarray
                      ) -> tuple[LaneChain, np.ndarray, np.ndarray] | None:
    """(lane chain, the points projected, their monotone arc positions on the chain); ``None`` when no
    route edge is known or there are no points. Long tracks are thinned to ``MAX_PROJECTION_POINTS``
    (first and last point always kept)."""
    pts = np.asarray(points, dtype=float)
    chain = build_lane_chain(index, edges, pts)
    if len(chain.seg_len) == 0 or len(pts) == 0:
        return None
    if len(pts) > MAX_PROJECTION_POINTS:
        keep = np.unique(np.linspace(0, len(pts) - 1, MAX_PROJECTION_POINTS).round().astype(int))
        pts = pts[keep]
    return chain, pts, monotone_projection(chain, pts)


def route_length_along_lanes(index: NetIndex, edges: Sequence[str], points: np.ndarray) -> float | None:
    """Arc length along the route's lane chain between the projections of the first and last point.

    ``None`` when no route edge is known. Long tracks are thinned to ``MAX_PROJECTION_POINTS`` (first
    and last point always kept) for the projection.
    """
    projected = _project_on_route(index, edges, points)
    return None if projected is None else _along(projected)


def _along(projected: tuple[LaneChain, np.ndarray, np.ndarray]) -> float:
    """The arc length between the first and the last projected point (never negative)."""
    s = projected[2]
    return max(0.0, float(s[-1] - s[0]))


def route_length_excess_by_lane(index: NetIndex, edges: Sequence[str], points: np.ndarray) -> dict[str, float]:
    """Where a route's length differs from its track's: per lane of the chain (edge lanes and internal
    lanes), the arc length the track's points advance along it minus the recorded chord length between
    those points (each step between consecutive projected points counts for the lane holding the middle
    of its arc). Positive: the lane is longer than what was driven there. The values sum to the along-lane
    length minus the recorded length of the (thinned) points; empty when the route has no known edge."""
    return _excess_by_lane(_project_on_route(index, edges, points))


def _excess_by_lane(projected: tuple[LaneChain, np.ndarray, np.ndarray] | None) -> dict[str, float]:
    """:func:`route_length_excess_by_lane` of a route projection (:func:`_project_on_route`)."""
    if projected is None or len(projected[1]) < 2:
        return {}
    chain, pts, s = projected
    ends = np.cumsum(chain.piece_lengths())
    mid = 0.5 * (s[1:] + s[:-1])
    piece = np.minimum(np.searchsorted(ends, mid, side="right"), len(ends) - 1)
    excess = np.diff(s) - np.linalg.norm(np.diff(pts, axis=0), axis=1)
    out: dict[str, float] = {}
    for k in np.unique(piece):
        lane = chain.lane_ids[int(k)]
        out[lane] = out.get(lane, 0.0) + float(excess[piece == k].sum())
    return out


def route_length_error_signed(index: NetIndex, edges: Sequence[str], points: np.ndarray) -> float | None:
    """``route length along lanes / recorded path length - 1`` (positive: the route is longer than the
    recorded path); ``None`` when the recorded path is shorter than ``MIN_PATH_LENGTH_M`` or the route
    has no known edge."""
    return _signed_error_and_projection(index, edges, points)[0]


def _signed_error_and_projection(index: NetIndex, edges: Sequence[str], points: np.ndarray
                                 ) -> tuple[float | None, tuple[LaneChain, np.ndarray, np.ndarray] | None]:
    """:func:`route_length_error_signed` and the route projection it was measured on (``None`` where
    the path is too short to measure or the route has no known edge), for callers that need both."""
    recorded = recorded_path_length(points)
    if recorded < MIN_PATH_LENGTH_M:
        return None, None
    projected = _project_on_route(index, edges, points)
    if projected is None:
        return None, None
    return _along(projected) / recorded - 1.0, projected


def route_length_error(index: NetIndex, edges: Sequence[str], points: np.ndarray) -> float | None:
    """``|route length along lanes / recorded path length - 1|``; ``None`` when the recorded path is
    shorter than ``MIN_PATH_LENGTH_M`` or the route has no known edge."""
    signed = route_length_error_signed(index, edges, points)
    return None if signed is None else abs(signed)


def route_turnaround(index: NetIndex, edges: Sequence[str]) -> bool:
    """Whether a connection between two consecutive route edges is a turnaround (direction ``t``)."""
    return any(
        c.getDirection() == "t" for a, b in zip(edges[:-1], edges[1:]) for c in index.connections(a, b)
    )


