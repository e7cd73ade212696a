"""FCD traces of the evaluation's episodes, for every model ``evaluate`` takes.

``shail-sumo export-fcd`` runs the same episodes as ``shail-sumo evaluate`` (same env, agents, time
limit, traffic mode and egos: :func:`shail_sumo.evaluation.evaluate.episode_setup`) with SUMO's own
``--fcd-output`` on. Each episode runs in a SUMO session of its own that starts at the ego's first
frame, so that FCD time is recorded time (timestep t holds every vehicle at its pose of recorded time
t; x, y are SUMO's front-bumper positions, angle navigational degrees). A trace is written to a
temporary file beside its target and renamed when the episode ends, with the permissions the user's
umask gives new files: a trace is there complete or not at all.
"""

from __future__ import annotations

import os
import tempfile
from concurrent.futures import ThreadPoolExecutor
from dataclasses import replace
from pathlib import Path
from typing import Callable, Sequence

from shail_sumo.errors import InputError
from shail_sumo.evaluation.evaluate import EvalConfig, episode_setup, run_episode

#: what ``policy`` may name besides the evaluation's model: ``"idle"`` (zero acceleration), or a
#: bare continuous-action SB3 checkpoint file acting on the ``"shail"`` observation
IDLE = "idle"
#: the columns of a batch export's ``summary.csv``, one row per ego
BATCH_COLUMNS = ("ego", "status", "steps", "t_start", "t_end", "collided", "ego_at_fault", "reached_end",
                 "handovers", "induced_collision", "file", "error")


def trace_name(recording: int, ego: int) -> str:
    """The file name of one ego's trace in a batch export."""
    return f"fcd_r{recording:03d}_e{ego}.xml"


def _new_file_mode() -> int:
    mask = os.umask(0o022)
    os.umask(mask)
    return 0o666 & ~mask


def _zero_agent(env, obs, info) -> float:
    return 0.0


def _setup(cfg: EvalConfig, policy: str | None) -> tuple:
    """The env and ``ego -> (EpisodeRecord, decisions)`` of ``cfg``'s model, or of ``policy``
    (:data:`IDLE` or a checkpoint file) driving the ego on its path."""
    if policy is None:
        return episode_setup(cfg, cfg.model)
    if policy == IDLE:
        env, _ = episode_setup(replace(cfg, model="expert"), "expert")
        return env, lambda ego: run_episode(env, _zero_agent, ego, cfg.recording)
    from shail_sumo.policies.loading import load_sb3_model, require_action_space
    from shail_sumo.training.gail import gail_agent

    sb3 = load_sb3_model(Path(policy))
    require_action_space(sb3, Path(policy), "continuous")
    env, _ = episode_setup(replace(cfg, model="expert"), "expert")
    agent = gail_agent(sb3)
    return env, lambda ego: run_episode(env, agent, ego, cfg.recording)


def export_setup(cfg: EvalConfig, out: Path, geo: bool = False, policy: str | None = None,
                 single: bool = False) -> Callable[[], Callable[[int], dict]]:
    """A setup for :func:`~shail_sumo.isolation.run_in_worker`: in the worker, builds the env and the
    model once and returns ``ego -> summary row`` that runs the ego's episode and writes its trace
    (into the directory ``out``, or with ``single`` to the file ``out``)."""

    def setup() -> Callable[[int], dict]:
        env, run = _setup(cfg, policy)
        sim = env.unwrapped.sim
        sim.close()  # each episode opens its own session at the ego's first frame
        mode = _new_file_mode()

        def one(ego: int) -> dict:
            target = Path(out) if single else Path(out) / trace_name(cfg.recording, ego)
            fd, tmp_name = tempfile.mkstemp(prefix=f".{target.name}.", suffix=".xml", dir=target.parent)
            os.close(fd)
            tmp = Path(tmp_name)
            sim.config = replace(sim.config, fcd_file=tmp, fcd_geo=geo)
            try:
                record, _ = run(int(ego))
                sim.close()
                os.chmod(tmp, mode)
                tmp.replace(target)
            except BaseException:
                sim.close()
                tmp.unlink(missing_ok=True)
                raise
            return {"ego": int(ego), "status": "ok", "steps": len(record.t) - 1, "t_start": round(float(record.t[0]), 1),
                    "t_end": round(float(record.t[-1]), 1), "collided": bool(record.collided),
                    "ego_at_fault": bool(record.ego_at_fault), "reached_end": bool(record.success_end),
                    "handovers": int(record.handovers), "induced_collision": bool(record.induced_collision),
                    "file": target.name, "error": ""}

        return one

    return setup


def check_model(cfg: EvalConfig, policy: str | None = None) -> None:
    """Load the model once in a child process, so that a bad run or checkpoint is an
    :class:`InputError` before any episode runs."""
    from shail_sumo.isolation import run_isolated

    if policy == IDLE or (policy is None and cfg.model in ("expert", "idm", "sumo")):
        return

    def load() -> bool:
        env, _ = _setup(cfg, policy)
        env.close()
        return True

    res = run_isolated(load)
    if not res.ok:
        raise InputError(f"{policy or cfg.run_dir}: {res.error}")


def export_one(cfg: EvalConfig, ego: int, out: Path, geo: bool = False, policy: str | None = None) -> dict:
    """One ego's episode into the trace file ``out`` (.xml); returns its summary row."""
    from shail_sumo.isolation import run_in_worker

    out = Path(out)
    if out.suffix != ".xml":
        raise InputError(f"--out {out}: give an .xml file name")
    out.parent.mkdir(parents=True, exist_ok=True)
    got: dict[int, dict] = {}
    failed = run_in_worker(export_setup(cfg, out, geo, policy, single=True), [int(ego)],
                           lambda e, row: got.__setitem__(e, row))
    if failed:
        raise InputError(f"ego {ego}: the episode failed: {failed[int(ego)]}")
    return got[int(ego)]


def export_batch(cfg: EvalConfig, egos: Sequence[int], out_dir: Path, geo: bool = False,
                 policy: str | None = None, jobs: int = 1,
                 progress: Callable[[int, int, dict], None] | None = None) -> list[dict]:
    """One trace per ego into ``out_dir`` (:func:`trace_name`), in ``jobs`` worker processes (each
    builds the env and model once); an episode whose worker dies (a crash inside SUMO) is that
    ego's row (``status`` ``failed``, the reason in ``error``) and a fresh worker goes on. Writes
    ``summary.csv`` and ``summary.json`` last; returns the rows in ego order."""
    import threading

    from shail_sumo.isolation import run_in_worker

    out_dir = Path(out_dir)
    out_dir.mkdir(parents=True, exist_ok=True)
    egos = [int(e) for e in egos]
    rows: dict[int, dict] = {}
    lock = threading.Lock()

    def got(ego: int, row: dict) -> None:
        with lock:
            rows[ego] = row
            if progress is not None:
                progress(len(rows), len(egos), row)

    def chunk(part: list[int]) -> dict[int, str]:
        return run_in_worker(export_setup(cfg, out_dir, geo, policy), part, got)

    parts = [egos[i::jobs] for i in range(max(1, min(jobs, len(egos))))]
    with ThreadPoolExecutor(len(parts)) as pool:
        failures = [f for res in pool.map(chunk, parts) for f in res.items()]
    for ego, reason in failures:
        for tmp in out_dir.glob(f".{trace_name(cfg.recording, ego)}.*"):
            tmp.unlink(missing_ok=True)
        got(ego, {"ego": ego, "status": "failed", **{k: "" for k in BATCH_COLUMNS[2:-1]}, "error": reason})
    ordered = [rows[e] for e in egos]
    _write_summaries(out_dir, ordered)
    return ordered


def _write_summaries(out_dir: Path, rows: list[dict]) -> None:
    import csv
    import json

    tmp = out_dir / ".summary.csv.tmp"
    with open(tmp, "w", newline="") as fh:
        w = csv.DictWriter(fh, fieldnames=BATCH_COLUMNS)
        w.writeheader()
        for r in rows:
            w.writerow({k: r.get(k, "") for k in BATCH_COLUMNS})
    tmp.replace(out_dir / "summary.csv")
    tmp = out_dir / ".summary.json.tmp"
    tmp.write_text(json.dumps(rows, indent=1) + "\n")
    tmp.replace(out_dir / "summary.json")
