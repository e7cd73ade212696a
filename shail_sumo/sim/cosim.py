"""Co-simulation of one recording in libsumo: replayed and reactive traffic around an
acceleration-controlled ego.

* Non-ego vehicles replay their recording: they enter and leave at their recorded frames and are
  placed at their recorded pose every step (``moveToXY`` of the front bumper, keepRoute 1 within
  their matched route, the sublane model keeping the lateral offset), so SUMO knows their lanes.
  SUMO ids are the track ids.
* The ego moves along its *recorded path* with longitudinal double-integrator dynamics from the
  commanded acceleration (clipped to [-10, 10] m/s^2, v >= 0, trapezoidal update, 0.1 s).
* Reactive traffic (``reactive=True``, the CLI's ``--traffic reactive``): a replayed vehicle is
  handed over when its recorded future would overlap the predicted future of the ego or of a
  vehicle already handed over, at a frame where the recording has the two apart
  (:mod:`shail_sumo.features.reactive`); controlled vehicles are predicted along their recorded
  motion offset by their lag, so that an ego on its recorded schedule (the Expert) leaves the
  recording untouched, and the cascade goes as deep as the traffic does. A handed-over vehicle
  keeps to its recorded path; its speed comes from SUMO's car-following model (the vType's, by
  ``vehicle.getFollowSpeed``) behind every vehicle on its path and before every point of it that
  another vehicle will occupy first (merges, crossings), and it never runs ahead of its recorded
  schedule; it stays handed over until it leaves. ``reactive=False`` (``--traffic replay``) is pure
  replay.
* SUMO-driven traffic (``sumo_traffic=True``, ``--traffic sumo``): every other vehicle is placed
  where and when it is first recorded in the episode, at its recorded speed, and from the next step
  on SUMO drives it along its matched route (its vType's car following, the network's right of way,
  lane changes; no moveToXY) until it arrives; the ego is a vehicle on its route that they see.

SUMO time runs on across episodes (one SUMO session per process); ``frame`` is always the *recorded*
frame. The FCD export and a SUMO-driven ego start a session of their own at the ego's first frame
for every episode (SUMO time is then recorded time; SUMO's drivers carry no state from one episode
to the next).
"""

from __future__ import annotations

import math
import tempfile
from pathlib import Path
from typing import Sequence

import numpy as np
from lxml import etree

from shail_sumo.errors import ConfigError, InputError
from shail_sumo.features.kernels import (
    DECISION_BAND,
    SCREEN_MARGIN,
    any_pair_may_touch,
    scene_contacts,
    touch_pairs,
)
from shail_sumo.features.reactive import (
    DV_BAND,
    LAG_BAND,
    advance_all_poses,
    box_meets_any,
    conflicts_binding,
    future_on_schedule,
    handover_all,
)
from shail_sumo.features.safety import (
    PENETRATION_TOL,
    CollisionReport,
    collision_report_on_pairs,
    overlaps_pairs,
)
from shail_sumo.features.observations import SHAIL_CONSTS, SHAIL_SIZE
from shail_sumo.features.option_safety import PredictionScene
from shail_sumo.features.snapshot import Snapshot
from shail_sumo.sim.cosim_types import TRAFFIC_MODES, CoSimConfig, StepResult, _Reactive  # noqa: F401  (re-exported)
from shail_sumo.sim.data import RecordingData, load_recording, scenario_manifest
from shail_sumo.sim.path import A_MAX, DT, RecordedPath, step_dynamics
from shail_sumo.sim.session import GuiConfig, SimulationError, SumoSession
from shail_sumo.sim.sumo_traffic import SumoTraffic, extra_vehicles

_DEG = 180.0 / math.pi
#: moveToXY's keepRoute for every placed vehicle (replayed, handed over, the path-driven ego): 1 maps
#: the recorded front bumper onto the nearest lane of the vehicle's own route (never a lane elsewhere,
#: never none within the radius); with the sublane model on (``--lateral-resolution``) SUMO keeps the
#: exact position and clamps only its lateral offset *on that lane* to the lane's band, so the vehicle
#: always has a lane. keepRoute 2 (placement anywhere, off the network if need be) left 4.6 % of FT
#: vehicle-steps without a lane, and SUMO's FCD writer crashed on some of them (docs/design.md).
KEEP_ROUTE = 1
_NO_COLLISION = CollisionReport()
_NO_ROWS = np.zeros(0, np.int64)
_NO_EXTRA = np.zeros((0, 6))
_NO_PAIRS = np.zeros((0, 2), np.int64)
_NO_OBS = np.zeros(0, np.float32)  # scene_contacts: no observation wanted


def vids_of(rec: RecordingData, k: int) -> str:
    return str(int(rec.track_ids[k]))


class CoSimulation(SumoTraffic):
    """Thin stateful wrapper around the pure replay tables; one per process (libsumo). SUMO-driven
    traffic's part is :class:`~shail_sumo.sim.sumo_traffic.SumoTraffic`."""

    def __init__(self, scenario: str | Path, recordings: Sequence[int] = (0,), config: CoSimConfig = CoSimConfig()) -> None:
        self.scenario = Path(scenario)
        self.manifest = scenario_manifest(self.scenario)
        if not recordings:
            raise ConfigError("recordings is empty; give at least one recording number, e.g. recordings=[0]")
        self.recordings = [int(r) for r in recordings]
        self.config = config
        self.data: dict[int, RecordingData] = {r: load_recording(self.scenario, r) for r in self.recordings}
        self.session: SumoSession | None = None
        self._tmp: tempfile.TemporaryDirectory | None = None
        self.rec: RecordingData | None = None
        self._in_sumo: set[int] = set()  # track indices with a SUMO vehicle
        self.reactive: dict[int, _Reactive] = {}
        self._garrays_key: tuple[int, ...] | None = None  # the group _garrays holds (_group_arrays)
        self._garrays: dict = {}
        self._pairs = np.zeros((64, 2), np.int64)  # scene_contacts' candidate pairs (a scratch buffer)
        # per recording, per frame: its rows, tracks, and (track, moveToXY arguments) per row (filled lazily)
        self._frames_cache: dict[int, dict[int, tuple[slice, set[int], list[tuple[int, tuple]]]]] = {}
        self.handover_total = 0
        self._lane_length: dict[str, float] = {}  # SUMO lane id -> its length (the network's, fixed)
        #: (vehicle, lane) -> whether the vehicle's next link from that lane is minor (its route fixes it)
        self._minor_link: dict[tuple[str, str], bool] = {}
        self.last: StepResult | None = None  # what the last reset/step produced
        #: compute the ``"shail"`` observation with the scene, in the same compiled call, into
        #: ``StepResult.observation`` (the env turns this on when that is its layout)
        self.shail_observation = False
        #: run the simulation in sumo-gui (set before the session starts, on the first reset)
        self.gui: GuiConfig | None = None

    # ------------------------------------------------------------------------------------------
    def _start(self, begin_frame: int | None = None) -> None:
        if self.session is not None and self.session.is_open:
            return
        self._tmp = tempfile.TemporaryDirectory(prefix="shail-sumo-")
        add = Path(self._tmp.name) / "vehicles.add.xml"
        root = etree.Element("additional")
        for r, rec in self.data.items():
            for tid, info in rec.vehicles.items():
                vt = dict(info.vtype)
                vt["id"] = f"r{r}_t{tid}"
                vt.setdefault("latAlignment", "center")  # sublane model: SUMO-driven vehicles keep to the lane's middle
                etree.SubElement(root, "vType", vt)
                etree.SubElement(root, "route", {"id": f"r{r}_{tid}", "edges": " ".join(info.route)})
        etree.ElementTree(root).write(str(add))
        extra: list[str] = ["--collision.action", "warn" if self.config.sumo_collisions else "none"]
        if not self.config.sumo_traffic:  # SUMO-driven traffic: lanes without sublanes (sumo_traffic.py)
            extra += ["--lateral-resolution", f"{self.config.lateral_resolution:g}"]
        if self.config.fcd_file is not None:
            extra += ["--fcd-output", str(self.config.fcd_file), "--fcd-output.acceleration", "true"]
            if self.config.fcd_geo:
                extra += ["--fcd-output.geo", "true"]
        begin = 0.0 if begin_frame is None else begin_frame * DT
        self.session = SumoSession(next(iter(self.data.values())).net_file, [add], begin=begin, extra_args=extra,
                                   gui=self.gui).start()
        self.t = self.session.traci

    def close(self) -> None:
        if self.session is not None:
            self.session.close()
            self.session = None
        if self._tmp is not None:
            self._tmp.cleanup()
            self._tmp = None

    # ------------------------------------------------------------------------------------------
    def reset(self, recording: int, ego_id: int, start_frame: int | None = None) -> StepResult:
        """Start an episode: the scene at the ego's first recorded frame (or ``start_frame``)."""
        if recording not in self.data:
            raise InputError(f"recording {recording:03d} was not loaded; pass it in recordings={self.recordings}")
        rec = self.data[recording]
        k = rec.index_of(ego_id)
        if ego_id not in rec.vehicles:
            raise InputError(f"track {ego_id} of recording {recording:03d} has no route (map matching failed); "
                             "choose another ego (see manifest match_quality)")
        f0 = int(rec.first_frame[k]) if start_frame is None else int(start_frame)
        if not rec.first_frame[k] <= f0 < rec.last_frame[k]:
            raise InputError(f"start frame {f0} is outside track {ego_id}'s frames "
                             f"{rec.first_frame[k]}..{rec.last_frame[k]}")
        sumo_drives = self.config.ego_driver == "sumo" or self.config.sumo_traffic
        if sumo_drives and self.session is not None:
            # SUMO's drivers carry state from one episode to the next (its random numbers, junction
            # waiting times): each episode of a SUMO-driven ego or of SUMO-driven traffic gets a session
            # of its own, so that it is the same whichever episodes ran before it (in evaluate,
            # export-fcd, a fresh worker)
            self.close()
        if (self.config.fcd_file is not None or sumo_drives) and self.session is None:
            self._start(begin_frame=f0)  # SUMO time == recorded time (FCD timestep t is recorded time t)
        self._start()
        t = self.t
        for vid in list(t.vehicle.getIDList()):
            t.vehicle.remove(vid)
        self._in_sumo.clear()
        self.reactive.clear()
        self._pending: list[int] = []  # vehicles waiting to enter until their entry is clear, in order
        self._release: list[str] = []  # SUMO-driven traffic placed this step: SUMO drives them from the next
        #: SUMO-driven traffic's extra vehicles (traffic_scale > 1), by entry frame
        self._extra_due = (extra_vehicles(rec, self.config.traffic_scale, self.config.traffic_seed)
                           if self.config.traffic_scale > 1.0 else {})
        self._garrays_key = None  # track indices of another recording mean other vehicles
        self._minor_link.clear()  # the same vehicle id is another track in another recording
        self.handover_total = 0
        self.rec = rec
        self._frame_moves = self._frames_cache.setdefault(recording, {})
        self.ego_k = k
        self._ego_first_frame = int(rec.first_frame[k])
        self.ego_id = int(ego_id)
        self.ego_path = rec.path(self.ego_id)
        _, v0 = rec.expert_for(self.ego_id)
        self.ego_s = float(self.ego_path.s_at_frame[f0 - rec.first_frame[k]])
        self.ego_v = v0 if f0 == rec.first_frame[k] else float(self.ego_path.speed_at_frame[f0 - rec.first_frame[k]])
        self.ego_a = 0.0
        # the ego's centre and heading, set wherever the ego moves: on its path, or where SUMO has it
        self._pose = self.ego_path.pose(self.ego_s)
        self.ego_heading = self._pose[2]
        self.ego_yaw_rate = 0.0
        self.frame = f0
        self.step_count = 0
        self._prefix = f"r{recording}_"
        self._ego_vid = str(self.ego_id)
        self._sumo_ego = self.config.ego_driver == "sumo"
        self._ego_arrived = False
        self._ego_seen = False
        self._ego_len = float(rec.length[k])
        self._ego_wid = float(rec.width[k])
        self._frame_pairs = rec.frame_pairs
        self._ego_end = self.ego_path.length - 1e-6
        n_h = int(round(self.config.horizon_s / DT))
        self._hf_check = np.arange(1, n_h + 1)  # the handover check's frames ahead
        self._hf_entry = np.arange(0, n_h + 1)  # an entering vehicle's: from its first frame
        self._hf_conf = np.arange(0, n_h + 1, 2)  # the handed-over vehicles' conflicts' (every 0.2 s)
        self._ahead = np.arange(0.0, self.config.lookahead_m, 0.5)
        # tracks never replayed this episode: the ego, unmatched tracks (no route), handed-over ones
        self._skip = {k} | rec.unrouted
        self._skip_mask = np.zeros(len(rec.track_ids), bool)  # same as _skip, for numpy
        self._skip_mask[list(self._skip)] = True
        self._hidden = np.zeros(len(rec.track_ids), bool)  # not drawn from the recording: ego, reactive, gone
        self._hidden[k] = True
        self._place(f0, first=True)
        t.simulationStep()
        if self._sumo_ego:
            self._read_sumo_ego()
        if self.config.sumo_traffic:
            self._read_driven()
        return self._observe(handovers=0)

    # ------------------------------------------------------------------------------------------
    def step(self, accel: float) -> StepResult:
        """Advance 0.1 s with the ego's commanded acceleration (m/s^2)."""
        if self.rec is None:
            raise InputError("step() before reset(); call reset(recording, ego) first")
        f = self.frame + 1
        self._advance_reactive()  # from the scene at the current frame, the ego included
        if not self._sumo_ego:
            s, v, a = step_dynamics(self.ego_s, self.ego_v, float(accel))
            self.ego_s, self.ego_v, self.ego_a = s, v, a
            self._pose = self.ego_path.pose(s)
            h = self._pose[2]
            self.ego_yaw_rate = (h - self.ego_heading) / DT
            self.ego_heading = h
        self.frame = f
        self._place(f)
        self.t.simulationStep()
        if self._sumo_ego:
            self._read_sumo_ego()
        if self.config.sumo_traffic:
            self._read_driven()
        self.step_count += 1
        handovers = 0
        if self.config.reactive and self.step_count % self.config.check_every == 0:
            handovers = self._check_handover(f)
        return self._observe(handovers)

    def prediction_scene(self) -> PredictionScene:
        """The safety layer's view of the last step (:mod:`shail_sumo.features.option_safety`): the
        ego on its recorded path, and every other vehicle of the snapshot (same rows) with its
        recorded path and where it is on it (replayed: at the frame's sample; handed over: its state)."""
        if self.last is None:
            raise InputError("prediction_scene() before reset(); call reset(recording, ego) first")
        rec = self.rec
        snap = self.last.snapshot
        sl = self._rows
        rk = rec.row_track[sl]
        visible = ~self._hidden[rk]
        ks = rk[visible]
        s = rec.row_s[sl][visible]
        if self.reactive:
            ks = np.concatenate([ks, np.array([r.k for r in self.reactive.values()], np.int64)])
            s = np.concatenate([s, [r.s for r in self.reactive.values()]])
        if len(ks) != snap.n:  # the snapshot's rows are gathered in this order (gather_scene)
            raise RuntimeError(f"prediction scene has {len(ks)} vehicles, the snapshot {snap.n}")
        offsets, points = rec.flat_paths
        p = self.ego_path
        return PredictionScene(p.s, p.x, p.y, p.heading, self.ego_s, self.ego_v, self._ego_len, self._ego_wid,
                               snap.table, ks.astype(np.int64), np.asarray(s, np.float64), offsets, points)

    def vehicles_without_lane(self) -> list[str]:
        """The SUMO vehicles that have no lane after the last step (SUMO's lane id ""): none, by
        :data:`KEEP_ROUTE` and the sublane model; a check for tests and benchmarks (one getter per vehicle)."""
        veh = self.t.vehicle
        return [v for v in veh.getIDList() if not veh.getLaneID(v)]

    def expert_accel(self) -> float:
        """The recorded ego's derived acceleration for the next step (0 past its recording)."""
        acc, _ = self.rec.expert_for(self.ego_id)
        j = self.frame - int(self.rec.first_frame[self.ego_k])
        return float(acc[j]) if j < len(acc) else 0.0

    # ------------------------------------------------------------------------------------------
    def _move(self, vid: str, x: float, y: float, h: float, length: float) -> None:
        c, s_ = math.cos(h), math.sin(h)
        self.t.vehicle.moveToXY(vid, "", -1, x + 0.5 * length * c, y + 0.5 * length * s_,
                                (90.0 - h * _DEG) % 360.0, KEEP_ROUTE, self.config.match_threshold)

    def _add_ego(self) -> None:
        """Insert the ego as a SUMO-driven vehicle at its matched departure lane and position."""
        info = self.rec.vehicles[self.ego_id]
        vid = self._ego_vid
        self.t.vehicle.add(vid, f"{self._prefix}{self.ego_id}", typeID=f"{self._prefix}t{self.ego_id}", depart="now",
                           departLane=str(info.depart_lane), departPos=f"{info.depart_pos:.2f}",
                           departSpeed="max")  # the highest speed SUMO deems safe there
        self.t.vehicle.setMaxSpeed(vid, self.config.sumo_driver_v0)
        self.t.vehicle.setSpeedFactor(vid, 1.0)
        self._in_sumo.add(self.ego_k)

    def _read_sumo_ego(self) -> None:
        """After a step: the SUMO-driven ego's state (front bumper -> centre), or its arrival."""
        t, vid = self.t, self._ego_vid
        if vid not in t.vehicle.getIDList():
            # gone after having driven: it arrived at its route's end; never inserted: SUMO could
            # not place it (the episode then runs out as truncated, never as a success)
            self._ego_arrived = self._ego_seen
            return
        self._ego_seen = True
        x, y = t.vehicle.getPosition(vid)
        h = math.radians(90.0 - t.vehicle.getAngle(vid))
        v = t.vehicle.getSpeed(vid)
        self.ego_a = (v - self.ego_v) / DT
        self.ego_s += DT * (v + self.ego_v) / 2.0
        self.ego_v = v
        self.ego_yaw_rate = math.remainder(h - self.ego_heading, 2 * math.pi) / DT
        self.ego_heading = h
        self._pose = (x - 0.5 * self._ego_len * math.cos(h), y - 0.5 * self._ego_len * math.sin(h), h)

    def _add(self, k: int) -> None:
        tid = int(self.rec.track_ids[k])
        self.t.vehicle.add(str(tid), f"{self._prefix}{tid}", typeID=f"{self._prefix}t{tid}", depart="now",
                           departLane="first", departPos="base", departSpeed="0")
        self.t.vehicle.setSpeedMode(str(tid), 0)
        self.t.vehicle.setLaneChangeMode(str(tid), 0)
        self._in_sumo.add(k)

    def _place(self, f: int, first: bool = False) -> None:
        """Put every vehicle where it is at recorded frame ``f`` (the ego and reactive ones by state)."""
        rec = self.rec
        at = self._frame_moves.get(f)
        if at is None:  # the frame's rows, its tracks, and per row its track and moveToXY arguments
            sl = rec.rows_at(f)
            fx, fy, ang, vids, rk = rec.row_front
            thr = self.config.match_threshold
            at = self._frame_moves[f] = (sl, set(rk[sl]), [(rk[i], (vids[i], "", -1, fx[i], fy[i], ang[i], KEEP_ROUTE, thr))
                                                           for i in range(sl.start, sl.stop)])
        self._rows, tracks, moves = at  # the frame's rows, for the rest of the step
        move = self.t.vehicle.moveToXY
        skip = self._skip
        in_sumo = self._in_sumo
        present = tracks - skip
        reactive = self.config.reactive and not first
        driven = self.config.sumo_traffic
        for k in sorted(present - in_sumo):
            if (reactive and self._entry_blocked(k)) or (driven and not first and self._driven_entry_blocked(k, f)):
                self._pending.append(k)  # it enters once its entry is clear (handed over, or driven by SUMO)
                self._hide(k)
                present.discard(k)
                continue
            if driven:
                self._drive(k, f)  # placed at its recorded pose now, driven by SUMO from the next step
                continue
            self._add(k)
            if reactive and self._enters_into_conflict(k, f):
                present.discard(k)  # now placed by its state, below
        if driven and self._extra_due:
            self._enter_due(f)
        if self._pending:
            self._enter_pending_driven(f) if driven else self._enter_pending(f)
        try:
            for k, a in moves:
                if k not in skip:
                    move(*a)
        except self.t.TraCIException as exc:  # a recorded pose beyond match_threshold of its route's lanes
            raise SimulationError(f"recording {rec.recording:03d}, frame {f}: {exc} (the track leaves its "
                                  f"matched route; raise CoSimConfig.match_threshold or re-convert)") from exc
        # reactive vehicles and the ego are placed by their state (SUMO-driven traffic by SUMO)
        for k, r in list(self.reactive.items()):
            if driven:
                present.add(k)
                continue
            if r.s >= r.path.length:
                del self.reactive[k]
                self._skip.add(k)
                continue
            present.add(k)
            self._move(r.vid, *r.pose, r.length)
        present.add(self.ego_k)
        if self.ego_k not in in_sumo:
            self._add_ego() if self._sumo_ego else self._add(self.ego_k)
        if not self._sumo_ego:
            self._move(self._ego_vid, *self._pose, self._ego_len)
        gone = in_sumo - present
        if gone:
            for k in gone:
                self.t.vehicle.remove(vids_of(rec, k))
            in_sumo &= present

    # ------------------------------------------------------------------------------------------
    def _observe(self, handovers: int) -> StepResult:
        """The step's snapshot and its :func:`collision_report`, fast: one compiled call
        (:func:`~shail_sumo.features.kernels.scene_contacts`) gathers the scene and screens the
        pairs of the ego and of the handed-over vehicles with anyone, and counts those that
        overlap without the ego; the exact test runs only when the ego may be hit. Overlaps between
        two vehicles drawn from the recording, which the recording fixes, come from a per-frame
        cache."""
        rec = self.rec
        sl = self._rows
        # x, y, heading, speed, length, width of every vehicle drawn from the recording, then of
        # the handed-over ones by their state
        if self.reactive:
            extra = np.array([r.row for r in self.reactive.values()])
            g = self._group_arrays()
            extra_ids, reactive_ids = g["track_ids"], g["track_id_tuple"]
        else:
            extra, extra_ids, reactive_ids = _NO_EXTRA, _NO_ROWS, ()
        x, y, h = self._pose
        obs = np.empty(SHAIL_SIZE, np.float32) if self.shail_observation else _NO_OBS
        table, ids, n_pairs, others = scene_contacts(
            sl.start, sl.stop, rec.row_track, self._hidden, rec.row_table, rec.row_ids, extra, extra_ids, x, y, h,
            self._ego_len, self._ego_wid, SCREEN_MARGIN, PENETRATION_TOL, DECISION_BAND, self._pairs,
            self.ego_v, self.ego_yaw_rate, SHAIL_CONSTS, obs)
        snap = Snapshot.of_arrays(self.frame * DT, self.ego_id, np.array((x, y)), h, self.ego_v, self.ego_yaw_rate,
                                  self.ego_a, self._ego_len, self._ego_wid, ids, table,
                                  len(extra_ids))
        n = self._replayed_pairs()
        if others < 0:  # the ego may be hit, or a pair is within rounding of the threshold
            if n_pairs <= len(self._pairs):
                i, j = self._pairs[:n_pairs].T.copy()
            else:  # more candidates than the buffer holds: the screen again, in full
                m = len(extra_ids)
                i, j, _ = touch_pairs(np.arange(len(ids) - m, len(ids)), x, y, h, self._ego_len, self._ego_wid,
                                      snap.xy, snap.heading, snap.length, snap.width, SCREEN_MARGIN)
            report = collision_report_on_pairs(snap, i, j, n)
        else:
            n += others
            report = CollisionReport(other_pairs=n) if n else _NO_COLLISION
        induced = self._induced_pairs(snap) if self.reactive and report.other_pairs else ()
        self.last = StepResult.of_step(snap, report, self._ego_arrived or self.ego_s >= self._ego_end, handovers,
                                       reactive_ids, obs if self.shail_observation else None, induced)
        return self.last

    def _induced_pairs(self, snap: Snapshot) -> tuple[tuple[int, int], ...]:
        """The overlapping pairs of non-ego vehicles with a handed-over one (two replayed vehicles
        are where the recording has them) whose recorded boxes at this frame are apart, by the same
        test (:func:`overlaps_pairs`); a pair with a member not recorded now counts too."""
        rec = self.rec
        f = self.frame
        i, j = overlaps_pairs(snap.xy, snap.heading, snap.length, snap.width)
        n_rep = snap.n - len(self.reactive)
        keep = (i >= n_rep) | (j >= n_rep)
        if not keep.any():
            return ()
        rk = rec.row_track[self._rows]
        # per row its track (an extra vehicle of traffic_scale: a key past the tracks, never recorded)
        ks = np.concatenate([rk[~self._hidden[rk]], np.fromiter(self.reactive, np.int64, len(self.reactive))])
        m = len(rec.track_ids)
        out = []
        for a, b in zip(i[keep].tolist(), j[keep].tolist()):
            ka, kb = int(ks[a]), int(ks[b])
            boxes = []
            for k in (ka, kb):
                if k < m and rec.first_frame[k] <= f <= rec.last_frame[k]:
                    r = rec.trk_start[k] + f - rec.first_frame[k]
                    boxes.append((rec.trk_x[r], rec.trk_y[r], rec.trk_h[r], rec.length[k], rec.width[k]))
            if len(boxes) == 2:
                x, y, h, ln, wd = (np.array(c) for c in zip(*boxes))
                if len(overlaps_pairs(np.column_stack([x, y]), h, ln, wd)[0]):
                    continue  # the recording has the two touching as well
            out.append((int(snap.ids[a]), int(snap.ids[b])))
        return tuple(out)

    def _replayed_pairs(self) -> int:
        """How many pairs of vehicles drawn from the recording overlap at this frame (the recording
        fixes them: computed once per frame, cached), not counting hidden ones (ego, handed over)."""
        pairs = self._frame_pairs.get(self.frame)
        if pairs is None:
            rec = self.rec
            sl = self._rows
            kk = rec.row_track[sl]
            rows = rec.row_table[sl]
            xy, hd, ln, wd = rows[:, :2], rows[:, 2], rows[:, 4], rows[:, 5]
            if any_pair_may_touch(xy, hd, ln, wd, SCREEN_MARGIN):  # rare: recorded boxes seldom overlap
                i, j = overlaps_pairs(xy, hd, ln, wd)
                pairs = np.column_stack([kk[i], kk[j]])
            else:
                pairs = _NO_PAIRS
            self._frame_pairs[self.frame] = pairs
        if len(pairs) == 0:
            return 0
        return int(np.count_nonzero(~(self._hidden[pairs[:, 0]] | self._hidden[pairs[:, 1]])))

    # ------------------------------------------------------------------------------------------
    def _check_handover(self, f: int) -> int:
        """Hand over every replayed vehicle whose recorded future (it is replayed: known) would
        overlap a controlled vehicle's predicted future within ``horizon_s``, at a frame where the
        recording has the two apart (:func:`~shail_sumo.features.reactive.handover_all`). The ego
        is predicted along its recorded motion offset by its lag (:func:`predict_on_path`), which is
        the recording itself for an ego on its recorded schedule: the Expert's world stays the
        recording; an ego off its schedule (lag or speed deficit beyond :data:`LAG_BAND` /
        :data:`DV_BAND`) also by its current acceleration held (down to a stop). A handed-over
        vehicle is predicted by its free driving under its schedule and by its current acceleration
        held (a vehicle that yields or queues may keep braking where its free motion would go on).
        A SUMO-driven ego is predicted at constant speed and yaw rate from where SUMO has it. A
        vehicle handed over joins the controlled ones, so the cascade goes as deep as the traffic
        does."""
        found = self._handover_candidates(f, self._hf_check, self._rows.start, self._rows.stop)
        for k in found.tolist():
            self._hand_over_recorded(k, f)
        self.handover_total += len(found)
        return len(found)

    def _handover_candidates(self, f: int, hf: np.ndarray, start: int, stop: int) -> np.ndarray:
        """The replayed vehicles of rows ``start:stop`` of frame ``f`` to hand over
        (:func:`handover_all`; the controlled vehicles predicted as :meth:`_check_handover` says)."""
        rec = self.rec
        e_pose, e_on, e_off = self._ego_future(f, hf)
        g = self._group_arrays()
        group, ks = g["group"], g["ks"]
        offsets, points = rec.flat_paths
        s_off, s_all, v_all = rec.flat_schedules
        return handover_all(e_pose, e_on, self._ego_len, self._ego_wid, self.ego_k, e_off, self.ego_s, self.ego_v,
                            self.ego_a, offsets, points, s_off, s_all, v_all, ks, np.array([r.s for r in group]),
                            np.array([r.v for r in group]), np.array([r.a for r in group]), f - rec.first_frame[ks],
                            g["length"], g["width"], rec.row_track[start:stop], rec.row_xy[start:stop],
                            self._skip_mask, f, hf, rec.first_frame, rec.last_frame, rec.trk_start, rec.trk_x,
                            rec.trk_y, rec.trk_h, rec.trk_v, rec.length, rec.width, DT, PENETRATION_TOL)

    def _hand_over_recorded(self, k: int, f: int, v_max: float = math.inf) -> None:
        """Hand vehicle ``k`` over at its recorded state of frame ``f`` (speed at most ``v_max``)."""
        rec = self.rec
        path = rec.path(int(rec.track_ids[k]))
        jj = min(max(f - int(rec.first_frame[k]), 0), len(path.s_at_frame) - 1)
        self._hand_over(k, path, float(path.s_at_frame[jj]), min(float(path.speed_at_frame[jj]), v_max))

    def _ego_future(self, f: int, hf: np.ndarray) -> tuple[np.ndarray, np.ndarray, bool]:
        """The ego's predicted poses (H, 3) ``hf`` frames after ``f``, whether still on its path
        then (H,), and whether it is off its recorded schedule: along its recorded motion offset by
        its lag (:func:`predict_on_path`), or, when SUMO drives it, at constant speed and yaw rate
        from where SUMO has it (:meth:`_ego_prediction`; never off schedule)."""
        if self._sumo_ego:
            e_pose = np.empty((len(hf), 3))
            e_pose[:, 0], e_pose[:, 1], e_pose[:, 2] = self._ego_prediction(hf * DT)
            return e_pose, np.ones(len(hf), bool), False
        p = self.ego_path
        return future_on_schedule(p.s, p.x, p.y, p.heading, p.s_at_frame, p.speed_at_frame,
                                  f - self._ego_first_frame, self.ego_s, self.ego_v, hf, DT, LAG_BAND, DV_BAND)

    def _group_arrays(self) -> dict:
        """The handed-over vehicles in their order, their track indices, track ids (array and
        tuple), lengths and widths (rebuilt when the group changes)."""
        key = tuple(self.reactive)
        if self._garrays_key != key:
            group = list(self.reactive.values())
            tids = tuple(r.track_id for r in group)
            self._garrays = {"group": group, "ks": np.array([r.k for r in group], np.int64),
                             "track_ids": np.array(tids, np.int64), "track_id_tuple": tids,
                             "length": np.array([r.length for r in group]), "width": np.array([r.width for r in group])}
            self._garrays_key = key
        return self._garrays

    def _ego_prediction(self, t: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """A SUMO-driven ego's predicted centres and headings ``t`` seconds ahead: it leaves its
        recorded path (other lane, waiting at a yield line), so at constant speed and yaw rate from
        where SUMO has it."""
        x, y, h = self._pose
        v, w = self.ego_v, min(max(self.ego_yaw_rate, -1.0), 1.0)  # a lane switch's jump is no turn
        ph = h + w * t
        if abs(w) < 1e-3:
            return x + v * t * math.cos(h), y + v * t * math.sin(h), ph
        return x + v / w * (np.sin(ph) - math.sin(h)), y - v / w * (np.cos(ph) - math.cos(h)), ph

    def _enters_into_conflict(self, k: int, f: int) -> bool:
        """A vehicle entering at frame ``f`` whose recorded future (from ``f`` on) overlaps a
        controlled vehicle's predicted one is handed over at once, entering no faster than lets it
        stop short of what stands on its path."""
        rec = self.rec
        sl = self._rows
        row = sl.start + int(np.flatnonzero(rec.row_track[sl] == k)[0])
        if not len(self._handover_candidates(f, self._hf_entry, row, row + 1)):
            return False
        self._hand_over_recorded(k, f)
        self._enter_safely(k, f)
        return True

    def _enter_safely(self, k: int, f: int) -> None:
        """A vehicle just handed over at its entry: no faster than lets it stop short of what
        stands on or will occupy its path."""
        r = self.reactive[k]
        cons = self._conflicts(f)[0][-1]
        ok = np.isfinite(cons[:, 0])
        if ok.any():
            v_safe = np.sqrt(2 * 4.5 * np.maximum(cons[ok, 0] - 1.0, 0.0)) + cons[ok, 1]
            r.v = min(r.v, float(v_safe.min()))
        self.handover_total += 1

    def _entry_blocked(self, k: int) -> bool:
        """Whether a controlled vehicle (a handed-over one, the ego when off its recorded schedule)
        stands on or just ahead of vehicle ``k``'s entry (its first recorded pose; the box
        lengthened by 2 m ahead and behind), or a vehicle still waiting to enter has its entry
        within 10 m (they enter in order): a vehicle enters only where there is room, as SUMO
        inserts vehicles."""
        rec = self.rec
        j = int(rec.trk_start[k])
        x, y, h = float(rec.trk_x[j]), float(rec.trk_y[j]), float(rec.trk_h[j])
        # the ego where the recording has it: the recording has the entry clear
        return self._entry_taken(k, x, y, (x, y, h, float(rec.length[k]) + 4.0, float(rec.width[k]) + 0.4),
                                 self._ego_off_schedule())

    def _entry_taken(self, key: int, x: float, y: float, box: tuple[float, float, float, float, float],
                     with_ego: bool) -> bool:
        """Whether vehicle ``key`` (a track index; past the tracks an extra vehicle of
        ``traffic_scale``) cannot enter at (``x``, ``y``): a vehicle still waiting to enter has its
        entry within 10 m (they enter in order), or a controlled vehicle (handed over or driven by
        SUMO; with ``with_ego`` the ego too) meets ``box`` (centre x, y, heading, length, width)."""
        rec = self.rec
        m = len(rec.track_ids)
        for q in self._pending:
            i = int(rec.trk_start[q % m])
            if q != key and math.hypot(rec.trk_x[i] - x, rec.trk_y[i] - y) < 10.0:
                return True
        others = [(self._pose, self._ego_len, self._ego_wid)] if with_ego else []
        others += [(r.pose, r.length, r.width) for r in self.reactive.values()]
        if not others:
            return False
        xy = np.array([p[:2] for p, _, _ in others])
        hd = np.array([p[2] for p, _, _ in others])
        ln, wd = np.array([o[1] for o in others]), np.array([o[2] for o in others])
        return box_meets_any(*box, xy[:, 0], xy[:, 1], hd, ln, wd, PENETRATION_TOL)

    def _ego_off_schedule(self) -> bool:
        """Whether the ego is away from its recorded place and speed (beyond :data:`LAG_BAND` /
        :data:`DV_BAND`), or driven by SUMO (inserted: it may be anywhere)."""
        if self._sumo_ego:
            return self._ego_seen
        return self._ego_future(self.frame, self._hf_check[:0])[2]

    def _hide(self, k: int) -> None:
        """Vehicle ``k`` is no longer drawn from the recording (handed over, or waiting to enter)."""
        self._skip.add(k)
        self._skip_mask[k] = True
        self._hidden[k] = True

    def _enter_pending(self, f: int) -> None:
        """Let in, in order, the vehicles waiting at their entries whose entry is clear now:
        handed over at the start of their path, at their recorded entry speed or slower."""
        rec = self.rec
        waiting, self._pending = self._pending, []
        for k in waiting:  # self._pending holds those before it still waiting
            if self._entry_blocked(k):
                self._pending.append(k)
                continue
            path = rec.path(int(rec.track_ids[k]))
            self._add(k)
            self._hand_over(k, path, 0.0, float(path.speed_at_frame[0]))
            self._enter_safely(k, f)

    def _hand_over(self, k: int, path: RecordedPath, s: float, v: float) -> None:
        """From now on vehicle ``k`` moves by its (s, v) state along its path, not by the recording."""
        rec = self.rec
        self.reactive[k] = _Reactive(k, path, s, v, vid=vids_of(rec, k), length=float(rec.length[k]),
                                     width=float(rec.width[k]), min_gap=self._min_gap(k),
                                     track_id=int(rec.track_ids[k]), pose=path.pose(s))
        self._hide(k)

    def _min_gap(self, k: int) -> float:
        """Track ``k``'s vType minGap (IDM's s0; 2.5 m where it has none)."""
        info = self.rec.vehicles.get(int(self.rec.track_ids[k]))
        return float(info.vtype.get("minGap", 2.5)) if info else 2.5

    def _conflicts(self, f: int, s_now: np.ndarray | None = None, v_now: np.ndarray | None = None,
                   may_pass: np.ndarray | None = None) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
        """Per handed-over vehicle (in their order): :func:`path_conflicts` against every other
        vehicle, the ego and the handed-over ones by their predictions, the replayed ones by their
        recorded futures, over ``horizon_s`` from frame ``f``, with the binding constraints
        (:func:`conflicts_binding`: cons, rows, cols, and where ``may_pass`` changed them); ``s_now``
        and ``v_now``: the handed-over vehicles' arc lengths and speeds, when the caller has them.
        ``may_pass``: per vehicle whether it may pass a point first where it has the right of way;
        by default SUMO is asked (:meth:`_approaches_minor_link`)."""
        rec = self.rec
        sl = self._rows
        hf = self._hf_conf
        e_pose, e_on, _ = self._ego_future(f, hf)
        g = self._group_arrays()
        group, ks = g["group"], g["ks"]
        if s_now is None:
            s_now = np.array([r.s for r in group])
            v_now = np.array([r.v for r in group])
        if may_pass is None:
            may_pass = np.array([not self._approaches_minor_link(r.vid) for r in group])
        offsets, points = rec.flat_paths
        s_off, s_all, v_all = rec.flat_schedules
        cfg = self.config
        return conflicts_binding(e_pose, e_on, self._ego_len, self._ego_wid, self.ego_v, offsets, points, s_off, s_all,
                                 v_all, ks, s_now, v_now, f - rec.first_frame[ks], g["length"], g["width"], may_pass,
                                 sl.start, sl.stop, rec.row_track, self._hidden, f, hf, rec.first_frame,
                                 rec.last_frame, rec.trk_start, rec.trk_x, rec.trk_y, rec.trk_h, rec.trk_v, rec.length,
                                 rec.width, self._ahead, DT, 0.3, cfg.pass_accel, cfg.pass_slack_s)

    def _approaches_minor_link(self, vid: str) -> bool:
        """Whether SUMO has the vehicle on a lane whose link into the next junction, within the
        look-ahead, is minor (it must yield there: the converted network's right of way); inside a
        junction (an internal lane) it is committed."""
        veh = self.t.vehicle
        lane = veh.getLaneID(vid)
        if not lane or lane.startswith(":"):
            return False
        key = (vid, lane)  # a vehicle's next link from a lane is fixed by its route
        minor = self._minor_link.get(key)
        if minor is None:
            links = veh.getNextLinks(vid)
            minor = self._minor_link[key] = bool(links) and not links[0][1]
        if not minor:
            return False
        length = self._lane_length.get(lane)
        if length is None:
            length = self._lane_length[lane] = self.t.lane.getLength(lane)
        return length - veh.getLanePosition(vid) < self.config.lookahead_m

    def _advance_reactive(self) -> None:
        """Move every handed-over vehicle one step along its path. On a free road it approaches the
        speed recorded at its place; it never runs ahead of its recorded schedule; behind every
        vehicle on its path (replayed, handed over, the ego), and before every point of it that
        another vehicle will occupy before it could pass (a merge, a crossing), SUMO's
        car-following model gives the speed (the vType's, ``vehicle.getFollowSpeed``), capped by
        what lets it stop short (emergency braking with ``stop_decel``)."""
        if not self.reactive or self.config.sumo_traffic:
            return
        rec = self.rec
        cfg = self.config
        g = self._group_arrays()
        group, ks = g["group"], g["ks"]
        s_now = np.array([r.s for r in group])
        v_now = np.array([r.v for r in group])
        # first as if every vehicle had the right of way; SUMO is asked where that changed anything
        may_pass = np.ones(len(group), bool)
        cons, rows, cols, passed = self._conflicts(self.frame, s_now, v_now, may_pass)
        if passed.any():
            minor = [i for i in np.flatnonzero(passed).tolist() if self._approaches_minor_link(group[i].vid)]
            if minor:
                may_pass[minor] = False
                cons, rows, cols, _ = self._conflicts(self.frame, s_now, v_now, may_pass)
        follow = self.t.vehicle.getFollowSpeed
        # SUMO's car-following models take the gap net of minGap (IDM's s0); libsumo's getFollowSpeed
        # needs a lane, which every placed vehicle has (KEEP_ROUTE)
        v_follow = np.array([follow(group[i].vid, group[i].v, max(cons[i, o, 0] - group[i].min_gap, 0.0),
                                    cons[i, o, 1], cfg.leader_decel) for i, o in zip(rows.tolist(), cols.tolist())])
        s_off, s_all, v_all = rec.flat_schedules
        offsets, points = rec.flat_paths
        new = advance_all_poses(s_now, v_now, ks, self.frame + 1 - rec.first_frame[ks], s_off, s_all, v_all, cons,
                                rows, v_follow.reshape(-1), cfg.stop_decel, A_MAX, DT, offsets, points)
        for r, (s1, v1, x1, y1, h1) in zip(group, new.tolist()):
            r.move(s1, v1, (v1 - r.v) / DT, (x1, y1, h1))
