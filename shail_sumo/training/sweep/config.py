"""A sweep's config file, read and checked: :func:`load_config` gives the :class:`SweepConfig` (its
models as :class:`ModelSpec`, its ``[[zero_shot]]`` tests as :class:`ZeroShot`) or a
:class:`ConfigError` of one line naming the key. The format: :mod:`shail_sumo.training.sweep`."""

from __future__ import annotations

import difflib
import os
import re
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Sequence

from shail_sumo.commands import TrainBudget, command_parser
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
    """A sweep config, checked: its scenarios resolved to absolute paths, its models' defaults filled in."""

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
    buf = io.StringIO()
    try:
        with contextlib.redirect_stderr(buf):
            ns = command_parser(command).parse_args([*base, *extra])
    except SystemExit:
        lines = [ln for ln in buf.getvalue().splitlines() if ln.strip()]
        msg = lines[-1].split("error: ", 1)[-1] if lines else "rejected"
        raise _err(where, f"{list(extra)} is not valid for 'shail-sumo {command}': {msg}") from None
    if command == "train":  # the rules 'train' applies after parsing, so that a bad config fails before any run
        try:
            TrainBudget.from_args(ns)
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
