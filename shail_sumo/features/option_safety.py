"""SHAIL's safety layer: which options are safe to start (p_safe(o | h) in {0, 1}), as a pure,
compiled function of the scene and the options' plans (no simulator).

An option is **safe** when its plan, executed by the ego's double integrator along its recorded
path (m/s^2, exactly what will be executed: the reference's /10 bug B1 is fixed), followed by a
*braking tail* to standstill at the largest deceleration (-10 m/s^2), keeps the ego's oriented
rectangle, grown by ``margin`` on every side, clear of every other vehicle of the scene over the
plan's duration plus the braking time (the tail means: after this option, stopping is still
possible; the reference checked 0.5 s and no tail, B2). Where the tail stops the ego, it must then
stand clear for ``hold_s`` more (a stop with the ego's front in a lane someone is about to drive
through is no safe stop: that car is not handed over, as the ego would be at fault).

Other vehicles are predicted at their **current speed along their own recorded path's geometry**
(never its future timing: where the recording has a car braking, the prediction does not know it);
that is right for the handed-over vehicles too, which the co-simulation moves along their recorded
paths. A vehicle predicted past its path's end has left the map. Vehicles not yet in the scene are
not predicted (as the reference): the co-simulation hands a vehicle that enters where the ego stands
over to car following at once (``CoSimulation._enters_into_conflict``), and every decision re-checks
the scene, so a vehicle that enters is seen at the next decision and by early termination.

**Followers are exempt** (``exempt_followers``): a predicted contact in which the other vehicle's
front hits the ego (the front-contact rule of :func:`shail_sumo.features.safety.classify_fault`)
while it drives within ``follower_angle_deg`` of the ego's heading is a follower running into the
ego from behind. The co-simulation hands such a vehicle over to car following behind the ego
before it hits, so it must not keep the ego from slowing down. Crossing and merging vehicles
(larger angles) are not exempt: the ego keeps clear of them. A follower exempt at its first
predicted contact stays exempt over the rest of that plan (predicted at constant speed it would
otherwise drive on through the ego, which car following does not do).

``PredictorConfig.reference()`` is the reference's predictor for the ablation: circumscribed
circles, the plan alone (0.5 s), no tail, no margin, no exemption, and the plan's accelerations
divided by 10 (B1 reproduced).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from numba import njit

from shail_sumo.checks import check_number
from shail_sumo.errors import ConfigError
from shail_sumo.features.kernels import _interp_at, _locate, _penetration, fault_margin
from shail_sumo.sim.path import A_MIN, DT


@dataclass(frozen=True)
class PredictorConfig:
    """How the safety layer predicts (defaults: the fixed predictor; ``reference()``: the paper's)."""

    margin: float = 0.3  # m added on every side of the ego's rectangle
    tail: bool = True  # braking tail to standstill at the largest deceleration after the plan
    geometry: str = "box"  # "box": oriented rectangles; "circle": circumscribed circles (reference)
    accel_scale: float = 1.0  # 0.1 reproduces the reference's bug B1
    exempt_followers: bool = True
    follower_angle_deg: float = 45.0
    #: after the tail has stopped the ego: how long (s) it must still stand clear of the others
    #: where it stopped (a stop with the ego's front in someone's lane is no safe stop)
    hold_s: float = 1.0

    def __post_init__(self) -> None:
        if self.geometry not in ("box", "circle"):
            raise ConfigError(f"PredictorConfig.geometry={self.geometry!r}: use 'box' or 'circle'")
        check_number("PredictorConfig", "margin", self.margin, minimum=0.0, strict=False)
        check_number("PredictorConfig", "accel_scale", self.accel_scale, minimum=0.0)
        check_number("PredictorConfig", "hold_s", self.hold_s, minimum=0.0, strict=False)
        if not 0.0 <= self.follower_angle_deg <= 90.0:
            raise ConfigError(f"PredictorConfig.follower_angle_deg={self.follower_angle_deg} must lie in [0, 90]")

    @classmethod
    def reference(cls) -> "PredictorConfig":
        """The reference implementation's predictor (circles, 0.5 s, no tail, B1)."""
        return cls(margin=0.0, tail=False, geometry="circle", accel_scale=0.1, exempt_followers=False, hold_s=0.0)

    def kernel_args(self) -> tuple[float, float, float, bool, float, int]:
        """(tail deceleration or 0, accel scale, margin, circles?, cos of the follower angle or 2,
        standstill steps checked after the tail)."""
        return (A_MIN if self.tail else 0.0, self.accel_scale, self.margin, self.geometry == "circle",
                math.cos(math.radians(self.follower_angle_deg)) if self.exempt_followers else 2.0,
                int(round(self.hold_s / DT)) if self.tail else 0)


@dataclass(frozen=True, eq=False)
class PredictionScene:
    """What the predictor reads at one decision: the ego on its recorded path, and the other
    vehicles of the snapshot (same rows) with the path each one follows.

    ``paths_offsets`` (m + 1,) and ``paths_points`` (4, P: arc length, x, y, heading) pack the
    paths; other vehicle i follows path ``other_path[i]`` and is at arc length ``other_s[i]`` of it."""

    ego_ps: np.ndarray
    ego_px: np.ndarray
    ego_py: np.ndarray
    ego_ph: np.ndarray
    ego_s: float
    ego_v: float
    ego_length: float
    ego_width: float
    others: np.ndarray  # (n, 6): x, y, heading, speed, length, width
    other_path: np.ndarray  # (n,) int64
    other_s: np.ndarray  # (n,)
    paths_offsets: np.ndarray
    paths_points: np.ndarray


@njit(cache=True, nogil=True)
def _ego_states(plan: np.ndarray, n: int, scale: float, tail: float, hold: int, s0: float, v0: float, dt: float,
                cap: int, out_s: np.ndarray) -> int:
    """The ego's arc lengths after each step of ``plan[:n]`` (scaled) and then of the braking tail
    (``tail`` < 0) until it stands, then ``hold`` steps standing, at most ``cap`` steps, into
    ``out_s``; returns the count."""
    s, v = s0, v0
    k = 0
    i = 0
    while k < cap:
        if i < n:  # the plan
            a = min(max(plan[i] * scale, -10.0), 10.0)
            i += 1
        elif tail < 0.0 and v > 0.0:  # then the braking tail
            a = tail
        else:
            break
        v2 = v + a * dt
        if v2 < 0.0:
            v2 = 0.0
        s += dt * (v + v2) / 2.0
        v = v2
        out_s[k] = s
        k += 1
    if tail < 0.0:
        for _ in range(hold):
            if k >= cap:
                break
            out_s[k] = s
            k += 1
    return k


@njit(cache=True, nogil=True)
def option_conflicts(plans: np.ndarray, steps: np.ndarray, tail: float, scale: float, margin: float, circle: bool,
                     follower_cos: float, hold: int, ps: np.ndarray, px: np.ndarray, py: np.ndarray, ph: np.ndarray, s0: float,
                     v0: float, el: float, ew: float, others: np.ndarray, o_path: np.ndarray, o_s: np.ndarray,
                     offsets: np.ndarray, points: np.ndarray, dt: float) -> np.ndarray:
    """For each plan (row k of ``plans``, its first ``steps[k]`` accelerations): the first future
    step (1-based, plan then tail) at which the ego would touch another vehicle, or -1 (safe).
    Arguments as :class:`PredictorConfig.kernel_args` and :class:`PredictionScene`."""
    n_opt = plans.shape[0]
    n_o = others.shape[0]
    cap = 0
    for k in range(n_opt):
        cap = max(cap, steps[k])
    cap += 2 + hold + int(math.ceil((v0 + 10.0 * cap * dt * max(scale, 1.0)) / 10.0 / dt))  # tail, hold
    res = np.full(n_opt, -1, np.int64)
    ego_end = ps[ps.shape[0] - 1]
    # the others' predicted poses (filled on first use): x, y, heading; present while on their path
    pose = np.empty((n_o, cap, 3))
    state = np.zeros((n_o, cap), np.int8)  # 0 not computed, 1 present, 2 gone
    r_ego = 0.5 * math.hypot(el, ew)
    gl, gw = el + 2.0 * margin, ew + 2.0 * margin
    r_grown = 0.5 * math.hypot(gl, gw)
    es = np.empty(cap)
    exempt = np.zeros(n_o, np.bool_)
    for k in range(n_opt):
        m = _ego_states(plans[k], steps[k], scale, tail, hold, s0, v0, dt, cap, es)
        exempt[:] = False
        hit = -1
        for t in range(m):
            s = es[t]
            if s >= ego_end:  # past the end of its path the ego has arrived
                break
            j = _locate(s, ps)
            ex = _interp_at(j, s, ps, px)
            ey = _interp_at(j, s, ps, py)
            eh = _interp_at(j, s, ps, ph)
            for i in range(n_o):
                if exempt[i]:
                    continue
                if state[i, t] == 0:
                    a, b = offsets[o_path[i]], offsets[o_path[i] + 1]
                    qs = points[0, a:b]
                    x = o_s[i] + others[i, 3] * (t + 1) * dt
                    if x > qs[b - a - 1]:
                        state[i, t] = 2
                        continue
                    jj = _locate(x, qs)
                    pose[i, t, 0] = _interp_at(jj, x, qs, points[1, a:b])
                    pose[i, t, 1] = _interp_at(jj, x, qs, points[2, a:b])
                    pose[i, t, 2] = _interp_at(jj, x, qs, points[3, a:b])
                    state[i, t] = 1
                elif state[i, t] == 2:
                    continue
                ox, oy, oh = pose[i, t, 0], pose[i, t, 1], pose[i, t, 2]
                dx, dy = ox - ex, oy - ey
                r_o = 0.5 * math.hypot(others[i, 4], others[i, 5])
                if circle:
                    if dx * dx + dy * dy <= (r_ego + r_o + margin) ** 2:
                        hit = t + 1
                        break
                    continue
                if dx * dx + dy * dy >= (r_grown + r_o) ** 2:
                    continue
                if _penetration(ex, ey, eh, gl, gw, ox, oy, oh, others[i, 4], others[i, 5]) <= 0.0:
                    continue
                if follower_cos <= 1.0 and math.cos(oh - eh) > follower_cos and \
                        fault_margin(ex, ey, eh, el, ew, ox, oy, oh, others[i, 4], others[i, 5], 0.0) > 0.0:
                    exempt[i] = True  # a follower running into the ego from behind: it stays behind
                    continue
                hit = t + 1
                break
            if hit > 0:
                break
        res[k] = hit
    return res


def conflicts(scene: PredictionScene, plans: np.ndarray, steps: np.ndarray, cfg: PredictorConfig) -> np.ndarray:
    """:func:`option_conflicts` of ``plans`` in ``scene``: per plan the first conflicting step or -1."""
    tail, scale, margin, circle, fcos, hold = cfg.kernel_args()
    return option_conflicts(np.ascontiguousarray(plans, np.float64), np.asarray(steps, np.int64), tail, scale, margin,
                            circle, fcos, hold, scene.ego_ps, scene.ego_px, scene.ego_py, scene.ego_ph, float(scene.ego_s),
                            float(scene.ego_v), float(scene.ego_length), float(scene.ego_width), scene.others,
                            scene.other_path, scene.other_s, scene.paths_offsets, scene.paths_points, DT)


def safe_mask(scene: PredictionScene, plans: np.ndarray, steps: np.ndarray, cfg: PredictorConfig,
              hard_brake: int) -> np.ndarray:
    """p_safe of every option as a bool mask; HardBrake (index ``hard_brake``) is always valid."""
    mask = conflicts(scene, plans, steps, cfg) < 0
    mask[hard_brake] = True
    return mask


def plan_is_safe(scene: PredictionScene, rest: np.ndarray, cfg: PredictorConfig) -> bool:
    """Whether the rest of a running plan (plus the tail) is still safe: early termination's test."""
    if len(rest) == 0:
        return True
    return bool(conflicts(scene, rest.reshape(1, -1), np.array([len(rest)], np.int64), cfg)[0] < 0)
