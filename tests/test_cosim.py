"""Co-simulation: replay exactness, expert replay, reactive handover, the Gymnasium env, FCD export.

Runs on the committed synthetic scenario (sumo_nets/SYN_Roundabout); the FT checks need the shared data.
libsumo allows one simulation per process, so every test closes what it opens.
"""

from __future__ import annotations

import math
import subprocess
import sys
from pathlib import Path

import gymnasium as gym
import numpy as np
import pytest

import shail_sumo  # noqa: F401  (registers ShailSumo-v0)
from shail_sumo.errors import InputError
from shail_sumo.envs.shail_env import ShailSumoEnv
from shail_sumo.paths import SYNTHETIC_SCENARIO
from shail_sumo.sim.cosim import CoSimConfig, CoSimulation
from shail_sumo.sim.data import load_recording
from shail_sumo.sim.path import RecordedPath, expert_accelerations, step_dynamics

from ring_cases import stop_case
from ring_cases import wrap as _wrap
from shared_data import DATA, cli_in_process, needs_data

REPO = Path(__file__).resolve().parents[1]
SCN = SYNTHETIC_SCENARIO


def _centre_from_sumo(t, vid: str, length: float) -> tuple[float, float, float]:
    """SUMO reports the front bumper and a navigational angle; back to centre and math heading."""
    x, y = t.vehicle.getPosition(vid)
    h = math.radians(90.0 - t.vehicle.getAngle(vid))
    return x - 0.5 * length * math.cos(h), y - 0.5 * length * math.sin(h), h


@pytest.fixture()
def sim():
    s = CoSimulation(SCN, [0], CoSimConfig(reactive=False))
    yield s
    s.close()


def test_replayed_vehicles_sit_at_their_recorded_pose(sim: CoSimulation) -> None:
    rec = sim.data[0]
    ego = int(rec.egos()[10])
    sim.reset(0, ego)
    worst_d = worst_h = 0.0
    checked = 0
    for _ in range(150):
        res = sim.step(0.0)
        snap = res.snapshot
        ids_in_sumo = set(sim.t.vehicle.getIDList())
        assert str(ego) in ids_in_sumo
        # every recorded, routed vehicle of this frame is in SUMO, under its track id
        sl = rec.rows_at(sim.frame)
        expected = {str(int(rec.track_ids[k])) for k in rec.row_track[sl] if int(rec.track_ids[k]) in rec.vehicles}
        assert expected <= ids_in_sumo and ids_in_sumo <= expected | {str(ego)}
        for tid, (x, y), h, L in zip(snap.ids, snap.xy, snap.heading, snap.length):
            cx, cy, ch = _centre_from_sumo(sim.t, str(int(tid)), float(L))
            worst_d = max(worst_d, math.hypot(cx - x, cy - y))
            worst_h = max(worst_h, abs(_wrap(ch - h)))
            checked += 1
        if res.reached_end:
            break
    assert checked > 200
    assert worst_d < 0.05 and math.degrees(worst_h) < 1.0


def test_vehicles_enter_and_leave_at_their_recorded_frames(sim: CoSimulation) -> None:
    rec = sim.data[0]
    ego = int(rec.egos()[0])
    sim.reset(0, ego)
    for _ in range(300):
        sim.step(0.0)
        present = set(sim.t.vehicle.getIDList()) - {str(ego)}
        f = sim.frame
        alive = {str(int(t)) for t, f0, f1 in zip(rec.track_ids, rec.first_frame, rec.last_frame)
                 if f0 <= f <= f1 and int(t) in rec.vehicles and int(t) != ego}
        assert present == alive


def test_expert_replay_tracks_the_recording() -> None:
    rec = load_recording(SCN, 0)
    worst = []
    for tid in rec.egos()[:60]:
        path = rec.path(int(tid))
        acc, v0 = rec.expert_for(int(tid))
        s, v, err = 0.0, v0, 0.0
        for k, a in enumerate(acc):
            s, v, _ = step_dynamics(s, v, a)
            err = max(err, abs(s - path.s_at_frame[k + 1]))
        worst.append(err)
        assert np.all(np.abs(acc) <= 10.0)
    assert np.mean(np.array(worst) < 0.5) >= 0.95


def test_expert_accelerations_are_smooth() -> None:
    t = np.arange(0, 20, 0.1)
    s = 5 * t + 0.2 * np.sin(3 * t)  # smooth motion plus 0.2 m wobble
    noisy = s + np.random.default_rng(0).normal(0, 0.03, len(t))  # 3 cm tracking noise
    x = noisy
    path = RecordedPath.from_samples(1, x, np.zeros_like(x), np.zeros_like(x), np.gradient(x, 0.1))
    acc, _ = expert_accelerations(path)
    deadbeat = np.diff(np.gradient(noisy, 0.1)) / 0.1
    assert np.std(np.diff(acc)) < 0.25 * np.std(np.diff(deadbeat))


@pytest.mark.integration
def test_ego_moves_along_its_recorded_path_with_commanded_acceleration(sim: CoSimulation) -> None:
    rec = sim.data[0]
    ego = int(rec.egos()[3])
    res = sim.reset(0, ego)
    v0 = sim.ego_v
    for k in range(10):
        res = sim.step(2.0)
    assert sim.ego_v == pytest.approx(v0 + 2.0, abs=1e-9)
    x, y = res.snapshot.ego_xy
    path = rec.path(ego)
    d = np.min(np.hypot(path.x - x, path.y - y))
    assert d < 0.6  # on the recorded polyline (between its samples)
    for _ in range(40):
        res = sim.step(-10.0)
    assert sim.ego_v == 0.0 and res.snapshot.ego_accel == 0.0


def _stop_case(reactive: bool, stop_at: float) -> list[tuple[int, bool, int, float, bool]]:
    return stop_case(CoSimConfig(reactive=reactive), stop_at)


@pytest.mark.integration
def test_ego_stopped_in_the_ring_is_not_rear_ended_and_its_follower_stops() -> None:
    off = _stop_case(False, 0.5)
    rear = [e for e, h, _, dh, _ in off if h and dh < 30.0]
    assert rear, "no ego is rear-ended in pure replay: the case tests nothing"
    on = {e: rest for e, *rest in _stop_case(True, 0.5)}
    assert not any(on[e][0] for e in rear), "a stopped ego was rear-ended although traffic is reactive"
    assert all(on[e][1] >= 1 for e in rear)
    assert sum(on[e][3] for e in rear) >= len(rear) // 2  # followers come to a stop behind it


@pytest.mark.integration
def test_ego_in_the_ring_is_not_hit_by_an_entering_vehicle() -> None:
    # an ego standing in the ring where an entry merges is hit in the side by vehicles that entered
    # on the recorded gap; handed over, they yield to it
    off = _stop_case(False, 0.5)
    side = [e for e, h, _, dh, _ in off if h and dh >= 30.0]
    assert side, "no entering vehicle hits the ego in pure replay: the case tests nothing"
    on = {e: rest for e, *rest in _stop_case(True, 0.5)}
    assert not any(on[e][0] for e in side)


@pytest.mark.integration
def test_vehicles_spawning_behind_a_standing_ego_do_not_hit_it() -> None:
    off = _stop_case(False, 0.05)
    hit = [e for e, h, *_ in off if h]
    assert hit
    on = {e: rest for e, *rest in _stop_case(True, 0.05)}
    assert not any(on[e][0] for e in hit)


def test_env_checker_and_spaces() -> None:
    from gymnasium.utils.env_checker import check_env

    env = ShailSumoEnv(SCN, [0])
    try:
        check_env(env, skip_render_check=True)
        obs, info = env.reset(seed=3)
        assert env.observation_space.contains(obs)
        assert {"x", "y", "speed", "accel", "ego_collision", "handovers"} <= set(info)
    finally:
        env.close()


@pytest.mark.integration
def test_make_registered_env_and_same_seed_same_trajectory() -> None:
    def run(seed: int) -> np.ndarray:
        env = gym.make("ShailSumo-v0", scenario=str(SCN), recordings=[0], reactive=True)
        try:
            obs, info = env.reset(seed=seed)
            env.action_space.seed(seed)
            traj = [obs]
            for _ in range(80):
                obs, r, te, tr, info = env.step(env.action_space.sample())
                traj.append(np.concatenate([obs, [r, info["x"], info["y"]]])[: len(obs)])
                if te or tr:
                    obs, info = env.reset()
            return np.array(traj)
        finally:
            env.close()

    a, b, c = run(7), run(7), run(8)
    assert np.array_equal(a, b)
    assert not np.array_equal(a, c)


def test_env_misuse_errors() -> None:
    env = ShailSumoEnv(SCN, [0])
    try:
        with pytest.raises(InputError, match="before reset"):
            env.step(np.array([0.0]))
        with pytest.raises(InputError, match="track 999999"):
            env.reset(options={"ego": 999999})
        env.reset(seed=0)
        with pytest.raises(InputError, match="not finite"):
            env.step(np.array([np.nan]))
    finally:
        env.close()


@pytest.mark.integration
def test_one_simulation_per_process() -> None:
    env = ShailSumoEnv(SCN, [0])
    try:
        env.reset(seed=0)
        other = CoSimulation(SCN, [0])
        with pytest.raises(Exception, match="one per process"):
            other.reset(0, int(other.data[0].egos()[0]))
        other.close()
    finally:
        env.close()
        env.close()  # closing twice is safe


def test_episode_ends_with_success_at_the_end_of_the_path() -> None:
    env = ShailSumoEnv(SCN, [0], reactive=True)
    try:
        rec = env.sim.data[0]
        ego = int(rec.egos()[5])
        env.reset(options={"ego": ego})
        acc, _ = rec.expert_for(ego)
        done, k, info = False, 0, {}
        while not done:
            _, _, te, tr, info = env.step(np.array([acc[min(k, len(acc) - 1)] / 10.0]))
            k += 1
            done = te or tr
        assert info["success"] and not info["ego_collision"]
        assert info["s"] == pytest.approx(info["path_length"], abs=1.0)
    finally:
        env.close()


@pytest.mark.integration
def test_subproc_vec_env_two_workers() -> None:
    from stable_baselines3.common.env_util import make_vec_env
    from stable_baselines3.common.vec_env import SubprocVecEnv

    venv = make_vec_env(ShailSumoEnv, n_envs=2, seed=0, vec_env_cls=SubprocVecEnv,
                        env_kwargs={"scenario": str(SCN), "recordings": [0]},
                        vec_env_kwargs={"start_method": "fork"})
    try:
        obs = venv.reset()
        assert obs.shape == (2, 27)
        for _ in range(30):
            obs, rew, done, infos = venv.step(np.zeros((2, 1), np.float32))
        assert obs.shape == (2, 27) and len(infos) == 2
        assert infos[0]["ego"] != infos[1]["ego"] or infos[0]["t"] != infos[1]["t"]
    finally:
        venv.close()


@pytest.mark.integration
def test_export_fcd_holds_recorded_poses_at_recorded_times(tmp_path: Path) -> None:
    import sumolib

    rec = load_recording(SCN, 0)
    ego = int(rec.egos()[12])
    out = tmp_path / "trace.xml"
    proc = subprocess.run([sys.executable, "-m", "shail_sumo.cli", "export-fcd", "--scenario", str(SCN),
                           "--recording", "0", "--ego", str(ego), "--model", "expert", "--out", str(out)],
                          capture_output=True, text=True, cwd=REPO)
    assert proc.returncode == 0, proc.stderr
    k_of = {int(t): k for k, t in enumerate(rec.track_ids)}
    n_checked, worst, ids_seen = 0, 0.0, set()
    for step, veh in sumolib.xml.parse_fast_nested(str(out), "timestep", ["time"], "vehicle", ["id", "x", "y", "angle"]):
        tid = int(veh.id)
        ids_seen.add(tid)
        if tid == ego:
            continue
        k = k_of[tid]
        frame = int(round(float(step.time) * 10))
        j = frame - int(rec.first_frame[k])
        x, y = rec.trk_x[rec.trk_start[k] + j], rec.trk_y[rec.trk_start[k] + j]
        h = math.radians(90.0 - float(veh.angle))
        cx, cy = float(veh.x) - 0.5 * rec.length[k] * math.cos(h), float(veh.y) - 0.5 * rec.length[k] * math.sin(h)
        worst = max(worst, math.hypot(cx - x, cy - y))
        n_checked += 1
    assert ego in ids_seen and len(ids_seen) > 3 and n_checked > 100
    assert worst < 0.05


def test_export_fcd_bad_input_exits_2(tmp_path: Path) -> None:
    proc = cli_in_process("export-fcd", "--scenario", tmp_path, "--ego", "1", "--out", tmp_path / "t.xml")
    assert proc.returncode == 2 and "manifest.json" in proc.stderr and "Traceback" not in proc.stderr


@needs_data
def test_ft_expert_replay_within_half_a_metre() -> None:
    from converters.tracks import read_tracks

    rec = read_tracks(DATA / "recorded_trackfiles" / "DR_USA_Roundabout_FT" / "vehicle_tracks_000.csv")
    ok = 0
    for tr in rec.tracks:
        path = RecordedPath.from_samples(tr.track_id, tr.x, tr.y, tr.psi, tr.speed)
        acc, v0 = expert_accelerations(path)
        s, v, worst = 0.0, v0, 0.0
        for k, a in enumerate(acc):
            s, v, _ = step_dynamics(s, v, a)
            x, y, _ = path.pose(s)
            worst = max(worst, math.hypot(x - tr.x[k + 1], y - tr.y[k + 1]))
        ok += worst <= 0.5
    assert ok / len(rec.tracks) >= 0.95


@pytest.mark.integration
def test_export_fcd_with_a_checkpoint_policy(tmp_path: Path) -> None:
    from stable_baselines3 import PPO

    env = ShailSumoEnv(SCN, [0])
    try:
        model = PPO("MlpPolicy", env, n_steps=64, batch_size=32, seed=0, device="cpu")
        model.save(tmp_path / "policy.zip")
    finally:
        env.close()
    ego = int(load_recording(SCN, 0).egos()[2])
    out = tmp_path / "trace.xml"
    proc = subprocess.run([sys.executable, "-m", "shail_sumo.cli", "export-fcd", "--scenario", str(SCN), "--ego",
                           str(ego), "--policy", str(tmp_path / "policy.zip"), "--out", str(out)],
                          capture_output=True, text=True, cwd=REPO)
    assert proc.returncode == 0, proc.stderr
    assert out.stat().st_size > 1000 and f'id="{ego}"' in out.read_text()
    bad = tmp_path / "bad.zip"
    bad.write_text("no")
    proc = cli_in_process("export-fcd", "--scenario", SCN, "--ego", ego, "--policy", bad, "--out", tmp_path / "t2.xml")
    assert proc.returncode == 2 and "not a Stable-Baselines3 checkpoint" in proc.stderr
    assert not (tmp_path / "t2.xml").exists()


def test_sumo_driver_mode_hands_the_ego_to_sumo() -> None:
    from shail_sumo.errors import ConfigError

    with pytest.raises(ConfigError, match="ego_driver"):
        CoSimConfig(ego_driver="human")
    env = ShailSumoEnv(SCN, [0], ego_driver="sumo")
    try:
        rec = env.sim.data[0]
        ego = int(rec.egos()[4])
        _, info = env.reset(options={"ego": ego})
        start = np.array([info["x"], info["y"]])
        done, steps, speeds = False, 0, []
        while not done and steps < 1000:
            _, _, te, tr, info = env.step(np.array([-1.0], np.float32))  # ignored: SUMO drives
            speeds.append(info["speed"])
            steps += 1
            done = te or tr
        assert max(speeds) > 3.0  # it drove although the action said "brake"
        assert np.hypot(info["x"] - start[0], info["y"] - start[1]) > 20.0
        assert info["success"] or info["ego_collision"] or tr
    finally:
        env.close()


@pytest.mark.integration
def test_sumo_driven_egos_drive_before_they_arrive() -> None:
    env = ShailSumoEnv(SCN, [0], ego_driver="sumo")
    try:
        short = 0
        for ego in env.sim.data[0].egos()[:12]:
            env.reset(options={"ego": int(ego)})
            steps, done, info = 0, False, {}
            while not done:
                _, _, te, tr, info = env.step(np.array([0.0], np.float32))
                steps += 1
                done = te or tr
            short += info["success"] and steps < 30  # "arrived" within 3 s: not a real trip
        assert short == 0
    finally:
        env.close()


def test_handover_prediction_of_a_sumo_driven_ego_starts_where_sumo_has_it() -> None:
    """A SUMO-driven ego leaves its recorded path (other lane centre, waiting at a yield line), so the
    handover prediction extrapolates its SUMO pose (constant speed and yaw rate), never the recorded
    path at the same arc length."""
    env = ShailSumoEnv(SCN, [0], ego_driver="sumo")
    try:
        ego = int(env.sim.data[0].egos()[4])
        env.reset(options={"ego": ego})
        worst_path_gap = 0.0
        for _ in range(60):
            env.step(np.array([0.0], np.float32))
            sim = env.sim
            x, y, h = sim._pose  # where SUMO has the ego (front bumper -> centre)
            t = np.array([0.0, 1.0, 2.0])
            px, py, ph = sim._ego_prediction(t)
            assert math.hypot(px[0] - x, py[0] - y) < 1e-9 and abs(ph[0] - h) < 1e-9
            # one second ahead it has moved about v * 1 s from where SUMO has it
            assert abs(math.hypot(px[1] - x, py[1] - y) - sim.ego_v) < 0.05 * sim.ego_v + 1e-6
            rx, ry, _ = sim.ego_path.pose(sim.ego_s)
            worst_path_gap = max(worst_path_gap, math.hypot(rx - x, ry - y))
        assert worst_path_gap > 0.1  # the SUMO ego did leave its recorded path, so the test means something
    finally:
        env.close()


@pytest.mark.parametrize("reactive, pair_buffer", [(False, 64), (True, 64), (True, 0)])
@pytest.mark.integration
def test_collision_fast_path_equals_the_full_report(reactive: bool, pair_buffer: int) -> None:
    """The simulator's per-step shortcut (cached replayed pairs, box tests near the ego only) gives
    exactly :func:`collision_report` of the step's snapshot, also when its buffer of candidate
    pairs is too short for them."""
    from shail_sumo.features.safety import collision_report

    env = ShailSumoEnv(SCN, [0], reactive=reactive)
    try:
        env.sim._pairs = np.zeros((pair_buffer, 2), np.int64)
        env.reset(seed=4)
        rng = np.random.default_rng(4)
        ego_hits = handovers = 0
        for _ in range(3000):
            _, _, te, tr, info = env.step(rng.uniform(-1, 1, 1))
            res = env.sim.last
            assert res.collision == collision_report(res.snapshot)
            ego_hits += res.collision.ego_collided
            handovers += res.handovers
            if te or tr:
                env.reset()
    finally:
        env.close()
    assert ego_hits > 0 and (handovers > 0) == reactive  # both paths exercised


@pytest.mark.integration
def test_info_carries_the_collision_report_of_every_step() -> None:
    """The env's info spells out the no-collision entries itself (the usual step): they must be
    exactly the report's own ``as_info()``, on collision steps and on all others."""
    env = ShailSumoEnv(SCN, [0], reactive=True)
    try:
        env.reset(seed=5)
        rng = np.random.default_rng(5)
        kinds = set()
        for _ in range(1500):
            _, _, te, tr, info = env.step(rng.uniform(-1, 1, 1))
            report = env.sim.last.collision.as_info()
            assert {k: info[k] for k in report} == report
            kinds.add(bool(report["collision"]))
            if te or tr:
                env.reset()
    finally:
        env.close()
    assert kinds == {False, True}


@pytest.mark.integration
def test_the_fused_observation_is_the_registered_one_of_every_step() -> None:
    """The default layout comes out of the simulation's scene kernel (StepResult.observation): it
    must equal the registered function on the step's snapshot, bit for bit; another layout is
    computed by its own function, and the simulation then computes none."""
    from shail_sumo.features.observations import get_observation, shail_observation

    for layout in ("shail", "reference12"):
        env = ShailSumoEnv(SCN, [0], reactive=True, observation=layout)
        try:
            obs, _ = env.reset(seed=2)
            rng = np.random.default_rng(2)
            handed_over = 0
            for _ in range(800):
                res = env.sim.last
                assert (res.observation is not None) == (layout == "shail")
                assert np.array_equal(obs, get_observation(layout).fn(res.snapshot))
                if layout == "shail":
                    assert np.array_equal(obs, shail_observation(res.snapshot))
                handed_over += bool(res.snapshot.reactive.any())
                obs, _, te, tr, _ = env.step(rng.uniform(-1, 1, 1))
                if te or tr:
                    obs, _ = env.reset()
        finally:
            env.close()
        assert handed_over > 0  # scenes with handed-over vehicles among them


def test_step_result_of_step_equals_the_keyword_constructor() -> None:
    import dataclasses

    from shail_sumo.features.safety import CollisionReport
    from shail_sumo.features.snapshot import Snapshot
    from shail_sumo.sim.cosim import StepResult

    snap = Snapshot(0.1, 3, np.zeros(2), 0.0, 1.0, 0.0, 0.0, 4.5, 1.8)
    args = (snap, CollisionReport(other_pairs=1), True, 2, (5, 6), np.ones(27, np.float32))
    fast, slow = StepResult.of_step(*args), StepResult(*args)
    for f in dataclasses.fields(StepResult):
        assert getattr(fast, f.name) is getattr(slow, f.name), f.name
    with pytest.raises(dataclasses.FrozenInstanceError):
        fast.handovers = 0  # type: ignore[misc]
