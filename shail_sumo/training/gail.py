"""GAIL: a discriminator over (observation, action) and a PPO generator from Stable-Baselines3.

* Discriminator D(s, a) = P(pair is expert), an MLP on the concatenated observation and normalised
  action, trained with binary cross-entropy on policy pairs of the last rollout against expert
  pairs **drawn at random** from the whole demonstration set every update (the reference took the
  first n after a deterministic roll, so most of B's expert data was never seen, B8).
* Reward: r = -log(1 - D(s, a)) (= -log D_gen, the reference's form; always > 0), computed for each
  environment step with the current discriminator by a VecEnv wrapper.
* Generator: SB3 PPO (MLP 40-40 tanh like the reference's policy, separate value net) on
  ``SubprocVecEnv`` workers (libsumo runs one simulation per process), in the reactive world unless
  ``reactive=False`` (pure replay, or with ``sumo_traffic`` SUMO-driven traffic).
* Logs to TensorBoard (SB3's logger plus ``gail/*`` discriminator scalars).
"""

from __future__ import annotations

import json
from dataclasses import asdict, dataclass, field
from pathlib import Path
from typing import Callable, Sequence

import numpy as np

from shail_sumo.checks import check_int, check_number
from shail_sumo.errors import ConfigError
from shail_sumo.sim.cosim_types import CoSimConfig
from shail_sumo.training.expert_data import ExpertData


@dataclass(frozen=True)
class GAILConfig:
    """GAIL hyperparameters (defaults: the reference's where they carry over)."""

    total_steps: int = 1_000_000
    # 8 SubprocVecEnv workers x 256 steps = one 2048-sample rollout. On two cores 8 workers collect
    # 1.8x faster than 2 (1802 vs 1012 samples/s, benchmarks/training_time.py --collection 2,8):
    # the main process and the pipes wait less per sample.
    n_envs: int = 8
    n_steps: int = 256  # per env per rollout
    batch_size: int = 256
    n_epochs: int = 10
    learning_rate: float = 3e-4
    gamma: float = 0.99
    gae_lambda: float = 0.9
    clip_range: float = 0.2
    ent_coef: float = 0.0
    hidden: int = 40
    disc_hidden: int = 64
    disc_lr: float = 1e-3
    disc_weight_decay: float = 1e-4
    disc_updates: int = 10
    disc_batch: int = 512
    time_limit_s: float = 20.0  # training episodes are cut at 20 s, as the reference's 200-step rollouts
    seed: int = 0
    recordings: tuple[int, ...] = field(default=(0,))
    reactive: bool = True  # the traffic: the reactive world (True) or pure replay
    checkpoint_every: int = 5  # rollouts between checkpoints (RUN/checkpoint; train --resume RUN)
    #: SUMO drives the other vehicles (``--traffic sumo``; with ``reactive=False``), at
    #: ``traffic_scale`` times the recorded demand
    sumo_traffic: bool = False
    traffic_scale: float = 1.0

    def __post_init__(self) -> None:
        check_adversarial_config(self)
        check_int("GAILConfig", "checkpoint_every", self.checkpoint_every, minimum=1)


def check_adversarial_config(cfg) -> None:
    """The checks GAIL's and HAIL's configs share (their PPO, discriminator and run fields)."""
    owner = type(cfg).__name__
    for name in ("total_steps", "n_envs", "n_steps", "batch_size", "n_epochs", "disc_updates", "disc_batch",
                 "hidden", "disc_hidden"):
        check_int(owner, name, getattr(cfg, name))
    for name in ("learning_rate", "disc_lr", "time_limit_s"):
        check_number(owner, name, getattr(cfg, name), minimum=0.0)
    if not 0 < cfg.gamma <= 1 or not 0 < cfg.gae_lambda <= 1:
        raise ConfigError(f"{owner} gamma={cfg.gamma}, gae_lambda={cfg.gae_lambda} must lie in (0, 1]")
    if not cfg.recordings:
        raise ConfigError(f"{owner}.recordings is empty; give the training recordings, e.g. (0,)")
    traffic_cosim(cfg)  # the traffic settings are checked where they are defined


def traffic_cosim(cfg) -> CoSimConfig:
    """The co-simulation's traffic settings of a GAIL or HAIL config (:class:`CoSimConfig` checks them)."""
    return CoSimConfig(reactive=cfg.reactive, sumo_traffic=cfg.sumo_traffic, traffic_scale=cfg.traffic_scale)


def make_discriminator(obs_dim: int, hidden: int):
    import torch.nn as nn

    return nn.Sequential(nn.Linear(obs_dim + 1, hidden), nn.Tanh(), nn.Linear(hidden, hidden), nn.Tanh(),
                         nn.Linear(hidden, 1))


class Discriminator:
    """D(s, a) with its optimiser; ``reward`` and ``update`` work on numpy arrays."""

    def __init__(self, obs_dim: int, cfg: GAILConfig, expert: ExpertData, seed: int) -> None:
        import torch

        torch.manual_seed(seed)
        self.net = make_discriminator(obs_dim, cfg.disc_hidden)
        self.opt = torch.optim.Adam(self.net.parameters(), lr=cfg.disc_lr, weight_decay=cfg.disc_weight_decay)
        self.cfg = cfg
        self.expert_obs = torch.as_tensor(expert.obs)
        self.expert_act = torch.as_tensor(expert.act)
        self.rng = np.random.default_rng(seed)

    def logits(self, obs, act):
        import torch

        return self.net(torch.cat([obs, act], dim=1)).squeeze(1)

    def reward(self, obs: np.ndarray, act: np.ndarray) -> np.ndarray:
        """-log(1 - D(s, a)) = softplus(logit)."""
        import torch

        with torch.no_grad():
            z = self.logits(torch.as_tensor(obs, dtype=torch.float32),
                            torch.as_tensor(np.clip(act, -1, 1), dtype=torch.float32).reshape(-1, 1))
            return torch.nn.functional.softplus(z).numpy()

    def update(self, gen_obs: np.ndarray, gen_act: np.ndarray) -> dict[str, float]:
        """Some BCE steps: expert pairs (label 1, drawn at random) against the rollout's pairs (0)."""
        import torch
        import torch.nn.functional as F

        g_obs = torch.as_tensor(gen_obs, dtype=torch.float32)
        g_act = torch.as_tensor(np.clip(gen_act, -1, 1), dtype=torch.float32).reshape(-1, 1)
        stats: dict[str, float] = {}
        first = None
        for _ in range(self.cfg.disc_updates):
            n = min(self.cfg.disc_batch, len(g_obs))
            gi = torch.as_tensor(self.rng.integers(0, len(g_obs), n))
            ei = torch.as_tensor(self.rng.integers(0, len(self.expert_obs), n))
            ze = self.logits(self.expert_obs[ei], self.expert_act[ei])
            zg = self.logits(g_obs[gi], g_act[gi])
            loss = F.binary_cross_entropy_with_logits(ze, torch.ones_like(ze)) + \
                F.binary_cross_entropy_with_logits(zg, torch.zeros_like(zg))
            self.opt.zero_grad()
            loss.backward()
            self.opt.step()
            with torch.no_grad():
                acc = 0.5 * ((ze > 0).float().mean() + (zg < 0).float().mean())
            first = float(loss.detach()) if first is None else first
            stats = {"disc_loss": float(loss.detach()), "disc_loss_first": first, "disc_accuracy": float(acc)}
        return stats


def _reward_wrapper(venv, disc: Discriminator):
    from stable_baselines3.common.vec_env import VecEnvWrapper

    class GAILReward(VecEnvWrapper):
        """Replaces the env reward with the discriminator's (the env reward stays in ``info``)."""

        def __init__(self, venv):
            super().__init__(venv)
            self.last_infos: list = [None] * venv.num_envs  # per worker, the last step info it returned

        def reset(self):
            self._obs = self.venv.reset()
            return self._obs

        def step_async(self, actions):
            self._act = np.asarray(actions)
            self.venv.step_async(actions)

        def step_wait(self):
            obs, rew, done, infos = self.venv.step_wait()
            r = disc.reward(self._obs, self._act).astype(np.float32)
            for i, info in enumerate(infos):
                info["env_reward"] = float(rew[i])
                self.last_infos[i] = info
            self._obs = obs
            return obs, r, done, infos

    return GAILReward(venv)


def train_gail(scenario: str | Sequence[str], expert: ExpertData, cfg: GAILConfig, run_dir: Path,
               progress: Callable[[int, int], None] | None = None, resume: bool = False):
    """Train on ``scenario`` (or several scenes, one per worker: :mod:`shail_sumo.training.vec`);
    writes ``policy.zip`` and ``discriminator.pt`` into ``run_dir``, and a checkpoint
    (:mod:`~shail_sumo.training.checkpoints`) every ``cfg.checkpoint_every`` rollouts. ``resume``:
    continue from ``run_dir``'s checkpoint to ``cfg.total_steps``. ``progress(steps_done,
    total_steps)`` is called after every rollout. A worker whose SUMO dies stops the run with a
    :class:`~shail_sumo.training.checkpoints.WorkerCrashError` after a checkpoint is saved."""
    import torch
    from stable_baselines3 import PPO
    from stable_baselines3.common.callbacks import BaseCallback

    from shail_sumo.training import checkpoints as ck
    from shail_sumo.training.vec import scenario_list, training_venv

    run_dir, state = ck.start_run(run_dir, resume)
    venv = training_venv(scenario_list(scenario), cfg.recordings, cfg.n_envs,
                         cfg.seed + (state["rollouts"] if state else 0), cfg.time_limit_s, cosim=traffic_cosim(cfg))
    disc = Discriminator(venv.observation_space.shape[0], cfg, expert, cfg.seed)
    env = _reward_wrapper(venv, disc)
    at = {"steps": state["steps"] if state else 0, "rollouts": state["rollouts"] if state else 0}
    ends = {"episodes": 0, "collision_free": 0}

    class DiscriminatorUpdate(BaseCallback):
        def _on_step(self) -> bool:
            count_episode_ends(self.locals, ends)
            return True

        def _on_rollout_start(self) -> None:  # the previous rollout's PPO update is done: a consistent state
            if self.model.num_timesteps > at["steps"]:
                at["steps"], at["rollouts"] = int(self.model.num_timesteps), at["rollouts"] + 1
                if at["rollouts"] % cfg.checkpoint_every == 0:
                    ck.save_checkpoint(run_dir, self.model, disc, at["steps"], at["rollouts"])

        def _on_rollout_end(self) -> None:
            buf = self.model.rollout_buffer
            obs = buf.observations.reshape(-1, buf.observations.shape[-1])
            act = buf.actions.reshape(-1, 1)
            for k, v in disc.update(obs, act).items():
                self.logger.record(f"gail/{k}", v)
            self.logger.record("gail/mean_reward", float(buf.rewards.mean()))
            log_episode_ends(self.logger, ends)
            if progress is not None:
                progress(min(int(self.num_timesteps), cfg.total_steps), cfg.total_steps)

    torch.set_num_threads(1)
    if state:
        model = ck.load_model(PPO, run_dir, env, disc)
    else:
        model = PPO("MlpPolicy", env, n_steps=cfg.n_steps, batch_size=cfg.batch_size, n_epochs=cfg.n_epochs,
                    learning_rate=cfg.learning_rate, gamma=cfg.gamma, gae_lambda=cfg.gae_lambda,
                    clip_range=cfg.clip_range, ent_coef=cfg.ent_coef, seed=cfg.seed, device="cpu",
                    tensorboard_log=str(run_dir / "tensorboard"),
                    policy_kwargs={"net_arch": {"pi": [cfg.hidden, cfg.hidden], "vf": [50, 50]},
                                   "activation_fn": torch.nn.Tanh})
    try:
        if at["steps"] < cfg.total_steps:
            model.learn(total_timesteps=cfg.total_steps - at["steps"], callback=DiscriminatorUpdate(),
                        reset_num_timesteps=state is None)
    except ck.PIPE_ERRORS as exc:  # a worker's pipe broke: which one died, and where
        model.num_timesteps = at["steps"]  # the state of the last completed rollout, unchanged since
        ck.stop_on_dead_worker(env, model, disc, run_dir, at["steps"], at["rollouts"], exc)
    finally:
        ck.close_quietly(env)
    last = int(model.num_timesteps) > at["steps"]  # the last rollout has no rollout start after it to count it
    ck.finish_run(run_dir, model, disc, max(at["steps"], int(model.num_timesteps)), at["rollouts"] + last)
    return model, disc


def save_run_config(run_dir: Path, experiment: str, scenario: str | list[str], cfg: GAILConfig) -> None:
    d = asdict(cfg)
    d["recordings"] = list(cfg.recordings)
    (Path(run_dir) / "config.json").write_text(json.dumps(
        {"model": "gail", "experiment": experiment, "train_recordings": list(cfg.recordings), "scenario": scenario,
         "gail": d}, indent=1) + "\n")


def gail_agent(model):
    """(env, observation, info) -> deterministic normalised action of a trained PPO generator."""

    def act(env, obs: np.ndarray, info: dict) -> float:
        a, _ = model.predict(obs, deterministic=True)
        return float(np.clip(np.asarray(a).reshape(-1)[0], -1.0, 1.0))

    return act


def count_episode_ends(local_vars: dict, ends: dict[str, int]) -> None:
    """Count the training episodes that ended at this step, and those that ended without the ego in a
    collision (SB3's rollout locals ``dones`` and ``infos``)."""
    dones, infos = local_vars.get("dones"), local_vars.get("infos")
    if dones is None or infos is None:
        return
    for done, info in zip(dones, infos):
        if done:
            ends["episodes"] += 1
            ends["collision_free"] += not info.get("ego_collision", False)


def log_episode_ends(logger, ends: dict[str, int]) -> None:
    """``train/collision_free``: the share of the rollout's finished training episodes without an ego
    collision (training episodes are cut at 20 s, so it is not the evaluation's success), and
    ``train/episodes``; then reset the counts."""
    if ends["episodes"]:
        logger.record("train/collision_free", ends["collision_free"] / ends["episodes"])
    logger.record("train/episodes", ends["episodes"])
    ends.update(episodes=0, collision_free=0)

