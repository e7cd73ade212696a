"""Lane lengths that match lane shapes, on tiny hand-made maps.

SUMO moves vehicles by a lane's ``length``. netconvert gives every lane of an edge the edge's length
and every lane of a straight junction passage (one internal edge) their average, so two neighbour
lanelets of very different lengths must not become one edge, and a junction whose passages differ in
length must keep each passage's own length. Target: every lane within max(0.5 m, 5 %) of its shape.
"""

from __future__ import annotations

import math
import os
import subprocess
from pathlib import Path

import numpy as np
import sumolib
from lxml import etree

import maps_factory as mf
from converters.lanelet2 import read_lanelet_map
from converters.network import build_network, lane_length_tolerance
from shail_sumo.sumo_home import sumo_binary

W = 3.5


def _lane_errors(net_file: Path) -> list[tuple[str, float, float]]:
    """(lane id, length, shape length) of every lane (internal ones included) off by more than the tolerance."""
    net = sumolib.net.readNet(str(net_file), withInternal=True)
    bad = []
    for e in net.getEdges(withInternal=True):
        for ln in e.getLanes():
            shape = np.array(ln.getShape())
            own = float(np.hypot(*np.diff(shape, axis=0).T).sum())
            if abs(ln.getLength() - own) > lane_length_tolerance(own):
                bad.append((ln.getID(), ln.getLength(), own))
    return bad


def two_lane_curve() -> tuple[mf.TinyMap, int, int]:
    """A 90-degree two-lane curve (counter-clockwise) around (0, 0): the inner lane's centre line has
    radius 3.25 m (5.1 m long), the outer one 6.75 m (10.6 m); they share their middle line (dashed)."""
    m = mf.TinyMap("two_lane_curve")
    n = 19

    def arc(r: float) -> np.ndarray:
        return mf.arc((0.0, 0.0), r, -math.pi / 2, 0.0, n)

    inner_left = m.way(m.bound(arc(1.5)), mf.CURB)
    middle = m.way(m.bound(arc(5.0)), mf.DASHED)
    outer_right = m.way(m.bound(arc(8.5)), mf.CURB)
    outer = m.lanelet(middle, outer_right, arc(6.75), W)
    inner = m.lanelet(inner_left, middle, arc(3.25), W)
    m.successors = {outer: (), inner: ()}
    return m, inner, outer


def junction_with_unequal_passages() -> mf.TinyMap:
    """A two-lane road (x 0-50) through a junction (x 50-60) into a two-lane road (x 60-110); in the
    junction lane 0 runs straight (10 m) and lane 1 swings 3 m out and back (12.2 m); a two-way road
    crossing at x = 55 makes the whole passage a junction."""
    m = mf.TinyMap("unequal_passages")

    def road(x0: float, x1: float, ends: dict | None) -> tuple[int, int, dict]:
        k = 11
        e = ends or {}
        right = m.way(m.bound(mf.line((x0, -W), (x1, -W), k), e.get("r"), None), mf.CURB)
        middle = m.way(m.bound(mf.line((x0, 0.0), (x1, 0.0), k), e.get("m"), None), mf.DASHED)
        left = m.way(m.bound(mf.line((x0, W), (x1, W), k), e.get("l"), None), mf.SOLID)
        lane0 = m.lanelet(middle, right, mf.line((x0, -W / 2), (x1, -W / 2), k), W)
        lane1 = m.lanelet(left, middle, mf.line((x0, W / 2), (x1, W / 2), k), W)
        last = {"r": m.ways[right].nodes[-1], "m": m.ways[middle].nodes[-1], "l": m.ways[left].nodes[-1]}
        first = {"r": m.ways[right].nodes[0], "m": m.ways[middle].nodes[0], "l": m.ways[left].nodes[0]}
        return lane0, lane1, {"first": first, "last": last}

    a0, a1, a = road(0.0, 50.0, None)
    x = np.linspace(50.0, 60.0, 41)
    bump = 3.0 * np.sin(math.pi * (x - 50.0) / 10.0)
    straight_c = np.column_stack([x, np.full_like(x, -W / 2)])
    swing_c = np.column_stack([x, W / 2 + bump])
    # the junction lanelets: new bound ways between the roads' end and start nodes
    b_first: dict[str, int] = {k: m.node((60.0, y)) for k, y in (("r", -W), ("m", 0.0), ("l", W))}
    p0 = m.lanelet(m.way(m.bound(mf.offset(straight_c, W / 2), a["last"]["m"], b_first["m"]), mf.VIRTUAL),
                   m.way(m.bound(mf.offset(straight_c, -W / 2), a["last"]["r"], b_first["r"]), mf.VIRTUAL),
                   straight_c, W)
    p1 = m.lanelet(m.way(m.bound(mf.offset(swing_c, W / 2), a["last"]["l"], b_first["l"]), mf.VIRTUAL),
                   m.way(m.bound(mf.offset(swing_c, -W / 2), a["last"]["m"], b_first["m"]), mf.VIRTUAL),
                   swing_c, W)
    b0, b1, _ = road(60.0, 110.0, b_first)
    up = mf._strip(m, mf.line((55.0 + W / 2, -30.0), (55.0 + W / 2, 30.0), 13), W, mf.SOLID, mf.CURB)
    down = mf._strip(m, mf.line((55.0 - W / 2, 30.0), (55.0 - W / 2, -30.0), 13), W, mf.SOLID, mf.CURB)
    m.successors = {a0: (p0,), a1: (p1,), p0: (b0,), p1: (b1,), b0: (), b1: (), up: (), down: ()}
    return m


def test_neighbour_lanelets_of_very_different_lengths_do_not_become_one_edge(tmp_path: Path) -> None:
    m, inner, outer = two_lane_curve()
    net_file = tmp_path / "curve.net.xml"
    build, _ = build_network(read_lanelet_map(m.write(tmp_path)), net_file)
    net = sumolib.net.readNet(str(net_file))
    for e in net.getEdges():  # each lanelet on an edge of its own
        assert len(e.getLanes()) == 1
    lanelets = sorted(int(ln.getParam("lanelet")) for e in net.getEdges() for ln in e.getLanes())
    assert lanelets == sorted([inner, outer])
    assert _lane_errors(net_file) == []
    # as one edge they would be 2.7 m off: what the split avoids
    merged = build_network_plan_lengths(m, tmp_path)
    assert max(abs(a - b) for a, b in merged) > 2.0


def build_network_plan_lengths(m: mf.TinyMap, tmp_path: Path) -> list[tuple[float, float]]:
    """(lane length, shape length) of the curve's lanes when they are bundled into one edge."""
    from converters.network import run_netconvert, write_plain_xml, build_network_plan

    build = build_network_plan(read_lanelet_map(m.write(tmp_path / "b")))
    (edge,) = build.edges.values()
    assert len(edge["lanes"]) == 2  # bundled without the check
    paths = write_plain_xml(build, tmp_path / "bundled")
    run_netconvert(paths, tmp_path / "bundled.net.xml")
    net = sumolib.net.readNet(str(tmp_path / "bundled.net.xml"))
    out = []
    for ln in net.getEdges()[0].getLanes():
        shape = np.array(ln.getShape())
        out.append((ln.getLength(), float(np.hypot(*np.diff(shape, axis=0).T).sum())))
    return out


def test_a_junction_whose_passages_differ_in_length_keeps_each_passages_length(tmp_path: Path) -> None:
    m = junction_with_unequal_passages()
    net_file = tmp_path / "j.net.xml"
    build_network(read_lanelet_map(m.write(tmp_path)), net_file)
    net = sumolib.net.readNet(str(net_file), withInternal=True)
    grouped = [e for e in net.getEdges(withInternal=True) if e.getFunction() == "internal" and len(e.getLanes()) == 2]
    assert grouped, "netconvert put the two straight passages on one internal edge (what this test is about)"
    lengths = sorted(ln.getLength() for ln in grouped[0].getLanes())
    assert lengths[1] - lengths[0] > 1.0  # each keeps its own (netconvert alone gives both the average)
    assert _lane_errors(net_file) == []
    # SUMO loads it and drives a vehicle through each passage, covering each passage's own length
    edges = {int(ln.getParam("lanelet")): e.getID() for e in net.getEdges(withInternal=False) for ln in e.getLanes()}
    a = net.getEdge(edges[30000])
    b = net.getEdge(edges[30004])
    routes = tmp_path / "two.rou.xml"
    routes.write_text(
        '<routes>\n  <vType id="car" vClass="passenger" sigma="0"/>\n'
        + "".join(f'  <vehicle id="v{k}" type="car" depart="{k}" departLane="{k}" arrivalLane="{k}" departSpeed="max">'
                  f'<route edges="{a.getID()} {b.getID()}"/></vehicle>\n' for k in (0, 1))
        + "</routes>\n")
    trip = tmp_path / "trip.xml"
    proc = subprocess.run([sumo_binary("sumo"), "-n", str(net_file), "-r", str(routes), "--end", "100",
                           "--no-step-log", "true", "--tripinfo-output", str(trip)],
                          capture_output=True, text=True, env={**os.environ, "LC_ALL": "C"}, timeout=60)
    out = proc.stdout + proc.stderr
    assert proc.returncode == 0 and "Error" not in out, out
    infos = {i.get("id"): float(i.get("routeLength")) for i in etree.parse(str(trip)).getroot().findall("tripinfo")}
    assert set(infos) == {"v0", "v1"}
    assert infos["v1"] - infos["v0"] > 1.0  # the swinging passage is longer, and SUMO drives it so
