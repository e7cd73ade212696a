"""The ``traffic`` lane geometry on tiny hand-made maps: lanes move to where the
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
from converters.network import NetworkConfig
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
    assert manifest["network"]["lane_geometry"] == {"kind": "lanelet", "requested": "lanelet", "lanes": {}, "passages": {}}
    assert manifest["network"]["join_short_roads_m"] == 0.0 and manifest["network"]["stream_tolerance_m"] == 0.0
    on_disk = json.loads((tmp_path / "lanelet" / "manifest.json").read_text())
    assert on_disk["network"]["lane_geometry"]["kind"] == "lanelet"


def test_the_default_geometry_is_traffic_with_recordings_and_lanelet_without(tmp_path: Path) -> None:
    from converters.scenario import TRAFFIC_JOIN_SHORT_ROADS, TRAFFIC_STREAM_TOLERANCE

    manifest, _, _ = _convert(tmp_path, "auto")
    net = manifest["network"]
    assert net["lane_geometry"]["kind"] == "traffic" and net["lane_geometry"]["requested"] == "auto"
    assert net["lane_geometry"]["lanes"]  # fitted to the tracks
    assert net["join_short_roads_m"] == TRAFFIC_JOIN_SHORT_ROADS and net["stream_tolerance_m"] == TRAFFIC_STREAM_TOLERANCE
    m, _, _ = wide_arc()
    osm = m.write(tmp_path / "map_only")
    req = ConvertRequest(osm, tmp_path / "out", {})
    assert req.geometry == "lanelet" and req.network_config == NetworkConfig()
    assert req.traffic_config == TrafficLaneConfig()
    # a config given explicitly wins over the geometry's default; the traffic geometry named keeps its defaults
    req = ConvertRequest(osm, tmp_path / "out", {0: tmp_path / "x.csv"}, lane_geometry="traffic",
                         network=NetworkConfig(join_short_roads=0.0))
    assert req.network_config.join_short_roads == 0.0 and req.traffic_config.stream_tolerance == TRAFFIC_STREAM_TOLERANCE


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


# ---- where streams part inside a lanelet (TrafficLaneConfig.stream_tolerance, --stream-junctions) ----------------
SPLIT_W = 8.0  # a wide lanelet, then a diverge: straight on, or bend right


def wide_diverge() -> tuple[mf.TinyMap, int, int, int]:
    m = mf.TinyMap("wide_diverge")
    before = mf._strip(m, mf.line((0.0, 0.0), (80.0, 0.0), 17), SPLIT_W, mf.CURB, mf.CURB)
    _, l1, _, r1 = mf._ends(m, before)
    straight_on = mf._strip(m, mf.line((80.0, 0.0), (160.0, 0.0), 17), SPLIT_W, mf.CURB, mf.CURB,
                            left_ends=(l1, None), right_ends=(r1, None))
    bend = mf._strip(m, mf.bezier((80.0, 0.0), (110.0, 0.0), (130.0, -30.0), (160.0, -30.0), 33), SPLIT_W,
                     mf.CURB, mf.CURB, left_ends=(l1, None), right_ends=(r1, None))
    m.successors = {before: (straight_on, bend), straight_on: (), bend: ()}
    return m, before, straight_on, bend


def stream_path(side: float, jitter: float) -> np.ndarray:
    """Along the middle of ``before`` to x = 40, then (by x = 60) ``side`` metres to the left (+) or right (-);
    straight on (side > 0) or along the bend (side < 0), offset by ``jitter``."""
    x = np.linspace(2.0, 80.0, 157)
    y = side * np.clip((x - 40.0) / 20.0, 0.0, 1.0) + jitter
    first = np.column_stack([x, y])
    if side > 0:
        rest = mf.line((80.5, side + jitter), (158.0, side + jitter), 156)
    else:
        b = mf.bezier((80.0, side), (110.0, side), (130.0, -30.0 + side), (158.0, -30.0 + side), 200)
        rest = b[1:] + jitter
    return np.vstack([first, rest])


def _convert_streams(tmp_path: Path, tolerance: float, join: float = 0.0) -> tuple[dict, Path, dict[int, np.ndarray]]:
    m, *_ = wide_diverge()
    osm = m.write(tmp_path / "map")
    csvs, paths = {}, {}
    for k in range(8):  # four cars each way
        paths[k] = stream_path(2.0 if k % 2 == 0 else -2.5, 0.15 * (k // 2 - 1.5))
        csvs[k] = tmp_path / f"vehicle_tracks_{k:03d}.csv"
        write_track(csvs[k], paths[k], speed=7.0, track_id=1)
    out = tmp_path / f"tol_{tolerance:g}_{join:g}"
    manifest = convert_scenario(ConvertRequest(osm, out, csvs, lane_geometry="traffic",
                                               network=NetworkConfig(join_short_roads=join),
                                               traffic=TrafficLaneConfig(stream_tolerance=tolerance)))
    return manifest, out / "wide_diverge.net.xml", paths


def _distance(pts: np.ndarray, shape: list) -> np.ndarray:
    from converters.geometry import project_onto_polyline

    return project_onto_polyline(pts, np.asarray(shape, float))[0]


def test_where_streams_part_inside_a_lanelet_each_gets_its_own_passage(tmp_path: Path) -> None:
    m, before, straight_on, bend = wide_diverge()
    shared, net_shared, paths = _convert_streams(tmp_path, 0.0)
    parted, net_parted, _ = _convert_streams(tmp_path, 3.0)
    assert shared["network"]["stream_junctions"] == {}
    # the streams are 4.5 m apart from x = 60 on and more than 3 m from x = 53.3: the lanelet is junction from
    # the end of the last 2 m bin where they were within 3 m (52 m) to its end
    (stretch,) = parted["network"]["stream_junctions"][str(before)]
    assert 50.0 <= stretch[0] <= 56.0 and stretch[1] == pytest.approx(80.0, abs=0.5)
    a = sumolib.net.readNet(str(net_shared), withInternal=True)
    b = sumolib.net.readNet(str(net_parted), withInternal=True)
    assert np.array(b.getEdge(str(before)).getLanes()[0].getShape())[-1, 0] < 57.0
    assert np.array(a.getEdge(str(before)).getLanes()[0].getShape())[-1, 0] > 70.0
    for k, pts in paths.items():
        late = pts[(pts[:, 0] > 62.0) & (pts[:, 0] < 78.0)]  # where the streams drive apart inside the lanelet
        to = str(straight_on if k % 2 == 0 else bend)
        (conn,) = b.getEdge(str(before)).getConnections(b.getEdge(to))
        own = _distance(late, b.getLane(conn.getViaLaneID()).getShape())
        one_lane = _distance(late, a.getEdge(str(before)).getLanes()[0].getShape())
        # on one shared lane both streams are 2-2.5 m off their lines; on their own passages, which part from the
        # lane end where they were still within 3 m of each other, less than half of that
        assert one_lane.mean() > 1.9 and own.mean() < 0.65 * one_lane.mean(), (k, own.mean(), one_lane.mean())
    # every route as before: before -> its exit
    for man in (shared, parted):
        assert all(q["ok"] for rec in man["recordings"].values() for q in rec["match_quality"].values())


def test_a_long_join_limit_does_not_shorten_a_stream_stretch(tmp_path: Path) -> None:
    """The stretch is where the streams part, whatever --join-short-roads is (a long join limit, 70 m
    here, does not move it to leave that much road before it); the network keeps the road beside it out of joined junctions
    (tests/test_network.py)."""
    m, before, *_ = wide_diverge()
    plain, _, _ = _convert_streams(tmp_path, 3.0)
    manifest, net_file, _ = _convert_streams(tmp_path, 3.0, join=70.0)
    (stretch,) = manifest["network"]["stream_junctions"][str(before)]
    assert stretch == plain["network"]["stream_junctions"][str(before)][0] and 50.0 <= stretch[0] <= 56.0
    net = sumolib.net.readNet(str(net_file))
    assert np.array(net.getEdge(str(before)).getLanes()[0].getShape())[-1, 0] < 57.0


def test_stream_junctions_need_the_traffic_geometry(tmp_path: Path) -> None:
    m, *_ = wide_diverge()
    osm = m.write(tmp_path)
    with pytest.raises(InputError, match="--lane-geometry traffic"):
        ConvertRequest(osm, tmp_path / "out", {}, traffic=TrafficLaneConfig(stream_tolerance=3.0))
    with pytest.raises(ConfigError, match="stream_tolerance"):
        TrafficLaneConfig(stream_tolerance=-1.0)
    repo = Path(__file__).resolve().parents[1]
    proc = subprocess.run([sys.executable, "-m", "shail_sumo.cli", "convert-scenario", "--map", str(osm), "--out",
                           str(tmp_path / "cli"), "--stream-junctions", "3"], capture_output=True, text=True, cwd=repo)
    assert proc.returncode == 2 and "--lane-geometry traffic" in proc.stderr and len(proc.stderr.strip().splitlines()) == 1
    assert not (tmp_path / "cli").exists()


def _lane_points_numpy(xy, head, dense, s, normal, width, spacing, cos_tol, best):
    """The numpy computation that ``converters.kernels.lane_points`` computes, as a reference."""
    from converters.geometry import project_onto_polyline

    d, pos, _ = project_onto_polyline(xy, dense)
    j = np.clip(np.searchsorted(s, pos), 0, len(s) - 1)
    ok = (d <= width[j] / 2.0) & (pos > spacing) & (pos < s[-1] - spacing)
    ok &= np.einsum("ij,ij->i", head, np.column_stack([normal[j, 1], -normal[j, 0]])) >= cos_tol
    ok &= d < best
    centre = np.column_stack([np.interp(pos, s, dense[:, 0]), np.interp(pos, s, dense[:, 1])])
    return ok, d, np.einsum("ij,ij->i", xy - centre, normal[j]), pos


def test_the_compiled_lane_point_loop_gives_numpys_numbers_bit_for_bit() -> None:
    from converters import kernels
    from converters.geometry import cumulative_length

    rng = np.random.default_rng(7)
    t = np.linspace(0.0, 1.5 * math.pi, 60)
    dense = np.column_stack([30.0 * np.cos(t), 30.0 * np.sin(t)]) + rng.normal(0, 0.05, (60, 2))
    dense[10] = dense[9]  # a zero-length segment
    s = cumulative_length(dense)
    tan = np.gradient(dense, axis=0)
    tan /= np.hypot(*tan.T)[:, None]
    normal = np.column_stack([-tan[:, 1], tan[:, 0]])
    width = rng.uniform(3.0, 12.0, 60)
    at = rng.integers(0, 60, 500)  # points about the lane, of every heading near its own
    xy = dense[at] + normal[at] * rng.uniform(-8.0, 8.0, 500)[:, None] + rng.normal(0, 0.5, (500, 2))
    psi = np.arctan2(tan[at, 1], tan[at, 0]) + rng.normal(0.0, 1.2, 500)
    head = np.column_stack([np.cos(psi), np.sin(psi)])
    best0 = np.where(rng.random(500) < 0.3, rng.uniform(0.0, 4.0, 500), np.inf)
    ok, d, off, pos = _lane_points_numpy(xy, head, dense, s, normal, width, 1.0, 0.5, best0)
    best, k = best0.copy(), np.full(500, -1)
    o, p = np.zeros(500), np.zeros(500)
    kernels.lane_points(xy, head, dense, s, normal, width, 1.0, 0.5, 3, best, k, o, p)
    assert 50 < ok.sum() < 450  # both outcomes are exercised
    assert np.array_equal(k == 3, ok)
    assert np.array_equal(best[ok], d[ok]) and np.array_equal(best[~ok], best0[~ok])
    assert np.array_equal(o[ok], off[ok]) and np.array_equal(p[ok], pos[ok])


def test_the_compiled_thinning_keeps_the_points_the_python_loop_kept() -> None:
    from converters import kernels

    xy = np.cumsum(np.random.default_rng(3).uniform(-0.4, 1.0, (400, 2)), axis=0)
    keep = [0]
    for i in range(1, len(xy)):
        if math.dist(xy[i], xy[keep[-1]]) >= 1.5:
            keep.append(i)
    assert kernels.thin(xy, 1.5).tolist() == keep and 30 < len(keep) < 400
