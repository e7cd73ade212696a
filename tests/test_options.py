"""Options (v, t), their controllers, SHAIL's safety predictor and the options env, on hand-made inputs."""

from __future__ import annotations

import math

import gymnasium as gym
import numpy as np
import pytest

from shail_sumo.envs.options_env import ShailOptionsEnv
from shail_sumo.errors import ConfigError, InputError
from shail_sumo.features.option_safety import (
    PredictionScene,
    PredictorConfig,
    conflicts,
    plan_is_safe,
    safe_mask,
)
from shail_sumo.features.options import OptionSet, plans
from shail_sumo.features.safety import classify_fault, overlaps_one_to_many
from shail_sumo.sim.path import DT, step_dynamics

L, W = 4.5, 1.8


def straight(x0: float, y0: float, heading: float, length: float = 200.0, step: float = 1.0):
    """A straight path's (s, x, y, heading) arrays."""
    s = np.arange(0.0, length + step / 2, step)
    return s, x0 + s * math.cos(heading), y0 + s * math.sin(heading), np.full(len(s), heading)


def scene(ego_v: float, others: list[tuple[tuple, float, float]], ego_s: float = 0.0) -> PredictionScene:
    """The ego on a straight path along +x from the origin; each other vehicle as (path arrays, its
    arc length now, its speed), all of size L x W."""
    ps, px, py, ph = straight(0.0, 0.0, 0.0)
    rows, offs, pts, s_now = [], [0], [], []
    for (s, x, y, h), s0, v in others:
        i = int(np.searchsorted(s, s0))
        rows.append((np.interp(s0, s, x), np.interp(s0, s, y), h[min(i, len(h) - 1)], v, L, W))
        offs.append(offs[-1] + len(s))
        pts.append(np.vstack([s, x, y, h]))
        s_now.append(s0)
    table = np.array(rows, float).reshape(-1, 6)
    points = np.hstack(pts) if pts else np.zeros((4, 0))
    return PredictionScene(ps, px, py, ph, ego_s, ego_v, L, W, table, np.arange(len(rows), dtype=np.int64),
                           np.array(s_now, float), np.array(offs, np.int64), np.ascontiguousarray(points))


OPTS = OptionSet()
V = np.array([v for v, _ in OPTS.options])


def mask_of(sc: PredictionScene, cfg: PredictorConfig = PredictorConfig(), opts: OptionSet = OPTS, a0: float = 0.0):
    p, n = plans(opts, sc.ego_v, a0)
    return safe_mask(sc, p, n, cfg, opts.hard_brake)


# --- controllers ------------------------------------------------------------------------------
def test_constant_options_are_the_papers() -> None:
    p, n = plans(OPTS, 5.0, 0.0)
    assert n.tolist() == [5] * 7 and OPTS.hard_brake == 0
    expected = np.clip((V - 5.0) / 0.5, -10, 10)
    assert np.allclose(p, expected[:, None])
    assert OPTS.names()[0] == "v0_t0.5 (HardBrake)"


def test_smooth_options_bound_jerk_and_acceleration_and_reach_their_speed() -> None:
    opts = OptionSet(family="smooth")
    for v0, a0 in [(0.0, 0.0), (5.0, 1.5), (9.0, -2.5), (3.0, 0.0)]:
        p, n = plans(opts, v0, a0)
        for k in range(1, opts.n):  # HardBrake (0) keeps the constant law
            a = p[k, : n[k]]
            assert np.all(a <= opts.accel + 1e-12) and np.all(a >= -opts.decel - 1e-12)
            steps = np.diff(np.concatenate([[np.clip(a0, -opts.decel, opts.accel)], a]))
            assert np.all(np.abs(steps) <= opts.jerk * DT + 1e-12)
    assert np.allclose(plans(opts, 8.0, 0.0)[0][0], -10.0)  # HardBrake stays the largest deceleration
    # driven option after option towards 4 m/s, the ego gets there and does not overshoot
    v, a = 0.0, 0.0
    speeds = []
    for _ in range(40):
        p, n = plans(opts, v, a)
        for acc in p[3, : n[3]]:
            _, v, a = step_dynamics(0.0, v, acc)
            speeds.append(v)
    assert abs(speeds[-1] - 4.0) < 1e-3 and max(speeds) < 4.0 + 0.05


def test_plan_noise_needs_and_uses_a_generator() -> None:
    opts = OptionSet(plan_noise=0.1)
    with pytest.raises(ConfigError, match="random generator"):
        plans(opts, 3.0, 0.0)
    a = plans(opts, 3.0, 0.0, np.random.default_rng(1))[0]
    b = plans(opts, 3.0, 0.0, np.random.default_rng(1))[0]
    assert np.array_equal(a, b) and not np.allclose(a, plans(OPTS, 3.0, 0.0)[0])


@pytest.mark.parametrize("kwargs, match", [
    ({"family": "jerky"}, "family"), ({"durations": (0.55,)}, "multiple"), ({"speeds": ()}, "at least one"),
    ({"speeds": (-1.0, 2.0)}, "speeds"), ({"speeds": (1.0, 1.0)}, "repeat"), ({"jerk": 0.0}, "jerk"),
])
def test_option_set_errors(kwargs: dict, match: str) -> None:
    with pytest.raises(ConfigError, match=match):
        OptionSet(**kwargs)


# --- the predictor ----------------------------------------------------------------------------
def test_stopped_car_ahead_masks_fast_options_and_keeps_hardbrake() -> None:
    sc = scene(8.0, [(straight(12.0, 0.0, 0.0), 0.0, 0.0)])
    m = mask_of(sc)
    assert m[0] and not m[-1]
    assert list(m) == sorted(m, reverse=True)  # safe options are the slow ones
    # the gap is 12 - 4.5 - 0.3 = 7.2 m; 4 m/s: 3 m in 0.5 s, then 0.8 m braking, holds;
    # 10 m/s: 4.5 m, then 5 m braking, does not
    assert m[V.tolist().index(4.0)]
    # so close that nothing is safe: HardBrake still is
    close = mask_of(scene(10.0, [(straight(6.0, 0.0, 0.0), 0.0, 0.0)]))
    assert close.tolist() == [True] + [False] * 6


def test_car_crossing_the_egos_path() -> None:
    # a car driving +y along x = 10 at 6 m/s, 6 m before the crossing: there in 1 s, when an ego
    # that speeds up to 10 m/s is still rolling into the crossing on its braking tail
    sc = scene(8.0, [(straight(10.0, -6.0, math.pi / 2), 0.0, 6.0)])
    m = mask_of(sc)
    assert m[0] and not m[V.tolist().index(8.0)] and not m[-1]
    assert m[V.tolist().index(4.0)]  # slowing to 4 m/s, the ego stops short of it
    # the same car 30 m before the crossing comes when any ego could have stopped
    far = scene(8.0, [(straight(10.0, -36.0, math.pi / 2), 0.0, 6.0)])
    assert mask_of(far).all()


def test_car_close_behind_does_not_mask_slowing_down() -> None:
    sc = scene(5.0, [(straight(-6.0, 0.0, 0.0), 0.0, 10.0)])
    assert mask_of(sc).all()  # the follower is handed over to car following behind the ego
    no_exempt = mask_of(sc, PredictorConfig(exempt_followers=False))
    assert no_exempt[0] and not no_exempt[1:].all()


def test_a_stop_in_someones_lane_is_no_safe_stop() -> None:
    # a car crossing along x = 4.5 at 5 m/s reaches the ego's side of the road in 1.2 s, after an
    # ego slowing from 3 m/s to 2 m/s has stopped (0.7 s) with its front in that lane; without the
    # hold that stop looks safe
    sc = scene(3.0, [(straight(4.5, -9.45, math.pi / 2), 0.0, 5.0)])
    i = V.tolist().index(2.0)
    assert not mask_of(sc)[i] and mask_of(sc, PredictorConfig(hold_s=0.0))[i]
    assert mask_of(sc)[0]  # braking at once stops short of that lane


def test_vehicle_past_its_path_end_has_left() -> None:
    # a car standing 10 m ahead at the very end of its path is predicted gone from the next step
    s, x, y, h = straight(10.0, 0.0, 0.0, length=2.0)
    assert not mask_of(scene(8.0, [((s, x, y, h), 2.0, 0.0)])).all()  # standing there: it stays
    gone = mask_of(scene(8.0, [((s, x, y, h), 2.0, 1.0)]))
    assert gone.all()


def test_reference_predictor_reproduces_b1() -> None:
    """With the plan's accelerations read /10 (B1) accelerating looks like keeping speed."""
    sc = scene(4.0, [(straight(14.0, 0.0, 0.0), 0.0, 0.0)])
    fixed = conflicts(sc, *plans(OPTS, 4.0, 0.0), PredictorConfig(tail=False, exempt_followers=False))
    ref = conflicts(sc, *plans(OPTS, 4.0, 0.0), PredictorConfig.reference())
    # 10 m/s in 0.5 s covers 3.5 m; read /10 it covers ~2.15 m; the gap is ~14 - 4.5 - (circles' slack)
    assert (fixed >= 0).sum() >= (ref >= 0).sum()
    p, n = plans(OPTS, 4.0, 0.0)
    assert np.array_equal(conflicts(sc, p, n, PredictorConfig.reference()),
                          conflicts(sc, p * 0.1, n, PredictorConfig(margin=0.0, tail=False, geometry="circle",
                                                                    exempt_followers=False)))


def _conflicts_numpy(sc: PredictionScene, plan: np.ndarray, cfg: PredictorConfig) -> int:
    """The predictor's rule, step by step in numpy (reference for the kernel)."""
    s, v = sc.ego_s, sc.ego_v
    acc = list(plan * cfg.accel_scale)
    t = held = 0
    exempt: set[int] = set()
    while True:
        if t < len(acc):
            a = acc[t]
        elif cfg.tail and v > 0:
            a = -10.0
        elif cfg.tail and held < round(cfg.hold_s / DT):
            a, held = 0.0, held + 1
        else:
            return -1
        s, v, _ = step_dynamics(s, v, a)
        t += 1
        if s >= sc.ego_ps[-1]:
            return -1
        e = (np.interp(s, sc.ego_ps, sc.ego_px), np.interp(s, sc.ego_ps, sc.ego_py), np.interp(s, sc.ego_ps, sc.ego_ph))
        for i in range(len(sc.others)):
            a0, b0 = sc.paths_offsets[sc.other_path[i]], sc.paths_offsets[sc.other_path[i] + 1]
            q = sc.paths_points[:, a0:b0]
            x = sc.other_s[i] + sc.others[i, 3] * t * DT
            if x > q[0, -1]:
                continue
            o = np.array([np.interp(x, q[0], q[1]), np.interp(x, q[0], q[2])]), np.interp(x, q[0], q[3])
            if cfg.geometry == "circle":
                r = 0.5 * math.hypot(L, W) * 2 + cfg.margin
                if math.dist(e[:2], o[0]) <= r:
                    return t
                continue
            hit = overlaps_one_to_many(np.array(e[:2]), e[2], L + 2 * cfg.margin, W + 2 * cfg.margin,
                                       o[0][None], [o[1]], [L], [W], tol=0.0)[0]
            if not hit:
                continue
            if i in exempt:
                continue
            if cfg.exempt_followers and math.cos(o[1] - e[2]) > math.cos(math.radians(cfg.follower_angle_deg)) \
                    and not classify_fault(np.array(e[:2]), e[2], L, W, o[0][None], [o[1]], [L], [W], tie_tol=0.0)[0]:
                exempt.add(i)
                continue
            return t


def test_predictor_kernel_matches_numpy_on_random_scenes() -> None:
    rng = np.random.default_rng(5)
    opts = OptionSet(family="smooth")
    agree = hits = 0
    for _ in range(60):
        others = []
        for _ in range(int(rng.integers(1, 6))):
            h = rng.uniform(-math.pi, math.pi)
            x0, y0 = rng.uniform(-20, 40), rng.uniform(-15, 15)
            others.append((straight(x0, y0, h, length=60.0, step=0.5), rng.uniform(0, 10), rng.uniform(0, 10)))
        sc = scene(rng.uniform(0, 10), others)
        p, n = plans(opts, sc.ego_v, rng.uniform(-2, 2))
        for cfg in (PredictorConfig(), PredictorConfig(hold_s=0.0),
                    PredictorConfig(geometry="circle", exempt_followers=False, tail=False)):
            got = conflicts(sc, p, n, cfg)
            want = [_conflicts_numpy(sc, p[k, : n[k]], cfg) for k in range(len(n))]
            agree += got.tolist() == want
            hits += sum(w > 0 for w in want)
    assert agree == 180 and hits > 80  # every scene agrees, and many have conflicts


def test_mask_always_holds_hardbrake() -> None:
    rng = np.random.default_rng(2)
    for _ in range(50):
        others = [(straight(rng.uniform(-5, 15), rng.uniform(-2, 2), rng.uniform(-3, 3)), 0.0, rng.uniform(0, 8))
                  for _ in range(4)]
        m = mask_of(scene(rng.uniform(0, 12), others))
        assert m[OPTS.hard_brake]


def test_predictor_config_errors() -> None:
    with pytest.raises(ConfigError, match="geometry"):
        PredictorConfig(geometry="sphere")
    with pytest.raises(ConfigError, match="margin"):
        PredictorConfig(margin=-1.0)


# --- the options env on a hand-made low-level env -----------------------------------------------
class LineEnv(gym.Env):
    """The ego on a straight road (double integrator), reward r_t = t + 1 on the t-th step of the
    episode; ``car_at`` (step -> x of a stopped car, or None) sets the scene the predictor sees."""

    def __init__(self, v0: float = 6.0, car_at=lambda k: None, horizon: int = 100, end_s: float = 1e9) -> None:
        self.observation_space = gym.spaces.Box(-np.inf, np.inf, (2,), np.float32)
        self.action_space = gym.spaces.Box(-1.0, 1.0, (1,), np.float32)
        self.v0, self.car_at, self.horizon, self.end_s = v0, car_at, horizon, end_s
        self.actions: list[float] = []

    def _info(self):
        return {"speed": self.v, "accel": self.a, "t": self.k * DT, "success": self.s >= self.end_s}

    def reset(self, *, seed=None, options=None):
        super().reset(seed=seed)
        self.s, self.v, self.a, self.k = 0.0, self.v0, 0.0, 0
        return np.array([self.s, self.v], np.float32), self._info()

    def step(self, action):
        a = 10.0 * float(np.asarray(action).reshape(-1)[0])
        self.actions.append(a)
        self.s, self.v, self.a = step_dynamics(self.s, self.v, a)
        self.k += 1
        end = self.s >= self.end_s
        return np.array([self.s, self.v], np.float32), float(self.k), end, not end and self.k >= self.horizon, \
            self._info()

    def prediction_scene(self) -> PredictionScene:
        x = self.car_at(self.k)
        return scene(self.v, [] if x is None else [(straight(x, 0.0, 0.0), 0.0, 0.0)], ego_s=self.s)


def test_option_reward_is_the_discounted_sum_of_low_level_rewards() -> None:
    env = ShailOptionsEnv(LineEnv(), OPTS, gamma=0.9)
    env.reset(seed=0)
    _, r, _, _, info = env.step(6)  # 10 m/s in 0.5 s: 5 steps with rewards 1..5
    assert info["duration"] == 5 and not info["aborted"]
    assert r == pytest.approx(sum(0.9 ** i * (i + 1) for i in range(5)))
    _, r2, _, _, info2 = env.step(6)  # the next option: rewards 6..10
    assert r2 == pytest.approx(sum(0.9 ** i * (i + 6) for i in range(5)))
    assert info["ll_obs"].shape == (5, 2) and info["ll_actions"].shape == (5,)
    assert np.allclose(info["ll_actions"], 0.8) and len(info["ll_infos"]) == 5
    assert np.allclose(info["ll_rewards"], [1, 2, 3, 4, 5])


def test_early_termination_fires_when_a_car_appears_ahead_mid_option() -> None:
    base = LineEnv(v0=6.0, car_at=lambda k: None if k < 2 else 12.0)
    env = ShailOptionsEnv(base, OPTS, PredictorConfig())
    obs, info = env.reset(seed=0)
    assert info["action_mask"].all()
    _, _, _, _, info = env.step(6)
    assert info["aborted"] and info["duration"] == 2
    assert info["action_mask"][0] and not info["action_mask"][6]
    # HAIL: the same option runs to its end
    hail = ShailOptionsEnv(LineEnv(v0=6.0, car_at=lambda k: None if k < 2 else 12.0), OPTS)
    hail.reset(seed=0)
    _, _, _, _, info = hail.step(6)
    assert not info["aborted"] and info["duration"] == 5 and hail.action_masks().all()


def test_masked_option_runs_hardbrake_instead() -> None:
    base = LineEnv(v0=8.0, car_at=lambda k: 12.0)
    env = ShailOptionsEnv(base, OPTS, PredictorConfig())
    env.reset(seed=0)
    assert not env.action_masks()[6]
    _, _, _, _, info = env.step(6)
    assert info["option"] == 6 and info["executed"] == 0 and base.actions[0] == -10.0
    with pytest.raises(InputError, match="not one of"):
        env.step(7)


def test_reaching_the_path_end_is_a_truncation_for_learning_only() -> None:
    for flag in (False, True):
        env = ShailOptionsEnv(LineEnv(v0=6.0, end_s=2.0), OPTS, end_is_truncation=flag)
        env.reset(seed=0)
        _, _, terminated, truncated, info = env.step(3)
        assert info["success"] and info["duration"] == 4  # 2 m at 6 m/s slowing to 4 m/s
        assert (terminated, truncated) == ((False, True) if flag else (True, False))


def test_smooth_tau_closes_the_speed_error_over_at_least_tau() -> None:
    fast = plans(OptionSet(family="smooth", tau=0.0, jerk=100.0), 3.0, 0.0)[0]
    slow = plans(OptionSet(family="smooth", tau=1.0, jerk=100.0), 3.0, 0.0)[0]
    i = V.tolist().index(4.0)
    # 1 m/s to gain: within the option's 0.5 s -> 2 m/s^2; over 1 s -> 1 m/s^2 at first
    assert fast[i, 0] == pytest.approx(2.0) and slow[i, 0] == pytest.approx(1.0)


@pytest.mark.filterwarnings("ignore::UserWarning")  # check_env on a wrapper, unbounded test observations
def test_options_env_passes_gymnasium_checks() -> None:
    from gymnasium.utils.env_checker import check_env

    env = ShailOptionsEnv(LineEnv(), OPTS, PredictorConfig())
    check_env(env, skip_render_check=True)


@pytest.mark.integration
def test_prediction_scene_matches_the_snapshot_every_step() -> None:
    """Every other vehicle of the sim's prediction scene sits, at its arc length, where the
    snapshot has it (replayed and handed-over ones), and the ego too."""
    from shail_sumo.envs.shail_env import ShailSumoEnv
    from shail_sumo.paths import SYNTHETIC_SCENARIO

    env = ShailSumoEnv(SYNTHETIC_SCENARIO, [0], reactive=True, time_limit_s=30.0)
    try:
        env.reset(seed=3)
        rng = np.random.default_rng(0)
        seen_reactive = 0
        for _ in range(600):
            sc = env.prediction_scene()
            snap = env.sim.last.snapshot
            assert np.array_equal(sc.others, snap.table)
            for i in range(len(sc.others)):
                a, b = sc.paths_offsets[sc.other_path[i]], sc.paths_offsets[sc.other_path[i] + 1]
                q = sc.paths_points[:, a:b]
                xy = np.interp(sc.other_s[i], q[0], q[1]), np.interp(sc.other_s[i], q[0], q[2])
                assert math.dist(xy, snap.xy[i]) < 2e-3  # consecutive samples within 1 mm are merged
            e = np.interp(sc.ego_s, sc.ego_ps, sc.ego_px), np.interp(sc.ego_s, sc.ego_ps, sc.ego_py)
            assert math.dist(e, snap.ego_xy) < 1e-9
            seen_reactive += int(snap.reactive.sum())
            _, _, te, tr, _ = env.step(rng.uniform(-0.3, 0.3, 1))
            if te or tr:
                env.reset()
        assert seen_reactive > 0  # handed-over vehicles were among them
    finally:
        env.close()
