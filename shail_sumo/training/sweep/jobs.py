"""The runs a sweep config plans: one :class:`Job` per training run and per evaluation, each the
command line of the ordinary ``shail-sumo train`` / ``shail-sumo evaluate`` command (:func:`plan`)."""

from __future__ import annotations

from dataclasses import asdict, dataclass, replace
from pathlib import Path
from typing import Any

from shail_sumo.training.sweep.config import RESUMABLE, TEST_RECORDING, SweepConfig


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


#: an evaluation's test: experiment, scenario, what it tests beyond its experiment's test, extra arguments
TestSet = tuple[str, str, str | None, tuple[str, ...]]


def _test_set(job: Job) -> TestSet:
    """An evaluation's test: its experiment, the scenario (read off its argv), what it tests beyond
    its experiment's own test (``job.test``: C's scene, a zero-shot entry's recordings) and the extra
    evaluate arguments (after ``--out DIR``). (The expert's episodes do not depend on the experiment;
    keeping it in the key has every evaluation reuse its own experiment's expert.)"""
    a = job.argv
    return job.experiment, a[a.index("--scenario") + 1], job.test, a[a.index("--out") + 2:]


def _reusing_expert(evals: list[Job]) -> list[Job]:
    """``evals`` with every evaluation of a test set the expert baseline evaluates (the first such
    expert evaluation) reusing its episodes: ``--expert-from`` and ``expert_dir``."""
    experts: dict[TestSet, str] = {}
    for j in evals:
        if j.model == "expert":
            experts.setdefault(_test_set(j), j.dir)
    out = []
    for j in evals:
        src = experts.get(_test_set(j)) if j.model != "expert" else None
        out.append(replace(j, argv=(*j.argv, "--expert-from", src), expert_dir=src) if src else j)
    return out
