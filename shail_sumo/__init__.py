"""shail-sumo: SUMO co-simulation of INTERACTION scenes for safe, human-like driving policies.

``import shail_sumo`` registers the Gymnasium environment ``ShailSumo-v0``
(``gymnasium.make("ShailSumo-v0", scenario=DIR, recordings=[0], reactive=True)``; with
``render_mode="rgb_array"`` or ``"human"`` it renders, see :mod:`shail_sumo.envs.shail_env`).
"""

from __future__ import annotations

__version__ = "0.1.0"


def _register() -> None:
    try:
        from gymnasium.envs.registration import register, registry
    except ImportError:  # pragma: no cover - gymnasium is a dependency
        return
    if "ShailSumo-v0" not in registry:
        register(id="ShailSumo-v0", entry_point="shail_sumo.envs.shail_env:ShailSumoEnv")


_register()
