"""HAIL/SHAIL training: semi-MDP returns, masks in the rollout buffer, determinism, evaluation."""

from __future__ import annotations

import csv
import json
from pathlib import Path

import numpy as np
import pytest

from shail_sumo.errors import ConfigError
from shail_sumo.paths import SYNTHETIC_SCENARIO
from shail_sumo.training.expert_data import generate_expert_data
from shail_sumo.training.hail import HAILConfig, discounted_option_rewards, train_hail

TINY = dict(total_steps=600, n_envs=2, n_steps=16, batch_size=16, n_epochs=2, disc_updates=3)


@pytest.fixture(scope="session")
def expert():
    return generate_expert_data(SYNTHETIC_SCENARIO, 0, max_egos=8)


def test_discounted_option_rewards_known_answer() -> None:
    r = np.array([1.0, 2.0, 3.0, 4.0, 5.0, 6.0])
    got = discounted_option_rewards(r, np.array([2, 3, 1]), 0.5)
    assert np.allclose(got, [1 + 0.5 * 2, 3 + 0.5 * 4 + 0.25 * 5, 6])


def test_semi_mdp_buffer_discounts_each_transition_by_its_duration() -> None:
    import gymnasium as gym
    import torch

    from shail_sumo.training.hail import _semi_mdp_buffer_class

    buf = _semi_mdp_buffer_class()(3, gym.spaces.Box(-1, 1, (1,)), gym.spaces.Discrete(2), "cpu", gae_lambda=1.0,
                                   gamma=0.9, n_envs=1)
    for k in range(3):
        buf.add(np.zeros((1, 1)), np.zeros((1, 1)), np.array([1.0]), np.array([k == 0]), torch.zeros(1),
                torch.zeros(1), action_masks=np.ones((1, 2)))
    buf.discounts[:, 0] = [0.5, 0.25, 0.9]
    buf.compute_returns_and_advantage(torch.tensor([10.0]), np.array([False]))
    # lambda 1, values 0: returns are the discounted sums with per-transition discounts
    assert np.allclose(buf.returns[:, 0], [1 + 0.5 * (1 + 0.25 * (1 + 0.9 * 10)), 1 + 0.25 * (1 + 0.9 * 10),
                                           1 + 0.9 * 10])


@pytest.mark.integration
def test_tiny_shail_run_stores_the_masks_it_used(tmp_path: Path, expert, monkeypatch) -> None:
    """The rollout buffer holds, per decision, the mask MaskablePPO sampled under; a wide margin
    makes the synthetic scene's masks bite."""
    from stable_baselines3.common.callbacks import BaseCallback

    from shail_sumo.features.option_safety import PredictorConfig
    from shail_sumo.training import hail

    monkeypatch.setitem(hail.PREDICTORS, "fixed", PredictorConfig(margin=5.0))
    used: list[np.ndarray] = []
    chosen: list[np.ndarray] = []
    last: dict[str, np.ndarray] = {}

    class Record(BaseCallback):  # the masks and options of the last complete rollout
        def _on_rollout_start(self) -> None:
            used.clear()
            chosen.clear()

        def _on_step(self) -> bool:
            used.append(self.locals["action_masks"].copy())
            chosen.append(self.locals["actions"].copy())
            return True

        def _on_rollout_end(self) -> None:
            last.update(masks=np.stack(used), actions=np.stack(chosen))

    calls: list[tuple[int, int]] = []
    model, disc, done = train_hail(str(SYNTHETIC_SCENARIO), expert, HAILConfig(seed=2, **TINY), tmp_path,
                                   progress=lambda n, t: calls.append((n, t)), callback=Record())
    buf = model.rollout_buffer
    masks = last["masks"]
    # SB3 flattens the buffer (env-major) for training
    assert np.array_equal(buf.action_masks, masks.swapaxes(0, 1).reshape(-1, masks.shape[-1]).astype(np.float32))
    assert (~masks).any() and masks[..., 1:].any() and masks[..., 0].all()  # some masked, HardBrake never
    acts = last["actions"].reshape(masks.shape[:2])
    assert np.take_along_axis(masks, acts[..., None], 2).all()  # only safe options were chosen
    assert done >= TINY["total_steps"] and calls[-1] == (TINY["total_steps"], TINY["total_steps"])
    assert (tmp_path / "policy.zip").is_file() and (tmp_path / "discriminator.pt").is_file()
    assert np.all(buf.discounts <= 0.99 ** 1 + 1e-6) and np.any(buf.discounts > 0.99 ** 5 - 1e-6)


@pytest.mark.integration
def test_two_shail_runs_with_one_seed_give_identical_weights(tmp_path: Path, expert) -> None:
    import torch

    params = []
    for name in ("a", "b"):
        model, disc, _ = train_hail(str(SYNTHETIC_SCENARIO), expert, HAILConfig(seed=3, **TINY), tmp_path / name)
        params.append([p.detach().clone() for p in model.policy.parameters()] +
                      [p.detach().clone() for p in disc.net.parameters()])
    assert all(torch.equal(p, q) for p, q in zip(*params))
    model, _, _ = train_hail(str(SYNTHETIC_SCENARIO), expert, HAILConfig(seed=4, **TINY), tmp_path / "c")
    assert not all(torch.equal(p, q) for p, q in zip(model.policy.parameters(), params[0]))


def test_hail_config_errors() -> None:
    with pytest.raises(ConfigError, match="predictor"):
        HAILConfig(predictor="psychic")
    with pytest.raises(ConfigError, match="family"):
        HAILConfig(family="jerky")
    with pytest.raises(ConfigError, match="n_envs"):
        HAILConfig(n_envs=0)
    assert HAILConfig(safe=False).model == "hail" and HAILConfig().predictor_config() is not None
    assert HAILConfig(safe=False).env_kwargs()["predictor"] is None


@pytest.mark.integration
def test_cli_trains_and_evaluates_hail_and_shail(tmp_path: Path) -> None:
    """``train --model hail|shail`` writes a run whose config names its options; ``evaluate --run``
    drives it through the same protocol (low-level episodes, metrics) and logs its decisions."""
    from shail_sumo.cli import main

    for model, family in (("shail", "smooth"), ("hail", "constant")):
        run = tmp_path / model
        assert main(["train", "--model", model, "--options", family, "--steps", "300", "--scenario",
                     str(SYNTHETIC_SCENARIO), "--seed", "1", "--envs", "2", "--out", str(run)]) == 0
        cfg = json.loads((run / "config.json").read_text())
        assert cfg["hail"]["n_envs"] == 2
        assert cfg["model"] == model and cfg["options_env"]["options"]["family"] == family
        assert cfg["options_env"]["early_termination"] == (model == "shail") and cfg["low_level_steps"] >= 300
        out = tmp_path / f"eval_{model}"
        assert main(["evaluate", "--run", str(run), "--scenario", str(SYNTHETIC_SCENARIO), "--max-egos", "3",
                     "--out", str(out)]) == 0
        summary = json.loads((out / "summary.json").read_text())
        assert summary["n_episodes"] == 3
        again = tmp_path / f"eval_{model}_again"  # deterministic: masked argmax, no plan noise
        assert main(["evaluate", "--run", str(run), "--scenario", str(SYNTHETIC_SCENARIO), "--max-egos", "3",
                     "--out", str(again)]) == 0
        for name in ("summary.json", "episodes.csv", "decisions.csv"):
            assert (out / name).read_bytes() == (again / name).read_bytes()
        with (out / "decisions.csv").open() as fh:
            rows = list(csv.DictReader(fh))
        assert rows and all(len(r["mask"]) == 7 and r["mask"][0] == "1" for r in rows)
        assert sum(int(r["duration"]) for r in rows) == sum(1 for _ in open(out / "episodes.csv")) - 1 - 3
        if model == "hail":
            assert all(r["mask"] == "1111111" and r["aborted"] == "0" for r in rows)
    from shail_sumo.evaluation.table import collect, render

    md = render(collect([tmp_path / "eval_shail", tmp_path / "eval_hail"]))
    # 300-step runs: their rows name the budget (the tables' rows are 1 M steps)
    assert md.index("| A | HAIL (constant, 300) |") < md.index("| A | SHAIL (smooth, 300) |")
    png = tmp_path / "safety.png"
    assert main(["safety-figure", str(tmp_path / "eval_shail"), "--scenario", str(SYNTHETIC_SCENARIO),
                 "--out", str(png)]) == 0
    assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    assert main(["safety-figure", str(tmp_path / "eval_shail"), "--scenario", str(SYNTHETIC_SCENARIO), "--ego",
                 "99999", "--out", str(png)]) == 2


def test_options_labels_name_the_variant() -> None:
    from shail_sumo.evaluation.evaluate import options_label

    def cfg(model, family, predictor, et):
        return {"model": model, "options_env": {"options": {"family": family}, "predictor": predictor,
                                                "early_termination": et}}

    assert options_label(cfg("hail", "constant", None, False)) == "hail-constant"
    assert options_label(cfg("shail", "smooth", "fixed", True)) == "shail-smooth"
    assert options_label(cfg("shail", "constant", "no_tail", True)) == "shail-constant-no_tail"
    assert options_label(cfg("shail", "constant", "fixed", False)) == "shail-constant-no_early_termination"
    grid = cfg("shail", "smooth", "fixed", True)
    grid["options_env"]["options"]["speeds"] = [float(v) for v in range(11)]
    assert options_label(grid) == "shail-smooth-11speeds"
    grid["options_env"]["options"]["speeds"] = [0.0, 1.0, 2.0, 4.0, 6.0, 8.0, 10.0]
    assert options_label(grid) == "shail-smooth"
    grid["hail"] = {"total_steps": 2_000_000}  # a budget other than the tables' 1 M names its row
    assert options_label(grid) == "shail-smooth-2M"
    grid["hail"] = {"total_steps": 30_000}
    assert options_label(grid) == "shail-smooth-30k"
    grid["hail"] = {"total_steps": 1_000_000}
    assert options_label(grid) == "shail-smooth"


def test_run_configs_build_their_options_env() -> None:
    """The ablations' variants reach the options env a run (or its evaluation) builds."""
    import sys

    sys.path.insert(0, str(Path(__file__).parent))
    from test_options import LineEnv

    from shail_sumo.features.option_safety import PredictorConfig
    from shail_sumo.training.hail import make_options_env

    for kwargs, safety, et in (({}, PredictorConfig(), True),
                               ({"predictor": "reference"}, PredictorConfig.reference(), True),
                               ({"predictor": "no_tail"}, PredictorConfig(tail=False), True),
                               ({"early_termination": False}, PredictorConfig(), False),
                               ({"safe": False}, None, False)):
        cfg = HAILConfig(family="smooth", **kwargs)
        env = make_options_env(LineEnv(), **cfg.env_kwargs())
        assert env.safety == safety and env.early_termination == et and env.options.family == "smooth"
        assert env.options == cfg.option_set() and not env.end_is_truncation  # training sets it, evaluation not
