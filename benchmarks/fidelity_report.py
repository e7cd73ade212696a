"""Verdicts (targets missed), JSON report and table of the fidelity benchmark."""

from __future__ import annotations

import math
import shutil
import sys
from collections.abc import Sequence
from dataclasses import asdict
from pathlib import Path
from typing import Any

import numpy as np

from fidelity_targets import (
    CONNECTIVITY_TARGETS, CONVERSION_TIME_TARGETS, DEFAULT_CONNECTIVITY_TARGET, FIXED_HALF_WIDTH_M,
    INTERNAL_STEP_M, INTERNAL_TOLERANCE_M, LANE_LENGTH_TOLERANCE_M, LANE_LENGTH_TOLERANCE_REL, LANE_MARGIN_M,
    LENGTH_ERROR_MEDIAN_TARGET, LENGTH_ERROR_P90_TARGET, MIN_PATH_LENGTH_M, POINTS_IN_LANES_TARGET,
    POINTS_ON_MAP_TARGET, ROUTE_LONGER_LIMIT,
)
from fidelity_measure import RecordingMetrics, SceneReport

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

