"""``ShailSumo-v0``: the ego of an INTERACTION recording in a SUMO co-simulation, as a Gymnasium env.

Action: ``Box([-1], [1])``, scaled to +-10 m/s^2 of longitudinal acceleration along the ego's
recorded path. Observation: a registered feature layout (default ``"shail"``, see
:mod:`shail_sumo.features.observations`). Terminated when the ego reaches the end of its recorded
path (success) or collides; truncated at ``time_limit_s`` or when the recording runs out.

Reward (named parts in ``info["reward_parts"]``, as HighwayEnv does; imitation learners replace it):
``progress`` = metres advanced / 10, ``collision`` = -1 on the step the ego collides.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Sequence

import gymnasium as gym
import numpy as np

from shail_sumo.errors import ConfigError, InputError
from shail_sumo.features.observations import get_observation, shail_observation_fast
from shail_sumo.sim.cosim import CoSimConfig, CoSimulation, StepResult
from shail_sumo.sim.path import A_MAX, DT


@dataclass(frozen=True)
class EnvConfig:
    """Episode-level settings."""

    time_limit_s: float = 100.0
    min_ego_frames: int = 10
    observation: str = "shail"

    def __post_init__(self) -> None:
        if self.time_limit_s <= 0:
            raise ConfigError(f"time_limit_s={self.time_limit_s} must be > 0 seconds")
        if self.min_ego_frames < 2:
            raise ConfigError(f"min_ego_frames={self.min_ego_frames} must be >= 2")


class ShailSumoEnv(gym.Env):
    """See the module docstring. One instance per process (libsumo); use SubprocVecEnv to scale."""

    metadata = {"render_modes": []}

    def __init__(self, scenario: str | Path, recordings: Sequence[int] = (0,), reactive: bool = True,
                 observation: str = "shail", time_limit_s: float = 100.0, egos: Sequence[int] | None = None,
                 min_ego_frames: int = 10, cosim: CoSimConfig | None = None, ego_driver: str = "path") -> None:
        super().__init__()
        self.config = EnvConfig(time_limit_s, min_ego_frames, observation)
        self.obs_spec = get_observation(observation)
        cfg = cosim or CoSimConfig(reactive=reactive, ego_driver=ego_driver)
        if cosim is not None and (cosim.reactive != reactive or cosim.ego_driver != ego_driver):
            cfg = CoSimConfig(**{**cosim.__dict__, "reactive": reactive, "ego_driver": ego_driver})
        self.sim = CoSimulation(scenario, recordings, cfg)
        # the default layout comes with each step, computed in the simulation's scene kernel
        self.sim.shail_observation = self.obs_spec.fn is shail_observation_fast
        self.action_space = gym.spaces.Box(-1.0, 1.0, shape=(1,), dtype=np.float32)
        self.observation_space = gym.spaces.Box(np.asarray(self.obs_spec.low, np.float32),
                                                np.asarray(self.obs_spec.high, np.float32), dtype=np.float32)
        pairs = []
        for r in self.sim.recordings:
            allowed = self.sim.data[r].egos(min_ego_frames)
            if egos is not None:
                allowed = np.array([e for e in allowed if int(e) in set(int(x) for x in egos)], dtype=np.int64)
            pairs.extend((r, int(e)) for e in allowed)
        if not pairs:
            raise InputError(f"no eligible ego in recordings {self.sim.recordings} of {scenario}; "
                             "relax egos/min_ego_frames or convert more tracks")
        self.ego_choices = pairs
        self._last: StepResult | None = None
        self._steps = 0
        self._max_steps = int(round(time_limit_s / DT))

    @property
    def scenario_dir(self) -> str:
        """The converted scenario this env simulates."""
        return str(self.sim.scenario)

    # ------------------------------------------------------------------------------------------
    def reset(self, *, seed: int | None = None, options: dict[str, Any] | None = None):
        super().reset(seed=seed)
        options = options or {}
        if "ego" in options:
            ego = int(options["ego"])
            rec = int(options.get("recording", self.sim.recordings[0]))
            if rec not in self.sim.data:
                raise InputError(f"recording {rec:03d} is not loaded; choose one of {self.sim.recordings}")
            if ego not in self.sim.data[rec].vehicles:
                self.sim.data[rec].index_of(ego)  # raises for an unknown track
                raise InputError(f"ego {ego} of recording {rec:03d} has no route; choose a matched track")
        else:
            rec, ego = self.ego_choices[int(self.np_random.integers(len(self.ego_choices)))]
        self.recording, self.ego = rec, ego
        res = self.sim.reset(rec, ego, options.get("start_frame"))
        self._last = res
        self._steps = 0
        self._s0 = self.sim.ego_s
        return self._observation(res), self._info(res, 0.0, {"progress": 0.0, "collision": 0.0})

    def step(self, action):
        if self._last is None:
            raise InputError("step() called before reset(); call env.reset() first")
        if type(action) is np.ndarray and action.shape == (1,):  # what SB3 and the benchmarks pass
            a = float(action[0])
        else:
            a = float(np.asarray(action, dtype=np.float64).reshape(-1)[0])
        if not math.isfinite(a):
            raise InputError(f"action {action!r} is not finite; give a number in [-1, 1]")
        s_before = self.sim.ego_s
        res = self.sim.step(A_MAX * min(max(a, -1.0), 1.0))
        self._steps += 1
        self._last = res
        collided = res.collision.ego_collided
        parts = {"progress": (self.sim.ego_s - s_before) / 10.0, "collision": -1.0 if collided else 0.0}
        reward = parts["progress"] + parts["collision"]
        terminated = bool(collided or res.reached_end)
        truncated = bool(not terminated and (self._steps >= self._max_steps
                                             or self.sim.frame + 1 >= self.sim.rec.frame_end))
        return self._observation(res), float(reward), terminated, truncated, self._info(res, reward, parts)

    def _observation(self, res: StepResult) -> np.ndarray:
        obs = res.observation
        return self.obs_spec.fn(res.snapshot) if obs is None else obs

    def _info(self, res: StepResult, reward: float, parts: dict[str, float]) -> dict[str, Any]:
        snap = res.snapshot
        x, y = snap.ego_xy.tolist()
        collision = res.collision
        info = {  # one dict display, with the usual step's CollisionReport().as_info() spelled out
            "recording": self.recording, "ego": self.ego, "t": snap.t, "x": x, "y": y,
            "heading": snap.ego_heading, "speed": snap.ego_speed, "accel": snap.ego_accel, "s": self.sim.ego_s,
            "path_length": self.sim.ego_path.length, "success": bool(res.reached_end and not collision.ego_collided),
            "handovers": res.handovers, "handovers_total": self.sim.handover_total,
            "reactive_ids": res.reactive_ids, "reward_parts": parts,
            "induced_collision": bool(res.induced_pairs), "induced_pairs": [list(p) for p in res.induced_pairs],
            "collision": False, "ego_collision": False, "ego_at_fault": False, "collision_ids": [],
            "at_fault_ids": [], "not_at_fault_ids": [], "other_collision_pairs": 0,
        }
        if collision.ego_collided or collision.other_pairs:
            info.update(collision.as_info())
        return info

    def prediction_scene(self):
        """The safety layer's view of the last step (:meth:`CoSimulation.prediction_scene`)."""
        return self.sim.prediction_scene()

    def close(self) -> None:
        self.sim.close()
        super().close()
