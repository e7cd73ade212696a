"""evaluate survives a crash inside SUMO (the episode fails, the rest goes on) and refuses bad input
with one line, writing nothing; table refuses bad input the same way."""

from __future__ import annotations

import faulthandler
import json
import os
import signal
import subprocess
import sys
from pathlib import Path

import pytest
from shared_data import cli_in_process

from shail_sumo.paths import SYNTHETIC_SCENARIO

REPO = Path(__file__).resolve().parents[1]
SCN = SYNTHETIC_SCENARIO


def _cli(*args: str) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-m", "shail_sumo.cli", *args], capture_output=True, text=True, cwd=REPO)


@pytest.mark.integration
def test_an_episode_whose_sumo_crashes_is_failed_and_the_others_go_on(tmp_path: Path, monkeypatch) -> None:
    from shail_sumo.envs.shail_env import ShailSumoEnv
    from shail_sumo.evaluation.evaluate import EvalConfig, evaluate
    from shail_sumo.sim.data import load_recording

    cfg = EvalConfig(str(SCN), "A", "idm", max_egos=4)
    egos = [int(e) for e in load_recording(SCN, cfg.recording).egos(10)[:4]]
    victim = egos[1]
    real_step = ShailSumoEnv.step

    def step(self, action):
        if self.ego == victim and self.sim.step_count == 15 and self.sim.config.ego_driver == "path":
            faulthandler.disable()  # a deliberate crash: no stack dump in the test log
            os.kill(os.getpid(), signal.SIGSEGV)  # only the IDM episodes: the expert's run through
        return real_step(self, action)

    monkeypatch.setattr(ShailSumoEnv, "step", step)
    summary = evaluate(cfg, tmp_path / "eval")
    assert summary["n_episodes"] == 3
    lines = (tmp_path / "eval" / "failed_episodes.csv").read_text().splitlines()
    assert lines[0] == "recording,ego,reason" and len(lines) == 2
    assert lines[1].startswith(f"{cfg.recording},{victim},") and "SIGSEGV" in lines[1]
    import csv

    with open(tmp_path / "eval" / "episodes.csv") as fh:
        seen = {int(r["ego"]) for r in csv.DictReader(fh)}
    assert seen == set(egos) - {victim}


@pytest.mark.integration
def test_evaluate_and_table_bad_input_exit_2_and_write_nothing(tmp_path: Path) -> None:
    bad_run = tmp_path / "run"
    bad_run.mkdir()
    (bad_run / "config.json").write_text(json.dumps({"model": "gail"}))
    (bad_run / "policy.zip").write_bytes(b"garbage")
    not_json = tmp_path / "run2"
    not_json.mkdir()
    (not_json / "config.json").write_text("{not json")
    empty = tmp_path / "empty"
    empty.mkdir()
    shail_zip = REPO / "docs" / "runs" / "shail_smooth_A_1" / "policy.zip"  # an options policy (MaskablePPO)
    wrong_kind = tmp_path / "gail_run"
    wrong_kind.mkdir()
    (wrong_kind / "config.json").write_text(json.dumps({"model": "gail"}))
    (wrong_kind / "policy.zip").write_bytes(shail_zip.read_bytes())
    cases = [
        (["evaluate", "--model", "idm", "--scenario", str(tmp_path / "nope"), "--out", str(tmp_path / "o1")],
         "manifest.json", "o1"),
        (["evaluate", "--model", "idm", "--scenario", str(empty), "--out", str(tmp_path / "o2")], "manifest.json", "o2"),
        (["evaluate", "--run", str(bad_run), "--scenario", str(SCN), "--out", str(tmp_path / "o3")], "policy.zip", "o3"),
        (["evaluate", "--run", str(not_json), "--scenario", str(SCN), "--out", str(tmp_path / "o4")], "config.json",
         "o4"),
        (["evaluate", "--run", str(empty), "--scenario", str(SCN), "--out", str(tmp_path / "o5")], "config.json", "o5"),
        (["evaluate", "--run", str(wrong_kind), "--scenario", str(SCN), "--out", str(tmp_path / "o8")], "options policy",
         "o8"),
        (["export-fcd", "--scenario", str(SCN), "--ego", "1", "--policy", str(shail_zip), "--out",
          str(tmp_path / "o9.xml")], "options policy", "o9.xml"),
        (["export-fcd", "--scenario", str(SCN), "--recording", "7", "--ego", "1", "--out", str(tmp_path / "o10.xml")],
         "007", "o10.xml"),
        (["table", str(empty), "--json", str(tmp_path / "o6.json")], str(empty), "o6.json"),
        (["table", str(tmp_path / "missing"), "--json", str(tmp_path / "o7.json")], "missing", "o7.json"),
    ]
    for args, says, out in cases:
        proc = cli_in_process(*args)
        assert proc.returncode == 2, (args, proc.stderr)
        assert says in proc.stderr and "Traceback" not in proc.stderr, proc.stderr
        assert len(proc.stderr.strip().splitlines()) == 1, proc.stderr
        assert not (tmp_path / out).exists(), out


@pytest.mark.integration
def test_evaluate_on_another_recording_and_the_table_groups_it_there(tmp_path: Path) -> None:
    """A model can be tested on any converted scene and recording (generalisation); the table keeps
    those runs apart from the experiment's own test."""
    out = tmp_path / "eval_idm_rec1"
    proc = _cli("evaluate", "--model", "idm", "--scenario", str(SCN), "--recording", "1", "--max-egos", "2",
                "--out", str(out))
    assert proc.returncode == 0, proc.stderr
    cfg = json.loads((out / "config.json").read_text())
    assert cfg["test_recordings"] == [1] and cfg["tested_on"] == "A on SYN_Roundabout 001"
    import csv

    with open(out / "episodes.csv") as fh:
        assert {int(r["recording"]) for r in csv.DictReader(fh)} == {1}
    table = _cli("table", str(out))
    assert table.returncode == 0 and "| A on SYN_Roundabout 001 | IDM |" in table.stdout, table.stdout
    bad = cli_in_process("evaluate", "--model", "idm", "--scenario", str(SCN), "--recording", "42", "--out", str(tmp_path / "x"))
    assert bad.returncode == 2 and "042" in bad.stderr and not (tmp_path / "x").exists(), bad.stderr
