"""The paper's IDM baseline: a pure policy over (Snapshot, ego RecordedPath, ego arc length s).

This follows the reference implementation's rule policy (``II/src/baselines/rule_policies.py:57-193``,
reference notes section 3):

* **Planned path.** Points from ``spacing`` to ``look_ahead`` metres ahead of the ego's arc length
  ``s`` along its own recorded path (0.1 m to 20 m at 0.1 m, i.e. 200 points). Beyond the end of the
  recorded path the path is extended in a straight line along its end tangent (the direction of the
  last recorded chord), as the reference extrapolates linearly. The heading of each point comes from
  finite differences of consecutive planned points (backward differences, the first one from the
  ego's own path point at ``s``).
* **Leader.** Another vehicle is *on the path* when its current centre lies within ``match_radius``
  (2 m) of some path point *and* its heading differs by less than ``max_heading_diff_deg`` (30°) from
  that same point's heading. The leader is the vehicle that matches the earliest path point (on a
  tie, the first in snapshot order). The path starts at ``path.pose(s)``, not at the snapshot's
  ``ego_xy`` (the two coincide when the ego drives along its recorded path). As in the reference, a
  centre less than 2 m *behind* that point still matches the 0.1 m point (such a vehicle overlaps
  the ego).
* **Gap.** The distance along the path from the ego's path point to that earliest matching point,
  ``spacing * (index + 1)``: no vehicle lengths, and (because the match radius is 2 m) about 2 m short
  of the leader's centre for a vehicle straight ahead. This is the reference's definition (bug B21).
  ``subtract_lengths=True`` is this project's fix: the gap becomes a bumper-to-bumper gap, the
  distance along the path to the matching point *nearest* to the leader's centre (its projection,
  to 0.1 m) minus half the ego's length and half the leader's length (at least 0).
* **Control law.** ``a = a_max [1 - (v/v0)^delta - (d*/d)^2]`` with
  ``d* = max(s0 + T v + v dv / (2 sqrt(a_max b)), s0)`` and ``dv = v - v_leader`` (plain speed
  difference, not projected on the path). No leader means ``d = inf``.

The policy's acceleration is clipped to the simulator's bounds [-10, 10] m/s²; the environment's
action is that divided by 10. Nothing here imports libsumo or torch.
"""

from __future__ import annotations

import math
import weakref
from dataclasses import dataclass
from functools import lru_cache

import numpy as np

from shail_sumo.checks import check_number
from shail_sumo.errors import ConfigError
from shail_sumo.features.snapshot import Snapshot
from shail_sumo.sim.path import A_MAX, A_MIN, RecordedPath

#: m/s², the environment's action scale: normalised action = acceleration / ACTION_SCALE.
ACTION_SCALE = 10.0
#: m, the gap used in place of a non-positive gap (so that the braking is huge but finite).
MIN_GAP = 1e-6


@dataclass(frozen=True)
class IDMConfig:
    """The IDM baseline's parameters; the defaults are the paper's (reference section 3).

    Attributes:
        v0: desired speed, m/s (8.94 m/s = 20 mph).
        s0: minimum gap, m.
        T: time headway, s.
        a_max: maximum acceleration, m/s².
        b: comfortable deceleration, m/s².
        delta: acceleration exponent.
        look_ahead: length of the planned path searched for a leader, m.
        spacing: spacing of the planned path's points, m (the first point is ``spacing`` ahead).
        match_radius: a vehicle's centre must lie strictly within this distance of a path point, m.
        max_heading_diff_deg: and its heading strictly within this angle of that point's heading, deg.
        subtract_lengths: False (faithful, bug B21): the gap is the path distance to the earliest
            matching point. True (fix): bumper-to-bumper gap, see the module docstring.
    """

    v0: float = 8.94
    s0: float = 3.0
    T: float = 0.5
    a_max: float = 3.0
    b: float = 2.5
    delta: float = 4.0
    look_ahead: float = 20.0
    spacing: float = 0.1
    match_radius: float = 2.0
    max_heading_diff_deg: float = 30.0
    subtract_lengths: bool = False

    def __post_init__(self) -> None:
        for name in ("v0", "s0", "T", "a_max", "b", "delta", "look_ahead", "spacing", "match_radius"):
            check_number("IDMConfig", name, getattr(self, name), minimum=0.0)
        h = self.max_heading_diff_deg
        if isinstance(h, bool) or not isinstance(h, (int, float)) or not (0 < h <= 180):
            raise ConfigError(f"IDMConfig.max_heading_diff_deg = {h!r}: must be in (0, 180] degrees")
        ratio = self.look_ahead / self.spacing
        if ratio < 1 - 1e-9 or abs(ratio - round(ratio)) > 1e-6:
            raise ConfigError(f"IDMConfig.look_ahead = {self.look_ahead!r}: must be a whole multiple "
                              f"(>= 1) of spacing = {self.spacing!r}")
        if not isinstance(self.subtract_lengths, bool):
            raise ConfigError(f"IDMConfig.subtract_lengths = {self.subtract_lengths!r}: must be True or False")

    @property
    def n_points(self) -> int:
        """Number of planned path points (200 for the defaults)."""
        return int(round(self.look_ahead / self.spacing))


def idm_acceleration(v: float | np.ndarray, v_leader: float | np.ndarray, gap: float | np.ndarray,
                     cfg: IDMConfig) -> float | np.ndarray:
    """IDM acceleration (m/s², unclipped) for speed ``v``, leader speed ``v_leader`` and ``gap``.

    Speeds are expected >= 0. ``gap = inf`` means no leader (free road; ``v_leader`` is then
    irrelevant). A gap <= 0 is treated as :data:`MIN_GAP`, i.e. an enormous (finite) braking.
    Python scalars give a float (fast path); any array argument gives an array, broadcast over the
    three inputs.
    """
    if isinstance(v, (int, float)) and isinstance(v_leader, (int, float)) and isinstance(gap, (int, float)):
        d_star = max(cfg.s0 + cfg.T * v + v * (v - v_leader) / (2.0 * math.sqrt(cfg.a_max * cfg.b)), cfg.s0)
        free = (v / cfg.v0) ** cfg.delta
        inter = 0.0 if gap == math.inf else (d_star / max(gap, MIN_GAP)) ** 2
        return float(cfg.a_max * (1.0 - free - inter))
    v = np.asarray(v, float)
    v_leader = np.asarray(v_leader, float)
    gap = np.maximum(np.asarray(gap, float), MIN_GAP)
    d_star = np.maximum(cfg.s0 + cfg.T * v + v * (v - v_leader) / (2.0 * math.sqrt(cfg.a_max * cfg.b)), cfg.s0)
    return cfg.a_max * (1.0 - (v / cfg.v0) ** cfg.delta - (d_star / gap) ** 2)


@lru_cache(maxsize=16)
def _offsets(n_points: int, spacing: float) -> np.ndarray:
    """Arc-length offsets 0, spacing, ..., n_points*spacing (index 0 is the ego's own path point)."""
    out = np.arange(n_points + 1, dtype=float) * spacing
    out.flags.writeable = False
    return out


#: m, length of the straight extension appended past the end of a recorded path (see _extended).
_EXTENSION = 1e5
_EXTENDED: "weakref.WeakKeyDictionary[RecordedPath, tuple[np.ndarray, np.ndarray, np.ndarray]]" = \
    weakref.WeakKeyDictionary()


def _extended(path: RecordedPath) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """``(s, x, y)`` of ``path`` plus one virtual sample ``_EXTENSION`` m past its end along the end
    tangent (the last recorded chord; the recorded heading for a one-point path), so that plain
    linear interpolation continues the path in a straight line. Cached per path object."""
    ext = _EXTENDED.get(path)
    if ext is None:
        if len(path.s) >= 2:
            ex, ey = float(path.x[-1] - path.x[-2]), float(path.y[-1] - path.y[-2])
            norm = math.hypot(ex, ey)
            ex, ey = ex / norm, ey / norm
        else:
            h = float(path.heading[-1])
            ex, ey = math.cos(h), math.sin(h)
        ext = (np.append(path.s, path.s[-1] + _EXTENSION), np.append(path.x, path.x[-1] + _EXTENSION * ex),
               np.append(path.y, path.y[-1] + _EXTENSION * ey))
        _EXTENDED[path] = ext
    return ext


def _planned_points(path: RecordedPath, s: float, cfg: IDMConfig) -> tuple[np.ndarray, np.ndarray]:
    """x, y of the ego's path point at ``s`` followed by the ``cfg.n_points`` planned points."""
    sk = max(s, 0.0) + _offsets(cfg.n_points, cfg.spacing)
    es, ex, ey = _extended(path)
    return np.interp(sk, es, ex), np.interp(sk, es, ey)


def planned_path(path: RecordedPath, s: float, cfg: IDMConfig) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """The planned path ahead of arc length ``s``: ``(x, y, ux, uy)`` of the ``cfg.n_points`` points.

    Point k (0-based) lies ``spacing * (k + 1)`` ahead along the recorded path, extended straight along
    the end tangent past its end; ``(ux, uy)`` is the unit heading from backward finite differences
    (point 0's from the ego's own path point at ``s``).
    """
    px, py = _planned_points(path, s, cfg)
    dx, dy = np.diff(px), np.diff(py)
    norm = np.hypot(dx, dy)
    return px[1:], py[1:], dx / norm, dy / norm


def _matches(snapshot: Snapshot, path: RecordedPath, s: float, cfg: IDMConfig
             ) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray] | None:
    """Every matching (vehicle, path point) pair, in row-major order (by vehicle, then point).

    Returns ``(candidate snapshot indices, pair rows into them, pair path indices, the
    (candidates, n_points) squared distances)``, or None when nothing matches. The distance test
    runs on the whole (vehicle, point) matrix; the heading test only on the pairs within the radius.
    """
    if snapshot.n == 0:
        return None
    px, py = _planned_points(path, s, cfg)
    xy = snapshot.xy
    # cheap pre-filter: a matching centre is within look_ahead + radius of the ego's path point
    reach = cfg.look_ahead + cfg.match_radius
    dx0 = xy[:, 0] - px[0]
    dy0 = xy[:, 1] - py[0]
    near = np.flatnonzero(dx0 * dx0 + dy0 * dy0 < reach * reach)
    if near.size == 0:
        return None
    vxy = xy if near.size == len(xy) else xy[near]
    qx, qy = px[1:], py[1:]
    d2 = vxy[:, 0, None] - qx
    d2 *= d2
    dy = vxy[:, 1, None] - qy
    dy *= dy
    d2 += dy
    rows, cols = np.divmod(np.flatnonzero(d2 < cfg.match_radius * cfg.match_radius), qx.size)
    if rows.size == 0:
        return None
    # heading difference < max: cos(h - path heading) > cos(max), with the path heading the direction
    # of the chord from the previous planned point (unnormalised: compare against cos(max) * |chord|)
    tx, ty = np.diff(px), np.diff(py)
    thr = math.cos(math.radians(cfg.max_heading_diff_deg)) * np.hypot(tx, ty)
    h = snapshot.heading[near]
    ok = np.cos(h)[rows] * tx[cols] + np.sin(h)[rows] * ty[cols] > thr[cols]
    if not ok.any():
        return None
    return near, rows[ok], cols[ok], d2


def find_leader(snapshot: Snapshot, path: RecordedPath, s: float, cfg: IDMConfig) -> tuple[int, float]:
    """The ego's IDM leader: ``(index into the snapshot's vehicles, gap in m)``, or ``(-1, inf)``.

    Vectorised over vehicles and path points (no Python loop over either). The leader is the vehicle
    matching the earliest path point (ties: first in snapshot order). With ``cfg.subtract_lengths``
    the leader is the same vehicle but the gap is the bumper gap (see the module docstring).
    """
    m = _matches(snapshot, path, s, cfg)
    if m is None:
        return -1, math.inf
    near, rows, cols, d2 = m
    j = int(cols.argmin())  # first of the minima: row-major order breaks ties by snapshot order
    row = int(rows[j])
    idx = int(near[row])
    if not cfg.subtract_lengths:
        return idx, cfg.spacing * (int(cols[j]) + 1)
    own = cols[rows == row]  # the leader's matching points; the nearest is its centre's projection
    k_near = int(own[d2[row, own].argmin()])
    gap = cfg.spacing * (k_near + 1) - 0.5 * (snapshot.ego_length + float(snapshot.length[idx]))
    return idx, max(gap, 0.0)


class IDMPolicy:
    """The IDM baseline as a policy: ``act(snapshot, path, s)`` gives the ego's acceleration."""

    def __init__(self, cfg: IDMConfig | None = None) -> None:
        self.cfg = cfg if cfg is not None else IDMConfig()

    def act(self, snapshot: Snapshot, path: RecordedPath, s: float) -> float:
        """Acceleration in m/s², clipped to [-10, 10], for the ego at arc length ``s`` of ``path``."""
        cfg = self.cfg
        idx, gap = find_leader(snapshot, path, s, cfg)
        v = float(snapshot.ego_speed)
        v_lead = float(snapshot.speed[idx]) if idx >= 0 else v
        a = idm_acceleration(v, v_lead, gap, cfg)
        return min(max(a, A_MIN), A_MAX)

    def normalised_action(self, snapshot: Snapshot, path: RecordedPath, s: float) -> float:
        """:meth:`act` divided by 10, in [-1, 1] (the environment's action scale)."""
        return self.act(snapshot, path, s) / ACTION_SCALE
