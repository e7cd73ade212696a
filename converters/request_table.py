"""Right of way as SUMO applies it: every ``right_of_way`` pair judged from the junctions' request tables.

A Lanelet2 ``right_of_way`` element says that its *yield* lanelets let its *priority* lanelets go first.
SUMO applies right of way per link (a connection through a junction) with the junction's request
table: row ``i`` of ``<request index="i" response=... foes=...>`` has bit ``j`` of ``foes`` set when
links ``i`` and ``j`` conflict and bit ``j`` of ``response`` set when link ``i`` waits for link ``j``;
both strings are read right to left (their last character is link 0), as sumolib's ``Node.forbids``
reads them. Link ``i`` is the ``i``-th connection counted over the junction's ``incLanes`` in order
and, per lane, over its connections in file order.

This module checks each (yield lanelet Y, priority lanelet P) pair of every element in a converted
scenario directory (``manifest.json`` + ``<scene>.net.xml``) against the Lanelet2 map:

* A link *follows* a lanelet when the lanelet is its from-lane's lanelet (``<param key="lanelet">``
  of the lane, else the edge's ``<param key="lanelets">``, else the manifest's ``network.edges``) or
  one of the lanelets its junction passage runs along (the connection's ``<param key="via">``, which
  the converter writes; a connection without it, or every connection with ``match="geometry"``, is
  matched by geometry: a lanelet no normal lane carries whose centre line lies on average within
  :data:`MATCH_DISTANCE_M` of the passage's internal-lane shape, driven the same way). A link that
  follows both Y and P counts as a priority link only.
* At each junction with links of both, the (Y link, P link) pairs from different lanes whose conflict
  the element governs are judged: their passages meet (cross, or come within :data:`CONFLICT_GAP_M` of
  each other) at a place the P link reaches on or after P (any place when P is its from-lane lanelet:
  its vehicles come from P), and likewise the Y link on or after Y. Links that meet only before the
  element's lanelets are left to the element of that place (or to SUMO's own rules); links without
  internal-lane shapes are judged wherever they conflict. The pair :data:`HOLDS` when every such Y
  link that is a foe of the P link waits for it and no P link waits for the Y link; it is
  :data:`INVERTED` when some P link waits for a Y link, :data:`UNORDERED` when some foes wait for
  neither, :data:`NOT_FOES` when no Y link and P link are foes although the
  lanelets cross or merge or the links meet where the element governs (both then go without
  yielding), :data:`NO_CONFLICT` when they neither are foes nor meet there, and :data:`MISSING` when
  Y or P is followed by no link.
* Where two elements order one link pair both ways (each link's lanelet yields to the other's), the
  element whose priority lanelet the meeting lies on decides it (:func:`claim`: on the lanelet beats
  after it); where both claim it alike, both are judged and one of them fails.

Entry points: :func:`check_scenario` (a scenario directory and its map), :func:`check_pairs` (a read
network and map), :func:`read_request_net` (a ``.net.xml``).
"""

from __future__ import annotations

import json
import os
from collections import defaultdict
from dataclasses import dataclass, field
from pathlib import Path
from typing import Callable, Iterable, Literal, Mapping, Sequence

import numpy as np
from lxml import etree

from converters.errors import InputError
from converters.geometry import point_in_polygon, point_segment_distance, project_onto_polyline, resample_normalised
from converters.lanelet2 import Lanelet, LaneletMap, read_lanelet_map

#: A pair that SUMO resolves as the map says: every conflicting yield link waits for the priority link.
HOLDS = "holds"
#: Some priority link waits for a yield link.
INVERTED = "inverted"
#: Some yield and priority links are foes, and neither waits for the other.
UNORDERED = "unordered"
#: No yield link and priority link are foes although the lanelets or the links' shapes cross or merge.
NOT_FOES = "not_foes"
#: The yield and priority links neither are foes nor meet: nothing to yield.
NO_CONFLICT = "no_conflict"
#: The yield or the priority lanelet is followed by no link.
MISSING = "missing"
#: Every verdict, in the order of the summary.
VERDICTS = (HOLDS, INVERTED, UNORDERED, NOT_FOES, NO_CONFLICT, MISSING)
#: The verdicts of pairs SUMO gets wrong.
FAILING = frozenset({INVERTED, UNORDERED, NOT_FOES, MISSING})

#: A passage runs along a lanelet when the lanelet's centre line lies this close (m) to the passage's
#: shape on average.
MATCH_DISTANCE_M = 1.5
#: Samples along a lanelet centre line for matching and crossing tests.
CENTRE_SAMPLES = 41
#: Two passages meet where their shapes cross or a point of one lies this close (m) to the other
#: (merges, passages that touch).
CONFLICT_GAP_M = 1.0
#: A meeting place within this distance (m) of a lanelet's outline counts as on the lanelet, and one
#: this far along a link before the lanelet's start as after it.
GOVERN_TOLERANCE_M = 1.0

Match = Literal["recorded", "geometry"]


# --------------------------------------------------------------------------------------------------
# the network: junctions, their links and request tables


@dataclass(frozen=True)
class Link:
    """A connection through a junction, at its index in the junction's request table.

    ``from_lanelet`` is the lanelet of its from-lane (``None`` when the net names none); ``passed`` the
    lanelets its passage runs along inside the junction, recorded by the converter (``<param
    key="via">``) or ``None`` when the connection has no such record; ``internal`` its internal lanes
    in driving order and ``shape`` their shapes joined."""

    junction: str
    index: int
    from_edge: str
    from_lane: int
    to_edge: str
    to_lane: int
    internal: tuple[str, ...]
    state: str
    from_lanelet: int | None
    passed: tuple[int, ...] | None
    shape: np.ndarray = field(repr=False, compare=False)

    @property
    def from_lane_id(self) -> str:
        return f"{self.from_edge}_{self.from_lane}"

    @property
    def to_lane_id(self) -> str:
        return f"{self.to_edge}_{self.to_lane}"

    @property
    def label(self) -> str:
        """``junction:index from_lane->to_lane`` (for reports)."""
        return f"{self.junction}:{self.index} {self.from_lane_id}->{self.to_lane_id}"


@dataclass(frozen=True)
class JunctionLogic:
    """A junction's links (in link-index order) and its request table (row ``i`` is link ``i``)."""

    id: str
    type: str
    links: tuple[Link, ...]
    response: tuple[str, ...]
    foes: tuple[str, ...]

    def waits_for(self, i: int, j: int) -> bool:
        """Whether link ``i`` must let link ``j`` go first (bit ``j`` of row ``i``'s ``response``)."""
        row = self.response[i]
        return j < len(row) and row[-(j + 1)] == "1"

    def are_foes(self, i: int, j: int) -> bool:
        """Whether links ``i`` and ``j`` conflict (bit ``j`` of row ``i``'s ``foes``)."""
        row = self.foes[i]
        return j < len(row) and row[-(j + 1)] == "1"


@dataclass(frozen=True)
class RequestNet:
    """What the check reads from a ``.net.xml``: the junctions with request tables and which lanelet
    each normal lane carries."""

    path: Path
    junctions: Mapping[str, JunctionLogic] = field(repr=False)
    lane_lanelet: Mapping[str, int] = field(repr=False)

    @property
    def links(self) -> tuple[Link, ...]:
        return tuple(lk for j in self.junctions.values() for lk in j.links)


def _shape(text: str | None) -> np.ndarray:
    if not text:
        return np.zeros((0, 2))
    return np.array([[float(v) for v in p.split(",")[:2]] for p in text.split()], dtype=float).reshape(-1, 2)


def _ints(text: str | None) -> tuple[int, ...]:
    return tuple(int(v) for v in (text or "").split())


def read_request_net(net_path: str | os.PathLike[str], edge_lanelets: Mapping[str, Sequence[int]] | None = None
                     ) -> RequestNet:
    """Read the junctions' links and request tables of a ``.net.xml``.

    A lane's lanelet is its ``<param key="lanelet">``, else lane ``k`` of its edge's ``<param
    key="lanelets">``, else lane ``k`` of ``edge_lanelets`` (the manifest's ``network.edges``). Raises
    :class:`InputError` on a file that is not a SUMO network or whose links do not fit its request
    tables."""
    p = Path(net_path)
    if not p.is_file():
        raise InputError(f"{p}: network file not found; convert the scenario first")
    try:
        root = etree.parse(str(p), etree.XMLParser(huge_tree=True)).getroot()
    except etree.XMLSyntaxError as exc:
        raise InputError(f"{p}:{exc.lineno}: not well-formed XML ({exc.msg}); pass a SUMO .net.xml") from exc
    if root.tag != "net":
        raise InputError(f"{p}: root element is <{root.tag}>, not <net>; pass a SUMO .net.xml")
    function: dict[str, str] = {}
    lane_shape: dict[str, np.ndarray] = {}
    lane_lanelet: dict[str, int] = {}
    for e in root.iterfind("edge"):
        eid = e.get("id", "")
        function[eid] = e.get("function", "normal")
        params = {prm.get("key"): prm.get("value") for prm in e.iterfind("param")}
        of_edge = _ints(params.get("lanelets")) or tuple((edge_lanelets or {}).get(eid, ()))
        for ln in e.iterfind("lane"):
            lid = ln.get("id", "")
            lane_shape[lid] = _shape(ln.get("shape"))
            if function[eid] != "normal":
                continue
            own = [prm.get("value") for prm in ln.iterfind("param") if prm.get("key") == "lanelet"]
            k = int(ln.get("index", "0"))
            if own:
                lane_lanelet[lid] = int(own[0])
            elif k < len(of_edge):
                lane_lanelet[lid] = int(of_edge[k])
    # connections: from a normal lane (the links) and internal chains (to follow a passage's lanes)
    outgoing: dict[str, list[etree._Element]] = defaultdict(list)
    internal_next: dict[str, str] = {}
    for c in root.iterfind("connection"):
        fr = c.get("from", "")
        src = f"{fr}_{c.get('fromLane')}"
        if function.get(fr) == "internal":
            if c.get("via"):
                internal_next[src] = c.get("via", "")
        else:
            outgoing[src].append(c)
    junctions: dict[str, JunctionLogic] = {}
    for j in root.iterfind("junction"):
        jid, jtype = j.get("id", ""), j.get("type", "")
        requests = j.findall("request")
        if jtype == "internal" or not requests:
            continue
        rows: dict[int, tuple[str, str]] = {int(r.get("index")): (r.get("response", ""), r.get("foes", ""))
                                            for r in requests}
        links: list[Link] = []
        for lane in (j.get("incLanes") or "").split():
            for c in outgoing.get(lane, []):
                to = c.get("to", "")
                if function.get(to) == "walkingarea" or (function.get(c.get("from", "")) == "walkingarea"
                                                         and function.get(to) != "crossing"):
                    continue
                links.append(_link(c, jid, len(links), lane_lanelet, lane_shape, internal_next))
        if sorted(rows) != list(range(len(links))):
            raise InputError(f"{p}: junction {jid} has {len(links)} links but request rows "
                             f"{min(rows, default=0)}-{max(rows, default=-1)}; pass a network written by netconvert")
        internal = (j.get("intLanes") or "").split()
        for lk in links:
            if lk.internal and len(internal) == len(links) and internal[lk.index] not in lk.internal:
                raise InputError(f"{p}: junction {jid} link {lk.index} runs via {' '.join(lk.internal)} but intLanes "
                                 f"names {internal[lk.index]} there; the link order of this network is not SUMO's")
        junctions[jid] = JunctionLogic(jid, jtype, tuple(links), tuple(rows[i][0] for i in range(len(links))),
                                       tuple(rows[i][1] for i in range(len(links))))
    return RequestNet(p, junctions, lane_lanelet)


def _link(c: etree._Element, jid: str, index: int, lane_lanelet: Mapping[str, int],
          lane_shape: Mapping[str, np.ndarray], internal_next: Mapping[str, str]) -> Link:
    fr, to = c.get("from", ""), c.get("to", "")
    from_lane, to_lane = int(c.get("fromLane", "0")), int(c.get("toLane", "0"))
    via = c.get("via") or None
    recorded = [prm.get("value") for prm in c.iterfind("param") if prm.get("key") == "via"]
    chain: list[str] = []
    v = via
    while v and v in lane_shape and v not in chain:
        chain.append(v)
        v = internal_next.get(v)
    shape = np.concatenate([lane_shape[v] for v in chain]) if chain else np.zeros((0, 2))
    return Link(jid, index, fr, from_lane, to, to_lane, tuple(chain), c.get("state", ""),
                lane_lanelet.get(f"{fr}_{from_lane}"), _ints(recorded[0]) if recorded else None, shape)


# --------------------------------------------------------------------------------------------------
# lanelets followed by links


def centre_line(ll: Lanelet, n: int = CENTRE_SAMPLES) -> np.ndarray:
    """``n`` points of a lanelet's centre line (midway between its bounds at equal arc-length shares)."""
    t = np.linspace(0.0, 1.0, n)
    return (resample_normalised(ll.left.xy, t) + resample_normalised(ll.right.xy, t)) / 2.0


def polygon(ll: Lanelet) -> np.ndarray:
    """A lanelet's outline: left bound, then the right bound backwards."""
    return np.concatenate([ll.left.xy, ll.right.xy[::-1]])


def runs_along(shape: np.ndarray, centre: np.ndarray, tol: float = MATCH_DISTANCE_M) -> bool:
    """Whether a passage ``shape`` runs along a lanelet ``centre`` line: the centre line's points lie
    within ``tol`` of the shape on average and the shape is driven the same way."""
    if len(shape) < 2 or len(centre) < 2:
        return False
    d, s, _ = project_onto_polyline(centre, shape)
    return float(np.mean(d)) < tol and float(s[-1] - s[0]) > 0.0


def followed_lanelets(links: Iterable[Link], lmap: LaneletMap, carried: Iterable[int], match: Match = "recorded"
                      ) -> dict[tuple[str, int], tuple[int, ...]]:
    """``(junction, link index) -> lanelets the link follows``: its from-lane's lanelet, then those its
    passage runs along: recorded (``Link.passed``) with ``match="recorded"``, else (and for links without
    a record) the lanelets that no normal lane carries (not in ``carried``) matched by
    :func:`runs_along`."""
    on_lanes = set(carried)
    free = [lid for lid in lmap.lanelets if lid not in on_lanes]
    centres = {lid: centre_line(lmap.lanelets[lid]) for lid in free}
    out: dict[tuple[str, int], tuple[int, ...]] = {}
    for lk in links:
        lids: list[int] = [] if lk.from_lanelet is None else [lk.from_lanelet]
        if match == "recorded" and lk.passed is not None:
            lids += list(lk.passed)
        else:
            lids += [lid for lid in free if runs_along(lk.shape, centres[lid])]
        out[(lk.junction, lk.index)] = tuple(dict.fromkeys(lids))
    return out


# --------------------------------------------------------------------------------------------------
# geometry of conflicts


def _segments_cross(a: np.ndarray, b: np.ndarray) -> bool:
    """Whether polylines ``a`` and ``b`` have crossing or touching segments."""
    return len(_crossing_points(a, b)) > 0


def lanelets_meet(a: Lanelet, b: Lanelet) -> bool:
    """Whether two lanelets cross or merge: their centre lines cross away from their ends, or the inner
    part of one's centre line runs inside the other's outline."""
    ca, cb = centre_line(a), centre_line(b)
    inner = slice(2, CENTRE_SAMPLES - 2)
    if _segments_cross(ca[inner], cb[inner]):
        return True
    pa, pb = polygon(a), polygon(b)
    return bool(np.any(point_in_polygon(ca[inner, 0], ca[inner, 1], pb))
                or np.any(point_in_polygon(cb[inner, 0], cb[inner, 1], pa)))


def _crossing_points(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """The points where segments of polylines ``a`` and ``b`` cross or touch, (k, 2)."""
    if len(a) < 2 or len(b) < 2:
        return np.zeros((0, 2))
    p, r = a[:-1], np.diff(a, axis=0)
    q, s = b[:-1], np.diff(b, axis=0)
    rxs = r[:, None, 0] * s[None, :, 1] - r[:, None, 1] * s[None, :, 0]
    qp = q[None, :, :] - p[:, None, :]
    with np.errstate(divide="ignore", invalid="ignore"):
        t = (qp[..., 0] * s[None, :, 1] - qp[..., 1] * s[None, :, 0]) / rxs
        u = (qp[..., 0] * r[:, None, 1] - qp[..., 1] * r[:, None, 0]) / rxs
    ok = (np.abs(rxs) > 1e-12) & (t >= 0.0) & (t <= 1.0) & (u >= 0.0) & (u <= 1.0)
    i, _ = np.nonzero(ok)
    return p[i] + t[ok][:, None] * r[i]


def _near(points: np.ndarray, xy: np.ndarray, gap: float) -> np.ndarray:
    """The ``points`` within ``gap`` of polyline ``xy``."""
    if len(points) == 0 or len(xy) < 2:
        return np.zeros((0, 2))
    d, _ = point_segment_distance(points, xy[:-1], xy[1:])
    return points[d.min(axis=1) <= gap]


def meeting_points(a: Link, b: Link, gap: float = CONFLICT_GAP_M) -> np.ndarray | None:
    """Where the passages of links ``a`` and ``b`` meet: their shapes' crossing points and the points of
    either shape within ``gap`` of the other, (k, 2); ``None`` when a link has no internal-lane shape."""
    if len(a.shape) < 2 or len(b.shape) < 2:
        return None
    return np.concatenate([_crossing_points(a.shape, b.shape), _near(b.shape, a.shape, gap),
                           _near(a.shape, b.shape, gap)])


def claim(lmap: LaneletMap, lanelet: int, link: Link, points: np.ndarray, tol: float = GOVERN_TOLERANCE_M) -> int:
    """How closely the meeting ``points`` of ``link`` with another link are the business of ``lanelet``:
    2 when some lie on the lanelet (inside its outline, or within ``tol`` of it), 1 when the link reaches
    them after the lanelet (at or beyond where the lanelet's centre line starts, projected onto the
    link's shape, less ``tol``) or comes from it (its from-lane lanelet), 0 otherwise."""
    if len(points) == 0:
        return 0
    if link.from_lanelet == lanelet:
        return 1
    ll = lmap.lanelets[lanelet]
    poly = polygon(ll)
    d, _ = point_segment_distance(points, poly, np.roll(poly, -1, axis=0))
    if np.any(point_in_polygon(points[:, 0], points[:, 1], poly)) or d.min() <= tol:
        return 2
    _, start, _ = project_onto_polyline(centre_line(ll)[:1], link.shape)
    _, at, _ = project_onto_polyline(points, link.shape)
    return 1 if at.max() >= start[0] - tol else 0


def links_meet(a: Link, b: Link) -> bool:
    """Whether two links from different lanes cross or merge: they end on one lane, or their passages'
    shapes cross."""
    return a.to_lane_id == b.to_lane_id or _segments_cross(a.shape, b.shape)


# --------------------------------------------------------------------------------------------------
# the check


@dataclass(frozen=True)
class PairCheck:
    """One (yield lanelet, priority lanelet) pair of a ``right_of_way`` element, judged.

    ``junctions``: where links of both were judged; ``manifest_junction``: where the converter placed
    the element. ``yield_links`` / ``priority_links``: labels of the links following each lanelet (at
    the judged junctions, or everywhere when they share none). ``foe_pairs``: ``(yield link, priority
    link)`` labels of the conflicting pairs whose meeting the element governs; ``wrong_pairs``: those
    resolved the wrong way; ``lanelets_meet``: whether the two lanelets cross or merge; ``unguarded``:
    (yield link, priority link) pairs that meet where the element governs although they are no foes
    (neither waits there)."""

    element: int
    yield_lanelet: int
    priority_lanelet: int
    verdict: str
    junctions: tuple[str, ...]
    manifest_junction: str | None
    yield_links: tuple[str, ...]
    priority_links: tuple[str, ...]
    foe_pairs: tuple[tuple[str, str], ...]
    wrong_pairs: tuple[tuple[str, str], ...]
    lanelets_meet: bool
    unguarded: tuple[tuple[str, str], ...]
    reason: str

    @property
    def failing(self) -> bool:
        return self.verdict in FAILING

    def to_json(self) -> dict[str, object]:
        return {"element": self.element, "yield": self.yield_lanelet, "priority": self.priority_lanelet,
                "verdict": self.verdict, "junctions": list(self.junctions),
                "manifest_junction": self.manifest_junction, "yield_links": list(self.yield_links),
                "priority_links": list(self.priority_links), "foe_pairs": [list(x) for x in self.foe_pairs],
                "wrong_pairs": [list(x) for x in self.wrong_pairs], "lanelets_meet": self.lanelets_meet,
                "unguarded": [list(x) for x in self.unguarded], "reason": self.reason}


@dataclass(frozen=True)
class Summary:
    """Counts of a scene's pairs by verdict; ``failing`` = inverted + unordered + not_foes + missing."""

    pairs: int
    holds: int
    inverted: int
    unordered: int
    not_foes: int
    no_conflict: int
    missing: int

    @property
    def failing(self) -> int:
        return self.inverted + self.unordered + self.not_foes + self.missing

    def to_json(self) -> dict[str, int]:
        return {"pairs": self.pairs, "holds": self.holds, "inverted": self.inverted, "unordered": self.unordered,
                "not_foes": self.not_foes, "no_conflict": self.no_conflict, "missing": self.missing,
                "failing": self.failing}


def summarise(pairs: Sequence[PairCheck]) -> Summary:
    """Count ``pairs`` by verdict."""
    n = {v: sum(p.verdict == v for p in pairs) for v in VERDICTS}
    return Summary(len(pairs), n[HOLDS], n[INVERTED], n[UNORDERED], n[NOT_FOES], n[NO_CONFLICT], n[MISSING])


@dataclass(frozen=True)
class SceneCheck:
    """Every pair of a converted scene, judged, with the matching used."""

    scene: str
    net: Path
    map: Path
    match: str
    pairs: tuple[PairCheck, ...]

    @property
    def summary(self) -> Summary:
        return summarise(self.pairs)

    def to_json(self) -> dict[str, object]:
        return {"scene": self.scene, "net": self.net.name, "map": self.map.name, "match": self.match,
                "summary": self.summary.to_json(), "pairs": [p.to_json() for p in self.pairs]}


def check_pairs(net: RequestNet, lmap: LaneletMap, match: Match = "recorded",
                placed: Mapping[int, str | None] | None = None) -> tuple[PairCheck, ...]:
    """Judge every (yield, priority) pair of every ``right_of_way`` element of ``lmap`` on ``net``;
    ``placed``: element id -> the junction the converter placed it at (reported only)."""
    if match not in ("recorded", "geometry"):
        raise InputError(f"lanelet matching {match!r} is unknown; use 'recorded' or 'geometry'")
    links = net.links
    follows = followed_lanelets(links, lmap, set(net.lane_lanelet.values()), match)
    by_lanelet: dict[int, list[Link]] = defaultdict(list)
    for lk in links:
        for lid in follows[(lk.junction, lk.index)]:
            by_lanelet[lid].append(lk)
    meetings: dict[tuple[str, str], np.ndarray | None] = {}

    def meeting(a: Link, b: Link) -> np.ndarray | None:
        key = (a.label, b.label) if a.label < b.label else (b.label, a.label)
        if key not in meetings:
            meetings[key] = meeting_points(a, b)
        return meetings[key]

    # every pair's candidate (yield link, priority link) pairs with how closely the element claims them
    sides: dict[tuple[int, int, int], _Sides | PairCheck] = {}
    claims: dict[tuple[str, str], int] = {}
    for row in lmap.right_of_way:
        for y in row.yield_:
            for p in row.priority:
                side = _sides(lmap, row.id, y, p, by_lanelet.get(y, []), by_lanelet.get(p, []),
                              (placed or {}).get(row.id), meeting)
                sides[(row.id, y, p)] = side
                if isinstance(side, _Sides):
                    for a, b, _, strength in side.candidates:
                        claims[(a.label, b.label)] = max(claims.get((a.label, b.label), 0), strength)
    out: list[PairCheck] = []
    for (element, y, p), side in sides.items():
        out.append(side if isinstance(side, PairCheck) else _judge(net, side, claims))
    return tuple(out)


@dataclass(frozen=True)
class _Sides:
    """A pair's links at the junctions that have links of both, and its candidate link pairs:
    (yield link, priority link, whether their meeting was located, the priority side's :func:`claim`)."""

    element: int
    yield_lanelet: int
    priority_lanelet: int
    placed: str | None
    meet: bool
    common: tuple[str, ...]
    ys: tuple[Link, ...]
    ps: tuple[Link, ...]
    candidates: tuple[tuple[Link, Link, bool, int], ...]


def _sides(lmap: LaneletMap, element: int, y: int, p: int, y_all: list[Link], p_all: list[Link], placed: str | None,
           meeting: "Callable[[Link, Link], np.ndarray | None]") -> "_Sides | PairCheck":
    """The pair's verdict where it needs no request table (missing, no common junction), else its sides."""
    def labels(xs: Iterable[Link]) -> tuple[str, ...]:
        return tuple(lk.label for lk in xs)

    if not y_all or not p_all:
        which = " and ".join(f"{role} lanelet {lid}" for role, lid, xs in (("yield", y, y_all), ("priority", p, p_all))
                             if not xs)
        return PairCheck(element, y, p, MISSING, (), placed, labels(y_all), labels(p_all), (), (),
                         lanelets_meet(lmap.lanelets[y], lmap.lanelets[p]), (), f"no link follows {which}")
    meet = lanelets_meet(lmap.lanelets[y], lmap.lanelets[p])
    p_keys = {(lk.junction, lk.index) for lk in p_all}
    ys = [lk for lk in y_all if (lk.junction, lk.index) not in p_keys]  # a link on both is a priority link
    ps = list(p_all)
    common = sorted({lk.junction for lk in ys} & {lk.junction for lk in ps})
    if not ys:
        return PairCheck(element, y, p, NO_CONFLICT, tuple(common), placed, (), labels(ps), (), (), meet, (),
                         f"every link following {y} also follows {p}")
    if not common:
        where = (f"yield links at {', '.join(sorted({lk.junction for lk in ys}))}, priority links at "
                 f"{', '.join(sorted({lk.junction for lk in ps}))}")
        return PairCheck(element, y, p, NOT_FOES if meet else NO_CONFLICT, (), placed, labels(ys), labels(ps), (), (),
                         meet, (), f"no junction has links of both ({where})"
                         + ("; the lanelets cross or merge" if meet else ""))
    ys = [lk for lk in ys if lk.junction in common]
    ps = [lk for lk in ps if lk.junction in common]
    candidates: list[tuple[Link, Link, bool, int]] = []
    for a in ys:
        for b in ps:
            if b.junction != a.junction or b.from_lane_id == a.from_lane_id:
                continue  # links from one lane never conflict: their vehicles follow one another
            pts = meeting(a, b)
            if pts is None:  # no shapes: judged wherever they conflict
                candidates.append((a, b, False, 1))
                continue
            strength = claim(lmap, p, b, pts)
            if strength and claim(lmap, y, a, pts):  # else they do not meet, or meet before the lanelets
                candidates.append((a, b, True, strength))
    return _Sides(element, y, p, placed, meet, tuple(common), tuple(ys), tuple(ps), tuple(candidates))


def _judge(net: RequestNet, side: _Sides, claims: Mapping[tuple[str, str], int]) -> PairCheck:
    """Judge a pair's candidate link pairs on the request table. A candidate whose reverse (the priority
    link yielding to the yield link) another element claims more closely (its meeting lies on that
    element's priority lanelet, only after this one's) is that element's business and left out."""
    def labels(xs: Iterable[Link]) -> tuple[str, ...]:
        return tuple(lk.label for lk in xs)

    def pairs(xs: Iterable[tuple[Link, Link]]) -> tuple[tuple[str, str], ...]:
        return tuple((a.label, b.label) for a, b in xs)

    foes: list[tuple[Link, Link]] = []
    inverted: list[tuple[Link, Link]] = []
    unordered: list[tuple[Link, Link]] = []
    unguarded: list[tuple[Link, Link]] = []
    for a, b, located, strength in side.candidates:
        if claims.get((b.label, a.label), 0) > strength:
            continue
        jl = net.junctions[a.junction]
        if not jl.are_foes(a.index, b.index):
            if located or links_meet(a, b):
                unguarded.append((a, b))
            continue
        foes.append((a, b))
        if jl.waits_for(b.index, a.index):
            inverted.append((a, b))
        elif not jl.waits_for(a.index, b.index):
            unordered.append((a, b))
    if inverted:
        verdict, wrong = INVERTED, inverted
        reason = (f"{len(inverted)} of {len(foes)} conflicting pairs have the priority link wait, e.g. "
                  f"{inverted[0][1].label} waits for {inverted[0][0].label}")
    elif unordered:
        verdict, wrong = UNORDERED, unordered
        reason = (f"{len(unordered)} of {len(foes)} conflicting pairs wait for neither, e.g. "
                  f"{unordered[0][0].label} and {unordered[0][1].label}")
    elif foes:
        verdict, wrong = HOLDS, []
        reason = f"in every one of {len(foes)} conflicting pairs the yield link waits"
    elif side.meet or unguarded:
        verdict, wrong = NOT_FOES, []
        what = " and ".join(w for w, on in (("the lanelets", side.meet), (f"{len(unguarded)} link pairs", unguarded))
                            if on)
        reason = f"no yield link and priority link are foes although {what} cross or merge"
    else:
        verdict, wrong = NO_CONFLICT, []
        reason = "the links are no foes, and neither they nor the lanelets cross or merge"
    return PairCheck(side.element, side.yield_lanelet, side.priority_lanelet, verdict, side.common, side.placed,
                     labels(side.ys), labels(side.ps), pairs(foes), pairs(wrong), side.meet, pairs(unguarded), reason)


def _manifest(scenario_dir: Path) -> dict:
    path = scenario_dir / "manifest.json"
    if not path.is_file():
        raise InputError(f"{path}: manifest not found; pass a scenario directory written by convert-scenario")
    try:
        return json.loads(path.read_text())
    except json.JSONDecodeError as exc:
        raise InputError(f"{path}:{exc.lineno}: not valid JSON ({exc.msg}); convert the scenario again") from exc


def check_scenario(scenario_dir: str | os.PathLike[str], map_path: str | os.PathLike[str], match: Match = "recorded"
                   ) -> SceneCheck:
    """Judge every right_of_way pair of a converted scenario directory against its Lanelet2 map."""
    d = Path(scenario_dir)
    manifest = _manifest(d)
    network = manifest.get("network", {})
    name = network.get("file") or f"{manifest.get('scene', '')}.net.xml"
    net = read_request_net(d / name, network.get("edges"))
    lmap = read_lanelet_map(map_path)
    placed = {int(r["id"]): r.get("junction") for r in network.get("right_of_way", [])}
    return SceneCheck(str(manifest.get("scene", d.name)), net.path, Path(map_path), match,
                      check_pairs(net, lmap, match, placed))
