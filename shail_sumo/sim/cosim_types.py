"""The co-simulation's data classes (:mod:`shail_sumo.sim.cosim` imports them back): its configuration
(:class:`CoSimConfig`), what one step produced (:class:`StepResult`) and the state of one vehicle handed
over to SUMO's car following (:class:`_Reactive`)."""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from shail_sumo.errors import ConfigError
from shail_sumo.features.safety import CollisionReport
from shail_sumo.features.snapshot import Snapshot
from shail_sumo.sim.path import RecordedPath


#: the CLI's ``--traffic`` modes as :class:`CoSimConfig` fields
TRAFFIC_MODES: dict[str, dict[str, bool]] = {
    "replay": {"reactive": False, "sumo_traffic": False},
    "reactive": {"reactive": True, "sumo_traffic": False},
    "sumo": {"reactive": False, "sumo_traffic": True},
}


@dataclass(frozen=True)
class CoSimConfig:
    """How the co-simulation behaves."""

    reactive: bool = True
    horizon_s: float = 2.0  # handover look-ahead
    check_every: int = 4  # steps between handover checks
    lookahead_m: float = 40.0  # path look-ahead of handed-over vehicles
    #: moveToXY's limit (m) on the distance from a recorded front bumper to the nearest lane of the
    #: vehicle's route; farther is an error (the track does not belong to its route)
    match_threshold: float = 100.0
    #: SUMO's --lateral-resolution (m): the sublane model, which keeps every placed vehicle on a lane
    #: of its route at its exact recorded position (see :data:`shail_sumo.sim.cosim.KEEP_ROUTE`); below
    #: every vehicle's width. Not with ``sumo_traffic`` (SUMO's drivers then keep to their lanes)
    lateral_resolution: float = 1.0
    leader_decel: float = 2.5  # assumed leader max deceleration for getFollowSpeed
    stop_decel: float = 8.0  # m/s^2 a handed-over vehicle may brake with to avoid a collision
    #: a handed-over vehicle goes before another vehicle that will occupy a point of its path only if
    #: it has the right of way there (its next link is not minor) and, accelerating with
    #: ``pass_accel`` (m/s^2; 0: at its current speed), it is past that point ``pass_slack_s`` before
    #: the other
    pass_accel: float = 0.0
    pass_slack_s: float = 0.5
    fcd_file: Path | None = None  # write SUMO's FCD output here (export mode)
    fcd_geo: bool = False
    sumo_collisions: bool = False  # SUMO's own collision check (a cross-check; costs time)
    #: "path": the ego follows its recorded path with the commanded acceleration; "sumo": the ego is
    #: handed to SUMO (its vType's IDM car following and SUMO's junction logic along its route)
    ego_driver: str = "path"
    sumo_driver_v0: float = 8.94  # desired speed of the SUMO-driven ego (the paper's IDM v0)
    #: SUMO drives every other vehicle (``--traffic sumo``; needs ``reactive=False``): it enters where
    #: and when it is first recorded in the episode, at its recorded speed, on its matched route, and
    #: from the next step on SUMO's car following, junction right of way and lane changes move it
    sumo_traffic: bool = False
    #: with ``sumo_traffic``: F times the recorded demand (``--traffic-scale``): (F - 1) times as many
    #: extra vehicles, each copying a recorded vehicle's route, entry place and speed at another's
    #: entry time, drawn once per recording with ``traffic_seed``
    traffic_scale: float = 1.0
    traffic_seed: int = 0

    @property
    def traffic(self) -> str:
        """The traffic mode: ``"replay"``, ``"reactive"`` or ``"sumo"`` (:data:`TRAFFIC_MODES`)."""
        return "sumo" if self.sumo_traffic else ("reactive" if self.reactive else "replay")

    def __post_init__(self) -> None:
        if self.ego_driver not in ("path", "sumo"):
            raise ConfigError(f"ego_driver={self.ego_driver!r}: use 'path' or 'sumo'")
        if not self.traffic_scale >= 1.0 or (self.traffic_scale != 1.0 and not self.sumo_traffic):
            raise ConfigError(f"CoSimConfig traffic_scale={self.traffic_scale}: give a factor >= 1 of the recorded "
                              "demand, with sumo_traffic=True (--traffic sumo --traffic-scale 2)")
        if self.sumo_traffic and self.reactive:
            raise ConfigError("CoSimConfig sumo_traffic=True with reactive=True: SUMO-driven traffic replaces the "
                              "reactive replay; pass reactive=False (or CoSimConfig(**TRAFFIC_MODES['sumo']))")
        if self.horizon_s <= 0 or self.check_every < 1 or self.lookahead_m <= 0 or self.match_threshold <= 0:
            raise ConfigError("CoSimConfig horizon_s, check_every, lookahead_m and match_threshold must be > 0")
        if self.pass_accel < 0 or self.pass_slack_s < 0:
            raise ConfigError(f"CoSimConfig pass_accel={self.pass_accel} and pass_slack_s={self.pass_slack_s} "
                              "must be >= 0")
        if not 0.0 < self.lateral_resolution <= 1.5:
            raise ConfigError(f"CoSimConfig lateral_resolution={self.lateral_resolution}: use a value in (0, 1.5] m "
                              "(below every vehicle's width, so that SUMO keeps placed vehicles on their lane)")


@dataclass
class _Reactive:
    k: int  # track index
    path: RecordedPath
    s: float
    v: float
    a: float = 0.0
    vid: str = ""
    length: float = 0.0
    width: float = 0.0
    min_gap: float = 2.5  # the vType's minGap (IDM's s0)
    track_id: int = 0
    pose: tuple[float, float, float] = (0.0, 0.0, 0.0)  # path.pose(s), kept with s
    row: tuple[float, ...] = ()  # (*pose, v, length, width): its row of the snapshot's table

    def __post_init__(self) -> None:
        self.row = (*self.pose, self.v, self.length, self.width)

    def move(self, s: float, v: float, a: float, pose: tuple[float, float, float] | None = None) -> None:
        """To arc length ``s`` with speed ``v`` and acceleration ``a``; ``pose``: ``path.pose(s)``
        when the caller has it."""
        self.s, self.v, self.a = s, v, a
        self.pose = pose = self.path.pose(s) if pose is None else pose
        self.row = (*pose, v, self.length, self.width)


@dataclass(frozen=True, eq=False)
class StepResult:
    """What one step produced."""

    snapshot: Snapshot
    collision: CollisionReport
    reached_end: bool  # the ego passed the end of its recorded path
    handovers: int  # vehicles handed over to SUMO car following this step
    reactive_ids: tuple[int, ...] = field(default=())
    #: the snapshot's ``"shail"`` observation, when the simulation computes it with the scene
    #: (``CoSimulation.shail_observation``); else None
    observation: np.ndarray | None = None
    #: pairs of two non-ego vehicles that overlap at this frame while the recording has the same
    #: two apart (or one of them absent), as track ids: the collisions the simulation induced
    induced_pairs: tuple[tuple[int, int], ...] = field(default=())

    @classmethod
    def of_step(cls, snapshot: Snapshot, collision: CollisionReport, reached_end: bool, handovers: int,
                reactive_ids: tuple[int, ...], observation: np.ndarray | None,
                induced_pairs: tuple[tuple[int, int], ...] = ()) -> "StepResult":
        """The keyword constructor's result without the frozen ``__init__``'s per-field
        ``object.__setattr__`` (one per step; see :meth:`Snapshot.of_arrays`)."""
        res = object.__new__(cls)
        res.__dict__.update(snapshot=snapshot, collision=collision, reached_end=reached_end, handovers=handovers,
                            reactive_ids=reactive_ids, observation=observation, induced_pairs=induced_pairs)
        return res
