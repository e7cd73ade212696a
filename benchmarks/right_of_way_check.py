"""Right of way as SUMO applies it, on the shared maps: every (yield lanelet, priority lanelet) pair of
every ``right_of_way`` element judged from the junctions' request tables (:mod:`converters.request_table`),
with the pairs the conversion carried by explicit prohibitions (the manifest's ``explicit``), next to
``benchmarks/fidelity.py``'s metric 4 (elements held) and its link-state view (one verdict per
element from the link letters, informative).

It converts GL (map only) with the default conversion and with ``--lane-geometry lanelet``, and FT, EP,
EP0 and MA with recording 000 (default conversion), then prints a table per scene and the failing pairs::

    python benchmarks/right_of_way_check.py --json benchmarks/results/right_of_way_check.json

Each conversion runs in its own process under each of ``--hash-seeds`` (``PYTHONHASHSEED``), since a
conversion may depend on the order in which Python iterates sets of strings; the table and the pairs
are those of the first seed, and every seed's counts and failing pairs are listed beside them.
Lanelets are matched to links by the converter's records (``recorded``); the counts with matching by
geometry alone (passage shapes against lanelet centre lines) are reported beside them. Exit status: 0
when every pair of the first seed is free of failures, 1 when some pair fails, 2 on an error.
"""

from __future__ import annotations

import argparse
import hashlib
import json
import os
import subprocess
import sys
import tempfile
import time
from dataclasses import dataclass
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(REPO))
sys.path.insert(0, str(REPO / "benchmarks"))

from converters import CONVERTER_VERSION  # noqa: E402
from converters.request_table import SceneCheck, check_scenario  # noqa: E402
from converters.scenario import recordings_from_root  # noqa: E402
from shail_sumo.errors import ConversionError, ShailSumoError  # noqa: E402
from shail_sumo.paths import parse_numbers, resolve_data_root  # noqa: E402


@dataclass(frozen=True)
class Case:
    """One conversion to check: a label, the scene, its recordings and the lane geometry asked for."""

    label: str
    scene: str
    recordings: tuple[int, ...]
    lane_geometry: str


CASES: tuple[Case, ...] = (
    Case("GL", "DR_USA_Intersection_GL", (), "auto"),
    Case("GL lanelet", "DR_USA_Intersection_GL", (), "lanelet"),
    Case("FT 000", "DR_USA_Roundabout_FT", (0,), "auto"),
    Case("EP 000", "DR_USA_Roundabout_EP", (0,), "auto"),
    Case("EP0 000", "DR_USA_Intersection_EP0", (0,), "auto"),
    Case("MA 000", "DR_USA_Intersection_MA", (0,), "auto"),
)

COLUMNS = ("pairs", "holds", "inverted", "unordered", "not_foes", "no_conflict", "missing")

#: Converts one scenario in a fresh interpreter: argv = repository, JSON of the request.
_CONVERT = """
import json, sys
from pathlib import Path
sys.path.insert(0, sys.argv[1])
from converters.scenario import ConvertRequest, convert_scenario
from shail_sumo.errors import ShailSumoError
a = json.loads(sys.argv[2])
try:
    m = convert_scenario(ConvertRequest(Path(a["map"]), Path(a["out"]), {int(k): Path(v) for k, v in a["recs"].items()},
                                        scene=a["scene"], lane_geometry=a["geometry"]))
except ShailSumoError as exc:
    sys.exit(f"error: {exc}")
print(json.dumps({"lane_geometry": m["network"]["lane_geometry"]["kind"]}))
"""


def convert(case: Case, data_root: Path, out: Path, seed: int) -> str:
    """Convert ``case`` into ``out`` in a process with ``PYTHONHASHSEED=seed``; returns the lane geometry
    used. Raises :class:`ConversionError` when the conversion fails."""
    map_path, recs = recordings_from_root(data_root, case.scene, case.recordings)
    request = {"map": str(map_path), "out": str(out), "recs": {str(k): str(v) for k, v in recs.items()},
               "scene": case.scene, "geometry": case.lane_geometry}
    proc = subprocess.run([sys.executable, "-c", _CONVERT, str(REPO), json.dumps(request)], capture_output=True,
                          text=True, env={**os.environ, "PYTHONHASHSEED": str(seed)})
    if proc.returncode != 0:
        last = (proc.stderr.strip().splitlines() or [f"exit {proc.returncode}"])[-1]
        raise ConversionError(f"{case.label} (hash seed {seed}): conversion failed: {last}")
    return str(json.loads(proc.stdout.strip().splitlines()[-1])["lane_geometry"])


def fidelity_checks(scenario_dir: Path, map_path: Path, scene: str) -> tuple[dict[str, object], dict[str, object]]:
    """``benchmarks/fidelity.py``'s metric 4 and its link-state view of every element: passed counts and
    failures."""
    import fidelity as fb

    net_file = fb.find_net_file(scenario_dir, scene)
    elements = fb.parse_right_of_way(map_path)
    successors = fb.lanelet_successors(fb.parse_lanelet_ends(map_path))
    index = fb.NetIndex.read(net_file)
    out = []
    for results in (fb.check_right_of_way_pairs(net_file, map_path, elements),
                    [fb.check_right_of_way(index, el, successors) for el in elements]):
        out.append({"elements": len(results), "passed": sum(r.passed for r in results),
                    "failed": {r.element_id: r.reason for r in results if not r.passed}})
    return out[0], out[1]


def explicit_pairs(scenario_dir: Path) -> dict[str, object]:
    """The manifest's pairs carried by explicit prohibitions (per element), the distinct prohibitions
    written and the conversion's right-of-way warnings."""
    network = json.loads((scenario_dir / "manifest.json").read_text())["network"]
    explicit = {str(r["id"]): r.get("explicit", []) for r in network["right_of_way"] if r.get("explicit")}
    prohibitions = len({tuple(p) for r in network["right_of_way"] for p in r.get("prohibitions", [])})
    return {"pairs": sum(len(v) for v in explicit.values()), "prohibitions": prohibitions, "by_element": explicit,
            "warnings": network.get("right_of_way_warnings", [])}


def _pair_name(p: dict[str, object]) -> str:
    return f"{p['element']}: {p['yield']}/{p['priority']} {p['verdict']}"


def run_case(case: Case, data_root: Path, work: Path, seeds: list[int]) -> dict[str, object]:
    """Convert ``case`` under ``work`` once per hash seed and check each; a JSON-ready record (the
    first seed's check also under ``_check``)."""
    map_path, _ = recordings_from_root(data_root, case.scene, case.recordings)
    rec: dict[str, object] = {"label": case.label, "scene": case.scene, "recordings": list(case.recordings)}
    per_seed: list[dict[str, object]] = []
    for k, seed in enumerate(seeds):
        recs = "-".join(f"{n:03d}" for n in case.recordings) or "map"
        out = work / f"{case.scene}_{case.lane_geometry}_{recs}_{seed}"
        t0 = time.perf_counter()
        geometry_kind = convert(case, data_root, out, seed)
        seconds = time.perf_counter() - t0
        recorded = check_scenario(out, map_path, "recorded")
        geometry = check_scenario(out, map_path, "geometry")
        metric, link_states = fidelity_checks(out, map_path, case.scene)
        explicit = explicit_pairs(out)
        net_sha = hashlib.sha256(recorded.net.read_bytes()).hexdigest()
        per_seed.append({"hash_seed": seed, "net_sha256": net_sha[:16], "summary": recorded.summary.to_json(),
                         "failing": [_pair_name(p.to_json()) for p in recorded.pairs if p.failing],
                         "explicit_pairs": explicit["pairs"],
                         "fidelity_passed": f"{metric['passed']} of {metric['elements']}"})
        if k == 0:
            rec.update({
                "lane_geometry": geometry_kind, "hash_seed": seed, "conversion_s": round(seconds, 1),
                "summary": recorded.summary.to_json(), "explicit": explicit, "fidelity_metric": metric,
                "link_state_view": link_states,
                "geometry_matching": {"summary": geometry.summary.to_json(),
                                      "failing": [_pair_name(p.to_json()) + f" ({p.reason})"
                                                  for p in geometry.pairs if p.failing]},
                "pairs": [p.to_json() for p in recorded.pairs], "_check": recorded,
            })
    rec["seeds"] = per_seed
    rec["distinct_nets"] = len({s["net_sha256"] for s in per_seed})
    return rec


def print_case(rec: dict[str, object]) -> None:
    check: SceneCheck = rec["_check"]  # type: ignore[assignment]
    s = rec["summary"]
    geo = rec["geometry_matching"]["summary"]  # type: ignore[index]
    metric, links, explicit = rec["fidelity_metric"], rec["link_state_view"], rec["explicit"]
    print(f"\n{rec['label']} ({rec['scene']}, lane geometry {rec['lane_geometry']}, hash seed {rec['hash_seed']})")
    print("  " + " ".join(f"{c.replace('_', ' '):>11}" for c in COLUMNS) + "  matching")
    print("  " + " ".join(f"{s[c]:>11}" for c in COLUMNS) + "  recorded")  # type: ignore[index]
    print("  " + " ".join(f"{geo[c]:>11}" for c in COLUMNS) + "  geometry")
    print(f"  carried by explicit prohibitions: {explicit['pairs']} pairs ({explicit['prohibitions']} "  # type: ignore[index]
          f"prohibitions); fidelity metric: {metric['passed']} of {metric['elements']} elements hold; "  # type: ignore[index]
          f"link-state view: {links['passed']} of {links['elements']}")  # type: ignore[index]
    for w in explicit["warnings"]:  # type: ignore[index]
        print(f"  warning: {w}")
    for p in check.pairs:
        if p.failing:
            print(f"  FAIL {p.element} yield {p.yield_lanelet} / priority {p.priority_lanelet}: "
                  f"{p.verdict}: {p.reason}")
    seeds = rec["seeds"]
    if len(seeds) > 1:  # type: ignore[arg-type]
        counts = ", ".join(f"{x['hash_seed']}: {x['summary']['failing']}" for x in seeds)  # type: ignore[union-attr]
        print(f"  failing pairs by hash seed ({rec['distinct_nets']} distinct nets): {counts}")


def _sumo_version() -> str:
    from importlib.metadata import PackageNotFoundError, version

    try:
        return version("eclipse-sumo")
    except PackageNotFoundError:
        return "unknown"


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--data-root", help="dataset root (maps/, recorded_trackfiles/); default $SHAIL_SUMO_DATA_ROOT "
                                        "or ../shared/interaction")
    ap.add_argument("--work", type=Path, help="folder for the converted scenarios (default: a temporary one)")
    ap.add_argument("--json", type=Path, help="write the results here")
    ap.add_argument("--hash-seeds", default="0", help="PYTHONHASHSEED values to convert under, e.g. 0-4 (default 0)")
    ap.add_argument("--only", nargs="*", default=None, help="labels of the cases to run, e.g. 'GL' 'FT 000' "
                                                            "(default: all)")
    args = ap.parse_args(argv)
    try:
        seeds = parse_numbers(args.hash_seeds, "--hash-seeds", 4294967295, "0-4")
        root = resolve_data_root(args.data_root)
        cases = [c for c in CASES if args.only is None or c.label in args.only]
        with tempfile.TemporaryDirectory(prefix="right_of_way_check-") as tmp:
            work = args.work or Path(tmp)
            work.mkdir(parents=True, exist_ok=True)
            records = []
            for case in cases:
                rec = run_case(case, root, work, seeds)
                print_case(rec)
                records.append(rec)
    except ShailSumoError as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 2
    if args.json:
        result = {
            "cases": [c.label for c in cases], "hash_seeds": seeds,
            "converter_version": CONVERTER_VERSION, "sumo_version": _sumo_version(),
            "matching": "recorded: from-lane lanelet + the connection's <param key=\"via\"> lanelets; geometry: "
                        "from-lane lanelet + lanelets no normal lane carries whose centre line lies within 1.5 m "
                        "(mean) of the passage's internal lanes",
            "conflicts": "a (yield link, priority link) pair is the element's conflict when their passages meet "
                         "(cross, or come within 1 m) where the priority link is on or after the priority lanelet "
                         "(anywhere when it comes from it) and the yield link on or after the yield lanelet; where "
                         "two elements order one link pair both ways, the one whose priority lanelet the meeting "
                         "lies on decides",
            "verdicts": "holds: every conflicting (foes) yield link waits for the priority link and no priority "
                        "link waits for the yield link; inverted: some priority link waits for a yield link; "
                        "unordered: foes that wait for neither; not_foes: no foes although the lanelets cross or "
                        "merge or the links meet where the element governs; no_conflict: neither; missing: a "
                        "lanelet no link follows",
            "scenes": [{k: v for k, v in r.items() if not k.startswith("_")} for r in records],
        }
        args.json.parent.mkdir(parents=True, exist_ok=True)
        args.json.write_text(json.dumps(result, indent=1) + "\n")
    return 1 if any(r["summary"]["failing"] for r in records) else 0  # type: ignore[index]


if __name__ == "__main__":
    sys.exit(main())
