"""Figure: recorded tracks against the lane chain their routes follow in a converted scenario
(fidelity metric 3 visualised), e.g. why FT's route lengths exceed the driven ones.

    python benchmarks/plot_route_vs_track.py --data-root ../shared/interaction \
        --scene DR_USA_Roundabout_FT --scenario out/FT --recording 0 --tracks 59 93 --out docs/figures/ft_routes.png

Its output is the figure at ``--out`` (no JSON).
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))
import fidelity as F  # noqa: E402


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--data-root", type=Path, required=True)
    ap.add_argument("--scene", required=True)
    ap.add_argument("--scenario", type=Path, required=True)
    ap.add_argument("--recording", type=int, default=0)
    ap.add_argument("--tracks", type=int, nargs="+", required=True)
    ap.add_argument("--out", type=Path, required=True)
    args = ap.parse_args()
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    index = F.NetIndex.read(F.find_net_file(args.scenario, args.scene))
    tracks = F.load_vehicle_tracks(F.track_csv_path(args.data_root, args.scene, args.recording))
    routes = F.load_routes(args.scenario / "recordings" / f"{args.recording:03d}.rou.xml")
    fig, ax = plt.subplots(figsize=(10, 9))
    for e in index.net.getEdges(withInternal=True):
        for lane in e.getLanes():
            s = np.array(lane.getShape())
            ax.plot(s[:, 0], s[:, 1], color="0.8", lw=0.6)
    for tid in args.tracks:
        if tid not in tracks or tid not in routes:
            print(f"error: track {tid} is not a routed vehicle of recording {args.recording:03d}", file=sys.stderr)
            return 2
        p = tracks[tid]
        chain = F.build_lane_chain(index, routes[tid], p)
        err = F.route_length_error(index, routes[tid], p)
        line, = ax.plot(p[:, 0], p[:, 1], lw=2.2, label=f"track {tid}: recorded {F.recorded_path_length(p):.0f} m")
        a = np.vstack([chain.seg_a, chain.seg_b[-1:]])
        ax.plot(a[:, 0], a[:, 1], "--", lw=1.4, color=line.get_color(),
                label=f"track {tid}: lane chain of its route (length error {100 * (err or 0):.0f} %)")
    ax.set_aspect("equal")
    ax.legend(fontsize=8, loc="upper left")
    ax.set_title(f"{args.scene} {args.recording:03d}: recorded paths (solid) vs lane centre lines of their routes (dashed)",
                 fontsize=9)
    args.out.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(args.out, dpi=90, bbox_inches="tight")
    return 0


if __name__ == "__main__":
    sys.exit(main())
