"""Targets and constants of the fidelity benchmark (``benchmarks/fidelity.py``)."""

from __future__ import annotations

from pathlib import Path

# --------------------------------------------------------------------------------------------------
# Targets and constants
# --------------------------------------------------------------------------------------------------

#: Minimum share of connected routes (of all vehicle tracks in the CSV), per scene; others use DEFAULT.
CONNECTIVITY_TARGETS: dict[str, float] = {
    "DR_USA_Roundabout_FT": 0.99,
    "DR_USA_Roundabout_EP": 0.98,
    "DR_USA_Intersection_EP0": 0.98,
    "DR_USA_Intersection_MA": 0.98,
}
DEFAULT_CONNECTIVITY_TARGET: float = 0.98
#: Minimum share of recorded points inside their route's lanes.
POINTS_IN_LANES_TARGET: float = 0.99
#: Maximum median relative route length error.
LENGTH_ERROR_MEDIAN_TARGET: float = 0.05
#: Maximum conversion wall time (s) on one core, for the scene it is stated for (FT with 5 recordings).
CONVERSION_TIME_TARGETS: dict[str, float] = {"DR_USA_Roundabout_FT": 10.0}

#: Number of ``type=regulatory_element, subtype=right_of_way`` relations in the shared maps.
EXPECTED_RIGHT_OF_WAY_COUNTS: dict[str, int] = {
    "DR_USA_Roundabout_FT": 7,
    "DR_USA_Roundabout_EP": 4,
    "DR_USA_Intersection_EP0": 2,
    "DR_USA_Intersection_MA": 1,
}

#: A point is inside a lane when its distance to the lane's centre line is <= width / 2 + this margin.
LANE_MARGIN_M: float = 0.5
#: Maximum 90th percentile of the relative route length error.
LENGTH_ERROR_P90_TARGET: float = 0.10
#: A route is "longer" when along-lane length / recorded length - 1 exceeds this; target: no such route.
ROUTE_LONGER_LIMIT: float = 0.30
#: Minimum share of the recorded points inside some lanelet of the map that lie within their route's lanes.
POINTS_ON_MAP_TARGET: float = 0.99
#: A lane's length may differ from its shape's length by max(this, LANE_LENGTH_TOLERANCE_REL * shape).
LANE_LENGTH_TOLERANCE_M: float = 0.5
LANE_LENGTH_TOLERANCE_REL: float = 0.05
#: An internal lane may leave the union of its junction's lanelet polygons by at most this (m) ...
INTERNAL_TOLERANCE_M: float = 1.0
#: ... checked at points this far apart (m) along its shape.
INTERNAL_STEP_M: float = 0.5
#: Worst lanes kept in the report (lane length check).
WORST_LANES_KEPT: int = 5
#: Tracks whose recorded path is shorter than this are left out of the length metric (parked cars:
#: the ratio of two near-zero lengths says nothing).
MIN_PATH_LENGTH_M: float = 5.0
#: Half width of the informative, width-independent variant of the points metric (a 3.5 m lane).
FIXED_HALF_WIDTH_M: float = 1.75
#: The monotone projection of the length metric uses at most this many points per track.
MAX_PROJECTION_POINTS: int = 400
#: ``agent_type`` values that are vehicles (pedestrian / bicycle tracks are not routed).
VEHICLE_AGENT_TYPES: frozenset[str] = frozenset({"car", "truck"})

#: SUMO link states that yield (minor ``m``, stop ``s``, all-way stop ``w``, traffic light off and
#: blinking ``o``). ``=`` (equal / right-before-left) and ``Z`` (zipper) do not make one stream yield to
#: the other, so they do not count as minor here.
MINOR_LINK_STATES: frozenset[str] = frozenset({"m", "s", "w", "o"})
#: SUMO link states of a prioritised stream.
MAJOR_LINK_STATES: frozenset[str] = frozenset({"M"})

#: Scenes and recordings measured by ``--all`` when their CSVs are present.
ALL_SCENES: dict[str, list[int]] = {
    "DR_USA_Roundabout_FT": [0, 1, 2, 3, 4],
    "DR_USA_Roundabout_EP": [0, 1, 2, 3, 4],
    "DR_USA_Intersection_EP0": [0],
    "DR_USA_Intersection_MA": [0],
}

_REPO_ROOT = Path(__file__).resolve().parents[1]
_INTERNAL_CHAIN_MAX = 16  # guard against malformed via chains


class BenchmarkError(Exception):
    """The benchmark cannot measure (missing input file, inconsistent reference data)."""

