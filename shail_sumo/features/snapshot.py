"""Frozen per-step records of the scene: what observation, safety and metric functions read.

Everything here is plain numpy; nothing imports libsumo. Positions are vehicle *centres* in the
dataset's metric frame, headings in radians counter-clockwise from +x, speeds in m/s.
"""

from __future__ import annotations

import functools
from dataclasses import dataclass, field

import numpy as np


@dataclass(frozen=True, eq=False)
class Snapshot:
    """The ego and every other vehicle present at one time step.

    ``ids``/``xy``/``heading``/``speed``/``length``/``width``/``reactive`` describe the *other*
    vehicles (n of them, any order); the ego is described separately and never among them.
    """

    t: float
    ego_id: int
    ego_xy: np.ndarray  # (2,)
    ego_heading: float
    ego_speed: float
    ego_yaw_rate: float  # rad/s, d(heading)/dt
    ego_accel: float  # m/s^2 along the path
    ego_length: float
    ego_width: float
    ids: np.ndarray = field(default_factory=lambda: np.zeros(0, np.int64))  # (n,)
    xy: np.ndarray = field(default_factory=lambda: np.zeros((0, 2)))  # (n, 2)
    heading: np.ndarray = field(default_factory=lambda: np.zeros(0))  # (n,)
    speed: np.ndarray = field(default_factory=lambda: np.zeros(0))  # (n,)
    length: np.ndarray = field(default_factory=lambda: np.zeros(0))  # (n,)
    width: np.ndarray = field(default_factory=lambda: np.zeros(0))  # (n,)
    reactive: np.ndarray = field(default_factory=lambda: np.zeros(0, bool))  # (n,) handed over to SUMO

    @classmethod
    def of_arrays(cls, t: float, ego_id: int, ego_xy: np.ndarray, ego_heading: float, ego_speed: float,
                  ego_yaw_rate: float, ego_accel: float, ego_length: float, ego_width: float, ids: np.ndarray,
                  table: np.ndarray, n_reactive: int) -> "Snapshot":
        """The snapshot whose others are the rows of ``table`` (n, 6: x, y, heading, speed, length,
        width; the columns become views), the last ``n_reactive`` of them handed over, built without
        the dataclass ``__init__`` (a simulator makes one per step, and the frozen ``__init__``'s
        per-field ``object.__setattr__`` would be most of the cost). The column views and the mask are
        made on first use (a step's consumer often reads none of them). Same fields, same values as
        the keyword constructor with ``reactive=trailing_mask(n, n_reactive)``."""
        snap = object.__new__(cls)
        snap.__dict__.update(
            t=t, ego_id=ego_id, ego_xy=ego_xy, ego_heading=ego_heading, ego_speed=ego_speed,
            ego_yaw_rate=ego_yaw_rate, ego_accel=ego_accel, ego_length=ego_length, ego_width=ego_width, ids=ids,
            _table=table, _n_reactive=n_reactive,
        )
        return snap

    def __getattr__(self, name: str):
        """The fields :meth:`of_arrays` leaves to first use (only called when ``name`` is missing)."""
        d = self.__dict__
        table = d.get("_table")
        if table is None or name not in _COLUMNS:
            raise AttributeError(f"{type(self).__name__!r} object has no attribute {name!r}")
        if name == "reactive":
            value = trailing_mask(len(table), d["_n_reactive"])
        else:
            value = table[:, _COLUMNS[name]]
        d[name] = value  # a cache of a view: the record stays frozen to its users
        return value

    @property
    def table(self) -> np.ndarray:
        """(n, 6) the others' x, y, heading, speed, length, width (the array :meth:`of_arrays` got)."""
        t = self.__dict__.get("_table")
        if t is None:
            t = np.column_stack([self.xy, self.heading, self.speed, self.length, self.width]).astype(np.float64)
        return t

    @property
    def n(self) -> int:
        return len(self.ids)

    @property
    def velocity(self) -> np.ndarray:
        """(n, 2) velocity vectors of the other vehicles (speed along heading)."""
        return self.speed[:, None] * np.column_stack([np.cos(self.heading), np.sin(self.heading)])

    @property
    def ego_velocity(self) -> np.ndarray:
        return self.ego_speed * np.array([np.cos(self.ego_heading), np.sin(self.ego_heading)])


_COLUMNS = {"xy": slice(0, 2), "heading": 2, "speed": 3, "length": 4, "width": 5, "reactive": None}


@functools.lru_cache(maxsize=4096)
def trailing_mask(n: int, m: int) -> np.ndarray:
    """Read-only (n,) mask, true on the last m rows (a snapshot's handed-over vehicles), shared."""
    mask = np.zeros(n, bool)
    mask[n - m:] = True
    mask.flags.writeable = False
    return mask
