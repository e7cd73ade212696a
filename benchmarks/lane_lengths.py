"""Lane lengths against lane shapes in converted SUMO networks: SUMO moves
vehicles by a lane's ``length``, so a length far from its shape's makes SUMO-driven vehicles jump
or crawl there.

    python benchmarks/lane_lengths.py out/FT/*.net.xml [more .net.xml ...]

Prints, per network, how many lanes (edges' and internal) have a ``length`` off their shape's
polyline length by more than max(0.5 m, 5 %), and the worst of them. It writes no JSON: the
count per network is its whole result (``make bench`` runs it on the embedded scene).
"""

from __future__ import annotations

import math
import sys

from lxml import etree


def off_lanes(net_file: str) -> tuple[int, list[tuple[str, float, float]]]:
    """(lanes, [(lane id, length, shape length)] of those off by more than max(0.5 m, 5 %))."""
    root = etree.parse(net_file).getroot()
    bad, n = [], 0
    for lane in root.iter("lane"):
        pts = [tuple(map(float, p.split(","))) for p in lane.get("shape").split()]
        shape_len = sum(math.dist(a, b) for a, b in zip(pts, pts[1:]))
        length = float(lane.get("length"))
        n += 1
        if abs(length - shape_len) > max(0.5, 0.05 * shape_len):
            bad.append((lane.get("id"), length, shape_len))
    return n, sorted(bad, key=lambda b: -abs(b[1] - b[2]))


def main(paths: list[str]) -> int:
    if not paths:
        print(__doc__)
        return 2
    for f in paths:
        n, bad = off_lanes(f)
        worst = ", ".join(f"{i} {a:.2f}/{b:.2f} m" for i, a, b in bad[:4])
        print(f"{f}: {n} lanes, {len(bad)} with length off shape{': ' + worst if bad else ''}")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
