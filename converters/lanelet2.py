"""Read INTERACTION Lanelet2 ``.osm`` maps into frozen records in local metres.

Nodes are projected exactly as the dataset does: UTM (WGS84) in the zone of the origin, minus the
origin's own projection (Lanelet2's ``UtmProjector(Origin(lat0, lon0))``). Lanelets keep their left
and right bounds oriented along the driving direction (reversed bounds are flipped, as Lanelet2's
``inverted`` handling does), regulatory elements keep their members by role.
"""

from __future__ import annotations

import math
import os
from collections import Counter
from dataclasses import dataclass, field
from pathlib import Path
from typing import Mapping

import numpy as np
from lxml import etree

from converters.errors import MapError

#: Lanelet subtypes that carry motor vehicles; every other lanelet is skipped and counted.
VEHICLE_SUBTYPES = frozenset({"road", "highway", "play_street", "emergency_lane", "bus_lane", ""})
#: Way types of lane-change-permitting boundaries (Lanelet2: dashed lines allow crossing).
DASHED_SUBTYPES = frozenset({"dashed", "dashed_solid", "solid_dashed"})


@dataclass(frozen=True)
class Origin:
    """Geographic origin of the map's local frame (INTERACTION uses lat 0, lon 0)."""

    lat: float = 0.0
    lon: float = 0.0

    def __post_init__(self) -> None:
        if not (-80.0 <= self.lat <= 84.0) or not (-180.0 <= self.lon <= 180.0):
            raise MapError(
                f"origin lat={self.lat}, lon={self.lon} is outside UTM coverage; "
                "use a latitude in [-80, 84] and a longitude in [-180, 180]"
            )


class Projector:
    """Lat/lon -> local metres: UTM in the origin's zone minus the origin's own UTM coordinates."""

    def __init__(self, origin: Origin = Origin()) -> None:
        from pyproj import Transformer

        zone = int(math.floor((origin.lon + 180.0) / 6.0)) % 60 + 1
        epsg = (32600 if origin.lat >= 0 else 32700) + zone
        self.origin = origin
        self.zone = zone
        self._fwd = Transformer.from_crs("EPSG:4326", f"EPSG:{epsg}", always_xy=True)
        self._inv = Transformer.from_crs(f"EPSG:{epsg}", "EPSG:4326", always_xy=True)
        self._e0, self._n0 = self._fwd.transform(origin.lon, origin.lat)

    def forward(self, lat: np.ndarray, lon: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Project arrays of lat/lon (degrees) to local x, y (metres)."""
        e, n = self._fwd.transform(np.asarray(lon, float), np.asarray(lat, float))
        return np.asarray(e) - self._e0, np.asarray(n) - self._n0

    def inverse(self, x: np.ndarray, y: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Local x, y (metres) back to lat, lon (degrees)."""
        lon, lat = self._inv.transform(np.asarray(x, float) + self._e0, np.asarray(y, float) + self._n0)
        return np.asarray(lat), np.asarray(lon)


@dataclass(frozen=True)
class Way:
    """A linestring: ordered node ids, their local coordinates (n, 2), and its tags."""

    id: int
    nodes: tuple[int, ...]
    xy: np.ndarray = field(repr=False)
    type: str
    subtype: str

    @property
    def dashed(self) -> bool:
        return self.subtype in DASHED_SUBTYPES

    @property
    def virtual(self) -> bool:
        return self.type == "virtual"


@dataclass(frozen=True)
class Lanelet:
    """A vehicle lanelet with bounds oriented along the driving direction."""

    id: int
    left: Way
    right: Way
    subtype: str
    one_way: bool
    speed_limit: float | None  # m/s, from a speed_limit regulatory element or tag
    regulatory_elements: tuple[int, ...]

    @property
    def start_nodes(self) -> tuple[int, int]:
        """The start cross-section's node ids, as an order-free key (smaller id first)."""
        a, b = self.left.nodes[0], self.right.nodes[0]
        return (a, b) if a <= b else (b, a)

    @property
    def end_nodes(self) -> tuple[int, int]:
        """The end cross-section's node ids, as an order-free key (smaller id first)."""
        a, b = self.left.nodes[-1], self.right.nodes[-1]
        return (a, b) if a <= b else (b, a)


@dataclass(frozen=True)
class RightOfWay:
    """A ``right_of_way`` regulatory element: ``yield_`` lanelets give way to ``priority`` ones."""

    id: int
    priority: tuple[int, ...]
    yield_: tuple[int, ...]
    ref_lines: tuple[int, ...]


@dataclass(frozen=True)
class AllWayStop:
    """An ``all_way_stop`` regulatory element: every vehicle on one of its ``lanelets`` (its
    ``yield`` members, the approaches with a stop line) stops, then goes in the order of arrival."""

    id: int
    lanelets: tuple[int, ...]


@dataclass(frozen=True)
class LaneletMap:
    """Everything the converter needs from a Lanelet2 map."""

    path: Path
    origin: Origin
    node_xy: Mapping[int, tuple[float, float]] = field(repr=False)
    ways: Mapping[int, Way] = field(repr=False)
    lanelets: Mapping[int, Lanelet] = field(repr=False)
    right_of_way: tuple[RightOfWay, ...]
    traffic_signs: Mapping[int, str]  # regulatory element id -> subtype (speed_limit, all_way_stop, ...)
    skipped: Mapping[str, int]  # what was skipped and why, counted
    #: defects of regulatory elements that cost a member or an element, not the map (one line each)
    warnings: tuple[str, ...] = ()
    all_way_stops: tuple[AllWayStop, ...] = ()

    def counts(self) -> dict[str, int]:
        return {
            "nodes": len(self.node_xy),
            "ways": len(self.ways),
            "lanelets": len(self.lanelets),
            "right_of_way": len(self.right_of_way),
            "other_regulatory_elements": len(self.traffic_signs),
        }


def _tags(elem: etree._Element) -> dict[str, str]:
    return {t.get("k"): t.get("v") for t in elem.iterfind("tag")}


def _parse_speed(text: str) -> float | None:
    """'25mph' / '50' / '50 km/h' -> m/s; None when unparseable."""
    s = text.strip().lower().replace(" ", "")
    factor = 1.0 / 3.6
    for unit, f in (("mph", 0.44704), ("km/h", 1 / 3.6), ("kmh", 1 / 3.6), ("mps", 1.0), ("m/s", 1.0)):
        if s.endswith(unit):
            s, factor = s[: -len(unit)], f
            break
    try:
        return float(s) * factor
    except ValueError:
        return None


def read_lanelet_map(path: str | os.PathLike[str], origin: Origin = Origin(), strict: bool = False) -> LaneletMap:
    """Parse a Lanelet2 OSM file; raise :class:`MapError` (one line: what, where, fix) on a map that
    cannot be converted (not XML, no lanelets, a bound that names a missing way or node).

    A defect of a regulatory element (a member that is not a lanelet of the map where a lanelet
    belongs, a member role the element does not have, a lanelet naming a missing element) costs that
    member, and the element when it is left without priority or yield lanelets, as Lanelet2's own
    loader keeps going: each one is a line of :attr:`LaneletMap.warnings`. ``strict``: a
    :class:`MapError` instead. A member in a role Lanelet2 does not define
    is ignored with a warning either way."""
    p = Path(path)
    if not p.is_file():
        raise MapError(f"{p}: map file not found; pass an existing Lanelet2 .osm file")
    try:
        root = etree.parse(str(p), etree.XMLParser(resolve_entities=False, huge_tree=True)).getroot()
    except etree.XMLSyntaxError as exc:
        raise MapError(f"{p}:{exc.lineno}: not well-formed XML ({exc.msg}); pass a Lanelet2 .osm file") from exc
    if root.tag != "osm":
        raise MapError(f"{p}: root element is <{root.tag}>, not <osm>; pass a Lanelet2 .osm file")

    node_ids: list[int] = []
    lats: list[float] = []
    lons: list[float] = []
    for n in root.iterfind("node"):
        try:
            node_ids.append(int(n.get("id")))
            lats.append(float(n.get("lat")))
            lons.append(float(n.get("lon")))
        except (TypeError, ValueError) as exc:
            raise MapError(
                f"{p}:{n.sourceline}: node needs integer id and numeric lat/lon; fix the node"
            ) from exc
    if not node_ids:
        raise MapError(f"{p}: no <node> elements; this is not a Lanelet2 map")
    lat_a, lon_a = np.asarray(lats), np.asarray(lons)
    if not (np.all(np.isfinite(lat_a)) and np.all(np.isfinite(lon_a))):
        raise MapError(f"{p}: a node has a non-finite lat/lon; fix the node coordinates")
    xs, ys = Projector(origin).forward(lat_a, lon_a)
    node_xy = {nid: (float(x), float(y)) for nid, x, y in zip(node_ids, xs, ys)}

    ways: dict[int, Way] = {}
    for w in root.iterfind("way"):
        wid = int(w.get("id"))
        refs = tuple(int(nd.get("ref")) for nd in w.iterfind("nd"))
        for r in refs:
            if r not in node_xy:
                raise MapError(f"{p}:{w.sourceline}: way {wid} references missing node {r}; fix the map")
        tags = _tags(w)
        xy = np.array([node_xy[r] for r in refs], dtype=float).reshape(-1, 2)
        ways[wid] = Way(wid, refs, xy, tags.get("type", ""), tags.get("subtype", ""))

    skipped: Counter[str] = Counter()
    raw_lanelets: list[tuple[etree._Element, dict[str, str]]] = []
    reg_elems: dict[int, tuple[etree._Element, dict[str, str]]] = {}
    for r in root.iterfind("relation"):
        tags = _tags(r)
        kind = tags.get("type", "")
        if kind == "lanelet":
            raw_lanelets.append((r, tags))
        elif kind == "regulatory_element":
            reg_elems[int(r.get("id"))] = (r, tags)
        elif kind == "multipolygon":
            skipped["area"] += 1
        else:
            skipped[f"relation type {kind or '(none)'}"] += 1
    if not raw_lanelets:
        raise MapError(f"{p}: no lanelet relations (type=lanelet); this is not a Lanelet2 map")

    speed_of_reg: dict[int, float] = {}
    traffic_signs: dict[int, str] = {}
    rows: list[RightOfWay] = []
    stops: list[tuple[int, tuple[int, ...]]] = []
    warnings: list[str] = []
    lanelet_ids = {int(r.get("id")) for r, _ in raw_lanelets}

    def defect(line: int | None, msg: str, fix: str) -> None:
        if strict:
            raise MapError(f"{p}:{line}: {msg}; {fix}")
        warnings.append(f"{p.name}:{line}: {msg}")

    for rid, (r, tags) in reg_elems.items():
        sub = tags.get("subtype", "")
        if sub == "right_of_way":
            members: dict[str, list[int]] = {"right_of_way": [], "yield": [], "ref_line": []}
            dropped = 0
            for m in r.iterfind("member"):
                role, ref, kind = m.get("role"), int(m.get("ref")), m.get("type", "relation")
                if role in ("right_of_way", "yield"):
                    if kind != "relation" or ref not in lanelet_ids:
                        what = f"{kind} {ref}" if kind != "relation" else f"missing lanelet {ref}"
                        defect(m.sourceline, f"right_of_way element {rid} names {what} as {role!r}",
                               "fix or remove the member")
                        dropped += 1
                        continue
                    members[role].append(ref)
                elif role == "ref_line":
                    members[role].append(ref)
                elif role not in ("refers", "cancels", "cancel_line"):  # Lanelet2's other roles: not used here
                    warnings.append(f"{p.name}:{m.sourceline}: right_of_way element {rid} has a member in role "
                                    f"{role!r}, which Lanelet2 does not define; member ignored")
            if dropped and not (members["right_of_way"] and members["yield"]):
                warnings.append(f"{p.name}:{r.sourceline}: right_of_way element {rid} dropped: no "
                                f"{'priority' if not members['right_of_way'] else 'yield'} lanelet left")
                continue
            rows.append(RightOfWay(rid, tuple(members["right_of_way"]), tuple(members["yield"]),
                                   tuple(members["ref_line"])))
        else:
            traffic_signs[rid] = sub
            if sub == "all_way_stop":
                stops.append((rid, tuple(int(m.get("ref")) for m in r.iterfind("member")
                                         if m.get("role") == "yield" and m.get("type", "relation") == "relation")))
            if sub == "speed_limit":
                v = _parse_speed(tags.get("sign_type", ""))
                if v is not None:
                    speed_of_reg[rid] = v

    lanelets: dict[int, Lanelet] = {}
    for r, tags in raw_lanelets:
        lid = int(r.get("id"))
        subtype = tags.get("subtype", "")
        if subtype not in VEHICLE_SUBTYPES:
            skipped[f"lanelet subtype {subtype}"] += 1
            continue
        bounds: dict[str, int] = {}
        regs: list[int] = []
        for m in r.iterfind("member"):
            role, ref = m.get("role"), int(m.get("ref"))
            if role in ("left", "right"):
                if m.get("type") != "way" or ref not in ways:
                    raise MapError(f"{p}:{m.sourceline}: lanelet {lid} {role} bound references missing way {ref}; fix the map")
                bounds[role] = ref
            elif role == "regulatory_element":
                if ref not in reg_elems:
                    defect(m.sourceline, f"lanelet {lid} references missing regulatory element {ref}",
                           "fix the map")
                    continue
                regs.append(ref)
        if set(bounds) != {"left", "right"}:
            raise MapError(f"{p}:{r.sourceline}: lanelet {lid} lacks a left or right bound; give it both")
        left, right = ways[bounds["left"]], ways[bounds["right"]]
        if len(left.nodes) < 2 or len(right.nodes) < 2:
            raise MapError(f"{p}:{r.sourceline}: lanelet {lid} has a bound with fewer than 2 nodes; fix the map")
        left, right = _orient_bounds(left, right)
        speed = next((speed_of_reg[g] for g in regs if g in speed_of_reg), None)
        if speed is None and "speed_limit" in tags:
            speed = _parse_speed(tags["speed_limit"])
        lanelets[lid] = Lanelet(lid, left, right, subtype, tags.get("one_way", "yes") != "no", speed, tuple(regs))
    if not lanelets:
        raise MapError(f"{p}: no vehicle lanelets (all {len(raw_lanelets)} are of other subtypes); nothing to convert")
    rows = [
        RightOfWay(r.id, tuple(x for x in r.priority if x in lanelets), tuple(x for x in r.yield_ if x in lanelets), r.ref_lines)
        for r in rows
    ]
    all_way = []
    for rid, members in stops:
        kept = tuple(x for x in members if x in lanelets)
        if kept:
            all_way.append(AllWayStop(rid, kept))
        else:
            warnings.append(f"{p.name}: all_way_stop element {rid} names no vehicle lanelet as 'yield'; ignored")
    return LaneletMap(p, origin, node_xy, ways, lanelets, tuple(rows), traffic_signs, dict(skipped), tuple(warnings),
                      tuple(all_way))


def _reversed(w: Way) -> Way:
    return Way(w.id, w.nodes[::-1], w.xy[::-1].copy(), w.type, w.subtype)


def _orient_bounds(left: Way, right: Way) -> tuple[Way, Way]:
    """Orient both bounds along the driving direction, as Lanelet2 does for inverted bounds.

    The left bound defines the direction in Lanelet2; the right bound is flipped when its endpoints
    pair better with the left's reversed. When the pair is consistent but crosses (left lies on the right),
    both are flipped so that the left bound is really on the left of the centre line.
    """
    l0, l1 = left.xy[0], left.xy[-1]
    r0, r1 = right.xy[0], right.xy[-1]
    same = np.hypot(*(l0 - r0)) + np.hypot(*(l1 - r1))
    flip = np.hypot(*(l0 - r1)) + np.hypot(*(l1 - r0))
    if flip < same:
        right = _reversed(right)
    # Which way it is driven: sample both bounds at matching fractions and take the mean cross product
    # of the bounds' direction with (left - right). A negative value means the left bound lies on the
    # right of that direction, i.e. the bounds are drawn against traffic: reverse both (keeping their
    # roles, so the left bound is then on the left). Recorded traffic agrees with this rule on every
    # shared INTERACTION map.
    t = np.linspace(0.0, 1.0, 11)
    lx = _resample(left.xy, t)
    rx = _resample(right.xy, t)
    centre = (lx + rx) / 2.0
    direction = np.gradient(centre, axis=0)
    lateral = lx - rx
    cross = direction[:, 0] * lateral[:, 1] - direction[:, 1] * lateral[:, 0]
    if float(np.sum(cross)) < 0.0:
        left, right = _reversed(left), _reversed(right)
    return left, right


def _resample(xy: np.ndarray, t: np.ndarray) -> np.ndarray:
    seg = np.hypot(*np.diff(xy, axis=0).T)
    s = np.concatenate([[0.0], np.cumsum(seg)])
    if s[-1] <= 0:
        return np.repeat(xy[:1], len(t), axis=0)
    u = t * s[-1]
    return np.column_stack([np.interp(u, s, xy[:, 0]), np.interp(u, s, xy[:, 1])])
