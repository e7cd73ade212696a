"""Training runs survive: checkpoints, ``train --resume`` after SIGKILL, a SUMO crash in a worker."""

from __future__ import annotations

import faulthandler
import json
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest
from shared_data import cli_in_process

from shail_sumo.errors import InputError
from shail_sumo.paths import SYNTHETIC_SCENARIO

REPO = Path(__file__).resolve().parents[1]
SCN = SYNTHETIC_SCENARIO


def _cli(*args: str, **kw) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-m", "shail_sumo.cli", *args], capture_output=True, text=True, cwd=REPO,
                          **kw)


@pytest.mark.integration
def test_gail_killed_with_sigkill_resumes_to_its_full_step_count(tmp_path: Path) -> None:
    run = tmp_path / "gail"
    total = 10 * 512  # 10 rollouts of 2 x 256; a checkpoint every 3
    proc = subprocess.Popen([sys.executable, "-m", "shail_sumo.cli", "train", "--model", "gail", "--scenario",
                             str(SCN), "--steps", str(total), "--seed", "3", "--envs", "2", "--checkpoint-every", "3",
                             "--out", str(run)], cwd=REPO,
                            stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, start_new_session=True)
    state = run / "checkpoint" / "state.json"
    deadline = time.time() + 600
    while not state.is_file() and time.time() < deadline and proc.poll() is None:
        time.sleep(0.2)
    os.killpg(proc.pid, signal.SIGKILL)  # the trainer and its SUMO workers, mid-run
    proc.wait()
    assert state.is_file(), "no checkpoint was written before the kill"
    first = json.loads(state.read_text())
    assert 0 < first["steps"] < total and first["rollouts"] == 3
    assert (run / "status").read_text().strip() == "running" and not (run / "policy.zip").exists()
    done = _cli("train", "--resume", str(run), timeout=900)
    assert done.returncode == 0, done.stderr
    assert (run / "status").read_text().strip() == "done"
    last = json.loads(state.read_text())
    assert last["steps"] >= total and last["rollouts"] > first["rollouts"]
    gail = json.loads((run / "config.json").read_text())["gail"]
    assert (gail["n_envs"], gail["checkpoint_every"]) == (2, 3)  # the resumed run trains as the first did
    from stable_baselines3 import PPO

    assert PPO.load(run / "policy.zip", device="cpu").num_timesteps >= total
    again = _cli("train", "--resume", str(run))
    assert again.returncode == 0 and "already complete" in again.stdout


@pytest.mark.integration
def test_a_worker_that_dies_stops_training_with_where_and_a_checkpoint(tmp_path: Path, monkeypatch) -> None:
    from shail_sumo.envs.shail_env import ShailSumoEnv
    from shail_sumo.training.checkpoints import WorkerCrashError, checkpoint_state
    from shail_sumo.training.expert_data import expert_data
    from shail_sumo.training.gail import GAILConfig, train_gail

    real_step = ShailSumoEnv.step
    calls = {"n": 0}

    def crashing_step(self, action):
        calls["n"] += 1  # per worker process (forked)
        if calls["n"] == 700:
            faulthandler.disable()  # a deliberate crash: no stack dump in the test log
            os.kill(os.getpid(), signal.SIGSEGV)  # as SUMO's C++ code does
        return real_step(self, action)

    monkeypatch.setattr(ShailSumoEnv, "step", crashing_step)
    cfg = GAILConfig(total_steps=20 * 256, n_envs=2, n_steps=128, batch_size=128, n_epochs=1, checkpoint_every=1,
                     seed=1)
    with pytest.raises(WorkerCrashError) as err:
        train_gail(str(SCN), expert_data(SCN, 0), cfg, tmp_path / "run")
    msg = str(err.value)
    assert "SIGSEGV" in msg and "recording 000, ego " in msg and "--resume" in msg and "\n" not in msg
    state = checkpoint_state(tmp_path / "run")
    assert state is not None and state["steps"] == 256 * (state["rollouts"]) and state["rollouts"] >= 2


@pytest.mark.integration
def test_train_bad_input_exits_2_and_writes_nothing(tmp_path: Path) -> None:
    cases = [
        (["--model", "gail", "--scenario", str(tmp_path / "missing"), "--out", str(tmp_path / "r1")], "manifest.json"),
        (["--model", "gail", "--scenario", str(SCN), "--steps", "0", "--out", str(tmp_path / "r2")], "--steps"),
        (["--resume", str(tmp_path / "nothing")], "config.json"),
        (["--model", "gail", "--out", str(tmp_path / "r3")], "--scenario"),
        (["--model", "gail", "--scenario", str(SCN), "--max-epochs", "5", "--out", str(tmp_path / "r4")],
         "--max-epochs is for bc"),
        (["--model", "bc", "--scenario", str(SCN), "--max-epochs", "0", "--out", str(tmp_path / "r5")],
         "--max-epochs 0"),
    ]
    for args, says in cases:
        proc = cli_in_process("train", *args)
        assert proc.returncode == 2 and says in proc.stderr and "Traceback" not in proc.stderr, proc.stderr
        assert len(proc.stderr.strip().splitlines()) == 1
    assert not any((tmp_path / r).exists() for r in ("r1", "r2", "r3", "r4", "r5"))


@pytest.mark.integration
def test_shail_resumes_from_its_checkpoint(tmp_path: Path) -> None:
    from shail_sumo.training.checkpoints import checkpoint_state
    from shail_sumo.training.expert_data import expert_data
    from shail_sumo.training.hail import HAILConfig, train_hail

    cfg = HAILConfig(safe=True, family="smooth", total_steps=3000, n_envs=2, n_steps=32, batch_size=64, n_epochs=1,
                     checkpoint_every=1, seed=2)
    half = HAILConfig(**{**cfg.__dict__, "total_steps": 1200})
    run = tmp_path / "shail"
    _, _, first = train_hail(str(SCN), expert_data(SCN, 0), half, run)
    state = checkpoint_state(run)
    assert state["steps"] == first >= 1200
    _, _, done = train_hail(str(SCN), expert_data(SCN, 0), cfg, run, resume=True)
    after = checkpoint_state(run)
    assert done >= 3000 and after["steps"] == done and after["rollouts"] > state["rollouts"]


def test_worker_options_are_checked_with_the_budget() -> None:
    from shail_sumo.commands import TrainBudget, command_parser, gail_config, hail_config

    args = command_parser("train").parse_args(["--model", "shail", "--envs", "3", "--checkpoint-every", "7"])
    TrainBudget.from_args(args)
    cfg = hail_config(args)
    assert (cfg.n_envs, cfg.checkpoint_every) == (3, 7)
    default = gail_config(command_parser("train").parse_args(["--model", "gail"]))
    assert (default.n_envs, default.checkpoint_every) == (8, 5)
    with pytest.raises(InputError, match="--envs 0: give a positive number"):
        TrainBudget("gail", envs=0)
    with pytest.raises(InputError, match="--checkpoint-every -1"):
        TrainBudget("hail", checkpoint_every=-1)
    with pytest.raises(InputError, match="--envs is for gail, hail and shail"):
        TrainBudget("bc", envs=2)
