"""Routes that follow what was driven, on tiny hand-made maps.

* A two-way road with dead ends: the network has a U-turn at each dead end (``dead_end_turnarounds``).
  A car that turns round in the middle of the road must not be routed to the dead end and back (a
  route twice as long as its track): the route is cut at the manoeuvre and its longest part kept.
* A four-arm cross with straight-through lanelets only: a car that turns left, which the map has no
  lanelet for, gets that connection added (flagged in the manifest and the net as inferred from
  traffic) and a route along it; without inference its route is the longest connected part.
"""

from __future__ import annotations

import json
import math
from pathlib import Path

import numpy as np
import pytest
import sumolib

import maps_factory as mf
from converters.lanelet2 import read_lanelet_map
from converters.matching import MatchConfig, Matcher
from converters.network import build_network
from converters.scenario import ConvertRequest, convert_scenario
from converters.sumonet import read_sumo_net
from converters.tracks import EXPECTED_HEADER, read_tracks
from shail_sumo.errors import ConfigError

W = 3.5  # lane width


# ---- maps -------------------------------------------------------------------------------------
def two_way_road() -> tuple[mf.TinyMap, int, int]:
    """Eastbound lanelet A (y = -1.75) and westbound B (y = +1.75) sharing their middle line, 100 m;
    both ends are dead ends where A meets B."""
    m = mf.TinyMap("two_way")
    mid = m.way(m.bound(mf.line((0.0, 0.0), (100.0, 0.0), 21)), mf.DASHED)
    a_right = m.way(m.bound(mf.line((0.0, -W), (100.0, -W), 21)), mf.CURB)
    b_right = m.way(m.bound(mf.line((100.0, W), (0.0, W), 21)), mf.CURB)
    a = m.lanelet(mid, a_right, mf.line((0.0, -W / 2), (100.0, -W / 2), 21), W)
    b = m.lanelet(mid, b_right, mf.line((100.0, W / 2), (0.0, W / 2), 21), W)
    m.successors = {a: (), b: ()}
    return m, a, b


def cross() -> tuple[mf.TinyMap, dict[str, int]]:
    """Four two-way arms (50 m) and four straight-through lanelets (10 m) crossing in the middle; no turns."""
    m = mf.TinyMap("cross")
    ids: dict[str, int] = {}
    h = W / 2
    arms = {  # name: (start, end) of the centre line, driving direction
        "W_in": ((-55.0, -h), (-5.0, -h)), "W_through": ((-5.0, -h), (5.0, -h)), "E_out": ((5.0, -h), (55.0, -h)),
        "E_in": ((55.0, h), (5.0, h)), "E_through": ((5.0, h), (-5.0, h)), "W_out": ((-5.0, h), (-55.0, h)),
        "S_in": ((h, -55.0), (h, -5.0)), "S_through": ((h, -5.0), (h, 5.0)), "N_out": ((h, 5.0), (h, 55.0)),
        "N_in": ((-h, 55.0), (-h, 5.0)), "N_through": ((-h, 5.0), (-h, -5.0)), "S_out": ((-h, -5.0), (-h, -55.0)),
    }
    chains = (("W_in", "W_through", "E_out"), ("E_in", "E_through", "W_out"),
              ("S_in", "S_through", "N_out"), ("N_in", "N_through", "S_out"))
    for chain in chains:
        prev = None
        for name in chain:
            a, b = arms[name]
            n = max(3, int(math.hypot(b[0] - a[0], b[1] - a[1]) / 5) + 1)
            ends = ((None, None), (None, None)) if prev is None else (
                (mf._ends(m, prev)[1], None), (mf._ends(m, prev)[3], None))
            lid = mf._strip(m, mf.line(a, b, n), W, mf.SOLID, mf.CURB, left_ends=ends[0], right_ends=ends[1])
            ids[name] = lid
            prev = lid
        m.successors.update({ids[chain[0]]: (ids[chain[1]],), ids[chain[1]]: (ids[chain[2]],), ids[chain[2]]: ()})
    return m, ids


# ---- tracks -----------------------------------------------------------------------------------
def write_track(path: Path, pts: np.ndarray, speed: float = 6.0, track_id: int = 1) -> float:
    """One car driving polyline ``pts`` at ``speed`` (10 Hz) as an INTERACTION CSV; returns its length."""
    seg = np.hypot(*np.diff(pts, axis=0).T)
    s = np.concatenate([[0.0], np.cumsum(seg)])
    u = np.arange(0.0, s[-1], speed * 0.1)
    x, y = np.interp(u, s, pts[:, 0]), np.interp(u, s, pts[:, 1])
    psi = np.unwrap(np.arctan2(np.gradient(y), np.gradient(x)))
    rows = [",".join(EXPECTED_HEADER)]
    for k in range(len(u)):
        vx, vy = speed * math.cos(psi[k]), speed * math.sin(psi[k])
        rows.append(f"{track_id},{k + 1},{(k + 1) * 100},car,{x[k]:.3f},{y[k]:.3f},{vx:.3f},{vy:.3f},{psi[k]:.4f},4.5,1.8")
    path.write_text("\n".join(rows) + "\n")
    return float(s[-1])


def u_turn_mid_road() -> np.ndarray:
    """East on A from x = 10 to 50, a half circle onto B, west on B back to x = 10."""
    east = mf.line((10.0, -W / 2), (50.0, -W / 2), 41)
    turn = mf.arc((50.0, 0.0), W / 2, -math.pi / 2, math.pi / 2, 19)
    west = mf.line((50.0, W / 2), (10.0, W / 2), 41)
    return np.vstack([east, turn[1:-1], west])


def left_turn() -> np.ndarray:
    """East on the west arm, a left turn (radius 6.75 m) through the crossing, north on the north arm."""
    h = W / 2
    east = mf.line((-50.0, -h), (-5.0, -h), 46)
    turn = mf.arc((-5.0, 5.0), 5.0 + h, -math.pi / 2, 0.0, 21)
    north = mf.line((h, 5.0), (h, 50.0), 46)
    return np.vstack([east, turn[1:-1], north])


def route_length(net: sumolib.net.Net, edges: list[str], xy: np.ndarray) -> float:
    """Length along the route's lanes between the projections of the track's first and last point."""
    first = net.getEdge(edges[0]).getLanes()[0]
    last = net.getEdge(edges[-1]).getLanes()[0]
    start = sumolib.geomhelper.polygonOffsetWithMinimumDistanceToPoint(tuple(xy[0]), first.getShape())
    end = sumolib.geomhelper.polygonOffsetWithMinimumDistanceToPoint(tuple(xy[-1]), last.getShape())
    total = 0.0
    for a, b in zip(edges, edges[1:]):
        total += net.getEdge(a).getLanes()[0].getLength()
        conns = net.getEdge(a).getConnections(net.getEdge(b))
        via = conns[0].getViaLaneID() if conns else ""
        while via:
            lane = net.getLane(via)
            total += lane.getLength()
            nxt = lane.getOutgoing()
            via = nxt[0].getViaLaneID() if nxt and nxt[0].getViaLaneID() else ""
    return total - start + end


# ---- tests ------------------------------------------------------------------------------------
def test_a_u_turn_in_the_middle_of_the_road_is_not_routed_through_the_dead_end(tmp_path: Path) -> None:
    m, a, b = two_way_road()
    osm = m.write(tmp_path)
    net_path = tmp_path / "two_way.net.xml"
    build_network(read_lanelet_map(osm), net_path)
    net = read_sumo_net(net_path)
    assert {(c.from_edge, c.to_edge) for c in net.connections if c.dir == "t"} >= {(str(a), str(b))}, \
        "the dead-end U-turn this test is about is missing from the network"
    pts = u_turn_mid_road()
    driven = write_track(tmp_path / "vehicle_tracks_000.csv", pts)
    tr = read_tracks(tmp_path / "vehicle_tracks_000.csv").tracks[0]
    xy = np.column_stack([tr.x, tr.y])

    # without the detour guard (ratio so large it never fires) the route runs to the dead end and back
    loose = Matcher(net, MatchConfig(detour_ratio=100.0)).match(tr)
    assert loose.edges == (str(a), str(b)) and loose.detours_cut == 0
    sumo_net = sumolib.net.readNet(str(net_path), withInternal=True)
    assert route_length(sumo_net, list(loose.edges), xy) > 1.8 * driven

    r = Matcher(net).match(tr)
    assert r.ok and r.detours_cut == 1 and r.reason.startswith("partial") and "1 detour cut" in r.reason
    assert len(r.edges) == 1  # one side of the road: the longest well-matched part
    (link,) = r.missing
    assert (link.from_edge, link.to_edge) == (str(a), str(b)) and not link.joinable  # mid-road: no connection to add
    kept = xy[:, 0] >= 10.0
    assert route_length(sumo_net, list(r.edges), xy[kept]) <= 1.3 * driven
    assert r.quality()["detours_cut"] == 1


def _convert(tmp_path: Path, m: mf.TinyMap, pts: np.ndarray, infer: bool) -> tuple[dict, Path, float]:
    osm = m.write(tmp_path / "map")
    csv = tmp_path / "vehicle_tracks_000.csv"
    driven = write_track(csv, pts)
    out = tmp_path / ("inferred" if infer else "plain")
    manifest = convert_scenario(ConvertRequest(osm, out, {0: csv}, infer_connections=infer))
    return manifest, out, driven


def test_a_turn_the_map_lacks_becomes_a_connection_inferred_from_traffic(tmp_path: Path) -> None:
    m, ids = cross()
    pts = left_turn()
    manifest, out, driven = _convert(tmp_path, m, pts, infer=True)
    w_in, n_out = str(ids["W_in"]), str(ids["N_out"])
    (ic,) = manifest["network"]["inferred_connections"]
    assert (ic["from"], ic["to"], ic["source"], ic["tracks"]) == (w_in, n_out, "traffic", ["000:1"])
    q = manifest["recordings"]["000"]["match_quality"]["1"]
    assert q["ok"] and q["reason"] == "" and q["detours_cut"] == 0
    net_file = out / "cross.net.xml"
    net = sumolib.net.readNet(str(net_file), withInternal=True)
    (conn,) = net.getEdge(w_in).getConnections(net.getEdge(n_out))
    assert conn.getParam("inferred") == "traffic"
    # the inferred internal lane runs through the recorded turn
    lane_pts = []
    via = conn.getViaLaneID()
    while via:
        lane = net.getLane(via)
        lane_pts += lane.getShape()
        nxt = lane.getOutgoing()
        via = nxt[0].getViaLaneID() if nxt and nxt[0].getViaLaneID() else ""
    turn = pts[(pts[:, 0] > -5.0) & (pts[:, 1] < 5.0)]
    d = [min(math.dist(p, q) for q in _dense(np.array(lane_pts))) for p in turn]
    assert max(d) < 0.5
    route = _route(out / "recordings" / "000.rou.xml")
    assert route == [w_in, n_out]
    tr = read_tracks(tmp_path / "vehicle_tracks_000.csv").tracks[0]
    xy = np.column_stack([tr.x, tr.y])
    assert abs(route_length(net, route, xy) / driven - 1.0) <= 0.10


def test_without_inference_the_turn_the_map_lacks_keeps_the_longest_part(tmp_path: Path) -> None:
    m, ids = cross()
    manifest, out, driven = _convert(tmp_path, m, left_turn(), infer=False)
    assert manifest["network"]["inferred_connections"] == []
    q = manifest["recordings"]["000"]["match_quality"]["1"]
    assert q["ok"] and q["reason"].startswith("partial")
    route = _route(out / "recordings" / "000.rou.xml")
    assert str(ids["N_out"]) in route or str(ids["W_in"]) in route
    net = sumolib.net.readNet(str(out / "cross.net.xml"), withInternal=True)
    for e in net.getEdges():  # nothing inferred in the net either
        for conns in e.getOutgoing().values():
            assert all(c.getParam("inferred", "") == "" for c in conns)


@pytest.mark.integration
def test_the_cli_reports_inferred_connections_and_can_turn_them_off(tmp_path: Path) -> None:
    import subprocess
    import sys

    m, ids = cross()
    osm = m.write(tmp_path / "map")
    csv = tmp_path / "vehicle_tracks_000.csv"
    write_track(csv, left_turn())
    repo = Path(__file__).resolve().parents[1]
    base = [sys.executable, "-m", "shail_sumo.cli", "convert-scenario", "--map", str(osm), "--tracks", str(csv)]
    proc = subprocess.run(base + ["--out", str(tmp_path / "a")], capture_output=True, text=True, cwd=repo)
    assert proc.returncode == 0, proc.stderr
    said = " ".join(proc.stdout.split())
    assert f"inferred from traffic: connection {ids['W_in']}_0 -> {ids['N_out']}_0" in said
    proc = subprocess.run(base + ["--out", str(tmp_path / "b"), "--no-inferred-connections"], capture_output=True,
                          text=True, cwd=repo)
    assert proc.returncode == 0, proc.stderr
    assert "inferred from traffic" not in proc.stdout
    assert json.loads((tmp_path / "b" / "manifest.json").read_text())["network"]["inferred_connections"] == []


@pytest.mark.parametrize("kwargs", [{"detour_ratio": 0.9}, {"detour_slack": -1.0}, {"link_reach": -2.0}])
def test_bad_detour_settings_are_config_errors(kwargs: dict) -> None:
    with pytest.raises(ConfigError, match="detour_ratio"):
        MatchConfig(**kwargs)


def _route(rou: Path) -> list[str]:
    from lxml import etree

    (veh,) = etree.parse(str(rou)).getroot().iterfind("vehicle")
    return veh.find("route").get("edges").split()


def _dense(xy: np.ndarray, step: float = 0.05) -> np.ndarray:
    out = [xy[0]]
    for a, b in zip(xy[:-1], xy[1:]):
        n = max(1, int(math.dist(a, b) / step))
        out += [a + (b - a) * k / n for k in range(1, n + 1)]
    return np.array(out)


def test_dead_end_u_turns_stay_within_a_metre_of_their_lanelets(tmp_path: Path) -> None:
    """netconvert's own U-turn at a dead end bulges 1.3-2.7 m beyond the lanelets (measured on the
    shared maps); ours is a flat half ellipse that reaches U_TURN_BULGE (< 1 m) beyond their end."""
    from converters.network import U_TURN_BULGE

    m, a, b = two_way_road()
    net_path = tmp_path / "two_way.net.xml"
    build_network(read_lanelet_map(m.write(tmp_path)), net_path)
    net = sumolib.net.readNet(str(net_path), withInternal=True)
    shapes = {}
    for e in net.getEdges(withInternal=False):
        for conns in e.getOutgoing().values():
            for c in conns:
                if c.getDirection() == "t":
                    shapes[(c.getFrom().getID(), c.getTo().getID())] = np.array(net.getLane(c.getViaLaneID()).getShape())
    assert set(shapes) == {(str(a), str(b)), (str(b), str(a))}
    east, west = shapes[(str(a), str(b))], shapes[(str(b), str(a))]
    assert 100.0 + 0.5 * U_TURN_BULGE < east[:, 0].max() <= 100.0 + 1.0  # beyond the east end, by less than 1 m
    assert -1.0 <= west[:, 0].min() < -0.5 * U_TURN_BULGE
    for sh in (east, west):
        assert np.all(np.abs(sh[:, 1]) <= W + 1.0)
        assert sh[0, 1] * sh[-1, 1] < 0  # from one lane to the other


def test_a_u_turn_mid_road_becomes_a_connection_inferred_from_traffic(tmp_path: Path) -> None:
    """Converted with the track, both sides of the road are cut where the car turned round, at one node,
    and the turn it drove joins them (a connection inferred from traffic, kind 'mid-road turn'): the
    whole track is routed, as long as it was driven."""
    m, a, b = two_way_road()
    manifest, out, driven = _convert(tmp_path, m, u_turn_mid_road(), infer=True)
    (ic,) = manifest["network"]["inferred_connections"]
    assert ic["kind"] == "mid-road turn" and ic["tracks"] == ["000:1"]
    assert ic["from"].startswith(f"{a}#") and ic["to"].startswith(f"{b}#")
    q = manifest["recordings"]["000"]["match_quality"]["1"]
    assert q["ok"] and q["reason"] == "" and q["detours_cut"] == 0
    route = _route(out / "recordings" / "000.rou.xml")
    assert route == [ic["from"], ic["to"]]
    net = sumolib.net.readNet(str(out / "two_way.net.xml"), withInternal=True)
    node = net.getEdge(ic["from"]).getToNode()
    assert node.getID() == net.getEdge(ic["to"]).getFromNode().getID() == ic["junction"]
    assert 45.0 < node.getCoord()[0] < 55.0  # where the car turned (x = 50)
    tr = read_tracks(tmp_path / "vehicle_tracks_000.csv").tracks[0]
    xy = np.column_stack([tr.x, tr.y])
    assert abs(route_length(net, route, xy) / driven - 1.0) <= 0.10
    # the roads still run through: straight on along each side of the cut
    assert net.getEdge(ic["from"]).getConnections(net.getEdge(f"{a}#1"))
    assert net.getEdge(f"{b}#0").getConnections(net.getEdge(ic["to"]))
