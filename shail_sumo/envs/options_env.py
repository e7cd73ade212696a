"""Options over ``ShailSumo-v0``: a semi-MDP whose action is an option index (HAIL and SHAIL).

One step of :class:`ShailOptionsEnv` runs one option ``(v, t)`` of an
:class:`~shail_sumo.features.options.OptionSet`: its controller's plan (m/s^2, made from the ego's
speed and acceleration when the option starts) is executed on the low-level env step by step until
``t`` elapses or the episode ends, or, with early termination (SHAIL), until the rest of the plan
plus its braking tail is no longer safe, whereupon the selector chooses again (HardBrake, always
valid, is never cut short).

With a safety predictor (SHAIL) :meth:`ShailOptionsEnv.action_masks` gives p_safe(o | h) of every
option at the current decision (:func:`~shail_sumo.features.option_safety.safe_mask`; HardBrake is
always valid): sb3-contrib's ``MaskablePPO`` reads it, samples only safe options and stores the
mask in its rollout buffer. An option that is masked and still asked for is not executed: HardBrake
runs instead (``info["executed"]`` says so). Without a predictor (HAIL) every option is valid and
runs to its end.

Reward: ``sum_i gamma^i r_i`` over the option's executed low-level steps (the paper's r~(h, o);
the reference's undiscounted sum was B13); the learners replace the low-level r_i by the
discriminator's. ``info`` carries the low-level (observation, action) pairs executed
(``ll_obs``, ``ll_actions``: normalised actions as the low-level env takes them), their rewards
and, unless ``step_infos=False``, the low-level step infos (``ll_infos``), so the discriminator
and the metrics work on low-level steps unchanged; ``duration`` is the number of low-level steps
(the semi-MDP discounts by gamma^duration between decisions).

Rendering is the wrapped env's (its ``render_mode``); while an option executes, the frames'
overlay names it (and the options masked at its decision) through the low-level env's
``set_render_note``.

``end_is_truncation`` (training): reaching the end of the recorded path ends the episode as a
*truncation*, not a termination. The recording ends there, the road does not; as a termination
it would be an absorbing state worth nothing, and with the discriminator's reward (always > 0)
the learner would be paid to never get there (the absorbing-state bias of adversarial imitation).
Collisions stay terminations.
"""

from __future__ import annotations

from typing import Any

import gymnasium as gym
import numpy as np

from shail_sumo.errors import InputError
from shail_sumo.features.option_safety import PredictorConfig, plan_is_safe, safe_mask
from shail_sumo.features.options import OptionSet, plans
from shail_sumo.sim.path import A_MAX


class ShailOptionsEnv(gym.Wrapper):
    """See the module docstring. ``env``: a ``ShailSumoEnv`` (or anything with its step/info keys
    ``speed`` and ``accel`` and a ``prediction_scene()`` on its unwrapped env)."""

    def __init__(self, env: gym.Env, options: OptionSet = OptionSet(), safety: PredictorConfig | None = None,
                 early_termination: bool | None = None, gamma: float = 0.99, step_infos: bool = True,
                 end_is_truncation: bool = False) -> None:
        super().__init__(env)
        if not 0.0 < gamma <= 1.0:
            raise InputError(f"gamma={gamma} must lie in (0, 1]")
        self.options = options
        self.safety = safety
        self.early_termination = (safety is not None) if early_termination is None else bool(early_termination)
        if self.early_termination and safety is None:
            raise InputError("early_termination needs a safety predictor; pass safety=PredictorConfig()")
        self.gamma = float(gamma)
        self.step_infos = step_infos
        self.end_is_truncation = end_is_truncation
        self.action_space = gym.spaces.Discrete(options.n)
        self.observation_space = env.observation_space
        self._mask = np.ones(options.n, bool)
        self._obs: np.ndarray | None = None
        self._info: dict[str, Any] = {}
        self._rng = np.random.default_rng(0)
        self._plans = np.zeros((options.n, 0))
        self._steps = np.zeros(options.n, np.int64)
        self._names = [n.split(" ")[0] for n in options.names()]

    # ------------------------------------------------------------------------------------------
    def reset(self, *, seed: int | None = None, options: dict[str, Any] | None = None):
        obs, info = self.env.reset(seed=seed, options=options)
        if seed is not None:
            self._rng = np.random.default_rng(seed)
        self._obs, self._info = obs, info
        self._decide(info)
        return obs, {**info, "action_mask": self._mask.copy()}

    def action_masks(self) -> np.ndarray:
        """p_safe(o | h) of every option at the current decision (all True without a predictor)."""
        return self._mask.copy()

    def step(self, action):
        if self._obs is None:
            raise InputError("step() called before reset(); call env.reset() first")
        o = int(np.asarray(action).reshape(-1)[0])
        if not 0 <= o < self.options.n:
            raise InputError(f"option {action!r} is not one of 0..{self.options.n - 1}")
        mask = self._mask
        executed = o if mask[o] else self.options.hard_brake
        plan = self._plans[executed, : self._steps[executed]]  # the plan the mask was computed for
        self._note_option(o, executed, mask)
        ll_obs, ll_act, ll_rew, ll_infos = [], [], [], []
        ret, terminated, truncated, aborted = 0.0, False, False, False
        obs, info = self._obs, self._info
        for i in range(len(plan)):
            act = min(max(float(plan[i]) / A_MAX, -1.0), 1.0)
            ll_obs.append(obs)
            ll_act.append(act)
            obs, r, terminated, truncated, info = self.env.step(np.array([act]))
            ll_rew.append(float(r))
            if self.step_infos:
                ll_infos.append(info)
            ret += self.gamma ** i * float(r)
            if terminated or truncated:
                break
            if self.early_termination and executed != self.options.hard_brake and i + 1 < len(plan) and \
                    not plan_is_safe(self._scene(), plan[i + 1:], self.safety):
                aborted = True
                break
        self._obs, self._info = obs, info
        if terminated or truncated:
            self._mask = np.ones(self.options.n, bool)
        else:
            self._decide(info)
        out = {**info, "option": o, "executed": executed, "duration": len(ll_act), "aborted": aborted,
               "mask": mask, "action_mask": self._mask.copy(), "ll_obs": np.asarray(ll_obs, np.float32),
               "ll_actions": np.asarray(ll_act, np.float32), "ll_rewards": np.asarray(ll_rew)}
        if self.step_infos:
            out["ll_infos"] = ll_infos
        if terminated and self.end_is_truncation and info.get("success", False):
            terminated, truncated = False, True  # the road goes on past the recording: bootstrap it
        return obs, ret, terminated, truncated, out

    # ------------------------------------------------------------------------------------------
    def _note_option(self, asked: int, executed: int, mask: np.ndarray) -> None:
        """Tell the low-level env's frames which option executes (where it draws frames)."""
        note = getattr(self.env.unwrapped, "set_render_note", None)
        if note is None or self.env.unwrapped.render_mode is None:
            return
        line = f"option {self._names[executed]}"
        if executed != asked:
            line += f" ({self._names[asked]} masked)"
        masked = [self._names[i] for i in np.flatnonzero(~np.asarray(mask, bool))]
        note([line] + ([f"masked: {', '.join(masked)}"] if masked else []))

    def _scene(self):
        return self.env.unwrapped.prediction_scene()

    def _decide(self, info: dict) -> None:
        """At a decision: every option's plan from the ego's speed and acceleration, and (SHAIL)
        which of them are safe; the chosen option then executes the plan its mask was made for."""
        self._plans, self._steps = plans(self.options, float(info["speed"]), float(info["accel"]), self._rng)
        if self.safety is None:
            self._mask = np.ones(self.options.n, bool)
        else:
            self._mask = safe_mask(self._scene(), self._plans, self._steps, self.safety, self.options.hard_brake)
