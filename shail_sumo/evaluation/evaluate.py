"""Evaluate a model on the paper's protocol: every test ego once, deterministic, reactive traffic on.

Experiments (FT = DR_USA_Roundabout_FT): ``A`` tests on recording 000, ``B`` on recording 004;
``C`` (generalisation across scenes) trains on recordings 000-003 of several scenes and tests on 004
of each, one evaluation per scene. Any model can also be tested on any converted scenario and any
recordings of it (``test_recordings``: a zero-shot test; their episodes are pooled).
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
from typing import TYPE_CHECKING, Callable

import numpy as np

from shail_sumo.errors import ConfigError

if TYPE_CHECKING:
    from shail_sumo.sim.cosim_types import CoSimConfig

EXPERIMENT_TEST_RECORDING = {"A": 0, "B": 4, "C": 4}
#: the training recordings of each experiment (C: of every training scene)
EXPERIMENT_TRAIN_RECORDINGS = {"A": (0,), "B": (0, 1, 2, 3), "C": (0, 1, 2, 3)}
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
    #: SUMO drives the other vehicles (``--traffic sumo``; with ``reactive=False``), at
    #: ``traffic_scale`` times the recorded demand (``--traffic-scale``)
    sumo_traffic: bool = False
    traffic_scale: float = 1.0
    time_limit_s: float = 100.0
    max_egos: int | None = None
    seed: int = 0
    run_dir: str | None = None  # a training run (shail-sumo train) for learned models
    #: the results table's row (options models: their variant, see :func:`options_label`)
    label: str | None = None
    #: test on these recordings of ``scenario`` instead of the experiment's (any converted scene: a
    #: generalisation test; episodes pooled); the table then groups the run under ``tested_on``
    test_recordings: tuple[int, ...] | None = None
    tested_on: str | None = None

    def __post_init__(self) -> None:
        if self.experiment not in EXPERIMENT_TEST_RECORDING:
            raise ConfigError(f"experiment {self.experiment!r} is unknown; use A, B or C")
        if self.model not in ("expert", "idm", "sumo") + LEARNED:
            raise ConfigError(f"model {self.model!r} is unknown here; use expert, idm, sumo or a --run of "
                              f"{', '.join(LEARNED)}")
        if self.model in LEARNED and not self.run_dir:
            raise ConfigError("a learned model needs its training run: pass --run RUN_DIR")
        if self.time_limit_s <= 0:
            raise ConfigError(f"time_limit_s={self.time_limit_s} must be > 0")
        self.cosim()  # the traffic settings are checked where they are defined
        if self.test_recordings is not None:
            recs = tuple(self.test_recordings)
            if not recs or len(set(recs)) != len(recs) or not all(isinstance(r, int) and 0 <= r <= 999 for r in recs):
                raise ConfigError(f"test_recordings={self.test_recordings!r}: give distinct recording numbers 0-999")
            object.__setattr__(self, "test_recordings", recs)

    def cosim(self) -> CoSimConfig:
        """The co-simulation's traffic settings of this evaluation (:class:`CoSimConfig` checks them)."""
        from shail_sumo.sim.cosim_types import CoSimConfig

        return CoSimConfig(reactive=self.reactive, sumo_traffic=self.sumo_traffic, traffic_scale=self.traffic_scale)

    @property
    def recordings(self) -> tuple[int, ...]:
        """The recordings tested, in order (the experiment's one unless ``test_recordings``)."""
        if self.test_recordings is not None:
            return tuple(int(r) for r in self.test_recordings)
        return (EXPERIMENT_TEST_RECORDING[self.experiment],)

    @property
    def recording(self) -> int:
        """The first (usually only) recording tested."""
        return self.recordings[0]

    def for_recording(self, recording: int) -> "EvalConfig":
        """This evaluation on one of its recordings."""
        return replace(self, test_recordings=(int(recording),))


#: An agent: (env, observation and info of the last step) -> normalised action in [-1, 1].
Agent = Callable[[object, np.ndarray, dict], float]


def recordings_label(recordings) -> str:
    """``004``; ``000-004`` (a contiguous run); ``000,002``."""
    recs = sorted(int(r) for r in recordings)
    if len(recs) > 2 and recs == list(range(recs[0], recs[-1] + 1)):
        return f"{recs[0]:03d}-{recs[-1]:03d}"
    return ",".join(f"{r:03d}" for r in recs)


def _expert_agent(env, obs: np.ndarray, info: dict) -> float:
    return env.sim.expert_accel() / 10.0


def _idm_agent() -> Agent:
    from shail_sumo.policies.idm import IDMPolicy

    policy = IDMPolicy()

    def act(env, obs: np.ndarray, info: dict) -> float:
        sim = env.sim
        return float(policy.normalised_action(sim.last.snapshot, sim.ego_path, sim.ego_s))

    return act


def run_episode(env, agent: Agent, ego: int, recording: int) -> tuple:
    """One deterministic episode of ``ego``: its :class:`EpisodeRecord` and (no decisions) ``[]``."""
    from shail_sumo.evaluation.metrics import EpisodeRecord

    end_t = (env.sim.data[recording].frame_end - 1) * 0.1
    obs, info = env.reset(options={"ego": int(ego), "recording": recording})
    infos = [info]
    done = False
    while not done:
        a = agent(env, obs, info)
        obs, _, te, tr, info = env.step(np.array([a], np.float32))
        infos.append(info)
        done = te or tr
    return EpisodeRecord.from_steps(infos, recording_end_t=end_t, success_end=bool(env.sim.last.reached_end)), []


def run_episodes(env, agent: Agent, egos: list[int], recording: int, progress=None) -> list:
    """One deterministic episode per ego, in this process; returns :class:`EpisodeRecord` objects."""
    out = []
    for n, ego in enumerate(egos):
        out.append(run_episode(env, agent, ego, recording)[0])
        if progress:
            progress(n + 1, len(egos))
    return out


def options_label(run_config: dict) -> str:
    """``hail-constant``, ``shail-smooth``, ``shail-constant-no_tail``, ``shail-constant-reference``,
    ``shail-constant-no_early_termination``, ``shail-smooth-11speeds`` (a speed set other than the paper's),
    ``shail-smooth-2M`` (a budget other than 1 M low-level steps): the table row of a HAIL/SHAIL run."""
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
    steps = int(run_config.get("hail", {}).get("total_steps", 1_000_000))
    if steps != 1_000_000:  # the table's rows are 1 M low-level steps unless they say otherwise
        label += "-" + (f"{steps / 1e6:g}M" if steps >= 1_000_000 else f"{steps / 1e3:g}k" if steps >= 10_000
                        else str(steps))
    return label


def run_option_episode(env, model, ego: int, recording: int) -> tuple:
    """One deterministic episode of an options policy (masked argmax) on an options env
    (:class:`~shail_sumo.envs.options_env.ShailOptionsEnv`): its :class:`EpisodeRecord`, built from
    the low-level steps, and one row of :data:`DECISION_COLUMNS` per decision."""
    from shail_sumo.evaluation.metrics import EpisodeRecord

    end_t = (env.unwrapped.sim.data[recording].frame_end - 1) * 0.1
    decisions = []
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
    rec = EpisodeRecord.from_steps(infos, recording_end_t=end_t, success_end=bool(env.unwrapped.sim.last.reached_end))
    return rec, decisions


def run_option_episodes(env, model, egos: list[int], recording: int, progress=None) -> tuple[list, list[tuple]]:
    """:func:`run_option_episode` for every ego, in this process: the records and all decision rows."""
    out, decisions = [], []
    for n, ego in enumerate(egos):
        r, d = run_option_episode(env, model, ego, recording)
        out.append(r)
        decisions.extend(d)
        if progress:
            progress(n + 1, len(egos))
    return out, decisions


def _episode_runner(cfg: EvalConfig, model: str) -> Callable:
    """A setup for :func:`~shail_sumo.isolation.run_in_worker`: builds the env (and loads the model)
    in the worker, and returns ``ego -> (EpisodeRecord, decision rows)``."""

    def setup():
        return episode_setup(cfg, model)[1]

    return setup


def episode_setup(cfg: EvalConfig, model: str) -> tuple:
    """In this process: the low-level env of ``cfg`` and ``ego -> (EpisodeRecord, decision rows)``
    running one deterministic episode of ``model`` (loaded from ``cfg.run_dir`` for learned ones)."""
    from shail_sumo.envs.shail_env import ShailSumoEnv

    env = ShailSumoEnv(cfg.scenario, [cfg.recording], reactive=cfg.reactive, time_limit_s=cfg.time_limit_s,
                       ego_driver="sumo" if model == "sumo" else "path", cosim=cfg.cosim())
    rec = cfg.recording
    if model == "expert":
        return env, lambda ego: run_episode(env, _expert_agent, ego, rec)
    if model == "idm":
        agent = _idm_agent()
        return env, lambda ego: run_episode(env, agent, ego, rec)
    if model == "sumo":  # SUMO drives the ego: the action is ignored
        return env, lambda ego: run_episode(env, lambda e, o, i: 0.0, ego, rec)
    if model in ("hail", "shail"):
        from shail_sumo.policies.loading import load_sb3_model, require_action_space
        from shail_sumo.training.hail import make_options_env

        run_cfg = json.loads((Path(cfg.run_dir) / "config.json").read_text())
        sb3 = load_sb3_model(Path(cfg.run_dir) / "policy.zip")
        require_action_space(sb3, Path(cfg.run_dir) / "policy.zip", "options")
        opt_env = make_options_env(env, **run_cfg["options_env"])
        return env, lambda ego: run_option_episode(opt_env, sb3, ego, rec)
    if model == "gail":
        from shail_sumo.policies.loading import load_sb3_model, require_action_space
        from shail_sumo.training.gail import gail_agent

        sb3 = load_sb3_model(Path(cfg.run_dir) / "policy.zip")
        require_action_space(sb3, Path(cfg.run_dir) / "policy.zip", "continuous")
        agent = gail_agent(sb3)
        return env, lambda ego: run_episode(env, agent, ego, rec)
    from shail_sumo.policies.bc import GaussianMLPPolicy
    from shail_sumo.training.bc import bc_agent

    agent = bc_agent(GaussianMLPPolicy.load(Path(cfg.run_dir) / "policy.pt"))
    return env, lambda ego: run_episode(env, agent, ego, rec)


def _run_isolated_episodes(cfg: EvalConfig, model: str, egos: list[int], progress=None) -> tuple[dict, dict]:
    """``({ego: (record, decisions)}, {ego: reason})``: every ego's episode in a worker process; an
    episode whose worker dies (a crash inside SUMO) is failed with the reason and a fresh worker
    goes on with the rest."""
    from shail_sumo.isolation import run_in_worker

    done: dict[int, tuple] = {}

    def got(ego: int, value: tuple) -> None:
        done[ego] = value
        if progress:
            progress(len(done), len(egos))

    failed = run_in_worker(_episode_runner(cfg, model), egos, got)
    return done, failed


def reusable_expert_episodes(cfg: EvalConfig, source: Path) -> dict[tuple[int, int], object]:
    """``{(recording, ego): EpisodeRecord}``: the expert episodes of an earlier evaluation ``source``
    (its ``expert_episodes.csv``, or ``episodes.csv`` where it evaluated the expert), for reuse by an
    evaluation of ``cfg``. The expert's episode depends only on the scenario, the recording, reactive
    traffic and the time limit, so ``source`` must match ``cfg`` in those (else :class:`InputError`);
    it must also have been made by the same code, which is the caller's to ensure."""
    from shail_sumo.errors import InputError
    from shail_sumo.evaluation.metrics import read_episodes_csv

    source = Path(source)
    cfg_file = source / "config.json"
    try:
        src = json.loads(cfg_file.read_text())
        src_scn, src_reactive, src_limit = src["scenario"], src["reactive"], float(src["time_limit_s"])
    except (OSError, ValueError, KeyError, TypeError):
        raise InputError(f"--expert-from {source}: no readable config.json with scenario, reactive and "
                         "time_limit_s; pass a directory written by 'shail-sumo evaluate --out'") from None
    for what, mine, theirs in (("scenario", Path(cfg.scenario).resolve(), Path(src_scn).resolve()),
                               ("reactive", cfg.reactive, src_reactive),
                               ("sumo_traffic", cfg.sumo_traffic, bool(src.get("sumo_traffic", False))),
                               ("traffic_scale", float(cfg.traffic_scale), float(src.get("traffic_scale", 1.0))),
                               ("time_limit_s", float(cfg.time_limit_s), src_limit)):
        if mine != theirs:
            raise InputError(f"--expert-from {source}: it evaluated {what}={theirs}, this evaluation uses "
                             f"{what}={mine}; pass an evaluation of the same scenario and settings")
    name = "episodes.csv" if src.get("model") == "expert" else "expert_episodes.csv"
    return {(e.recording, e.ego): e for e in read_episodes_csv(source / name)}


def evaluate(cfg: EvalConfig, out_dir: Path, progress=None, expert_from: Path | None = None) -> dict:
    """Run the model and the expert on every test ego; write and return the summary.

    Episodes run in worker processes (:func:`_run_isolated_episodes`): an episode whose SUMO crashes
    is recorded as failed, with the reason, in ``failed_episodes.csv`` (recording, ego, reason) and
    left out of the metrics (with the expert's episode of that ego); the others go on in a fresh worker.
    ``expert_from``: an earlier evaluation whose expert episodes are reused (the expert is
    deterministic: :func:`reusable_expert_episodes`); egos it lacks get their expert episode run."""
    from shail_sumo.envs.shail_env import EnvConfig
    from shail_sumo.evaluation.metrics import summarize, write_episodes_csv
    from shail_sumo.sim.data import load_recording, scenario_manifest

    if (cfg.test_recordings is not None or cfg.experiment == "C") and cfg.tested_on is None:
        scene = scenario_manifest(cfg.scenario).get("scene", Path(cfg.scenario).name)
        cfg = replace(cfg, tested_on=f"{cfg.experiment} on {scene} {recordings_label(cfg.recordings)}")
    if cfg.model in ("hail", "shail"):
        run_cfg = json.loads((Path(cfg.run_dir) / "config.json").read_text())
        cfg = replace(cfg, label=options_label(run_cfg))
    todo = [(r, [int(e) for e in load_recording(cfg.scenario, r).egos(EnvConfig().min_ego_frames)][: cfg.max_egos])
            for r in cfg.recordings]
    # progress counts episodes: the model's, then (other models) the expert's, recording by recording
    total = sum(len(egos) for _, egos in todo) * (1 if cfg.model == "expert" else 2)
    done = [0]

    def ticker():
        start = done[0]

        def tick(n: int, _t: int) -> None:
            done[0] = start + n
            progress(done[0], total)

        return tick if progress else None

    cached = reusable_expert_episodes(cfg, expert_from) if expert_from is not None and cfg.model != "expert" else {}
    policy_eps, expert_eps, decisions, failed_rows = [], [], [], []
    for r, egos in todo:
        rcfg = cfg.for_recording(r)
        # the model's episodes first: a missing or corrupt model fails its worker's setup before any episode
        policy, failed = _run_isolated_episodes(rcfg, cfg.model, egos, ticker())
        if cfg.model == "expert":
            expert = policy
        else:
            done[0] += len(egos) - len(policy)  # failed episodes never tick
            expert = {e: (cached[(r, e)], []) for e in egos if e in policy and (r, e) in cached}
            done[0] += len(expert)
            ran, failed_expert = _run_isolated_episodes(rcfg, "expert", [e for e in egos if e in policy
                                                                         and e not in expert], ticker())
            expert.update(ran)
            failed.update(failed_expert)
        kept = [e for e in egos if e in policy and e in expert]
        policy_eps += [policy[e][0] for e in kept]
        expert_eps += [expert[e][0] for e in kept]
        decisions += [row for e in kept for row in policy[e][1]]
        failed_rows += [(r, e, why) for e, why in sorted(failed.items())]
    summary = summarize(policy_eps, expert_eps)
    out_dir = Path(out_dir)
    out_dir.mkdir(parents=True, exist_ok=True)
    if cfg.model in ("hail", "shail"):
        import csv

        with (out_dir / "decisions.csv").open("w", newline="", encoding="utf-8") as fh:
            w = csv.writer(fh)
            w.writerow(DECISION_COLUMNS)
            w.writerows(decisions)
    (out_dir / "failed_episodes.csv").unlink(missing_ok=True)
    if failed_rows:
        (out_dir / "failed_episodes.csv").write_text(
            "recording,ego,reason\n" + "".join(f"{r},{e},\"{why}\"\n" for r, e, why in failed_rows))
    write_episodes_csv(out_dir / "episodes.csv", policy_eps)
    write_episodes_csv(out_dir / "expert_episodes.csv", expert_eps)
    written = asdict(cfg)
    if cached:  # provenance: where the expert episodes came from
        written["expert_episodes_from"] = str(expert_from)
    (out_dir / "config.json").write_text(json.dumps(written, indent=1) + "\n")
    tmp = out_dir / ".summary.json.tmp"
    tmp.write_text(json.dumps(summary, indent=1, sort_keys=True) + "\n")
    os.replace(tmp, out_dir / "summary.json")
    return summary
