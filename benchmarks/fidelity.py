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

This module is the command line (and metric 5, the conversion run); the parts live beside it and are
re-exported here: ``fidelity_targets`` (targets, constants), ``fidelity_inputs`` (dataset and map readers),
``fidelity_lanes`` (geometry, network access, metrics 1-3), ``fidelity_checks`` (lane checks, metric 4),
``fidelity_measure`` (per recording / per scene) and ``fidelity_report`` (verdicts, JSON, table).
"""

from __future__ import annotations

import argparse
import json
import os
import shutil
import subprocess
import sys
import tempfile
import time
from collections.abc import Sequence
from pathlib import Path

_HERE = str(Path(__file__).resolve().parent)
if _HERE not in sys.path:  # the parts are sibling modules (also when this file is loaded by path)
    sys.path.insert(0, _HERE)

# The benchmark's parts (re-exported: tests and scripts import them from here)
from fidelity_targets import (  # noqa: E402,F401
    CONNECTIVITY_TARGETS, DEFAULT_CONNECTIVITY_TARGET, POINTS_IN_LANES_TARGET, LENGTH_ERROR_MEDIAN_TARGET,
    CONVERSION_TIME_TARGETS, EXPECTED_RIGHT_OF_WAY_COUNTS, LANE_MARGIN_M, LENGTH_ERROR_P90_TARGET,
    ROUTE_LONGER_LIMIT, POINTS_ON_MAP_TARGET, LANE_LENGTH_TOLERANCE_M, LANE_LENGTH_TOLERANCE_REL,
    INTERNAL_TOLERANCE_M, INTERNAL_STEP_M, WORST_LANES_KEPT, MIN_PATH_LENGTH_M, FIXED_HALF_WIDTH_M,
    MAX_PROJECTION_POINTS, VEHICLE_AGENT_TYPES, MINOR_LINK_STATES, MAJOR_LINK_STATES, ALL_SCENES, _REPO_ROOT,
    _INTERNAL_CHAIN_MAX, BenchmarkError,
)
from fidelity_inputs import (  # noqa: E402,F401
    parse_recordings, format_recordings, track_csv_path, available_recordings, load_vehicle_tracks,
    _vehicle_track_id, load_routes, RightOfWayElement, parse_right_of_way, check_expected_right_of_way_count,
    _EARTH_M_PER_DEG, SUCCESSOR_TOLERANCE_M, LaneletEnds, _signed_area, _osm_root, Projection,
    equirectangular_projection, utm_projection, _osm_node_latlon, _osm_ways, oriented_lanelet_bounds,
    parse_lanelet_ends, parse_lanelet_polygons, lanelet_successors,
)
from fidelity_lanes import (  # noqa: E402,F401
    polyline_segments, point_segment_distances, distances_to_polyline, points_in_ring, _ring_bbox,
    points_in_polygons, distance_outside_polygons, densify_polyline, polyline_length, recorded_path_length,
    NetIndex, route_connectivity, route_lanes, lane_distances, points_in_lanes, LaneChain, choose_lane,
    build_lane_chain, monotone_projection, _project_on_route, route_length_along_lanes, _along,
    route_length_excess_by_lane, _excess_by_lane, route_length_error_signed, _signed_error_and_projection,
    route_length_error, route_turnaround,
)
from fidelity_checks import (  # noqa: E402,F401
    lane_length_tolerance, lanes_off_length, _lanelet_ids, is_inferred, InternalLaneCheck,
    check_internal_lanes, RightOfWayResult, check_right_of_way_pairs, _conn_label, _RoleEntry,
    _neighbours_in_net, _role_entries, _conflict_verdict, check_right_of_way,
)
from fidelity_measure import (  # noqa: E402,F401
    _percent, RecordingMetrics, measure_recording, ConversionResult, SceneReport, find_net_file,
    _manifest_edges, measure_scene, _add_excess, worst_length_excess,
)
from fidelity_report import (  # noqa: E402,F401
    recording_failures, scene_failures, report_to_json, _fmt_pct, print_report, portable_paths,
    _json_default,
)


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



if __name__ == "__main__":
    sys.exit(main())
