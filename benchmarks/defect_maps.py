"""The fidelity benchmark on the hand-made defect maps (the same maps the tests use).

Each map (and, where the defect is about routes, a recorded track on it) is written into a data root
laid out as INTERACTION's (``maps/<name>.osm``, ``recorded_trackfiles/<name>/vehicle_tracks_000.csv``),
then ``fidelity.py --all`` converts and measures every one of them:

    python benchmarks/defect_maps.py --work /tmp/defects [--json benchmarks/results/defect_maps.json] [--lane-geometry lanelet] [--convert-args "..."]

Maps: a right_of_way element with a way in a lanelet role, with a missing member, with a member in an
unknown role; two neighbour lanelets of very different lengths (a tight two-lane curve); a junction
whose passages differ in length; a crossing with a left turn the map has no lanelet for (and a car
that turns there); a two-way road where a car turns round mid-road (dead-end U-turns in the net); a
12 m wide arc driven 3.5 m inside its centre line.
"""

from __future__ import annotations

import argparse
import shutil
import sys
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(REPO))
sys.path.insert(0, str(REPO / "tests"))
sys.path.insert(0, str(REPO / "benchmarks"))

import maps_factory as mf  # noqa: E402


def _merge_with(extra: tuple[str, int, str]) -> mf.TinyMap:
    m = mf.merge()
    rel = m.relations[50000]
    rel.members = list(rel.members) + [extra]
    return m


def defect_maps() -> dict[str, tuple[mf.TinyMap, object]]:
    """name -> (map, recorded path or None)."""
    import test_lane_lengths as ll
    import test_route_detours as rd
    import test_traffic_lanes as tl

    merge = mf.merge()
    ref_line = next(ref for t, ref, role in merge.relations[50000].members if role == "ref_line")
    out: dict[str, tuple[mf.TinyMap, object]] = {
        "DEF_way_in_lanelet_role": (_merge_with(("way", ref_line, "right_of_way")), None),
        "DEF_missing_member": (_merge_with(("relation", 30099, "yield")), None),
        "DEF_unknown_role": (_merge_with(("relation", 30000, "priority")), None),
        "DEF_two_lane_curve": (ll.two_lane_curve()[0], None),
        "DEF_unequal_passages": (ll.junction_with_unequal_passages(), None),
        "DEF_turn_without_connection": (rd.cross()[0], rd.left_turn()),
        "DEF_u_turn_mid_road": (rd.two_way_road()[0], rd.u_turn_mid_road()),
        "DEF_wide_arc": (tl.wide_arc()[0], [tl.inner_path(3.5 + 0.2 * (k - 3)) for k in range(6)]),
    }
    for name, (m, _) in out.items():
        m.name = name
    return out


def write_data_root(root: Path) -> list[str]:
    """Write every defect map (and its tracks) under ``root``; returns the scene names."""
    from test_route_detours import write_track

    if root.exists():
        shutil.rmtree(root)
    (root / "maps").mkdir(parents=True)
    for name, (m, paths) in defect_maps().items():
        m.write(root / "maps")
        if paths is None:
            continue
        folder = root / "recorded_trackfiles" / name
        folder.mkdir(parents=True)
        paths = paths if isinstance(paths, list) else [paths]
        # several cars in one recording, one after another (track ids 1, 2, ...)
        csv = folder / "vehicle_tracks_000.csv"
        lines: list[str] = []
        for k, pts in enumerate(paths, start=1):
            tmp = folder / f"_{k}.csv"
            write_track(tmp, pts, speed=7.0, track_id=k)
            body = tmp.read_text().splitlines()
            lines += body if not lines else body[1:]
            tmp.unlink()
        csv.write_text("\n".join(lines) + "\n")
    return sorted(defect_maps())


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--work", type=Path, required=True, help="folder for the data root and the conversions")
    ap.add_argument("--json", type=Path, help="write fidelity's JSON report here")
    ap.add_argument("--lane-geometry", choices=("auto", "lanelet", "traffic"), default="auto",
                    help="of the maps with recordings (default auto, as convert-scenario: traffic)")
    ap.add_argument("--convert-args", default="", help="more convert-scenario options for the maps with "
                    "recordings, e.g. '--join-short-roads 6 --stream-junctions 3'")
    args = ap.parse_args(argv)
    write_data_root(args.work / "data")
    import fidelity

    cmd = ["--all", "--data-root", str(args.work / "data"), "--work", str(args.work / "converted"),
           "--convert-args", f"--lane-geometry {args.lane_geometry} {args.convert_args}".strip()]
    if args.json:
        cmd += ["--json", str(args.json)]
    return fidelity.main(cmd)


if __name__ == "__main__":
    sys.exit(main())
