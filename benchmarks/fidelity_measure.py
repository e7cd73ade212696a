"""Per recording and per scene measurement of the fidelity benchmark."""

from __future__ import annotations

import json
import time
from collections.abc import Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from fidelity_targets import (
    BenchmarkError, FIXED_HALF_WIDTH_M, LANE_MARGIN_M, MIN_PATH_LENGTH_M, ROUTE_LONGER_LIMIT,
    WORST_LANES_KEPT,
)
from fidelity_inputs import (
    check_expected_right_of_way_count, load_routes, load_vehicle_tracks, parse_lanelet_polygons,
    parse_right_of_way, track_csv_path,
)
from fidelity_lanes import (
    NetIndex, _excess_by_lane, _signed_error_and_projection, lane_distances, points_in_polygons,
    recorded_path_length, route_connectivity, route_lanes, route_length_error_signed, route_turnaround,
)
from fidelity_checks import RightOfWayResult, check_internal_lanes, check_right_of_way_pairs, lanes_off_length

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


