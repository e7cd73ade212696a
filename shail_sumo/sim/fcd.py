"""Export one episode as SUMO floating-car data, written by SUMO's own ``--fcd-output``.

SUMO time equals recorded time (``timestamp_ms / 1000``) in this mode: timestep t holds every vehicle
at its pose of recorded time t (x, y are SUMO's front-bumper positions, angle navigational degrees).
"""

from __future__ import annotations

import os
import tempfile
from pathlib import Path
from typing import Callable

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
