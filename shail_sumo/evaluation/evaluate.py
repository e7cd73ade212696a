"""Evaluate a model on the paper's protocol: every test ego once, deterministic, reactive traffic on.

Experiments (FT = DR_USA_Roundabout_FT): ``A`` tests on recording 000, ``B`` on recording 004.
For every test ego the *expert* episode (the recorded ego's derived accelerations, driven through
the same env) is run as well; metrics compare the model against it
(:mod:`shail_sumo.evaluation.metrics`). One time limit (100 s) for every model.

Outputs in ``OUT``: ``summary.json`` (metric -> value), ``episodes.csv`` (every step of every
episode of the model), ``expert_episodes.csv`` and ``config.json``.
"""

from __future__ import annotations

import json
import os
from dataclasses import asdict, dataclass, replace
from pathlib import Path
from typing import Callable

import numpy as np

from shail_sumo.errors import ConfigError

EXPERIMENT_TEST_RECORDING = {"A": 0, "B": 4}
EXPERIMENT_TRAIN_RECORDINGS = {"A": (0,), "B": (0, 1, 2, 3)}
LEARNED = ("bc", "gail", "hail", "shail")
#: per-decision columns of an options model's ``decisions.csv``
DECISION_COLUMNS = ("recording", "ego", "t", "option", "executed", "duration", "aborted", "mask")


@dataclass(frozen=True)
class EvalConfig:
    """What an evaluation runs."""

    scenario: str
    experiment: str = "A"
    model: str = "expert"  # expert | idm | sumo | bc, gail, hail, shail (with run_dir)
    reactive: bool = True
    time_limit_s: float = 100.0
    max_egos: int | None = None
    seed: int = 0
    run_dir: str | None = None  # a training run (shail-sumo train) for learned models
    #: the results table's row (options models: their variant, see :func:`options_label`)
    label: str | None = None

    def __post_init__(self) -> None:
        if self.experiment not in EXPERIMENT_TEST_RECORDING:
            raise ConfigError(f"experiment {self.experiment!r} is unknown; use A or B")
        if self.model not in ("expert", "idm", "sumo") + LEARNED:
            raise ConfigError(f"model {self.model!r} is unknown here; use expert, idm, sumo or a --run of "
                              f"{', '.join(LEARNED)}")
        if self.model in LEARNED and not self.run_dir:
            raise ConfigError("a learned model needs its training run: pass --run RUN_DIR")
        if self.time_limit_s <= 0:
            raise ConfigError(f"time_limit_s={self.time_limit_s} must be > 0")

    @property
    def recording(self) -> int:
        return EXPERIMENT_TEST_RECORDING[self.experiment]


#: An agent: (env, observation and info of the last step) -> normalised action in [-1, 1].
Agent = Callable[[object, np.ndarray, dict], float]


def _expert_agent(env, obs: np.ndarray, info: dict) -> float:
    return env.sim.expert_accel() / 10.0


def _idm_agent() -> Agent:
    from shail_sumo.policies.idm import IDMPolicy

    policy = IDMPolicy()

    def act(env, obs: np.ndarray, info: dict) -> float:
        sim = env.sim
        return float(policy.normalised_action(sim.last.snapshot, sim.ego_path, sim.ego_s))

    return act


def run_episodes(env, agent: Agent, egos: list[int], recording: int, progress=None) -> list:
    """One deterministic episode per ego; returns :class:`EpisodeRecord` objects."""
    from shail_sumo.evaluation.metrics import EpisodeRecord

    rec = env.sim.data[recording]
    end_t = (rec.frame_end - 1) * 0.1
    out = []
    for n, ego in enumerate(egos):
        obs, info = env.reset(options={"ego": int(ego), "recording": recording})
        infos = [info]
        done = False
        while not done:
            a = agent(env, obs, info)
            obs, _, te, tr, info = env.step(np.array([a], np.float32))
            infos.append(info)
            done = te or tr
        out.append(EpisodeRecord.from_steps(infos, recording_end_t=end_t, success_end=bool(env.sim.last.reached_end)))
        if progress:
            progress(n + 1, len(egos))
    return out


def options_label(run_config: dict) -> str:
    """``hail-constant``, ``shail-smooth``, ``shail-constant-no_tail``, ``shail-constant-reference``,
    ``shail-constant-no_early_termination``, ``shail-smooth-11speeds`` (a speed set other than the paper's):
    the table row of a HAIL/SHAIL run."""
    env = run_config["options_env"]
    label = f"{run_config['model']}-{env['options']['family']}"
    from shail_sumo.features.options import OptionSet

    speeds = tuple(env["options"].get("speeds", OptionSet.speeds))
    if speeds != OptionSet.speeds:
        label += f"-{len(speeds)}speeds"
    if env["predictor"] not in (None, "fixed"):
        label += f"-{env['predictor']}"
    if env["predictor"] and not env["early_termination"]:
        label += "-no_early_termination"
    return label


def run_option_episodes(env, model, egos: list[int], recording: int, progress=None) -> tuple[list, list[tuple]]:
    """One deterministic episode per ego of an options policy (masked argmax) on an options env
    (:class:`~shail_sumo.envs.options_env.ShailOptionsEnv`): its :class:`EpisodeRecord` objects,
    built from the low-level steps, and one row of :data:`DECISION_COLUMNS` per decision."""
    from shail_sumo.evaluation.metrics import EpisodeRecord

    rec = env.unwrapped.sim.data[recording]
    end_t = (rec.frame_end - 1) * 0.1
    out, decisions = [], []
    for n, ego in enumerate(egos):
        obs, info = env.reset(options={"ego": int(ego), "recording": recording})
        infos = [info]
        done = False
        while not done:
            mask = env.action_masks()
            o, _ = model.predict(obs, action_masks=mask, deterministic=True)
            t = info["t"]
            obs, _, te, tr, info = env.step(int(o))
            infos.extend(info["ll_infos"])
            decisions.append((recording, int(ego), round(t, 1), int(info["option"]), int(info["executed"]),
                              int(info["duration"]), int(info["aborted"]), "".join("1" if m else "0" for m in mask)))
            done = te or tr
        out.append(EpisodeRecord.from_steps(infos, recording_end_t=end_t,
                                            success_end=bool(env.unwrapped.sim.last.reached_end)))
        if progress:
            progress(n + 1, len(egos))
    return out, decisions


def evaluate(cfg: EvalConfig, out_dir: Path, progress=None) -> dict:
    """Run the model and the expert on every test ego; write and return the summary."""
    from shail_sumo.envs.shail_env import ShailSumoEnv
    from shail_sumo.evaluation.metrics import summarize, write_episodes_csv

    env = ShailSumoEnv(cfg.scenario, [cfg.recording], reactive=cfg.reactive, time_limit_s=cfg.time_limit_s)
    try:
        egos = [int(e) for e in env.sim.data[cfg.recording].egos(env.config.min_ego_frames)][: cfg.max_egos]
        expert = run_episodes(env, _expert_agent, egos, cfg.recording, progress)
        if cfg.model == "expert":
            policy = expert
        elif cfg.model == "idm":
            policy = run_episodes(env, _idm_agent(), egos, cfg.recording, progress)
        elif cfg.model == "sumo":  # SUMO drives the ego: the action is ignored
            env.close()
            env = ShailSumoEnv(cfg.scenario, [cfg.recording], reactive=cfg.reactive, time_limit_s=cfg.time_limit_s,
                               ego_driver="sumo")
            policy = run_episodes(env, lambda e, o, i: 0.0, egos, cfg.recording, progress)
        elif cfg.model in ("hail", "shail"):
            from shail_sumo.policies.loading import load_sb3_model
            from shail_sumo.training.hail import make_options_env

            run_cfg = json.loads((Path(cfg.run_dir) / "config.json").read_text())
            model = load_sb3_model(Path(cfg.run_dir) / "policy.zip")
            opt_env = make_options_env(env, **run_cfg["options_env"])
            policy, decisions = run_option_episodes(opt_env, model, egos, cfg.recording, progress)
            cfg = replace(cfg, label=options_label(run_cfg))
        elif cfg.model == "gail":
            from shail_sumo.policies.loading import load_sb3_model
            from shail_sumo.training.gail import gail_agent

            model = load_sb3_model(Path(cfg.run_dir) / "policy.zip")
            policy = run_episodes(env, gail_agent(model), egos, cfg.recording, progress)
        else:
            from shail_sumo.policies.bc import GaussianMLPPolicy
            from shail_sumo.training.bc import bc_agent

            net = GaussianMLPPolicy.load(Path(cfg.run_dir) / "policy.pt")
            policy = run_episodes(env, bc_agent(net), egos, cfg.recording, progress)
    finally:
        env.close()
    summary = summarize(policy, expert)
    out_dir = Path(out_dir)
    out_dir.mkdir(parents=True, exist_ok=True)
    if cfg.model in ("hail", "shail"):
        import csv

        with (out_dir / "decisions.csv").open("w", newline="", encoding="utf-8") as fh:
            w = csv.writer(fh)
            w.writerow(DECISION_COLUMNS)
            w.writerows(decisions)
    write_episodes_csv(out_dir / "episodes.csv", policy)
    write_episodes_csv(out_dir / "expert_episodes.csv", expert)
    (out_dir / "config.json").write_text(json.dumps(asdict(cfg), indent=1) + "\n")
    tmp = out_dir / ".summary.json.tmp"
    tmp.write_text(json.dumps(summary, indent=1, sort_keys=True) + "\n")
    os.replace(tmp, out_dir / "summary.json")
    return summary
