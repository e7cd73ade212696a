"""Inputs of the fidelity benchmark: recordings, tracks, routes, regulatory elements, lanelets."""

from __future__ import annotations

import csv
import math
import re
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from lxml import etree
import numpy as np

from fidelity_targets import BenchmarkError, EXPECTED_RIGHT_OF_WAY_COUNTS, VEHICLE_AGENT_TYPES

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


