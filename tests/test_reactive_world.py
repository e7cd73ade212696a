"""The reactive world on hand-made scenes and on the shared recordings.

Hand-made: a platoon behind a braking ego (the followers are handed over, one after the other, and
stop short), a handed-over car queued behind a slow replayed car (it stays behind it and never runs
ahead of its recorded schedule), and a merge where the handed-over car on the yielding lanelet
waits for the late ego. Each case also runs in pure replay, where the same deviation of the ego
ends in a contact (so the case tests something). Shared data: the Expert on its own recording is
the recording, bit for bit (no handover, every episode record equal to pure replay's).
"""

from __future__ import annotations

import math
from pathlib import Path
from typing import Callable

import numpy as np
import pytest

import maps_factory as mf
from converters.scenario import ConvertRequest, convert_scenario
from converters.tracks import EXPECTED_HEADER
from shail_sumo.sim.cosim import CoSimConfig, CoSimulation

from shared_data import needs_data

REPO = Path(__file__).resolve().parents[1]
DT = 0.1


def _along(pts: np.ndarray, s: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    seg = np.hypot(*np.diff(pts, axis=0).T)
    cum = np.concatenate([[0.0], np.cumsum(seg)])
    x, y = np.interp(s, cum, pts[:, 0]), np.interp(s, cum, pts[:, 1])
    h = np.unwrap(np.arctan2(np.diff(pts[:, 1]), np.diff(pts[:, 0])))
    mid = 0.5 * (cum[1:] + cum[:-1])
    return x, y, np.interp(s, mid, h)


def _track(track_id: int, pts: np.ndarray, s0: float, speeds: np.ndarray, first_frame: int = 1) -> list[str]:
    """CSV rows of one 4.5 x 1.8 m car on polyline ``pts`` from arc length ``s0`` with ``speeds``
    (m/s per 0.1 s frame), trapezoidal positions."""
    v = np.asarray(speeds, float)
    s = s0 + np.concatenate([[0.0], np.cumsum(0.5 * (v[1:] + v[:-1]) * DT)])
    x, y, h = _along(pts, s)
    rows = []
    for k in range(len(v)):
        f = first_frame + k
        rows.append(f"{track_id},{f},{f * 100},car,{x[k]:.3f},{y[k]:.3f},{v[k] * math.cos(h[k]):.3f},"
                    f"{v[k] * math.sin(h[k]):.3f},{h[k]:.4f},4.5,1.8")
    return rows


def _scene(tmp_path: Path, m: mf.TinyMap, tracks: list[list[str]]) -> Path:
    osm = m.write(tmp_path / "map")
    csv = tmp_path / "vehicle_tracks_000.csv"
    csv.write_text("\n".join([",".join(EXPECTED_HEADER)] + [r for t in tracks for r in t]) + "\n")
    out = tmp_path / "scn"
    convert_scenario(ConvertRequest(osm, out, {0: csv}))
    return out


def _drive(scn: Path, reactive: bool, ego: int, accel: Callable[[CoSimulation, int], float], steps: int,
           watch: Callable[[CoSimulation], None] | None = None) -> dict:
    """Run the ego with ``accel(sim, step)``; what happened: ego collision, any two vehicles
    overlapping, induced pairs, the tracks ever handed over."""
    sim = CoSimulation(scn, [0], CoSimConfig(reactive=reactive))
    out = {"ego_collision": False, "other_pairs": 0, "induced": 0, "handed_over": set()}
    try:
        sim.reset(0, ego)
        for k in range(steps):
            res = sim.step(accel(sim, k))
            out["ego_collision"] |= res.collision.ego_collided
            out["other_pairs"] += res.collision.other_pairs
            out["induced"] += len(res.induced_pairs)
            out["handed_over"] |= {r.track_id for r in sim.reactive.values()}
            if watch is not None:
                watch(sim)
            if res.reached_end or sim.frame + 1 >= sim.rec.frame_end:
                break
    finally:
        sim.close()
    return out


def _straight_line() -> np.ndarray:
    u = np.array([math.cos(mf.STRAIGHT_HEADING), math.sin(mf.STRAIGHT_HEADING)])
    p0 = np.array(mf.STRAIGHT_START)
    return np.array([p0, p0 + 160.0 * u])


def test_a_platoon_behind_a_braking_ego_is_handed_over_and_stops_short(tmp_path: Path) -> None:
    line = _straight_line()
    n = 135
    tracks = [_track(1, line, 50.0, np.full(n, 8.0))]  # the ego, followed by three cars 12 m apart
    tracks += [_track(tid, line, 50.0 - 12.0 * i, np.full(n, 8.0)) for i, tid in enumerate((2, 3, 4), start=1)]
    scn = _scene(tmp_path, mf.straight(), tracks)

    def brake(sim: CoSimulation, k: int) -> float:
        return 0.0 if k < 10 else -6.0

    replay = _drive(scn, False, 1, brake, 80)
    assert replay["ego_collision"], "the followers never reach the stopped ego in replay: the case tests nothing"
    speeds: dict[int, float] = {}
    world = _drive(scn, True, 1, brake, 80,
                   watch=lambda sim: speeds.update({r.track_id: r.v for r in sim.reactive.values()}))
    assert not world["ego_collision"] and world["other_pairs"] == 0 and world["induced"] == 0
    assert {2, 3} <= world["handed_over"]  # the cascade reaches the second and third followers
    assert speeds[2] < 0.05 and speeds[3] < 0.05  # standing behind the stopped ego


def test_a_handed_over_car_queued_behind_a_slow_replayed_car_stays_behind_it(tmp_path: Path) -> None:
    line = _straight_line()
    n = 200
    # A crawls, stops for 6 s, then goes on; B queues 9 m behind it in the recording
    t = np.arange(n) * DT
    v_a = np.clip(np.maximum(2.0 - (t - 4.0), t - 10.0), 0.0, 2.0)
    v_ego = np.where(t < 10.0, v_a, 5.0)  # the ego's recorded path reaches past the queue
    tracks = [_track(10, line, 70.0, v_a), _track(11, line, 61.0, v_a), _track(1, line, 35.0, v_ego)]
    scn = _scene(tmp_path, mf.straight(), tracks)
    rec_b = {}

    def rush(sim: CoSimulation, k: int) -> float:
        # the ego hurries towards B, then brakes to a stop well behind it
        rec = sim.rec
        kb = rec.index_of(11)
        xb, yb = rec.trk_x[rec.trk_start[kb] + sim.frame - rec.first_frame[kb]], rec.trk_y[rec.trk_start[kb] + sim.frame - rec.first_frame[kb]]
        gap = math.hypot(xb - sim._pose[0], yb - sim._pose[1])
        return 2.0 if gap > 12.0 and sim.ego_v < 6.0 else -8.0 if gap < 10.0 else 0.0

    def watch(sim: CoSimulation) -> None:
        rec = sim.rec
        for r in sim.reactive.values():
            if r.track_id == 11:
                path = r.path
                j = min(sim.frame - int(rec.first_frame[r.k]), len(path.s_at_frame) - 1)
                rec_b.setdefault("ahead_of_schedule", 0.0)
                rec_b["ahead_of_schedule"] = max(rec_b["ahead_of_schedule"], r.s - float(path.s_at_frame[j]))

    world = _drive(scn, True, 1, rush, 190, watch)
    assert 11 in world["handed_over"]
    assert world["other_pairs"] == 0 and world["induced"] == 0 and not world["ego_collision"]
    assert rec_b["ahead_of_schedule"] <= 1e-6  # never ahead of its recorded schedule


def test_a_handed_over_car_on_the_yielding_lanelet_waits_for_the_late_ego(tmp_path: Path) -> None:
    m = mf.merge()
    x0, y0 = 300.0, -200.0
    main = np.array([(x0, y0), (x0 + 140.0, y0)])
    side = np.vstack([mf.bezier((x0, y0 - 22), (x0 + 30, y0 - 22), (x0 + 50, y0), (x0 + 80, y0), 60),
                      [(x0 + 140.0, y0)]])
    n = 160
    tracks = [_track(1, main, 2.0, np.full(n, 8.0))]  # at the merge point (x 380) at 9.75 s
    side_len = float(np.hypot(*np.diff(side[:-1], axis=0).T).sum())
    # S enters the merge point 1.6 s after the ego: apart in the recording
    tracks.append(_track(2, side, side_len - 8.0 * (9.75 + 1.6), np.full(n, 8.0)))
    scn = _scene(tmp_path, m, tracks)
    passed: dict[int, int] = {}

    def late(sim: CoSimulation, k: int) -> float:
        return -2.0 if 30 <= k < 40 else 0.0  # the ego slows to 6 m/s before the merge: it is late

    def watch(sim: CoSimulation) -> None:
        snap = sim.last.snapshot
        if sim._pose[0] > x0 + 80 and 1 not in passed:
            passed[1] = sim.frame
        for tid, (x, _) in zip(snap.ids.tolist(), snap.xy.tolist()):
            if tid == 2 and x > x0 + 80 and 2 not in passed:
                passed[2] = sim.frame

    replay = _drive(scn, False, 1, late, 150)
    assert replay["ego_collision"], "the side car misses the late ego in replay: the case tests nothing"
    world = _drive(scn, True, 1, late, 150, watch)
    assert 2 in world["handed_over"]
    assert not world["ego_collision"] and world["other_pairs"] == 0
    assert passed[1] < passed.get(2, 10**9)  # it let the ego through first


def _episodes(scenario: str, recording: int, model: str, reactive: bool, max_egos: int | None) -> list:
    """The evaluation's episodes of ``model``, in this process."""
    from shail_sumo.envs.shail_env import EnvConfig
    from shail_sumo.evaluation.evaluate import EvalConfig, episode_setup
    from shail_sumo.sim.data import load_recording

    egos = [int(e) for e in load_recording(scenario, recording).egos(EnvConfig().min_ego_frames)][:max_egos]
    env, run = episode_setup(EvalConfig(scenario=scenario, model=model, reactive=reactive,
                                        test_recordings=(recording,)), model)
    try:
        return [run(e)[0] for e in egos]
    finally:
        env.close()


@pytest.mark.parametrize("scene", ["DR_USA_Roundabout_FT", "DR_USA_Roundabout_EP", "DR_USA_Intersection_EP0",
                                   "DR_USA_Intersection_MA"])
@needs_data
def test_the_expert_on_its_recording_is_the_recording(scene: str, shared_scenario) -> None:
    """Recording 004 of every shared scene, its first 40 egos (every recording and every ego:
    ``benchmarks/reactive_world.py``, and the ``slow`` test below)."""
    _expert_equals_replay(shared_scenario(scene, [4]), [4], max_egos=40)


@pytest.mark.slow
@pytest.mark.parametrize("scene", ["DR_USA_Roundabout_FT", "DR_USA_Roundabout_EP", "DR_USA_Intersection_EP0",
                                   "DR_USA_Intersection_MA"])
@needs_data
def test_the_expert_on_every_recording_is_the_recording(scene: str, shared_scenario) -> None:
    _expert_equals_replay(shared_scenario(scene, [0, 1, 2, 3, 4]), [0, 1, 2, 3, 4], max_egos=None)


def _expert_equals_replay(out: Path, recordings: list[int], max_egos: int | None) -> None:
    scene = out.name
    for r in recordings:
        world = _episodes(str(out), r, "expert", True, max_egos)
        replay = _episodes(str(out), r, "expert", False, max_egos)
        assert len(world) == len(replay) > 0
        assert sum(e.handovers for e in world) == 0 and not any(e.induced_collision for e in world)
        assert all(a == b for a, b in zip(world, replay)), f"{scene} {r:03d}: the Expert's world is not the recording"
