"""SUMO-driven traffic (``CoSimConfig(sumo_traffic=True)``, the CLI's ``--traffic sumo``): the part of
:class:`~shail_sumo.sim.cosim.CoSimulation` that lets SUMO drive every other vehicle.

A vehicle enters where and when it is first recorded in the episode, at its recorded speed, on its
matched route (placed once with ``moveToXY``; on a lane or junction passage its route goes on from,
:meth:`SumoTraffic._onto_continuing_lane`); from the next step on SUMO drives it with its default
speed and lane-change modes (car following, the network's right of way, lane changes) at its own
desired speed (:attr:`~shail_sumo.sim.data.RecordingData.desired_speed`) until it arrives. A vehicle
whose entry is taken waits, as SUMO inserts vehicles. Its state is read back after every step.

SUMO runs without the sublane model here: with it, SUMO's drivers pass one another inside one lane and
then block each other in the merged junctions (on FT, 520 of 749 vehicles of recordings 000-004 found
their entry taken for good; without it 44). SUMO then places a vehicle moved with ``moveToXY`` (the
ego) on its lane's centre line, so the ego's FCD position lies up to a few decimetres beside its path
(its own pose, which the observations and metrics use, is exact).
"""

from __future__ import annotations

import math

import numpy as np

from shail_sumo.errors import ConfigError, InputError
from shail_sumo.features.safety import overlaps_pairs
from shail_sumo.sim.cosim_types import _Reactive
from shail_sumo.sim.path import DT

#: SUMO-driven traffic's speed mode (SUMO's default: safe speed, acceleration and deceleration
#: limits, right of way) and lane-change mode (SUMO's default, 0b011001010101)
SUMO_SPEED_MODE = 31
SUMO_LANE_CHANGE_MODE = 1621
#: SUMO-driven traffic's speedFactor: its desired speed is its recorded one
#: (:attr:`RecordingData.desired_speed`, as maxSpeed), not the lane's limit
DESIRED_SPEED_FACTOR = 2.0


def _vid(rec, key: int) -> str:
    """The SUMO id of a driven vehicle: its track id, and for an extra vehicle of ``traffic_scale``
    (``key`` past the recording's tracks) the id of the track it copies with ``.N``."""
    m = len(rec.track_ids)
    tid = str(int(rec.track_ids[key % m]))
    return tid if key < m else f"{tid}.{key // m}"


def extra_vehicles(rec, traffic_scale: float, seed: int) -> dict[int, list[int]]:
    """``traffic_scale`` F's extra vehicles of a recording: (F - 1) times as many as it has routed
    tracks, each copying a routed track's route, entry place and speed (drawn at random with
    ``seed``) and entering at another's entry frame (drawn too). Returns entry frame -> keys (a key
    past the tracks: ``track index + tracks x n``, n = 1, 2, ...)."""
    m = len(rec.track_ids)
    routed = [k for k in range(m) if k not in rec.unrouted]
    rng = np.random.default_rng([seed, rec.recording])
    n_extra = int(round((traffic_scale - 1.0) * len(routed)))
    out: dict[int, list[int]] = {}
    for n, (src, when) in enumerate(zip(rng.choice(routed, n_extra).tolist(), rng.choice(routed, n_extra).tolist())):
        out.setdefault(int(rec.first_frame[when]), []).append(src + m * (n + 1))
    return out


class SumoTraffic:
    """SUMO-driven traffic's methods of :class:`~shail_sumo.sim.cosim.CoSimulation` (they use its
    state: ``rec``, ``reactive``, ``_pending``, ``_release``, the ego's pose)."""

    def drive_traffic(self, recording: int, last_frame: int | None = None, trajectories: bool = False,
                      traffic_scale: float = 1.0, seed: int = 0) -> dict[str, object]:
        """SUMO-driven traffic alone (``sumo_traffic=True``; no ego): every routed vehicle of
        ``recording`` enters at its first recorded frame, pose and speed, and SUMO drives it to its
        route's end (or until ``last_frame``, default: the recording's end plus 60 s); a vehicle
        whose entry is taken waits until there is room. Returns ``vehicles``: per vehicle its track
        id, route, recorded entry and exit times, when it entered SUMO and SUMO's arrival time (s;
        None: still driving or waiting at the end), with ``trajectories`` also its simulated
        ``t``, ``x``, ``y`` (centre), ``h`` (heading) and ``v`` per step; ``overlaps``: the (track, track) pairs whose
        boxes overlapped at some step, and ``overlap_steps`` how many steps had any.

        ``traffic_scale`` F > 1: the extra vehicles of :func:`extra_vehicles` (``seed``); their rows
        have ``copy`` > 0 (the recorded vehicles' 0)."""
        if not traffic_scale >= 1.0:
            raise ConfigError(f"traffic_scale={traffic_scale}: give a factor of the recorded demand >= 1, e.g. 2")
        if not self.config.sumo_traffic:
            raise ConfigError("drive_traffic() needs CoSimConfig(sumo_traffic=True, reactive=False)")
        if recording not in self.data:
            raise InputError(f"recording {recording:03d} was not loaded; pass it in recordings={self.recordings}")
        rec = self.rec = self.data[recording]
        self.close()
        self._start(begin_frame=rec.frame0)  # SUMO time == recorded time
        t = self.t
        self.reactive.clear()
        self._release = []
        self._in_sumo = set()
        self._skip = set(rec.unrouted)
        self._skip_mask = np.zeros(len(rec.track_ids), bool)
        self._hidden = np.zeros(len(rec.track_ids), bool)
        self._prefix = f"r{recording}_"
        self._pending = []
        self._pose, self._ego_len, self._ego_wid = (math.inf, math.inf, 0.0), 0.0, 0.0  # no ego
        m = len(rec.track_ids)
        entry: dict[int, list[int]] = {}
        routed = [k for k in range(m) if k not in self._skip]
        for k in routed:
            entry.setdefault(int(rec.first_frame[k]), []).append(k)
        for f, keys in extra_vehicles(rec, traffic_scale, seed).items():
            entry.setdefault(f, []).extend(keys)
        end = rec.frame_end + 600 if last_frame is None else int(last_frame)
        arrived: dict[str, float] = {}
        entered: dict[int, float] = {}
        traj: dict[int, list[tuple[float, float, float, float]]] = {}
        overlaps: set[tuple[int, int]] = set()
        overlap_steps = 0
        f = rec.frame0
        self._extra_due = entry  # every vehicle enters as an extra one of an episode does
        while f <= end and (f <= rec.frame_end or self.reactive or self._pending):
            self._enter_due(f)
            if self._pending:
                self._enter_pending_driven(f)
            t.simulationStep()
            for vid in t.simulation.getArrivedIDList():
                arrived[vid] = round(f * DT, 1)
            self._read_driven()
            group = list(self.reactive.values())
            for key, r in self.reactive.items():
                entered.setdefault(key, round(f * DT, 1))
                if trajectories:
                    traj.setdefault(key, []).append((round(f * DT, 1), r.pose[0], r.pose[1], r.pose[2], r.v))
            if len(group) > 1:
                i, j = overlaps_pairs(np.array([r.pose[:2] for r in group]), np.array([r.pose[2] for r in group]),
                                      np.array([r.length for r in group]), np.array([r.width for r in group]))
                overlaps.update((min(group[a].track_id, group[b].track_id), max(group[a].track_id, group[b].track_id))
                                for a, b in zip(i.tolist(), j.tolist()))
                overlap_steps += bool(len(i))
            f += 1
        out = []
        due_at = {key: f for f, keys in entry.items() for key in keys}
        for key in sorted(due_at):
            k = key % m
            tid = int(rec.track_ids[k])
            due = due_at[key]
            row: dict[str, object] = {"track": tid, "copy": key // m, "route": list(rec.vehicles[tid].route),
                                      "entered_s": round(due * DT, 1),
                                      "recorded_exit_s": round((int(rec.last_frame[k]) + due - int(rec.first_frame[k]))
                                                               * DT, 1),
                                      "entered_sumo_s": entered.get(key), "arrived_s": arrived.get(_vid(rec, key))}
            if trajectories:
                tt, xx, yy, hh, vv = (np.array(c) for c in zip(*traj.get(key, [(math.nan,) * 5])))
                row.update(t=tt, x=xx, y=yy, h=hh, v=vv)
            out.append(row)
        self.close()
        return {"vehicles": out, "overlaps": sorted(overlaps), "overlap_steps": overlap_steps}

    def _drive(self, key: int, f: int) -> None:
        """SUMO-driven traffic: vehicle ``key`` (a track index; past the tracks an extra vehicle of
        ``traffic_scale`` copying track ``key % tracks``) enters SUMO at the track's recorded pose and
        speed of frame ``f`` and joins the vehicles SUMO drives (from the next step: SUMO's default
        speed and lane-change modes; its arc length on its recorded path follows its speed)."""
        rec = self.rec
        m = len(rec.track_ids)
        k = key % m
        j = int(rec.trk_start[k]) + f - int(rec.first_frame[k])
        vid = _vid(rec, key)
        x, y, h, v = float(rec.trk_x[j]), float(rec.trk_y[j]), float(rec.trk_h[j]), float(rec.trk_v[j])
        veh = self.t.vehicle
        tid = int(rec.track_ids[k])
        veh.add(vid, f"{self._prefix}{tid}", typeID=f"{self._prefix}t{tid}", depart="now", departLane="first",
                departPos="base", departSpeed=f"{v:.2f}")
        veh.setSpeedMode(vid, 0)  # placed where it is recorded, at its recorded speed
        veh.setLaneChangeMode(vid, 0)
        self._in_sumo.add(key)
        self._move(vid, x, y, h, float(rec.length[k]))
        veh.setSpeed(vid, v)
        # its own desired speed, not the lanes' limit: SUMO's desired speed is min(maxSpeed, lane
        # speed x speedFactor); the factor lifts the limit above every recorded speed
        veh.setMaxSpeed(vid, float(rec.desired_speed[k]))
        veh.setSpeedFactor(vid, DESIRED_SPEED_FACTOR)
        path = rec.path(tid)
        jj = min(max(f - int(rec.first_frame[k]), 0), len(path.s_at_frame) - 1)
        self.reactive[key] = _Reactive(k, path, float(path.s_at_frame[jj]), v, vid=vid, length=float(rec.length[k]),
                                       width=float(rec.width[k]), min_gap=self._min_gap(k),
                                       track_id=tid if key < m else -key, pose=(x, y, h))
        if key < m:
            self._hide(k)
        self._release.append(vid)

    def _driven_entry_blocked(self, key: int, f: int) -> bool:
        """SUMO-driven traffic: whether vehicle ``key`` (as :meth:`_drive` has it) cannot enter at its
        track's recorded pose of frame ``f``:
        a vehicle still waiting to enter has its entry within 10 m (they enter in order), or the ego
        or a SUMO-driven vehicle stands where it would be, or within the distance it needs to stop
        from its recorded speed braking with 4.5 m/s^2 (plus 2 m) ahead of it."""
        rec = self.rec
        k = key % len(rec.track_ids)
        j = int(rec.trk_start[k]) + f - int(rec.first_frame[k])
        x, y, h, v = float(rec.trk_x[j]), float(rec.trk_y[j]), float(rec.trk_h[j]), float(rec.trk_v[j])
        ahead = v * v / (2.0 * 4.5) + 2.0
        cx, cy = x + 0.5 * (ahead - 2.0) * math.cos(h), y + 0.5 * (ahead - 2.0) * math.sin(h)
        return self._entry_taken(key, x, y, (cx, cy, h, float(rec.length[k]) + ahead + 2.0,
                                             float(rec.width[k]) + 0.4), True)

    def _enter_pending_driven(self, f: int) -> None:
        """SUMO-driven traffic: let in, in order, the vehicles waiting at their entries whose entry
        (their first recorded pose, at their recorded entry speed) is clear now."""
        rec = self.rec
        waiting, self._pending = self._pending, []
        for k in waiting:  # self._pending holds those before it still waiting
            f0 = int(rec.first_frame[k % len(rec.track_ids)])
            if self._driven_entry_blocked(k, f0):
                self._pending.append(k)
                continue
            self._drive(k, f0)

    def _enter_due(self, f: int) -> None:
        """SUMO-driven traffic: the vehicles due at frame ``f`` (``_extra_due``: in an episode the
        extra vehicles of ``traffic_scale``, in :meth:`drive_traffic` every vehicle) enter at their
        track's first recorded pose, or wait for room."""
        m = len(self.rec.track_ids)
        for key in self._extra_due.get(f, ()):
            f0 = int(self.rec.first_frame[key % m])
            if self._driven_entry_blocked(key, f0):
                self._pending.append(key)
            else:
                self._drive(key, f0)

    def _onto_continuing_lane(self, vid: str) -> None:
        """A vehicle placed on a lane from which its route does not go on (its recorded pose lies
        nearer to a lane that leads elsewhere, and a solid line or the junction keeps it from
        changing lanes): onto the nearest lane from which it does, at the same place along it (on a
        road, the same edge's; in a junction, another passage from the same edge into its next one)."""
        t = self.t
        veh = t.vehicle
        lane = veh.getLaneID(vid)
        if not lane:
            return
        best = veh.getBestLanes(vid)
        going = {b[0] for b in best if b[4]}
        if not going:
            return
        pos = veh.getLanePosition(vid)
        if lane.startswith(":"):  # a junction's passage: those from the edge before it into a going lane
            edge = veh.getRoute(vid)[veh.getRouteIndex(vid)]
            options = [link[4] for i in range(t.edge.getLaneNumber(edge)) for link in t.lane.getLinks(f"{edge}_{i}")
                       if link[0] in going and link[4]]
        else:
            if lane in going or not any(b[0] == lane for b in best):
                return
            options = sorted(going)
        if not options or lane in options:
            return
        x, y = veh.getPosition(vid)

        def miss(candidate: str) -> float:
            cx, cy = t.simulation.convert2D(candidate.rsplit("_", 1)[0], min(pos, t.lane.getLength(candidate)),
                                            int(candidate.rsplit("_", 1)[1]))
            return math.hypot(cx - x, cy - y)

        target = min(options, key=miss)
        veh.moveTo(vid, target, min(pos, t.lane.getLength(target) - 0.01))

    def _read_driven(self) -> None:
        """After a step: the SUMO-driven traffic's states (front bumper -> centre), those placed this
        step handed to SUMO, and those that arrived at their route's end dropped."""
        veh = self.t.vehicle
        for vid in self._release:
            veh.setSpeed(vid, -1.0)  # SUMO's own speed from now on
            veh.setSpeedMode(vid, SUMO_SPEED_MODE)
            veh.setLaneChangeMode(vid, SUMO_LANE_CHANGE_MODE)
            self._onto_continuing_lane(vid)
        self._release.clear()
        ids = set(veh.getIDList())
        for k, r in list(self.reactive.items()):
            if r.vid not in ids:  # arrived
                del self.reactive[k]
                self._in_sumo.discard(k)
                self._skip.add(k)
                continue
            x, y = veh.getPosition(r.vid)
            h = math.radians(90.0 - veh.getAngle(r.vid))
            v = veh.getSpeed(r.vid)
            r.a = (v - r.v) / DT
            r.s += DT * (v + r.v) / 2.0
            r.v = v
            r.pose = (x - 0.5 * r.length * math.cos(h), y - 0.5 * r.length * math.sin(h), h)
            r.row = (*r.pose, v, r.length, r.width)
