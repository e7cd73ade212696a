"""Unit tests of the fidelity benchmark's metric functions (``benchmarks/fidelity.py``) on tiny inputs.

The network is built with netconvert from plain XML into a temporary folder:

* ``in_a`` (A->K) and ``in_b`` (K->J) both carry lanelet 101 (one lanelet split into two edges),
  ``main_out`` (J->B, lanelet 102) continues straight east; ``side_in`` (S->J, lanelet 201) merges
  into ``main_out`` from the south at the priority junction J (state ``m``); all lanes at y = -1.6.
* ``far`` (lanelet 301) is isolated; ``wide`` (lanelets 401, 402) is an isolated two-lane edge.
* A T-junction X at y = 300 with a two-way main road (WX/XW, EX/XE, lanelets 501-504) and a minor
  road XN (lanelet 505): the left turn WX->XN yields (``m``) and runs over two internal lanes.
"""

from __future__ import annotations

import importlib.util
import json
import subprocess
import sys
import time
from pathlib import Path
from types import ModuleType

import numpy as np
import pytest
import sumolib
from lxml import etree
from pyproj import Transformer

from shail_sumo.sumo_home import sumo_binary

from shared_data import DATA, needs_data

_BENCH = Path(__file__).resolve().parents[1] / "benchmarks" / "fidelity.py"


def _load_benchmark() -> ModuleType:
    spec = importlib.util.spec_from_file_location("fidelity_bench", _BENCH)
    assert spec is not None and spec.loader is not None
    module = importlib.util.module_from_spec(spec)
    sys.modules["fidelity_bench"] = module  # dataclasses need the module registered
    spec.loader.exec_module(module)
    return module


fb = _load_benchmark()

NODES = """<nodes>
  <node id="A" x="0" y="0"/>
  <node id="K" x="50" y="0" type="priority"/>
  <node id="J" x="100" y="0" type="priority"/>
  <node id="B" x="200" y="0"/>
  <node id="S" x="100" y="-100"/>
  <node id="C" x="0" y="50"/>
  <node id="D" x="100" y="50"/>
  <node id="E" x="0" y="100"/>
  <node id="F" x="100" y="100"/>
  <node id="W2" x="0" y="300"/>
  <node id="X" x="100" y="300" type="priority"/>
  <node id="E2" x="200" y="300"/>
  <node id="N2" x="100" y="400"/>
</nodes>
"""


def _edge(eid: str, frm: str, to: str, prio: int, lanelets: list[str]) -> str:
    lanes = "".join(
        f'<lane index="{i}"><param key="lanelet" value="{ll}"/></lane>' for i, ll in enumerate(lanelets)
    )
    return (
        f'  <edge id="{eid}" from="{frm}" to="{to}" numLanes="{len(lanelets)}" priority="{prio}" '
        f'speed="13.9">{lanes}</edge>\n'
    )


EDGES = (
    "<edges>\n"
    + _edge("in_a", "A", "K", 2, ["101"])
    + _edge("in_b", "K", "J", 2, ["101"])
    + _edge("main_out", "J", "B", 2, ["102"])
    + _edge("side_in", "S", "J", 1, ["201"])
    + _edge("far", "C", "D", 1, ["301"])
    + _edge("wide", "E", "F", 1, ["401", "402"])
    + _edge("WX", "W2", "X", 2, ["501"])
    + _edge("XW", "X", "W2", 2, ["502"])
    + _edge("EX", "E2", "X", 2, ["503"])
    + _edge("XE", "X", "E2", 2, ["504"])
    + _edge("XN", "X", "N2", 1, ["505"])
    + "</edges>\n"
)

ROUTE_MAIN = ["in_a", "in_b", "main_out"]
LANE_Y = -1.6  # centre line of the east-bound lanes (right-hand traffic, 3.2 m lanes)


@pytest.fixture(scope="session")
def net_path(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """The test network, built once per module."""
    d = tmp_path_factory.mktemp("fidelity_net")
    (d / "t.nod.xml").write_text(NODES)
    (d / "t.edg.xml").write_text(EDGES)
    out = d / "scene.net.xml"
    subprocess.run(
        [sumo_binary("netconvert"), "-n", str(d / "t.nod.xml"), "-e", str(d / "t.edg.xml"), "-o", str(out),
         "--offset.disable-normalization", "true", "--no-turnarounds", "true"],
        check=True, capture_output=True,
    )
    return out


@pytest.fixture(scope="session")
def index(net_path: Path) -> object:
    """The benchmark's network index of the test network."""
    return fb.NetIndex.read(net_path)


def _line(x0: float, x1: float, y: float = LANE_Y, step: float = 1.0) -> np.ndarray:
    xs = np.arange(x0, x1 + 1e-9, step)
    return np.column_stack([xs, np.full_like(xs, y)])


# The dataset's frame: WGS84 / UTM 31N minus the UTM coordinates of lat 0, lon 0 (written out here
# independently of the benchmark, to make OSM nodes at chosen metric positions).
_UTM_FWD = Transformer.from_crs("EPSG:4326", "EPSG:32631", always_xy=True)
_UTM_INV = Transformer.from_crs("EPSG:32631", "EPSG:4326", always_xy=True)
_E0, _N0 = _UTM_FWD.transform(0.0, 0.0)


def _latlon(x: float, y: float) -> tuple[float, float]:
    lon, lat = _UTM_INV.transform(x + _E0, y + _N0)
    return float(lat), float(lon)


def _rect(x0: float, y0: float, x1: float, y1: float) -> np.ndarray:
    """The polygon ring the benchmark gives an east-bound rectangular lanelet: left bound (north side,
    west to east), then the right bound (south side) reversed."""
    return np.array([[x0, y1], [x1, y1], [x1, y0], [x0, y0]], dtype=float)


def _osm_rect_lanelets(rects: dict[str, tuple[float, float, float, float]], extra: str = "") -> str:
    """An OSM map whose lanelets are east-bound rectangles ``id -> (x0, y0, x1, y1)`` in the dataset's
    metric frame (left bound the north side, right bound the south side), plus ``extra`` XML."""
    out = ["<osm>"]
    nid, wid = 1, 1_000_000
    for ll, (x0, y0, x1, y1) in rects.items():
        ids = []
        for x, y in ((x0, y1), (x1, y1), (x0, y0), (x1, y0)):
            lat, lon = _latlon(x, y)
            out.append(f'<node id="{nid}" lat="{lat:.12f}" lon="{lon:.12f}"/>')
            ids.append(nid)
            nid += 1
        out.append(f'<way id="{wid}"><nd ref="{ids[0]}"/><nd ref="{ids[1]}"/></way>')
        out.append(f'<way id="{wid + 1}"><nd ref="{ids[2]}"/><nd ref="{ids[3]}"/></way>')
        out.append(f'<relation id="{ll}"><member type="way" ref="{wid}" role="left"/>'
                   f'<member type="way" ref="{wid + 1}" role="right"/><tag k="type" v="lanelet"/></relation>')
        wid += 2
    out.append(extra)
    out.append("</osm>")
    return "".join(out)


def _covering_rects(net_path: Path, grow: float = 10.0) -> dict[str, tuple[float, float, float, float]]:
    """Per lanelet of the net: the bounding box of its lanes' shapes grown by ``grow`` (covers the
    junctions at its ends)."""
    net = sumolib.net.readNet(str(net_path))
    boxes: dict[str, list[float]] = {}
    for edge in net.getEdges():
        for lane in edge.getLanes():
            pts = np.asarray(lane.getShape())
            b = [*(pts.min(axis=0) - grow), *(pts.max(axis=0) + grow)]
            old = boxes.get(lane.getParam("lanelet"))
            boxes[lane.getParam("lanelet")] = b if old is None else [
                min(old[0], b[0]), min(old[1], b[1]), max(old[2], b[2]), max(old[3], b[3])]
    return {ll: tuple(b) for ll, b in boxes.items()}


def _net_variant(
    src: Path,
    dst: Path,
    lengths: dict[str, float] | None = None,
    conn_params: dict[tuple[str, str], dict[str, str]] | None = None,
) -> Path:
    """A copy of a net.xml with some lanes' ``length`` replaced and params added to connections
    (``(from edge, to edge) -> {key: value}``)."""
    tree = etree.parse(str(src))
    for lane in tree.getroot().iter("lane"):
        if lengths and lane.get("id") in lengths:
            lane.set("length", f"{lengths[lane.get('id')]:.2f}")
    for conn in tree.getroot().iter("connection"):
        for key, value in (conn_params or {}).get((conn.get("from"), conn.get("to")), {}).items():
            etree.SubElement(conn, "param", key=key, value=value)
    tree.write(str(dst))
    return dst


# ------------------------------------------------------------------ inputs


def test_parse_recordings() -> None:
    assert fb.parse_recordings("0-4") == [0, 1, 2, 3, 4]
    assert fb.parse_recordings("3") == [3]
    assert fb.parse_recordings("0,2,4-5") == [0, 2, 4, 5]
    assert fb.format_recordings([0, 1, 2, 3, 4]) == "0-4"
    assert fb.format_recordings([0]) == "0"
    with pytest.raises(ValueError):
        fb.parse_recordings("4-1")


def test_load_vehicle_tracks_filters_and_sorts(tmp_path: Path) -> None:
    csv_path = tmp_path / "vehicle_tracks_000.csv"
    csv_path.write_text(
        "track_id,frame_id,timestamp_ms,agent_type,x,y,vx,vy,psi_rad,length,width\n"
        "2,2,200,car,1.0,0.0,0,0,0,4.5,1.8\n"
        "2,1,100,car,0.0,0.0,0,0,0,4.5,1.8\n"
        "3,1,100,pedestrian,5.0,5.0,0,0,0,0.5,0.5\n"
        "4,1,100,truck,9.0,9.0,0,0,0,9,2.5\n"
        "5,1,100,bicycle,7.0,7.0,0,0,0,2,1\n"
    )
    tracks = fb.load_vehicle_tracks(csv_path)
    assert sorted(tracks) == [2, 4]
    np.testing.assert_allclose(tracks[2], [[0.0, 0.0], [1.0, 0.0]])  # frame order restored
    no_type = tmp_path / "no_type.csv"
    no_type.write_text("track_id,frame_id,timestamp_ms,x,y\n7,1,100,1,2\n7,2,200,2,2\n")
    assert list(fb.load_vehicle_tracks(no_type)) == [7]


def test_load_routes_nested_and_referenced(tmp_path: Path) -> None:
    rou = tmp_path / "000.rou.xml"
    rou.write_text(
        '<routes><vType id="car"/><route id="r9" edges="a b c"/>'
        '<vehicle id="1" type="car" depart="0"><route edges="x y"/></vehicle>'
        '<vehicle id="9" type="car" depart="1" route="r9"/>'
        '<vehicle id="track_12" type="car" depart="2"><route edges="z"/></vehicle></routes>'
    )
    assert fb.load_routes(rou) == {1: ["x", "y"], 9: ["a", "b", "c"], 12: ["z"]}


def test_parse_right_of_way_and_expected_count(tmp_path: Path) -> None:
    osm = tmp_path / "m.osm"
    osm.write_text(
        '<osm><relation id="50001"><member type="way" ref="1" role="ref_line"/>'
        '<member type="relation" ref="30028" role="right_of_way"/>'
        '<member type="relation" ref="30016" role="yield"/>'
        '<tag k="subtype" v="right_of_way"/><tag k="type" v="regulatory_element"/></relation>'
        '<relation id="50002"><member type="relation" ref="1" role="refers"/>'
        '<tag k="subtype" v="speed_limit"/><tag k="type" v="regulatory_element"/></relation>'
        '<relation id="30016"><tag k="type" v="lanelet"/></relation></osm>'
    )
    elements = fb.parse_right_of_way(osm)
    assert elements == [fb.RightOfWayElement("50001", ("30016",), ("30028",))]
    fb.check_expected_right_of_way_count("SomeOtherScene", elements)  # unknown scene: no expectation
    with pytest.raises(fb.BenchmarkError):
        fb.check_expected_right_of_way_count("DR_USA_Roundabout_FT", elements)


@pytest.mark.dataset
@needs_data
def test_right_of_way_counts_of_shared_maps() -> None:
    for scene, count in fb.EXPECTED_RIGHT_OF_WAY_COUNTS.items():
        elements = fb.parse_right_of_way(DATA / "maps" / f"{scene}.osm")
        assert len(elements) == count, scene
        assert all(e.yield_lanelets and e.right_of_way_lanelets for e in elements)
        fb.check_expected_right_of_way_count(scene, elements)
        successors = fb.lanelet_successors(fb.parse_lanelet_ends(DATA / "maps" / f"{scene}.osm"))
        for e in elements:  # every member lanelet leads somewhere (the absorbed-lanelet fallback needs it)
            assert all(successors.get(ll) for ll in e.yield_lanelets + e.right_of_way_lanelets), (scene, e)
    ft = fb.lanelet_successors(fb.parse_lanelet_ends(DATA / "maps" / "DR_USA_Roundabout_FT.osm"))
    assert "30020" in ft["30035"] and ft["30020"] == ["30039"]  # the roundabout ring at element 50004


def _osm_with_lanelets() -> str:
    """Lanelets 1 -> 2 east-bound (3.5 m wide, lat 0 .. 3.5 m); lanelet 3 like 1 with its left way stored
    backwards; lanelet 4 west-bound north of them (both bound ways stored eastwards)."""
    deg = 1.0 / 111_320.0
    nodes = {  # id: (x m, y m)
        1: (0, 0), 2: (50, 0), 3: (100, 0), 4: (0, 3.5), 5: (50, 3.5), 6: (100, 3.5), 7: (0, 7), 8: (50, 7),
    }
    out = ['<osm>']
    out += [f'<node id="{k}" lat="{y * deg}" lon="{x * deg}"/>' for k, (x, y) in nodes.items()]
    ways = {11: [1, 2], 12: [4, 5], 13: [2, 3], 14: [5, 6], 15: [5, 4], 16: [7, 8]}
    for w, nds in ways.items():
        out.append(f'<way id="{w}">' + "".join(f'<nd ref="{n}"/>' for n in nds) + "</way>")
    lanelets = {1: (12, 11), 2: (14, 13), 3: (15, 11), 4: (12, 16)}  # (left, right)
    for ll, (left, right) in lanelets.items():
        out.append(f'<relation id="{ll}"><member type="way" ref="{left}" role="left"/>'
                   f'<member type="way" ref="{right}" role="right"/><tag k="type" v="lanelet"/></relation>')
    out.append("</osm>")
    return "".join(out)


def test_lanelet_ends_orientation_and_successors(tmp_path: Path) -> None:
    osm = tmp_path / "ll.osm"
    osm.write_text(_osm_with_lanelets())
    ends = fb.parse_lanelet_ends(osm)
    assert sorted(ends) == ["1", "2", "3", "4"]
    for ll in ("1", "2", "3"):  # east-bound; lanelet 3's backwards left way is turned round
        e = ends[ll]
        assert e.left_end[0] > e.left_start[0] and e.right_end[0] > e.right_start[0]
        assert e.left_start[1] == pytest.approx(3.5, abs=1e-6) and e.right_start[1] == pytest.approx(0.0)
    w = ends["4"]  # west-bound: its right bound (y = 7) is north, both ways reversed
    assert w.right_start[0] > w.right_end[0] and w.right_start[1] == pytest.approx(7.0, abs=1e-6)
    succ = fb.lanelet_successors(ends)
    assert succ["1"] == ["2"] and succ["3"] == ["2"] and succ["2"] == [] and succ["4"] == []


def test_lanelet_polygons_in_the_dataset_frame(tmp_path: Path) -> None:
    # lanelet 7: east-bound, 1 km from the origin, its left way stored backwards; lanelet 8 west-bound
    # (both ways stored eastwards, its right bound is the north side); a relation of another type
    pos = {1: (1000.0, 1000.0), 2: (1040.0, 1000.0), 3: (1000.0, 1003.5), 4: (1040.0, 1003.5),
           5: (1000.0, 1007.0), 6: (1040.0, 1007.0)}
    out = ["<osm>"]
    for k, (x, y) in pos.items():
        lat, lon = _latlon(x, y)
        out.append(f'<node id="{k}" lat="{lat:.12f}" lon="{lon:.12f}"/>')
    for w, nds in {11: [1, 2], 12: [4, 3], 13: [3, 4], 14: [5, 6]}.items():
        out.append(f'<way id="{w}">' + "".join(f'<nd ref="{n}"/>' for n in nds) + "</way>")
    out.append('<relation id="7"><member type="way" ref="12" role="left"/><member type="way" ref="11" '
               'role="right"/><tag k="type" v="lanelet"/></relation>')
    out.append('<relation id="8"><member type="way" ref="13" role="left"/><member type="way" ref="14" '
               'role="right"/><tag k="type" v="lanelet"/><tag k="subtype" v="road"/></relation>')
    out.append('<relation id="9"><member type="way" ref="11" role="left"/><member type="way" ref="14" '
               'role="right"/><tag k="type" v="multipolygon"/></relation></osm>')
    osm = tmp_path / "utm.osm"
    osm.write_text("".join(out))
    polys = fb.parse_lanelet_polygons(osm)
    assert sorted(polys) == ["7", "8"]
    np.testing.assert_allclose(polys["7"], _rect(1000.0, 1000.0, 1040.0, 1003.5), atol=1e-3)
    # west-bound: left bound = south side (1040 -> 1000), right bound = north side, reversed
    np.testing.assert_allclose(polys["8"], [[1040, 1003.5], [1000, 1003.5], [1000, 1007], [1040, 1007]], atol=1e-3)
    # the equirectangular frame of parse_lanelet_ends is metres off out here: not good enough for polygons
    ends = fb.parse_lanelet_ends(osm)
    assert abs(ends["7"].right_start[1] - 1000.0) > 1.0


def test_points_in_polygons_even_odd_and_bbox() -> None:
    square = _rect(0.0, 0.0, 10.0, 10.0)
    ell = np.array([[20, 0], [30, 0], [30, 4], [24, 4], [24, 10], [20, 10]], dtype=float)  # concave L
    pts = np.array([[5, 5], [-1, 5], [10.5, 5], [22, 8], [27, 8], [27, 2], [25, -0.01], [50, 50]], dtype=float)
    inside = fb.points_in_polygons(pts, {"a": square, "b": ell})
    assert inside.tolist() == [True, False, False, True, False, True, False, False]
    assert not fb.points_in_polygons(pts, {}).any()
    assert fb.points_in_ring(pts[:1], square)[0] and not fb.points_in_ring(pts[:1], ell)[0]
    # distance outside: 0 inside, else to the nearest boundary (the L's notch corner for (27, 8))
    d = fb.distance_outside_polygons(pts, [square, ell])
    np.testing.assert_allclose(d[:6], [0.0, 1.0, 0.5, 0.0, 3.0, 0.0])
    assert np.isinf(fb.distance_outside_polygons(pts[:1], [])).all()
    dense = fb.densify_polyline([(0.0, 0.0), (1.2, 0.0), (1.2, 0.1)], 0.5)
    assert len(dense) == 1 + 3 + 1 and np.all(np.linalg.norm(np.diff(dense, axis=0), axis=1) <= 0.5 + 1e-12)
    np.testing.assert_allclose(dense[-1], [1.2, 0.1])


# ------------------------------------------------------------------ geometry


def test_point_segment_distances() -> None:
    a = np.array([[0.0, 0.0], [10.0, 0.0]])
    b = np.array([[10.0, 0.0], [10.0, 0.0]])  # second segment degenerate
    pts = np.array([[5.0, 3.0], [-4.0, 3.0], [10.0, 2.0]])
    d, t = fb.point_segment_distances(pts, a, b)
    np.testing.assert_allclose(d[:, 0], [3.0, 5.0, 2.0])
    np.testing.assert_allclose(t[:, 0], [0.5, 0.0, 1.0])
    np.testing.assert_allclose(d[:, 1], [np.hypot(5, 3), np.hypot(14, 3), 2.0])
    assert fb.recorded_path_length(np.array([[0.0, 0.0], [3.0, 4.0], [3.0, 10.0]])) == pytest.approx(11.0)


# ------------------------------------------------------------------ network index / metric 1


def test_lanelet_index_covers_split_lanelet(index: object) -> None:
    lanes = sorted(lane.getID() for lane in index.lanelet_lanes["101"])
    assert lanes == ["in_a_0", "in_b_0"]
    assert sorted(lane.getID() for lane in index.lanelet_lanes["401"] + index.lanelet_lanes["402"]) == [
        "wide_0", "wide_1"]
    assert all(lane.getEdge().getFunction() == "" for ls in index.lanelet_lanes.values() for lane in ls)


def test_route_connectivity(index: object) -> None:
    assert fb.route_connectivity(index, ROUTE_MAIN) == (True, "")
    assert fb.route_connectivity(index, ["side_in", "main_out"]) == (True, "")
    assert fb.route_connectivity(index, ["far"]) == (True, "")
    ok, reason = fb.route_connectivity(index, ["in_a", "main_out"])  # skips in_b
    assert not ok and "in_a -> main_out" in reason
    ok, reason = fb.route_connectivity(index, ["main_out", "in_a"])  # reversed
    assert not ok
    ok, reason = fb.route_connectivity(index, ["in_a", "nope"])
    assert not ok and "unknown edge nope" in reason
    assert fb.route_connectivity(index, [])[0] is False
    assert fb.route_connectivity(index, ["in_b", ":J_1", "main_out"])[0] is False


def test_via_chain_follows_internal_junction(index: object) -> None:
    (left,) = index.connections("WX", "XN")
    chain = index.via_chain(left)
    assert len(chain) == 2 and all(lane.getEdge().getFunction() == "internal" for lane in chain)
    assert chain[0].getShape()[-1] == pytest.approx(chain[1].getShape()[0])
    assert chain[1].getShape()[-1] == pytest.approx(index.edge("XN").getLanes()[0].getShape()[0])
    (straight,) = index.connections("in_b", "main_out")
    assert [lane.getID() for lane in index.via_chain(straight)] == [":J_1_0"]


# ------------------------------------------------------------------ metric 2


def test_points_in_lanes_uses_width_margin_and_internal_lanes(index: object) -> None:
    lanes = fb.route_lanes(index, ROUTE_MAIN)
    ids = {lane.getID() for lane in lanes}
    assert ids == {"in_a_0", "in_b_0", "main_out_0", ":K_0_0", ":J_1_0"}  # not the side road's :J_0_0
    pts = np.array([
        [20.0, LANE_Y],          # on the centre line
        [20.0, LANE_Y + 2.0],    # 2.0 <= 1.6 + 0.5
        [20.0, LANE_Y - 2.05],   # just inside on the other side
        [20.0, LANE_Y + 2.2],    # outside
        [101.6, LANE_Y],         # inside the junction, on the straight internal lane
        [101.6, -4.0],           # in the junction, only near the side road's internal lane
        [150.0, LANE_Y],         # on main_out
        [150.0, 40.0],           # far off
    ])
    inside = fb.points_in_lanes(index, pts, lanes)
    assert inside.tolist() == [True, True, True, False, True, False, True, False]
    # the junction point is outside when only the edges' own lanes count
    edge_lanes = [lane for lane in lanes if not lane.getID().startswith(":")]
    assert not fb.points_in_lanes(index, pts[4:5], edge_lanes)[0]
    # the side road's route includes its internal lane
    assert fb.points_in_lanes(index, pts[5:6], fb.route_lanes(index, ["side_in", "main_out"]))[0]
    assert not fb.points_in_lanes(index, pts, []).any()


# ------------------------------------------------------------------ metric 3


def test_route_length_error_straight_and_zigzag(index: object) -> None:
    straight = _line(10.0, 190.0)
    along = fb.route_length_along_lanes(index, ROUTE_MAIN, straight)
    assert along == pytest.approx(180.0, abs=1e-6)
    assert fb.route_length_error(index, ROUTE_MAIN, straight) == pytest.approx(0.0, abs=1e-6)
    # zig-zag +-0.5 m around the centre line every metre: chords are sqrt(2) m long
    zig = straight.copy()
    zig[:, 1] += np.where(np.arange(len(zig)) % 2 == 0, 0.5, -0.5)
    err = fb.route_length_error(index, ROUTE_MAIN, zig)
    assert err == pytest.approx(1.0 - 1.0 / np.sqrt(2.0), abs=1e-3)
    # a route that stops short of the track: along-lane length is what the chain covers
    assert fb.route_length_along_lanes(index, ["in_a", "in_b"], straight) == pytest.approx(86.0, abs=1e-6)
    # parked vehicle: too short to measure
    assert fb.route_length_error(index, ROUTE_MAIN, _line(10.0, 12.0)) is None
    assert fb.route_length_error(index, ["nope"], straight) is None


def _left_turn_chord(index: object) -> tuple[list, float, np.ndarray, np.ndarray, np.ndarray]:
    """The left turn WX -> XN: its internal lanes, their length, the two edges' lane shapes and a
    recorded path of their four end points (which cuts the turn with a chord)."""
    (left,) = index.connections("WX", "XN")
    chain = index.via_chain(left)
    turn = sum(float(np.linalg.norm(np.diff(np.asarray(lane.getShape()), axis=0), axis=1).sum()) for lane in chain)
    wx = np.asarray(index.edge("WX").getLanes()[0].getShape())
    xn = np.asarray(index.edge("XN").getLanes()[0].getShape())
    return chain, turn, wx, xn, np.vstack([wx[0], wx[-1], xn[0], xn[-1]])


def test_route_length_through_turn_uses_internal_chain(index: object) -> None:
    _, turn, wx, xn, pts = _left_turn_chord(index)
    along = fb.route_length_along_lanes(index, ["WX", "XN"], pts)
    expected = np.linalg.norm(wx[-1] - wx[0]) + turn + np.linalg.norm(xn[-1] - xn[0])
    assert along == pytest.approx(expected, abs=1e-6)


def test_signed_route_length_error(index: object) -> None:
    # the recorded path cuts the left turn WX -> XN with a chord: the route along lanes is longer
    _, turn, wx, xn, pts = _left_turn_chord(index)
    along = np.linalg.norm(wx[-1] - wx[0]) + turn + np.linalg.norm(xn[-1] - xn[0])
    recorded = float(np.linalg.norm(np.diff(pts, axis=0), axis=1).sum())
    signed = fb.route_length_error_signed(index, ["WX", "XN"], pts)
    assert signed == pytest.approx(along / recorded - 1.0, abs=1e-6) and signed > 0.0
    assert fb.route_length_error(index, ["WX", "XN"], pts) == pytest.approx(signed)
    # a zig-zag track is longer than its route: negative, and the absolute variant keeps its sign off
    zig = _line(10.0, 190.0)
    zig[:, 1] += np.where(np.arange(len(zig)) % 2 == 0, 0.5, -0.5)
    assert fb.route_length_error_signed(index, ROUTE_MAIN, zig) == pytest.approx(1.0 / np.sqrt(2.0) - 1.0, abs=1e-3)
    assert fb.route_length_error(index, ROUTE_MAIN, zig) == pytest.approx(1.0 - 1.0 / np.sqrt(2.0), abs=1e-3)
    assert fb.route_length_error_signed(index, ROUTE_MAIN, _line(10.0, 12.0)) is None


def test_length_excess_by_lane_finds_the_lane_that_is_longer(index: object) -> None:
    # along a straight route nothing is in excess
    straight = fb.route_length_excess_by_lane(index, ROUTE_MAIN, _line(10.0, 190.0))
    assert straight and set(straight) <= {ln.getID() for e in ROUTE_MAIN for ln in index.edge(e).getLanes()} | {
        v.getID() for c in index.connections("in_b", "main_out") for v in index.via_chain(c)}
    assert all(abs(v) < 1e-6 for v in straight.values())
    # the track cuts the left turn WX -> XN with a chord: the excess is the turn's, on its internal lane
    chain, turn, wx, xn, pts = _left_turn_chord(index)
    excess = fb.route_length_excess_by_lane(index, ["WX", "XN"], pts)
    internal = {lane.getID() for lane in chain}
    assert set(excess) & internal
    assert sum(v for k, v in excess.items() if k in internal) == pytest.approx(
        turn - float(np.linalg.norm(xn[0] - wx[-1])), abs=1e-6)
    assert all(abs(v) < 1e-6 for k, v in excess.items() if k not in internal)
    along = fb.route_length_along_lanes(index, ["WX", "XN"], pts)
    assert sum(excess.values()) == pytest.approx(along - fb.recorded_path_length(pts), abs=1e-6)
    assert fb.route_length_excess_by_lane(index, ["nope"], pts) == {}


def test_worst_length_excess_ranks_lanes_over_recordings() -> None:
    a = fb.RecordingMetrics(recording=0, length_excess_by_lane={"x_0": [10.0, 4], "y_0": [-30.0, 3], "z_0": [1.0, 1]})
    b = fb.RecordingMetrics(recording=1, length_excess_by_lane={"x_0": [30.0, 6]})
    worst = fb.worst_length_excess([a, b], keep=2)
    assert worst == [{"lane": "x_0", "excess_m": 40.0, "tracks": 10, "per_track_m": 4.0},
                     {"lane": "y_0", "excess_m": -30.0, "tracks": 3, "per_track_m": -10.0}]


def test_choose_lane_on_multi_lane_edge(index: object) -> None:
    wide = index.edge("wide")
    upper = _line(5.0, 95.0, y=98.4)
    lower = _line(5.0, 95.0, y=95.2)
    assert fb.choose_lane(index, wide, upper).getID() == "wide_1"
    assert fb.choose_lane(index, wide, lower).getID() == "wide_0"
    assert fb.choose_lane(index, wide, _line(5.0, 95.0, y=200.0)).getID() == "wide_1"  # none near
    chain = fb.build_lane_chain(index, ["wide"], upper)
    assert chain.lane_ids == ["wide_1"] and chain.length == pytest.approx(100.0)


def test_monotone_projection_on_a_loop() -> None:
    # a U-turn-like loop: east 100 m, north 4 m, west 100 m; start and end are 4 m apart
    shape = np.array([[0.0, 0.0], [100.0, 0.0], [100.0, 4.0], [0.0, 4.0]])
    a, b = shape[:-1], shape[1:]
    seg_len = np.linalg.norm(b - a, axis=1)
    chain = fb.LaneChain(["loop"], a, b, seg_len, np.concatenate([[0.0], np.cumsum(seg_len)[:-1]]))
    xs = np.arange(0.0, 100.0, 2.0)
    pts = np.vstack([
        np.column_stack([xs, np.full_like(xs, 1.5)]),          # east, closer to the far leg at the start
        [[100.0, 2.0]],
        np.column_stack([xs[::-1], np.full_like(xs, 2.5)]),    # west
    ])
    s = fb.monotone_projection(chain, pts)
    assert np.all(np.diff(s) >= -1e-9)
    assert s[-1] - s[0] == pytest.approx(204.0, abs=0.01)
    # a first point nearer to the west-bound leg (the chain's end) than to the east-bound one: a nearest
    # projection would put it at the end of the chain, the monotone one keeps it at the start
    pts2 = pts.copy()
    pts2[0] = [0.0, 2.6]
    d_first, _ = fb.point_segment_distances(pts2[:1], a, b)
    assert int(d_first.argmin()) == 2  # nearest segment: the last leg
    s2 = fb.monotone_projection(chain, pts2)
    assert s2[0] == pytest.approx(0.0, abs=1e-9) and s2[-1] == pytest.approx(204.0, abs=0.01)


# ------------------------------------------------------------------ metric 4


def test_right_of_way_passes_at_priority_junction(index: object) -> None:
    res = fb.check_right_of_way(index, fb.RightOfWayElement("e1", ("201",), ("101",)))
    assert res.passed and res.junction == "J" and res.reason == ""
    # an extra lanelet that is not in the net, or ends at another junction, does not hide the known one
    res = fb.check_right_of_way(index, fb.RightOfWayElement("e1b", ("201",), ("101", "999", "501")))
    assert res.passed and res.junction == "J"


def test_right_of_way_fails_when_roles_swapped(index: object) -> None:
    res = fb.check_right_of_way(index, fb.RightOfWayElement("e2", ("101",), ("201",)))
    assert not res.passed and res.junction == "J"
    assert res.reason.startswith("yield connection not minor") and "in_b_0->main_out_0=M" in res.reason


def test_right_of_way_fails_when_priority_link_is_minor(index: object) -> None:
    # side_in's link is minor (m): as the right_of_way lanelet over main (swapped roles) it fails, and
    # the junction's request table confirms that main does not yield to side_in
    res = fb.check_right_of_way(index, fb.RightOfWayElement("e3", ("101",), ("201",)))
    assert not res.passed and res.junction == "J"
    assert res.reason.startswith("yield connection not minor (in_b_0->main_out_0=M)")
    assert "does not yield to side_in_0->main_out_0" in res.reason
    # at the T-junction X the main road's left turn (WX->XN) yields to oncoming traffic: EX's links are
    # all major, so EX as the yield lanelet fails first
    res = fb.check_right_of_way(index, fb.RightOfWayElement("e4", ("503",), ("501",)))
    assert not res.passed and res.junction == "X"
    assert res.reason.startswith("yield connection not minor")
    letters = res.reason.split(";")[0]
    assert "WX_0->XN_0=m" not in letters and "EX_0->XN_0=M" in letters


def test_right_of_way_no_common_junction_and_unknown_lanelet(index: object) -> None:
    res = fb.check_right_of_way(index, fb.RightOfWayElement("e5", ("301",), ("101",)))
    assert not res.passed and res.reason == "no common junction"
    res = fb.check_right_of_way(index, fb.RightOfWayElement("e6", ("999",), ("101",)))
    assert not res.passed and "no lane carries yield" in res.reason
    res = fb.check_right_of_way(index, fb.RightOfWayElement("e7", ("201",), ("999",)))
    assert not res.passed and "no lane carries right_of_way" in res.reason


def test_right_of_way_through_absorbed_lanelets(index: object) -> None:
    # lanelets 150 / 250 have no lane: they lie inside junction J, between 101 / 201 and 102
    successors = {"101": ["150"], "150": ["102"], "201": ["250"], "250": ["102"], "301": ["350"], "350": ["102"]}
    res = fb.check_right_of_way(index, fb.RightOfWayElement("a1", ("250",), ("150",)), successors)
    assert res.passed and res.junction == "J" and res.absorbed == ["250", "150"]
    res = fb.check_right_of_way(index, fb.RightOfWayElement("a2", ("150",), ("250",)), successors)
    assert not res.passed and res.reason.startswith("yield connection not minor")
    # far (301) has no connection to 102: its absorbed successor 350 ends elsewhere
    res = fb.check_right_of_way(index, fb.RightOfWayElement("a3", ("350",), ("150",)), successors)
    assert not res.passed and res.reason == "no common junction"
    # without the map's topology an absorbed lanelet is simply missing
    res = fb.check_right_of_way(index, fb.RightOfWayElement("a4", ("250",), ("150",)))
    assert not res.passed and "no lane carries yield" in res.reason and res.absorbed == []


def test_right_of_way_reports_the_failure_closest_to_holding(index: object) -> None:
    # candidate junctions B (main_out = lanelet 102 ends there, no connections) and J (side_in's m link
    # fails the priority side); B comes first by id, but J's failure is the more specific one
    res = fb.check_right_of_way(index, fb.RightOfWayElement("b1", ("102", "201"), ("102", "201")))
    assert not res.passed
    assert res.junction == "J" and res.reason.startswith("priority connection not major")


def _row_relation(rid: int, yields: list[str], priorities: list[str]) -> str:
    members = "".join(f'<member type="relation" ref="{p}" role="right_of_way"/>' for p in priorities)
    members += "".join(f'<member type="relation" ref="{y}" role="yield"/>' for y in yields)
    return (f'<relation id="{rid}">{members}<tag k="type" v="regulatory_element"/>'
            '<tag k="subtype" v="right_of_way"/></relation>')


def test_right_of_way_pairs_are_judged_from_the_request_table(tmp_path: Path, net_path: Path) -> None:
    """Metric 4: every (yield, priority) pair from junction J's request table. side_in (201) merging
    into the main road (101) holds; the swapped element is inverted (the main road never waits for
    side_in); a lanelet no lane carries is missing, and each failing pair fails its element."""
    osm = tmp_path / "map.osm"
    osm.write_text(_osm_rect_lanelets(_covering_rects(net_path), _row_relation(9, ["201"], ["101"])
                                      + _row_relation(8, ["101"], ["201"]) + _row_relation(7, ["201"], ["101", "999"])))
    # lanelet 999 has no rectangle: the map reader drops it from element 7, which keeps 201/101
    elements = fb.parse_right_of_way(osm)
    got = {r.element_id: r for r in fb.check_right_of_way_pairs(net_path, osm, elements)}
    assert got["9"].passed and got["9"].junction == "J" and got["9"].reason == ""
    assert got["9"].pairs == [{"yield": 201, "priority": 101, "verdict": "holds", "junctions": ["J"],
                               "reason": got["9"].pairs[0]["reason"]}]
    assert "the yield link waits" in got["9"].pairs[0]["reason"]
    assert not got["8"].passed and [p["verdict"] for p in got["8"].pairs] == ["inverted"]
    assert got["8"].reason.startswith("101/201 inverted: ") and "side_in_0->main_out_0" in got["8"].reason
    assert got["7"].passed and [p["priority"] for p in got["7"].pairs] == [101]
    # an element whose lanelet exists but no link follows it
    osm.write_text(_osm_rect_lanelets({**_covering_rects(net_path), "777": (500.0, 500.0, 520.0, 503.0)},
                                      _row_relation(6, ["201"], ["777"])))
    (missing,) = fb.check_right_of_way_pairs(net_path, osm, fb.parse_right_of_way(osm))
    assert not missing.passed and missing.pairs[0]["verdict"] == "missing"
    assert "no link follows priority lanelet 777" in missing.reason
    # an element the map reader drops entirely has no pair to judge
    dropped = fb.check_right_of_way_pairs(net_path, osm, [fb.RightOfWayElement("5", ("201",), ("101",))])
    assert not dropped[0].passed and dropped[0].pairs == [] and "no pair judged" in dropped[0].reason


# ------------------------------------------------------------------ turnarounds, lane checks


@pytest.fixture(scope="session")
def turn_index(tmp_path_factory: pytest.TempPathFactory) -> object:
    """A two-way road A <-> B whose dead ends netconvert closes with turnarounds (direction ``t``)."""
    d = tmp_path_factory.mktemp("fidelity_turn")
    (d / "t.nod.xml").write_text('<nodes><node id="A" x="0" y="0"/><node id="B" x="100" y="0"/></nodes>')
    (d / "t.edg.xml").write_text(
        "<edges>\n" + _edge("AB", "A", "B", 1, ["601"]) + _edge("BA", "B", "A", 1, ["602"]) + "</edges>\n"
    )
    out = d / "turn.net.xml"
    subprocess.run(
        [sumo_binary("netconvert"), "-n", str(d / "t.nod.xml"), "-e", str(d / "t.edg.xml"), "-o", str(out),
         "--offset.disable-normalization", "true"],
        check=True, capture_output=True,
    )
    return fb.NetIndex.read(out)


def test_route_turnaround(index: object, turn_index: object) -> None:
    (conn,) = turn_index.connections("AB", "BA")
    assert conn.getDirection() == "t"
    assert fb.route_turnaround(turn_index, ["AB", "BA"])
    assert fb.route_turnaround(turn_index, ["BA", "AB", "BA"])
    assert not fb.route_turnaround(turn_index, ["AB"])
    assert not fb.route_turnaround(index, ROUTE_MAIN) and not fb.route_turnaround(index, ["WX", "XN"])
    assert not fb.route_turnaround(index, ["WX", "XW"])  # no connection at all (built without turnarounds)
    tracks = {7: np.vstack([_line(10.0, 95.0, y=-1.6), _line(10.0, 95.0, y=1.6)[::-1]]), 8: _line(10.0, 95.0, y=-1.6)}
    m = fb.measure_recording(turn_index, tracks, {7: ["AB", "BA"], 8: ["AB"]}, 0)
    assert m.turnaround_routes == ["7"] and m.turnaround_count == 1


def test_lanes_off_length(tmp_path: Path, net_path: Path) -> None:
    net = sumolib.net.readNet(str(net_path), withInternal=True)
    n, bad = fb.lanes_off_length(net)
    assert n == sum(len(e.getLanes()) for e in net.getEdges(withInternal=True)) and n > 12
    assert bad == []  # netconvert's straight lanes and junction lanes match their shapes
    own = {lane.getID(): float(np.linalg.norm(np.diff(np.asarray(lane.getShape()), axis=0), axis=1).sum())
           for e in net.getEdges(withInternal=True) for lane in e.getLanes()}
    assert own["wide_0"] == pytest.approx(100.0) and own[":J_1_0"] == pytest.approx(11.2)
    # in_a: 0.4 m longer (within 0.5 m); main_out (92.8 m): 6 m longer (more than 5 %); wide_0: 4.9 %
    # longer (within 5 %); the internal :J_1_0 (11.2 m): 0.8 m longer (more than 0.56 m)
    lengths = {"in_a_0": own["in_a_0"] + 0.4, "main_out_0": own["main_out_0"] + 6.0,
               "wide_0": own["wide_0"] * 1.049, ":J_1_0": own[":J_1_0"] + 0.8}
    variant = _net_variant(net_path, tmp_path / "len.net.xml", lengths=lengths)
    n2, bad2 = fb.lanes_off_length(sumolib.net.readNet(str(variant), withInternal=True))
    assert n2 == n
    assert [b[0] for b in bad2] == ["main_out_0", ":J_1_0"]  # worst first
    assert bad2[0][1] == pytest.approx(lengths["main_out_0"], abs=0.01)
    assert bad2[0][2] == pytest.approx(own["main_out_0"])
    assert fb.lane_length_tolerance(4.0) == 0.5 and fb.lane_length_tolerance(100.0) == pytest.approx(5.0)


def _junction_polygons(**extra: np.ndarray) -> dict[str, np.ndarray]:
    """Lanelet polygons around the test net's lanes, with a gap at J: 101 ends at x = 95.5 (the straight
    internal lane :J_1_0 runs from x = 96 to 107.2 at y = -1.6), 102 starts at x = 107.5; the side road
    201 stops 0.8 m south of J; the T-junction's lanelets (501-505) have no polygon."""
    polys = {
        "101": _rect(0.0, -3.2, 95.5, 0.0),
        "102": _rect(107.5, -3.2, 200.0, 0.0),
        "201": _rect(100.0, -100.0, 103.2, -8.0),
    }
    polys.update(extra)
    return polys


def test_internal_lanes_outside_their_junction(tmp_path: Path, net_path: Path) -> None:
    # the straight passage at J runs inside lanelet 150 (connection param via)
    variant = _net_variant(net_path, tmp_path / "via.net.xml", conn_params={("in_b", "main_out"): {"via": "150"}})
    idx = fb.NetIndex.read(variant)
    n_internal = sum(len(e.getLanes()) for e in idx.net.getEdges(withInternal=True) if e.getFunction() == "internal")

    def flagged(polys: dict[str, np.ndarray], index: object = idx) -> dict[str, object]:
        return {o["lane"]: o for o in fb.check_internal_lanes(index, polys).outside}

    # 150 absent from the map: the passage's middle is about 6 m from 101 and 102
    res = fb.check_internal_lanes(idx, _junction_polygons())
    assert res.internal_lanes == n_internal and res.inferred_connections == [] and res.unchecked_lanes == 0
    out = {o["lane"]: o for o in res.outside}
    assert ":J_1_0" in out and out[":J_1_0"]["junction"] == "J" and out[":J_1_0"]["max_outside_m"] > 5.0
    assert ":K_0_0" not in out  # inside 101
    assert out[":X_2_0"]["max_outside_m"] is None  # the T-junction has no lanelet polygon at all
    # 150 covers the passage's x-range but lies 0.9 m north of its centre line: within the 1 m margin
    near = _junction_polygons(**{"150": _rect(95.0, LANE_Y + 0.9, 108.0, 5.0)})
    assert ":J_1_0" not in flagged(near)
    # 1.5 m north: out by 1.5 m
    far = _junction_polygons(**{"150": _rect(95.0, LANE_Y + 1.5, 108.0, 5.0)})
    assert flagged(far)[":J_1_0"]["max_outside_m"] == pytest.approx(1.5, abs=1e-6)
    # 150 is not a lanelet of junction K or X: covering them with it does not count there
    big = _junction_polygons(**{"150": _rect(-50.0, -50.0, 300.0, 450.0)})
    assert ":J_1_0" not in flagged(big) and ":X_2_0" in flagged(big)
    # the same passage as a connection inferred from traffic is not held to the rule, but counted
    inferred = fb.NetIndex.read(_net_variant(
        net_path, tmp_path / "inf.net.xml", conn_params={("in_b", "main_out"): {"inferred": "traffic"}}))
    res = fb.check_internal_lanes(inferred, _junction_polygons())
    assert res.inferred_connections == ["in_b_0->main_out_0@J"]
    assert res.internal_lanes == n_internal - 1 and res.unchecked_lanes == 1
    assert ":J_1_0" not in {o["lane"] for o in res.outside}


def test_measure_recording_points_on_map_and_longer_routes(index: object) -> None:
    polys = _junction_polygons(**{"150": _rect(95.0, -3.2, 108.0, 0.0)})
    tracks = {
        1: _line(10.0, 190.0),                                               # on the map, in its lanes
        # cuts the T-junction's left turn with a straight line: route 35 % longer; off the map
        2: np.column_stack([np.linspace(70.0, 101.6, 40), np.linspace(298.4, 330.0, 40)]),
        # on main, then one point on the side road (on the map, off the route's lanes), one off the map
        4: np.vstack([_line(10.0, 50.0), [[101.6, -50.0], [150.0, 40.0]]]),
    }
    routes = {1: ROUTE_MAIN, 2: ["WX", "XN"], 4: ROUTE_MAIN}
    m = fb.measure_recording(index, tracks, routes, 0, polys)
    n1, n4 = len(tracks[1]), len(tracks[4])
    assert m.points_total == n1 + 40 + n4
    assert (m.points_on_map, m.points_on_map_inside) == (n1 + n4 - 1, n1 + n4 - 2)
    assert m.points_on_map_share == pytest.approx((n1 + n4 - 2) / (n1 + n4 - 1))
    assert m.points_share < m.points_on_map_share  # the all-points measure also counts track 2's chord
    assert set(m.routes_longer) == {"2"} and m.routes_longer_count == 1
    assert m.routes_longer["2"] == pytest.approx(m.length_errors["2"]) and m.routes_longer["2"] > 0.30
    assert m.turnaround_count == 0
    # track 1 (straight) adds nothing to any lane; track 2 is off the map (not measured there); track 4's
    # jump to the side road is recorded length with no advance along its lanes: negative, on in_b
    excess = m.length_excess_by_lane
    assert excess["in_a_0"] == [0.0, 2] and excess["in_b_0"][1] == 2 and excess["in_b_0"][0] < -15.0
    assert all(abs(v) < 1e-3 and n == 1 for k, (v, n) in excess.items() if k not in ("in_a_0", "in_b_0"))
    fails = fb.recording_failures("DR_USA_Roundabout_FT", m)
    assert "longer" in fails and "points on map" not in fails
    # without the map's polygons the measure is missing, which fails its target
    bare = fb.measure_recording(index, {1: tracks[1]}, {1: ROUTE_MAIN}, 0)
    assert bare.points_on_map_share is None and "points on map" in fb.recording_failures("X", bare)
    assert "longer" not in fb.recording_failures("X", bare) and "length p90" not in fb.recording_failures("X", bare)


# ------------------------------------------------------------------ per recording and CLI


def test_measure_recording_counts_missing_tracks(index: object) -> None:
    tracks = {
        1: _line(10.0, 190.0),                                   # connected, inside
        2: np.vstack([_line(10.0, 45.0), [[101.6, -50.0]]]),     # disconnected route, one point off
        3: _line(10.0, 50.0),                                    # absent from the routes
        4: _line(10.0, 11.0),                                    # parked: no length error
    }
    routes = {1: ROUTE_MAIN, 2: ["in_a", "main_out"], 4: ["in_a"], 77: ["far"]}
    m = fb.measure_recording(index, tracks, routes, 0)
    assert (m.tracks, m.routed, m.connected) == (4, 3, 2)
    assert m.connected_share == pytest.approx(0.5)
    assert m.connectivity_failures == {"2": "no connection in_a -> main_out", "3": "missing from rou.xml"}
    assert m.extra_vehicles == 1
    n_pts = len(tracks[1]) + len(tracks[2]) + len(tracks[4])
    assert (m.points_total, m.points_inside) == (n_pts, n_pts - 1)
    assert m.length_skipped_short == 1 and set(m.length_errors) == {"1", "2"}
    assert m.length_errors["1"] == pytest.approx(0.0, abs=1e-6)
    assert m.points_share == pytest.approx((n_pts - 1) / n_pts)
    assert "connectivity" in fb.recording_failures("DR_USA_Roundabout_FT", m)
    none = fb.measure_recording(index, {1: tracks[1]}, None, 1)
    assert none.connected_share == 0.0 and none.points_share is None


def test_speed_150_tracks(index: object) -> None:
    rng = np.random.default_rng(0)
    tracks = {i: _line(10.0, 190.0, step=0.9) + rng.normal(0.0, 0.2, (201, 2)) for i in range(150)}
    routes = {i: ROUTE_MAIN for i in tracks}
    t0 = time.perf_counter()
    m = fb.measure_recording(index, tracks, routes, 0)
    assert time.perf_counter() - t0 < 5.0
    assert m.connected_share == 1.0 and m.points_share == 1.0
    assert m.length_error_median is not None and m.length_error_median < 0.1


def test_cli_end_to_end(tmp_path: Path, net_path: Path) -> None:
    scene = "Tiny"
    root = tmp_path / "root"
    (root / "maps").mkdir(parents=True)
    (root / "maps" / f"{scene}.osm").write_text(_osm_rect_lanelets(
        _covering_rects(net_path),
        '<relation id="9"><member type="relation" ref="101" role="right_of_way"/>'
        '<member type="relation" ref="201" role="yield"/>'
        '<tag k="type" v="regulatory_element"/><tag k="subtype" v="right_of_way"/></relation>'
        '<relation id="8"><member type="relation" ref="201" role="right_of_way"/>'
        '<member type="relation" ref="101" role="yield"/>'
        '<tag k="type" v="regulatory_element"/><tag k="subtype" v="right_of_way"/></relation>',
    ))
    tdir = root / "recorded_trackfiles" / scene
    tdir.mkdir(parents=True)
    rows = ["track_id,frame_id,timestamp_ms,agent_type,x,y,vx,vy,psi_rad,length,width"]
    for k, (x, y) in enumerate(_line(10.0, 190.0)):
        rows.append(f"1,{k + 1},{100 * (k + 1)},car,{x},{y},0,0,0,4.5,1.8")
    rows.append("2,1,100,pedestrian,0,0,0,0,0,0.5,0.5")
    (tdir / "vehicle_tracks_000.csv").write_text("\n".join(rows) + "\n")
    scen = tmp_path / "scenario"
    (scen / "recordings").mkdir(parents=True)
    (scen / f"{scene}.net.xml").write_bytes(net_path.read_bytes())
    (scen / "manifest.json").write_text(json.dumps({"scene": scene}))
    (scen / "recordings" / "000.rou.xml").write_text(
        '<routes><vType id="car"/><vehicle id="1" type="car" depart="0">'
        '<route edges="in_a in_b main_out"/></vehicle></routes>'
    )
    out = tmp_path / "report.json"
    rc = fb.main(["--data-root", str(root), "--scene", scene, "--scenario", str(scen), "--json", str(out)])
    assert rc == 0
    rep = json.loads(out.read_text())
    (s,) = rep["scenes"]
    (r,) = s["recordings"]
    assert r["tracks"] == 1 and r["connected_share"] == 1.0 and r["points_share"] == 1.0
    assert r["points_on_map"] == len(_line(10.0, 190.0)) and r["points_on_map_share"] == 1.0
    assert r["length_error_median"] == pytest.approx(0.0, abs=1e-6) and r["routes_longer_count"] == 0
    assert r["turnaround_routes"] == [] and r["failures"] == []
    assert s["lanes"] > 12 and s["lanes_off_length"] == 0 and s["internal_lanes"] == 8
    assert s["internal_outside"] == 0 and s["inferred_connections"] == 0
    assert s["right_of_way_passed"] == 1 and s["right_of_way_expected"] == 2
    verdicts = {r["element_id"]: [(p["yield"], p["priority"], p["verdict"]) for p in r["pairs"]] for r in s["right_of_way"]}
    assert verdicts == {"9": [(201, 101, "holds")], "8": [(101, 201, "inverted")]}
    assert s["failures"] == ["right-of-way"] and rep["passed"] is False
    assert rep["targets"]["points_on_map"] == 0.99 and rep["targets"]["length_error_p90"] == 0.10
    # a map with only lanelet 101 (x <= 95): every internal lane but K's (at x = 50) is outside
    (root / "maps" / f"{scene}.osm").write_text(_osm_rect_lanelets({"101": (0.0, -3.2, 95.0, 0.0)}))
    assert fb.main(["--data-root", str(root), "--scene", scene, "--scenario", str(scen), "--json", str(out)]) == 0
    (s,) = json.loads(out.read_text())["scenes"]
    assert s["internal_lanes"] == 8 and s["internal_outside"] == 7 and "internal outside" in s["failures"]
    assert ":K_0_0" not in {o["lane"] for o in s["internal_outside_lanes"]}
    assert s["recordings"][0]["points_on_map_share"] == 1.0  # the points on lanelet 101 are all in lanes
    assert s["recordings"][0]["points_on_map"] < s["recordings"][0]["points_total"]
    assert fb.main(["--data-root", str(root), "--scene", scene]) == 2  # neither --scenario nor --convert


def test_all_mode_with_a_stand_in_converter(tmp_path: Path, net_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    """``--all`` converts every map of the data root (via the CLI, here a stand-in script) and measures it."""
    root = tmp_path / "root"
    (root / "maps").mkdir(parents=True)
    rects = _covering_rects(net_path)
    osm = _osm_rect_lanelets(rects, '<relation id="9"><member type="relation" ref="101" role="right_of_way"/>'
                             '<member type="relation" ref="201" role="yield"/>'
                             '<tag k="type" v="regulatory_element"/><tag k="subtype" v="right_of_way"/></relation>')
    (root / "maps" / "WithTracks.osm").write_text(osm)
    (root / "maps" / "MapOnly.osm").write_text(_osm_rect_lanelets(rects))
    tdir = root / "recorded_trackfiles" / "WithTracks"
    tdir.mkdir(parents=True)
    rows = ["track_id,frame_id,timestamp_ms,agent_type,x,y,vx,vy,psi_rad,length,width"]
    rows += [f"5,{k + 1},{100 * (k + 1)},car,{x},{y},0,0,0,4.5,1.8" for k, (x, y) in enumerate(_line(10.0, 90.0))]
    (tdir / "vehicle_tracks_002.csv").write_text("\n".join(rows) + "\n")
    assert fb._scenes_for_all(root) == [("MapOnly", []), ("WithTracks", [2])]
    script = tmp_path / "fake-shail-sumo"
    script.write_text(
        "#!/bin/sh\n"
        "# usage: convert-scenario --scene S --data-root R [--recordings X] --out DIR\n"
        'scene=""; out=""\n'
        'while [ $# -gt 0 ]; do case "$1" in --scene) scene="$2"; shift;; --out) out="$2"; shift;; esac; shift; done\n'
        f'mkdir -p "$out/recordings" && cp "{net_path}" "$out/$scene.net.xml"\n'
        'printf \'<routes><vehicle id="5" depart="0"><route edges="in_a in_b"/></vehicle></routes>\' '
        '> "$out/recordings/002.rou.xml"\n'
    )
    script.chmod(0o755)
    monkeypatch.setattr(fb, "find_cli", lambda: str(script))
    out = tmp_path / "all.json"
    assert fb.main(["--all", "--data-root", str(root), "--work", str(tmp_path / "work"), "--json", str(out)]) == 0
    rep = json.loads(out.read_text())
    by_scene = {s["scene"]: s for s in rep["scenes"]}
    assert by_scene["MapOnly"]["conversion"]["returncode"] == 0 and by_scene["MapOnly"]["recordings"] == []
    assert by_scene["MapOnly"]["passed"] is True
    ws = by_scene["WithTracks"]
    assert "--recordings" in ws["conversion"]["command"] and "2" in ws["conversion"]["command"]
    assert ws["right_of_way_passed"] == 1 and ws["recordings"][0]["connected_share"] == 1.0
    assert ws["passed"] is True and rep["passed"] is True
    # the report names no folder of this machine: the work folder and data root by label
    assert str(tmp_path) not in out.read_text()
    assert ws["scenario_dir"] == "<work>/WithTracks"
    assert ws["conversion"]["command"][ws["conversion"]["command"].index("--data-root") + 1] == "<data-root>"


def test_portable_paths_rewrites_only_paths_under_the_roots(tmp_path: Path) -> None:
    work, inner = tmp_path / "w", tmp_path / "w" / "data"
    data = {"a": [str(work / "FT"), str(inner / "maps"), str(tmp_path / "wx")], "b": str(work), "n": 3,
            "c": "text /not/a/path", "d": "/usr/bin/taskset"}
    got = fb.portable_paths(data, {work: "<work>", inner: "<data-root>"})
    assert got == {"a": ["<work>/FT", "<data-root>/maps", str(tmp_path / "wx")], "b": "<work>", "n": 3,
                   "c": "text /not/a/path", "d": "/usr/bin/taskset"}


def test_length_error_on_the_map_leaves_out_what_was_driven_off_it(index: object) -> None:
    """A route cannot run where the map has no lanelet: a track that drives on along the main road and
    then 40 m off every lane counts as 31 % short of its recorded path, but as it should from its first
    to its last point on the map; the length targets apply to that measure."""
    polys = _junction_polygons(**{"150": _rect(0.0, -3.2, 200.0, 0.0)})
    off = np.column_stack([np.full(41, 100.0), np.linspace(-0.6, 38.4, 41)])  # north, off the map
    tracks = {1: np.vstack([_line(10.0, 100.0), off]), 2: off.copy(), 3: _line(10.0, 190.0)}
    routes = {1: ROUTE_MAIN, 2: ROUTE_MAIN, 3: ROUTE_MAIN}
    m = fb.measure_recording(index, tracks, routes, 0, polys)
    assert m.length_errors["1"] > 0.25 and m.length_errors_on_map["1"] < 0.02
    assert "2" not in m.length_errors_on_map and m.length_off_map == 1  # never on the map
    assert m.length_errors_on_map["3"] == pytest.approx(m.length_errors["3"])
    assert m.length_error_on_map_p90 < fb.LENGTH_ERROR_P90_TARGET < m.length_error_p90
    fails = fb.recording_failures("X", m)
    assert "length p90" not in fails and "length" not in fails
    bare = fb.measure_recording(index, tracks, routes, 0)  # without the map: the all-points measure
    assert bare.length_error_on_map_p90 is None and "length p90" in fb.recording_failures("X", bare)


@needs_data
def test_the_default_conversion_of_ft_003_meets_every_route_target(shared_scenario) -> None:
    """The fidelity targets on the default conversion of FT 003: every track routed, >= 99 % of the points
    on the map in their route lanes, route length error median <= 5 %, p90 <= 10 %, no route > 30 %
    longer (track 2 starts mid-turn beside the 4.8 m lanelet 30035#1: joining the road beside a stream
    stretch into a junction makes its route 34 % longer), every right_of_way element held."""
    scene = "DR_USA_Roundabout_FT"
    out = shared_scenario(scene, [3])
    manifest = json.loads((out / "manifest.json").read_text())
    assert manifest["network"]["lane_geometry"]["kind"] == "traffic"
    report = fb.measure_scene(scene, DATA, out, [3])
    (rec,) = report.recordings
    assert rec.routed == rec.tracks == 136
    assert fb.recording_failures(scene, rec) == [], (rec.routes_longer, rec.length_error_on_map_p90)
    assert "2" not in rec.routes_longer and rec.length_errors_on_map["2"] < 0.30
    assert fb.scene_failures(report) == [] and report.right_of_way_passed == report.right_of_way_expected == 7
