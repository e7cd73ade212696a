"""SUMO's FCD export: one ego, many egos in child processes (a crash costs one ego), and every
vehicle on a lane of its route every step (the root of the FT crashes, docs/design.md)."""

from __future__ import annotations

import csv
import math
import faulthandler
import os
import signal
import subprocess
import sys
from pathlib import Path

import pytest

from shail_sumo.isolation import map_isolated, run_isolated
from shail_sumo.paths import SYNTHETIC_SCENARIO
from shail_sumo.sim.data import load_recording
from shail_sumo.sim.fcd import expert_policy, export_fcd_batch

from shared_data import cli_in_process, needs_data

REPO = Path(__file__).resolve().parents[1]
SCN = SYNTHETIC_SCENARIO


def _cli(*args: str) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-m", "shail_sumo.cli", *args], capture_output=True, text=True, cwd=REPO)


def _segfault() -> None:
    faulthandler.disable()  # a deliberate crash: no stack dump in the test log
    os.kill(os.getpid(), signal.SIGSEGV)


def _raise() -> None:
    raise ValueError("bad value 7")


def test_isolated_calls_return_values_errors_and_deaths() -> None:
    assert run_isolated(pow, 2, 10).value == 1024
    err = run_isolated(_raise)
    assert not err.ok and "ValueError: bad value 7" in err.error
    dead = run_isolated(_segfault)
    assert not dead.ok and "SIGSEGV" in dead.error and "crash inside SUMO" in dead.error
    got = dict((item, out.value) for item, out in map_isolated(lambda n: n * n, [1, 2, 3, 4, 5], jobs=2))
    assert got == {1: 1, 2: 4, 3: 9, 4: 16, 5: 25}


@pytest.mark.integration
def test_batch_export_writes_one_trace_per_ego_and_a_crash_costs_only_its_ego(tmp_path: Path) -> None:
    rec = load_recording(SCN, 0)
    egos = [int(e) for e in rec.egos()[:3]]
    victim = egos[1]

    def factory():
        def policy(k, sim):
            if sim.ego_id == victim and k == 5:
                _segfault()  # a native crash in the middle of the episode
            return expert_policy(k, sim)
        return policy

    rows = export_fcd_batch(SCN, 0, egos, factory, tmp_path / "fcd", jobs=2)
    assert [r["ego"] for r in rows] == egos
    by_ego = {r["ego"]: r for r in rows}
    assert by_ego[victim]["status"] == "failed" and "SIGSEGV" in by_ego[victim]["error"]
    for e in egos:
        if e != victim:
            assert by_ego[e]["status"] == "ok" and by_ego[e]["steps"] > 10
            assert (tmp_path / "fcd" / by_ego[e]["file"]).stat().st_size > 1000
    assert not list((tmp_path / "fcd").glob(f"*e{victim}*"))  # nothing half-written for the crashed ego
    with open(tmp_path / "fcd" / "summary.csv") as fh:
        table = list(csv.DictReader(fh))
    assert [int(r["ego"]) for r in table] == egos and table[1]["status"] == "failed"


@pytest.mark.integration
def test_export_fcd_egos_cli_and_its_bad_input(tmp_path: Path) -> None:
    rec = load_recording(SCN, 0)
    egos = [int(e) for e in rec.egos()[:2]]
    out = tmp_path / "traces"
    proc = _cli("export-fcd", "--scenario", str(SCN), "--egos", ",".join(map(str, egos)), "--out", str(out))
    assert proc.returncode == 0, proc.stderr
    assert sorted(p.name for p in out.glob("fcd_*.xml")) == sorted(f"fcd_r000_e{e}.xml" for e in egos)
    assert "2 of 2 traces" in proc.stdout
    for args, says in ((["--egos", "99999"], "99999"), (["--egos", "1-x"], "--egos"),
                       (["--egos", "all", "--policy", str(tmp_path / "none.zip")], "--policy")):
        bad = tmp_path / "bad"
        proc = cli_in_process("export-fcd", "--scenario", str(SCN), *args, "--out", str(bad))
        assert proc.returncode == 2 and says in proc.stderr and "Traceback" not in proc.stderr, proc.stderr
        assert len(proc.stderr.strip().splitlines()) == 1 and not bad.exists()
    proc = cli_in_process("export-fcd", "--scenario", str(SCN), "--egos", "all", "--out", str(tmp_path / "t.xml"))
    assert proc.returncode == 2 and "directory" in proc.stderr and not (tmp_path / "t.xml").exists()
    corrupt = tmp_path / "policy.zip"
    corrupt.write_bytes(b"not a zip")
    proc = cli_in_process("export-fcd", "--scenario", str(SCN), "--egos", str(egos[0]), "--policy", str(corrupt),
                "--out", str(tmp_path / "c"))
    assert proc.returncode == 2 and str(corrupt) in proc.stderr and not (tmp_path / "c").exists(), proc.stderr


@pytest.fixture()
def ft0(shared_scenario) -> Path:
    """FT with recording 000 (the default conversion, made once per test process)."""
    return shared_scenario("DR_USA_Roundabout_FT", [0])


@needs_data
def test_ft_egos_that_crash_a_plain_placement_export(ft0: Path, tmp_path: Path) -> None:
    """Egos 15, 20 and 50 of FT 000 (and 18, 42) end in a segmentation fault of SUMO's FCD writer when
    vehicles are placed off every lane (keepRoute 2, 5 m radius); with the simulator's placement they export."""
    egos = [15, 18, 20, 42, 50]
    proc = _cli("export-fcd", "--scenario", str(ft0), "--recording", "0", "--egos", ",".join(map(str, egos)),
                "--jobs", "2", "--out", str(tmp_path / "fcd"))
    assert proc.returncode == 0, proc.stdout + proc.stderr
    with open(tmp_path / "fcd" / "summary.csv") as fh:
        rows = list(csv.DictReader(fh))
    assert [int(r["ego"]) for r in rows] == egos and all(r["status"] == "ok" for r in rows)
    assert all(int(r["steps"]) > 50 for r in rows)


@needs_data
def test_ft_every_vehicle_sumo_holds_has_a_lane_every_step(ft0: Path) -> None:
    from shail_sumo.sim.cosim import CoSimConfig, CoSimulation

    sim = CoSimulation(ft0, [0], CoSimConfig())
    try:
        rec = sim.data[0]
        egos = [15, 16, 18, 20, 42, 50] + [int(e) for e in rec.egos()[::25]]
        steps = vehicle_steps = 0
        for ego in egos:
            res = sim.reset(0, ego)
            while True:
                assert sim.vehicles_without_lane() == [], (ego, sim.frame)
                vehicle_steps += len(sim.t.vehicle.getIDList())
                res = sim.step(sim.expert_accel())
                steps += 1
                if res.collision.ego_collided or res.reached_end or sim.frame + 1 >= rec.frame_end:
                    break
        assert steps > 1500 and vehicle_steps > 10000
    finally:
        sim.close()


def _ego_centres(trace: Path, ego: int, length: float) -> dict[float, tuple[float, float]]:
    """The ego's centre per FCD timestep (SUMO writes the front bumper and a navigational angle)."""
    import math

    import sumolib

    out = {}
    for step, veh in sumolib.xml.parse_fast_nested(str(trace), "timestep", ["time"], "vehicle", ["id", "x", "y", "angle"]):
        if int(veh.id) == ego:
            h = math.radians(90.0 - float(veh.angle))
            out[round(float(step.time), 1)] = (float(veh.x) - 0.5 * length * math.cos(h),
                                               float(veh.y) - 0.5 * length * math.sin(h))
    return out


@pytest.mark.parametrize("model, traffic", [("idm", "reactive"), ("sumo", "reactive"), ("idm", "sumo")])
@pytest.mark.integration
def test_export_fcd_writes_the_episodes_evaluate_runs(model: str, traffic: str, tmp_path: Path) -> None:
    """The traces of ``export-fcd`` are ``evaluate``'s episodes: same egos, steps and ego positions
    (FCD rounds positions to 0.01 m and angles to 0.01 deg; the front bumper is turned back into the
    centre here), and the same handover and induced-collision flags; in SUMO-driven traffic too."""
    from shail_sumo.evaluation.evaluate import EvalConfig, evaluate
    from shail_sumo.evaluation.fcd_export import export_batch
    from shail_sumo.evaluation.metrics import read_episodes_csv

    cfg = EvalConfig(str(SCN), "A", model, max_egos=4, reactive=traffic == "reactive", sumo_traffic=traffic == "sumo")
    evaluate(cfg, tmp_path / "eval")
    episodes = read_episodes_csv(tmp_path / "eval" / "episodes.csv")
    rows = export_batch(cfg, [e.ego for e in episodes], tmp_path / "fcd", jobs=2)
    rec = load_recording(SCN, 0)
    for ep, row in zip(episodes, rows):
        assert row["ego"] == ep.ego and row["status"] == "ok"
        assert row["steps"] == len(ep.t) - 1 and row["collided"] == ep.collided
        assert row["handovers"] == ep.handovers and row["induced_collision"] == ep.induced_collision
        trace = _ego_centres(tmp_path / "fcd" / row["file"], ep.ego, float(rec.length[rec.index_of(ep.ego)]))
        worst = max(math.dist(trace[round(float(t), 1)], (x, y)) for t, x, y in zip(ep.t, ep.x, ep.y)
                    if round(float(t), 1) in trace)
        # FCD rounds to 0.01 m; in SUMO-driven traffic SUMO has no sublanes and puts the ego on its
        # lane's centre line (shail_sumo/sim/sumo_traffic.py)
        assert len(trace) >= len(ep.t) - 1 and worst < (0.05 if traffic != "sumo" else 0.5), (ep.ego, worst)
    assert any(len(ep.t) > 50 for ep in episodes)
    umask = os.umask(0o022)
    os.umask(umask)
    assert {(tmp_path / "fcd" / r["file"]).stat().st_mode & 0o777 for r in rows} == {0o666 & ~umask}
