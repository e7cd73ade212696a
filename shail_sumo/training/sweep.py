"""Sweeps: experiments x models x seeds, their evaluations and the table, as Ray tasks.

``shail-sumo sweep --config CONFIG.toml --out OUT [--address ADDR] [--cpus N]`` runs every training
run of the config and every evaluation, each as a Ray task with the CPUs its config declares
(``[train] cpus``, ``[eval] cpus``, per model ``cpus`` / ``eval_cpus``), on a local Ray instance
started inside the driver (``--cpus N``: its CPUs, default all) or on a running cluster
(``--address host:port`` or ``auto``). Every task runs the ordinary CLI command
(``shail-sumo train ...`` / ``shail-sumo evaluate ...``) in its own process: libsumo runs one
simulation per process, and a crash, SUMO's or anything else, costs that run only. On a cluster
every node needs this repository installed in the same environment and ``OUT`` and the scenario
on a file system every node sees at the same path.

The config (TOML; ``scenarios/paper.toml`` reproduces ``docs/results.md``, ``scenarios/tiny_sweep.toml``
is the tests' small one)::

    scenario = "out/FT"          # converted scenario of A, B; relative: to the current directory, else the repo root
    c_scenarios = ["out/FT", "out/EP"]  # experiment C's scenes, resolved as scenario: two or more, of distinct
                                 # directory names, each with recordings 000-004; needed when any model runs C
    experiments = ["A", "B"]     # defaults of every model (A, B, C)
    seeds = [1, 2, 3, 4, 5]
    [train]                      # defaults of every training run
    cpus = 2                     # Ray CPUs one training task holds
    args = []                    # extra 'shail-sumo train' arguments
    [eval]
    cpus = 1
    args = []                    # extra 'shail-sumo evaluate' arguments, e.g. ["--max-egos", "3"]
    reuse_expert = false         # true: evaluations of a test set the expert is evaluated on wait for it and
                                 # reuse its episodes (evaluate --expert-from): the expert's share of each
    [table]
    format = "md"                # md | latex
    figure = true                # also OUT/table.png
    [models.expert]              # baselines (expert, idm, sumo): one evaluation per experiment, no seeds
    model = "expert"
    [models.shail_smooth]        # learned (bc, gail, hail, shail): one training run + evaluation per seed
    model = "shail"
    steps = 1000000              # gail, hail, shail (train --steps); not bc
    args = ["--options", "smooth"]
    # optional per model: experiments, seeds, cpus, eval_cpus, eval_args, scenario, kind ("baseline" | "learned")
    [[zero_shot]]                # optional, any number: test the runs of an experiment on another scene
    experiment = "B"             # whose runs are tested (A, B or C)
    scenario = "out/EP"          # resolved as scenario
    recordings = "0-4"           # as 'evaluate --recordings' (0-4, 0,2,3); each must be in that scenario
    models = ["expert", "shail_smooth"]  # optional; default: every model that runs that experiment

Experiment C (generalisation across scenes) trains on recordings 000-003 of every scene of
``c_scenarios`` (``train --experiment C --scenario S1 S2 ...``) and tests on recording 004 of each
scene, one evaluation per scene (``evaluate --experiment C --scenario S``); baselines are evaluated
on each scene likewise. A model's ``scenario`` is the scene of its A and B only: a model that sets
it cannot run C (give C a model of its own). A ``[[zero_shot]]`` entry evaluates every chosen model
of ``experiment`` on ``recordings`` of ``scenario``, pooled in one summary (``evaluate --recordings``):
a learned model's every seed (once its training run is done), a baseline once.

The table name (``shail_smooth``) names the run directories; the table's rows come from what
``evaluate`` records (model and option variant), as for ``shail-sumo table``.

Layout of ``OUT``:

* ``OUT/sweep.json``: the resolved config and the list of runs.
* ``OUT/<exp>/<name>/seed_<s>/``: a training run, the directory ``train --out`` writes
  (``config.json``, ``status``, ``checkpoint/``, ``tensorboard/``, the policy), plus ``sweep_run.json``
  (what the sweep asked of it), ``train.log`` (every attempt's output) and ``attempts.jsonl``
  (one line per attempt: fresh or resumed from which step, seconds, exit code, reason).
* ``OUT/<exp>/<name>/seed_<s>/eval/``: its evaluation (``summary.json``, ``episodes.csv``,
  ``config.json``, the same ``status``, ``eval.log``, ``attempts.jsonl``).
* ``OUT/<exp>/<name>/eval/``: a baseline's evaluation.
* ``OUT/C/<name>/seed_<s>/eval_<tag>/``, ``OUT/C/<name>/eval_<tag>/``: experiment C's evaluations,
  one per scene of ``c_scenarios``, ``<tag>`` its directory's name (``eval_FT``, ``eval_EP``).
* ``OUT/<exp>/<name>/seed_<s>/zero_shot_<tag>/``, ``OUT/<exp>/<name>/zero_shot_<tag>/``: a
  ``[[zero_shot]]`` test, ``<tag>`` the scenario's directory name and the recordings as given
  (``zero_shot_EP_0-4``).
* ``OUT/table.md``, ``OUT/table.json``, ``OUT/table.png``: the table of every finished evaluation
  (C's and the zero-shot tests' rows grouped by where they were tested, ``C on DR_USA_Roundabout_EP
  004``, ``B on DR_USA_Roundabout_EP 000-004``, as ``shail-sumo table``).

``status`` is ``running``, ``done`` or ``failed: <reason>`` (the failed command's last line on
stderr). Running the same command again skips every ``done`` run and evaluation (not one of their
files is written), continues an interrupted or failed gail/hail/shail run from its last checkpoint
(``train --resume``) and starts the others afresh. A failed run does not stop the others; its
evaluations are not run; the sweep exits 1 when anything failed. ``shail-sumo sweep --status OUT``
prints the state of every run and evaluation (``tested on``: the scene and recordings it tests).
One driver per ``OUT`` at a time (``OUT/.sweep.lock``).
"""

from __future__ import annotations

import difflib
import json
import os
import re
import shutil
import socket
import subprocess
import sys
import threading
import time
from dataclasses import asdict, dataclass, replace
from pathlib import Path
from typing import Any, Sequence

from shail_sumo.errors import ConfigError, InputError

BASELINES = ("expert", "idm", "sumo")
LEARNED = ("bc", "gail", "hail", "shail")
RESUMABLE = ("gail", "hail", "shail")
EXPERIMENTS = ("A", "B", "C")
#: the recordings an experiment trains and tests on (as shail_sumo.evaluation.evaluate; C: of every scene)
EXPERIMENT_RECORDINGS = {"A": (0,), "B": (0, 1, 2, 3, 4), "C": (0, 1, 2, 3, 4)}
#: the recording an experiment tests on (as shail_sumo.evaluation.evaluate; C: of each scene)
TEST_RECORDING = {"A": 0, "B": 4, "C": 4}
DEFAULT_STEPS = 1_000_000
TOP_KEYS = ("scenario", "c_scenarios", "experiments", "seeds", "train", "eval", "table", "models", "zero_shot")
SECTION_KEYS = {"train": ("cpus", "args"), "eval": ("cpus", "args", "reuse_expert"), "table": ("format", "figure")}
MODEL_KEYS = ("model", "kind", "steps", "args", "eval_args", "experiments", "seeds", "cpus", "eval_cpus", "scenario")
ZERO_SHOT_KEYS = ("experiment", "scenario", "recordings", "models")
#: arguments the sweep sets itself, and the key that sets them
TRAIN_OWNED = {"--model": "model", "--experiment": "experiments", "--scenario": "scenario (c_scenarios for C)",
               "--seed": "seeds", "--out": "(the sweep's --out)", "--resume": "(the sweep resumes by itself)",
               "--steps": "steps"}
EVAL_OWNED = {"--model": "model", "--run": "(the sweep's training run)", "--experiment": "experiments",
              "--scenario": "scenario (c_scenarios for C, [[zero_shot]] scenario)", "--out": "(the sweep's --out)",
              "--recordings": "[[zero_shot]] recordings", "--recording": "[[zero_shot]] recordings"}
STATUS = "status"
LOCK = ".sweep.lock"


# ----------------------------------------------------------------------------------------- config


@dataclass(frozen=True)
class ModelSpec:
    """One ``[models.NAME]`` entry, defaults filled in."""

    name: str
    model: str
    experiments: tuple[str, ...]
    seeds: tuple[int, ...]  # () for baselines
    steps: int | None  # gail, hail, shail
    train_args: tuple[str, ...]
    eval_args: tuple[str, ...]
    train_cpus: float
    eval_cpus: float
    scenario: str  # absolute; the scene of A and B (C trains and tests on SweepConfig.c_scenarios)

    @property
    def learned(self) -> bool:
        return self.model in LEARNED


@dataclass(frozen=True)
class ZeroShot:
    """One ``[[zero_shot]]`` entry: the runs of ``experiment`` tested on ``recordings`` of ``scenario``."""

    experiment: str
    scenario: str  # absolute
    recordings: str  # as given, blanks removed ("0-4", "0,2"): names the directories
    numbers: tuple[int, ...]  # the recordings it names, sorted
    models: tuple[str, ...]  # model names of the config, in the config's order

    @property
    def tag(self) -> str:
        """``EP_0-4``: the evaluations' directory is ``zero_shot_<tag>``."""
        return f"{Path(self.scenario).name}_{self.recordings}"

    @property
    def test(self) -> str:
        """``EP 000-004 (zero-shot)``: what ``--status`` and the progress show."""
        from shail_sumo.evaluation.evaluate import recordings_label

        return f"{Path(self.scenario).name} {recordings_label(self.numbers)} (zero-shot)"


@dataclass(frozen=True)
class SweepConfig:
    path: str
    scenario: str
    models: tuple[ModelSpec, ...]
    table_format: str = "md"
    table_figure: bool = True
    c_scenarios: tuple[str, ...] = ()  # absolute; experiment C trains on all of them and tests on each
    zero_shot: tuple[ZeroShot, ...] = ()
    #: ``[eval] reuse_expert``: every evaluation whose test set the expert baseline also evaluates (the
    #: same scenario, recordings and evaluate arguments) waits for it and reuses its expert episodes
    #: (``evaluate --expert-from``): the expert's share of each evaluation (on FT A 46 of 75 s for IDM)
    reuse_expert: bool = False


@dataclass(frozen=True)
class Job:
    """One Ray task: a training run (``kind`` train) or an evaluation (``kind`` eval)."""

    kind: str
    experiment: str
    name: str  # the config's model name
    model: str  # expert | idm | sumo | bc | gail | hail | shail
    seed: int | None
    dir: str  # absolute
    argv: tuple[str, ...]  # CLI arguments after 'shail-sumo'
    cpus: float
    resumable: bool = False
    train_dir: str | None = None  # eval of a learned model: its training run
    steps: int | None = None
    #: an evaluation that is not its experiment's one test: what it tests ("EP 004" of experiment C,
    #: "EP 000-004 (zero-shot)"); None otherwise
    test: str | None = None
    #: ``[eval] reuse_expert``: the expert's evaluation of the same test, whose episodes this one reuses
    expert_dir: str | None = None

    @property
    def deps(self) -> tuple[str, ...]:
        """The runs this one waits for: its training run and the expert evaluation it reuses."""
        return tuple(d for d in (self.train_dir, self.expert_dir) if d)

    @property
    def key(self) -> str:
        seed = "" if self.seed is None else f" seed {self.seed}"
        return f"{self.experiment} {self.name}{seed} {self.kind}" + (f" on {self.test}" if self.test else "")

    def record(self) -> dict[str, Any]:
        """What ``sweep.json`` lists (``test`` only where set: a sweep without C or zero-shot tests
        writes no ``test`` key)."""
        d = asdict(self)
        for k in ("test", "expert_dir"):
            if d[k] is None:
                del d[k]
        return d

    def spec(self) -> dict[str, Any]:
        """What ``sweep_run.json`` records: a run started under another spec is not silently reused."""
        def rel(a: str) -> str:  # the run's own paths as placeholders: a moved OUT is still the same run
            a = a.replace(self.dir, "<RUN>")
            a = a.replace(self.expert_dir, "<EXPERT>") if self.expert_dir else a
            return a.replace(self.train_dir, "<TRAIN>") if self.train_dir else a

        return {"kind": self.kind, "experiment": self.experiment, "name": self.name, "model": self.model,
                "seed": self.seed, "argv": [rel(a) for a in self.argv]}


def _err(where: str, msg: str) -> ConfigError:
    return ConfigError(f"{where}: {msg}")


def _unknown(where: str, key: str, allowed: Sequence[str]) -> ConfigError:
    near = difflib.get_close_matches(key, allowed, n=1)
    hint = f"did you mean '{near[0]}'?" if near else f"use one of: {', '.join(allowed)}"
    return _err(where, f"unknown key '{key}'; {hint}")


def _cpus(where: str, value: Any) -> float:
    if isinstance(value, bool) or not isinstance(value, (int, float)) or value <= 0:
        raise _err(where, f"{value!r} is not a positive number of CPUs; use e.g. 1 or 2")
    if value > 1 and value != int(value):
        raise _err(where, f"{value!r}: Ray takes fractions of a CPU only below 1; use a whole number or e.g. 0.5")
    return float(value)


def _str_list(where: str, value: Any) -> tuple[str, ...]:
    if not isinstance(value, list) or not all(isinstance(v, str) for v in value):
        raise _err(where, f"{value!r} is not a list of strings; use e.g. [\"--options\", \"smooth\"]")
    return tuple(value)


def _experiments(where: str, value: Any) -> tuple[str, ...]:
    if not isinstance(value, list) or not value or not all(v in EXPERIMENTS for v in value) \
            or len(set(value)) != len(value):
        raise _err(where, f"{value!r}: give a non-empty list of distinct experiments out of A, B, C, e.g. "
                          "[\"A\", \"B\"]")
    return tuple(value)


def _seeds(where: str, value: Any) -> tuple[int, ...]:
    if not isinstance(value, list) or not value or not all(isinstance(v, int) and not isinstance(v, bool)
                                                           and v >= 0 for v in value) or len(set(value)) != len(value):
        raise _err(where, f"{value!r}: give a non-empty list of distinct seeds >= 0, e.g. [1, 2, 3]")
    return tuple(value)


def _resolve_scenario(where: str, value: Any) -> str:
    from shail_sumo.paths import REPO_ROOT

    if not isinstance(value, str) or not value:
        raise _err(where, f"{value!r} is not a path; give the converted scenario directory, e.g. \"out/FT\"")
    p = Path(value).expanduser()
    candidates = [p] if p.is_absolute() else [Path.cwd() / p, REPO_ROOT / p]
    for c in candidates:
        if (c / "manifest.json").is_file():
            return str(c.resolve())
    raise _err(where, f"{value!r} is not a converted scenario (no manifest.json in "
                      f"{' nor '.join(str(c) for c in candidates)}); convert it with 'shail-sumo convert-scenario' "
                      "or fix the path")


def _check_recordings(where: str, scenario: str, experiments: Sequence[str]) -> None:
    rec = Path(scenario) / "recordings"
    for exp in experiments:
        missing = [n for n in EXPERIMENT_RECORDINGS[exp] if not (rec / f"{n:03d}.tracks.npz").is_file()]
        if missing:
            raise _err(where, f"experiment {exp} needs recordings {', '.join(f'{n:03d}' for n in missing)}, which "
                              f"{scenario} lacks; convert them (--recordings 0-4) or drop {exp} from experiments")


def _check_numbers(where: str, scenario: str, numbers: Sequence[int], fix: str) -> None:
    rec = Path(scenario) / "recordings"
    missing = [n for n in numbers if not (rec / f"{n:03d}.tracks.npz").is_file()]
    if missing:
        raise _err(where, f"{scenario} lacks recordings {', '.join(f'{n:03d}' for n in missing)}; {fix}")


def _c_scenarios(where: str, value: Any) -> tuple[str, ...]:
    """``c_scenarios``: two or more distinct converted scenes with distinct directory names, each with
    recordings 000-004 (C trains on 000-003 of every one and tests on 004 of each)."""
    if not isinstance(value, list) or len(value) < 2:
        raise _err(where, f"{value!r} is not a list of two or more scenes; experiment C trains on several, give e.g. "
                          "c_scenarios = [\"out/FT\", \"out/EP\"]")
    scenes: list[str] = []
    for v in value:
        s = _resolve_scenario(where, v)
        if s in scenes:
            raise _err(where, f"{v!r} is {s}, given twice; give two or more different scenes")
        same = [t for t in scenes if Path(t).name == Path(s).name]
        if same:
            raise _err(where, f"{same[0]} and {s} have the same directory name '{Path(s).name}', which names their "
                              f"evaluations (eval_{Path(s).name}); give scenes in directories of different names")
        _check_numbers(where, s, EXPERIMENT_RECORDINGS["C"], "experiment C needs recordings 000-004 of every scene; "
                                                            "convert them (--recordings 0-4)")
        scenes.append(s)
    return tuple(scenes)


def _zero_shot(where: str, value: Any, models: Sequence[ModelSpec]) -> tuple[ZeroShot, ...]:
    """``[[zero_shot]]`` entries, checked against the config's models."""
    if not isinstance(value, list) or not all(isinstance(v, dict) for v in value):
        raise _err(where, "must be an array of tables: one [[zero_shot]] with experiment, scenario, recordings per "
                          "test")
    names = [m.name for m in models]
    by_name = {m.name: m for m in models}
    out: list[ZeroShot] = []
    for i, z in enumerate(value, 1):
        zw = f"{where} #{i}"
        for k in z:
            if k not in ZERO_SHOT_KEYS:
                raise _unknown(zw, k, ZERO_SHOT_KEYS)
        for k, example in (("experiment", 'experiment = "B"'), ("scenario", 'scenario = "out/EP"'),
                           ("recordings", 'recordings = "0-4"')):
            if k not in z:
                raise _err(zw, f"no '{k}'; add e.g. {example}")
        exp = z["experiment"]
        if exp not in EXPERIMENTS:
            raise _err(f"{zw} experiment", f"{exp!r} is not an experiment; use \"A\", \"B\" or \"C\" (the "
                                           "experiment whose models are tested)")
        scenario = _resolve_scenario(f"{zw} scenario", z["scenario"])
        recs = z["recordings"]
        text = "".join(recs.split()) if isinstance(recs, str) else ""
        if not re.fullmatch(r"\d+(-\d+)?(,\d+(-\d+)?)*", text):
            raise _err(f"{zw} recordings", f"{recs!r} is not a string of recordings; use e.g. \"0-4\" or \"0,2,3\"")
        from shail_sumo.paths import parse_recordings

        try:
            numbers = tuple(parse_recordings(text))
        except InputError:
            raise _err(f"{zw} recordings", f"{recs!r}: give recordings between 0 and 999 (ranges low-high), e.g. "
                                           "\"0-4\"") from None
        _check_numbers(f"{zw} recordings", scenario, numbers, f"convert them (--recordings {text}) or test fewer")
        if "models" in z:
            chosen = z["models"]
            if not isinstance(chosen, list) or not chosen or not all(isinstance(n, str) for n in chosen) \
                    or len(set(chosen)) != len(chosen):
                raise _err(f"{zw} models", f"{chosen!r}: give a non-empty list of distinct model names of this "
                                           "config, e.g. [\"expert\", \"shail_smooth\"], or leave it out (every "
                                           f"model that runs {exp})")
            for n in chosen:
                if n not in by_name:
                    near = difflib.get_close_matches(n, names, n=1)
                    hint = f"did you mean '{near[0]}'?" if near else f"use names of [models.NAME]: {', '.join(names)}"
                    raise _err(f"{zw} models", f"'{n}' is not a model of this config; {hint}")
                if exp not in by_name[n].experiments:
                    raise _err(f"{zw} models", f"'{n}' does not run experiment {exp}, so there is nothing of it to "
                                               f"test; add {exp} to models.{n}.experiments or drop '{n}' here")
            chosen = [n for n in names if n in chosen]  # the config's order, as the other jobs
        else:
            chosen = [m.name for m in models if exp in m.experiments]
            if not chosen:
                raise _err(zw, f"no model runs experiment {exp}; add {exp} to a model's experiments or change "
                               "experiment")
        zs = ZeroShot(exp, scenario, text, numbers, tuple(chosen))
        for j, o in enumerate(out, 1):
            if o.experiment != exp:
                continue
            if (o.scenario, o.numbers) == (scenario, numbers):
                raise _err(zw, f"tests experiment {exp} on {zs.test} as #{j} does; drop one of them")
            if o.tag == zs.tag:
                raise _err(zw, f"its directory zero_shot_{zs.tag} is #{j}'s too ({o.scenario} and {scenario} have the "
                               "same directory name); give the scenes directories of different names")
        out.append(zs)
    return tuple(out)


def _check_args(where: str, command: str, base: list[str], extra: tuple[str, ...], owned: dict[str, str]) -> None:
    """``extra`` must not set what the sweep sets, and must parse as ``shail-sumo COMMAND`` arguments."""
    import contextlib
    import io

    for a in extra:
        flag = a.split("=", 1)[0]
        if flag in owned:
            raise _err(where, f"{flag} is set by the sweep; set it with the key {owned[flag]}, not in args")
    from shail_sumo.cli import build_parser, check_train_budget

    buf = io.StringIO()
    try:
        with contextlib.redirect_stderr(buf):
            ns = build_parser().parse_args([command, *base, *extra])
    except SystemExit:
        lines = [ln for ln in buf.getvalue().splitlines() if ln.strip()]
        msg = lines[-1].split("error: ", 1)[-1] if lines else "rejected"
        raise _err(where, f"{list(extra)} is not valid for 'shail-sumo {command}': {msg}") from None
    if command == "train":  # the rules 'train' applies after parsing, so that a bad config fails before any run
        try:
            check_train_budget(ns)
        except InputError as exc:
            raise _err(where, str(exc)) from None


def load_config(path: str | os.PathLike[str]) -> SweepConfig:
    """Read and validate a sweep config; a :class:`ConfigError` (one line naming the key) otherwise."""
    import tomllib

    path = Path(path)
    try:
        raw = tomllib.loads(path.read_text(encoding="utf-8"))
    except OSError as exc:
        raise InputError(f"--config {path}: cannot be read ({exc.strerror or type(exc).__name__}); pass a TOML "
                         "file such as scenarios/paper.toml") from None
    except tomllib.TOMLDecodeError as exc:
        raise ConfigError(f"{path}: not valid TOML ({exc}); see scenarios/paper.toml for the format") from None
    where = path.name
    for k in raw:
        if k not in TOP_KEYS:
            raise _unknown(where, k, TOP_KEYS)
    for section, keys in SECTION_KEYS.items():
        if section in raw:
            if not isinstance(raw[section], dict):
                raise _err(f"{where}: {section}", f"must be a table ([{section}])")
            for k in raw[section]:
                if k not in keys:
                    raise _unknown(f"{where}: [{section}]", k, keys)
    if "scenario" not in raw:
        raise _err(where, "no 'scenario'; add e.g. scenario = \"out/FT\" (a converted scenario directory)")
    scenario = _resolve_scenario(f"{where}: scenario", raw["scenario"])
    c_scenarios = _c_scenarios(f"{where}: c_scenarios", raw["c_scenarios"]) if "c_scenarios" in raw else ()
    experiments = _experiments(f"{where}: experiments", raw.get("experiments", ["A", "B"]))
    if "seeds" not in raw:
        raise _err(where, "no 'seeds'; add e.g. seeds = [1, 2, 3, 4, 5]")
    seeds = _seeds(f"{where}: seeds", raw["seeds"])
    train, ev, table = raw.get("train", {}), raw.get("eval", {}), raw.get("table", {})
    train_cpus = _cpus(f"{where}: [train] cpus", train.get("cpus", 1))
    eval_cpus = _cpus(f"{where}: [eval] cpus", ev.get("cpus", 1))
    train_args = _str_list(f"{where}: [train] args", train.get("args", []))
    eval_args = _str_list(f"{where}: [eval] args", ev.get("args", []))
    fmt = table.get("format", "md")
    if fmt not in ("md", "latex"):
        raise _err(f"{where}: [table] format", f"{fmt!r} is unknown; use \"md\" or \"latex\"")
    figure = table.get("figure", True)
    if not isinstance(figure, bool):
        raise _err(f"{where}: [table] figure", f"{figure!r} is not true or false")
    reuse_expert = ev.get("reuse_expert", False)
    if not isinstance(reuse_expert, bool):
        raise _err(f"{where}: [eval] reuse_expert", f"{reuse_expert!r} is not true or false")
    models_raw = raw.get("models")
    if not isinstance(models_raw, dict) or not models_raw:
        raise _err(where, "no models; add at least one [models.NAME] table with model = \"gail\" (or expert, idm, "
                          "sumo, bc, hail, shail)")
    models = []
    for name, m in models_raw.items():
        mw = f"{where}: models.{name}"
        if not re.fullmatch(r"[A-Za-z0-9_.-]+", name):
            raise _err(mw, "the name makes directory names: use letters, digits, '_', '-', '.'")
        if not isinstance(m, dict):
            raise _err(mw, "must be a table ([models.NAME] with model = ...)")
        for k in m:
            if k not in MODEL_KEYS:
                raise _unknown(mw, k, MODEL_KEYS)
        model = m.get("model", name)
        if model not in BASELINES + LEARNED:
            raise _err(f"{mw}.model", f"{model!r} is unknown; use one of {', '.join(BASELINES + LEARNED)}")
        learned = model in LEARNED
        if "kind" in m and m["kind"] != ("learned" if learned else "baseline"):
            raise _err(f"{mw}.kind", f"{m['kind']!r} does not fit model {model!r}, a "
                                     f"{'learned model' if learned else 'baseline'}; use kind = "
                                     f"\"{'learned' if learned else 'baseline'}\" or leave it out")
        if not learned:
            for k in ("steps", "args", "seeds", "cpus"):
                if k in m:
                    raise _err(f"{mw}.{k}", f"{model} is a baseline (evaluated once per experiment, not trained); "
                                            f"remove '{k}'")
        steps = m.get("steps")
        if steps is not None:
            if model == "bc":
                raise _err(f"{mw}.steps", "bc trains to early stopping, not for a number of steps; remove 'steps' "
                                          "(args = [\"--max-epochs\", \"N\"] caps its epochs)")
            if isinstance(steps, bool) or not isinstance(steps, int) or steps < 1:
                raise _err(f"{mw}.steps", f"{steps!r} is not a positive number of low-level steps; use e.g. 1000000")
        m_scen = _resolve_scenario(f"{mw}.scenario", m["scenario"]) if "scenario" in m else scenario
        m_exps = _experiments(f"{mw}.experiments", m["experiments"]) if "experiments" in m else experiments
        if "C" in m_exps:
            if not c_scenarios:
                raise _err(mw, "runs experiment C, which trains on several scenes, but the config has no "
                               "'c_scenarios'; add e.g. c_scenarios = [\"out/FT\", \"out/EP\"] or drop C from "
                               "experiments")
            if "scenario" in m:
                raise _err(f"{mw}.scenario", f"{m['scenario']!r} would be the scene of A and B only (C trains and "
                                             "tests on c_scenarios); remove 'scenario' or drop C from this model's "
                                             "experiments (and give C its own model)")
        _check_recordings(f"{mw}", m_scen, [e for e in m_exps if e != "C"])
        spec = ModelSpec(
            name=name, model=model, experiments=m_exps,
            seeds=(_seeds(f"{mw}.seeds", m["seeds"]) if "seeds" in m else seeds) if learned else (),
            steps=(steps if steps is not None else DEFAULT_STEPS) if model in RESUMABLE else None,
            train_args=train_args + _str_list(f"{mw}.args", m.get("args", [])) if learned else (),
            eval_args=eval_args + _str_list(f"{mw}.eval_args", m.get("eval_args", [])),
            train_cpus=_cpus(f"{mw}.cpus", m.get("cpus", train_cpus)),
            eval_cpus=_cpus(f"{mw}.eval_cpus", m.get("eval_cpus", eval_cpus)),
            scenario=m_scen)
        if learned:
            _check_args(f"{mw}.args", "train", ["--model", model], spec.train_args, TRAIN_OWNED)
        base = ["--model", model] if not learned else ["--run", "RUN"]
        _check_args(f"{mw}.eval_args", "evaluate", [*base, "--scenario", "S", "--out", "O"], spec.eval_args, EVAL_OWNED)
        models.append(spec)
    zero_shot = _zero_shot(f"{where}: [[zero_shot]]", raw["zero_shot"], models) if "zero_shot" in raw else ()
    return SweepConfig(str(path.resolve()), scenario, tuple(models), fmt, figure, c_scenarios, zero_shot,
                       reuse_expert)


def plan(cfg: SweepConfig, out: Path) -> list[Job]:
    """Every training run and evaluation of the config, training runs first (longest first), then the
    evaluations model by model, then the ``[[zero_shot]]`` tests."""
    out = Path(out).resolve()
    trains, evals = [], []
    for m in cfg.models:
        for exp in m.experiments:
            train_on = cfg.c_scenarios if exp == "C" else (m.scenario,)
            # (directory, scenario, what it tests): C tests on 004 of every scene, A and B on their one test
            tests = [(f"eval_{Path(s).name}", s, f"{Path(s).name} {TEST_RECORDING[exp]:03d}") for s in train_on] \
                if exp == "C" else [("eval", m.scenario, None)]
            if not m.learned:
                for sub, scen, test in tests:
                    d = out / exp / m.name / sub
                    evals.append(Job("eval", exp, m.name, m.model, None, str(d),
                                     ("evaluate", "--experiment", exp, "--model", m.model, "--scenario", scen,
                                      "--out", str(d), *m.eval_args), m.eval_cpus, test=test))
                continue
            for seed in m.seeds:
                d = out / exp / m.name / f"seed_{seed}"
                argv = ("train", "--model", m.model, "--experiment", exp, "--scenario", *train_on, "--seed", str(seed),
                        *(("--steps", str(m.steps)) if m.steps is not None else ()), "--out", str(d), *m.train_args)
                trains.append(Job("train", exp, m.name, m.model, seed, str(d), argv, m.train_cpus,
                                  resumable=m.model in RESUMABLE, steps=m.steps))
                for sub, scen, test in tests:
                    e = d / sub
                    evals.append(Job("eval", exp, m.name, m.model, seed, str(e),
                                     ("evaluate", "--experiment", exp, "--run", str(d), "--scenario", scen,
                                      "--out", str(e), *m.eval_args), m.eval_cpus, train_dir=str(d), test=test))
    by_name = {m.name: m for m in cfg.models}
    for z in cfg.zero_shot:
        recs = ("--recordings", z.recordings)
        for name in z.models:
            m = by_name[name]
            if not m.learned:
                d = out / z.experiment / m.name / f"zero_shot_{z.tag}"
                evals.append(Job("eval", z.experiment, m.name, m.model, None, str(d),
                                 ("evaluate", "--experiment", z.experiment, "--model", m.model, "--scenario",
                                  z.scenario, *recs, "--out", str(d), *m.eval_args), m.eval_cpus, test=z.test))
                continue
            for seed in m.seeds:
                d = out / z.experiment / m.name / f"seed_{seed}"
                e = d / f"zero_shot_{z.tag}"
                evals.append(Job("eval", z.experiment, m.name, m.model, seed, str(e),
                                 ("evaluate", "--experiment", z.experiment, "--run", str(d), "--scenario", z.scenario,
                                  *recs, "--out", str(e), *m.eval_args), m.eval_cpus, train_dir=str(d), test=z.test))
    trains.sort(key=lambda j: -(j.steps or 0) * (2 if j.model == "gail" else 1))  # longest first: shorter makespan
    return trains + (_reusing_expert(evals) if cfg.reuse_expert else evals)


def _test_set(job: Job) -> tuple:
    """An evaluation's test: its experiment, the scenario (read off its argv), what it tests beyond
    its experiment's own test (``job.test``: C's scene, a zero-shot entry's recordings) and the extra
    evaluate arguments (after ``--out DIR``). (The expert's episodes do not depend on the experiment;
    keeping it in the key has every evaluation reuse its own experiment's expert.)"""
    a = job.argv
    return job.experiment, a[a.index("--scenario") + 1], job.test, a[a.index("--out") + 2:]


def _reusing_expert(evals: list[Job]) -> list[Job]:
    """``evals`` with every evaluation of a test set the expert baseline evaluates (the first such
    expert evaluation) reusing its episodes: ``--expert-from`` and ``expert_dir``."""
    experts: dict[tuple, str] = {}
    for j in evals:
        if j.model == "expert":
            experts.setdefault(_test_set(j), j.dir)
    out = []
    for j in evals:
        src = experts.get(_test_set(j)) if j.model != "expert" else None
        out.append(replace(j, argv=(*j.argv, "--expert-from", src), expert_dir=src) if src else j)
    return out


# ------------------------------------------------------------------------------------- run state


def read_status(run_dir: str | os.PathLike[str]) -> str | None:
    """``done``, ``running``, ``failed: ...`` or None (never started)."""
    try:
        return (Path(run_dir) / STATUS).read_text(encoding="utf-8").strip() or None
    except OSError:
        return None


def is_done(job: Job) -> bool:
    if read_status(job.dir) != "done":
        return False
    return job.kind == "train" or (Path(job.dir) / "summary.json").is_file()


def checkpoint_steps(run_dir: str | os.PathLike[str]) -> int | None:
    """Low-level steps of the run's checkpoint (``checkpoint/state.json``), or None without one."""
    for sub in ("checkpoint", ".checkpoint.old"):  # .old: killed between the checkpoint's two renames
        try:
            return int(json.loads((Path(run_dir) / sub / "state.json").read_text())["steps"])
        except (OSError, ValueError, KeyError, TypeError):
            continue
    return None


def _write_status(run_dir: Path, text: str) -> None:
    tmp = run_dir / f".{STATUS}.tmp"
    tmp.write_text(text + "\n", encoding="utf-8")
    os.replace(tmp, run_dir / STATUS)


def _one_line(text: str) -> str:
    text = " ".join(text.split())
    return text[:500]


#: a Python exception's last traceback line, ``OSError: Error reading file ...``
EXCEPTION_LINE = re.compile(r"^(?:[A-Za-z_][\w.]*\.)?[A-Z]\w*(?:Error|Exception|Exit|Interrupt)\b(?::.*)?$")
#: what a process says when another one, the one with the real error, has died
SECONDARY = ("BrokenPipeError", "EOFError", "ConnectionResetError", "ConnectionRefusedError")
CLI_ERROR = re.compile(r"^shail-sumo [\w-]+: error: ")


def failure_reason(stderr_lines: Sequence[str], rc: int) -> str:
    """One line for a failed command's status, from its stderr: the CLI's own ``shail-sumo train:
    error: ...`` message if there is one, else the last exception that is not a broken pipe (a
    training env's, when the trainer only saw its worker's pipe break), else the last line."""
    lines = [ln.strip() for ln in stderr_lines if ln.strip()]
    cli = [ln for ln in lines if CLI_ERROR.match(ln)]
    exceptions = [ln for ln in lines if EXCEPTION_LINE.match(ln)]
    primary = [ln for ln in exceptions if not ln.startswith(SECONDARY)]
    if cli:
        reason = CLI_ERROR.sub("", cli[-1])
    elif primary or exceptions:
        reason = (primary or exceptions)[-1]
    elif lines:
        reason = lines[-1]
    else:
        reason = ""
    if rc < 0:
        import signal

        try:
            sig = signal.Signals(-rc).name
        except ValueError:
            sig = f"signal {-rc}"
        return f"the command was killed by {sig}" + (f"; last: {_one_line(reason)}" if reason else "")
    return _one_line(reason) if reason else f"the command exited with code {rc} and no message"


KEEP = ("train.log", "eval.log", "attempts.jsonl", "sweep_run.json", STATUS)


def _clean(run_dir: Path) -> None:
    """Before a fresh attempt: remove what an earlier, unfinished attempt left (its logs stay)."""
    for p in run_dir.iterdir():
        if p.name in KEEP:
            continue
        shutil.rmtree(p) if p.is_dir() and not p.is_symlink() else p.unlink()


def _child_argv(argv: Sequence[str]) -> list[str]:
    return [sys.executable, "-m", "shail_sumo.training.sweep", "--child", str(os.getpid()), *argv]


def execute(job: Job) -> dict[str, Any]:
    """Run one job here (inside a Ray task): skip it when done, resume or start it, record its status.

    The command runs in a child process that dies with this one (``PR_SET_PDEATHSIG``), so a
    killed driver, whose Ray workers die with it, leaves no training behind."""
    run_dir = Path(job.dir)
    if is_done(job):
        return {"status": "done", "mode": "skipped", "seconds": 0.0}
    run_dir.mkdir(parents=True, exist_ok=True)
    argv = list(job.argv)
    steps = checkpoint_steps(run_dir) if job.resumable else None
    if steps is not None and (run_dir / "config.json").is_file():
        mode = f"resume from checkpoint at {steps} low-level steps"
        argv = ["train", "--resume", str(run_dir)]
    else:
        mode = "fresh"
        _clean(run_dir)
    _write_status(run_dir, "running")
    attempts = run_dir / "attempts.jsonl"
    n = _attempts_started(attempts) + 1
    log_path = run_dir / f"{job.kind}.log"
    t0 = time.time()
    resumed_from = steps if mode != "fresh" else None
    with attempts.open("a", encoding="utf-8") as fh:  # a start line now: a killed attempt still counts
        fh.write(json.dumps({"event": "start", "attempt": n, "mode": mode, "resumed_from": resumed_from,
                             "host": socket.gethostname(), "node": _ray_node(), "start": round(t0, 3)}) + "\n")
    stderr_tail: list[str] = []
    exception_lines: list[str] = []
    with log_path.open("a", encoding="utf-8") as log:
        log.write(f"=== sweep attempt {n} on {socket.gethostname()} at {time.strftime('%Y-%m-%d %H:%M:%S')}: {mode}: "
                  f"shail-sumo {' '.join(argv)}\n")
        log.flush()
        env = {**os.environ, "PYTHONUNBUFFERED": "1"}
        proc = subprocess.Popen(_child_argv(argv), stdout=log, stderr=subprocess.PIPE, stdin=subprocess.DEVNULL,
                                env=env, text=True, errors="replace", bufsize=1)
        lock = threading.Lock()

        def pump() -> None:  # the log gets every line; the reason is picked from the last lines and exceptions
            for line in proc.stderr:
                with lock:
                    log.write(line)
                    log.flush()
                keep = EXCEPTION_LINE.match(line.strip()) or CLI_ERROR.match(line.strip())
                (exception_lines if keep else stderr_tail).append(line)
                del stderr_tail[:-20], exception_lines[:-50]

        reader = threading.Thread(target=pump, daemon=True)
        reader.start()
        rc = proc.wait()
        reader.join()
        seconds = time.time() - t0
        if rc == 0 and job.kind == "eval" and not (run_dir / "summary.json").is_file():
            rc, stderr_tail = 1, ["evaluate exited without writing summary.json"]
        reason = None if rc == 0 else failure_reason(exception_lines + stderr_tail[-1:], rc)
        log.write(f"=== sweep attempt {n}: {'done' if rc == 0 else 'failed: ' + reason} in {seconds:.1f} s\n")
    with attempts.open("a", encoding="utf-8") as fh:
        fh.write(json.dumps({"event": "end", "attempt": n, "seconds": round(seconds, 2), "rc": rc,
                             "reason": reason}) + "\n")
    _write_status(run_dir, "done" if rc == 0 else f"failed: {reason}")
    return {"status": "done" if rc == 0 else "failed", "reason": reason, "mode": mode, "seconds": seconds}


def read_attempts(path: str | os.PathLike[str]) -> list[dict[str, Any]]:
    """The lines of a run's ``attempts.jsonl`` (``event``: start, then end unless it was killed)."""
    try:
        lines = Path(path).read_text(encoding="utf-8").splitlines()
    except OSError:
        return []
    out = []
    for ln in lines:
        try:
            out.append(json.loads(ln))
        except ValueError:  # a line cut by a kill
            continue
    return out


def _ray_node() -> str | None:
    """The Ray node this task runs on (None outside Ray)."""
    try:
        import ray

        return ray.get_runtime_context().get_node_id() if ray.is_initialized() else None
    except Exception:  # noqa: BLE001 - only a label
        return None


def _attempts_started(path: Path) -> int:
    return sum(1 for a in read_attempts(path) if a.get("event") == "start")


def _child_main(argv: list[str]) -> int:
    """``python -m shail_sumo.training.sweep --child PARENT_PID ARGS``: ``shail-sumo ARGS``, in a
    process that is killed when its parent (the Ray worker) dies, and whose forked children
    (``SubprocVecEnv`` workers, evaluation workers) are killed when it dies: orphans of a killed
    training would otherwise live on, each holding the others' pipes open (Linux; elsewhere nothing
    is set up)."""
    parent = int(argv[0])
    if sys.platform.startswith("linux"):
        import ctypes
        import signal

        prctl = ctypes.CDLL(None, use_errno=True).prctl
        forking = {"pid": os.getpid()}

        def die_with_parent() -> None:
            prctl(1, int(signal.SIGKILL))  # PR_SET_PDEATHSIG

        def before_fork() -> None:
            forking["pid"] = os.getpid()

        def in_child() -> None:
            die_with_parent()
            if os.getppid() != forking["pid"]:  # the parent died before prctl
                os._exit(1)

        die_with_parent()
        os.register_at_fork(before=before_fork, after_in_child=in_child)
        if os.getppid() != parent:
            return 1
    from shail_sumo.cli import main

    return main(argv[1:])


# ------------------------------------------------------------------------------------------ driver


def _check_spec(job: Job) -> None:
    f = Path(job.dir) / "sweep_run.json"
    if not f.is_file():
        return
    try:
        old = json.loads(f.read_text())
    except ValueError:
        return
    if old != job.spec():
        diff = [a for a in old.get("argv", []) if a not in job.spec()["argv"]] or old.get("argv", [])
        raise ConfigError(f"{job.dir} was started by another config (its sweep_run.json has {' '.join(diff)}); "
                          "sweep into another --out, or delete that run directory to start it anew")


def _write_if_changed(path: Path, text: str) -> None:
    if not path.is_file() or path.read_text(encoding="utf-8") != text:
        path.write_text(text, encoding="utf-8")


def _lock(out: Path):
    import fcntl

    fh = (out / LOCK).open("a+")
    try:
        fcntl.flock(fh, fcntl.LOCK_EX | fcntl.LOCK_NB)
    except OSError:
        fh.seek(0)
        raise InputError(f"{out}: another sweep driver is running on it (pid {fh.read().strip() or '?'}); wait for it "
                         "or use another --out") from None
    fh.seek(0)
    fh.truncate()
    fh.write(f"{os.getpid()}\n")
    fh.flush()
    return fh


def _check_reachable(address: str) -> None:
    """A ``host:port`` address must accept a TCP connection (Ray itself retries for minutes)."""
    m = re.fullmatch(r"(?:\w+://)?\[?([^\]]+?)\]?:(\d+)", address.strip())
    if not m:
        return  # 'auto', or a form Ray resolves itself
    try:
        socket.create_connection((m.group(1), int(m.group(2))), timeout=10).close()
    except OSError as exc:
        raise InputError(f"--address {address}: nothing answers there ({exc.strerror or type(exc).__name__}); give "
                         "the head node's address (ray start --head prints it) or leave out --address") from None


def _start_ray(address: str | None, cpus: int | None):
    import logging

    os.environ.setdefault("RAY_USAGE_STATS_ENABLED", "0")
    import ray

    kw: dict[str, Any] = {"include_dashboard": False, "log_to_driver": False, "logging_level": logging.WARNING,
                          "configure_logging": True}
    if address:
        try:
            ray.init(address=address, **kw)
        except Exception as exc:  # noqa: BLE001 - any failure to join is the address's
            first = str(exc).strip().splitlines()[0] if str(exc).strip() else type(exc).__name__
            raise InputError(f"--address {address}: cannot join a Ray cluster there ({first}); start one with "
                             "'ray start --head' or leave out --address for a local Ray") from None
    else:
        ray.init(num_cpus=cpus or os.cpu_count() or 1, object_store_memory=128 * 2**20, **kw)
    return ray


def _largest_node_cpus(ray) -> float:
    return max((n.get("Resources", {}).get("CPU", 0.0) for n in ray.nodes() if n.get("Alive")), default=0.0)


def run_sweep(config: str | os.PathLike[str], out: str | os.PathLike[str], address: str | None = None,
              cpus: int | None = None, console=None) -> int:
    """Run (or continue) a sweep; 0 when every run and evaluation is done, 1 when any failed."""
    from rich.console import Console
    from rich.markup import escape
    from rich.progress import BarColumn, MofNCompleteColumn, Progress, TextColumn, TimeElapsedColumn

    cfg = load_config(config)
    if address and cpus is not None:
        raise InputError("--cpus sets the CPUs of the local Ray the sweep starts; a cluster (--address) has its own")
    if cpus is not None and cpus < 1:
        raise InputError(f"--cpus {cpus}: give at least 1")
    if address:
        _check_reachable(address)
    out = Path(out).resolve()
    jobs = plan(cfg, out)
    for j in jobs:
        _check_spec(j)
    out.mkdir(parents=True, exist_ok=True)
    lock = _lock(out)
    con = console or Console(soft_wrap=True)
    sweep: dict[str, Any] = {"config": cfg.path, "scenario": cfg.scenario}
    if cfg.c_scenarios:
        sweep["c_scenarios"] = list(cfg.c_scenarios)
    sweep["table"] = {"format": cfg.table_format, "figure": cfg.table_figure}
    sweep["models"] = [asdict(m) for m in cfg.models]
    if cfg.zero_shot:
        sweep["zero_shot"] = [asdict(z) for z in cfg.zero_shot]
    sweep["jobs"] = [j.record() for j in jobs]
    _write_if_changed(out / "sweep.json", json.dumps(sweep, indent=1) + "\n")

    trains = [j for j in jobs if j.kind == "train"]
    evals = [j for j in jobs if j.kind == "eval"]
    done = {j.dir for j in jobs if is_done(j)}
    todo = [j for j in jobs if j.dir not in done]
    failed: dict[str, str] = {}
    con.print(f"sweep {Path(cfg.path).name} -> {out}: {len(trains)} training runs, {len(evals)} evaluations; "
              f"{len(done)} already done, {len(todo)} to run")
    if todo:
        ray = _start_ray(address, cpus)
        try:
            need = max(j.cpus for j in todo)
            have = _largest_node_cpus(ray)
            if need > have:
                raise ConfigError(f"a task asks for {need:g} CPUs but the largest Ray node has {have:g}; lower "
                                  "[train] cpus / [eval] cpus (or the model's cpus) or give the sweep more (--cpus)")
            t_start = time.time()
            remote = ray.remote(max_retries=2)(execute)
            running: dict[Any, Job] = {}

            def submit(job: Job) -> None:
                spec = Path(job.dir) / "sweep_run.json"
                if not spec.is_file():
                    spec.parent.mkdir(parents=True, exist_ok=True)
                    spec.write_text(json.dumps(job.spec(), indent=1) + "\n")
                running[remote.options(num_cpus=job.cpus, name=job.key).remote(job)] = job

            waiting = []  # evaluations whose training run (or expert evaluation) is not done yet
            for j in todo:
                if any(d not in done for d in j.deps):
                    waiting.append(j)
                else:
                    submit(j)
            columns = (TextColumn("{task.description}"), BarColumn(), MofNCompleteColumn(), TimeElapsedColumn())
            with Progress(*columns, console=con) as bar:
                task = bar.add_task("sweep", total=len(todo))
                finished = 0
                while running:
                    bar.update(task, completed=finished, description=_describe(list(running.values()), t_start))
                    ready, _ = ray.wait(list(running), num_returns=1, timeout=1.0)
                    for ref in ready:
                        job = running.pop(ref)
                        finished += 1
                        try:
                            res = ray.get(ref)
                        except Exception as exc:  # the task itself died (its worker or node): recorded as failed
                            why = str(exc).strip().splitlines()[0] if str(exc).strip() else type(exc).__name__
                            res = {"status": "failed", "mode": "?", "seconds": 0.0,
                                   "reason": f"the Ray task died: {_one_line(why)}"}
                            Path(job.dir).mkdir(parents=True, exist_ok=True)
                            _write_status(Path(job.dir), f"failed: {res['reason']}")
                        if res["status"] == "done":
                            done.add(job.dir)
                            bar.console.print(f"[green]done[/] {escape(job.key)} ({escape(res['mode'])}, "
                                              f"{res['seconds']:.0f} s)")
                        else:
                            failed[job.dir] = res["reason"]
                            bar.console.print(f"[red]failed[/] {escape(job.key)}: {escape(res['reason'])}")
                        for w in [w for w in waiting if job.dir in w.deps]:
                            if job.dir not in done:  # what it waits for failed: not run
                                waiting.remove(w)
                                finished += 1
                            elif all(d in done for d in w.deps):
                                waiting.remove(w)
                                submit(w)
                bar.update(task, completed=finished, description="sweep")
        finally:
            ray.shutdown()
    n_failed_eval = sum(1 for j in evals if j.dir in failed or any(d in failed for d in j.deps))
    ok = write_table(cfg, out, [j for j in evals if j.dir in done], con)
    lock.close()
    n_train_failed = sum(1 for j in trains if j.dir in failed)
    con.print(f"{sum(1 for j in trains if j.dir in done)}/{len(trains)} training runs and "
              f"{sum(1 for j in evals if j.dir in done)}/{len(evals)} evaluations done"
              + (f"; [red]{n_train_failed} training run(s) and {n_failed_eval} evaluation(s) failed or not run[/] "
                 f"(shail-sumo sweep --status {out})" if failed else ""))
    return 1 if failed or not ok else 0


def _describe(jobs: Sequence[Job], since: float) -> str:
    """The progress bar's text: what runs now (status ``running`` written since ``since``), with steps."""
    now = []
    for j in jobs:
        try:
            if read_status(j.dir) == "running" and (Path(j.dir) / STATUS).stat().st_mtime >= since - 1:
                s = checkpoint_steps(j.dir) if j.kind == "train" and j.steps else None
                now.append(j.key + (f" {s:,}/{j.steps:,}" if s is not None else ""))
        except OSError:
            continue
    shown = "; ".join(now[:3]) + ("; ..." if len(now) > 3 else "")
    return f"sweep: {len(now)} running, {len(jobs) - len(now)} queued" + (f" ({shown})" if shown else "")


def write_table(cfg: SweepConfig, out: Path, evals: Sequence[Job], con) -> bool:
    """``OUT/table.md`` (or ``.tex``), ``table.json`` and ``table.png`` from the finished evaluations."""
    if not evals:
        return True
    from shail_sumo.evaluation.table import collect, render

    dirs = [Path(j.dir) for j in evals]
    results = collect(dirs)
    text = render(results, cfg.table_format)
    _write_if_changed(out / ("table.md" if cfg.table_format == "md" else "table.tex"), text)
    table_json = json.dumps(results, indent=1, sort_keys=True) + "\n"
    changed = not (out / "table.json").is_file() or (out / "table.json").read_text(encoding="utf-8") != table_json
    _write_if_changed(out / "table.json", table_json)
    print(text, end="", file=con.file, flush=True)
    if cfg.table_figure and (changed or not (out / "table.png").is_file()):
        try:
            from shail_sumo.evaluation.figures import results_figure

            results_figure(results, dirs, out / "table.png")
        except Exception as exc:  # noqa: BLE001 - the table stands without its figure
            from rich.markup import escape

            con.print(f"[red]table figure failed:[/] {type(exc).__name__}: {escape(_one_line(str(exc)))}")
            return False
    return True


# ------------------------------------------------------------------------------------------ status


def tested_on(job: Job) -> str:
    """What an evaluation tests: ``FT 000`` (A), ``FT 004`` (B), ``EP 004`` (C), ``EP 000-004 (zero-shot)``."""
    if job.test:
        return job.test
    try:
        scenario = job.argv[job.argv.index("--scenario") + 1]
        return f"{Path(scenario).name} {TEST_RECORDING[job.experiment]:03d}"
    except (ValueError, IndexError, KeyError):
        return "?"


def status_rows(out: str | os.PathLike[str]) -> list[dict[str, Any]]:
    """One row per evaluation of the sweep in ``OUT`` (``test``: what it tests; ``own_test``: whether
    that is its experiment's one test, A's or B's), and one per training run without any; a training
    run's state and steps are in the first of its rows only."""
    out = Path(out)
    f = out / "sweep.json"
    if not f.is_file():
        raise InputError(f"{out}: not a sweep directory (no sweep.json); pass the --out of 'shail-sumo sweep'")
    try:
        jobs = [Job(**{**j, "argv": tuple(j["argv"])}) for j in json.loads(f.read_text())["jobs"]]
    except (ValueError, KeyError, TypeError):
        raise InputError(f"{f}: unreadable; run the sweep again to rewrite it") from None
    order = {m["name"]: k for k, m in enumerate(json.loads(f.read_text()).get("models", []))}
    jobs.sort(key=lambda j: (j.experiment, order.get(j.name, 99), -1 if j.seed is None else j.seed))
    evals: dict[str, list[Job]] = {}
    for j in jobs:
        if j.kind == "eval" and j.train_dir:
            evals.setdefault(j.train_dir, []).append(j)
    rows = []
    for j in jobs:
        if j.kind == "eval" and j.train_dir:
            continue
        train: str | None = None
        steps: str | None = None
        if j.kind == "train":
            train = read_status(j.dir) or "pending"
            s = checkpoint_steps(j.dir)
            steps = f"{s:,}/{j.steps:,}" if j.steps and s is not None else (f"0/{j.steps:,}" if j.steps else None)
        for k, ev in enumerate([j] if j.kind == "eval" else evals.get(j.dir) or [None]):
            row = {"experiment": j.experiment, "model": j.name, "seed": j.seed,
                   "train": train if k == 0 else None, "steps": steps if train and k == 0 else None,
                   "test": None, "own_test": True, "eval": None, "success": None}
            if ev is not None:
                row["test"], row["own_test"] = tested_on(ev), ev.test is None
                # not started: pending while what it waits for (its training run, the expert evaluation
                # it reuses) may still come; not run once one of those failed
                waits = [read_status(d) or "pending" for d in ev.deps]
                row["eval"] = read_status(ev.dir) or \
                    ("pending" if all(w in ("done", "running", "pending") for w in waits) else "not run")
                try:
                    row["success"] = 100.0 * json.loads((Path(ev.dir) / "summary.json").read_text())["success_rate"]
                except (OSError, ValueError, KeyError, TypeError):
                    pass
            rows.append(row)
    return rows


def print_status(out: str | os.PathLike[str], console=None) -> int:
    from rich.console import Console
    from rich.markup import escape
    from rich.table import Table

    rows = status_rows(out)
    tests = not all(r["own_test"] for r in rows)  # the column only where C or zero-shot tests are
    t = Table(title=f"sweep {out}")
    for col, just in (("exp", "left"), ("model", "left"), ("seed", "right"), ("train", "left"),
                      ("steps", "right"), *((("tested on", "left"),) if tests else ()), ("eval", "left"),
                      ("success %", "right")):
        if not tests:
            t.add_column(col, justify=just)
        else:  # narrow terminals: the extra column folds rather than cut the model names short
            t.add_column(col, justify=just, min_width=max(len(r["model"]) for r in rows) if col == "model" else None,
                         overflow="fold" if col == "tested on" else "ellipsis")

    def fmt(s: str | None) -> str:
        if s is None:
            return "-"
        colour = {"done": "green", "running": "yellow"}.get(s, "red" if s.startswith("failed") else "")
        return f"[{colour}]{escape(s)}[/]" if colour else escape(s)

    for r in rows:
        t.add_row(r["experiment"], escape(r["model"]), "-" if r["seed"] is None else str(r["seed"]),
                  fmt(r["train"]) if r["train"] or r["test"] is None or r["seed"] is None else '"',
                  r["steps"] or "-", *((escape(r["test"] or "-"),) if tests else ()), fmt(r["eval"]),
                  "-" if r["success"] is None else f"{r['success']:.1f}")
    con = console or Console()
    con.print(t)
    counts: dict[str, int] = {}
    for r in rows:
        for k in ("train", "eval"):
            if r[k]:
                key = "failed" if r[k].startswith("failed") else r[k]
                counts[key] = counts.get(key, 0) + 1
    con.print(", ".join(f"{v} {k}" for k, v in sorted(counts.items())) + " (training runs and evaluations)")
    return 0


if __name__ == "__main__":  # pragma: no cover - the child process of a task
    if len(sys.argv) > 2 and sys.argv[1] == "--child":
        sys.exit(_child_main(sys.argv[2:]))
    sys.exit("usage: shail-sumo sweep --config CONFIG --out OUT (this module runs as a sweep task's child only)")
