"""Co-simulation of one recording in libsumo: replayed and reactive traffic around an
acceleration-controlled ego.

* Non-ego vehicles replay their recording: they enter and leave at their recorded frames and are
  placed at their recorded pose every step (``moveToXY`` of the front bumper, keepRoute 2), while
  registered on their matched route, so SUMO knows their lanes. SUMO ids are the track ids.
* The ego moves along its *recorded path* with longitudinal double-integrator dynamics from the
  commanded acceleration (clipped to [-10, 10] m/s^2, v >= 0, trapezoidal update, 0.1 s).
* Reactive traffic: a replayed vehicle predicted to hit the ego without the ego being at fault (it
  follows the ego, or enters the ego's lane where it must yield) is handed over: it keeps to its
  recorded path, and its speed comes from SUMO's car-following model (the vType's IDM, evaluated by
  ``vehicle.getFollowSpeed``) for the ego and other handed-over vehicles ahead on its path, capped by
  the speed it was recorded with at that place; it stays handed over until it leaves.

SUMO time runs on across episodes (one session per process); ``frame`` is always the *recorded*
frame, ``offset`` maps it to SUMO's step count.
"""

from __future__ import annotations

import math
import tempfile
from dataclasses import dataclass, field
from pathlib import Path
from typing import Sequence

import numpy as np
from lxml import etree

from shail_sumo.errors import ConfigError, InputError
from shail_sumo.features.safety import CollisionReport, classify_fault, collision_report, overlaps_one_to_many
from shail_sumo.features.snapshot import Snapshot
from shail_sumo.sim.data import RecordingData, load_recording, scenario_manifest
from shail_sumo.sim.path import DT, RecordedPath, step_dynamics
from shail_sumo.sim.session import SumoSession

_DEG = 180.0 / math.pi


@dataclass(frozen=True)
class CoSimConfig:
    """How the co-simulation behaves."""

    reactive: bool = True
    horizon_s: float = 2.0  # handover look-ahead
    check_every: int = 2  # steps between handover checks
    lookahead_m: float = 40.0  # path look-ahead of handed-over vehicles
    match_threshold: float = 5.0  # moveToXY map-matching search radius (m)
    leader_decel: float = 2.5  # assumed leader max deceleration for getFollowSpeed
    fcd_file: Path | None = None  # write SUMO's FCD output here (export mode)
    fcd_geo: bool = False

    def __post_init__(self) -> None:
        if self.horizon_s <= 0 or self.check_every < 1 or self.lookahead_m <= 0 or self.match_threshold <= 0:
            raise ConfigError("CoSimConfig horizon_s, check_every, lookahead_m and match_threshold must be > 0")


@dataclass
class _Reactive:
    k: int  # track index
    path: RecordedPath
    s: float
    v: float
    a: float = 0.0


@dataclass(frozen=True, eq=False)
class StepResult:
    """What one step produced."""

    snapshot: Snapshot
    collision: CollisionReport
    reached_end: bool  # the ego passed the end of its recorded path
    handovers: int  # vehicles handed over to SUMO car following this step
    reactive_ids: tuple[int, ...] = field(default=())


class CoSimulation:
    """Thin stateful wrapper around the pure replay tables; one per process (libsumo)."""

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
        self._gone: set[int] = set()  # handed-over vehicles that reached the end of their path
        self.handover_total = 0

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
                etree.SubElement(root, "vType", vt)
                etree.SubElement(root, "route", {"id": f"r{r}_{tid}", "edges": " ".join(info.route)})
        etree.ElementTree(root).write(str(add))
        extra: list[str] = []
        if self.config.fcd_file is not None:
            extra += ["--fcd-output", str(self.config.fcd_file), "--fcd-output.acceleration", "true"]
            if self.config.fcd_geo:
                extra += ["--fcd-output.geo", "true"]
        begin = 0.0 if begin_frame is None else begin_frame * DT
        self.session = SumoSession(next(iter(self.data.values())).net_file, [add], begin=begin, extra_args=extra).start()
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
        if self.config.fcd_file is not None and self.session is None:
            self._start(begin_frame=f0 - 1)  # SUMO time == recorded time in export mode
        self._start()
        t = self.t
        for vid in list(t.vehicle.getIDList()):
            t.vehicle.remove(vid)
        self._in_sumo.clear()
        self.reactive.clear()
        self._gone.clear()
        self.handover_total = 0
        self.rec = rec
        self.ego_k = k
        self.ego_id = int(ego_id)
        self.ego_path = rec.path(self.ego_id)
        acc, v0 = rec.expert[self.ego_id]
        self.ego_s = float(self.ego_path.s_at_frame[f0 - rec.first_frame[k]])
        self.ego_v = v0 if f0 == rec.first_frame[k] else float(rec.path(self.ego_id).speed_at_frame[f0 - rec.first_frame[k]])
        self.ego_a = 0.0
        x, y, h = self.ego_path.pose(self.ego_s)
        self.ego_heading = h
        self.ego_yaw_rate = 0.0
        self.frame = f0
        self.step_count = 0
        sumo_frame = int(round(t.simulation.getTime() / DT))
        self.offset = sumo_frame + 1 - f0
        self._prefix = f"r{recording}_"
        self._place(f0, first=True)
        t.simulationStep()
        return self._observe(handovers=0)

    # ------------------------------------------------------------------------------------------
    def step(self, accel: float) -> StepResult:
        """Advance 0.1 s with the ego's commanded acceleration (m/s^2)."""
        if self.rec is None:
            raise InputError("step() before reset(); call reset(recording, ego) first")
        f = self.frame + 1
        s, v, a = step_dynamics(self.ego_s, self.ego_v, float(accel))
        self.ego_s, self.ego_v, self.ego_a = s, v, a
        x, y, h = self.ego_path.pose(s)
        self.ego_yaw_rate = (h - self.ego_heading) / DT
        self.ego_heading = h
        self._advance_reactive()
        self.frame = f
        self._place(f)
        self.t.simulationStep()
        self.step_count += 1
        handovers = 0
        if self.config.reactive and self.step_count % self.config.check_every == 0:
            handovers = self._check_handover(f)
        return self._observe(handovers)

    # ------------------------------------------------------------------------------------------
    def _move(self, vid: str, x: float, y: float, h: float, length: float) -> None:
        c, s_ = math.cos(h), math.sin(h)
        self.t.vehicle.moveToXY(vid, "", -1, x + 0.5 * length * c, y + 0.5 * length * s_,
                                (90.0 - h * _DEG) % 360.0, 2, self.config.match_threshold)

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
        sl = rec.rows_at(f)
        present = set()
        length = rec.length
        row_track, rx, ry, rh = rec.row_track, rec.row_x, rec.row_y, rec.row_heading
        for i in range(sl.start, sl.stop):
            k = int(row_track[i])
            if k == self.ego_k or k in self.reactive or k in self._gone:
                continue
            if int(rec.track_ids[k]) not in rec.vehicles:
                continue  # unmatched tracks have no route: not simulated (listed in the manifest)
            present.add(k)
            if k not in self._in_sumo:
                self._add(k)
            self._move(str(int(rec.track_ids[k])), float(rx[i]), float(ry[i]), float(rh[i]), float(length[k]))
        # reactive vehicles and the ego are placed by their state
        for k, r in list(self.reactive.items()):
            if r.s >= r.path.length:
                del self.reactive[k]
                self._gone.add(k)
                continue
            present.add(k)
            x, y, h = r.path.pose(r.s)
            self._move(str(int(rec.track_ids[k])), x, y, h, float(length[k]))
        present.add(self.ego_k)
        if self.ego_k not in self._in_sumo:
            self._add(self.ego_k)
        x, y, h = self.ego_path.pose(self.ego_s)
        self._move(str(self.ego_id), x, y, h, float(length[self.ego_k]))
        for k in self._in_sumo - present:
            self.t.vehicle.remove(str(int(rec.track_ids[k])))
        self._in_sumo &= present

    # ------------------------------------------------------------------------------------------
    def _observe(self, handovers: int) -> StepResult:
        rec = self.rec
        sl = rec.rows_at(self.frame)
        tr = rec.row_track[sl]
        keep = tr != self.ego_k
        if self.reactive or self._gone:
            keep &= ~np.isin(tr, list(self.reactive) + list(self._gone))
        tk = tr[keep]
        xy = np.column_stack([rec.row_x[sl][keep], rec.row_y[sl][keep]])
        heading = rec.row_heading[sl][keep]
        speed = rec.row_speed[sl][keep]
        react = np.zeros(len(tk), bool)
        if self.reactive:
            ks = np.array(list(self.reactive), dtype=np.int64)
            poses = [r.path.pose(r.s) for r in self.reactive.values()]
            xy = np.vstack([xy, np.array([[p[0], p[1]] for p in poses])])
            heading = np.concatenate([heading, [p[2] for p in poses]])
            speed = np.concatenate([speed, [r.v for r in self.reactive.values()]])
            tk = np.concatenate([tk, ks])
            react = np.concatenate([react, np.ones(len(ks), bool)])
        x, y, h = self.ego_path.pose(self.ego_s)
        snap = Snapshot(
            t=self.frame * DT, ego_id=self.ego_id, ego_xy=np.array([x, y]), ego_heading=h, ego_speed=self.ego_v,
            ego_yaw_rate=self.ego_yaw_rate, ego_accel=self.ego_a, ego_length=float(rec.length[self.ego_k]),
            ego_width=float(rec.width[self.ego_k]), ids=rec.track_ids[tk], xy=xy, heading=heading, speed=speed,
            length=rec.length[tk], width=rec.width[tk], reactive=react,
        )
        report = collision_report(snap)
        return StepResult(snap, report, self.ego_s >= self.ego_path.length - 1e-6, handovers,
                          tuple(int(rec.track_ids[k]) for k in self.reactive))

    # ------------------------------------------------------------------------------------------
    def _check_handover(self, f: int) -> int:
        """Hand over replayed vehicles predicted to hit the ego while the ego is not at fault."""
        rec = self.rec
        sl = rec.rows_at(f)
        tr = rec.row_track[sl]
        ex, ey, eh = self.ego_path.pose(self.ego_s)
        reach = self.config.horizon_s * (self.ego_v + 20.0) + 10.0
        dx = rec.row_x[sl] - ex
        dy = rec.row_y[sl] - ey
        near = (dx * dx + dy * dy) < reach * reach
        near &= tr != self.ego_k
        if not near.any():
            return 0
        steps = int(round(self.config.horizon_s / DT))
        ks = np.arange(1, steps + 1)
        es = self.ego_s + self.ego_v * DT * ks  # ego at constant speed along its path
        px, py, ph = self.ego_path.poses(es)
        el, ew = float(rec.length[self.ego_k]), float(rec.width[self.ego_k])
        count = 0
        for k in tr[near]:
            k = int(k)
            if k in self.reactive or k in self._gone or int(rec.track_ids[k]) not in rec.vehicles:
                continue
            tid = int(rec.track_ids[k])
            path = rec.path(tid)
            j0 = f - int(rec.first_frame[k])
            idx = np.minimum(j0 + ks, len(path.s_at_frame) - 1)
            jx, jy, jh = path.poses(path.s_at_frame[idx])
            jl, jw = float(rec.length[k]), float(rec.width[k])
            close = np.hypot(jx - px, jy - py) < 0.5 * (math.hypot(el, ew) + math.hypot(jl, jw))
            if not close.any():
                continue
            for i in np.flatnonzero(close):
                hit = overlaps_one_to_many(np.array([px[i], py[i]]), float(ph[i]), el, ew,
                                           np.array([[jx[i], jy[i]]]), np.array([jh[i]]), np.array([jl]), np.array([jw]))
                if hit[0]:
                    ego_fault = classify_fault(np.array([px[i], py[i]]), float(ph[i]), el, ew,
                                               np.array([[jx[i], jy[i]]]), np.array([jh[i]]), np.array([jl]), np.array([jw]))
                    if not ego_fault[0]:
                        s0 = float(path.s_at_frame[min(j0, len(path.s_at_frame) - 1)])
                        v0 = float(path.speed_at_frame[min(j0, len(path.speed_at_frame) - 1)])
                        self.reactive[k] = _Reactive(k, path, s0, v0)
                        count += 1
                    break
        self.handover_total += count
        return count

    def _advance_reactive(self) -> None:
        """Car-following speed for every handed-over vehicle, then move it along its path."""
        if not self.reactive:
            return
        rec = self.rec
        ex, ey, eh = self.ego_path.pose(self.ego_s)
        others = [(ex, ey, eh, self.ego_v, float(rec.length[self.ego_k]), float(rec.width[self.ego_k]), -1)]
        for k, r in self.reactive.items():
            x, y, h = r.path.pose(r.s)
            others.append((x, y, h, r.v, float(rec.length[k]), float(rec.width[k]), k))
        ahead = np.arange(0.0, self.config.lookahead_m, 0.5)
        new = {}
        for k, r in self.reactive.items():
            qx, qy, qh = r.path.poses(r.s + ahead)
            best_gap, lead_v = math.inf, 0.0
            for ox, oy, oh, ov, ol, ow, ok in others:
                if ok == k:
                    continue
                d = np.hypot(qx - ox, qy - oy)
                i = int(np.argmin(d))
                if d[i] < 0.5 * (float(rec.width[k]) + ow) + 0.3 and i > 0:
                    gap = ahead[i] - 0.5 * (float(rec.length[k]) + ol)
                    if gap < best_gap:
                        best_gap, lead_v = gap, max(0.0, ov * math.cos(oh - float(qh[i])))
            vid = str(int(rec.track_ids[k]))
            v_free = max(r.path.recorded_speed_at(r.s), 0.5)
            if math.isfinite(best_gap):
                v_next = self.t.vehicle.getFollowSpeed(vid, r.v, max(best_gap, 0.0), lead_v, self.config.leader_decel)
                v_next = min(v_next, max(v_free, r.v))
            else:
                v_next = min(v_free, r.v + 3.0 * DT) if v_free > r.v else max(v_free, r.v - 2.5 * DT)
            new[k] = v_next
        for k, v_next in new.items():
            r = self.reactive[k]
            r.s, r.v, r.a = step_dynamics(r.s, r.v, (v_next - r.v) / DT)
