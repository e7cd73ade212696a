"""The ``traffic`` lane geometry (issue 13, point 4) on tiny hand-made maps: lanes move to where the
recorded traffic drives within wide lanelets, stay inside them, and lanelets without traffic keep
their centre lines."""

from __future__ import annotations

import json
import math
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
import sumolib

import maps_factory as mf
from converters.scenario import ConvertRequest, convert_scenario
from converters.traffic_lanes import TrafficLaneConfig
from shail_sumo.errors import ConfigError, InputError
from test_route_detours import write_track

WIDE = 12.0
R = 40.0  # centre-line radius of the wide arc


def wide_arc() -> tuple[mf.TinyMap, int, int]:
    """A 12 m wide quarter circle (centre line radius 40 m, counter-clockwise) followed by a 12 m wide
    straight lanelet, and a separate 3.5 m lanelet nobody drives."""
    m = mf.TinyMap("wide_arc")
    c = mf.arc((0.0, 0.0), R, -math.pi / 2, 0.0, 31)
    arc_id = mf._strip(m, c, WIDE, mf.CURB, mf.CURB)
    _, l1, _, r1 = mf._ends(m, arc_id)
    straight = mf._strip(m, mf.line((R, 0.0), (R, 40.0), 9), WIDE, mf.CURB, mf.CURB, left_ends=(l1, None),
                         right_ends=(r1, None))
    idle = mf._strip(m, mf.line((100.0, -50.0), (160.0, -50.0), 7), 3.5, mf.SOLID, mf.CURB)
    m.successors = {arc_id: (straight,), straight: (), idle: ()}
    return m, arc_id, idle


def inner_path(shift: float) -> np.ndarray:
    """The arc and the straight, ``shift`` metres left of the centre line (towards the arc's centre)."""
    a = mf.arc((0.0, 0.0), R - shift, -math.pi / 2, 0.0, 200)
    b = mf.line((R - shift, 0.0), (R - shift, 38.0), 80)
    return np.vstack([a, b[1:]])


def _convert(tmp_path: Path, geometry: str, n_tracks: int = 6, shift: float = 3.5) -> tuple[dict, Path, list[Path]]:
    m, arc_id, idle = wide_arc()
    osm = m.write(tmp_path / "map")
    csvs = []
    for k in range(n_tracks):  # a few cars, each a little off the others
        csv = tmp_path / f"vehicle_tracks_{k:03d}.csv"
        write_track(csv, inner_path(shift + 0.2 * (k - n_tracks / 2)), speed=7.0, track_id=1)
        csvs.append(csv)
    out = tmp_path / geometry
    manifest = convert_scenario(ConvertRequest(osm, out, dict(enumerate(csvs)), lane_geometry=geometry))
    return manifest, out / "wide_arc.net.xml", csvs


def _lane_of(net: sumolib.net.Net, lanelet: int) -> list:
    return [ln for e in net.getEdges(withInternal=False) for ln in e.getLanes() if int(ln.getParam("lanelet")) == lanelet]


def test_lanes_move_to_the_traffic_and_stay_inside_their_lanelet(tmp_path: Path) -> None:
    m, arc_id, idle = wide_arc()
    manifest, net_file, _ = _convert(tmp_path, "traffic")
    geo = manifest["network"]["lane_geometry"]
    assert geo["kind"] == "traffic" and geo["lanes"]
    net = sumolib.net.readNet(str(net_file), withInternal=True)
    for lane in _lane_of(net, arc_id):  # the arc's lane centre line runs on the traffic: radius 36.5 m
        pts = np.array(lane.getShape())
        r = np.hypot(pts[:, 0], pts[:, 1])
        inner = r[len(r) // 5 : -len(r) // 5]  # away from the blended ends
        assert np.all(np.abs(inner - (R - 3.5)) < 0.5), inner
        # inside the lanelet: the lane band [r - w/2, r + w/2] within [R - 6, R + 6]
        assert np.all(inner - lane.getWidth() / 2 >= R - WIDE / 2 - 0.05)
        assert lane.getWidth() < WIDE - 5.0
    (idle_lane,) = _lane_of(net, idle)  # no traffic: its centre line
    assert np.allclose(np.array(idle_lane.getShape())[:, 1], -50.0, atol=1e-6)
    assert abs(idle_lane.getWidth() - 3.5) < 0.01


def test_traffic_lanes_are_as_long_as_what_was_driven(tmp_path: Path) -> None:
    from test_route_detours import route_length

    errors = {}
    for geometry in ("lanelet", "traffic"):
        _, net_file, csvs = _convert(tmp_path / geometry, geometry)
        net = sumolib.net.readNet(str(net_file), withInternal=True)
        from converters.tracks import read_tracks

        tr = read_tracks(csvs[3]).tracks[0]
        xy = np.column_stack([tr.x, tr.y])
        driven = float(np.hypot(*np.diff(xy, axis=0).T).sum())
        rou = net_file.parent / "recordings" / "003.rou.xml"
        from lxml import etree

        (veh,) = etree.parse(str(rou)).getroot().iterfind("vehicle")
        route = veh.find("route").get("edges").split()
        errors[geometry] = route_length(net, route, xy) / driven - 1.0
    # on the centre line the quarter circle is R / (R - 3.5) = 9.6 % longer; on the traffic much less
    assert errors["lanelet"] > 0.05
    assert abs(errors["traffic"]) < 0.02
    assert abs(errors["traffic"]) < abs(errors["lanelet"]) / 3


def test_too_little_traffic_keeps_the_centre_line(tmp_path: Path) -> None:
    manifest, net_file, _ = _convert(tmp_path, "traffic", n_tracks=2)  # min_tracks is 3
    assert manifest["network"]["lane_geometry"]["lanes"] == {}
    m, arc_id, _ = wide_arc()
    net = sumolib.net.readNet(str(net_file))
    for lane in _lane_of(net, arc_id):
        r = np.hypot(*np.array(lane.getShape()).T)
        assert np.all(np.abs(r - R) < 0.3)


def test_the_traffic_geometry_needs_recordings(tmp_path: Path) -> None:
    m, _, _ = wide_arc()
    osm = m.write(tmp_path)
    with pytest.raises(InputError, match="needs recordings"):
        ConvertRequest(osm, tmp_path / "out", {}, lane_geometry="traffic")
    with pytest.raises(InputError, match="unknown"):
        ConvertRequest(osm, tmp_path / "out", {}, lane_geometry="middle")
    repo = Path(__file__).resolve().parents[1]
    proc = subprocess.run([sys.executable, "-m", "shail_sumo.cli", "convert-scenario", "--map", str(osm), "--out",
                           str(tmp_path / "cli"), "--lane-geometry", "traffic"], capture_output=True, text=True, cwd=repo)
    assert proc.returncode == 2 and "needs recordings" in proc.stderr and len(proc.stderr.strip().splitlines()) == 1
    assert not (tmp_path / "cli").exists()


@pytest.mark.parametrize("kwargs", [{"heading_tol_deg": 0.0}, {"samples": 2}, {"min_width": -1.0}])
def test_bad_traffic_lane_settings_are_config_errors(kwargs: dict) -> None:
    from converters.traffic_lanes import TrafficLaneConfig

    with pytest.raises(ConfigError, match="TrafficLaneConfig"):
        TrafficLaneConfig(**kwargs)


def test_the_manifest_says_which_geometry(tmp_path: Path) -> None:
    manifest, _, _ = _convert(tmp_path, "lanelet")
    assert manifest["network"]["lane_geometry"] == {"kind": "lanelet", "lanes": {}, "passages": {}}
    on_disk = json.loads((tmp_path / "lanelet" / "manifest.json").read_text())
    assert on_disk["network"]["lane_geometry"]["kind"] == "lanelet"


def test_end_anchors_move_a_lanelet_too_short_to_fit_to_where_the_traffic_crosses_it(tmp_path: Path) -> None:
    """A 2 m lanelet between the wide arc and the wide straight has no recorded point far enough inside
    it to fit an offset; with ``end_anchors`` its lane ends go where the traffic crosses them, so the lane
    runs with the traffic instead of jogging out towards the lanelet's centre line and back."""
    m = mf.TinyMap("stub")
    arc_id = mf._strip(m, mf.arc((0.0, 0.0), R, -math.pi / 2, 0.0, 31), WIDE, mf.CURB, mf.CURB)
    _, l1, _, r1 = mf._ends(m, arc_id)
    stub = mf._strip(m, mf.line((R, 0.0), (R, 2.0), 3), WIDE, mf.CURB, mf.CURB, left_ends=(l1, None), right_ends=(r1, None))
    _, l2, _, r2 = mf._ends(m, stub)
    straight = mf._strip(m, mf.line((R, 2.0), (R, 40.0), 9), WIDE, mf.CURB, mf.CURB, left_ends=(l2, None),
                         right_ends=(r2, None))
    m.successors = {arc_id: (stub,), stub: (straight,), straight: ()}
    osm = m.write(tmp_path / "map")
    csvs = {}
    for k in range(6):
        csvs[k] = tmp_path / f"vehicle_tracks_{k:03d}.csv"
        write_track(csvs[k], inner_path(3.5 + 0.2 * (k - 3)), speed=7.0, track_id=1)
    offsets = {}
    for anchors in (False, True):
        out = tmp_path / f"anchors_{anchors}"
        convert_scenario(ConvertRequest(osm, out, csvs, lane_geometry="traffic",
                                        traffic=TrafficLaneConfig(end_anchors=anchors)))
        net = sumolib.net.readNet(str(out / "stub.net.xml"), withInternal=True)
        (lane,) = _lane_of(net, stub)
        offsets[anchors] = np.array(lane.getShape())[:, 0] - R
    assert np.all(np.abs(offsets[True] + 3.5) < 0.6), offsets
    assert np.all(np.abs(offsets[False] + 3.5) > 1.0), offsets  # the default leaves the ends on the centre line's side


def test_routes_keep_their_edges_on_the_fitted_lanes(tmp_path: Path) -> None:
    """Lanes moved to one stream of traffic must not pull another onto a wrong route: the traffic
    geometry keeps every route matched where the lanes cover the lanelets and only re-places its depart
    and arrival positions on the moved lanes; a route that does not exist on a network is refused."""
    from lxml import etree

    from converters.matching import Matcher
    from converters.sumonet import read_sumo_net
    from converters.tracks import read_tracks

    routes = {}
    for geometry in ("lanelet", "traffic"):
        _, net_file, csvs = _convert(tmp_path / geometry, geometry)
        rou = etree.parse(str(net_file.parent / "recordings" / "003.rou.xml")).getroot()
        (veh,) = rou.iterfind("vehicle")
        routes[geometry] = veh.find("route").get("edges").split()
        net = sumolib.net.readNet(str(net_file))
        first = net.getEdge(routes[geometry][0]).getLane(int(veh.get("departLane")))
        assert 0.0 <= float(veh.get("departPos")) <= first.getLength() + 1e-6
    assert routes["traffic"] == routes["lanelet"]
    matcher = Matcher(read_sumo_net(net_file))
    tr = read_tracks(csvs[3]).tracks[0]
    result = matcher.match(tr)
    assert matcher.reposition(tr, result).edges == result.edges
    from dataclasses import replace

    assert matcher.reposition(tr, replace(result, edges=result.edges + ("no_such_edge",))) is None
