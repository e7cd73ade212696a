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
import os
from pathlib import Path
from types import ModuleType

import numpy as np
import pytest

from shail_sumo.sumo_home import sumo_binary

_BENCH = Path(__file__).resolve().parents[1] / "benchmarks" / "fidelity.py"
_SHARED = Path(os.environ.get("SHAIL_SUMO_DATA_ROOT", Path(__file__).resolve().parents[2] / "shared" / "interaction"))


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


@pytest.fixture(scope="module")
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


@pytest.fixture(scope="module")
def index(net_path: Path) -> object:
    """The benchmark's network index of the test network."""
    return fb.NetIndex.read(net_path)


def _line(x0: float, x1: float, y: float = LANE_Y, step: float = 1.0) -> np.ndarray:
    xs = np.arange(x0, x1 + 1e-9, step)
    return np.column_stack([xs, np.full_like(xs, y)])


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
@pytest.mark.skipif(not (_SHARED / "maps").is_dir(), reason="INTERACTION files absent")
def test_right_of_way_counts_of_shared_maps() -> None:
    for scene, count in fb.EXPECTED_RIGHT_OF_WAY_COUNTS.items():
        elements = fb.parse_right_of_way(_SHARED / "maps" / f"{scene}.osm")
        assert len(elements) == count, scene
        assert all(e.yield_lanelets and e.right_of_way_lanelets for e in elements)
        fb.check_expected_right_of_way_count(scene, elements)
        successors = fb.lanelet_successors(fb.parse_lanelet_ends(_SHARED / "maps" / f"{scene}.osm"))
        for e in elements:  # every member lanelet leads somewhere (the absorbed-lanelet fallback needs it)
            assert all(successors.get(ll) for ll in e.yield_lanelets + e.right_of_way_lanelets), (scene, e)
    ft = fb.lanelet_successors(fb.parse_lanelet_ends(_SHARED / "maps" / "DR_USA_Roundabout_FT.osm"))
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


def test_route_length_through_turn_uses_internal_chain(index: object) -> None:
    (left,) = index.connections("WX", "XN")
    chain = index.via_chain(left)
    turn = sum(float(np.linalg.norm(np.diff(np.asarray(lane.getShape()), axis=0), axis=1).sum()) for lane in chain)
    wx = np.asarray(index.edge("WX").getLanes()[0].getShape())
    xn = np.asarray(index.edge("XN").getLanes()[0].getShape())
    pts = np.vstack([wx[0], wx[-1], xn[0], xn[-1]])
    along = fb.route_length_along_lanes(index, ["WX", "XN"], pts)
    expected = np.linalg.norm(wx[-1] - wx[0]) + turn + np.linalg.norm(xn[-1] - xn[0])
    assert along == pytest.approx(expected, abs=1e-6)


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
    (root / "maps" / f"{scene}.osm").write_text(
        '<osm><relation id="9"><member type="relation" ref="101" role="right_of_way"/>'
        '<member type="relation" ref="201" role="yield"/>'
        '<tag k="type" v="regulatory_element"/><tag k="subtype" v="right_of_way"/></relation>'
        '<relation id="8"><member type="relation" ref="201" role="right_of_way"/>'
        '<member type="relation" ref="101" role="yield"/>'
        '<tag k="type" v="regulatory_element"/><tag k="subtype" v="right_of_way"/></relation></osm>'
    )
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
    assert r["length_error_median"] == pytest.approx(0.0, abs=1e-6)
    assert s["right_of_way_passed"] == 1 and s["right_of_way_expected"] == 2
    assert s["failures"] == ["right-of-way"] and rep["passed"] is False
    assert fb.main(["--data-root", str(root), "--scene", scene]) == 2  # neither --scenario nor --convert


def test_all_mode_with_a_stand_in_converter(tmp_path: Path, net_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    """``--all`` converts every map of the data root (via the CLI, here a stand-in script) and measures it."""
    root = tmp_path / "root"
    (root / "maps").mkdir(parents=True)
    osm = ('<osm><relation id="9"><member type="relation" ref="101" role="right_of_way"/>'
           '<member type="relation" ref="201" role="yield"/>'
           '<tag k="type" v="regulatory_element"/><tag k="subtype" v="right_of_way"/></relation></osm>')
    (root / "maps" / "WithTracks.osm").write_text(osm)
    (root / "maps" / "MapOnly.osm").write_text("<osm/>")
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
