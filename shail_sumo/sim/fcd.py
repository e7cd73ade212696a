"""Export one episode as SUMO floating-car data, written by SUMO's own ``--fcd-output``.

SUMO time equals recorded time (``timestamp_ms / 1000``) in this mode: timestep t holds every vehicle
at its pose of recorded time t (x, y are SUMO's front-bumper positions, angle navigational degrees).
"""

from __future__ import annotations

import os
import tempfile
from pathlib import Path
from typing import Callable, Sequence

import numpy as np

from shail_sumo.errors import InputError
from shail_sumo.sim.cosim import CoSimConfig, CoSimulation
from shail_sumo.sim.path import A_MAX

#: A policy maps (step index, simulation) to an acceleration in m/s^2.
Policy = Callable[[int, CoSimulation], float]


def expert_policy(k: int, sim: CoSimulation) -> float:
    """The recorded ego's derived accelerations (see :func:`shail_sumo.sim.path.expert_accelerations`)."""
    return sim.expert_accel()


def idle_policy(k: int, sim: CoSimulation) -> float:
    """Zero acceleration: the ego keeps its initial speed."""
    return 0.0


def export_fcd(scenario: Path, recording: int, ego: int, policy: Policy, out: Path, geo: bool = False,
               reactive: bool = True, max_steps: int = 10_000) -> dict:
    """Run one episode and write its FCD trace to ``out`` atomically; returns a summary."""
    out = Path(out)
    if out.suffix not in (".xml", ".gz"):
        raise InputError(f"--out {out}: give an .xml (or .xml.gz) file name")
    out.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp_name = tempfile.mkstemp(prefix=f".{out.name}.", suffix=".xml" if out.suffix == ".xml" else ".xml.gz",
                                    dir=out.parent)
    os.close(fd)
    tmp = Path(tmp_name)
    sim = CoSimulation(scenario, [recording], CoSimConfig(reactive=reactive, fcd_file=tmp, fcd_geo=geo))
    steps = 0
    collided = False
    try:
        res = sim.reset(recording, ego)
        while steps < max_steps:
            a = float(np.clip(policy(steps, sim), -A_MAX, A_MAX))
            res = sim.step(a)
            steps += 1
            collided = res.collision.ego_collided
            if collided or res.reached_end or sim.frame + 1 >= sim.rec.frame_end:
                break
        summary = {"steps": steps, "t_start": (sim.frame - steps) * 0.1, "t_end": sim.frame * 0.1,
                   "collided": collided, "reached_end": bool(res.reached_end),
                   "handovers": sim.handover_total}
        sim.close()
        tmp.replace(out)
    except BaseException:
        sim.close()
        tmp.unlink(missing_ok=True)
        raise
    return summary


#: the columns of a batch export's ``summary.csv``, one row per ego
BATCH_COLUMNS = ("ego", "status", "steps", "t_start", "t_end", "collided", "reached_end", "handovers", "file", "error")


def export_fcd_batch(scenario: Path, recording: int, egos: Sequence[int], policy_factory: Callable[[], Policy],
                     out_dir: Path, geo: bool = False, reactive: bool = True, jobs: int = 1,
                     progress: Callable[[int, int, dict], None] | None = None) -> list[dict]:
    """One FCD trace per ego into ``out_dir`` (``fcd_rNNN_eID.xml``), each episode in its own child
    process, so that one ego's failure, a crash inside SUMO included, is that ego's row of the
    summary (``status`` ``failed``, the reason in ``error``) and the others go on. Writes
    ``summary.csv`` and ``summary.json`` last; returns the rows in ego order."""
    from shail_sumo.isolation import map_isolated
    from shail_sumo.sim.data import load_recording

    rec = load_recording(scenario, recording)
    for ego in egos:  # every ego checked before anything is written
        rec.index_of(int(ego))
        if int(ego) not in rec.vehicles:
            raise InputError(f"--egos: track {ego} of recording {recording:03d} has no route (map matching failed); "
                             "leave it out or use --egos all (routed tracks only)")
    out_dir = Path(out_dir)
    out_dir.mkdir(parents=True, exist_ok=True)
    suffix = ".xml"

    def one(ego: int) -> dict:
        return export_fcd(scenario, recording, ego, policy_factory(), out_dir / f"fcd_r{recording:03d}_e{ego}{suffix}",
                          geo=geo, reactive=reactive)

    rows: dict[int, dict] = {}
    for ego, outcome in map_isolated(one, [int(e) for e in egos], jobs=jobs):
        name = f"fcd_r{recording:03d}_e{ego}{suffix}"
        if outcome.ok:
            row = {"ego": ego, "status": "ok", **outcome.value, "file": name, "error": ""}
        else:  # a child that died left its temporary trace (export_fcd's ".NAME.*"): nothing half-written stays
            for tmp in out_dir.glob(f".{name}.*"):
                tmp.unlink(missing_ok=True)
            row = {"ego": ego, "status": "failed", "steps": "", "t_start": "", "t_end": "", "collided": "",
                   "reached_end": "", "handovers": "", "file": "", "error": outcome.error}
        rows[ego] = row
        if progress is not None:
            progress(len(rows), len(egos), row)
    ordered = [rows[int(e)] for e in egos]
    for name, write in (("summary.csv", _write_csv), ("summary.json", _write_json)):
        tmp = out_dir / f".{name}.tmp"
        write(tmp, ordered)
        tmp.replace(out_dir / name)
    return ordered


def _write_csv(path: Path, rows: list[dict]) -> None:
    import csv

    with open(path, "w", newline="") as fh:
        w = csv.DictWriter(fh, fieldnames=BATCH_COLUMNS)
        w.writeheader()
        for r in rows:
            w.writerow({k: r.get(k, "") for k in BATCH_COLUMNS})


def _write_json(path: Path, rows: list[dict]) -> None:
    import json

    path.write_text(json.dumps(rows, indent=1) + "\n")
