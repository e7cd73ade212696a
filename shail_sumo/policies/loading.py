"""Load trained policies from checkpoints (Stable-Baselines3 ``.zip`` files).

Heavy imports (torch, SB3) happen only here, inside the functions.
"""

from __future__ import annotations

from pathlib import Path
from typing import Callable

import numpy as np

from shail_sumo.errors import InputError

#: SB3 algorithm classes tried in turn when a checkpoint does not say which one saved it.
_ALGORITHMS = ("PPO", "SAC", "TD3", "A2C", "DDPG")


def load_sb3_model(path: Path):
    """The SB3 model saved at ``path`` (any of the standard algorithms, or sb3-contrib's)."""
    path = Path(path)
    if not path.is_file():
        raise InputError(f"{path}: checkpoint not found; pass a .zip saved by a trained model")
    import stable_baselines3 as sb3

    errors = []
    candidates = [getattr(sb3, name) for name in _ALGORITHMS]
    try:
        import sb3_contrib

        candidates += [sb3_contrib.MaskablePPO, sb3_contrib.TQC]
    except ImportError:  # pragma: no cover - sb3-contrib is a dependency
        pass
    for cls in candidates:
        try:
            return cls.load(str(path), device="cpu")
        except Exception as exc:  # wrong algorithm class: try the next one
            errors.append(f"{cls.__name__}: {type(exc).__name__}")
    raise InputError(f"{path}: not a Stable-Baselines3 checkpoint ({'; '.join(errors[:3])}); "
                     "pass a .zip written by model.save()")


def require_action_space(model, path: Path, kind: str) -> None:
    """``kind`` "continuous": one acceleration in [-1, 1] (BC, GAIL); "options": a choice of option
    (HAIL, SHAIL). A model of the other kind is an :class:`InputError` naming what it is."""
    from gymnasium import spaces

    space = model.action_space
    continuous = isinstance(space, spaces.Box) and space.shape == (1,)
    if kind == "continuous" and not continuous:
        raise InputError(f"{path}: an options policy ({type(space).__name__} actions, as HAIL/SHAIL); this needs a "
                         "low-level policy with one acceleration (gail), or evaluate --run the hail/shail run")
    if kind == "options" and not isinstance(space, spaces.Discrete):
        raise InputError(f"{path}: a low-level policy ({type(space).__name__} actions); a hail/shail run needs "
                         "its options policy (MaskablePPO, Discrete actions)")


def checkpoint_policy(path: Path, observation: str = "shail") -> Callable:
    """A (step, simulation) -> acceleration (m/s^2) policy from a checkpoint, acting
    deterministically on the ``observation`` features of the simulation's last snapshot."""
    from shail_sumo.features.observations import get_observation
    from shail_sumo.sim.path import A_MAX

    model = load_sb3_model(path)
    require_action_space(model, path, "continuous")
    fn = get_observation(observation).fn
    expected = model.observation_space.shape
    if expected != (get_observation(observation).size,):
        raise InputError(f"{path}: the policy expects observations of shape {expected}, "
                         f"not the {observation!r} layout; pass the layout it was trained on")

    def policy(k: int, sim) -> float:
        action, _ = model.predict(fn(sim.last.snapshot), deterministic=True)
        return float(np.clip(np.asarray(action).reshape(-1)[0], -1.0, 1.0)) * A_MAX

    return policy
