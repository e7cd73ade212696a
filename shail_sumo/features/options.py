"""High-level driving options (v, t) and their low-level controllers: pure functions of the ego's
speed and acceleration (no simulator).

An option ``(v, t)`` asks the ego to be at speed ``v`` (m/s) after ``t`` seconds. When it starts, its
controller turns the ego's current speed and acceleration into a *plan*: one acceleration (m/s^2)
per 0.1 s step for ``round(t / 0.1)`` steps, executed open loop along the ego's recorded path
(so the safety predictor of :mod:`shail_sumo.features.option_safety` sees exactly what will be
executed, in m/s^2: the reference's /10 bug B1 has no room here).

Controller families (:class:`OptionSet.family`):

* ``"constant"`` (the paper's): ``a = (v - v_now) / t`` clipped to +-10 m/s^2, held for the whole
  option; optional plan noise N(0, sigma) per step (the reference's 0.1 m/s^2; off by default).
* ``"smooth"`` (beyond the paper, aimed at its acceleration JSD of 0.31): a comfortable,
  jerk-limited profile re-planned from the current speed *and acceleration* at every option start.
  Each step it wants ``a* = (v - v_k) / t_left``, clipped to ``[-decel, accel]`` and to
  ``+-sqrt(2 jerk |v - v_k|)`` (what still lets it ramp the acceleration back to 0 without
  overshooting ``v``), and moves its acceleration towards ``a*`` by at most ``jerk * 0.1`` per step.
  ``t_left`` is the option's remaining time but at least ``tau`` (1 s): the speed error is closed
  smoothly, as people do, rather than as fast as the option allows (holding a reached speed with
  exactly zero acceleration is what made the accelerations unlike people's). It reaches ``v`` at
  ``t`` where that allows, and keeps approaching it in the next option otherwise.

The **HardBrake** option (lowest speed, shortest time: ``(0, 0.5 s)`` by default) always uses the
constant law in both families, so it stays the largest deceleration (-10 m/s^2 from 5 m/s up).
"""

from __future__ import annotations

import functools
import math
from dataclasses import dataclass

import numpy as np
from numba import njit

from shail_sumo.checks import check_number
from shail_sumo.errors import ConfigError
from shail_sumo.sim.path import A_MAX, A_MIN, DT

FAMILIES = ("constant", "smooth")


@dataclass(frozen=True)
class OptionSet:
    """The options ``(v, t)`` for every ``v`` in ``speeds`` and ``t`` in ``durations`` (index
    ``i_t * len(speeds) + i_v``) and their controller family. Defaults: the paper's final set,
    V = {0, 1, 2, 4, 6, 8, 10} m/s, T = {0.5 s}: 7 options."""

    speeds: tuple[float, ...] = (0.0, 1.0, 2.0, 4.0, 6.0, 8.0, 10.0)
    durations: tuple[float, ...] = (0.5,)
    family: str = "constant"
    plan_noise: float = 0.0  # m/s^2, std of per-step plan noise (constant family; reference: 0.1)
    accel: float = 2.0  # smooth: largest comfortable acceleration (m/s^2; expert p99.5 2.1)
    decel: float = 3.0  # smooth: largest comfortable deceleration (m/s^2; expert p0.5 -2.0)
    jerk: float = 3.0  # smooth: largest jerk (m/s^3; expert |jerk| p99 1.9)
    #: smooth: the speed error is closed over at least this long (s; 0: within the option). 1 s,
    #: measured with benchmarks/safety_layer.py on FT 001: acceleration JSD of the oracle selector
    #: 0.118 -> 0.026, success unchanged (2 s: 0.019 but 5 points less success)
    tau: float = 1.0

    def __post_init__(self) -> None:
        if self.family not in FAMILIES:
            raise ConfigError(f"OptionSet.family={self.family!r} is unknown; use one of {', '.join(FAMILIES)}")
        if not self.speeds or not self.durations:
            raise ConfigError("OptionSet needs at least one speed and one duration, e.g. speeds=(0, 5), durations=(0.5,)")
        for v in self.speeds:
            check_number("OptionSet", "speeds", v, minimum=0.0, strict=False, hint="target speeds are >= 0 m/s")
        for t in self.durations:
            check_number("OptionSet", "durations", t, minimum=0.0, hint="durations are > 0 s")
            if abs(round(t / DT) * DT - t) > 1e-9 or round(t / DT) < 1:
                raise ConfigError(f"OptionSet.durations has {t!r} s, not a multiple of the {DT} s step; use e.g. 0.5")
        if len(set(self.speeds)) != len(self.speeds) or len(set(self.durations)) != len(self.durations):
            raise ConfigError(f"OptionSet speeds {self.speeds} / durations {self.durations} repeat a value")
        check_number("OptionSet", "plan_noise", self.plan_noise, minimum=0.0, strict=False)
        for name in ("accel", "decel", "jerk"):
            check_number("OptionSet", name, getattr(self, name), minimum=0.0)
        check_number("OptionSet", "tau", self.tau, minimum=0.0, strict=False)

    @property
    def n(self) -> int:
        return len(self.speeds) * len(self.durations)

    @property
    def options(self) -> list[tuple[float, float]]:
        """``(v, t)`` of every option, in index order."""
        return [(float(v), float(t)) for t in self.durations for v in self.speeds]

    @property
    def hard_brake(self) -> int:
        """Index of HardBrake: the lowest speed with the shortest duration."""
        return self.durations.index(min(self.durations)) * len(self.speeds) + self.speeds.index(min(self.speeds))

    @property
    def max_steps(self) -> int:
        return int(round(max(self.durations) / DT))

    def names(self) -> list[str]:
        return [f"v{v:g}_t{t:g}" + (" (HardBrake)" if i == self.hard_brake else "")
                for i, (v, t) in enumerate(self.options)]

    def as_dict(self) -> dict:
        d = {k: getattr(self, k) for k in self.__dataclass_fields__}
        d["speeds"], d["durations"] = list(self.speeds), list(self.durations)
        return d

    @classmethod
    def from_dict(cls, d: dict) -> "OptionSet":
        d = dict(d)
        d["speeds"], d["durations"] = tuple(d["speeds"]), tuple(d["durations"])
        return cls(**d)

    def arrays(self) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Target speeds, step counts and per-option family code (0 constant, 1 smooth) for
        :func:`option_plans` (made once per option set)."""
        return _arrays(self)


@functools.lru_cache(maxsize=64)
def _arrays(options: OptionSet) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    opts = options.options
    v = np.array([o[0] for o in opts], np.float64)
    n = np.array([int(round(o[1] / DT)) for o in opts], np.int64)
    fam = np.full(len(opts), 1 if options.family == "smooth" else 0, np.int64)
    fam[options.hard_brake] = 0  # HardBrake is the largest deceleration in every family
    for a in (v, n, fam):
        a.flags.writeable = False  # shared by every call
    return v, n, fam


@njit(cache=True, nogil=True)
def option_plans(v0: float, a0: float, targets: np.ndarray, steps: np.ndarray, family: np.ndarray,
                 accel: float, decel: float, jerk: float, tau: float, dt: float, a_min: float,
                 a_max: float) -> np.ndarray:
    """Every option's plan from speed ``v0`` and acceleration ``a0``: a (K, max steps) array of
    accelerations (m/s^2), row k valid on its first ``steps[k]`` entries (NaN after). The speed
    each step starts from is integrated as the simulator does (v >= 0)."""
    k_opts = targets.shape[0]
    n_max = 0
    for k in range(k_opts):
        n_max = max(n_max, steps[k])
    out = np.full((k_opts, n_max), np.nan)
    for k in range(k_opts):
        n = steps[k]
        t = n * dt
        if family[k] == 0:
            a = min(max((targets[k] - v0) / t, a_min), a_max)
            for i in range(n):
                out[k, i] = a
            continue
        v, a = v0, min(max(a0, -decel), accel)
        for i in range(n):
            dv = targets[k] - v
            want = dv / max((n - i) * dt, tau)
            cap = math.sqrt(2.0 * jerk * abs(dv))
            want = min(max(want, -decel, -cap), accel, cap)
            step = jerk * dt
            a = a + min(max(want - a, -step), step)
            out[k, i] = a
            v2 = v + a * dt
            v = v2 if v2 > 0.0 else 0.0
    return out


def plans(options: OptionSet, v0: float, a0: float, rng: np.random.Generator | None = None) -> tuple[np.ndarray, np.ndarray]:
    """``(plans, steps)`` of every option of ``options`` from speed ``v0`` and acceleration
    ``a0`` (:func:`option_plans`); with ``plan_noise`` > 0, the constant family's plans get
    N(0, plan_noise) per step from ``rng`` (HardBrake too, as in the reference), clipped to +-10."""
    v, n, fam = options.arrays()
    out = option_plans(float(v0), float(a0), v, n, fam, options.accel, options.decel, options.jerk, options.tau, DT,
                       A_MIN, A_MAX)
    if options.plan_noise > 0.0 and options.family == "constant":
        if rng is None:
            raise ConfigError("OptionSet.plan_noise > 0 needs a random generator; pass rng=np.random.default_rng(seed)")
        out = np.clip(out + rng.normal(0.0, options.plan_noise, out.shape), A_MIN, A_MAX)
    return out, n
