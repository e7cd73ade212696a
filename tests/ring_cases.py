"""Egos that stop on the synthetic roundabout, the case the traffic modes' tests share."""

from __future__ import annotations

import math

import numpy as np

from shail_sumo.paths import SYNTHETIC_SCENARIO
from shail_sumo.sim.cosim import CoSimConfig, CoSimulation


def wrap(a: float) -> float:
    """An angle difference in [-pi, pi)."""
    return (a + math.pi) % (2 * math.pi) - math.pi


def stop_case(config: CoSimConfig, stop_at: float, n_egos: int = 40,
              decel: float = -10.0) -> list[tuple[int, bool, int, float, bool]]:
    """The first ``n_egos`` egos of the synthetic scene's recording 000, each braking with ``decel``
    once it has covered ``stop_at`` of its path (its paths run entry -> ring -> exit, so about 0.5
    stops it inside the ring), in the traffic of ``config``.

    Returns per ego: (ego, hit by another vehicle (not at fault)?, handovers, heading difference to
    the hitter in degrees, a handed-over follower came to a stop?)."""
    sim = CoSimulation(SYNTHETIC_SCENARIO, [0], config)
    out = []
    try:
        for ego in sim.data[0].egos()[:n_egos]:
            sim.reset(0, int(ego))
            hit, dh, stopped_behind = False, 0.0, False
            for _ in range(300):
                braking = sim.ego_s >= stop_at * sim.ego_path.length
                res = sim.step(decel if braking else 0.0)
                c = res.collision
                if c.ego_collided and not c.ego_at_fault:
                    snap = res.snapshot
                    j = int(np.flatnonzero(snap.ids == c.not_at_fault_ids[0])[0])
                    dh = abs(math.degrees(wrap(float(snap.heading[j]) - snap.ego_heading)))
                    hit = True
                    break
                if c.ego_collided or res.reached_end:
                    break
                if braking and sim.ego_v == 0.0 and sim.reactive:
                    stopped_behind = stopped_behind or any(r.v < 0.05 for r in sim.reactive.values())
            out.append((int(ego), hit, sim.handover_total, dh, stopped_behind))
    finally:
        sim.close()
    return out
