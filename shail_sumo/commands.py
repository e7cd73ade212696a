"""The ``train`` and ``evaluate`` commands below the command line: their options, the config objects
built from those options, and running them.

``shail-sumo train`` and ``shail-sumo evaluate`` (:mod:`shail_sumo.cli`) add these options to their
subcommands and run :func:`train_command` / :func:`evaluate_command`; a sweep
(:mod:`shail_sumo.training.sweep`) checks its config's extra arguments with the same options
(:func:`command_parser`) and the same :class:`TrainBudget`, and runs every task as the ordinary
command in a process of its own. Heavy modules (torch, SUMO) are imported when a command runs.
"""

from __future__ import annotations

import argparse
from contextlib import contextmanager
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING, Callable, Iterator, TypeVar

from shail_sumo.errors import InputError
from shail_sumo.paths import run_path

if TYPE_CHECKING:
    from shail_sumo.evaluation.evaluate import EvalConfig
    from shail_sumo.training.bc import BCConfig
    from shail_sumo.training.gail import GAILConfig
    from shail_sumo.training.hail import HAILConfig

T = TypeVar("T")

#: the commands :func:`command_parser` builds a parser for
COMMANDS = ("train", "evaluate")


@dataclass(frozen=True)
class TrainBudget:
    """How long ``train`` trains ``model``: gail, hail and shail for ``steps`` low-level steps, bc for at
    most ``max_epochs`` epochs (None: the model's default). It holds the rules on a budget that parsing
    alone does not check, which ``train`` and the sweep config's ``args`` share: --steps, --max-epochs,
    --envs and --checkpoint-every positive, --max-epochs for bc only, --envs and --checkpoint-every
    for the models that train in SUMO only; a bad budget is an :class:`InputError`."""

    model: str
    steps: int | None = None
    max_epochs: int | None = None
    envs: int | None = None
    checkpoint_every: int | None = None

    def __post_init__(self) -> None:
        if self.steps is not None and self.steps < 1:
            raise InputError(f"--steps {self.steps}: give a positive number of low-level steps, e.g. 1000000")
        for flag, value, example in (("--envs", self.envs, 8), ("--checkpoint-every", self.checkpoint_every, 5)):
            if value is not None and self.model == "bc":
                raise InputError(f"{flag} is for gail, hail and shail; bc trains on the recordings without SUMO "
                                 "workers or checkpoints: leave it out")
            if value is not None and value < 1:
                raise InputError(f"{flag} {value}: give a positive number, e.g. {example}")
        if self.max_epochs is not None and self.model != "bc":
            raise InputError(f"--max-epochs is for bc; {self.model} trains for a number of steps (--steps)")
        if self.max_epochs is not None and self.max_epochs < 1:
            raise InputError(f"--max-epochs {self.max_epochs}: give a positive number of epochs, e.g. 200")

    @classmethod
    def from_args(cls, args: argparse.Namespace) -> TrainBudget:
        """The budget of parsed ``train`` options (``--model``, ``--steps``, ``--max-epochs``)."""
        return cls(args.model, args.steps, args.max_epochs, args.envs, args.checkpoint_every)


# ----------------------------------------------------------------------------------- shared options


def add_traffic(p: argparse.ArgumentParser, sumo: bool = True) -> None:
    """``--traffic reactive|replay|sumo``: what the other vehicles do (``sumo``: where it is offered)."""
    p.add_argument("--traffic", choices=("reactive", "replay", "sumo") if sumo else ("reactive", "replay"),
                   default="reactive",
                   help="reactive: replayed vehicles whose recorded future meets the ego's or a handed-over "
                        "vehicle's are handed over to SUMO car following and yield; replay: every other vehicle "
                        "replays its recording" + ("; sumo: every other vehicle enters at its recorded time, "
                                                   "place and speed and SUMO drives it" if sumo else ""))
    if sumo:
        p.add_argument("--traffic-scale", type=float, default=1.0, metavar="F",
                       help="with --traffic sumo: F times the recorded demand (extra vehicles copying recorded "
                            "ones' routes, entry places and speeds at other recorded entry times)")
    p.add_argument("--no-reactive", action="store_true", help=argparse.SUPPRESS)  # --traffic replay


def reactive(args: argparse.Namespace) -> bool:
    """``--traffic``'s choice (``--no-reactive`` is ``--traffic replay``)."""
    return args.traffic == "reactive" and not args.no_reactive


def sumo_traffic(args: argparse.Namespace) -> bool:
    """Whether ``--traffic sumo`` was chosen."""
    return args.traffic == "sumo" and not args.no_reactive


def add_model_source(p: argparse.ArgumentParser, required: bool, extra: tuple[str, ...] = (),
                     default: str | None = None) -> argparse._MutuallyExclusiveGroup:
    """``--model`` (a baseline, or one of ``extra``) or ``--run`` (a training run); the group, for more choices."""
    src = p.add_mutually_exclusive_group(required=required)
    src.add_argument("--model", choices=("expert", "idm", "sumo") + extra,
                     help="expert: the recorded accelerations; idm: the paper's IDM; sumo: SUMO drives the ego"
                          + ("; idle: zero acceleration" if "idle" in extra else "")
                          + (f" (default: {default})" if default else ""))
    src.add_argument("--run", type=run_path, help="a training run directory (shail-sumo train): bc, gail, hail or "
                                                  "shail; 'pretrained': the SHAIL policy shipped with the package")
    return src


def run_model(run: Path) -> str:
    """The model of a training run (``RUN/config.json``'s ``model``); bad runs are an :class:`InputError`."""
    import json


    cfg_file = run / "config.json"
    if not cfg_file.is_file():
        raise InputError(f"{run}: not a training run (no config.json); pass a directory made by 'shail-sumo train'")
    try:
        return json.loads(cfg_file.read_text())["model"]
    except (ValueError, KeyError, TypeError):
        raise InputError(f"{cfg_file}: not a training run's config (unreadable, or no 'model'); pass a "
                         "directory made by 'shail-sumo train'") from None


def model_of(args: argparse.Namespace, default: str | None = None) -> tuple[str, str | None]:
    """(model, run directory) of ``--model`` / ``--run``; bad runs are an :class:`InputError`."""
    if args.run is None:
        return args.model or default, None
    return run_model(args.run), str(args.run)


# ------------------------------------------------------------------------------------------- evaluate


def add_evaluate_arguments(p: argparse.ArgumentParser) -> None:
    """The options of ``shail-sumo evaluate``."""
    p.add_argument("--experiment", choices=("A", "B", "C"), default="A",
                   help="A: test FT 000; B: test FT 004; C (trained on 000-003 of several scenes): test 004 of "
                        "--scenario; with --recordings: the experiment the model was trained for")
    add_model_source(p, required=True)
    p.add_argument("--scenario", type=Path, required=True, metavar="DIR",
                   help="converted scenario: FT with recordings 0-4 for experiments A and B, or any scene with "
                        "--recording(s)")
    p.add_argument("--out", type=Path, required=True, metavar="DIR",
                   help="evaluation directory (created or overwritten)")
    add_traffic(p)
    p.add_argument("--max-egos", type=int, default=None, metavar="N",
                   help="evaluate only the first N test egos, for smoke runs (default: every test ego)")
    p.add_argument("--expert-from", type=Path, default=None, metavar="EVAL",
                   help="reuse the expert episodes of an earlier evaluation of the same scenario, recordings and "
                        "settings (e.g. of --model expert) instead of running them again: the expert is "
                        "deterministic, the summary is the same, and the expert's share of the time is saved "
                        "(default: run the expert's episodes)")
    rec = p.add_mutually_exclusive_group()
    rec.add_argument("--recordings", default=None, metavar="0-4",
                     help="test on these recordings of --scenario instead of the experiment's (any converted scene, "
                          "e.g. a model trained on FT tested on EP 0-4; episodes pooled); the table groups it as "
                          "'B on SCENE 000-004' (default: the experiment's test recording)")
    rec.add_argument("--recording", type=int, default=None, metavar="N", help="one recording: --recordings N")


@contextmanager
def progress(title: str, total: int | None) -> Iterator[Callable[[int, int], None]]:
    """A transient rich progress bar; yields the ``(done, total)`` callback that advances it."""
    from rich.progress import Progress

    with Progress(transient=True) as bar:
        task = bar.add_task(title, total=total)
        yield lambda n, t: bar.update(task, completed=n, total=t)


def eval_config(args: argparse.Namespace) -> EvalConfig:
    """The evaluation that parsed ``evaluate`` options ask for; bad options are an :class:`InputError`."""
    from shail_sumo.evaluation.evaluate import EvalConfig

    model, run = model_of(args)
    if args.max_egos is not None and args.max_egos < 1:
        raise InputError(f"--max-egos {args.max_egos}: give at least 1")
    recordings = None
    if args.recording is not None:
        if not 0 <= args.recording <= 999:
            raise InputError(f"--recording {args.recording}: give a recording number 0-999")
        recordings = (args.recording,)
    elif args.recordings is not None:
        from shail_sumo.paths import parse_recordings

        recordings = tuple(parse_recordings(args.recordings))
    cfg = EvalConfig(str(args.scenario), args.experiment, model, reactive(args), sumo_traffic=sumo_traffic(args),
                     traffic_scale=args.traffic_scale, max_egos=args.max_egos, run_dir=run, test_recordings=recordings)
    return cfg


def evaluate_command(args: argparse.Namespace) -> int:
    """``shail-sumo evaluate``: run the evaluation, print its metrics; OUT as the command's help says."""
    from rich.console import Console
    from rich.table import Table

    from shail_sumo.evaluation.evaluate import evaluate

    cfg = eval_config(args)
    model = cfg.model
    with progress(f"{model} on experiment {args.experiment}", None) as advance:
        summary = evaluate(cfg, args.out, advance, expert_from=args.expert_from)
    failed = args.out / "failed_episodes.csv"
    if failed.is_file():
        lines = failed.read_text().splitlines()[1:]
        Console(stderr=True).print(f"[red]{len(lines)} episode(s) failed[/] (left out of the metrics; "
                                   f"{failed}): " + "; ".join(lines[:5]))
    t = Table(title=f"{model}, experiment {args.experiment} ({summary['n_episodes']} episodes)")
    t.add_column("metric")
    t.add_column("value", justify="right")
    for k, v in summary.items():
        t.add_row(k, f"{v:.4g}" if isinstance(v, float) else str(v))
    Console().print(t)
    return 0


# ---------------------------------------------------------------------------------------------- train


def speed_list(text: str) -> tuple[float, ...]:
    """``--speeds``: comma-separated speeds in m/s."""
    try:
        speeds = tuple(float(v) for v in text.split(","))
    except ValueError:
        raise argparse.ArgumentTypeError(f"{text!r} is not a comma-separated list of speeds in m/s, e.g. 0,1,2,4") from None
    return speeds


def add_train_arguments(p: argparse.ArgumentParser) -> None:
    """The options of ``shail-sumo train``."""
    p.add_argument("--model", choices=("bc", "gail", "hail", "shail"), help="what to train (needed unless --resume)")
    p.add_argument("--resume", type=Path, metavar="RUN", help="continue a gail, hail or shail run from its last "
                                                              "checkpoint (RUN/checkpoint) to its full step count")
    p.add_argument("--steps", type=int, default=None,
                   metavar="N", help="gail, hail, shail: low-level environment steps (default: 1000000)")
    p.add_argument("--envs", type=int, default=None, metavar="N",
                   help="gail, hail, shail: training environments, each a SUMO worker process of its own (default: 8; "
                        "a rollout is 256 steps of each, so N changes what a seed trains)")
    p.add_argument("--checkpoint-every", type=int, default=None, metavar="N",
                   help="gail, hail, shail: rollouts between checkpoints in RUN/checkpoint (default: 5)")
    p.add_argument("--max-epochs", type=int, default=None, metavar="N",
                   help="bc: the most epochs before it stops; it stops earlier when the held-out NLL has not improved "
                        "for 15 epochs (default: 200)")
    p.add_argument("--options", choices=("constant", "smooth"), default="constant",
                   help="hail, shail: the options' controller family (constant: the paper's; smooth: jerk-limited)")
    p.add_argument("--speeds", type=speed_list, default=None, metavar="V,V,...",
                   help="hail, shail: the options' target speeds in m/s (default: 0,1,2,4,6,8,10, the paper's)")
    p.add_argument("--predictor", choices=("fixed", "no_tail", "reference"), default="fixed",
                   help="shail: the safety predictor (fixed; no_tail: without the braking tail; reference: the "
                        "paper's, B1 included)")
    p.add_argument("--no-early-termination", action="store_true", help="shail: mask only, options run to their end")
    p.add_argument("--experiment", choices=("A", "B", "C"), default="A",
                   help="A: FT 000; B: FT 000-003; C: recordings 000-003 of every --scenario (several scenes)")
    p.add_argument("--scenario", type=Path, nargs="+", metavar="DIR",
                   help="converted FT scenario with recordings 0-4 (experiment C: two or more scenes, e.g. out/FT "
                        "out/EP; each training worker runs one of them)")
    p.add_argument("--seed", type=int, default=0, metavar="N", help="random seed")
    p.add_argument("--out", type=Path, metavar="DIR",
                   help="run directory (config.json, the policy; gail, hail, shail: status, checkpoint/, tensorboard/)")
    add_traffic(p)  # gail, hail, shail: the traffic they train in (bc learns from the recordings alone)


def command_parser(command: str) -> argparse.ArgumentParser:
    """A parser of the options of ``shail-sumo COMMAND`` (``train`` or ``evaluate``) alone: it accepts and
    refuses what that subcommand does, with the same messages (``shail-sumo COMMAND: error: ...``)."""
    if command not in COMMANDS:
        raise ValueError(f"command {command!r}: use one of {', '.join(COMMANDS)}")
    p = argparse.ArgumentParser(prog=f"shail-sumo {command}")
    (add_train_arguments if command == "train" else add_evaluate_arguments)(p)
    return p


def resume(run: Path) -> int:
    """``train --resume RUN``: the run's config.json says what to train; its checkpoint where from."""
    import json

    from shail_sumo.training.expert_data import training_expert_data
    from shail_sumo.training.vec import scenario_list

    try:
        cfg_json = json.loads((run / "config.json").read_text())
        model = cfg_json["model"]
    except (OSError, ValueError, KeyError, TypeError):
        raise InputError(f"--resume {run}: not a training run (no readable config.json); pass a directory made by "
                         "'shail-sumo train'") from None
    if model not in ("gail", "hail", "shail"):
        raise InputError(f"--resume {run}: a {model!r} run; --resume continues gail, hail and shail runs "
                         "(bc keeps no checkpoint: train it anew)")
    if (run / "status").is_file() and (run / "status").read_text().strip() == "done":
        print(f"{run}: already complete")
        return 0
    scenario, experiment = cfg_json["scenario"], cfg_json["experiment"]
    if model == "gail":
        from shail_sumo.training.gail import GAILConfig, save_run_config, train_gail

        g = dict(cfg_json["gail"])
        cfg = GAILConfig(**{**g, "recordings": tuple(g["recordings"])})
    else:
        from shail_sumo.training.hail import HAILConfig, save_run_config as save_hail_config, train_hail

        h = dict(cfg_json["hail"])
        cfg = HAILConfig(**{**h, **{k: tuple(h[k]) for k in ("recordings", "speeds", "durations")}})
    data = training_expert_data(scenario_list(scenario), cfg.recordings)
    with progress(f"{model.upper()} (resumed), experiment {experiment}, seed {cfg.seed}", cfg.total_steps) as advance:
        if model == "gail":
            train_with_status(run, lambda: train_gail(scenario, data, cfg, run, progress=advance, resume=True))
            save_run_config(run, experiment, scenario, cfg)
        else:
            _, _, done = train_with_status(run, lambda: train_hail(scenario, data, cfg, run, progress=advance,
                                                                    resume=True))
            save_hail_config(run, experiment, scenario, cfg, done)
    print(f"resumed and trained {model} to {cfg.total_steps} steps -> {run}")
    return 0


def train_with_status(run: Path, train: Callable[[], T]) -> T:
    """``train()``'s value, with ``RUN/status`` ``running`` while it runs, ``done`` after, ``failed: <reason>``."""
    run.mkdir(parents=True, exist_ok=True)
    (run / "status").write_text("running\n")
    try:
        value = train()
    except BaseException as exc:
        reason = str(exc).splitlines()[0] if str(exc) else type(exc).__name__
        (run / "status").write_text(f"failed: {reason}\n")
        raise
    (run / "status").write_text("done\n")
    return value


def hail_config(args: argparse.Namespace) -> HAILConfig:
    """The training config of parsed ``train`` options for ``--model hail`` or ``shail``."""
    from shail_sumo.evaluation.evaluate import EXPERIMENT_TRAIN_RECORDINGS
    from shail_sumo.training.hail import HAILConfig

    recs = EXPERIMENT_TRAIN_RECORDINGS[args.experiment]
    return HAILConfig(safe=args.model == "shail", predictor=args.predictor,
                      early_termination=not args.no_early_termination, family=args.options, seed=args.seed,
                      recordings=tuple(recs), reactive=reactive(args), **_traffic_options(args),
                      **({"total_steps": args.steps} if args.steps else {}), **_worker_options(args),
                      **({"speeds": args.speeds} if args.speeds else {}))


def gail_config(args: argparse.Namespace) -> GAILConfig:
    """The training config of parsed ``train`` options for ``--model gail``."""
    from shail_sumo.evaluation.evaluate import EXPERIMENT_TRAIN_RECORDINGS
    from shail_sumo.training.gail import GAILConfig

    recs = EXPERIMENT_TRAIN_RECORDINGS[args.experiment]
    return GAILConfig(seed=args.seed, recordings=tuple(recs), reactive=reactive(args), **_traffic_options(args),
                      **({"total_steps": args.steps} if args.steps else {}), **_worker_options(args))


def _traffic_options(args: argparse.Namespace) -> dict[str, object]:
    """``--traffic sumo`` and ``--traffic-scale`` as config fields."""
    return {"sumo_traffic": sumo_traffic(args), "traffic_scale": args.traffic_scale}


def _worker_options(args: argparse.Namespace) -> dict[str, int]:
    """``--envs`` and ``--checkpoint-every`` as config fields (left out: the config's defaults)."""
    return {**({"n_envs": args.envs} if args.envs is not None else {}),
            **({"checkpoint_every": args.checkpoint_every} if args.checkpoint_every is not None else {})}


def bc_config(args: argparse.Namespace) -> BCConfig:
    """The training config of parsed ``train`` options for ``--model bc``."""
    from shail_sumo.training.bc import BCConfig

    return BCConfig(seed=args.seed, **({"max_epochs": args.max_epochs} if args.max_epochs else {}))


def train_command(args: argparse.Namespace) -> int:
    """``shail-sumo train``: train the model (or ``--resume`` a run) into ``--out``, as the command's help says."""
    import json
    from dataclasses import asdict

    from shail_sumo.evaluation.evaluate import EXPERIMENT_TRAIN_RECORDINGS
    from shail_sumo.sim.data import scenario_manifest
    from shail_sumo.training.bc import train_bc
    from shail_sumo.training.expert_data import training_expert_data
    from shail_sumo.training.vec import scenario_list, scenario_value

    if args.resume is not None:
        if args.model or args.out or args.scenario:
            raise InputError("--resume RUN takes the model, scenario and run directory from RUN; leave out "
                             "--model, --scenario and --out")
        return resume(args.resume)
    if not args.model or not args.scenario or not args.out:
        raise InputError("train needs --model, --scenario and --out (or --resume RUN)")
    TrainBudget.from_args(args)
    scenarios = scenario_list(args.scenario)  # one directory given twice is refused before anything is written
    if args.experiment == "C" and len(scenarios) < 2:
        raise InputError(f"--experiment C trains on several scenes; give two or more after --scenario, e.g. "
                         f"--scenario {scenarios[0]} out/EP")
    if args.experiment != "C" and len(scenarios) > 1:
        raise InputError(f"--experiment {args.experiment} trains on one scene, got {len(scenarios)} after --scenario; "
                         "give one, or use --experiment C to train on several")
    for sc in scenarios:
        scenario_manifest(sc)
    recs = EXPERIMENT_TRAIN_RECORDINGS[args.experiment]
    data = training_expert_data(scenarios, recs)
    scenario = scenario_value(scenarios)  # what config.json stores
    if args.model in ("hail", "shail"):
        from shail_sumo.training.hail import save_run_config as save_hail_config, train_hail

        hcfg = hail_config(args)
        title = f"{args.model.upper()} ({args.options} options), experiment {args.experiment}, seed {args.seed}"
        args.out.mkdir(parents=True, exist_ok=True)
        save_hail_config(args.out, args.experiment, scenario, hcfg, 0)  # first: --resume reads it
        with progress(title, hcfg.total_steps) as advance:
            _, _, done = train_with_status(args.out, lambda: train_hail(scenarios, data, hcfg, args.out,
                                                                        progress=advance))
        save_hail_config(args.out, args.experiment, scenario, hcfg, done)
        print(f"trained {args.model} (experiment {args.experiment}, seed {args.seed}, {done} low-level steps) -> {args.out}")
        return 0
    if args.model == "gail":
        from shail_sumo.training.gail import save_run_config, train_gail

        gcfg = gail_config(args)
        args.out.mkdir(parents=True, exist_ok=True)
        save_run_config(args.out, args.experiment, scenario, gcfg)  # first: --resume reads it
        with progress(f"GAIL, experiment {args.experiment}, seed {args.seed}", gcfg.total_steps) as advance:
            train_with_status(args.out, lambda: train_gail(scenarios, data, gcfg, args.out, progress=advance))
        print(f"trained gail (experiment {args.experiment}, seed {args.seed}, {gcfg.total_steps} steps) -> {args.out}")
        return 0
    cfg = bc_config(args)
    with progress(f"BC, experiment {args.experiment}, seed {args.seed} (epochs, early stopping)",
                  cfg.max_epochs) as advance:
        policy, history = train_bc(data, cfg, log_dir=args.out / "tensorboard", progress=advance)
    args.out.mkdir(parents=True, exist_ok=True)
    policy.save(args.out / "policy.pt")
    (args.out / "config.json").write_text(json.dumps(
        {"model": args.model, "experiment": args.experiment, "train_recordings": list(recs), "scenario": scenario,
         "bc": asdict(cfg)}, indent=1) + "\n")
    print(f"trained {args.model} (experiment {args.experiment}, seed {args.seed}) on {len(data)} pairs: "
          f"best validation NLL {history['best_val_nll']:.3f} at epoch {history['best_epoch']} -> {args.out}")
    return 0
