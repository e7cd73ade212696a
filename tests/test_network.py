"""Tests of :mod:`converters.network` on the tiny maps of ``tests/data/maps``, read back with sumolib.

Each map is converted once per module (``build_network`` into a temporary folder); the SUMO topology
and geometry are compared with the ground truth of ``tests/maps_factory.py`` (the lanelet centre
lines and widths the maps were drawn from, and the intended lanelet successors). SUMO itself then
loads each network and drives one vehicle along it, and the ``shail-sumo convert-scenario`` command
line is run as a user would.
"""

from __future__ import annotations

import json
import os
import subprocess
import sys
from dataclasses import dataclass
from pathlib import Path
from typing import Callable, Iterator

import numpy as np
import pytest
import sumolib
from lxml import etree

import maps_factory as mf
from converters.geometry import project_onto_polyline
from converters.lanelet2 import LaneletMap, read_lanelet_map
from converters.network import NetworkBuild, NetworkConfig, build_network
from shail_sumo.sumo_home import sumo_binary

MAPS = sorted(mf.FACTORIES)
SHAPE_TOL = 0.3  # m, lane shape vs lanelet centre line
WIDTH_TOL = 0.2  # m, lane width vs lanelet width
CLI = [sys.executable, "-m", "shail_sumo.cli"]
ENV = {**os.environ, "LC_ALL": "C", "COLUMNS": "120"}


# ----------------------------------------------------------------------------------------------
# building once per module
# ----------------------------------------------------------------------------------------------
@dataclass
class Built:
    name: str
    tm: mf.TinyMap
    lm: LaneletMap
    plan: NetworkBuild
    warnings: list[str]
    path: Path
    net: sumolib.net.Net
    root: etree._Element

    def lanes(self) -> Iterator[tuple[sumolib.net.edge.Edge, sumolib.net.lane.Lane, int]]:
        """(edge, lane, lanelet id) of every normal lane."""
        for e in self.net.getEdges(withInternal=False):
            for ln in e.getLanes():
                yield e, ln, int(ln.getParam("lanelet"))

    def lanelets_with_lanes(self) -> set[int]:
        return {lid for _, _, lid in self.lanes()}

    def edges_of(self, lanelet: int) -> list[str]:
        """The normal edges carrying ``lanelet``, in driving order (``#k`` order)."""
        ids = {e.getID() for e, _, lid in self.lanes() if lid == lanelet}
        return sorted(ids, key=lambda i: int(i.split("#")[1]) if "#" in i else 0)

    def connections(self) -> list[sumolib.net.connection.Connection]:
        out = []
        for e in self.net.getEdges(withInternal=False):
            for conns in e.getOutgoing().values():
                out.extend(c for c in conns if not c.getTo().getID().startswith(":"))
        return out

    def conn_lanelets(self, c: sumolib.net.connection.Connection) -> tuple[int, int]:
        return int(c.getFromLane().getParam("lanelet")), int(c.getToLane().getParam("lanelet"))


@pytest.fixture(scope="session")
def built(tmp_path_factory: pytest.TempPathFactory) -> Callable[[str], Built]:
    cache: dict[str, Built] = {}

    def get(name: str) -> Built:
        if name not in cache:
            folder = tmp_path_factory.mktemp(name)
            lm = read_lanelet_map(mf.map_path(name))
            path = folder / f"{name}.net.xml"
            plan, warnings = build_network(lm, path, keep_plain=True)
            net = sumolib.net.readNet(str(path), withInternal=True)
            cache[name] = Built(name, mf.build(name), lm, plan, warnings, path, net, etree.parse(str(path)).getroot())
        return cache[name]

    return get


def _reach(tm: mf.TinyMap, start: int, has_lane: set[int]) -> set[int]:
    """Lanelets with a normal lane reached from ``start`` through lanelets that have none (junction-only)."""
    out: set[int] = set()
    stack = list(tm.successors[start])
    seen: set[int] = set()
    while stack:
        s = stack.pop()
        if s in seen:
            continue
        seen.add(s)
        if s in has_lane:
            out.add(s)
        else:
            stack.extend(tm.successors[s])
    return out


def _between(tm: mf.TinyMap, a: int, b: int) -> set[int]:
    """``a``, ``b`` and every lanelet on a successor path from ``a`` to ``b`` (at most 4 steps)."""
    out = {a, b}
    paths = [[a]]
    for _ in range(4):
        paths = [p + [s] for p in paths for s in tm.successors[p[-1]]]
        for p in paths:
            if p[-1] == b:
                out.update(p)
    return out


# ----------------------------------------------------------------------------------------------
# edges and lanes
# ----------------------------------------------------------------------------------------------
EXPECTED_EDGES: dict[str, dict[str, tuple[int, ...]]] = {
    "straight": {"30000": (30000,), "30001": (30001,)},
    "two_lanes_dashed": {"30000+30001": (30000, 30001), "30002+30003": (30002, 30003)},
    "merge": {"30000": (30000,), "30001": (30001,), "30002": (30002,)},
    "diverge": {"30000": (30000,), "30001": (30001,), "30002": (30002,)},
    "roundabout": {str(lid): (lid,) for lid in range(30000, 30012)},
    "reversed_bounds": {"30000+30002": (30000, 30002), "30001": (30001,)},
}


@pytest.mark.parametrize("name", MAPS)
def test_edges_lanes_and_lanelet_params(built: Callable[[str], Built], name: str) -> None:
    b = built(name)
    got = {e.getID(): tuple(int(ln.getParam("lanelet")) for ln in e.getLanes())
           for e in b.net.getEdges(withInternal=False)}
    assert got == EXPECTED_EDGES[name]
    for e in b.net.getEdges(withInternal=False):  # lane 0 is the rightmost
        lanes = e.getLanes()
        for right, left in zip(lanes, lanes[1:]):
            spec_r, spec_l = b.tm.lanelets[int(right.getParam("lanelet"))], b.tm.lanelets[int(left.getParam("lanelet"))]
            assert spec_r.left == spec_l.right  # they share the boundary way


@pytest.mark.parametrize("name", MAPS)
def test_every_lane_names_its_lanelet_and_every_lanelet_is_in_the_net(built: Callable[[str], Built], name: str) -> None:
    b = built(name)
    for e, ln, lid in b.lanes():
        assert lid in b.tm.lanelets, f"lane {ln.getID()} names unknown lanelet {lid}"
        base = e.getID().split("#")[0]
        assert str(lid) in base.split("+"), f"edge {e.getID()} carries lanelet {lid}"
        assert base.split("+")[ln.getIndex()] == str(lid)
    covered = b.lanelets_with_lanes() | {v for c in b.plan.connections for v in c["via"]}
    assert covered == set(b.tm.vehicle_lanelets)
    edge_param = {e.getID(): e.getParam("lanelets") for e in b.net.getEdges(withInternal=False)}
    assert all(v == " ".join(e.split("#")[0].split("+")) for e, v in edge_param.items())


@pytest.mark.parametrize("name", MAPS)
def test_connections_exactly_along_lanelet_successors(built: Callable[[str], Built], name: str) -> None:
    b = built(name)
    has_lane = b.lanelets_with_lanes()
    conns = b.connections()
    keys = [(c.getFrom().getID(), c.getFromLane().getIndex(), c.getTo().getID(), c.getToLane().getIndex()) for c in conns]
    assert len(keys) == len(set(keys)), "duplicate connections"
    got: set[tuple[int, int]] = set()
    for c in conns:
        a, s = b.conn_lanelets(c)
        if a == s:  # a lanelet cut into pieces: #k -> #k+1 only
            fr, to = c.getFrom().getID(), c.getTo().getID()
            assert "#" in fr and to == f"{fr.split('#')[0]}#{int(fr.split('#')[1]) + 1}"
        else:
            got.add((a, s))
    expected = {(a, s) for a in has_lane for s in _reach(b.tm, a, has_lane)}
    assert got == expected


TOUCHING_UNRELATED = {"merge": 1, "diverge": 1, "roundabout": 6}


@pytest.mark.parametrize("name", MAPS)
def test_no_connection_between_touching_unrelated_lanelets(built: Callable[[str], Built], name: str) -> None:
    """Lanelets that share nodes (merging pairs, diverging pairs, neighbours) but are not successors are
    never connected, in either direction."""
    b = built(name)
    has_lane = sorted(b.lanelets_with_lanes())
    nodes = {lid: set(b.tm.ways[sp.left].nodes) | set(b.tm.ways[sp.right].nodes)
             for lid, sp in b.tm.lanelets.items()}
    pairs = {b.conn_lanelets(c) for c in b.connections()}
    touching = [(a, s) for i, a in enumerate(has_lane) for s in has_lane[i + 1:]
                if nodes[a] & nodes[s] and s not in _reach(b.tm, a, set(has_lane)) and a not in _reach(b.tm, s, set(has_lane))
                and b.edges_of(a) != b.edges_of(s)]
    assert len(touching) >= TOUCHING_UNRELATED.get(name, 0)
    for a, s in touching:
        assert (a, s) not in pairs and (s, a) not in pairs


def test_roundabout_arms_start_and_end_at_dead_ends(built: Callable[[str], Built]) -> None:
    b = built("roundabout")
    ids = mf.roundabout_ids()
    for k in range(3):
        assert b.net.getEdge(str(ids.entry[k])).getFromNode().getType() == "dead_end"
        assert b.net.getEdge(str(ids.exit[k])).getToNode().getType() == "dead_end"
        assert not b.net.getEdge(str(ids.entry[k])).getIncoming()
        assert not b.net.getEdge(str(ids.exit[k])).getOutgoing()


# ----------------------------------------------------------------------------------------------
# geometry
# ----------------------------------------------------------------------------------------------
@pytest.mark.parametrize("name", MAPS)
def test_lane_widths_match_the_lanelet_width(built: Callable[[str], Built], name: str) -> None:
    b = built(name)
    bad = {ln.getID(): round(ln.getWidth(), 2) for _, ln, lid in b.lanes()
           if abs(ln.getWidth() - b.tm.lanelets[lid].width) > WIDTH_TOL}
    assert bad == {}


def test_roundabout_ring_lane_widths(built: Callable[[str], Built]) -> None:
    b = built("roundabout")
    ids = mf.roundabout_ids()
    for lid in ids.section + ids.gap:
        for e in b.edges_of(lid):
            assert abs(b.net.getEdge(e).getLane(0).getWidth() - mf.RING_WIDTH) <= WIDTH_TOL


@pytest.mark.parametrize("name", MAPS)
def test_lane_shapes_follow_the_lanelet_centre_lines(built: Callable[[str], Built], name: str) -> None:
    b = built(name)
    for _, ln, lid in b.lanes():
        centre = mf.dense(b.tm.lanelets[lid].centre)
        shape = np.array(ln.getShape())
        d, s, _ = project_onto_polyline(shape, centre)
        assert d.max() <= SHAPE_TOL, f"lane {ln.getID()} is {d.max():.2f} m off lanelet {lid}"
        assert np.all(np.diff(s) >= -1e-6) and s[-1] - s[0] > 1.0, f"lane {ln.getID()} runs backwards"


@pytest.mark.parametrize("name", MAPS)
def test_internal_lanes_follow_the_lanelets_they_pass(built: Callable[[str], Built], name: str) -> None:
    b = built(name)
    for c in b.connections():
        a, s = b.conn_lanelets(c)
        centres = [mf.dense(b.tm.lanelets[x].centre) for x in _between(b.tm, a, s)]
        lane_id = c.getViaLaneID()
        while lane_id:
            shape = np.array(b.net.getLane(lane_id).getShape())
            d = np.min([project_onto_polyline(shape, cl)[0] for cl in centres], axis=0)
            assert d.max() <= SHAPE_TOL, f"internal lane {lane_id} ({a} -> {s}) is {d.max():.2f} m off"
            nxt = [x for x in b.net.getLane(lane_id).getOutgoing() if x.getToLane().getID().startswith(":")]
            lane_id = nxt[0].getToLane().getID() if nxt else ""


@pytest.mark.parametrize("name", MAPS)
def test_sumo_coordinates_are_map_coordinates(built: Callable[[str], Built], name: str) -> None:
    b = built(name)
    assert tuple(b.net.getLocationOffset()) == (0.0, 0.0)
    assert b.root.find("location").get("netOffset") == "0.00,0.00"
    for e, ln, lid in b.lanes():
        if not e.getIncoming():  # a map start: the lane starts at the lanelet's start cross-section
            start = b.tm.lanelets[lid].centre[0]
            assert np.hypot(*(np.array(ln.getShape()[0]) - start)) < 0.35
    xs = np.concatenate([b.tm.lanelets[lid].centre for lid in b.tm.vehicle_lanelets])
    x0, y0, x1, y1 = (float(v) for v in b.root.find("location").get("convBoundary").split(","))
    assert x0 >= xs[:, 0].min() - 2.5 and x1 <= xs[:, 0].max() + 2.5
    assert y0 >= xs[:, 1].min() - 2.5 and y1 <= xs[:, 1].max() + 2.5


def test_straight_lane_geometry_and_speed(built: Callable[[str], Built]) -> None:
    b = built("straight")
    lane = b.net.getEdge("30000").getLane(0)
    assert lane.getLength() == pytest.approx(100.0, abs=1.0)  # less the node shapes (0.3 m squares) at both ends
    assert lane.getWidth() == pytest.approx(3.5, abs=0.01)
    assert lane.getSpeed() == pytest.approx(25 * 0.44704, abs=0.01)
    (x0, y0), (x1, y1) = lane.getShape()[0], lane.getShape()[-1]
    assert np.degrees(np.arctan2(y1 - y0, x1 - x0)) == pytest.approx(30.0, abs=0.1)
    assert (x0, y0) == pytest.approx(mf.STRAIGHT_START, abs=0.35)
    assert b.net.getEdge("30001").getLane(0).getLength() == pytest.approx(60.0, abs=1.0)


# ----------------------------------------------------------------------------------------------
# lane changes
# ----------------------------------------------------------------------------------------------
def _may_change(root: etree._Element, lane_id: str, attr: str) -> bool:
    """Whether a passenger car may change from ``lane_id`` (net.xml ``changeLeft``/``changeRight``)."""
    ln = root.find(f".//lane[@id='{lane_id}']")
    value = ln.get(attr)
    return value is None or "all" in value.split() or "passenger" in value.split()


def test_lane_change_allowed_across_a_dashed_way(built: Callable[[str], Built]) -> None:
    b = built("two_lanes_dashed")
    assert _may_change(b.root, "30000+30001_0", "changeLeft")
    assert _may_change(b.root, "30000+30001_1", "changeRight")
    lanes = b.plan.edges["30000+30001"]["lanes"]
    assert lanes[0]["change_left"] and lanes[1]["change_right"]


def test_plan_forbids_lane_change_across_a_solid_way(built: Callable[[str], Built]) -> None:
    lanes = built("two_lanes_dashed").plan.edges["30002+30003"]["lanes"]
    assert not lanes[0]["change_left"] and not lanes[1]["change_right"]


def test_lane_change_forbidden_across_a_solid_way(built: Callable[[str], Built]) -> None:
    b = built("two_lanes_dashed")
    assert not _may_change(b.root, "30002+30003_0", "changeLeft")
    assert not _may_change(b.root, "30002+30003_1", "changeRight")


# ----------------------------------------------------------------------------------------------
# junctions and right of way
# ----------------------------------------------------------------------------------------------
def _states(b: Built) -> dict[tuple[str, str], str]:
    return {(c.getFrom().getID(), c.getTo().getID()): c.getState() for c in b.connections()}


def test_merge_side_yields_to_main(built: Callable[[str], Built]) -> None:
    b = built("merge")
    assert _states(b) == {("30000", "30002"): "M", ("30001", "30002"): "m"}
    main, side = b.net.getEdge("30000"), b.net.getEdge("30001")
    assert main.getToNode() is side.getToNode() is b.net.getEdge("30002").getFromNode()
    node = main.getToNode()
    assert node.getType() == "priority" and len(node.getInternal()) == 2
    (row,) = b.plan.right_of_way
    assert row["junction"] is not None and row["yield_edges"] == ["30001"] and row["priority_edges"] == ["30000"]


def test_diverge_has_one_junction_and_no_yielding(built: Callable[[str], Built]) -> None:
    b = built("diverge")
    assert _states(b) == {("30000", "30001"): "M", ("30000", "30002"): "M"}
    assert b.net.getEdge("30001").getFromNode() is b.net.getEdge("30002").getFromNode() is b.net.getEdge("30000").getToNode()


def test_roundabout_entries_yield_to_the_ring(built: Callable[[str], Built]) -> None:
    b = built("roundabout")
    ids = mf.roundabout_ids()
    states = _states(b)
    for k in range(3):
        entry, section, gap = str(ids.entry[k]), str(ids.section[k]), str(ids.gap[k])
        assert states[(entry, gap)] == "m"
        assert states[(section, gap)] == "M"
        assert b.net.getEdge(entry).getToNode() is b.net.getEdge(section).getToNode()
    yielding = {k for k, v in states.items() if v.islower()}
    assert yielding == {(str(ids.entry[k]), str(ids.gap[k])) for k in range(3)}
    assert all(r["junction"] is not None and r["lane_level"] for r in b.plan.right_of_way)


@pytest.mark.parametrize("name", ["straight", "two_lanes_dashed", "reversed_bounds"])
def test_maps_without_right_of_way_have_only_major_links(built: Callable[[str], Built], name: str) -> None:
    b = built(name)
    assert all(s == "M" for s in _states(b).values())
    assert b.plan.right_of_way == []


@pytest.mark.parametrize("name", MAPS)
def test_netconvert_reports_no_errors_or_warnings(built: Callable[[str], Built], name: str) -> None:
    b = built(name)
    assert b.warnings == []
    assert b.path.stat().st_size > 0


@pytest.mark.parametrize("name", ["merge", "diverge", "roundabout"])
def test_plain_connections_carry_via_lanelets(built: Callable[[str], Built], name: str) -> None:
    """The plan (and the plain .con.xml handed to netconvert) names the junction lanelets passed."""
    b = built(name)
    internal = [c for c in b.plan.connections if c["internal"]]
    assert internal and all(c["via"] for c in internal)
    for c in internal:
        assert set(c["via"]) <= _between(b.tm, c["from_lanelet"], b.plan.edges[c["to"]]["lanes"][c["toLane"]]["lanelet"])
    con = etree.parse(str(b.path.parent / f"{name}.con.xml")).getroot()
    assert len(con.findall("connection/param[@key='via']")) == len(internal)


@pytest.mark.parametrize("name", ["merge", "diverge", "roundabout"])
def test_net_connections_carry_via_lanelets(built: Callable[[str], Built], name: str) -> None:
    b = built(name)
    want = {(c["from"], c["fromLane"], c["to"], c["toLane"]): " ".join(map(str, c["via"]))
            for c in b.plan.connections if c["via"]}
    got = {(c.getFrom().getID(), c.getFromLane().getIndex(), c.getTo().getID(), c.getToLane().getIndex()):
           c.getParam("via") for c in b.connections()}
    assert want and {k: got.get(k) for k in want} == want


# ----------------------------------------------------------------------------------------------
# SUMO drives the converted networks
# ----------------------------------------------------------------------------------------------
ROUTES: dict[str, list[int]] = {  # lanelet paths
    "straight": [30000, 30001],
    "two_lanes_dashed": [30000],
    "merge": [30001, 30002],
    "diverge": [30000, 30002],
    "roundabout": [30006, 30003, 30001, 30004, 30011],  # enter at arm 0, leave at arm 2
    "reversed_bounds": [30000, 30001],
}


@pytest.mark.parametrize("name", MAPS)
def test_sumo_loads_the_network_and_drives_a_vehicle(built: Callable[[str], Built], name: str) -> None:
    b = built(name)
    edges: list[str] = []
    for lid in ROUTES[name]:
        for e in b.edges_of(lid):
            if not edges or edges[-1] != e:
                edges.append(e)
    work = b.path.parent
    routes = work / "one.rou.xml"
    routes.write_text(
        '<routes>\n  <vType id="car" vClass="passenger" sigma="0"/>\n'
        f'  <vehicle id="v0" type="car" depart="0" departLane="best" departSpeed="max">\n'
        f'    <route edges="{" ".join(edges)}"/>\n  </vehicle>\n</routes>\n')
    trip = work / "trip.xml"
    proc = subprocess.run([sumo_binary("sumo"), "-n", str(b.path), "-r", str(routes), "--end", "200",
                           "--no-step-log", "true", "--tripinfo-output", str(trip)],
                          capture_output=True, text=True, env=ENV, timeout=60)
    out = proc.stdout + proc.stderr
    assert proc.returncode == 0, out
    assert "Error" not in out and "teleport" not in out.lower(), out
    (info,) = etree.parse(str(trip)).getroot().findall("tripinfo")
    assert info.get("id") == "v0" and float(info.get("arrival")) > 0
    assert info.get("arrivalLane").rsplit("_", 1)[0] == edges[-1]
    length = sum(b.net.getEdge(e).getLength() for e in edges)
    assert float(info.get("routeLength")) >= 0.9 * length


# ----------------------------------------------------------------------------------------------
# the command line
# ----------------------------------------------------------------------------------------------
def _cli(*args: str | Path, cwd: Path) -> subprocess.CompletedProcess[str]:
    return subprocess.run([*CLI, "convert-scenario", *map(str, args)], capture_output=True, text=True,
                          env=ENV, cwd=cwd, timeout=120)


def _snapshot(folder: Path) -> dict[str, bytes]:
    return {str(p.relative_to(folder)): p.read_bytes() for p in sorted(folder.rglob("*")) if p.is_file()}


def test_cli_converts_a_tiny_map(tmp_path: Path) -> None:
    out = tmp_path / "scen"
    proc = _cli("--map", mf.map_path("merge"), "--out", out, cwd=tmp_path)
    assert proc.returncode == 0, proc.stderr
    assert (out / "merge.net.xml").is_file()
    manifest = json.loads((out / "manifest.json").read_text())
    assert manifest["scene"] == "merge"
    assert manifest["network"]["file"] == "merge.net.xml"
    assert manifest["network"]["edges"] == {"30000": [30000], "30001": [30001], "30002": [30002]}
    assert manifest["network"]["map_counts"]["lanelets"] == 3
    assert manifest["network"]["right_of_way"][0]["junction"] is not None
    assert manifest["recordings"] == {}
    assert sorted(p.name for p in tmp_path.iterdir()) == ["scen"]  # no temporary siblings left
    net = sumolib.net.readNet(str(out / "merge.net.xml"))
    assert {e.getID() for e in net.getEdges()} == {"30000", "30001", "30002"}


@pytest.mark.integration
def test_a_conversion_is_reproducible_byte_for_byte_and_names_no_folder(tmp_path: Path) -> None:
    nets = []
    for name in ("a", "b"):
        out = tmp_path / name
        proc = _cli("--map", mf.map_path("roundabout"), "--out", out, cwd=tmp_path)
        assert proc.returncode == 0, proc.stderr
        nets.append((out / "roundabout.net.xml").read_bytes())
    assert nets[0] == nets[1]
    assert str(tmp_path).encode() not in nets[0] and b"<!--" not in nets[0]


def _assert_one_line_error(proc: subprocess.CompletedProcess[str], *fragments: str) -> None:
    assert proc.returncode == 2, (proc.stdout, proc.stderr)
    err = proc.stderr.strip()
    assert "\n" not in err, err
    assert "Traceback" not in proc.stderr and "Traceback" not in proc.stdout
    assert err.startswith("shail-sumo convert-scenario: error: ")
    for f in fragments:
        assert f in err, err


def test_cli_missing_map_exits_2_and_writes_nothing(tmp_path: Path) -> None:
    out = tmp_path / "scen"
    proc = _cli("--map", tmp_path / "nope.osm", "--out", out, "--quiet", cwd=tmp_path)
    _assert_one_line_error(proc, "nope.osm", "not found")
    assert list(tmp_path.iterdir()) == []


def test_cli_non_xml_map_exits_2_and_writes_nothing(tmp_path: Path) -> None:
    bad = tmp_path / "bad.osm"
    bad.write_text("<osm><node id='1'\n")
    out = tmp_path / "scen"
    proc = _cli("--map", bad, "--out", out, "--quiet", cwd=tmp_path)
    _assert_one_line_error(proc, "bad.osm", "not well-formed XML")
    assert sorted(p.name for p in tmp_path.iterdir()) == ["bad.osm"]


@pytest.mark.integration
def test_cli_failure_keeps_an_existing_good_scenario(tmp_path: Path) -> None:
    out = tmp_path / "scen"
    assert _cli("--map", mf.map_path("straight"), "--out", out, "--quiet", cwd=tmp_path).returncode == 0
    before = _snapshot(out)
    assert "straight.net.xml" in before and "manifest.json" in before
    broken = mf.straight()
    broken.lanelets[30001].right = 19999
    bad = broken.write(tmp_path / "maps")
    proc = _cli("--map", bad, "--out", out, "--quiet", cwd=tmp_path)
    _assert_one_line_error(proc, "missing way 19999")
    assert _snapshot(out) == before
    assert sorted(p.name for p in tmp_path.iterdir()) == ["maps", "scen"]


def _passage_inputs(line: str) -> tuple[object, dict, list[dict]]:
    """Two passages side by side through a junction (lanelets 3 and 4, sharing way 20 of the kind
    ``line``) from edges A and C into lanes 1 and 0 of a two-lane road B."""
    from types import SimpleNamespace as NS

    def way(i: int, kind: str = "solid") -> object:
        return NS(id=i, virtual=kind == "virtual", dashed=kind == "dashed")

    lanelets = {3: NS(left=way(21), right=way(20, line)), 4: NS(left=way(20, line), right=way(22))}
    edges = {"B": {"lanes": [{"shape": np.array([[20.0, 0.0], [40.0, 0.0]])},
                             {"shape": np.array([[20.0, 3.5], [40.0, 3.5]])}]}}
    conns = [
        {"from": "A", "fromLane": 0, "to": "B", "toLane": 1, "internal": True, "via": [3],
         "shape": np.array([[0.0, 3.5], [10.0, 3.5], [20.0, 3.5]])},
        {"from": "C", "fromLane": 0, "to": "B", "toLane": 0, "internal": True, "via": [4],
         "shape": np.array([[0.0, 0.0], [10.0, 0.0], [20.0, 0.0]])},
    ]
    return NS(lanelets=lanelets), edges, conns


@pytest.mark.parametrize("line", ["virtual", "dashed"])
def test_lane_change_passages_across_a_passable_line_inside_a_junction(line: str) -> None:
    from converters.network import _lane_change_passages

    m, edges, conns = _passage_inputs(line)
    extra = {(c["from"], c["toLane"]): c for c in _lane_change_passages(m, edges, conns)}
    assert set(extra) == {("A", 0), ("C", 1)}
    a = np.asarray(extra[("A", 0)]["shape"])
    assert np.allclose(a[0], [0.0, 3.5]) and np.allclose(a[-1], [20.0, 0.0])  # leaves A's lane, ends on B_0
    assert np.all(np.diff(a[:, 1]) <= 1e-9)  # moves over monotonically
    assert extra[("A", 0)]["via"] == [3] and extra[("A", 0)]["from"] == "A"  # right of way as the original
    # a connection that exists already is not doubled
    conns.append({**conns[0], "toLane": 0, "internal": True})
    assert {(c["from"], c["toLane"]) for c in _lane_change_passages(m, edges, conns)} == {("C", 1)}


def test_no_lane_change_passage_across_a_solid_line() -> None:
    from converters.network import _lane_change_passages

    assert _lane_change_passages(*_passage_inputs("solid")) == []


@pytest.mark.integration
def test_a_way_in_a_lanelet_role_warns_and_the_right_of_way_still_holds(tmp_path: Path) -> None:
    """As on a public map: a right_of_way element lists its stop line (also its ref_line) as
    'right_of_way'. The map converts (the member is dropped, with a warning in the manifest and the
    summary), the element's real members still make the side yield; --strict refuses the map."""
    import json
    import subprocess
    import sys

    m = mf.merge()
    rel = m.relations[50000]
    ref_line = next(ref for t, ref, role in rel.members if role == "ref_line")
    rel.members = list(rel.members) + [("way", ref_line, "right_of_way")]
    osm = m.write(tmp_path / "map")
    repo = Path(__file__).resolve().parents[1]
    out = tmp_path / "scn"
    proc = subprocess.run([sys.executable, "-m", "shail_sumo.cli", "convert-scenario", "--map", str(osm), "--out",
                           str(out)], capture_output=True, text=True, cwd=repo)
    assert proc.returncode == 0, proc.stderr
    said = " ".join(proc.stdout.split())  # rich wraps long lines
    assert "map warning" in said and f"names way {ref_line} as 'right_of_way'" in said
    manifest = json.loads((out / "manifest.json").read_text())
    (warning,) = manifest["network"]["map_warnings"]
    assert "right_of_way element 50000" in warning
    (row,) = manifest["network"]["right_of_way"]
    assert row["junction"] is not None and row["yield_edges"] == ["30001"] and row["priority_edges"] == ["30000"]
    net = sumolib.net.readNet(str(out / f"{osm.stem}.net.xml"))
    states = {(c.getFrom().getID(), c.getTo().getID()): c.getState()
              for e in net.getEdges() for conns in e.getOutgoing().values() for c in conns}
    assert states[("30000", "30002")] == "M" and states[("30001", "30002")] == "m"
    strict = tmp_path / "strict"
    proc = subprocess.run([sys.executable, "-m", "shail_sumo.cli", "convert-scenario", "--map", str(osm), "--strict",
                           "--out", str(strict)], capture_output=True, text=True, cwd=repo)
    assert proc.returncode == 2 and "names way" in proc.stderr and len(proc.stderr.strip().splitlines()) == 1
    assert not strict.exists()


# ----------------------------------------------------------------------------------------------
# join_short_roads: two junctions joined by a very short road become one
# ----------------------------------------------------------------------------------------------
def _built_tiny(tm: mf.TinyMap, folder: Path, cfg: NetworkConfig) -> Built:
    folder.mkdir(parents=True, exist_ok=True)
    lm = read_lanelet_map(tm.write(folder))
    path = folder / f"{tm.name}.net.xml"
    plan, warnings = build_network(lm, path, cfg)
    net = sumolib.net.readNet(str(path), withInternal=True)
    return Built(tm.name, tm, lm, plan, warnings, path, net, etree.parse(str(path)).getroot())


def test_a_short_road_between_two_junctions_joins_them_into_one(tmp_path: Path) -> None:
    tm = mf.merge_then_diverge(1.0)
    main, side, short, straight_on, bend = sorted(tm.successors)
    apart = _built_tiny(tm, tmp_path / "apart", NetworkConfig())
    assert apart.edges_of(short) == [str(short)]  # off by default: the 1 m road stays an edge
    assert _states(apart) == {(str(main), str(short)): "M", (str(side), str(short)): "m",
                              (str(short), str(straight_on)): "M", (str(short), str(bend)): "M"}
    joined = _built_tiny(tm, tmp_path / "joined", NetworkConfig(join_short_roads=2.0))
    assert joined.warnings == []
    assert short not in joined.lanelets_with_lanes()
    # every way through the short lanelet is one connection at one junction; the side still yields
    assert _states(joined) == {(str(a), str(b)): ("M" if a == main else "m")
                               for a in (main, side) for b in (straight_on, bend)}
    node = joined.net.getEdge(str(main)).getToNode()
    assert node is joined.net.getEdge(str(side)).getToNode() is joined.net.getEdge(str(bend)).getFromNode()
    (row,) = joined.plan.right_of_way
    assert row["junction"] == node.getID() and row["yield_edges"] == [str(side)]
    for c in joined.connections():  # the internal lanes pass the short lanelet: as long as both passages
        via = joined.net.getLane(c.getViaLaneID())
        before = [x for x in apart.connections() if x.getFrom().getID() == c.getFrom().getID()][0]
        after = [x for x in apart.connections() if x.getTo().getID() == c.getTo().getID()][0]
        expected = sum(apart.net.getLane(x.getViaLaneID()).getLength() for x in (before, after)) + 1.0
        assert abs(via.getLength() - expected) < 1.0, (c.getFrom().getID(), c.getTo().getID(), via.getLength(), expected)
        assert str(short) in (c.getParam("via") or "").split()  # the manifest's via lanelets name it


@pytest.mark.parametrize("gap", [1.0, 6.0])
def test_join_short_roads_keeps_roads_as_long_as_the_limit(tmp_path: Path, gap: float) -> None:
    tm = mf.merge_then_diverge(gap)
    short = sorted(tm.successors)[2]
    b = _built_tiny(tm, tmp_path, NetworkConfig(join_short_roads=4.0))
    assert (short in b.lanelets_with_lanes()) == (gap >= 4.0)


def test_the_road_beside_a_stream_junction_is_not_joined_into_a_junction(tmp_path: Path) -> None:
    """A 12 m road between a merge and a diverge whose last 8 m become junction (a stream stretch): the
    4 m left are shorter than --join-short-roads 6, yet stay road, so the merge and the diverge stay two
    junctions (joined, FT's south and east junctions merged through lanelet 30035 and a right-of-way
    element failed). Without the stretch the 12 m road is longer than the limit and stays whole."""
    tm = mf.merge_then_diverge(12.0)
    main, side, short, straight_on, bend = sorted(tm.successors)
    whole = _built_tiny(tm, tmp_path / "whole", NetworkConfig(join_short_roads=6.0))
    assert whole.edges_of(short) == [str(short)] and abs(whole.net.getEdge(str(short)).getLength() - 12.0) < 0.1
    lm = read_lanelet_map(tm.write(tmp_path / "cut"))
    path = tmp_path / "cut" / "cut.net.xml"
    plan, _ = build_network(lm, path, NetworkConfig(join_short_roads=6.0), stretches={str(short): [(4.0, 12.0)]})
    net = sumolib.net.readNet(str(path), withInternal=True)
    edge = net.getEdge(str(short))
    assert 3.0 < edge.getLength() < 5.0
    assert edge.getFromNode() is net.getEdge(str(main)).getToNode() is net.getEdge(str(side)).getToNode()
    assert edge.getToNode() is net.getEdge(str(bend)).getFromNode() is not edge.getFromNode()
    (row,) = plan.right_of_way
    assert row["junction"] == edge.getFromNode().getID() and row["yield_edges"] == [str(side)]


@pytest.mark.integration
def test_cli_join_short_roads_in_the_manifest_and_a_bad_value_exits_2(tmp_path: Path) -> None:
    tm = mf.merge_then_diverge(1.0)
    osm = tm.write(tmp_path / "maps")
    out = tmp_path / "scen"
    proc = _cli("--map", osm, "--out", out, "--quiet", "--join-short-roads", "2", cwd=tmp_path)
    assert proc.returncode == 0, proc.stderr
    manifest = json.loads((out / "manifest.json").read_text())
    assert manifest["network"]["join_short_roads_m"] == 2.0
    assert str(sorted(tm.successors)[2]) not in manifest["network"]["edges"]
    bad = _cli("--map", osm, "--out", tmp_path / "bad", "--quiet", "--join-short-roads", "-1", cwd=tmp_path)
    _assert_one_line_error(bad, "join_short_roads=-1.0", "non-negative")
    assert not (tmp_path / "bad").exists()
