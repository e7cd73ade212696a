"""How far the dataset itself lets the points-in-route-lanes metric go (a diagnostic of the data).

For each recording, reads the Lanelet2 map (with the converter's parser, since this measures the
map, not the converter), the recorded tracks and, when given, a converted scenario, and reports:

* ``outside_every_lanelet``: recorded points more than 0.5 m outside every lanelet polygon (left bound
  + reversed right bound) of the map: vehicles on areas the map does not have (driveways, parking
  lots, the far side of a curb);
* with ``--scenario``: points outside their route's lanes (the fidelity metric 2) split into those
  inside some lanelet polygon (another lanelet than the route's: a turn cut wider or tighter than
  the map's turning lanelet, a lane change inside a junction, a movement the map has no lanelet
  for) and those inside none.

    python benchmarks/fidelity_bounds.py --data-root ../shared/interaction \
        --scene DR_USA_Roundabout_EP --scenario out/EP --recording 0 [--json FILE]

It prints its report; ``--json FILE`` writes it too (none is kept in ``benchmarks/results/``).
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

import numpy as np
from matplotlib.path import Path as PolygonPath

sys.path.insert(0, str(Path(__file__).resolve().parent))
sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

import fidelity as F  # noqa: E402  (the benchmark's own readers and lane distances)
from converters.lanelet2 import read_lanelet_map  # noqa: E402

MARGIN_M = 0.5


def lanelet_polygons(osm: Path) -> list[np.ndarray]:
    m = read_lanelet_map(osm)
    return [np.vstack([ll.left.xy, ll.right.xy[::-1]]) for ll in m.lanelets.values()]


def inside_polygons(points: np.ndarray, polys: list[np.ndarray]) -> np.ndarray:
    """Mask of the points inside some polygon."""
    inside = np.zeros(len(points), bool)
    for poly in polys:
        inside |= PolygonPath(poly).contains_points(points)
    return inside


def outside_polygons(points: np.ndarray, polys: list[np.ndarray], margin: float = MARGIN_M) -> np.ndarray:
    """Mask of the points more than ``margin`` outside every polygon."""
    inside = inside_polygons(points, polys)
    out = np.flatnonzero(~inside)
    if len(out) == 0:
        return ~inside
    a = np.concatenate(polys)
    b = np.concatenate([np.roll(p, -1, axis=0) for p in polys])
    far = np.zeros(len(points), bool)
    for s in range(0, len(out), 2000):
        idx = out[s:s + 2000]
        d, _ = F.point_segment_distances(points[idx], a, b)
        far[idx] = d.min(axis=1) > margin
    return far


def measure(data_root: Path, scene: str, recording: int, scenario: Path | None) -> dict:
    polys = lanelet_polygons(data_root / "maps" / f"{scene}.osm")
    tracks = F.load_vehicle_tracks(F.track_csv_path(data_root, scene, recording))
    pts = np.concatenate(list(tracks.values()))
    far = outside_polygons(pts, polys)
    rep = {"scene": scene, "recording": recording, "points": int(len(pts)),
           "outside_every_lanelet": int(far.sum()), "outside_every_lanelet_share": round(float(far.mean()), 5)}
    if scenario is not None:
        index = F.NetIndex.read(F.find_net_file(scenario, scene))
        routes = F.load_routes(scenario / "recordings" / f"{recording:03d}.rou.xml")
        total = out_route = out_in_lanelet = 0
        for tid, p in tracks.items():
            if tid not in routes:
                continue
            total += len(p)
            ex, _ = F.lane_distances(index, p, F.route_lanes(index, routes[tid]))
            o = p[ex > F.LANE_MARGIN_M]
            out_route += len(o)
            if len(o):
                out_in_lanelet += int(inside_polygons(o, polys).sum())
        rep.update({"routed_points": total, "outside_route_lanes": out_route,
                    "outside_route_lanes_inside_some_lanelet": out_in_lanelet,
                    "outside_route_lanes_inside_no_lanelet": out_route - out_in_lanelet,
                    "points_in_route_lanes": round(1 - out_route / max(total, 1), 5),
                    "best_case_if_every_in_lanelet_point_were_covered":
                        round(1 - (out_route - out_in_lanelet) / max(total, 1), 5)})
    return rep


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--data-root", type=Path, required=True)
    ap.add_argument("--scene", required=True)
    ap.add_argument("--recording", type=int, default=0)
    ap.add_argument("--scenario", type=Path, help="converted scenario directory (optional)")
    ap.add_argument("--json", type=Path)
    args = ap.parse_args()
    if not (args.data_root / "maps" / f"{args.scene}.osm").is_file():
        print(f"error: {args.data_root}/maps/{args.scene}.osm not found; pass the dataset root with --data-root",
              file=sys.stderr)
        return 2
    rep = measure(args.data_root, args.scene, args.recording, args.scenario)
    print(json.dumps(rep, indent=1))
    if args.json:
        args.json.write_text(json.dumps(rep, indent=1) + "\n")
    return 0


if __name__ == "__main__":
    sys.exit(main())
