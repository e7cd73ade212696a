"""The training workers: ``ShailSumoEnv`` in ``SubprocVecEnv`` processes, on one scene or several.

libsumo runs one simulation per process, so a run that trains on several scenes (experiment C: FT
and EP) gives each worker one scene: worker ``i`` simulates ``scenarios[i % len(scenarios)]`` on
``recordings`` of it, and the rollouts mix the scenes in that ratio. With one scene this is exactly
SB3's ``make_vec_env`` (same per-rank seeding, ``Monitor`` and wrapper order), so single-scene runs
are unchanged.
"""

from __future__ import annotations

import os
from pathlib import Path
from typing import TYPE_CHECKING, Callable, Sequence

from shail_sumo.errors import ConfigError

if TYPE_CHECKING:
    from shail_sumo.sim.cosim_types import CoSimConfig


def scenario_list(scenario: str | os.PathLike[str] | Sequence[str | os.PathLike[str]]) -> list[str]:
    """``scenario`` as a list of directories (a run's ``config.json`` holds a string for one scene,
    a list for several)."""
    if isinstance(scenario, (str, os.PathLike)):
        return [str(scenario)]
    out = [str(s) for s in scenario]
    if not out:
        raise ConfigError("no training scenario given; pass at least one converted scenario directory")
    if len(set(Path(s).resolve() for s in out)) != len(out):
        raise ConfigError(f"training scenarios {out} name one directory twice; give each scene once")
    return out


def scenario_value(scenarios: Sequence[str]) -> str | list[str]:
    """What a run's ``config.json`` stores: the directory for one scene, the list for several."""
    return scenarios[0] if len(scenarios) == 1 else list(scenarios)


def training_venv(scenarios: Sequence[str], recordings: Sequence[int], n_envs: int, seed: int, time_limit_s: float,
                  wrapper_class: Callable | None = None, wrapper_kwargs: dict | None = None, reactive: bool = True,
                  cosim: CoSimConfig | None = None):
    """``n_envs`` forked ``SubprocVecEnv`` workers of ``ShailSumoEnv`` (the reactive world, or pure
    replay with ``reactive=False``; ``cosim``: the co-simulation's settings instead, e.g. SUMO-driven
    traffic), worker
    ``i`` on ``scenarios[i % len(scenarios)]``; seeded as ``make_vec_env(..., seed=seed)``."""
    from stable_baselines3.common.monitor import Monitor
    from stable_baselines3.common.vec_env import SubprocVecEnv

    from shail_sumo.envs.shail_env import ShailSumoEnv

    if len(scenarios) > n_envs:
        raise ConfigError(f"{len(scenarios)} training scenarios need at least as many workers (n_envs={n_envs})")

    def make(rank: int) -> Callable:
        kwargs = {"scenario": str(scenarios[rank % len(scenarios)]), "recordings": list(recordings),
                  "reactive": reactive if cosim is None else cosim.reactive, "time_limit_s": time_limit_s,
                  "cosim": cosim}

        def init():
            env = ShailSumoEnv(**kwargs)
            env.action_space.seed(seed + rank)
            env = Monitor(env)
            if wrapper_class is not None:
                env = wrapper_class(env, **(wrapper_kwargs or {}))
            return env

        return init

    venv = SubprocVecEnv([make(i) for i in range(n_envs)], start_method="fork")
    venv.seed(seed)
    return venv
