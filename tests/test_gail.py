"""A tiny GAIL run: the discriminator learns to tell expert from generator, the run saves and evaluates."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from shail_sumo.errors import ConfigError
from shail_sumo.paths import SYNTHETIC_SCENARIO
from shail_sumo.training.expert_data import generate_expert_data
from shail_sumo.training.gail import Discriminator, GAILConfig, train_gail


@pytest.mark.integration
def test_discriminator_separates_expert_from_other_actions() -> None:
    rng = np.random.default_rng(0)
    obs = rng.uniform(0, 1, (3000, 27)).astype(np.float32)
    from shail_sumo.training.expert_data import ExpertData

    act = (0.5 * obs[:, :1] - 0.2).astype(np.float32)
    n = len(obs)
    expert = ExpertData(obs, act, np.arange(n), np.zeros(n, np.int32), np.array([0, n]), np.array([0]),
                        np.array([False]), np.zeros(n, np.int64))
    disc = Discriminator(27, GAILConfig(disc_updates=200), expert, seed=0)
    gen_act = rng.uniform(-1, 1, (n, 1)).astype(np.float32)
    first = disc.update(obs, gen_act)
    for _ in range(5):
        last = disc.update(obs, gen_act)
    assert last["disc_loss"] < first["disc_loss"] and last["disc_accuracy"] > 0.8
    # the reward favours expert-like actions
    assert disc.reward(obs[:200], act[:200]).mean() > disc.reward(obs[:200], gen_act[:200]).mean()


@pytest.mark.integration
def test_tiny_gail_run(tmp_path: Path) -> None:
    expert = generate_expert_data(SYNTHETIC_SCENARIO, 0, max_egos=10)
    cfg = GAILConfig(total_steps=512, n_envs=2, n_steps=128, batch_size=64, n_epochs=2, disc_updates=5, seed=1)
    calls: list[tuple[int, int]] = []
    model, disc = train_gail(str(SYNTHETIC_SCENARIO), expert, cfg, tmp_path, progress=lambda n, t: calls.append((n, t)))
    assert calls == [(256, 512), (512, 512)]  # one progress report per 2 x 128-step rollout
    assert (tmp_path / "policy.zip").is_file() and (tmp_path / "discriminator.pt").is_file()
    events = list((tmp_path / "tensorboard").rglob("events.out.tfevents*"))
    assert events
    from tensorboard.backend.event_processing.event_accumulator import EventAccumulator

    acc = EventAccumulator(str(events[0]))
    acc.Reload()
    first = [e.value for e in acc.Scalars("gail/disc_loss_first")]
    last = [e.value for e in acc.Scalars("gail/disc_loss")]
    assert len(first) == len(last) >= 1
    assert all(b < a for a, b in zip(first, last))  # every update improves the discriminator on its rollout
    a, _ = model.predict(expert.obs[:5], deterministic=True)
    assert a.shape == (5, 1)


def test_gail_config_errors() -> None:
    with pytest.raises(ConfigError, match="n_envs"):
        GAILConfig(n_envs=0)
    with pytest.raises(ConfigError, match="recordings"):
        GAILConfig(recordings=())


@pytest.mark.integration
def test_gail_same_seed_same_policy(tmp_path: Path) -> None:
    """Two runs with one seed give bit-identical generator and discriminator weights."""
    import torch

    expert = generate_expert_data(SYNTHETIC_SCENARIO, 0, max_egos=6)
    cfg = GAILConfig(total_steps=256, n_envs=2, n_steps=64, batch_size=64, n_epochs=2, disc_updates=3, seed=3)
    params = []
    for name in ("a", "b"):
        model, disc = train_gail(str(SYNTHETIC_SCENARIO), expert, cfg, tmp_path / name)
        params.append([p.detach().clone() for p in model.policy.parameters()] +
                      [p.detach().clone() for p in disc.net.parameters()])
    assert all(torch.equal(p, q) for p, q in zip(*params))
    other = GAILConfig(total_steps=256, n_envs=2, n_steps=64, batch_size=64, n_epochs=2, disc_updates=3, seed=4)
    model, _ = train_gail(str(SYNTHETIC_SCENARIO), expert, other, tmp_path / "c")
    assert not all(torch.equal(p, q) for p, q in zip(model.policy.parameters(), params[0]))


def test_training_logs_the_share_of_episodes_without_a_collision() -> None:
    from shail_sumo.training.gail import count_episode_ends, log_episode_ends

    ends = {"episodes": 0, "collision_free": 0}
    count_episode_ends({"dones": [False, True], "infos": [{"ego_collision": True}, {"ego_collision": False}]}, ends)
    count_episode_ends({"dones": [True, True], "infos": [{"ego_collision": True}, {}]}, ends)
    count_episode_ends({}, ends)  # a callback without rollout locals counts nothing
    assert ends == {"episodes": 3, "collision_free": 2}
    logged: dict[str, float] = {}

    class Logger:
        def record(self, key: str, value: float) -> None:
            logged[key] = value

    log_episode_ends(Logger(), ends)
    assert logged == {"train/collision_free": 2 / 3, "train/episodes": 3}
    assert ends == {"episodes": 0, "collision_free": 0}
    logged.clear()
    log_episode_ends(Logger(), ends)  # no episode ended in a rollout: no share, a count of 0
    assert logged == {"train/episodes": 0}
