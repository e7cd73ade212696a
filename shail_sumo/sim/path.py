"""A vehicle's recorded path parametrised by arc length, and the expert's accelerations along it.

Pure numpy (no libsumo). The ego and handed-over vehicles move *along their recorded path* (not a lane
centre line): their state is (s, v), their pose is read off the recorded polyline at arc length s.
"""

from __future__ import annotations

import math
from bisect import bisect_right
from dataclasses import dataclass, field

import numpy as np

DT = 0.1  # s, INTERACTION's frame step and the simulation step
A_MIN, A_MAX = -10.0, 10.0  # m/s^2, the reference's action bounds


@dataclass(frozen=True, eq=False)
class RecordedPath:
    """Recorded centre points of one track with arc length ``s`` (cumulative chord length).

    Consecutive samples closer than 1 mm are merged (standing vehicles), so ``s`` is strictly
    increasing; ``s_at_frame`` keeps the arc length of every recorded frame. Heading is the
    recorded ``psi`` unwrapped and interpolated along ``s``.
    """

    track_id: int
    s: np.ndarray = field(repr=False)
    x: np.ndarray = field(repr=False)
    y: np.ndarray = field(repr=False)
    heading: np.ndarray = field(repr=False)  # unwrapped
    s_at_frame: np.ndarray = field(repr=False)  # (frames,)
    speed_at_frame: np.ndarray = field(repr=False)
    # the same as Python floats, for the scalar lookups of every step (numpy scalars are slower)
    _s_list: list = field(init=False, repr=False)
    _points: list = field(init=False, repr=False)  # (x, y, heading) per point
    _length: float = field(init=False, repr=False)

    def __post_init__(self) -> None:
        object.__setattr__(self, "_length", float(self.s[-1]))
        object.__setattr__(self, "_s_list", self.s.tolist())
        object.__setattr__(self, "_points", list(zip(self.x.tolist(), self.y.tolist(), self.heading.tolist())))

    @staticmethod
    def from_samples(track_id: int, x: np.ndarray, y: np.ndarray, psi: np.ndarray, speed: np.ndarray) -> "RecordedPath":
        ds = np.hypot(np.diff(x), np.diff(y))
        s_frame = np.concatenate([[0.0], np.cumsum(ds)])
        keep = np.concatenate([[True], ds > 1e-3])
        h = np.unwrap(psi)
        return RecordedPath(track_id, s_frame[keep], np.asarray(x, float)[keep], np.asarray(y, float)[keep], h[keep],
                            s_frame, np.asarray(speed, float))

    @property
    def length(self) -> float:
        return self._length

    def pose(self, s: float) -> tuple[float, float, float]:
        """(x, y, heading) at arc length ``s`` (clamped to the path), scalar and fast."""
        sl = self._s_list
        if s <= 0.0 or len(sl) == 1:
            return self._points[0]
        if s >= sl[-1]:
            return self._points[-1]
        i = bisect_right(sl, s) - 1
        s0 = sl[i]
        u = (s - s0) / (sl[i + 1] - s0)
        (x0, y0, h0), (x1, y1, h1) = self._points[i:i + 2]
        return x0 + u * (x1 - x0), y0 + u * (y1 - y0), h0 + u * (h1 - h0)

    def poses(self, s: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Vectorised :meth:`pose`."""
        s = np.clip(s, 0.0, self.s[-1])
        return np.interp(s, self.s, self.x), np.interp(s, self.s, self.y), np.interp(s, self.s, self.heading)

    def recorded_speed_at(self, s: float) -> float:
        """The recorded speed where the vehicle was at arc length ``s`` (first passage)."""
        k = int(np.searchsorted(self.s_at_frame, s, side="left"))
        return float(self.speed_at_frame[min(k, len(self.speed_at_frame) - 1)])


def step_dynamics(s: float, v: float, a: float, dt: float = DT) -> tuple[float, float, float]:
    """Longitudinal double integrator: a clipped to [-10, 10], v >= 0, trapezoidal position update.

    Returns (s', v', a actually applied).
    """
    a = min(max(a, A_MIN), A_MAX)
    v2 = v + a * dt
    if v2 < 0.0:
        v2 = 0.0
        a = -v / dt
    return s + dt * (v + v2) / 2.0, v2, a


def smooth(y: np.ndarray, sigma_steps: float) -> np.ndarray:
    """Gaussian smoothing (sigma in samples) with odd reflection at the ends, which keeps a linear
    trend (constant speed) unbiased up to the first and last sample."""
    y = np.asarray(y, float)
    if sigma_steps <= 0 or len(y) < 3:
        return y.copy()
    r = min(int(math.ceil(3 * sigma_steps)), len(y) - 1)
    k = np.exp(-0.5 * (np.arange(-r, r + 1) / sigma_steps) ** 2)
    k /= k.sum()
    padded = np.concatenate([2 * y[0] - y[r:0:-1], y, 2 * y[-1] - y[-2 : -r - 2 : -1]])
    return np.convolve(padded, k, mode="valid")


def expert_accelerations(path: RecordedPath, sigma_s: float = 0.3, k_s: float = 1.5, k_v: float = 2.5,
                         dt: float = DT) -> tuple[np.ndarray, float]:
    """Accelerations that drive the double integrator along the recorded arc length s(t).

    How they are derived: the recorded arc length per frame is smoothed (Gaussian, ``sigma_s``
    seconds) to a reference s_ref(t) with speed v_ref and acceleration a_ref by finite differences.
    The expert then closes the loop on the integrator it actually drives:
    a_k = a_ref_k + k_s (s_ref_k - s_k) + k_v (v_ref_k - v_k), clipped to [-10, 10] and v >= 0. The
    feedback keeps the position error small (well under 0.5 m) without the frame-to-frame
    oscillation of a dead-beat tracker (the reference's mu = 0), so the accelerations are smooth
    enough to be the expert distribution. Returns (accelerations for frames 0..T-2, initial speed).
    """
    s_rec = path.s_at_frame
    n = len(s_rec)
    if n < 2:
        return np.zeros(0), 0.0
    s_ref = smooth(s_rec, sigma_s / dt)
    s_ref = np.maximum.accumulate(s_ref)  # never backwards
    v_ref = np.gradient(s_ref, dt)
    v_ref = np.maximum(v_ref, 0.0)
    a_ref = np.gradient(v_ref, dt)
    s, v = float(s_rec[0]), float(v_ref[0])
    acc = np.zeros(n - 1)
    for k in range(n - 1):
        a = a_ref[k] + k_s * (s_ref[k] - s) + k_v * (v_ref[k] - v)
        s, v, a = step_dynamics(s, v, a, dt)
        acc[k] = a
    return acc, float(v_ref[0])
