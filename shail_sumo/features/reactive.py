"""Compiled kernels of the reactive world (pure functions of arrays; no libsumo).

The co-simulation (:mod:`shail_sumo.sim.cosim`) keeps every vehicle on its recorded path. A vehicle
is *controlled* when its motion is not the recording's: the ego, and the vehicles handed over from
replay. Replayed vehicles' futures are known exactly (they are replayed); a controlled vehicle's
future is predicted as its recorded motion offset by its current lag along its path
(:func:`predict_on_path`), which is exact for a vehicle on its recorded schedule, so that the
Expert's world stays the recording.

* :func:`handover_by_futures`: which replayed vehicles' recorded futures overlap a controlled
  vehicle's predicted future at a frame where the recording has the two apart (they are handed over).
* :func:`replayed_futures`: the recorded poses of a frame's replayed vehicles at later frames.
* :func:`path_conflicts`: for one handed-over vehicle, what its car following must respect along its
  path: every vehicle on it now (a leader), and every vehicle whose future occupies a point of it
  unless the vehicle has the right of way and passes that point first (a merge or a crossing it
  must yield at).
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit

from shail_sumo.features.kernels import _interp_at, _locate, _penetration, _rect_gap

#: lag (m) and speed deficit (m/s) of a controlled vehicle on its recorded path below which its
#: prediction is its recording itself; above the Expert's tracking error (<= 0.16 m, <= 0.75 m/s
#: on every shared recording), so that the Expert's prediction is exactly its recorded future
LAG_BAND = 0.3
DV_BAND = 1.0


@njit(cache=True, nogil=True)
def _walk(j: int, x: float, xp: np.ndarray) -> int:
    """:func:`_locate` of ``x`` in ``xp`` (strictly ascending) searched forward from ``j``, the
    segment of a value no larger than ``x`` (-1: before the start): the same index, found in a few
    steps along a sequence of ascending ``x``."""
    n = xp.shape[0]
    while j + 1 < n and xp[j + 1] <= x:
        j += 1
    return j


@njit(cache=True, nogil=True)
def _band(x: float, band: float) -> float:
    if x > band:
        return x - band
    if x < -band:
        return x + band
    return 0.0


@njit(cache=True, nogil=True)
def predict_on_path(ps: np.ndarray, px: np.ndarray, py: np.ndarray, ph: np.ndarray, s_now: float, v_now: float,
                    s_rec: float, v_rec: float, sched: np.ndarray, hf: np.ndarray, dt: float, lag_band: float,
                    dv_band: float) -> tuple[np.ndarray, np.ndarray]:
    """Predicted poses (H, 3) of a vehicle at arc length ``s_now`` with speed ``v_now`` on its
    recorded path (``ps``, ``px``, ``py``, ``ph``), ``hf`` frames ahead (``hf[h] >= 0``).

    ``sched[h]`` is the recorded arc length ``hf[h]`` frames after the current frame (held at its
    last), ``s_rec`` and ``v_rec`` the recorded arc length and speed now. The prediction is the
    recorded motion offset by the current lag ``s_rec - s_now`` and by the speed deficit
    ``v_rec - v_now`` held over the
    horizon: ``s(h) = sched[h] - lag - deficit * t``, each beyond its band (:data:`LAG_BAND`,
    :data:`DV_BAND`), never behind ``s_now`` nor backwards; offset 0 is the current pose. Also
    returns whether it is still on its path then (H,): a vehicle at its path's end has left
    (the ego's episode ends there, a handed-over vehicle is removed)."""
    n = hf.shape[0]
    out = np.empty((n, 3))
    on = np.ones(n, np.bool_)
    s_end = ps[ps.shape[0] - 1]
    lag = _band(s_rec - s_now, lag_band)
    dv = _band(v_rec - v_now, dv_band)
    prev = s_now
    for h in range(n):
        if hf[h] == 0:
            s = s_now
        else:
            s = sched[h] - lag - dv * hf[h] * dt
        s = min(max(s, prev), s_end)
        prev = s
        on[h] = s < s_end - 1e-6
        j = _locate(s, ps)
        out[h, 0] = _interp_at(j, s, ps, px)
        out[h, 1] = _interp_at(j, s, ps, py)
        out[h, 2] = _interp_at(j, s, ps, ph)
    return out, on


@njit(cache=True, nogil=True)
def future_on_schedule(ps: np.ndarray, px: np.ndarray, py: np.ndarray, ph: np.ndarray, s_frames: np.ndarray,
                       v_frames: np.ndarray, j: int, s_now: float, v_now: float, hf: np.ndarray, dt: float,
                       lag_band: float, dv_band: float) -> tuple[np.ndarray, np.ndarray, bool]:
    """:func:`predict_on_path` of a controlled vehicle at frame index ``j`` of its recorded
    schedule (``s_frames``/``v_frames``, :func:`schedule_at`), and whether it is off that schedule
    (lag or speed deficit beyond its band) now."""
    s_rec, v_rec, sched = schedule_at(s_frames, v_frames, j, hf)
    pose, on = predict_on_path(ps, px, py, ph, s_now, v_now, s_rec, v_rec, sched, hf, dt, lag_band, dv_band)
    return pose, on, abs(s_rec - s_now) > lag_band or abs(v_rec - v_now) > dv_band


#: a handed-over vehicle's free driving: it approaches the speed recorded at its place (at least
#: FREE_MIN_SPEED) with FREE_ACCEL / FREE_DECEL (m/s, m/s^2)
FREE_ACCEL = 3.0
FREE_DECEL = 2.5
FREE_MIN_SPEED = 0.5


@njit(cache=True, nogil=True)
def free_speed(s: float, v: float, s_frames: np.ndarray, v_frames: np.ndarray, dt: float) -> float:
    """A handed-over vehicle's speed after one step (``dt``) of free driving from arc length ``s`` and
    speed ``v``: towards the speed recorded where it is (first passage of ``s`` in the recorded arc
    lengths per frame ``s_frames``, speeds ``v_frames``)."""
    return _free_speed_at(np.searchsorted(s_frames, s), v, v_frames, dt)


@njit(cache=True, nogil=True)
def _free_speed_at(k: int, v: float, v_frames: np.ndarray, dt: float) -> float:
    """:func:`free_speed` with the first passage ``k`` (``np.searchsorted(s_frames, s)``) found."""
    vf = max(v_frames[min(k, v_frames.shape[0] - 1)], FREE_MIN_SPEED)
    if vf > v:
        return min(vf, v + FREE_ACCEL * dt)
    return max(vf, v - FREE_DECEL * dt)


@njit(cache=True, nogil=True)
def schedule_step(s: float, v: float, v_next: float, s_cap: float, dt: float) -> tuple[float, float]:
    """One step from (``s``, ``v``) towards ``v_next`` (>= 0), never past ``s_cap`` (its recorded
    arc length at the next frame): the new arc length and speed."""
    v_next = min(v_next, max(2.0 * (s_cap - s) / dt - v, 0.0))
    v_next = max(v_next, 0.0)
    s_new = s + 0.5 * (v + v_next) * dt
    return min(s_new, max(s_cap, s)), v_next


@njit(cache=True, nogil=True)
def binding_constraints(cons: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """The constraints (gap, leader speed) of ``cons`` (n, m, 2) whose car-following speed can be
    the lowest of their vehicle's: of the entries with a finite gap, those that no other one of the
    same row dominates (a gap no longer and a leader no faster: a car-following speed rises with the
    gap and with the leader's speed, so the dominated one's is never lower; of equal ones the first
    is kept). Returns their row and column indices, row-major."""
    n, m = cons.shape[0], cons.shape[1]
    rows = np.empty(n * m, np.int64)
    cols = np.empty(n * m, np.int64)
    q = 0
    for i in range(n):
        for o in range(m):
            gap, lead = cons[i, o, 0], cons[i, o, 1]
            if not np.isfinite(gap):
                continue
            dominated = False
            for p in range(m):
                if p == o or not np.isfinite(cons[i, p, 0]):
                    continue
                g2, l2 = cons[i, p, 0], cons[i, p, 1]
                if g2 <= gap and l2 <= lead and (g2 < gap or l2 < lead or p < o):
                    dominated = True
                    break
            if not dominated:
                rows[q], cols[q] = i, o
                q += 1
    return rows[:q], cols[:q]


@njit(cache=True, nogil=True)
def advance_all(s: np.ndarray, v: np.ndarray, ks: np.ndarray, j_next: np.ndarray, s_off: np.ndarray,
                s_all: np.ndarray, v_all: np.ndarray, cons: np.ndarray, rows: np.ndarray, v_follow: np.ndarray,
                stop_decel: float, a_max: float, dt: float) -> tuple[np.ndarray, np.ndarray]:
    """One step of every handed-over vehicle (tracks ``ks`` at arc lengths ``s``, speeds ``v``):
    towards its free speed (:func:`free_speed`); no faster than the car-following speeds
    ``v_follow`` of its binding constraints (vehicle ``rows[q]``'s, :func:`binding_constraints`),
    and, for every constraint of it (the entries of ``cons[i]`` = (gap, leader speed) with a finite
    gap), than what stops it 0.3 m short braking with ``stop_decel``; braking with at most
    ``a_max``; never past its recorded arc length at frame index ``j_next``
    (:func:`schedule_step`; schedules packed as in :func:`predict_free_many`). Returns the new arc
    lengths and speeds."""
    n = ks.shape[0]
    v_next = np.empty(n)
    for i in range(n):
        k = ks[i]
        v_next[i] = free_speed(s[i], v[i], s_all[s_off[k]:s_off[k + 1]], v_all[s_off[k]:s_off[k + 1]], dt)
    for q in range(rows.shape[0]):
        v_next[rows[q]] = min(v_next[rows[q]], v_follow[q])
    for i in range(n):
        for o in range(cons.shape[1]):
            gap = cons[i, o, 0]
            if np.isfinite(gap):
                v_next[i] = min(v_next[i], math.sqrt(2.0 * stop_decel * max(gap - 0.3, 0.0)) + cons[i, o, 1])
    s_new = np.empty(n)
    v_new = np.empty(n)
    for i in range(n):
        k = ks[i]
        a, b = s_off[k], s_off[k + 1]
        j = j_next[i]
        s_cap = s_all[a + j] if j < b - a else math.inf
        vn = max(v_next[i], v[i] - a_max * dt, 0.0)
        s_new[i], v_new[i] = schedule_step(s[i], v[i], vn, s_cap, dt)
    return s_new, v_new


@njit(cache=True, nogil=True)
def path_pose(ps: np.ndarray, px: np.ndarray, py: np.ndarray, ph: np.ndarray, s: float) -> tuple[float, float, float]:
    """``RecordedPath.pose``: (x, y, heading) at arc length ``s``, clamped to the path; the same
    arithmetic, so the same numbers."""
    n = ps.shape[0]
    if s <= 0.0 or n == 1:
        return px[0], py[0], ph[0]
    if s >= ps[n - 1]:
        return px[n - 1], py[n - 1], ph[n - 1]
    i = _locate(s, ps)
    s0 = ps[i]
    u = (s - s0) / (ps[i + 1] - s0)
    return px[i] + u * (px[i + 1] - px[i]), py[i] + u * (py[i + 1] - py[i]), ph[i] + u * (ph[i + 1] - ph[i])


@njit(cache=True, nogil=True)
def advance_all_poses(s: np.ndarray, v: np.ndarray, ks: np.ndarray, j_next: np.ndarray, s_off: np.ndarray,
                      s_all: np.ndarray, v_all: np.ndarray, cons: np.ndarray, rows: np.ndarray,
                      v_follow: np.ndarray, stop_decel: float, a_max: float, dt: float, offsets: np.ndarray,
                      points: np.ndarray) -> np.ndarray:
    """:func:`advance_all`, and where each vehicle then is (:func:`path_pose`; paths packed as in
    :func:`predict_free_many`): (n, 5) arc length, speed, x, y, heading."""
    s_new, v_new = advance_all(s, v, ks, j_next, s_off, s_all, v_all, cons, rows, v_follow, stop_decel, a_max, dt)
    out = np.empty((ks.shape[0], 5))
    for i in range(ks.shape[0]):
        k = ks[i]
        a, b = offsets[k], offsets[k + 1]
        x, y, h = path_pose(points[0, a:b], points[1, a:b], points[2, a:b], points[3, a:b], s_new[i])
        out[i, 0], out[i, 1], out[i, 2], out[i, 3], out[i, 4] = s_new[i], v_new[i], x, y, h
    return out


@njit(cache=True, nogil=True)
def predict_free(ps: np.ndarray, px: np.ndarray, py: np.ndarray, ph: np.ndarray, s_now: float, v_now: float,
                 s_frames: np.ndarray, v_frames: np.ndarray, j_now: int, hf: np.ndarray,
                 dt: float) -> tuple[np.ndarray, np.ndarray]:
    """Predicted poses (H, 3) of a handed-over vehicle ``hf`` frames ahead if nothing stops it: its
    free driving (:func:`free_speed`) under its recorded schedule (``s_frames[j_now + n]`` at ``n``
    frames from now; none past the recording), as the simulation moves it; and whether still on its
    path then (H,)."""
    n = hf.shape[0]
    out = np.empty((n, 3))
    on = np.ones(n, np.bool_)
    s_end = ps[ps.shape[0] - 1]
    nf = s_frames.shape[0]
    s, v = s_now, v_now
    step = 0
    # s never decreases, so the first passage of s (np.searchsorted(s_frames, s); s_frames is
    # non-decreasing) and the path segment are searched forward from the last ones
    k = np.searchsorted(s_frames, s)
    j = -1
    for h in range(n):
        while step < hf[h]:
            jj = j_now + step + 1
            cap = s_frames[jj] if jj < nf else np.inf
            while k < nf and s_frames[k] < s:
                k += 1
            s, v = schedule_step(s, v, _free_speed_at(k, v, v_frames, dt), cap, dt)
            step += 1
        x = min(s, s_end)
        on[h] = x < s_end - 1e-6
        j = _locate(x, ps) if j < 0 else _walk(j, x, ps)
        out[h, 0] = _interp_at(j, x, ps, px)
        out[h, 1] = _interp_at(j, x, ps, py)
        out[h, 2] = _interp_at(j, x, ps, ph)
    return out, on


@njit(cache=True, nogil=True)
def schedule_at(s_frames: np.ndarray, v_frames: np.ndarray, j: int, hf: np.ndarray) -> tuple[float, float, np.ndarray]:
    """A path's recorded arc length and speed at frame index ``j`` (frames since its first), and its
    recorded arc lengths ``hf`` frames later; indices held at the recording's ends."""
    n = s_frames.shape[0]
    jj = min(max(j, 0), n - 1)
    out = np.empty(hf.shape[0])
    for h in range(hf.shape[0]):
        out[h] = s_frames[min(max(j + hf[h], 0), n - 1)]
    return s_frames[jj], v_frames[jj], out


@njit(cache=True, nogil=True)
def predict_free_many(offsets: np.ndarray, points: np.ndarray, s_off: np.ndarray, s_all: np.ndarray,
                      v_all: np.ndarray, ks: np.ndarray, s: np.ndarray, v: np.ndarray, j: np.ndarray,
                      hf: np.ndarray, dt: float) -> tuple[np.ndarray, np.ndarray]:
    """:func:`predict_free` of several vehicles (tracks ``ks`` at arc lengths ``s``, speeds ``v``,
    frame indices ``j``), their paths and schedules packed (``offsets``/``points`` as
    ``RecordingData.flat_paths``, ``s_off``/``s_all``/``v_all`` as ``RecordingData.flat_schedules``):
    poses (n, H, 3) and whether on their paths (n, H)."""
    n = ks.shape[0]
    pose = np.empty((n, hf.shape[0], 3))
    on = np.empty((n, hf.shape[0]), np.bool_)
    for i in range(n):
        k = ks[i]
        a, b = offsets[k], offsets[k + 1]
        c, d = s_off[k], s_off[k + 1]
        pose[i], on[i] = predict_free(points[0, a:b], points[1, a:b], points[2, a:b], points[3, a:b], s[i], v[i],
                                      s_all[c:d], v_all[c:d], j[i], hf, dt)
    return pose, on


@njit(cache=True, nogil=True)
def predict_hold_many(offsets: np.ndarray, points: np.ndarray, ks: np.ndarray, s: np.ndarray, v: np.ndarray,
                      acc: np.ndarray, hf: np.ndarray, dt: float) -> tuple[np.ndarray, np.ndarray]:
    """Poses (n, H, 3) of vehicles on their paths (packed as in :func:`predict_free_many`) that hold
    their current acceleration ``acc`` (braking ends at a stop), never backwards; and whether still
    on their paths (n, H)."""
    n = ks.shape[0]
    pose = np.empty((n, hf.shape[0], 3))
    on = np.empty((n, hf.shape[0]), np.bool_)
    for i in range(n):
        k = ks[i]
        a, b = offsets[k], offsets[k + 1]
        ps = points[0, a:b]
        s_end = ps[ps.shape[0] - 1]
        t_stop = v[i] / -acc[i] if acc[i] < 0.0 and v[i] > 0.0 else np.inf
        prev = s[i]
        for h in range(hf.shape[0]):
            t = min(hf[h] * dt, t_stop)
            x = min(max(s[i] + v[i] * t + 0.5 * acc[i] * t * t, prev), s_end)
            prev = x
            on[i, h] = x < s_end - 1e-6
            jj = _locate(x, ps)
            pose[i, h, 0] = _interp_at(jj, x, ps, points[1, a:b])
            pose[i, h, 1] = _interp_at(jj, x, ps, points[2, a:b])
            pose[i, h, 2] = _interp_at(jj, x, ps, points[3, a:b])
    return pose, on


@njit(cache=True, nogil=True)
def recorded_at(ks: np.ndarray, frame: int, hf: np.ndarray, first_frame: np.ndarray, last_frame: np.ndarray,
                trk_start: np.ndarray, trk_x: np.ndarray, trk_y: np.ndarray, trk_h: np.ndarray,
                trk_v: np.ndarray) -> tuple:
    """The recorded poses (n, H, 3) of tracks ``ks`` at the frames ``frame + hf``, whether they are
    recorded then (n, H), and their recorded speeds (n, H)."""
    n = ks.shape[0]
    pose = np.zeros((n, hf.shape[0], 3))
    ok = np.zeros((n, hf.shape[0]), np.bool_)
    speed = np.zeros((n, hf.shape[0]))
    for i in range(n):
        k = ks[i]
        for h in range(hf.shape[0]):
            fr = frame + hf[h]
            if fr < first_frame[k] or fr > last_frame[k]:
                continue
            r = trk_start[k] + fr - first_frame[k]
            pose[i, h, 0] = trk_x[r]
            pose[i, h, 1] = trk_y[r]
            pose[i, h, 2] = trk_h[r]
            speed[i, h] = trk_v[r]
            ok[i, h] = True
    return pose, ok, speed


@njit(cache=True, nogil=True)
def handover_by_futures(c_pose: np.ndarray, c_on: np.ndarray, c_len: np.ndarray, c_wid: np.ndarray, c_rec: np.ndarray,
                        c_rec_ok: np.ndarray, rows_k: np.ndarray, rows_xy: np.ndarray, skip: np.ndarray,
                        frame: int, hf: np.ndarray, first_frame: np.ndarray, last_frame: np.ndarray,
                        trk_start: np.ndarray, trk_x: np.ndarray, trk_y: np.ndarray, trk_h: np.ndarray,
                        length: np.ndarray, width: np.ndarray, reach: float, tol: float) -> np.ndarray:
    """The replayed vehicles to hand over at ``frame``.

    ``c_pose`` (n_c, H, 3): the controlled vehicles' predicted poses (x, y, heading) ``hf[h]``
    frames ahead where ``c_on`` (n_c, H; still there), sizes ``c_len``/``c_wid``; ``c_rec`` (n_c, H, 3) their *recorded* poses at the
    same frames, where ``c_rec_ok`` (the track is recorded then). For every replayed vehicle (rows
    ``rows_k``/``rows_xy`` of the frame, tracks ``skip`` left out) within ``reach`` of a controlled
    one: is there a frame of its recorded future (it is replayed, so that is where it will be) at
    which its box overlaps a controlled vehicle's predicted box by more than ``tol``, while the
    recording has the two apart (or the controlled one absent)? Those tracks, in row order."""
    n_c = c_pose.shape[0]
    n_h = hf.shape[0]
    out = []
    r2 = reach * reach
    for i in range(rows_k.shape[0]):
        k = rows_k[i]
        if skip[k]:
            continue
        near = False
        for c in range(n_c):
            dx = rows_xy[i, 0] - c_pose[c, 0, 0]
            dy = rows_xy[i, 1] - c_pose[c, 0, 1]
            if dx * dx + dy * dy < r2:
                near = True
                break
        if not near:
            continue
        jr = math.hypot(length[k], width[k])
        hit = False
        for h in range(n_h):
            fr = frame + hf[h]
            if fr > last_frame[k]:
                break
            if fr < first_frame[k]:
                continue
            j = trk_start[k] + fr - first_frame[k]
            jx, jy, jh = trk_x[j], trk_y[j], trk_h[j]
            for c in range(n_c):
                if not c_on[c, h]:
                    continue
                lim = 0.5 * (math.hypot(c_len[c], c_wid[c]) + jr)
                if math.hypot(jx - c_pose[c, h, 0], jy - c_pose[c, h, 1]) >= lim:
                    continue
                if _penetration(c_pose[c, h, 0], c_pose[c, h, 1], c_pose[c, h, 2], c_len[c], c_wid[c], jx, jy, jh,
                                length[k], width[k]) <= tol:
                    continue
                if c_rec_ok[c, h] and _penetration(c_rec[c, h, 0], c_rec[c, h, 1], c_rec[c, h, 2], c_len[c],
                                                   c_wid[c], jx, jy, jh, length[k], width[k]) > tol:
                    continue  # the recording has them touching too: not the simulation's doing
                hit = True
                break
            if hit:
                break
        if hit:
            out.append(k)
    res = np.empty(len(out), np.int64)
    for a in range(len(out)):
        res[a] = out[a]
    return res


@njit(cache=True, nogil=True)
def replayed_futures(start: int, stop: int, row_track: np.ndarray, hidden: np.ndarray, frame: int, hf: np.ndarray,
                     first_frame: np.ndarray, last_frame: np.ndarray, trk_start: np.ndarray, trk_x: np.ndarray,
                     trk_y: np.ndarray, trk_h: np.ndarray, trk_v: np.ndarray) -> tuple:
    """The replayed vehicles of a frame (rows ``start:stop``, tracks not ``hidden``) at the frames
    ``frame + hf``: track indices (n,), and their :func:`recorded_at` poses (n, H, 3), whether
    recorded then (n, H) and speeds (n, H)."""
    n = 0
    for i in range(start, stop):
        if not hidden[row_track[i]]:
            n += 1
    ks = np.empty(n, np.int64)
    a = 0
    for i in range(start, stop):
        if not hidden[row_track[i]]:
            ks[a] = row_track[i]
            a += 1
    pose, ok, speed = recorded_at(ks, frame, hf, first_frame, last_frame, trk_start, trk_x, trk_y, trk_h, trk_v)
    return ks, pose, ok, speed


@njit(cache=True, nogil=True)
def _first_touch(qx: np.ndarray, qy: np.ndarray, ahead: np.ndarray, lim: float, cx: float, cy: float, c: float,
                 s: float, hl: float, hw: float) -> int:
    """The first look-ahead point (``qx``/``qy`` at ``ahead``) within ``lim`` of a rectangle
    (centre, heading cos/sin, half sizes), or -1. The distance to a rectangle is 1-Lipschitz along
    the path, so points closer in arc length than the last distance's excess over ``lim`` are
    skipped."""
    i = 0
    n = ahead.shape[0]
    while i < n:
        g = _rect_gap(qx[i], qy[i], cx, cy, c, s, hl, hw)
        if g < lim:
            return i
        target = ahead[i] + (g - lim)
        i += 1
        while i < n and ahead[i] < target:
            i += 1
    return -1


@njit(cache=True, nogil=True)
def _path_conflicts(ps: np.ndarray, px: np.ndarray, py: np.ndarray, ph: np.ndarray, s0: float, v: float,
                    length: float, width: float, ahead: np.ndarray, o_pose: np.ndarray, o_ok: np.ndarray,
                    o_speed: np.ndarray, o_len: np.ndarray, o_wid: np.ndarray, o_box: np.ndarray, ht: np.ndarray,
                    me: int, margin: float, accel: float, slack: float, may_pass: bool) -> tuple[np.ndarray, bool]:
    """What one vehicle on its recorded path (``ps``..``ph``, at arc length ``s0``, speed ``v``,
    size ``length`` x ``width``) must respect ahead: per other vehicle ``o`` (row ``me`` is itself)
    with poses ``o_pose`` (n_o, H, 3) at the times ``ht`` (``ht[0] = 0``: now) where ``o_ok``, its
    speeds ``o_speed`` and sizes ``o_len``/``o_wid``: the bumper gap to the first point of the path
    (look-ahead ``ahead`` from the centre, straight on past the path's end) that ``o``'s box comes
    within ``margin`` of, at the
    earliest time it does, and ``o``'s speed along the path there (>= 0); ``inf`` gap where none
    binds. An occupation now always binds; a future one binds unless ``may_pass`` (the vehicle has
    the right of way there) and it could pass the point first (accelerating with ``accel`` from
    ``v``, at constant speed for ``accel`` 0, its rear past ``o``'s width, ``slack`` seconds before
    ``o`` arrives). Vehicles behind it heading its way (followers) never bind. ``o_box`` (n_o, 4):
    the least and greatest x and y of each other's centres where ``o_ok`` (:func:`_centre_boxes`).
    Returns (n_o, 2): gap, leader speed; and whether a future occupation was passed by
    ``may_pass`` (else the result is the same without it)."""
    n_o = o_pose.shape[0]
    n_h = ht.shape[0]
    out = np.empty((n_o, 2))
    passed = False
    s_end = ps[ps.shape[0] - 1]
    sc = min(max(s0, 0.0), s_end)
    j0 = _locate(sc, ps)
    x0 = _interp_at(j0, sc, ps, px)
    y0 = _interp_at(j0, sc, ps, py)
    h0 = _interp_at(j0, sc, ps, ph)
    c0, s0_ = math.cos(h0), math.sin(h0)
    lim = 0.5 * width + margin
    # the look-ahead points, their headings and bounding box, once; past the path's end (a track
    # whose recording ends there) the look-ahead goes on straight along its last heading, so that
    # what stands beyond the end is seen
    n_a = ahead.shape[0]
    qx = np.empty(n_a)
    qy = np.empty(n_a)
    qh = np.empty(n_a)
    n_p = ps.shape[0]
    xe, ye, he = px[n_p - 1], py[n_p - 1], ph[n_p - 1]
    j = _locate(max(s0 + ahead[0], 0.0), ps) if n_a else -1
    for i in range(n_a):
        x = max(s0 + ahead[i], 0.0)
        if x > s_end:
            qx[i] = xe + (x - s_end) * math.cos(he)
            qy[i] = ye + (x - s_end) * math.sin(he)
            qh[i] = he
            continue
        j = _walk(j, x, ps)  # the look-ahead ascends
        qx[i] = _interp_at(j, x, ps, px)
        qy[i] = _interp_at(j, x, ps, py)
        qh[i] = _interp_at(j, x, ps, ph)
    bx0, bx1, by0, by1 = qx.min() - lim, qx.max() + lim, qy.min() - lim, qy.max() + lim
    for o in range(n_o):
        out[o, 0] = np.inf
        out[o, 1] = 0.0
        if o == me:
            continue
        if o_ok[o, 0]:
            dx = o_pose[o, 0, 0] - x0
            dy = o_pose[o, 0, 1] - y0
            if dx * c0 + dy * s0_ < 0.0 and math.cos(o_pose[o, 0, 2] - h0) > 0.5:
                continue  # a follower
        o_r = 0.5 * math.hypot(o_len[o], o_wid[o])
        if o_box[o, 1] < bx0 - o_r or o_box[o, 0] > bx1 + o_r or o_box[o, 3] < by0 - o_r or o_box[o, 2] > by1 + o_r:
            continue  # the test below fails at every time
        for h in range(n_h):
            if not o_ok[o, h]:
                continue
            cx, cy, oh = o_pose[o, h, 0], o_pose[o, h, 1], o_pose[o, h, 2]
            if cx < bx0 - o_r or cx > bx1 + o_r or cy < by0 - o_r or cy > by1 + o_r:
                continue
            co, so = math.cos(oh), math.sin(oh)
            i = _first_touch(qx, qy, ahead, lim, cx, cy, co, so, 0.5 * o_len[o], 0.5 * o_wid[o])
            if i < 0:
                continue
            gap = ahead[i] - 0.5 * length
            if h > 0 and may_pass:
                d_clear = max(gap, 0.0) + length + o_wid[o]
                if accel > 0.0:
                    t_clear = (-v + math.sqrt(v * v + 2.0 * accel * d_clear)) / accel
                else:
                    t_clear = d_clear / v if v > 0.1 else np.inf
                if ht[h] > t_clear + slack:
                    passed = True
                    break  # it passes that point before the other arrives
            out[o, 0] = gap
            out[o, 1] = max(0.0, o_speed[o, h] * math.cos(oh - qh[i]))
            break
    return out, passed


@njit(cache=True, nogil=True)
def path_conflicts(ps: np.ndarray, px: np.ndarray, py: np.ndarray, ph: np.ndarray, s0: float, v: float,
                   length: float, width: float, ahead: np.ndarray, o_pose: np.ndarray, o_ok: np.ndarray,
                   o_speed: np.ndarray, o_len: np.ndarray, o_wid: np.ndarray, ht: np.ndarray, me: int,
                   margin: float, accel: float, slack: float, may_pass: bool) -> np.ndarray:
    """What one vehicle on its recorded path must respect ahead (:func:`_path_conflicts`, which
    documents the arguments): (n_o, 2) gap, leader speed."""
    return _path_conflicts(ps, px, py, ph, s0, v, length, width, ahead, o_pose, o_ok, o_speed, o_len, o_wid,
                           _centre_boxes(o_pose, o_ok), ht, me, margin, accel, slack, may_pass)[0]


@njit(cache=True, nogil=True)
def _centre_boxes(pose: np.ndarray, ok: np.ndarray) -> np.ndarray:
    """Per vehicle the least and greatest x, y of its centres ``pose`` (n, H, 3) where ``ok``
    (n, 4: x min, x max, y min, y max; an empty box where none is)."""
    box = np.empty((pose.shape[0], 4))
    for o in range(pose.shape[0]):
        box[o, 0], box[o, 1], box[o, 2], box[o, 3] = np.inf, -np.inf, np.inf, -np.inf
        for h in range(pose.shape[1]):
            if ok[o, h]:
                box[o, 0] = min(box[o, 0], pose[o, h, 0])
                box[o, 1] = max(box[o, 1], pose[o, h, 0])
                box[o, 2] = min(box[o, 2], pose[o, h, 1])
                box[o, 3] = max(box[o, 3], pose[o, h, 1])
    return box


@njit(cache=True, nogil=True)
def conflicts_all(e_pose: np.ndarray, e_on: np.ndarray, e_len: float, e_wid: float, e_v: float,
                  offsets: np.ndarray, points: np.ndarray, s_off: np.ndarray, s_all: np.ndarray, v_all: np.ndarray,
                  ks: np.ndarray, s: np.ndarray, v: np.ndarray, j: np.ndarray, r_len: np.ndarray, r_wid: np.ndarray,
                  may_pass: np.ndarray, start: int, stop: int, row_track: np.ndarray, hidden: np.ndarray, frame: int,
                  hf: np.ndarray, first_frame: np.ndarray, last_frame: np.ndarray, trk_start: np.ndarray,
                  trk_x: np.ndarray, trk_y: np.ndarray, trk_h: np.ndarray, trk_v: np.ndarray, length: np.ndarray,
                  width: np.ndarray, ahead: np.ndarray, dt: float, margin: float, accel: float,
                  slack: float) -> tuple[np.ndarray, np.ndarray]:
    """:func:`path_conflicts` of every handed-over vehicle (tracks ``ks`` at ``s``, ``v``, frame
    indices ``j``, sizes ``r_len``/``r_wid``, ``may_pass`` each) against every other vehicle at the
    frames ``frame + hf``: the ego by its prediction (``e_pose``/``e_on``, size, speed), the
    handed-over ones by :func:`predict_free`, the replayed ones of the frame (rows ``start:stop``
    whose track is not ``hidden``) by their recorded futures. Paths and schedules packed as in
    :func:`predict_free_many`. Returns (n, 1 + n + replayed, 2): gap and leader speed, others in
    that order; and per handed-over vehicle whether ``may_pass`` changed its result
    (:func:`_path_conflicts`)."""
    n_r = ks.shape[0]
    n_h = hf.shape[0]
    if n_r > 1:
        r_pose, r_on = predict_free_many(offsets, points, s_off, s_all, v_all, ks, s, v, j, hf, dt)
    else:  # a lone handed-over vehicle's own prediction is never looked at (path_conflicts skips ``me``)
        r_pose, r_on = np.zeros((n_r, n_h, 3)), np.zeros((n_r, n_h), np.bool_)
    rk, p_pose, p_ok, p_speed = replayed_futures(start, stop, row_track, hidden, frame, hf, first_frame, last_frame,
                                                 trk_start, trk_x, trk_y, trk_h, trk_v)
    n_p = rk.shape[0]
    n_o = 1 + n_r + n_p
    o_pose = np.empty((n_o, n_h, 3))
    o_ok = np.empty((n_o, n_h), np.bool_)
    o_speed = np.empty((n_o, n_h))
    o_len = np.empty(n_o)
    o_wid = np.empty(n_o)
    o_pose[0] = e_pose
    o_ok[0] = e_on
    o_speed[0, :] = e_v
    o_len[0], o_wid[0] = e_len, e_wid
    for i in range(n_r):
        o_pose[1 + i] = r_pose[i]
        o_ok[1 + i] = r_on[i]
        o_speed[1 + i, :] = v[i]
        o_len[1 + i], o_wid[1 + i] = r_len[i], r_wid[i]
    for i in range(n_p):
        o_pose[1 + n_r + i] = p_pose[i]
        o_ok[1 + n_r + i] = p_ok[i]
        o_speed[1 + n_r + i] = p_speed[i]
        o_len[1 + n_r + i], o_wid[1 + n_r + i] = length[rk[i]], width[rk[i]]
    ht = hf * dt
    o_box = _centre_boxes(o_pose, o_ok)
    out = np.empty((n_r, n_o, 2))
    passed = np.zeros(n_r, np.bool_)
    for i in range(n_r):
        k = ks[i]
        a, b = offsets[k], offsets[k + 1]
        out[i], passed[i] = _path_conflicts(points[0, a:b], points[1, a:b], points[2, a:b], points[3, a:b], s[i], v[i],
                                            r_len[i], r_wid[i], ahead, o_pose, o_ok, o_speed, o_len, o_wid, o_box,
                                            ht, 1 + i, margin, accel, slack, may_pass[i])
    return out, passed


@njit(cache=True, nogil=True)
def conflicts_binding(e_pose: np.ndarray, e_on: np.ndarray, e_len: float, e_wid: float, e_v: float,
                      offsets: np.ndarray, points: np.ndarray, s_off: np.ndarray, s_all: np.ndarray,
                      v_all: np.ndarray, ks: np.ndarray, s: np.ndarray, v: np.ndarray, j: np.ndarray,
                      r_len: np.ndarray, r_wid: np.ndarray, may_pass: np.ndarray, start: int, stop: int,
                      row_track: np.ndarray, hidden: np.ndarray, frame: int, hf: np.ndarray, first_frame: np.ndarray,
                      last_frame: np.ndarray, trk_start: np.ndarray, trk_x: np.ndarray, trk_y: np.ndarray,
                      trk_h: np.ndarray, trk_v: np.ndarray, length: np.ndarray, width: np.ndarray, ahead: np.ndarray,
                      dt: float, margin: float, accel: float, slack: float) -> tuple:
    """:func:`conflicts_all` and its :func:`binding_constraints` in one call: (cons, rows, cols,
    passed), ``passed`` per vehicle whether ``may_pass`` changed its constraints (so that the caller
    needs to know ``may_pass`` only for those)."""
    cons, passed = conflicts_all(e_pose, e_on, e_len, e_wid, e_v, offsets, points, s_off, s_all, v_all, ks, s, v, j,
                                 r_len, r_wid, may_pass, start, stop, row_track, hidden, frame, hf, first_frame,
                                 last_frame, trk_start, trk_x, trk_y, trk_h, trk_v, length, width, ahead, dt, margin,
                                 accel, slack)
    rows, cols = binding_constraints(cons)
    return cons, rows, cols, passed


@njit(cache=True, nogil=True)
def handover_all(e_pose: np.ndarray, e_on: np.ndarray, e_len: float, e_wid: float, e_k: int, e_hold: bool,
                 e_s: float, e_v: float, e_a: float, offsets: np.ndarray, points: np.ndarray, s_off: np.ndarray,
                 s_all: np.ndarray, v_all: np.ndarray, ks: np.ndarray, s: np.ndarray, v: np.ndarray, a: np.ndarray,
                 j: np.ndarray, r_len: np.ndarray, r_wid: np.ndarray, rows_k: np.ndarray, rows_xy: np.ndarray,
                 skip: np.ndarray, frame: int, hf: np.ndarray, first_frame: np.ndarray, last_frame: np.ndarray,
                 trk_start: np.ndarray, trk_x: np.ndarray, trk_y: np.ndarray, trk_h: np.ndarray, trk_v: np.ndarray,
                 length: np.ndarray, width: np.ndarray, dt: float, tol: float) -> np.ndarray:
    """:func:`handover_by_futures` against every controlled vehicle in one call: the ego by its
    prediction (``e_pose``/``e_on``; with ``e_hold`` also its current acceleration held from
    ``e_s``/``e_v``/``e_a`` along its track ``e_k``'s path), every handed-over vehicle (tracks
    ``ks``) by :func:`predict_free` and by its current acceleration held
    (:func:`predict_hold_many`). Paths and schedules packed as in :func:`predict_free_many`."""
    n_r = ks.shape[0]
    n_h = hf.shape[0]
    n_c = 1 + 2 * n_r + (1 if e_hold else 0)
    pose = np.empty((n_c, n_h, 3))
    on = np.empty((n_c, n_h), np.bool_)
    c_len = np.empty(n_c)
    c_wid = np.empty(n_c)
    c_k = np.empty(n_c, np.int64)
    pose[0], on[0] = e_pose, e_on
    c_len[0], c_wid[0], c_k[0] = e_len, e_wid, e_k
    f_pose, f_on = predict_free_many(offsets, points, s_off, s_all, v_all, ks, s, v, j, hf, dt)
    h_pose, h_on = predict_hold_many(offsets, points, ks, s, v, a, hf, dt)
    v_max = e_v
    for i in range(n_r):
        pose[1 + i], on[1 + i] = f_pose[i], f_on[i]
        pose[1 + n_r + i], on[1 + n_r + i] = h_pose[i], h_on[i]
        c_len[1 + i] = c_len[1 + n_r + i] = r_len[i]
        c_wid[1 + i] = c_wid[1 + n_r + i] = r_wid[i]
        c_k[1 + i] = c_k[1 + n_r + i] = ks[i]
        v_max = max(v_max, v[i])
    if e_hold:
        ek = np.full(1, e_k, np.int64)
        e_p, e_o = predict_hold_many(offsets, points, ek, np.full(1, e_s), np.full(1, e_v), np.full(1, e_a), hf, dt)
        pose[n_c - 1], on[n_c - 1] = e_p[0], e_o[0]
        c_len[n_c - 1], c_wid[n_c - 1], c_k[n_c - 1] = e_len, e_wid, e_k
    c_rec, c_ok, _ = recorded_at(c_k, frame, hf, first_frame, last_frame, trk_start, trk_x, trk_y, trk_h, trk_v)
    reach = n_h * dt * (v_max + 25.0) + 10.0
    return handover_by_futures(pose, on, c_len, c_wid, c_rec, c_ok, rows_k, rows_xy, skip, frame, hf, first_frame,
                               last_frame, trk_start, trk_x, trk_y, trk_h, length, width, reach, tol)


@njit(cache=True, nogil=True)
def box_meets_any(x: float, y: float, h: float, length: float, width: float, xs: np.ndarray, ys: np.ndarray,
                  hs: np.ndarray, ls: np.ndarray, ws: np.ndarray, tol: float) -> bool:
    """Whether a box overlaps any of the boxes ``xs``..``ws`` by more than ``tol`` along every axis."""
    for i in range(xs.shape[0]):
        if math.hypot(xs[i] - x, ys[i] - y) >= 0.5 * (math.hypot(length, width) + math.hypot(ls[i], ws[i])):
            continue
        if _penetration(x, y, h, length, width, xs[i], ys[i], hs[i], ls[i], ws[i]) > tol:
            return True
    return False
