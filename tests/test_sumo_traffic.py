"""SUMO-driven traffic (``--traffic sumo``): every other vehicle enters at its recorded time, place and
speed and SUMO drives it; on the embedded synthetic roundabout."""

from __future__ import annotations

import collections
import json

import numpy as np
import pytest
from ring_cases import stop_case

from shail_sumo.errors import ConfigError
from shail_sumo.paths import SYNTHETIC_SCENARIO
from shail_sumo.sim.cosim import TRAFFIC_MODES, CoSimConfig, CoSimulation

SCN = SYNTHETIC_SCENARIO


def _stop_case(traffic: str, stop_at: float) -> list[tuple[int, bool, float]]:
    """(ego, hit by another vehicle?, heading difference to the hitter) of egos stopping at ``stop_at``
    of their path (:func:`ring_cases.stop_case`) in ``traffic``."""
    return [(e, hit, dh) for e, hit, _, dh, _ in stop_case(CoSimConfig(**TRAFFIC_MODES[traffic]), stop_at)]


@pytest.mark.integration
def test_sumo_traffic_stops_behind_and_yields_to_an_ego_standing_in_the_ring() -> None:
    """Replayed traffic runs into an ego that stops in the ring, from behind and, entering, from the
    side; SUMO's drivers see it: they stop behind it and wait at the entry (its junction is occupied)."""
    replay = _stop_case("replay", 0.5)
    rear = [e for e, hit, dh in replay if hit and dh < 30.0]
    side = [e for e, hit, dh in replay if hit and dh >= 30.0]
    assert rear and side, "replayed traffic does not hit a stopped ego: the case tests nothing"
    driven = {e: hit for e, hit, _ in _stop_case("sumo", 0.5)}
    assert not any(driven[e] for e in rear + side)


def _first_minor_link(t, route: list[str]) -> tuple[str | None, str | None]:
    """The first edge of ``route`` whose link to the next one is minor (it must yield there), and the
    junction of that link (its internal lanes' prefix, e.g. ':n2')."""
    for a, b in zip(route, route[1:]):
        for lk in t.lane.getLinks(f"{a}_0"):
            if lk[0].rsplit("_", 1)[0] == b:
                if not lk[1]:
                    return a, lk[4].split("_")[0]
                break
    return None, None


@pytest.mark.integration
def test_an_ego_waiting_at_its_ring_entry_is_passed_by_the_ring_traffic() -> None:
    """The ego yields at its entry (a minor link): it stops at the stop line and waits 15 s. SUMO's
    ring traffic has the right of way there and does not yield to it: the ring vehicles pass the
    entry's junction at speed (none below 3 m/s), and nobody hits the waiting ego."""
    sim = CoSimulation(SCN, [0], CoSimConfig(**TRAFFIC_MODES["sumo"]))
    waited = passing = 0
    try:
        rec = sim.data[0]
        for ego in rec.egos()[:40]:
            ego = int(ego)
            sim.reset(0, ego)
            veh, vid = sim.t.vehicle, str(ego)
            edge, junction = _first_minor_link(sim.t, list(rec.vehicles[ego].route))
            if edge is None:
                continue
            stop_at = sim.t.lane.getLength(f"{edge}_0") - 1.0
            braking, held, speeds, hit = False, 0, {}, False
            for _ in range(600):
                if not braking and vid in veh.getIDList():
                    d = veh.getDrivingDistance(vid, edge, stop_at, 0)
                    braking = 0 <= d < sim.ego_v ** 2 / 8.0 + 1.5  # stops there braking with 4 m/s^2
                res = sim.step(-4.0 if braking else 0.0)
                if res.collision.ego_collided:
                    hit = True
                    break
                if braking and sim.ego_v == 0.0:
                    held += 1
                    for r in sim.reactive.values():
                        if veh.getLaneID(r.vid).startswith(junction + "_"):
                            speeds.setdefault(r.track_id, []).append(r.v)
                    if held >= 150:
                        break
            if not held:
                continue  # it ran into a queue before its entry (it does not follow): not the case
            assert not hit, f"ego {ego} was hit while it waited at its entry"
            waited += 1
            passing += len(speeds)
            assert all(min(v) > 3.0 for v in speeds.values()), (ego, {k: min(v) for k, v in speeds.items()})
    finally:
        sim.close()
    assert waited >= 15 and passing >= 30, (waited, passing)


def test_drive_traffic_reproduces_the_recorded_arrivals_per_exit() -> None:
    """Every vehicle entering at its recorded time, place and speed and driven by SUMO leaves by its
    route's exit: per recording and exit with five or more recorded departures, SUMO's arrivals within
    the recording's time are within 10 % of the recorded ones; travel times (recordings 000-004 pooled)
    within 10 % at the median."""
    sim = CoSimulation(SCN, list(range(5)), CoSimConfig(**TRAFFIC_MODES["sumo"]))
    err = []
    for r in range(5):
        run = sim.drive_traffic(r)
        rows = run["vehicles"]
        assert len(rows) == len(sim.data[r].vehicles) and all(v["arrived_s"] is not None for v in rows)
        end = max(v["recorded_exit_s"] for v in rows)
        left = [v for v in rows if v["recorded_exit_s"] < end]  # the rest is still there when the recording ends
        recorded = collections.Counter(v["route"][-1] for v in left)
        sumo = collections.Counter(v["route"][-1] for v in rows if v["arrived_s"] <= end)
        busy = [e for e, n in recorded.items() if n >= 5]
        assert len(busy) >= 3
        for e in busy:
            assert abs(sumo[e] - recorded[e]) <= 0.1 * recorded[e], (r, e, recorded[e], sumo[e])
        err += [(v["arrived_s"] - v["recorded_exit_s"]) / (v["recorded_exit_s"] - v["entered_s"]) for v in left]
        assert not run["overlaps"], run["overlaps"]
    assert abs(float(np.median(err))) <= 0.1


def test_traffic_modes_are_checked() -> None:
    assert CoSimConfig(**TRAFFIC_MODES["sumo"]).traffic == "sumo"
    assert CoSimConfig().traffic == "reactive" and CoSimConfig(reactive=False).traffic == "replay"
    with pytest.raises(ConfigError, match="reactive=False"):
        CoSimConfig(sumo_traffic=True)
    from shail_sumo.envs.shail_env import ShailSumoEnv

    with pytest.raises(ConfigError, match="traffic='dense'"):
        ShailSumoEnv(SCN, [0], traffic="dense")


def test_evaluations_in_sumo_traffic_are_a_table_group_of_their_own() -> None:
    from shail_sumo.evaluation.evaluate import EvalConfig
    from shail_sumo.evaluation.table import group_of

    assert group_of({"experiment": "A", "reactive": False, "sumo_traffic": True}) == "A (SUMO traffic)"
    assert group_of({"experiment": "A", "reactive": False}) == "A (replay)"
    with pytest.raises(ConfigError, match="reactive=False"):
        EvalConfig(str(SCN), "A", "idm", sumo_traffic=True)


def test_traffic_scale_adds_copies_of_recorded_vehicles_that_all_get_in() -> None:
    """``traffic_scale`` 1.5 on the synthetic recording 000: half as many vehicles again, each copying
    a recorded one's route, entry place and speed at another's entry time (the same for the same
    seed); every one enters and arrives, and no two boxes overlap."""
    sim = CoSimulation(SCN, [0], CoSimConfig(**TRAFFIC_MODES["sumo"]))
    plain = sim.drive_traffic(0)["vehicles"]
    run = sim.drive_traffic(0, traffic_scale=1.5, seed=3)
    rows = run["vehicles"]
    assert len(rows) == len(plain) + round(0.5 * len(plain))
    assert sum(r["copy"] > 0 for r in rows) == round(0.5 * len(plain))
    assert all(r["entered_sumo_s"] is not None and r["arrived_s"] is not None for r in rows)
    assert not run["overlaps"]
    again = sim.drive_traffic(0, traffic_scale=1.5, seed=3)["vehicles"]
    assert [(r["track"], r["copy"], r["arrived_s"]) for r in again] == [(r["track"], r["copy"], r["arrived_s"]) for r in rows]
    with pytest.raises(ConfigError, match="traffic_scale=0.5"):
        sim.drive_traffic(0, traffic_scale=0.5)


def test_env_at_twice_the_demand_lets_in_twice_the_vehicles_and_the_cli_checks_the_factor(tmp_path) -> None:
    """In an episode at ``traffic_scale`` 2, about twice as many vehicles enter after its start as at
    the recorded demand (the episode starts with the recorded vehicles of its first frame)."""
    from shared_data import cli_in_process

    from shail_sumo.envs.shail_env import ShailSumoEnv

    entered = {}
    for f in (1.0, 2.0):
        env = ShailSumoEnv(SCN, [0], cosim=CoSimConfig(**TRAFFIC_MODES["sumo"], traffic_scale=f))
        entered[f] = 0
        try:
            for ego in (20, 40, 60, 80):
                env.reset(seed=0, options={"ego": ego})
                sim = env.unwrapped.sim
                at_start, seen = set(sim.reactive), set()
                for _ in range(300):
                    *_, te, tr, _ = env.step(np.zeros(1, np.float32))
                    seen |= set(sim.reactive)
                    # extra vehicles are on their tracks' paths for the safety layer too
                    assert len(sim.prediction_scene().other_path) == sim.last.snapshot.n
                    if te or tr:
                        break
                entered[f] += len(seen - at_start)
        finally:
            env.close()
    assert entered[1.0] >= 10 and 1.6 * entered[1.0] <= entered[2.0] <= 2.4 * entered[1.0], entered
    with pytest.raises(ConfigError, match="traffic_scale=2"):
        CoSimConfig(traffic_scale=2.0)
    bad = cli_in_process("evaluate", "--model", "idm", "--scenario", SCN, "--traffic-scale", "2", "--out", tmp_path / "o")
    assert bad.returncode == 2 and "--traffic sumo" in bad.stderr and not (tmp_path / "o").exists()


def test_sumo_traffic_on_the_all_way_stop_intersection_lets_every_recorded_vehicle_in_and_out(shared_scenario) -> None:
    """EP0 000 in SUMO-driven traffic: the map's all-way stop is a SUMO ``allway_stop`` junction, and
    vehicles placed at their recorded entry on a passage that leads off their route (tracks 21, 23,
    24, 27 enter inside the upstream junction on the passage to the right-turn lane, with a solid
    line to the lane they need) are put on the passage their route goes on from: every recorded
    vehicle enters, and those four arrive at their route's end."""
    scenario = shared_scenario("DR_USA_Intersection_EP0", [0])
    manifest = json.loads((scenario / "manifest.json").read_text())
    (stop,) = manifest["network"]["all_way_stops"]
    assert stop["junctions"]
    sim = CoSimulation(scenario, [0], CoSimConfig(**TRAFFIC_MODES["sumo"]))
    res = sim.drive_traffic(0)
    assert all(v["entered_sumo_s"] is not None for v in res["vehicles"])
    arrived = {v["track"] for v in res["vehicles"] if v["arrived_s"] is not None}
    assert {21, 23, 24, 27} <= arrived


@pytest.mark.integration
def test_training_runs_in_sumo_traffic_and_its_run_records_it(tmp_path) -> None:
    """``train --traffic sumo``: the training workers drive in SUMO-driven traffic (at
    ``--traffic-scale`` times the demand), and the run's config says so, for ``--resume``."""
    from shared_data import cli_in_process
    from shail_sumo.training.vec import training_venv

    venv = training_venv([str(SYNTHETIC_SCENARIO)], [0], 2, 0, 5.0,
                         cosim=CoSimConfig(**TRAFFIC_MODES["sumo"], traffic_scale=1.5))
    try:
        assert venv.get_attr("traffic") == ["sumo", "sumo"]
        venv.reset()
        for _ in range(20):
            venv.step(np.full((2, 1), 0.2, np.float32))
    finally:
        venv.close()
    run = tmp_path / "gail"
    res = cli_in_process("train", "--model", "gail", "--steps", "256", "--envs", "2", "--traffic", "sumo",
                         "--traffic-scale", "1.5", "--scenario", SYNTHETIC_SCENARIO, "--out", run)
    assert res.returncode == 0, res.stderr
    cfg = json.loads((run / "config.json").read_text())
    assert cfg["gail"]["sumo_traffic"] is True and cfg["gail"]["traffic_scale"] == 1.5
    assert cfg["gail"]["reactive"] is False
    bad = cli_in_process("train", "--model", "gail", "--steps", "256", "--traffic-scale", "2", "--scenario",
                         SYNTHETIC_SCENARIO, "--out", tmp_path / "bad")
    assert bad.returncode == 2 and "traffic_scale" in bad.stderr and not (tmp_path / "bad").exists()
