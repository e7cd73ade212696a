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

The package, by what it does: :mod:`.config` reads and checks the config file, :mod:`.jobs` plans
its runs (:func:`plan`), :mod:`.tasks` runs one of them as a Ray task (in a process of its own,
through :mod:`.child`), :mod:`.state` keeps what a run directory says of its run (done,
interrupted, failed; the checkpoint it resumes from), :mod:`.driver` runs the sweep
(:func:`run_sweep`) and :mod:`.report` writes the table and prints ``--status``.
"""

from __future__ import annotations

from shail_sumo.training.sweep.config import (
    BASELINES,
    DEFAULT_STEPS,
    EVAL_OWNED,
    EXPERIMENT_RECORDINGS,
    EXPERIMENTS,
    LEARNED,
    MODEL_KEYS,
    RESUMABLE,
    SECTION_KEYS,
    TEST_RECORDING,
    TOP_KEYS,
    TRAIN_OWNED,
    ZERO_SHOT_KEYS,
    ModelSpec,
    SweepConfig,
    ZeroShot,
    load_config,
)
from shail_sumo.training.sweep.driver import LOCK, run_sweep
from shail_sumo.training.sweep.jobs import Job, plan
from shail_sumo.training.sweep.report import print_status, status_rows, tested_on, write_table
from shail_sumo.training.sweep.state import (
    CLI_ERROR,
    EXCEPTION_LINE,
    KEEP,
    SECONDARY,
    STATUS,
    checkpoint_steps,
    failure_reason,
    is_done,
    read_attempts,
    read_status,
)
from shail_sumo.training.sweep.tasks import execute

__all__ = [
    "BASELINES",
    "CLI_ERROR",
    "DEFAULT_STEPS",
    "EVAL_OWNED",
    "EXCEPTION_LINE",
    "EXPERIMENT_RECORDINGS",
    "EXPERIMENTS",
    "KEEP",
    "LEARNED",
    "LOCK",
    "MODEL_KEYS",
    "RESUMABLE",
    "SECONDARY",
    "SECTION_KEYS",
    "STATUS",
    "TEST_RECORDING",
    "TOP_KEYS",
    "TRAIN_OWNED",
    "ZERO_SHOT_KEYS",
    "Job",
    "ModelSpec",
    "SweepConfig",
    "ZeroShot",
    "checkpoint_steps",
    "execute",
    "failure_reason",
    "is_done",
    "load_config",
    "plan",
    "print_status",
    "read_attempts",
    "read_status",
    "run_sweep",
    "status_rows",
    "tested_on",
    "write_table",
]
