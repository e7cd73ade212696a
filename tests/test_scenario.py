"""End-to-end conversion: the embedded synthetic scene (round trip) and the shared FT recordings."""

from __future__ import annotations

import json
import subprocess
import sys
import xml.etree.ElementTree as ET
from pathlib import Path

import numpy as np
import pytest

from converters.scenario import ConvertRequest, convert_scenario, recordings_from_root
from converters.sumonet import read_sumo_net
from shail_sumo.errors import InputError, TracksError
from shail_sumo.paths import SYNTHETIC_ROOT, SYNTHETIC_SCENARIO, SYNTHETIC_SCENE
from shail_sumo.replay import replay_headless

from shared_data import DATA, needs_data

REPO = Path(__file__).resolve().parents[1]
CLI = [sys.executable, "-m", "shail_sumo.cli"]


def _routes(path: Path) -> dict[str, list[str]]:
    return {v.get("id"): v.find("route").get("edges").split() for v in ET.parse(path).getroot().iter("vehicle")}


def _connected(net, edges: list[str]) -> bool:
    succ = net.successors()
    return all(b in succ.get(a, ()) for a, b in zip(edges, edges[1:]))


@pytest.fixture(scope="session")
def synthetic(tmp_path_factory: pytest.TempPathFactory) -> Path:
    out = tmp_path_factory.mktemp("syn") / SYNTHETIC_SCENE
    map_path, recs = recordings_from_root(SYNTHETIC_ROOT, SYNTHETIC_SCENE, [0, 1, 2, 3, 4])
    convert_scenario(ConvertRequest(map_path, out, recs, scene=SYNTHETIC_SCENE))
    return out


@pytest.mark.integration
def test_synthetic_round_trip_matches_the_simulated_routes(synthetic: Path) -> None:
    manifest = json.loads((synthetic / "manifest.json").read_text())
    lanelets_of = manifest["network"]["edges"]
    total = same = 0
    for tag in manifest["recordings"]:
        truth = json.loads((SYNTHETIC_ROOT / "recorded_trackfiles" / SYNTHETIC_SCENE / f"ground_truth_{tag}.json").read_text())
        routes = _routes(synthetic / "recordings" / f"{tag}.rou.xml")
        for tid, seq in truth.items():
            total += 1
            if tid not in routes:
                continue
            got = [lid for e in routes[tid] for lid in lanelets_of[e]]
            # the route's lanelets are the simulated ones, in order, from the first to the last (junction
            # passages are internal lanes, so they may be missing in between)
            it = iter(seq)
            if got[0] == seq[0] and all(lid in it for lid in got) and got[-1] in seq[-2:]:
                same += 1
    assert total >= 500
    assert same / total >= 0.99, f"{same}/{total} routes match"


def test_synthetic_routes_are_connected_and_replay_in_sumo(synthetic: Path) -> None:
    net = read_sumo_net(synthetic / f"{SYNTHETIC_SCENE}.net.xml")
    routes = _routes(synthetic / "recordings" / "000.rou.xml")
    assert len(routes) >= 100 and all(_connected(net, r) for r in routes.values())
    stats = replay_headless(synthetic, 0)
    assert stats["vehicles inserted"] == stats["vehicles loaded"] == len(routes)
    assert stats["vehicles arrived"] == len(routes) and stats["teleports"] == 0


def test_synthetic_right_of_way_and_manifest(synthetic: Path) -> None:
    manifest = json.loads((synthetic / "manifest.json").read_text())
    assert [r["junction"] is not None and r["lane_level"] for r in manifest["network"]["right_of_way"]] == [True] * 4
    assert manifest["network"]["netconvert_warnings"] == []
    assert {s["role"] for s in manifest["sources"]} == {"map"} | {f"recording {n:03d}" for n in range(5)}
    assert all(len(s["sha256"]) == 64 for s in manifest["sources"])
    rec = manifest["recordings"]["000"]
    assert rec["counts"]["matched"] == rec["counts"]["vehicle_tracks"]
    assert set(rec["match_quality"]) == set(_routes(synthetic / "recordings" / "000.rou.xml"))
    tracks = np.load(synthetic / "recordings" / "000.tracks.npz")
    assert tracks["offsets"][-1] == len(tracks["t"]) and len(tracks["track_id"]) == rec["counts"]["vehicle_tracks"]


def test_committed_scenario_is_current(synthetic: Path) -> None:
    """sumo_nets/ holds exactly what the converter makes of the embedded scene."""
    for tag in ("000", "004"):
        fresh = (synthetic / "recordings" / f"{tag}.rou.xml").read_text()
        committed = (SYNTHETIC_SCENARIO / "recordings" / f"{tag}.rou.xml").read_text()
        assert fresh == committed, f"sumo_nets is stale: run make sumo-nets ({tag}.rou.xml differs)"
    a = read_sumo_net(synthetic / f"{SYNTHETIC_SCENE}.net.xml")
    b = read_sumo_net(SYNTHETIC_SCENARIO / f"{SYNTHETIC_SCENE}.net.xml")
    assert set(a.edges) == set(b.edges) and len(a.connections) == len(b.connections)


def test_bad_recording_fails_atomically(tmp_path: Path, synthetic: Path) -> None:
    out = tmp_path / "scn"
    map_path, recs = recordings_from_root(SYNTHETIC_ROOT, SYNTHETIC_SCENE, [0])
    convert_scenario(ConvertRequest(map_path, out, {}))
    before = sorted(p.name for p in out.iterdir())
    bad = tmp_path / "vehicle_tracks_007.csv"
    bad.write_text("track_id,frame_id,timestamp_ms,agent_type,x,y,vx,vy,psi_rad,length,width\n1,1,100,car,nan,0,0,0,0,4,2\n")
    with pytest.raises(TracksError):
        convert_scenario(ConvertRequest(map_path, out, {7: bad}))
    assert sorted(p.name for p in out.iterdir()) == before
    assert not [p for p in tmp_path.iterdir() if p.name.startswith(".scn")]


def test_missing_recording_is_an_input_error() -> None:
    with pytest.raises(InputError, match="recording 009"):
        recordings_from_root(SYNTHETIC_ROOT, SYNTHETIC_SCENE, [9])


@needs_data
def test_a_joined_junction_keeps_the_passage_that_was_driven(tmp_path: Path) -> None:
    """EP 004 track 25 turns right from lanelet 30056 onto 30022. With --join-short-roads 6 the 3.3 m
    connector between them is part of the junction, where the passage 30056 -> 30022 overlaps the one
    onto the ring (30025). The matcher held to the overlapping passage and bridged round the whole ring
    (+151 %); it must take the passage the vehicle went on from."""
    from converters.network import NetworkConfig

    map_path, recs = recordings_from_root(DATA, "DR_USA_Roundabout_EP", [4])
    out = tmp_path / "EP"
    convert_scenario(ConvertRequest(map_path, out, recs, scene="DR_USA_Roundabout_EP",
                                    network=NetworkConfig(join_short_roads=6.0)))
    route = _routes(out / "recordings" / "004.rou.xml")["25"]
    assert route[:2] == ["30056", "30022"] and "30025" not in route, route


@needs_data
def test_ft_conversion(shared_scenario) -> None:
    out = shared_scenario("DR_USA_Roundabout_FT", [0])
    manifest = json.loads((out / "manifest.json").read_text())
    counts = manifest["recordings"]["000"]["counts"]
    assert counts["vehicle_tracks"] == 151 and counts["matched"] >= 0.99 * 151
    net = read_sumo_net(out / "DR_USA_Roundabout_FT.net.xml")
    routes = _routes(out / "recordings" / "000.rou.xml")
    assert sum(_connected(net, r) for r in routes.values()) >= 0.99 * 151
    rows = manifest["network"]["right_of_way"]
    assert len(rows) == 7 and all(r["junction"] for r in rows)
    # SUMO x, y are the dataset's x, y: the first recorded point of every vehicle is near its first edge
    tracks = np.load(out / "recordings" / "000.tracks.npz")
    lanes = {e: lanes for e, lanes in net.edges.items()}
    k = int(np.flatnonzero(tracks["track_id"] == int(next(iter(routes))))[0])
    p = np.array([tracks["x"][tracks["offsets"][k]], tracks["y"][tracks["offsets"][k]]])
    first = lanes[routes[next(iter(routes))][0]][0].shape
    assert np.min(np.hypot(*(first - p).T)) < 15.0


@needs_data
def test_recording_of_another_scene_is_rejected(tmp_path: Path) -> None:
    csv = DATA / "recorded_trackfiles" / "DR_USA_Intersection_MA" / "vehicle_tracks_000.csv"
    proc = subprocess.run(CLI + ["convert-scenario", "--map", str(DATA / "maps" / "DR_USA_Roundabout_FT.osm"),
                                 "--tracks", str(csv), "--out", str(tmp_path / "x"), "--quiet"],
                          capture_output=True, text=True, cwd=REPO)
    assert proc.returncode == 2
    assert "lie on the map's lanes" in proc.stderr and "Traceback" not in proc.stderr
    assert len(proc.stderr.strip().splitlines()) == 1
    assert not (tmp_path / "x").exists()


def test_cli_bad_csv_exits_2(tmp_path: Path) -> None:
    bad = tmp_path / "vehicle_tracks_000.csv"
    bad.write_text("track_id,frame_id\n1,1\n")
    proc = subprocess.run(CLI + ["convert-scenario", "--map", str(SYNTHETIC_ROOT / "maps" / f"{SYNTHETIC_SCENE}.osm"),
                                 "--tracks", str(bad), "--out", str(tmp_path / "o"), "--quiet"],
                          capture_output=True, text=True, cwd=REPO)
    assert proc.returncode == 2 and "vehicle_tracks_000.csv" in proc.stderr and "Traceback" not in proc.stderr
    assert not (tmp_path / "o").exists()


def test_cli_bad_recordings_argument(tmp_path: Path) -> None:
    proc = subprocess.run(CLI + ["convert-scenario", "--scene", SYNTHETIC_SCENE, "--data-root", str(SYNTHETIC_ROOT),
                                 "--recordings", "4-1", "--out", str(tmp_path / "o")],
                          capture_output=True, text=True, cwd=REPO)
    assert proc.returncode == 2 and "--recordings" in proc.stderr
