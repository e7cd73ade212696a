"""HAIL and SHAIL: hierarchical adversarial imitation over options, with (SHAIL) the safety layer.

* Low level: :class:`~shail_sumo.envs.options_env.ShailOptionsEnv` over ``ShailSumo-v0``
  (reactive traffic on); each high-level step runs one option of an
  :class:`~shail_sumo.features.options.OptionSet` and reports the low-level (observation, action)
  pairs it executed.
* Discriminator: GAIL's (:class:`shail_sumo.training.gail.Discriminator`) on those low-level pairs
  against expert pairs drawn at random from the whole demonstration set (B8 fixed), one update per
  rollout; low-level reward r = -log(1 - D(s, a)).
* High-level reward: r~(h, o) = sum_t gamma^t r(s_t, a_t) over the option's executed steps (the
  paper's equation; the reference's undiscounted sum is B13). Between decisions the returns and
  advantages discount by gamma^(low-level steps taken) (semi-MDP: :class:`SemiMDPRolloutBuffer`);
  the GAE lambda acts per decision. SB3's bootstrap of time-limit truncations uses the model's
  gamma, set to gamma^(nominal option length), exact for options that ran to their end.
* Generator: sb3-contrib ``MaskablePPO`` on ``SubprocVecEnv`` workers; SHAIL's masks (p_safe) come
  from the options env, are applied to sampling and to PPO's log-probabilities, and are stored in
  the rollout buffer. HAIL: the same options without mask and without early termination.
* Reaching the end of the recorded path is a truncation for learning (``end_is_truncation``): the
  discriminator's reward is always > 0, so an absorbing end would pay the learner to never arrive.
* ``total_steps`` counts low-level steps (as GAIL's budget); the run stops at the first rollout
  boundary past it (``learn`` is called once per rollout, continuing its step count). TensorBoard logs as GAIL's plus ``options/*`` (mask and abort rates).
"""

from __future__ import annotations

import json
from dataclasses import asdict, dataclass, field
from pathlib import Path
from typing import Callable, Sequence

import numpy as np

from shail_sumo.checks import check_int, check_number
from shail_sumo.errors import ConfigError
from shail_sumo.features.option_safety import PredictorConfig
from shail_sumo.features.options import OptionSet
from shail_sumo.training.expert_data import ExpertData
from shail_sumo.training.gail import check_adversarial_config, count_episode_ends, log_episode_ends, traffic_cosim

#: the safety predictors a run can use (the ablations' variants included)
PREDICTORS = {
    "fixed": PredictorConfig(),
    "no_tail": PredictorConfig(tail=False),
    "reference": PredictorConfig.reference(),
}


@dataclass(frozen=True)
class HAILConfig:
    """HAIL/SHAIL hyperparameters. ``safe``: SHAIL (mask from ``predictor``; early termination
    unless ``early_termination=False``); else HAIL."""

    safe: bool = True
    predictor: str = "fixed"
    early_termination: bool = True
    family: str = "constant"
    speeds: tuple[float, ...] = (0.0, 1.0, 2.0, 4.0, 6.0, 8.0, 10.0)
    durations: tuple[float, ...] = (0.5,)
    total_steps: int = 1_000_000  # low-level env steps
    n_envs: int = 8
    n_steps: int = 64  # decisions per env per rollout (8 x 64 x ~5 = ~2,500 low-level steps)
    batch_size: int = 128
    n_epochs: int = 10
    learning_rate: float = 3e-4
    gamma: float = 0.99  # per low-level step
    gae_lambda: float = 0.9  # per decision
    clip_range: float = 0.2
    ent_coef: float = 0.0
    hidden: int = 40
    disc_hidden: int = 64
    disc_lr: float = 1e-3
    disc_weight_decay: float = 1e-4
    disc_updates: int = 10
    disc_batch: int = 512
    disc_action_noise: float = 0.0  # std of instance noise on generator actions (normalised; reference 0.1)
    time_limit_s: float = 20.0
    #: reaching the path's end is a truncation for learning (no absorbing state; ShailOptionsEnv)
    end_is_truncation: bool = True
    seed: int = 0
    recordings: tuple[int, ...] = field(default=(0,))
    checkpoint_every: int = 5  # rollouts between checkpoints (RUN/checkpoint; train --resume RUN)
    reactive: bool = True  # the traffic: the reactive world (True) or pure replay
    #: SUMO drives the other vehicles (``--traffic sumo``; with ``reactive=False``), at
    #: ``traffic_scale`` times the recorded demand
    sumo_traffic: bool = False
    traffic_scale: float = 1.0

    def __post_init__(self) -> None:
        check_adversarial_config(self)
        check_int("HAILConfig", "checkpoint_every", self.checkpoint_every, minimum=1)
        check_number("HAILConfig", "disc_action_noise", self.disc_action_noise, minimum=0.0, strict=False)
        if self.predictor not in PREDICTORS:
            raise ConfigError(f"HAILConfig.predictor={self.predictor!r} is unknown; use one of {', '.join(PREDICTORS)}")
        self.option_set()  # checks speeds, durations, family

    @property
    def model(self) -> str:
        return "shail" if self.safe else "hail"

    def option_set(self) -> OptionSet:
        return OptionSet(tuple(self.speeds), tuple(self.durations), self.family)

    def predictor_config(self) -> PredictorConfig | None:
        return PREDICTORS[self.predictor] if self.safe else None

    def env_kwargs(self) -> dict:
        """What :func:`make_options_env` takes for this run's options env."""
        return {"options": self.option_set().as_dict(),
                "predictor": self.predictor if self.safe else None,
                "early_termination": bool(self.safe and self.early_termination), "gamma": self.gamma}


def make_options_env(base, options: dict, predictor: str | None, early_termination: bool, gamma: float = 0.99,
                     step_infos: bool = True, end_is_truncation: bool = False):
    """The options env of a run (``HAILConfig.env_kwargs`` / a run's ``config.json``) over ``base``."""
    from shail_sumo.envs.options_env import ShailOptionsEnv

    return ShailOptionsEnv(base, OptionSet.from_dict(options), PREDICTORS[predictor] if predictor else None,
                           early_termination=early_termination, gamma=gamma, step_infos=step_infos,
                           end_is_truncation=end_is_truncation)


def _semi_mdp_buffer_class():
    from sb3_contrib.common.maskable.buffers import MaskableRolloutBuffer

    class SemiMDPRolloutBuffer(MaskableRolloutBuffer):
        """A maskable rollout buffer whose GAE discounts each transition by its own factor
        (``discounts[step, env]`` = gamma^(low-level steps of that option), written before each
        ``add`` by ``train_hail``'s ``OptionsCallback``)."""

        def reset(self) -> None:
            super().reset()
            self.discounts = np.full((self.buffer_size, self.n_envs), self.gamma, np.float32)

        def compute_returns_and_advantage(self, last_values, dones: np.ndarray) -> None:
            last_values = last_values.clone().cpu().numpy().flatten()
            last_gae = 0.0
            for step in reversed(range(self.buffer_size)):
                if step == self.buffer_size - 1:
                    next_non_terminal = 1.0 - dones.astype(np.float32)
                    next_values = last_values
                else:
                    next_non_terminal = 1.0 - self.episode_starts[step + 1]
                    next_values = self.values[step + 1]
                g = self.discounts[step]
                delta = self.rewards[step] + g * next_values * next_non_terminal - self.values[step]
                last_gae = delta + g * self.gae_lambda * next_non_terminal * last_gae
                self.advantages[step] = last_gae
            self.returns = self.advantages + self.values

    return SemiMDPRolloutBuffer


def discounted_option_rewards(ll_rewards: np.ndarray, durations: np.ndarray, gamma: float) -> np.ndarray:
    """r~ of each option: sum_t gamma^t r_t over its ``durations[i]`` consecutive entries of
    ``ll_rewards`` (the options' low-level rewards, concatenated in order)."""
    out = np.zeros(len(durations))
    start = 0
    for i, d in enumerate(np.asarray(durations, np.int64).tolist()):
        out[i] = float(np.dot(gamma ** np.arange(d), ll_rewards[start:start + d]))
        start += d
    return out


def _reward_wrapper(venv, disc, cfg: HAILConfig, rng: np.random.Generator):
    from stable_baselines3.common.vec_env import VecEnvWrapper

    class OptionRewards(VecEnvWrapper):
        """High-level rewards from the discriminator on each option's low-level pairs; keeps the
        rollout's pairs for the discriminator's update and the options' masks (served to
        MaskablePPO without another round trip to the workers)."""

        def __init__(self, venv):
            super().__init__(venv)
            self.pairs_obs: list[np.ndarray] = []
            self.pairs_act: list[np.ndarray] = []
            self.masks = np.ones((venv.num_envs, venv.action_space.n), bool)
            self.stats = {"decisions": 0, "aborted": 0, "overridden": 0, "masked": np.zeros(venv.action_space.n)}
            self.last_infos: list = [None] * venv.num_envs  # per worker, the last step info it returned

        def reset(self):
            obs = self.venv.reset()
            for i, info in enumerate(self.venv.reset_infos):
                self.masks[i] = info["action_mask"]
            return obs

        def env_method(self, method_name, *args, indices=None, **kwargs):
            if method_name == "action_masks" and indices is None and not args and not kwargs:
                return list(self.masks.copy())
            return self.venv.env_method(method_name, *args, indices=indices, **kwargs)

        def step_wait(self):
            obs, rew, dones, infos = self.venv.step_wait()
            ll_obs = [info["ll_obs"] for info in infos]
            ll_act = [info["ll_actions"] for info in infos]
            d = np.array([len(a) for a in ll_act], np.int64)
            o_cat, a_cat = np.concatenate(ll_obs), np.concatenate(ll_act)
            if cfg.disc_action_noise > 0:
                a_cat = a_cat + rng.normal(0.0, cfg.disc_action_noise, a_cat.shape).astype(np.float32)
            r_ll = disc.reward(o_cat, a_cat)
            r_hl = discounted_option_rewards(r_ll, d, cfg.gamma).astype(np.float32)
            self.pairs_obs.append(o_cat)
            self.pairs_act.append(a_cat)
            for i, info in enumerate(infos):
                info["env_reward"] = float(rew[i])
                self.last_infos[i] = info
                self.masks[i] = self.venv.reset_infos[i]["action_mask"] if dones[i] else info["action_mask"]
                self.stats["decisions"] += 1
                self.stats["aborted"] += bool(info["aborted"])
                self.stats["overridden"] += info["executed"] != info["option"]
                self.stats["masked"] += ~np.asarray(info["mask"], bool)
            self.last_durations = d
            return obs, r_hl, dones, infos

        def take_pairs(self) -> tuple[np.ndarray, np.ndarray]:
            o, a = np.concatenate(self.pairs_obs), np.concatenate(self.pairs_act)
            self.pairs_obs.clear()
            self.pairs_act.clear()
            return o, a

    return OptionRewards(venv)


def train_hail(scenario: str | Sequence[str], expert: ExpertData, cfg: HAILConfig, run_dir: Path,
               progress: Callable[[int, int], None] | None = None, callback=None, resume: bool = False):
    """Train HAIL (``cfg.safe`` False) or SHAIL on ``scenario`` (or several scenes, one per worker:
    :mod:`shail_sumo.training.vec`); writes ``policy.zip`` and ``discriminator.pt`` into
    ``run_dir``, and a checkpoint every ``cfg.checkpoint_every`` rollouts (``resume``: continue from
    it, as :func:`~shail_sumo.training.gail.train_gail`). ``progress(low_level_steps, total_steps)``
    after every rollout; ``callback``: an extra SB3 callback. A worker whose SUMO dies stops the run
    with a :class:`~shail_sumo.training.checkpoints.WorkerCrashError` after a checkpoint is saved.
    Returns (model, discriminator, low-level steps taken)."""
    import torch
    from sb3_contrib import MaskablePPO
    from stable_baselines3.common.callbacks import BaseCallback, CallbackList

    from shail_sumo.training import checkpoints as ck
    from shail_sumo.training.vec import scenario_list, training_venv
    from shail_sumo.training.gail import Discriminator

    run_dir, state = ck.start_run(run_dir, resume)
    opt_kwargs = {**cfg.env_kwargs(), "step_infos": False, "end_is_truncation": cfg.end_is_truncation}
    venv = training_venv(scenario_list(scenario), cfg.recordings, cfg.n_envs,
                         cfg.seed + (state["rollouts"] if state else 0), cfg.time_limit_s,
                         wrapper_class=make_options_env, wrapper_kwargs=opt_kwargs, cosim=traffic_cosim(cfg))
    disc = Discriminator(venv.observation_space.shape[0], cfg, expert, cfg.seed)
    env = _reward_wrapper(venv, disc, cfg, np.random.default_rng(cfg.seed + 7919))
    options = cfg.option_set()
    nominal = int(round(min(options.durations) / 0.1))
    ll_steps = [state["steps"] if state else 0]
    rollouts = state["rollouts"] if state else 0
    ends = {"episodes": 0, "collision_free": 0}

    class OptionsCallback(BaseCallback):
        """Before each ``add``: the transition's discount gamma^duration; at a rollout's end: the
        discriminator's update, logs and progress."""

        def _on_step(self) -> bool:
            count_episode_ends(self.locals, ends)
            d = env.last_durations
            ll_steps[0] += int(d.sum())
            buf = self.model.rollout_buffer
            buf.discounts[buf.pos] = cfg.gamma ** d
            return True

        def _on_rollout_end(self) -> None:
            obs, act = env.take_pairs()
            for k, v in disc.update(obs, act).items():
                self.logger.record(f"gail/{k}", v)
            self.logger.record("gail/mean_reward", float(self.model.rollout_buffer.rewards.mean()))
            st = env.stats
            n = max(st["decisions"], 1)
            self.logger.record("options/abort_rate", st["aborted"] / n)
            self.logger.record("options/override_rate", st["overridden"] / n)
            self.logger.record("options/mean_duration", len(obs) / max(self.model.rollout_buffer.buffer_size
                                                                        * cfg.n_envs, 1))
            for i, name in enumerate(options.names()):
                self.logger.record(f"options/masked_{name.split(' ')[0]}", float(st["masked"][i] / n))
            self.logger.record("options/low_level_steps", ll_steps[0])
            log_episode_ends(self.logger, ends)
            st.update(decisions=0, aborted=0, overridden=0, masked=np.zeros_like(st["masked"]))
            if progress is not None:
                progress(min(ll_steps[0], cfg.total_steps), cfg.total_steps)

    torch.set_num_threads(1)
    if state:
        model = ck.load_model(MaskablePPO, run_dir, env, disc)
    else:
        model = MaskablePPO("MlpPolicy", env, n_steps=cfg.n_steps, batch_size=cfg.batch_size, n_epochs=cfg.n_epochs,
                            learning_rate=cfg.learning_rate, gamma=cfg.gamma ** nominal, gae_lambda=cfg.gae_lambda,
                            clip_range=cfg.clip_range, ent_coef=cfg.ent_coef, seed=cfg.seed, device="cpu",
                            rollout_buffer_class=_semi_mdp_buffer_class(),
                            tensorboard_log=str(run_dir / "tensorboard"),
                            policy_kwargs={"net_arch": {"pi": [cfg.hidden, cfg.hidden], "vf": [50, 50]},
                                           "activation_fn": torch.nn.Tanh})
    saved = ll_steps[0]  # the low-level steps of the last consistent state (after a rollout's update)
    try:
        callbacks = CallbackList([OptionsCallback()] + ([callback] if callback is not None else []))
        first = state is None
        while ll_steps[0] < cfg.total_steps:  # one rollout and its update per call, until the budget is spent
            model.learn(total_timesteps=cfg.n_steps * cfg.n_envs, callback=callbacks, tb_log_name=cfg.model.upper(),
                        reset_num_timesteps=first)
            first = False
            saved = ll_steps[0]
            rollouts += 1
            if rollouts % cfg.checkpoint_every == 0:
                ck.save_checkpoint(run_dir, model, disc, saved, rollouts)
    except ck.PIPE_ERRORS as exc:  # a worker's pipe broke: which one died, and where
        ck.stop_on_dead_worker(env, model, disc, run_dir, saved, rollouts, exc)
    finally:
        ck.close_quietly(env)
    ck.finish_run(run_dir, model, disc, ll_steps[0], rollouts)
    return model, disc, ll_steps[0]


def save_run_config(run_dir: Path, experiment: str, scenario: str | list[str], cfg: HAILConfig, low_level_steps: int) -> None:
    d = asdict(cfg)
    for k in ("recordings", "speeds", "durations"):
        d[k] = list(d[k])
    (Path(run_dir) / "config.json").write_text(json.dumps(
        {"model": cfg.model, "experiment": experiment, "train_recordings": list(cfg.recordings), "scenario": scenario,
         "options_env": cfg.env_kwargs(), "low_level_steps": low_level_steps, "hail": d}, indent=1) + "\n")
