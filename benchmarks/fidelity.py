#!/usr/bin/env python3
"""Fidelity benchmark of converted INTERACTION scenarios (Lanelet2 map + track CSVs -> SUMO).

The benchmark is independent of the converter's code but for one reader: it imports only
:mod:`converters.request_table` (and the Lanelet2 map reader it uses) for metric 4. It reads the
converter's *output* (``DIR/<scene>.net.xml`` with sumolib, ``DIR/recordings/NNN.rou.xml`` with lxml)
and the dataset *input* (``ROOT/maps/<scene>.osm`` with lxml, projected like Lanelet2 with pyproj; the
track CSVs with the csv module and numpy) and measures, per scene and recording:

1. route connectivity   - share of the CSV's vehicle tracks whose route has connected consecutive edges
2. points in route lanes - share of recorded points lying within the lanes (and junction-internal lanes)
                           of their track's route: of all points (informative) and of the points inside
                           some lanelet polygon of the map (target)
3. route length error   - |route length along lanes / recorded path length - 1| (median and p90): of
                           whole tracks (informative) and of each track from its first to its last
                           point inside some lanelet polygon (target; a route cannot run where the map
                           has no lanelet), and the routes more than 30 % longer than the recorded
                           path; routes through a turnaround connection (informative); per scene, the
                           lanes that add most to the difference (summed along-lane minus recorded
                           length over the tracks, informative: where a network's lanes depart from
                           what was driven)
4. right of way         - every (yield lanelet, priority lanelet) pair of every Lanelet2 ``right_of_way``
                           element, judged as SUMO applies it: from the junctions' request tables (foes
                           and response) for every conflicting link pair (:mod:`converters.request_table`;
                           lanelets matched to links by the lanes' ``lanelet`` and the connections' ``via``
                           records, not by the converter's right-of-way annotations); an element holds when
                           none of its pairs is inverted, unordered, unguarded (no foes) or missing
5. conversion time      - optional wall time of ``shail-sumo convert-scenario`` pinned to one core
6. lanes of the net     - every lane's length matches its shape's; every internal lane stays within its
                           junction's lanelet polygons (grown by 1 m), except connections inferred from
                           traffic (counted)

Run ``python benchmarks/fidelity.py --help`` (or see ``benchmarks/README.md``). The process exits 0
whenever the measurement itself ran, also when targets are missed; failures are marked in the table
and in the JSON report.
"""

from __future__ import annotations

import argparse
import csv
import json
import math
import os
import re
import shutil
import subprocess
import sys
import tempfile
import time
from collections.abc import Sequence
from dataclasses import asdict, dataclass, field
from pathlib import Path
from typing import Any

import numpy as np
import sumolib
from lxml import etree

# --------------------------------------------------------------------------------------------------
# Targets and constants
# --------------------------------------------------------------------------------------------------

#: Minimum share of connected routes (of all vehicle tracks in the CSV), per scene; others use DEFAULT.
CONNECTIVITY_TARGETS: dict[str, float] = {
    "DR_USA_Roundabout_FT": 0.99,
    "DR_USA_Roundabout_EP": 0.98,
    "DR_USA_Intersection_EP0": 0.98,
    "DR_USA_Intersection_MA": 0.98,
}
DEFAULT_CONNECTIVITY_TARGET: float = 0.98
#: Minimum share of recorded points inside their route's lanes.
POINTS_IN_LANES_TARGET: float = 0.99
#: Maximum median relative route length error.
LENGTH_ERROR_MEDIAN_TARGET: float = 0.05
#: Maximum conversion wall time (s) on one core, for the scene it is stated for (FT with 5 recordings).
CONVERSION_TIME_TARGETS: dict[str, float] = {"DR_USA_Roundabout_FT": 10.0}

#: Number of ``type=regulatory_element, subtype=right_of_way`` relations in the shared maps.
EXPECTED_RIGHT_OF_WAY_COUNTS: dict[str, int] = {
    "DR_USA_Roundabout_FT": 7,
    "DR_USA_Roundabout_EP": 4,
    "DR_USA_Intersection_EP0": 2,
    "DR_USA_Intersection_MA": 1,
}

#: A point is inside a lane when its distance to the lane's centre line is <= width / 2 + this margin.
LANE_MARGIN_M: float = 0.5
#: Maximum 90th percentile of the relative route length error.
LENGTH_ERROR_P90_TARGET: float = 0.10
#: A route is "longer" when along-lane length / recorded length - 1 exceeds this; target: no such route.
ROUTE_LONGER_LIMIT: float = 0.30
#: Minimum share of the recorded points inside some lanelet of the map that lie within their route's lanes.
POINTS_ON_MAP_TARGET: float = 0.99
#: A lane's length may differ from its shape's length by max(this, LANE_LENGTH_TOLERANCE_REL * shape).
LANE_LENGTH_TOLERANCE_M: float = 0.5
LANE_LENGTH_TOLERANCE_REL: float = 0.05
#: An internal lane may leave the union of its junction's lanelet polygons by at most this (m) ...
INTERNAL_TOLERANCE_M: float = 1.0
#: ... checked at points this far apart (m) along its shape.
INTERNAL_STEP_M: float = 0.5
#: Worst lanes kept in the report (lane length check).
WORST_LANES_KEPT: int = 5
#: Tracks whose recorded path is shorter than this are left out of the length metric (parked cars:
#: the ratio of two near-zero lengths says nothing).
MIN_PATH_LENGTH_M: float = 5.0
#: Half width of the informative, width-independent variant of the points metric (a 3.5 m lane).
FIXED_HALF_WIDTH_M: float = 1.75
#: The monotone projection of the length metric uses at most this many points per track.
MAX_PROJECTION_POINTS: int = 400
#: ``agent_type`` values that are vehicles (pedestrian / bicycle tracks are not routed).
VEHICLE_AGENT_TYPES: frozenset[str] = frozenset({"car", "truck"})

#: SUMO link states that yield (minor ``m``, stop ``s``, all-way stop ``w``, traffic light off and
#: blinking ``o``). ``=`` (equal / right-before-left) and ``Z`` (zipper) do not make one stream yield to
#: the other, so they do not count as minor here.
MINOR_LINK_STATES: frozenset[str] = frozenset({"m", "s", "w", "o"})
#: SUMO link states of a prioritised stream.
MAJOR_LINK_STATES: frozenset[str] = frozenset({"M"})

#: Scenes and recordings measured by ``--all`` when their CSVs are present.
ALL_SCENES: dict[str, list[int]] = {
    "DR_USA_Roundabout_FT": [0, 1, 2, 3, 4],
    "DR_USA_Roundabout_EP": [0, 1, 2, 3, 4],
    "DR_USA_Intersection_EP0": [0],
    "DR_USA_Intersection_MA": [0],
}

_REPO_ROOT = Path(__file__).resolve().parents[1]
_INTERNAL_CHAIN_MAX = 16  # guard against malformed via chains


class BenchmarkError(Exception):
    """The benchmark cannot measure (missing input file, inconsistent reference data)."""


# --------------------------------------------------------------------------------------------------
# Inputs: recordings, tracks, routes, regulatory elements
# --------------------------------------------------------------------------------------------------


def parse_recordings(spec: str) -> list[int]:
    """Parse a recording selection like ``"0-4"``, ``"3"`` or ``"0,2,4-5"`` into sorted numbers."""
    out: set[int] = set()
    for part in spec.split(","):
        part = part.strip()
        if not part:
            continue
        if "-" in part:
            lo, hi = (int(x) for x in part.split("-", 1))
            if hi < lo:
                raise ValueError(f"recording range {part!r} is reversed")
            out.update(range(lo, hi + 1))
        else:
            out.add(int(part))
    if not out:
        raise ValueError(f"empty recording selection {spec!r}")
    return sorted(out)


def format_recordings(recordings: Sequence[int]) -> str:
    """Inverse of :func:`parse_recordings` for the CLI of the converter (``0-4`` or ``0,2``)."""
    recs = sorted(recordings)
    if recs and recs == list(range(recs[0], recs[-1] + 1)) and len(recs) > 1:
        return f"{recs[0]}-{recs[-1]}"
    return ",".join(str(r) for r in recs)


def track_csv_path(data_root: Path, scene: str, recording: int) -> Path:
    """``ROOT/recorded_trackfiles/<scene>/vehicle_tracks_NNN.csv``."""
    return data_root / "recorded_trackfiles" / scene / f"vehicle_tracks_{recording:03d}.csv"


def available_recordings(data_root: Path, scene: str) -> list[int]:
    """Recording numbers whose track CSV exists for ``scene`` under ``data_root``."""
    folder = data_root / "recorded_trackfiles" / scene
    found = []
    for path in folder.glob("vehicle_tracks_*.csv"):
        m = re.fullmatch(r"vehicle_tracks_(\d+)\.csv", path.name)
        if m:
            found.append(int(m.group(1)))
    return sorted(found)


def load_vehicle_tracks(csv_path: Path) -> dict[int, np.ndarray]:
    """Read the vehicle tracks of one recording: ``track_id -> (N, 2)`` centre positions in frame order.

    Rows whose ``agent_type`` is not car/truck are dropped. CSVs without an ``agent_type`` column (some
    published copies) are taken as vehicles only.
    """
    if not csv_path.is_file():
        raise BenchmarkError(f"track CSV {csv_path} not found")
    with csv_path.open(newline="", encoding="utf-8") as fh:
        reader = csv.reader(fh)
        header = [h.strip() for h in next(reader)]
        try:
            i_id, i_frame, i_x, i_y = (header.index(k) for k in ("track_id", "frame_id", "x", "y"))
        except ValueError as exc:
            raise BenchmarkError(f"{csv_path}: header {header} lacks track_id/frame_id/x/y") from exc
        i_type = header.index("agent_type") if "agent_type" in header else None
        ids: list[int] = []
        frames: list[int] = []
        xs: list[float] = []
        ys: list[float] = []
        for row in reader:
            if not row:
                continue
            if i_type is not None and row[i_type].strip().lower() not in VEHICLE_AGENT_TYPES:
                continue
            ids.append(int(row[i_id]))
            frames.append(int(row[i_frame]))
            xs.append(float(row[i_x]))
            ys.append(float(row[i_y]))
    if not ids:
        return {}
    id_arr = np.asarray(ids, dtype=np.int64)
    frame_arr = np.asarray(frames, dtype=np.int64)
    xy = np.column_stack([np.asarray(xs), np.asarray(ys)])
    order = np.lexsort((frame_arr, id_arr))
    id_arr, xy = id_arr[order], xy[order]
    starts = np.flatnonzero(np.r_[True, id_arr[1:] != id_arr[:-1]])
    ends = np.r_[starts[1:], len(id_arr)]
    return {int(id_arr[s]): xy[s:e] for s, e in zip(starts, ends)}


def _vehicle_track_id(vehicle_id: str) -> int | None:
    """Track id of a vehicle id: the id itself when numeric, else its trailing number (``car_12``)."""
    if vehicle_id.isdigit():
        return int(vehicle_id)
    m = re.search(r"(\d+)$", vehicle_id)
    return int(m.group(1)) if m else None


def load_routes(rou_path: Path) -> dict[int, list[str]]:
    """Read ``track_id -> route edge ids`` from a SUMO route file.

    Supports a nested ``<route edges=...>`` in the ``<vehicle>`` and a ``route="id"`` reference to a
    top-level ``<route>``. Vehicles without resolvable edges map to an empty list.
    """
    if not rou_path.is_file():
        raise BenchmarkError(f"route file {rou_path} not found")
    root = etree.parse(str(rou_path)).getroot()
    named: dict[str, list[str]] = {
        r.get("id"): r.get("edges", "").split() for r in root.findall("route") if r.get("id")
    }
    routes: dict[int, list[str]] = {}
    for veh in root.iter("vehicle"):
        tid = _vehicle_track_id(veh.get("id", ""))
        if tid is None:
            continue
        nested = veh.find("route")
        if nested is not None:
            edges = nested.get("edges", "").split()
        else:
            edges = list(named.get(veh.get("route", ""), []))
        routes[tid] = edges
    return routes


@dataclass(frozen=True)
class RightOfWayElement:
    """A Lanelet2 ``right_of_way`` regulatory element: lanelets that yield and lanelets they yield to."""

    element_id: str
    yield_lanelets: tuple[str, ...]
    right_of_way_lanelets: tuple[str, ...]


def parse_right_of_way(osm_path: Path) -> list[RightOfWayElement]:
    """All ``type=regulatory_element, subtype=right_of_way`` relations of a Lanelet2 OSM file."""
    if not osm_path.is_file():
        raise BenchmarkError(f"map {osm_path} not found")
    root = etree.parse(str(osm_path)).getroot()
    elements: list[RightOfWayElement] = []
    for rel in root.iter("relation"):
        tags = {t.get("k"): t.get("v") for t in rel.findall("tag")}
        if tags.get("type") != "regulatory_element" or tags.get("subtype") != "right_of_way":
            continue
        yields: list[str] = []
        rows: list[str] = []
        for m in rel.findall("member"):
            if m.get("type") != "relation":
                continue
            if m.get("role") == "yield":
                yields.append(m.get("ref", ""))
            elif m.get("role") == "right_of_way":
                rows.append(m.get("ref", ""))
        elements.append(RightOfWayElement(rel.get("id", ""), tuple(yields), tuple(rows)))
    return elements


def check_expected_right_of_way_count(scene: str, elements: Sequence[RightOfWayElement]) -> None:
    """Raise :class:`BenchmarkError` when a shared map's element count differs from the known count."""
    expected = EXPECTED_RIGHT_OF_WAY_COUNTS.get(scene)
    if expected is not None and len(elements) != expected:
        raise BenchmarkError(
            f"{scene}: parsed {len(elements)} right_of_way elements, expected {expected}; "
            "the OSM parser of the benchmark or the map file is wrong"
        )


_EARTH_M_PER_DEG = 111_320.0
#: Bound end points closer than this (m) make two lanelets successive (lanelet topology of the map).
SUCCESSOR_TOLERANCE_M: float = 0.5


@dataclass(frozen=True)
class LaneletEnds:
    """Start and end points (m, local equirectangular) of a lanelet's left and right bound, oriented
    in the driving direction (the left bound lies left of the right bound)."""

    left_start: tuple[float, float]
    left_end: tuple[float, float]
    right_start: tuple[float, float]
    right_end: tuple[float, float]


def _signed_area(poly: np.ndarray) -> float:
    """Shoelace area of a closed polygon (positive when counter-clockwise)."""
    x, y = poly[:, 0], poly[:, 1]
    return 0.5 * float(np.dot(x, np.roll(y, -1)) - np.dot(y, np.roll(x, -1)))


def _osm_root(osm_path: Path) -> Any:
    """Parsed root element of a Lanelet2 OSM file."""
    if not osm_path.is_file():
        raise BenchmarkError(f"map {osm_path} not found")
    return etree.parse(str(osm_path)).getroot()


#: ``project(lat, lon) -> (N, 2)`` metric coordinates of arrays of latitudes and longitudes.
Projection = Any


def equirectangular_projection(lat0: float) -> Projection:
    """Local equirectangular projection around latitude ``lat0`` (good for end matching, ~0.1 % off)."""
    kx = _EARTH_M_PER_DEG * math.cos(math.radians(lat0))

    def project(lat: np.ndarray, lon: np.ndarray) -> np.ndarray:
        return np.column_stack([np.asarray(lon, dtype=float) * kx, np.asarray(lat, dtype=float) * _EARTH_M_PER_DEG])

    return project


def utm_projection(lat0: float = 0.0, lon0: float = 0.0) -> Projection:
    """The dataset's (Lanelet2 ``UtmProjector``'s) metric frame: the WGS84 / UTM zone of the origin
    (``EPSG:326<zone>`` north of the equator, ``327<zone>`` south), minus the origin's own UTM
    coordinates. INTERACTION's origin is lat 0, lon 0 (``EPSG:32631``); x, y then equal the track CSV's
    x, y and the converted net's."""
    from pyproj import Transformer

    zone = int(math.floor((lon0 + 180.0) / 6.0)) % 60 + 1
    epsg = f"EPSG:{326 if lat0 >= 0.0 else 327}{zone:02d}"
    fwd = Transformer.from_crs("EPSG:4326", epsg, always_xy=True)
    ox, oy = fwd.transform(lon0, lat0)

    def project(lat: np.ndarray, lon: np.ndarray) -> np.ndarray:
        x, y = fwd.transform(np.asarray(lon, dtype=float), np.asarray(lat, dtype=float))
        return np.column_stack([np.asarray(x, dtype=float) - ox, np.asarray(y, dtype=float) - oy])

    return project


def _osm_node_latlon(root: Any) -> tuple[list[str], np.ndarray]:
    """Node ids and their ``(lat, lon)`` rows."""
    ids: list[str] = []
    rows: list[tuple[float, float]] = []
    for n in root.iter("node"):
        ids.append(n.get("id", ""))
        rows.append((float(n.get("lat", "nan")), float(n.get("lon", "nan"))))
    return ids, np.asarray(rows, dtype=float).reshape(-1, 2)


def _osm_ways(root: Any, project: Projection, ids: list[str], latlon: np.ndarray) -> dict[str, np.ndarray]:
    """``way id -> (K, 2)`` projected points of every way (unknown node refs skipped)."""
    xy = project(latlon[:, 0], latlon[:, 1]) if len(ids) else np.zeros((0, 2))
    pos = dict(zip(ids, xy))
    ways: dict[str, np.ndarray] = {}
    for w in root.iter("way"):
        pts = [pos[nd.get("ref", "")] for nd in w.findall("nd") if nd.get("ref", "") in pos]
        if pts:
            ways[w.get("id", "")] = np.asarray(pts, dtype=float)
    return ways


def oriented_lanelet_bounds(root: Any, ways: dict[str, np.ndarray]) -> dict[str, tuple[np.ndarray, np.ndarray]]:
    """``lanelet id -> (left, right)`` bound polylines of every ``type=lanelet`` relation, both in the
    driving direction with the left bound to the left.

    The left bound is reversed when it runs against the right bound; both are reversed when the left
    bound then lies to the right (negative signed area of right + reversed left). Lanelets lacking a
    bound way are left out.
    """
    out: dict[str, tuple[np.ndarray, np.ndarray]] = {}
    for rel in root.iter("relation"):
        tags = {t.get("k"): t.get("v") for t in rel.findall("tag")}
        if tags.get("type") != "lanelet":
            continue
        bounds = {m.get("role"): m.get("ref", "") for m in rel.findall("member") if m.get("type") == "way"}
        left, right = ways.get(bounds.get("left", "")), ways.get(bounds.get("right", ""))
        if left is None or right is None:
            continue
        same = np.linalg.norm(left[0] - right[0]) + np.linalg.norm(left[-1] - right[-1])
        crossed = np.linalg.norm(left[0] - right[-1]) + np.linalg.norm(left[-1] - right[0])
        if crossed < same:
            left = left[::-1]
        if _signed_area(np.vstack([right, left[::-1]])) < 0.0:
            left, right = left[::-1], right[::-1]
        out[rel.get("id", "")] = (left, right)
    return out


def parse_lanelet_ends(osm_path: Path) -> dict[str, LaneletEnds]:
    """Bound end points of every ``type=lanelet`` relation of a Lanelet2 OSM file.

    Coordinates are a local equirectangular projection of lat/lon (enough for matching end points and
    for the orientation sign); the bounds are oriented by :func:`oriented_lanelet_bounds`.
    """
    root = _osm_root(osm_path)
    ids, latlon = _osm_node_latlon(root)
    lat0 = float(np.nanmean(latlon[:, 0])) if len(ids) else 0.0
    ways = _osm_ways(root, equirectangular_projection(lat0), ids, latlon)
    return {
        ll: LaneletEnds(tuple(left[0]), tuple(left[-1]), tuple(right[0]), tuple(right[-1]))
        for ll, (left, right) in oriented_lanelet_bounds(root, ways).items()
    }


def parse_lanelet_polygons(osm_path: Path, lat0: float = 0.0, lon0: float = 0.0) -> dict[str, np.ndarray]:
    """``lanelet id -> (K, 2)`` polygon ring (left bound, then the right bound reversed; not closed)
    of every ``type=lanelet`` relation, in the dataset's metric frame (:func:`utm_projection` of the
    origin ``lat0, lon0``; INTERACTION: 0, 0), i.e. the frame of the track CSVs and the SUMO net."""
    root = _osm_root(osm_path)
    ids, latlon = _osm_node_latlon(root)
    ways = _osm_ways(root, utm_projection(lat0, lon0), ids, latlon)
    return {
        ll: np.vstack([left, right[::-1]]) for ll, (left, right) in oriented_lanelet_bounds(root, ways).items()
    }


def lanelet_successors(
    ends: dict[str, LaneletEnds], tol: float = SUCCESSOR_TOLERANCE_M
) -> dict[str, list[str]]:
    """``lanelet -> successor lanelets``: B follows A when A's bounds end where B's bounds start."""
    ids = list(ends)
    if not ids:
        return {}
    end_l = np.array([ends[i].left_end for i in ids])
    end_r = np.array([ends[i].right_end for i in ids])
    start_l = np.array([ends[i].left_start for i in ids])
    start_r = np.array([ends[i].right_start for i in ids])
    dl = np.linalg.norm(end_l[:, None, :] - start_l[None, :, :], axis=2)
    dr = np.linalg.norm(end_r[:, None, :] - start_r[None, :, :], axis=2)
    match = (dl <= tol) & (dr <= tol)
    np.fill_diagonal(match, False)
    return {ids[a]: [ids[b] for b in np.flatnonzero(match[a])] for a in range(len(ids))}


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


# --------------------------------------------------------------------------------------------------
# Scene-level lane checks: lane lengths, internal lanes inside their junction's lanelets
# --------------------------------------------------------------------------------------------------


def lane_length_tolerance(shape_length: float) -> float:
    """Largest accepted ``|length - shape length|`` of a lane: max(0.5 m, 5 %)."""
    return max(LANE_LENGTH_TOLERANCE_M, LANE_LENGTH_TOLERANCE_REL * shape_length)


def lanes_off_length(net: Any) -> tuple[int, list[tuple[str, float, float]]]:
    """``(lanes, [(lane id, length, shape length), ...])``: every lane of the net (normal and internal)
    and those whose ``length`` differs from their shape's polyline length by more than
    :func:`lane_length_tolerance`, worst (largest difference) first. Same rule as ``lane_lengths.py``."""
    n = 0
    bad: list[tuple[str, float, float]] = []
    for edge in net.getEdges(withInternal=True):
        for lane in edge.getLanes():
            n += 1
            own = polyline_length(lane.getShape())
            if abs(lane.getLength() - own) > lane_length_tolerance(own):
                bad.append((lane.getID(), float(lane.getLength()), own))
    return n, sorted(bad, key=lambda b: -abs(b[1] - b[2]))


def _lanelet_ids(value: str | None) -> list[str]:
    """Lanelet ids of a ``lanelet`` / ``via`` param (separated by spaces, commas or semicolons)."""
    if value is None:
        return []
    return [ll for ll in re.split(r"[\s,;]+", str(value).strip()) if ll]


def is_inferred(connection: Any) -> bool:
    """Whether the converter inferred this connection from recorded traffic (param ``inferred``)."""
    return connection.getParam("inferred") is not None


@dataclass
class InternalLaneCheck:
    """Internal lanes against the lanelet polygons of their junction (see :func:`check_internal_lanes`)."""

    internal_lanes: int = 0  # internal lanes checked (of connections the map has lanelets for)
    outside: list[dict[str, Any]] = field(default_factory=list)  # worst first
    inferred_connections: list[str] = field(default_factory=list)  # "from_lane->to_lane@junction"
    unchecked_lanes: int = 0  # internal lanes that only inferred connections use


def check_internal_lanes(
    index: NetIndex,
    polygons: dict[str, np.ndarray],
    tolerance: float = INTERNAL_TOLERANCE_M,
    step: float = INTERNAL_STEP_M,
) -> InternalLaneCheck:
    """Every internal lane's shape, densified every ``step`` m, against the union of its junction's
    lanelet polygons grown by ``tolerance``.

    A junction's lanelets: for every connection at the junction (from a non-internal edge ending there),
    the lanelets of its from-lane and to-lane (lane param ``lanelet``) and those it passes inside
    (connection param ``via``). The internal lanes of a connection are its via chain. A lane is outside
    when some point lies more than ``tolerance`` outside every one of those polygons. Internal lanes used
    only by inferred connections (param ``inferred``: the converter added them from recorded traffic,
    where the map has no lanelet) are not checked; the inferred connections are listed.
    """
    res = InternalLaneCheck()
    junction_lanelets: dict[str, set[str]] = {}
    lane_uses: dict[str, dict[str, Any]] = {}  # internal lane id -> lane, junction, connections
    for edge in index.net.getEdges(withInternal=False):
        jid = edge.getToNode().getID()
        for lane in edge.getLanes():
            for conn in lane.getOutgoing():
                lls = junction_lanelets.setdefault(jid, set())
                lls.update(_lanelet_ids(conn.getFromLane().getParam("lanelet")))
                lls.update(_lanelet_ids(conn.getToLane().getParam("lanelet")))
                lls.update(_lanelet_ids(conn.getParam("via")))
                inferred = is_inferred(conn)
                label = f"{conn.getFromLane().getID()}->{conn.getToLane().getID()}"
                if inferred:
                    res.inferred_connections.append(f"{label}@{jid}")
                for il in index.via_chain(conn):
                    use = lane_uses.setdefault(il.getID(), {"lane": il, "junction": jid, "held": [], "inferred": []})
                    use["inferred" if inferred else "held"].append(label)
    for lid in sorted(lane_uses):
        use = lane_uses[lid]
        if not use["held"]:
            res.unchecked_lanes += 1
            continue
        res.internal_lanes += 1
        jid = use["junction"]
        rings = [polygons[ll] for ll in sorted(junction_lanelets.get(jid, ())) if ll in polygons]
        pts = densify_polyline(use["lane"].getShape(), step)
        if not rings:
            res.outside.append({"lane": lid, "junction": jid, "connections": use["held"],
                                "max_outside_m": None, "reason": "no lanelet polygon of the junction in the map"})
            continue
        dist = distance_outside_polygons(pts, rings)
        worst = float(dist.max()) if len(dist) else 0.0
        if worst > tolerance:
            k = int(dist.argmax())
            res.outside.append({
                "lane": lid, "junction": jid, "connections": use["held"],
                "max_outside_m": round(worst, 3), "at": [round(float(pts[k, 0]), 2), round(float(pts[k, 1]), 2)],
                "points_outside": int((dist > tolerance).sum()), "points": int(len(pts)),
                "lanelets": sorted(ll for ll in junction_lanelets.get(jid, ()) if ll in polygons),
            })
    res.outside.sort(key=lambda d: -(math.inf if d["max_outside_m"] is None else d["max_outside_m"]))
    return res


# --------------------------------------------------------------------------------------------------
# Metric 4: right of way
# --------------------------------------------------------------------------------------------------


@dataclass
class RightOfWayResult:
    """Outcome of one right_of_way element: ``passed``, the junction it was checked at and why it failed.

    ``pairs`` (metric 4, :func:`check_right_of_way_pairs`): per (yield, priority) lanelet pair its
    ``verdict``, the ``junctions`` judged and the ``reason``. ``absorbed`` (the link-state view,
    :func:`check_right_of_way`) lists the member lanelets that no lane carries and that were checked
    through the connections from their predecessors' lanes to their successors' lanes instead.
    """

    element_id: str
    passed: bool
    reason: str
    junction: str | None = None
    absorbed: list[str] = field(default_factory=list)
    pairs: list[dict[str, Any]] = field(default_factory=list)


def check_right_of_way_pairs(
    net_path: Path, osm_path: Path, elements: Sequence[RightOfWayElement],
    edge_lanelets: dict[str, list[int]] | None = None,
) -> list[RightOfWayResult]:
    """Metric 4: every (yield, priority) pair of every element judged from the junctions' request tables
    (:func:`converters.request_table.check_pairs`, lanelets matched by the converter's records). An
    element passes when it has pairs and none fails (inverted, unordered, not foes, missing); one the
    map reader dropped has no pairs and fails. ``edge_lanelets``: the manifest's ``network.edges``, for
    nets whose lanes name no lanelet. Raises :class:`BenchmarkError` on a net or map that cannot be read."""
    from converters.lanelet2 import read_lanelet_map
    from converters.request_table import check_pairs, read_request_net
    from shail_sumo.errors import ShailSumoError

    try:
        pairs = check_pairs(read_request_net(net_path, edge_lanelets), read_lanelet_map(osm_path))
    except ShailSumoError as exc:
        raise BenchmarkError(f"right of way: {exc}") from exc
    by_element: dict[str, list[Any]] = {}
    for p in pairs:
        by_element.setdefault(str(p.element), []).append(p)
    out: list[RightOfWayResult] = []
    for el in elements:
        judged = by_element.get(el.element_id, [])
        failing = [p for p in judged if p.failing]
        if not judged:
            reason = "no pair judged: the map reader dropped the element or its members"
        else:
            reason = "; ".join(f"{p.yield_lanelet}/{p.priority_lanelet} {p.verdict}: {p.reason}" for p in failing)
        junctions = sorted({j for p in judged for j in p.junctions})
        out.append(RightOfWayResult(
            el.element_id, bool(judged) and not failing, reason, junctions[0] if len(junctions) == 1 else None,
            pairs=[{"yield": p.yield_lanelet, "priority": p.priority_lanelet, "verdict": p.verdict,
                    "junctions": list(p.junctions), "reason": p.reason} for p in judged]))
    return out


def _conn_label(conn: Any) -> str:
    """``from_lane->to_lane=state`` of a connection, for failure reasons."""
    return f"{conn.getFromLane().getID()}->{conn.getToLane().getID()}={conn.getState()}"


#: An entry of a right-of-way role: an incoming lane and the target lanes its relevant connections
#: lead to (``None``: all its connections).
_RoleEntry = tuple[Any, "frozenset[str] | None"]


def _neighbours_in_net(
    index: NetIndex, lanelet: str, graph: dict[str, list[str]], depth: int = 3
) -> list[str]:
    """Lanelets reachable from ``lanelet`` in ``graph`` (successors or predecessors) that some lane
    carries, walking through lanelets no lane carries (up to ``depth`` steps)."""
    found: list[str] = []
    frontier, seen = [lanelet], {lanelet}
    for _ in range(depth):
        nxt: list[str] = []
        for ll in frontier:
            for nb in graph.get(ll, []):
                if nb in seen:
                    continue
                seen.add(nb)
                (found if index.lanelet_lanes.get(nb) else nxt).append(nb)
        frontier = nxt
    return found


def _role_entries(
    index: NetIndex,
    lanelets: Sequence[str],
    successors: dict[str, list[str]] | None,
    predecessors: dict[str, list[str]] | None,
    absorbed: list[str],
) -> list[_RoleEntry]:
    """Incoming lanes standing for the lanelets of one role (see :func:`check_right_of_way`)."""
    entries: list[_RoleEntry] = []
    for ll in lanelets:
        lanes = index.lanelet_lanes.get(ll, [])
        if lanes:
            entries.extend((lane, None) for lane in lanes)
            continue
        if successors is None or predecessors is None:
            continue
        preds = _neighbours_in_net(index, ll, predecessors)
        succs = _neighbours_in_net(index, ll, successors)
        targets = frozenset(lane.getID() for s in succs for lane in index.lanelet_lanes[s])
        if preds and targets:
            absorbed.append(ll)
            entries.extend((lane, targets) for p in preds for lane in index.lanelet_lanes[p])
    return entries


def _conflict_verdict(node: Any, y_conns: list[Any], r_conns: list[Any]) -> str | None:
    """None when every conflicting (yield, priority) pair at ``node`` has the yield link waiting and the
    priority link not; otherwise the reason. Pairs that do not conflict say nothing about priority."""
    pairs = 0
    for cy in y_conns:
        for cr in r_conns:
            if cy is cr:
                continue
            iy, ir = node.getLinkIndex(cy), node.getLinkIndex(cr)
            if iy < 0 or ir < 0:
                continue
            if not (node.forbids(cr, cy) or node.forbids(cy, cr)):
                continue
            pairs += 1
            if not node.forbids(cr, cy):
                return f"{_conn_label(cy)} does not yield to {_conn_label(cr)}"
            if node.forbids(cy, cr):
                return f"{_conn_label(cr)} also yields to {_conn_label(cy)}"
    if pairs == 0:
        return "the yield and priority streams never conflict there"
    return None


def check_right_of_way(
    index: NetIndex,
    element: RightOfWayElement,
    successors: dict[str, list[str]] | None = None,
) -> RightOfWayResult:
    """Check one right_of_way element against the network's link states.

    It holds when some junction J has, among its incoming lanes (lanes whose edge ends at J), a lane of a
    yield lanelet and a lane of a right_of_way lanelet, and at J every connection leaving a yield-lanelet
    lane is minor (:data:`MINOR_LINK_STATES`) and every connection leaving a right_of_way-lanelet lane is
    major (:data:`MAJOR_LINK_STATES`). Where the letters disagree (a link has one state for all its
    foes, so a lanelet that yields in one element and has priority in another cannot show both), it
    still holds when the junction's request table makes every conflicting (yield, priority) pair
    resolve the right way: the yield link waits for the priority link and not the reverse.
    Junctions where the yield lanes (or the priority lanes) have no connection at all do not hold.

    A member lanelet that no lane carries (a converter may turn a lanelet inside a junction area into
    junction-internal lanes) is checked, when the map's lanelet ``successors`` are given, through the
    connections from the lanes of its predecessor lanelets to the lanes of its successor lanelets.

    When no junction holds, the failure closest to holding is reported (priority not major, then yield
    not minor, then missing connections; ties: first junction by id).
    """
    eid = element.element_id
    predecessors: dict[str, list[str]] | None = None
    if successors is not None:
        predecessors = {}
        for a, bs in successors.items():
            for b in bs:
                predecessors.setdefault(b, []).append(a)
    absorbed: list[str] = []
    yl = _role_entries(index, element.yield_lanelets, successors, predecessors, absorbed)
    rl = _role_entries(index, element.right_of_way_lanelets, successors, predecessors, absorbed)
    if not yl:
        return RightOfWayResult(
            eid, False, f"no lane carries yield lanelet(s) {list(element.yield_lanelets)}", None, absorbed
        )
    if not rl:
        return RightOfWayResult(
            eid, False, f"no lane carries right_of_way lanelet(s) {list(element.right_of_way_lanelets)}",
            None, absorbed,
        )

    def end_junction(lane: Any) -> str:
        return lane.getEdge().getToNode().getID()

    def conns_at(entries: list[_RoleEntry], jid: str) -> list[Any]:
        out: list[Any] = []
        for lane, targets in entries:
            if end_junction(lane) != jid:
                continue
            out.extend(c for c in lane.getOutgoing() if targets is None or c.getToLane().getID() in targets)
        return out

    candidates = sorted({end_junction(x) for x, _ in yl} & {end_junction(x) for x, _ in rl})
    if not candidates:
        return RightOfWayResult(eid, False, "no common junction", None, absorbed)
    best: tuple[int, RightOfWayResult] | None = None
    for jid in candidates:
        y_conns, r_conns = conns_at(yl, jid), conns_at(rl, jid)
        bad_y = [c for c in y_conns if c.getState() not in MINOR_LINK_STATES]
        bad_r = [c for c in r_conns if c.getState() not in MAJOR_LINK_STATES]
        if not y_conns:
            rank, reason = 0, "yield lanes have no connection at the junction"
        elif not r_conns:
            rank, reason = 0, "priority lanes have no connection at the junction"
        elif not bad_y and not bad_r:
            return RightOfWayResult(eid, True, "", jid, absorbed)
        else:
            # A link's state is one letter for all its foes: where a yield lanelet is also the priority
            # side of another element, or a yield link crosses no priority link, the letters alone
            # cannot say it. Then the junction's request table decides: every conflicting pair of a
            # yield and a priority connection must have the yield one wait and the priority one not.
            verdict = _conflict_verdict(index.net.getNode(jid), y_conns, r_conns)
            if verdict is None:
                return RightOfWayResult(eid, True, "by conflicts (link letters: " + ", ".join(
                    _conn_label(c) for c in bad_y + bad_r) + ")", jid, absorbed)
            if bad_y:
                rank, reason = 1, "yield connection not minor (" + ", ".join(_conn_label(c) for c in bad_y) + "); " + verdict
            else:
                rank, reason = 2, "priority connection not major (" + ", ".join(_conn_label(c) for c in bad_r) + "); " + verdict
        if best is None or rank > best[0]:
            best = (rank, RightOfWayResult(eid, False, reason, jid, absorbed))
    assert best is not None
    return best[1]


# --------------------------------------------------------------------------------------------------
# Per recording / per scene measurement
# --------------------------------------------------------------------------------------------------


def _percent(num: int, den: int) -> float | None:
    """``num / den``, ``None`` for an empty denominator."""
    return None if den == 0 else num / den


@dataclass
class RecordingMetrics:
    """Metrics 1-3 of one recording."""

    recording: int
    tracks: int = 0  # vehicle tracks in the CSV
    routed: int = 0  # of those, present in the rou.xml
    connected: int = 0
    connected_share: float | None = None
    connectivity_failures: dict[str, str] = field(default_factory=dict)  # track id -> reason
    extra_vehicles: int = 0  # vehicles in the rou.xml without a vehicle track in the CSV
    points_total: int = 0
    points_inside: int = 0
    points_share: float | None = None
    # informative: points within FIXED_HALF_WIDTH_M + margin of a centre line, whatever the lane width
    points_inside_fixed_width: int = 0
    points_share_fixed_width: float | None = None
    worst_point_tracks: dict[str, float] = field(default_factory=dict)  # track id -> share inside
    length_errors: dict[str, float] = field(default_factory=dict)  # track id -> |ratio - 1|
    length_skipped_short: int = 0
    length_unmeasured: int = 0
    length_error_median: float | None = None
    length_error_p90: float | None = None
    # tracks whose route along lanes is more than ROUTE_LONGER_LIMIT longer: id -> signed error
    routes_longer: dict[str, float] = field(default_factory=dict)
    routes_longer_count: int = 0
    # informative: tracks whose route uses a turnaround connection (direction "t")
    turnaround_routes: list[str] = field(default_factory=list)
    turnaround_count: int = 0
    # the in-lanes measure on the map: points inside some lanelet polygon of the map (no tolerance) ...
    points_on_map: int = 0
    # ... of those, within their route's lanes (the rule of points_inside)
    points_on_map_inside: int = 0
    points_on_map_share: float | None = None
    # the length measure on the map: each track from its first to its last point inside some lanelet
    # polygon (a route cannot run where the map has no lanelet); the targets apply to it when measured
    length_errors_on_map: dict[str, float] = field(default_factory=dict)
    length_off_map: int = 0  # tracks long enough to measure with no (or too short a) part on the map
    length_error_on_map_median: float | None = None
    length_error_on_map_p90: float | None = None
    # where the on-map length error comes from: lane -> [summed excess (m), tracks], as
    # route_length_excess_by_lane measures it (positive: the lanes are longer than what was driven)
    length_excess_by_lane: dict[str, list[float]] = field(default_factory=dict)
    error: str | None = None
    seconds: float = 0.0


def measure_recording(
    index: NetIndex,
    tracks: dict[int, np.ndarray],
    routes: dict[int, list[str]] | None,
    recording: int,
    polygons: dict[str, np.ndarray] | None = None,
) -> RecordingMetrics:
    """Metrics 1-3 for one recording. ``routes=None`` means the route file is missing (all tracks fail).
    ``polygons`` (the map's lanelet polygons, :func:`parse_lanelet_polygons`) give the points-on-map
    measure; without them it stays unmeasured (``None``)."""
    t0 = time.perf_counter()
    res = RecordingMetrics(recording=recording, tracks=len(tracks))
    routes = routes if routes is not None else {}
    res.extra_vehicles = len(set(routes) - set(tracks))
    per_track_inside: dict[str, float] = {}
    for tid in sorted(tracks):
        pts = tracks[tid]
        key = str(tid)
        if tid not in routes:
            res.connectivity_failures[key] = "missing from rou.xml"
            continue
        edges = routes[tid]
        res.routed += 1
        ok, reason = route_connectivity(index, edges)
        if ok:
            res.connected += 1
        else:
            res.connectivity_failures[key] = reason
        excess, centre = lane_distances(index, pts, route_lanes(index, edges))
        inside = excess <= LANE_MARGIN_M
        res.points_total += len(pts)
        res.points_inside += int(inside.sum())
        res.points_inside_fixed_width += int((centre <= FIXED_HALF_WIDTH_M + LANE_MARGIN_M).sum())
        per_track_inside[key] = float(inside.mean()) if len(pts) else 1.0
        if polygons is not None:
            on_map = points_in_polygons(pts, polygons)
            res.points_on_map += int(on_map.sum())
            res.points_on_map_inside += int((on_map & inside).sum())
        if route_turnaround(index, edges):
            res.turnaround_routes.append(key)
        on_whole = False  # the on-map part is the whole track: its error is the whole track's too
        if polygons is not None:
            where = np.flatnonzero(on_map)
            part = pts[where[0] : where[-1] + 1] if len(where) else pts[:0]
            on_whole = len(part) == len(pts) >= 2
            on_signed, projected = _signed_error_and_projection(index, edges, part) if len(part) >= 2 else (None, None)
            if on_signed is not None:
                res.length_errors_on_map[key] = round(abs(on_signed), 6)
                for lane, metres in _excess_by_lane(projected).items():  # on the same projection
                    _add_excess(res.length_excess_by_lane, lane, metres, 1)
            elif recorded_path_length(pts) >= MIN_PATH_LENGTH_M:  # short tracks count as skipped below
                res.length_off_map += 1
        if recorded_path_length(pts) < MIN_PATH_LENGTH_M:
            res.length_skipped_short += 1
            continue
        signed = on_signed if on_whole else route_length_error_signed(index, edges, pts)
        if signed is None:
            res.length_unmeasured += 1
        else:
            res.length_errors[key] = round(abs(signed), 6)
            if signed > ROUTE_LONGER_LIMIT:
                res.routes_longer[key] = round(signed, 6)
    res.connected_share = _percent(res.connected, res.tracks)
    res.points_share = _percent(res.points_inside, res.points_total)
    res.points_share_fixed_width = _percent(res.points_inside_fixed_width, res.points_total)
    if polygons is not None:
        res.points_on_map_share = _percent(res.points_on_map_inside, res.points_on_map)
    res.length_excess_by_lane = {k: [round(v[0], 3), v[1]] for k, v in sorted(res.length_excess_by_lane.items())}
    res.turnaround_count = len(res.turnaround_routes)
    res.routes_longer_count = len(res.routes_longer)
    worst = sorted(per_track_inside.items(), key=lambda kv: kv[1])[:10]
    res.worst_point_tracks = {k: round(v, 4) for k, v in worst if v < 1.0}
    if res.length_errors:
        errs = np.fromiter(res.length_errors.values(), dtype=float)
        res.length_error_median = float(np.median(errs))
        res.length_error_p90 = float(np.percentile(errs, 90))
    if res.length_errors_on_map:
        errs = np.fromiter(res.length_errors_on_map.values(), dtype=float)
        res.length_error_on_map_median = float(np.median(errs))
        res.length_error_on_map_p90 = float(np.percentile(errs, 90))
    res.seconds = time.perf_counter() - t0
    return res


@dataclass
class ConversionResult:
    """Outcome of one timed converter run."""

    command: list[str]
    seconds: float
    returncode: int
    out_dir: str
    pinned: bool
    stderr_tail: str = ""


@dataclass
class SceneReport:
    """Everything measured for one scene."""

    scene: str
    scenario_dir: str | None
    recordings: list[RecordingMetrics] = field(default_factory=list)
    right_of_way: list[RightOfWayResult] = field(default_factory=list)
    right_of_way_expected: int | None = None
    conversion: ConversionResult | None = None
    error: str | None = None
    lane_width_median: float | None = None  # non-internal lanes of the net (diagnostic)
    lane_width_max: float | None = None
    lanes: int = 0  # all lanes of the net, internal ones included
    lanes_off_length: int = 0  # of those, length off the shape's by more than max(0.5 m, 5 %)
    lanes_off_length_worst: list[dict[str, Any]] = field(default_factory=list)
    internal_lanes: int = 0  # internal lanes checked against their junction's lanelets
    internal_outside: int = 0  # of those, leaving the lanelets grown by INTERNAL_TOLERANCE_M
    internal_outside_lanes: list[dict[str, Any]] = field(default_factory=list)  # worst first
    inferred_connections: int = 0  # connections inferred from traffic (not held to the rule)
    inferred_connection_list: list[str] = field(default_factory=list)
    internal_unchecked: int = 0  # internal lanes of inferred connections only
    # the lanes that add most to the routes' length error, over every recording (largest |excess| first):
    # {lane, excess_m (summed), tracks, per_track_m}
    length_excess_worst: list[dict[str, Any]] = field(default_factory=list)

    @property
    def right_of_way_passed(self) -> int:
        """Number of right_of_way elements that hold."""
        return sum(r.passed for r in self.right_of_way)


def find_net_file(scenario_dir: Path, scene: str) -> Path:
    """``DIR/<scene>.net.xml``, else a ``net`` entry of the manifest, else the only ``*.net.xml``."""
    direct = scenario_dir / f"{scene}.net.xml"
    if direct.is_file():
        return direct
    manifest = scenario_dir / "manifest.json"
    if manifest.is_file():
        try:
            data = json.loads(manifest.read_text(encoding="utf-8"))
            for key in ("net", "net_file", "network"):
                value = data.get(key)
                if isinstance(value, dict):
                    value = value.get("file")
                if isinstance(value, str) and (scenario_dir / value).is_file():
                    return scenario_dir / value
        except (ValueError, AttributeError):
            pass
    nets = sorted(scenario_dir.glob("*.net.xml"))
    if len(nets) == 1:
        return nets[0]
    raise BenchmarkError(f"no {scene}.net.xml in {scenario_dir}")


def _manifest_edges(scenario_dir: Path) -> dict[str, list[int]] | None:
    """The manifest's ``network.edges`` (edge -> lanelet per lane), where there is one."""
    path = scenario_dir / "manifest.json"
    try:
        edges = json.loads(path.read_text(encoding="utf-8")).get("network", {}).get("edges")
    except (OSError, ValueError, AttributeError):
        return None
    return edges if isinstance(edges, dict) else None


def measure_scene(
    scene: str,
    data_root: Path,
    scenario_dir: Path | None,
    recordings: Sequence[int],
    conversion: ConversionResult | None = None,
) -> SceneReport:
    """Measure metrics 1-4 and the lane checks (6) for one scene (and attach a conversion result when given).

    Raises :class:`BenchmarkError` only when the map's right_of_way count contradicts the known count;
    a missing network or route file is recorded in the report.
    """
    report = SceneReport(scene=scene, scenario_dir=str(scenario_dir) if scenario_dir else None)
    report.conversion = conversion
    osm = data_root / "maps" / f"{scene}.osm"
    elements = parse_right_of_way(osm)
    check_expected_right_of_way_count(scene, elements)
    report.right_of_way_expected = len(elements)
    if scenario_dir is None:
        report.error = "no scenario"
        return report
    try:
        net_file = find_net_file(scenario_dir, scene)
        index = NetIndex.read(net_file)
    except BenchmarkError as exc:
        report.error = str(exc)
        return report
    try:
        report.right_of_way = check_right_of_way_pairs(net_file, osm, elements, _manifest_edges(scenario_dir))
    except BenchmarkError as exc:
        report.error = str(exc)
        return report
    polygons = parse_lanelet_polygons(osm)
    report.lanes, off = lanes_off_length(index.net)
    report.lanes_off_length = len(off)
    report.lanes_off_length_worst = [
        {"lane": lid, "length": round(length, 3), "shape_length": round(own, 3)}
        for lid, length, own in off[:WORST_LANES_KEPT]
    ]
    internal = check_internal_lanes(index, polygons)
    report.internal_lanes = internal.internal_lanes
    report.internal_outside = len(internal.outside)
    report.internal_outside_lanes = internal.outside[:10]
    report.inferred_connections = len(internal.inferred_connections)
    report.inferred_connection_list = internal.inferred_connections
    report.internal_unchecked = internal.unchecked_lanes
    widths = [lane.getWidth() for e in index.net.getEdges(withInternal=False) for lane in e.getLanes()]
    if widths:
        report.lane_width_median = float(np.median(widths))
        report.lane_width_max = float(np.max(widths))
    for rec in recordings:
        csv_path = track_csv_path(data_root, scene, rec)
        try:
            tracks = load_vehicle_tracks(csv_path)
        except BenchmarkError as exc:
            report.recordings.append(RecordingMetrics(recording=rec, error=str(exc)))
            continue
        rou = scenario_dir / "recordings" / f"{rec:03d}.rou.xml"
        routes = load_routes(rou) if rou.is_file() else None
        metrics = measure_recording(index, tracks, routes, rec, polygons)
        if routes is None:
            metrics.error = f"route file {rou} missing"
        report.recordings.append(metrics)
    report.length_excess_worst = worst_length_excess(report.recordings)
    return report


def _add_excess(total: dict[str, list[float]], lane: str, metres: float, tracks: int) -> None:
    """Add ``metres`` of length excess over ``tracks`` tracks to a lane's [metres, tracks]."""
    acc = total.setdefault(lane, [0.0, 0])
    acc[0] += metres
    acc[1] += tracks


def worst_length_excess(recordings: Sequence[RecordingMetrics], keep: int = WORST_LANES_KEPT) -> list[dict[str, Any]]:
    """The ``keep`` lanes with the largest summed |length excess| over the recordings (ties: lane id)."""
    total: dict[str, list[float]] = {}
    for m in recordings:
        for lane, (metres, tracks) in m.length_excess_by_lane.items():
            _add_excess(total, lane, metres, tracks)
    ranked = sorted(total.items(), key=lambda kv: (-abs(kv[1][0]), kv[0]))[:keep]
    return [{"lane": lane, "excess_m": round(metres, 1), "tracks": int(tracks),
             "per_track_m": round(metres / tracks, 2)} for lane, (metres, tracks) in ranked if tracks]


# --------------------------------------------------------------------------------------------------
# Metric 5: conversion time
# --------------------------------------------------------------------------------------------------


def find_cli() -> str:
    """The ``shail-sumo`` executable: the project's venv, then the running interpreter's, then PATH."""
    for cand in (_REPO_ROOT / ".venv" / "bin" / "shail-sumo", Path(sys.executable).parent / "shail-sumo"):
        if cand.is_file() and os.access(cand, os.X_OK):
            return str(cand)
    found = shutil.which("shail-sumo")
    if found:
        return found
    raise BenchmarkError("shail-sumo executable not found (run 'make install')")


def run_conversion(
    scene: str, data_root: Path, recordings: Sequence[int], out_dir: Path, timeout_s: float = 600.0,
    extra_args: Sequence[str] = (),
) -> ConversionResult:
    """Run ``taskset -c 0 shail-sumo convert-scenario ...`` into ``out_dir`` and time it (wall clock).

    Without ``taskset`` the run is not pinned (``pinned=False``). With no recordings, ``--recordings`` and
    ``extra_args`` (options about recorded traffic, e.g. ``--lane-geometry traffic``) are left out
    (map-only scene). A CLI that does not exist yet gives a non-zero return code, not an error.
    """
    cli = find_cli()
    cmd = [cli, "convert-scenario", "--scene", scene, "--data-root", str(data_root), "--out", str(out_dir)]
    if recordings:
        cmd[6:6] = ["--recordings", format_recordings(recordings)]
        cmd += list(extra_args)
    taskset = shutil.which("taskset")
    if taskset:
        cmd = [taskset, "-c", "0", *cmd]
    t0 = time.perf_counter()
    try:
        proc = subprocess.run(cmd, capture_output=True, text=True, timeout=timeout_s)
        rc, err = proc.returncode, proc.stderr
    except subprocess.TimeoutExpired as exc:
        rc, err = -9, f"timed out after {timeout_s:.0f} s: {exc.stderr or ''}"
    seconds = time.perf_counter() - t0
    if not Path(cli).resolve().is_relative_to(_REPO_ROOT):  # the report names no folder outside the project
        cmd = [Path(cli).name if c == cli else c for c in cmd]
    return ConversionResult(cmd, seconds, rc, str(out_dir), bool(taskset), str(err)[-2000:])


# --------------------------------------------------------------------------------------------------
# Verdicts, report, CLI
# --------------------------------------------------------------------------------------------------


def recording_failures(scene: str, m: RecordingMetrics) -> list[str]:
    """Names of the targets a recording misses (empty: all met)."""
    fails: list[str] = []
    if m.error:
        fails.append(m.error)
    target = CONNECTIVITY_TARGETS.get(scene, DEFAULT_CONNECTIVITY_TARGET)
    if m.connected_share is None or m.connected_share < target:
        fails.append("connectivity")
    # points_share (all points, POINTS_IN_LANES_TARGET) is informative: points off every lanelet of the
    # map cannot be in any lane; the target is on the points inside the map's lanelets
    if m.points_on_map_share is None or m.points_on_map_share < POINTS_ON_MAP_TARGET:
        fails.append("points on map")
    # likewise the length targets apply to the part of each track on the map where it was measured
    on_map = m.length_error_on_map_median is not None
    median = m.length_error_on_map_median if on_map else m.length_error_median
    p90 = m.length_error_on_map_p90 if on_map else m.length_error_p90
    if median is None or median > LENGTH_ERROR_MEDIAN_TARGET:
        fails.append("length")
    if p90 is None or p90 > LENGTH_ERROR_P90_TARGET:
        fails.append("length p90")
    if m.routes_longer_count > 0:
        fails.append("longer")
    return fails


def scene_failures(report: SceneReport) -> list[str]:
    """Names of the scene-level targets missed: right of way, lane lengths, internal lanes outside their
    junction's lanelets, conversion (time / exit code), errors."""
    fails: list[str] = []
    if report.error:
        fails.append(report.error)
    if report.right_of_way_expected and report.right_of_way_passed < report.right_of_way_expected:
        fails.append("right-of-way")
    if report.lanes_off_length > 0:
        fails.append("lane length")
    if report.internal_outside > 0:
        fails.append("internal outside")
    conv = report.conversion
    if conv is not None:
        if conv.returncode != 0:
            fails.append("conversion")
        limit = CONVERSION_TIME_TARGETS.get(report.scene)
        if limit is not None and conv.seconds > limit:
            fails.append("conversion-time")
    return fails


def report_to_json(reports: Sequence[SceneReport]) -> dict[str, Any]:
    """JSON-serialisable summary (targets, per scene, per recording, verdicts)."""
    scenes = []
    for rep in reports:
        d = asdict(rep)
        d["right_of_way_passed"] = rep.right_of_way_passed
        d["failures"] = scene_failures(rep)
        for rd, rm in zip(d["recordings"], rep.recordings):
            rd["failures"] = recording_failures(rep.scene, rm)
        d["passed"] = not d["failures"] and all(not r["failures"] for r in d["recordings"])
        scenes.append(d)
    return {
        "targets": {
            "connectivity": CONNECTIVITY_TARGETS,
            "connectivity_default": DEFAULT_CONNECTIVITY_TARGET,
            "points_in_lanes (informative)": POINTS_IN_LANES_TARGET,
            "points_on_map": POINTS_ON_MAP_TARGET,
            "length_error_median": LENGTH_ERROR_MEDIAN_TARGET,
            "length_error_p90": LENGTH_ERROR_P90_TARGET,
            "routes_longer_than_limit": 0,
            "route_longer_limit": ROUTE_LONGER_LIMIT,
            "lanes_off_length": 0,
            "lane_length_tolerance": {"m": LANE_LENGTH_TOLERANCE_M, "relative": LANE_LENGTH_TOLERANCE_REL},
            "internal_outside": 0,
            "internal_tolerance_m": INTERNAL_TOLERANCE_M,
            "internal_step_m": INTERNAL_STEP_M,
            "conversion_seconds": CONVERSION_TIME_TARGETS,
            "lane_margin_m": LANE_MARGIN_M,
            "fixed_half_width_m (informative points_share_fixed_width)": FIXED_HALF_WIDTH_M,
            "min_path_length_m": MIN_PATH_LENGTH_M,
        },
        "scenes": scenes,
        "passed": all(s["passed"] for s in scenes),
    }


def _fmt_pct(x: float | None) -> str:
    """A share as ``12.3 %`` (``—`` for none)."""
    return "—" if x is None else f"{100.0 * x:.1f} %"


def print_report(reports: Sequence[SceneReport]) -> None:
    """Print the summary table, a table of the nets' lane checks and one of right-of-way elements (rich)."""
    from rich.console import Console
    from rich.markup import escape
    from rich.table import Table

    console = Console(width=shutil.get_terminal_size((240, 24)).columns if sys.stdout.isatty() else 240)
    table = Table(title="Scenario fidelity")
    for col in ("scene", "rec", "tracks", "connected", "points in lanes", "points on map", "len err med / p90",
                "longer >30 %", "turnarounds", "right of way", "convert", "verdict"):
        table.add_column(col, justify="left" if col in ("scene", "verdict") else "right")
    for rep in reports:
        sfails = scene_failures(rep)
        row_txt = (
            f"{rep.right_of_way_passed}/{rep.right_of_way_expected}"
            if rep.right_of_way_expected is not None else "—"
        )
        if rep.right_of_way_expected and rep.right_of_way_passed < rep.right_of_way_expected:
            row_txt = f"[red]{row_txt}[/red]"
        conv = rep.conversion
        conv_txt = "—" if conv is None else (
            f"{conv.seconds:.1f} s" + ("" if conv.returncode == 0 else f" [red]rc={conv.returncode}[/red]")
        )
        rows = rep.recordings or [None]
        for m in rows:
            fails = list(sfails) + (recording_failures(rep.scene, m) if m is not None else [])
            verdict = "[green]PASS[/green]" if not fails else "[red]FAIL " + ", ".join(fails) + "[/red]"
            if m is None:
                table.add_row(rep.scene, "—", "—", "—", "—", "—", "—", "—", "—", row_txt, conv_txt, verdict)
                continue
            length = (
                "—" if m.length_error_median is None
                else f"{100 * m.length_error_median:.1f} / {100 * (m.length_error_p90 or 0.0):.1f} %"
            )
            if m.length_error_on_map_median is not None:  # on the map (all points)
                length = (f"{100 * m.length_error_on_map_median:.1f} / {100 * (m.length_error_on_map_p90 or 0.0):.1f} %"
                          f" ({length.removesuffix(' %')})")
            table.add_row(
                rep.scene, f"{m.recording:03d}", str(m.tracks),
                f"{_fmt_pct(m.connected_share)} ({m.connected}/{m.tracks})",
                _fmt_pct(m.points_share),
                f"{_fmt_pct(m.points_on_map_share)} ({m.points_on_map_inside}/{m.points_on_map})",
                length, str(m.routes_longer_count), str(m.turnaround_count), row_txt, conv_txt, verdict,
            )
    console.print(table)
    lane_table = Table(title="Lanes of the net")
    for col in ("scene", "lanes off length", "internal outside", "inferred connections", "worst"):
        lane_table.add_column(col, justify="left" if col in ("scene", "worst") else "right")
    for rep in reports:
        if rep.lanes == 0:
            continue
        worst: list[str] = [
            f"{w['lane']} {w['length']:.2f}/{w['shape_length']:.2f} m" for w in rep.lanes_off_length_worst[:3]
        ]
        for o in rep.internal_outside_lanes[:3]:
            by = "no lanelets" if o["max_outside_m"] is None else f"{o['max_outside_m']:.2f} m out"
            worst.append(f"{o['lane']}@{o['junction']} {by}")
        off_txt = f"{rep.lanes_off_length}/{rep.lanes}"
        out_txt = f"{rep.internal_outside}/{rep.internal_lanes}"
        lane_table.add_row(
            rep.scene,
            f"[red]{off_txt}[/red]" if rep.lanes_off_length else off_txt,
            f"[red]{out_txt}[/red]" if rep.internal_outside else out_txt,
            str(rep.inferred_connections), "; ".join(worst) or "—",
        )
    if lane_table.row_count:
        console.print(lane_table)
    excess_table = Table(title="Where the routes' length differs from the tracks' (on the map, all recordings)")
    for col in ("scene", "lanes adding most (summed m over tracks, m per track)"):
        excess_table.add_column(col)
    for rep in reports:
        if rep.length_excess_worst:
            excess_table.add_row(rep.scene, "; ".join(
                f"{w['lane']} {w['excess_m']:+.0f} m / {w['tracks']} ({w['per_track_m']:+.2f})" for w in rep.length_excess_worst))
    if excess_table.row_count:
        console.print(excess_table)
    row_table = Table(title="Right-of-way elements")
    for col in ("scene", "element", "junction", "result"):
        row_table.add_column(col)
    for rep in reports:
        for r in rep.right_of_way:
            holds = sum(p["verdict"] == "holds" for p in r.pairs)
            others = "" if holds == len(r.pairs) else f"; {len(r.pairs) - holds} without a conflict"
            result = (f"[green]pass[/green] ({holds} of {len(r.pairs)} pairs hold{others})"
                      if r.passed else f"[red]fail: {escape(r.reason)}[/red]")
            row_table.add_row(rep.scene, r.element_id, r.junction or "—", result)
    if row_table.row_count:
        console.print(row_table)
    for rep in reports:
        if rep.conversion is not None and rep.conversion.returncode != 0:
            console.print(f"[red]{rep.scene}: conversion failed (exit {rep.conversion.returncode})[/red]")
            console.print(" ".join(rep.conversion.command), markup=False, highlight=False)
            console.print(rep.conversion.stderr_tail.strip(), markup=False, highlight=False)


def _build_parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(
        description="Fidelity benchmark of converted INTERACTION scenarios (reads only the converter's "
        "output and the dataset).",
    )
    p.add_argument("--data-root", type=Path, required=True, help="dataset root with maps/ and recorded_trackfiles/")
    p.add_argument("--scene", help="scene name, e.g. DR_USA_Roundabout_FT")
    p.add_argument("--scenario", type=Path, help="converted scenario directory (manifest.json, <scene>.net.xml, recordings/)")
    p.add_argument("--recordings", help="recordings to measure, e.g. 0-4 (default: all CSVs of the scene)")
    p.add_argument("--convert", action="store_true",
                   help="also time 'shail-sumo convert-scenario' on core 0 into a temp dir "
                        "(measured when --scenario is not given)")
    p.add_argument("--all", action="store_true", help="convert and measure every scene of the data root")
    p.add_argument("--work", type=Path, help="output folder of --all (one sub-folder per scene)")
    p.add_argument("--json", type=Path, help="write the JSON report here")
    p.add_argument("--convert-args", default="", help="extra convert-scenario options for scenes with recordings, "
                                                      "e.g. '--lane-geometry traffic'")
    return p


def _scenes_for_all(data_root: Path) -> list[tuple[str, list[int]]]:
    """Scenes of ``--all``: every map of the data root, with the recordings of :data:`ALL_SCENES` that are
    present (other scenes: all their recordings present; none: map-only, right of way only)."""
    maps = sorted(p.stem for p in (data_root / "maps").glob("*.osm"))
    out: list[tuple[str, list[int]]] = []
    for scene in maps:
        present = available_recordings(data_root, scene)
        wanted = ALL_SCENES.get(scene, present)
        out.append((scene, [r for r in wanted if r in present]))
    return out


def main(argv: Sequence[str] | None = None) -> int:
    """CLI entry point; 0 when measured (targets may fail), 2 when the benchmark could not run."""
    args = _build_parser().parse_args(argv)
    data_root: Path = args.data_root
    reports: list[SceneReport] = []
    try:
        if args.all:
            if args.work is None:
                raise BenchmarkError("--all needs --work DIR")
            args.work.mkdir(parents=True, exist_ok=True)
            for scene, recs in _scenes_for_all(data_root):
                out = args.work / scene  # the converter replaces it
                conv = run_conversion(scene, data_root, recs, out, extra_args=args.convert_args.split())
                reports.append(measure_scene(scene, data_root, out if conv.returncode == 0 else None, recs, conv))
                if conv.returncode != 0:
                    reports[-1].error = "conversion failed"
        else:
            if not args.scene:
                raise BenchmarkError("--scene is required (or use --all)")
            if args.scenario is None and not args.convert:
                raise BenchmarkError("--scenario DIR is required (or --convert)")
            recs = parse_recordings(args.recordings) if args.recordings else available_recordings(data_root, args.scene)
            with tempfile.TemporaryDirectory(prefix="fidelity_") as tmp:
                conv = None
                scenario = args.scenario
                if args.convert:
                    conv = run_conversion(args.scene, data_root, recs, Path(tmp) / args.scene,
                                          extra_args=args.convert_args.split())
                    if scenario is None:
                        scenario = Path(tmp) / args.scene if conv.returncode == 0 else None
                reports.append(measure_scene(args.scene, data_root, scenario, recs, conv))
                if conv is not None and conv.returncode != 0 and scenario is None:
                    reports[-1].error = "conversion failed"
    except (BenchmarkError, ValueError) as exc:
        print(f"fidelity: {exc}", file=sys.stderr)
        return 2
    print_report(reports)
    roots = {_REPO_ROOT: ".", data_root: "<data-root>"}
    if args.work is not None:
        roots[args.work] = "<work>"
    payload = portable_paths(report_to_json(reports), roots)
    if args.json:
        args.json.parent.mkdir(parents=True, exist_ok=True)
        args.json.write_text(json.dumps(payload, indent=2, default=_json_default), encoding="utf-8")
    return 0


def portable_paths(obj: Any, roots: dict[Path, str]) -> Any:
    """``obj`` (JSON data) with every string path under one of ``roots`` rewritten to start with that
    root's label (the repository root: ``.``, the work folder: ``<work>``), so that a committed report
    names no folder of the machine that measured it; the deepest root wins, other strings stay."""
    labels = sorted(((str(Path(r).resolve()), lab) for r, lab in roots.items()), key=lambda t: -len(t[0]))

    def one(value: Any) -> Any:
        if isinstance(value, str) and value.startswith("/"):
            for root, lab in labels:
                if value == root or value.startswith(root + "/"):
                    return lab + value[len(root):]
            return value
        if isinstance(value, dict):
            return {k: one(v) for k, v in value.items()}
        if isinstance(value, (list, tuple)):
            return [one(v) for v in value]
        return value

    return one(obj)


def _json_default(obj: object) -> object:
    """JSON fallback for numpy scalars."""
    if isinstance(obj, (np.floating, np.integer)):
        return obj.item()
    if isinstance(obj, float) and math.isnan(obj):
        return None
    raise TypeError(f"not JSON serialisable: {type(obj).__name__}")


if __name__ == "__main__":
    sys.exit(main())
