"""Observation features of the SHAIL paper as pure functions of a :class:`Snapshot`.

The paper's ego "encodes its absolute velocity, yaw rate, and lidar-like measurements of the
relative position and velocity of the closest vehicle in each 72 degree sector of its
surroundings". This module computes that from one frozen :class:`Snapshot`, with no simulator
access, every simulation step; everything is vectorised over the (few) other vehicles.

Sectors (shared by every layout, :func:`sector_table`)
------------------------------------------------------
Positions are taken relative to the ego *centre* and rotated into the ego frame (x forward,
y left). The bearing ``atan2(y, x)`` lies in [-pi, pi]. Sector boundaries are exactly the
reference's ``SECTOR_EDGES = linspace(-pi, pi, 6)`` and a bearing is assigned as
``np.digitize(bearing, SECTOR_EDGES) - 1`` (left-closed bins), with a bearing of exactly +pi
folded into the last sector (so a vehicle dead astern lands in sector 4 or 0 depending on
the sign of its zero lateral offset, exactly as with the reference's ``atan2``):

======  ====================  ============
sector  bearing               centre angle
======  ====================  ============
0       [-180 deg, -108 deg)  -144 deg
1       [-108 deg,  -36 deg)   -72 deg
2       [ -36 deg,   36 deg)     0 deg (straight ahead)
3       [  36 deg,  108 deg)    72 deg
4       [ 108 deg,  180 deg]   144 deg
======  ====================  ============

In each sector the vehicle with the smallest centre-to-centre distance is chosen (no range
limit on the choice, as in the reference). If the sector is empty, or its closest vehicle is
farther than ``LIDAR_RANGE`` = 50 m, the sector reads as empty: distance 50 m, bearing = the
sector's centre angle, relative velocity 0. Relative velocity is (other - ego), rotated into
the ego frame: ``dv_fwd`` > 0 means the other vehicle moves forward faster than the ego,
``dv_lat`` > 0 means it moves to the ego's left.

Inputs are assumed finite and speeds non-negative (the project's dynamics enforce v >= 0).

Cost: about 20 us per call of either layout with 15 other vehicles (numpy 2.4, one CPU core
of the development machine); no Python loop runs over vehicles.

Layout ``"shail"`` (27 float32, the default; reference bugs B3 and B4 fixed)
---------------------------------------------------------------------------
``[v_n, yaw_rate_n]`` then, for sectors 0..4, ``[d_n, cos(bearing), sin(bearing), dv_fwd_n,
dv_lat_n]``. ``bearing`` is the real bearing in radians in the ego frame (B3 fixed: the
reference took cos/sin of the bearing normalised to [0, 1]); the yaw rate is the true
d(heading)/dt in rad/s, positive to the left (B4 fixed: the reference used minus the path
curvature in 1/m). Every entry is clipped to its documented range, so the observation always
lies in the spec's ``low``/``high`` box (the reference does not clip):

============  ===================  ==========  ===================================
feature       physical range       normalised  formula
============  ===================  ==========  ===================================
v             [0, 20] m/s          [0, 1]      clip(v / 20, 0, 1)
yaw rate      [-1, 1] rad/s        [-1, 1]     clip(yaw_rate / 1, -1, 1)
d             [0, 50] m            [0, 1]      d / 50 (d <= 50 by construction)
cos, sin      [-1, 1]              [-1, 1]     unchanged
dv_fwd        [-20, 20] m/s        [-1, 1]     clip(dv_fwd / 20, -1, 1)
dv_lat        [-20, 20] m/s        [-1, 1]     clip(dv_lat / 20, -1, 1)
============  ===================  ==========  ===================================

Why +-1 rad/s for the yaw rate: yaw rate = v * curvature = a_lat / v. The reference's expert
data has path curvature within +-0.085 1/m on 98 % of steps; at roundabout speeds (5-10 m/s)
that is 0.4-0.85 rad/s, and a comfortable lateral acceleration of 3-4 m/s^2 bounds it by
about 1 rad/s down to ~3-4 m/s. Only slow, tight manoeuvres saturate, where the yaw rate
carries little information for longitudinal control. Signed quantities map to [-1, 1] (0 =
none), unsigned ones to [0, 1].

Layout ``"reference12"`` (12 float32, for faithfulness with the reference policy/value input)
---------------------------------------------------------------------------------------------
``[v_n, psidot_n]`` then, for sectors 0..4, ``[d_n, dvfwd_n]`` (interleaved per sector), each
normalised as the reference's ``TransformObservation``: ``(x - lo) / (hi - lo + 1e-10)``:

=======  ==============  ====================================================
feature  range [lo, hi]  x
=======  ==============  ====================================================
v        [0, 20]         ego speed, m/s
psidot   [-0.1, 0.1]     default: true yaw rate scaled by 0.1/YAW_RATE_MAX, so
                         [-1, 1] rad/s maps onto [-0.1, 0.1] and psidot_n =
                         (yaw_rate + 1) / 2 (0.5 = straight, > 0.5 = left);
                         ``reference_curvature=True`` reproduces B4: minus the
                         path curvature in 1/m, ``-yaw_rate / v`` when v > 0.1
                         m/s, else 0
d        [0, 50]         distance, m (empty sector: 50, so d_n = 1)
dv_fwd   [-20, 20]       forward relative velocity, m/s (empty: 0, so 0.5)
=======  ==============  ====================================================

As in the reference nothing is clipped unless ``clip=True`` (then every entry is clipped to
[0, 1]); unclipped, v_n is only bounded below and psidot_n / dvfwd_n are unbounded, which the
registered specs' ``low``/``high`` say with +-inf. Note that with the default (true yaw rate)
the sign of psidot is the opposite of the reference's (the reference's -curvature is negative
in left turns).

Registry
--------
:data:`OBSERVATIONS` maps a name to an :class:`ObservationSpec`; :func:`get_observation` looks
one up (raising :class:`~shail_sumo.errors.ConfigError` for an unknown name) and
:func:`register_observation` adds one. Registered: ``"shail"``, ``"reference12"``,
``"reference12_curvature"`` (B4 reproduced, unclipped: the exact reference input) and
``"reference12_clipped"``.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np

from shail_sumo.errors import ConfigError
from shail_sumo.features.kernels import shail_sectors
from shail_sumo.features.snapshot import Snapshot

if TYPE_CHECKING:  # pragma: no cover
    import gymnasium

__all__ = [
    "DV_MAX",
    "LIDAR_RANGE",
    "N_SECTORS",
    "OBSERVATIONS",
    "REF_D_RANGE",
    "REF_DV_RANGE",
    "REF_EPS",
    "REF_MIN_CURVATURE_SPEED",
    "REF_PSIDOT_RANGE",
    "REF_V_RANGE",
    "REFERENCE12_SIZE",
    "SECTOR_CENTRES",
    "SECTOR_EDGES",
    "SHAIL_HIGH",
    "SHAIL_LOW",
    "SHAIL_SIZE",
    "SPEED_MAX",
    "YAW_RATE_MAX",
    "ObservationSpec",
    "get_observation",
    "reference12_observation",
    "register_observation",
    "sector_index",
    "sector_table",
    "shail_observation",
]

# --- sector geometry (mirrors the reference exactly) ---------------------------------------
N_SECTORS: int = 5
"""Number of lidar-like sectors (72 degrees each)."""
SECTOR_EDGES: np.ndarray = np.linspace(-np.pi, np.pi, N_SECTORS + 1)
"""Sector boundaries on the ego-frame bearing, ``linspace(-pi, pi, 6)`` as in the reference."""
SECTOR_CENTRES: np.ndarray = 0.5 * (SECTOR_EDGES[:-1] + SECTOR_EDGES[1:])
"""Centre angle of each sector (-144, -72, 0, 72, 144 degrees), used for empty sectors."""
LIDAR_RANGE: float = 50.0
"""Metres; a sector whose closest vehicle is farther than this reads as empty."""

# --- "shail" layout normalisation ---------------------------------------------------------
SPEED_MAX: float = 20.0
"""m/s; ego speed in [0, SPEED_MAX] maps to [0, 1]."""
YAW_RATE_MAX: float = 1.0
"""rad/s; true yaw rate in [-YAW_RATE_MAX, YAW_RATE_MAX] maps to [-1, 1]."""
DV_MAX: float = 20.0
"""m/s; each relative-velocity component in [-DV_MAX, DV_MAX] maps to [-1, 1]."""

# --- "reference12" layout normalisation (II/shail-experiment.py:29-45) --------------------
REF_V_RANGE: tuple[float, float] = (0.0, 20.0)
REF_PSIDOT_RANGE: tuple[float, float] = (-0.1, 0.1)
REF_D_RANGE: tuple[float, float] = (0.0, 50.0)
REF_DV_RANGE: tuple[float, float] = (-20.0, 20.0)
REF_EPS: float = 1e-10
"""The reference's ``+ 1e-10`` in the denominator of ``(x - lo) / (hi - lo + eps)``."""
REF_MIN_CURVATURE_SPEED: float = 0.1
"""m/s; below this the B4 curvature option (``-yaw_rate / v``) reads 0."""

_SECTOR_IDS = np.arange(N_SECTORS)
_SECTOR_IDS_COL = _SECTOR_IDS[:, None]
_INNER_EDGES = SECTOR_EDGES[1:-1].copy()  # searchsorted(side="right") on these == digitize - 1, pi folded
_NO_VEHICLE = np.full(N_SECTORS, -1, np.int64)
# _sectors' block: one row per quantity (order below), one column per sector. The order lets
# each layout take a strided view: "shail" rows 1: (d, cos, sin, dv_fwd, dv_lat), reference12
# rows 1::3 (d, dv_fwd).
_B_BEARING, _B_DIST, _B_COS, _B_SIN, _B_DVF, _B_DVL = range(6)
_EMPTY_BLOCK = np.stack(
    [
        SECTOR_CENTRES,
        np.full(N_SECTORS, LIDAR_RANGE),
        np.cos(SECTOR_CENTRES),
        np.sin(SECTOR_CENTRES),
        np.zeros(N_SECTORS),
        np.zeros(N_SECTORS),
    ]
)
_INV_SPEED = 1.0 / SPEED_MAX
_INV_YAW = 1.0 / YAW_RATE_MAX
_INV_D = 1.0 / LIDAR_RANGE
_INV_DV = 1.0 / DV_MAX
_REF_V_SCALE = 1.0 / (REF_V_RANGE[1] - REF_V_RANGE[0] + REF_EPS)
_REF_PSI_SCALE = 1.0 / (REF_PSIDOT_RANGE[1] - REF_PSIDOT_RANGE[0] + REF_EPS)
_REF_D_SCALE = 1.0 / (REF_D_RANGE[1] - REF_D_RANGE[0] + REF_EPS)
_REF_DV_SCALE = 1.0 / (REF_DV_RANGE[1] - REF_DV_RANGE[0] + REF_EPS)
_REF_YAW_TO_PSIDOT = REF_PSIDOT_RANGE[1] / YAW_RATE_MAX
# per-row scale and clip bounds of the "shail" sector block (d, cos, sin, dv_fwd, dv_lat)
_SHAIL_SCALE = np.array([[_INV_D], [1.0], [1.0], [_INV_DV], [_INV_DV]])
_SHAIL_ROW_LOW = np.array([[0.0], [-1.0], [-1.0], [-1.0], [-1.0]])
_SHAIL_ROW_HIGH = np.ones((5, 1))
# reference12 sector block (d, dv_fwd): (x - lo) * scale
_REF_ROW_LOW = np.array([[REF_D_RANGE[0]], [REF_DV_RANGE[0]]])
_REF_ROW_SCALE = np.array([[_REF_D_SCALE], [_REF_DV_SCALE]])

for _a in (
    SECTOR_EDGES,
    SECTOR_CENTRES,
    _SECTOR_IDS,
    _INNER_EDGES,
    _NO_VEHICLE,
    _EMPTY_BLOCK,
    _SHAIL_SCALE,
    _SHAIL_ROW_LOW,
    _SHAIL_ROW_HIGH,
    _REF_ROW_LOW,
    _REF_ROW_SCALE,
):
    _a.setflags(write=False)
del _a


# --- sectors --------------------------------------------------------------------------------
def sector_index(bearing: np.ndarray | float) -> np.ndarray | np.integer:
    """Sector (0..4) of ego-frame bearings in [-pi, pi], as the reference assigns them.

    Equal to ``np.digitize(bearing, SECTOR_EDGES) - 1`` (left-closed bins, so exactly
    -36 degrees, ``SECTOR_EDGES[2]``, is sector 2) with +pi folded into sector 4. An array
    in gives an integer array of the same shape, a scalar gives a numpy integer.
    """
    return np.searchsorted(_INNER_EDGES, bearing, side="right")


def _sectors(snapshot: Snapshot) -> tuple[np.ndarray, np.ndarray]:
    """``(index, block)``: chosen vehicle per sector (-1 = empty) and a (6, 5) float64 block.

    Block rows are bearing, distance, cos(bearing), sin(bearing), dv_fwd, dv_lat (physical
    units, empty-sector defaults filled in), columns are sectors. Fresh arrays on every call.
    """
    if snapshot.xy.shape[0] == 0:
        return _NO_VEHICLE.copy(), _EMPTY_BLOCK.copy()
    h = snapshot.ego_heading
    c = math.cos(h)
    s = math.sin(h)
    # (x, y) @ [[c, -s], [s, c]] = (x c + y s, -x s + y c) = (forward, left) in the ego frame
    ego_frame = (snapshot.xy - snapshot.ego_xy) @ np.array(((c, -s), (s, c)))
    fwd = ego_frame[:, 0]
    left = ego_frame[:, 1]
    bearing = np.arctan2(left, fwd)
    dist = np.hypot(fwd, left)
    sector = np.searchsorted(_INNER_EDGES, bearing, side="right")
    masked = np.where(sector == _SECTOR_IDS_COL, dist, np.inf)  # (5, n)
    idx = masked.argmin(axis=1)  # an empty sector's row is all inf: idx 0, masked inf
    chosen = np.empty((6, N_SECTORS))
    chosen[_B_DIST] = masked[_SECTOR_IDS, idx]
    valid = chosen[_B_DIST] <= LIDAR_RANGE
    b = chosen[_B_BEARING]
    np.take(bearing, idx, out=b)
    np.cos(b, out=chosen[_B_COS])
    np.sin(b, out=chosen[_B_SIN])
    # the other vehicle's velocity in the ego frame is speed * (cos, sin)(heading - ego
    # heading); the ego's own is (ego_speed, 0)
    dh = snapshot.heading[idx] - h
    sp = snapshot.speed[idx]
    np.multiply(sp, np.cos(dh), out=chosen[_B_DVF])
    chosen[_B_DVF] -= snapshot.ego_speed
    np.multiply(sp, np.sin(dh), out=chosen[_B_DVL])
    return np.where(valid, idx, _NO_VEHICLE), np.where(valid, chosen, _EMPTY_BLOCK)


def sector_table(snapshot: Snapshot) -> dict[str, np.ndarray]:
    """Closest vehicle per sector, in physical units; the core of every layout.

    Returns a dict of five arrays of shape ``(5,)``, indexed by sector:

    - ``index`` (int64): position of the chosen vehicle in the snapshot's arrays, or -1 when
      the sector reads as empty (no vehicle, or the closest one beyond ``LIDAR_RANGE``);
    - ``distance``: centre-to-centre distance in m (``LIDAR_RANGE`` when empty);
    - ``bearing``: real bearing in rad in the ego frame, x forward, y left, in [-pi, pi]
      (the sector's centre angle when empty);
    - ``dv_fwd``, ``dv_lat``: (other - ego) velocity in m/s in the ego frame (0 when empty).

    Vectorised over vehicles: one (5, n) masked distance matrix and one ``argmin``.
    """
    index, block = _sectors(snapshot)
    return {
        "index": index,
        "distance": block[_B_DIST],
        "bearing": block[_B_BEARING],
        "dv_fwd": block[_B_DVF],
        "dv_lat": block[_B_DVL],
    }


# --- layouts --------------------------------------------------------------------------------
SHAIL_SIZE: int = 2 + 5 * N_SECTORS
"""Length of the ``"shail"`` observation (27)."""
SHAIL_LOW: np.ndarray = np.array([0.0, -1.0] + [0.0, -1.0, -1.0, -1.0, -1.0] * N_SECTORS, np.float32)
"""Lower bounds of the ``"shail"`` observation."""
SHAIL_HIGH: np.ndarray = np.ones(SHAIL_SIZE, np.float32)
"""Upper bounds of the ``"shail"`` observation."""
SHAIL_LOW.setflags(write=False)
SHAIL_HIGH.setflags(write=False)
REFERENCE12_SIZE: int = 2 + 2 * N_SECTORS
"""Length of the ``"reference12"`` observation (12)."""


def _clip(x: float, lo: float, hi: float) -> float:
    return lo if x < lo else (hi if x > hi else x)


def shail_observation(snapshot: Snapshot) -> np.ndarray:
    """The 27-number ``"shail"`` observation (float32), bugs B3/B4 fixed, clipped.

    ``[v_n, yaw_rate_n]`` + per sector ``[d_n, cos(bearing), sin(bearing), dv_fwd_n,
    dv_lat_n]``; see the module docstring for the ranges.
    """
    _, block = _sectors(snapshot)
    out = np.empty(SHAIL_SIZE, np.float32)
    out[0] = _clip(snapshot.ego_speed * _INV_SPEED, 0.0, 1.0)
    out[1] = _clip(snapshot.ego_yaw_rate * _INV_YAW, -1.0, 1.0)
    feats = block[_B_DIST:] * _SHAIL_SCALE  # rows d, cos, sin, dv_fwd, dv_lat
    np.minimum(feats, _SHAIL_ROW_HIGH, out=feats)
    np.maximum(feats, _SHAIL_ROW_LOW, out=feats)
    out[2:].reshape(N_SECTORS, 5)[...] = feats.T
    return out


def reference12_observation(
    snapshot: Snapshot, *, reference_curvature: bool = False, clip: bool = False
) -> np.ndarray:
    """The reference policy/value input: ``[v_n, psidot_n]`` + per sector ``[d_n, dvfwd_n]``.

    Normalised as ``(x - lo) / (hi - lo + 1e-10)`` with the reference ranges. ``psidot`` is
    the true yaw rate mapped onto [-0.1, 0.1] (``yaw_rate * 0.1 / YAW_RATE_MAX``) by default;
    ``reference_curvature=True`` reproduces bug B4 (``-yaw_rate / v`` for v > 0.1 m/s, else
    0). Not clipped unless ``clip=True`` (then clipped to [0, 1]); the reference does not clip.
    """
    _, block = _sectors(snapshot)
    v = snapshot.ego_speed
    if reference_curvature:
        psidot = -snapshot.ego_yaw_rate / v if v > REF_MIN_CURVATURE_SPEED else 0.0
    else:
        psidot = snapshot.ego_yaw_rate * _REF_YAW_TO_PSIDOT
    out = np.empty(REFERENCE12_SIZE, np.float32)
    out[0] = (v - REF_V_RANGE[0]) * _REF_V_SCALE
    out[1] = (psidot - REF_PSIDOT_RANGE[0]) * _REF_PSI_SCALE
    feats = block[_B_DIST :: _B_DVF - _B_DIST] - _REF_ROW_LOW  # rows d, dv_fwd
    feats *= _REF_ROW_SCALE
    out[2:].reshape(N_SECTORS, 2)[...] = feats.T
    if clip:
        np.clip(out, 0.0, 1.0, out=out)
    return out


# --- registry -------------------------------------------------------------------------------
@dataclass(frozen=True, eq=False)
class ObservationSpec:
    """A named observation layout: ``fn(snapshot)`` returns float32 of shape ``(size,)``.

    ``low``/``high`` are float32 ``(size,)`` bounds that contain every value ``fn`` produces
    (``+-inf`` where a layout is unbounded); they are stored read-only.
    """

    name: str
    size: int
    low: np.ndarray
    high: np.ndarray
    fn: Callable[[Snapshot], np.ndarray]
    description: str = ""

    def __post_init__(self) -> None:
        if not isinstance(self.name, str) or not self.name:
            raise ConfigError(f"observation name must be a non-empty string, got {self.name!r}")
        if not isinstance(self.size, int) or self.size <= 0:
            raise ConfigError(f"observation {self.name!r}: size must be a positive int, got {self.size!r}")
        if not callable(self.fn):
            raise ConfigError(f"observation {self.name!r}: fn must be callable, got {self.fn!r}")
        for attr in ("low", "high"):
            arr = np.array(getattr(self, attr), dtype=np.float32)
            if arr.shape != (self.size,):
                raise ConfigError(
                    f"observation {self.name!r}: {attr} has shape {arr.shape}, expected ({self.size},)"
                )
            arr.setflags(write=False)
            object.__setattr__(self, attr, arr)
        if np.any(self.low > self.high):
            bad = int(np.argmax(self.low > self.high))
            raise ConfigError(f"observation {self.name!r}: low > high at entry {bad}")

    def space(self) -> gymnasium.spaces.Box:
        """The matching ``gymnasium.spaces.Box`` (float32)."""
        from gymnasium.spaces import Box

        return Box(low=self.low, high=self.high, shape=(self.size,), dtype=np.float32)


OBSERVATIONS: dict[str, ObservationSpec] = {}
"""Every known observation layout by name; add to it with :func:`register_observation`."""


def register_observation(spec: ObservationSpec) -> ObservationSpec:
    """Add ``spec`` to :data:`OBSERVATIONS`; a name already registered is a ConfigError."""
    if not isinstance(spec, ObservationSpec):
        raise ConfigError(f"register_observation expects an ObservationSpec, got {type(spec).__name__}")
    if spec.name in OBSERVATIONS:
        raise ConfigError(f"observation {spec.name!r} is already registered; pick another name")
    OBSERVATIONS[spec.name] = spec
    return spec


def get_observation(name: str) -> ObservationSpec:
    """The registered spec called ``name``; an unknown name is a one-line ConfigError."""
    try:
        return OBSERVATIONS[name]
    except (KeyError, TypeError):
        known = ", ".join(sorted(OBSERVATIONS))
        raise ConfigError(f"unknown observation {name!r}; known observations: {known}") from None


def _reference12_bounds(clip: bool) -> tuple[np.ndarray, np.ndarray]:
    if clip:
        return np.zeros(REFERENCE12_SIZE, np.float32), np.ones(REFERENCE12_SIZE, np.float32)
    inf = np.inf
    low = np.array([0.0, -inf] + [0.0, -inf] * N_SECTORS, np.float32)
    high = np.array([inf, inf] + [1.0, inf] * N_SECTORS, np.float32)
    return low, high


def _reference12_fn(reference_curvature: bool, clip: bool) -> Callable[[Snapshot], np.ndarray]:
    def fn(snapshot: Snapshot) -> np.ndarray:
        return reference12_observation(snapshot, reference_curvature=reference_curvature, clip=clip)

    fn.__name__ = f"reference12_observation_curv{int(reference_curvature)}_clip{int(clip)}"
    fn.__doc__ = (
        f"reference12_observation(snapshot, reference_curvature={reference_curvature}, clip={clip})"
    )
    return fn


# --- compiled fast path ------------------------------------------------------------------------
_CENTRE_COS = np.cos(SECTOR_CENTRES)
_CENTRE_SIN = np.sin(SECTOR_CENTRES)
#: the constants of :func:`~shail_sumo.features.kernels.shail_sectors` (its ``consts``)
SHAIL_CONSTS = np.concatenate([_INNER_EDGES, _CENTRE_COS, _CENTRE_SIN,
                                 [LIDAR_RANGE, _INV_SPEED, _INV_YAW, _INV_D, _INV_DV]]).astype(np.float64)


def shail_observation_fast(snapshot: Snapshot) -> np.ndarray:
    """:func:`shail_observation` computed in one compiled loop
    (:func:`shail_sumo.features.kernels.shail_sectors`); identical results (tested), several
    times faster for the 5-20 vehicles of an INTERACTION scene."""
    out = np.empty(SHAIL_SIZE, np.float32)
    xy = snapshot.xy
    shail_sectors(float(snapshot.ego_xy[0]), float(snapshot.ego_xy[1]), float(snapshot.ego_heading),
                  float(snapshot.ego_speed), float(snapshot.ego_yaw_rate),
                  xy if xy.dtype == np.float64 else xy.astype(np.float64),
                  np.asarray(snapshot.heading, np.float64), np.asarray(snapshot.speed, np.float64),
                  SHAIL_CONSTS, out)
    return out


def _register_builtins() -> None:
    register_observation(
        ObservationSpec(
            name="shail",
            size=SHAIL_SIZE,
            low=SHAIL_LOW,
            high=SHAIL_HIGH,
            fn=shail_observation_fast,  # the same values as shail_observation, compiled
            description=(
                "[v_n, yaw_rate_n] + 5 sectors x [d_n, cos, sin, dv_fwd_n, dv_lat_n]; "
                "real bearing (B3 fixed), true yaw rate (B4 fixed), clipped"
            ),
        )
    )
    variants: list[tuple[str, bool, bool, str]] = [
        ("reference12", False, False, "true yaw rate scaled into the reference range, unclipped"),
        ("reference12_curvature", True, False, "psidot = -curvature (B4 reproduced), unclipped: exact reference"),
        ("reference12_clipped", False, True, "true yaw rate scaled into the reference range, clipped to [0, 1]"),
    ]
    for name, curvature, clip, what in variants:
        low, high = _reference12_bounds(clip)
        register_observation(
            ObservationSpec(
                name=name,
                size=REFERENCE12_SIZE,
                low=low,
                high=high,
                fn=_reference12_fn(curvature, clip),
                description=f"reference policy/value input [v_n, psidot_n] + 5 x [d_n, dvfwd_n]; {what}",
            )
        )


_register_builtins()
