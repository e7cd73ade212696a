"""Tiny hand-made INTERACTION-style Lanelet2 maps for the converter tests.

Every map is drawn in local metres and written as lat/lon around origin (0, 0) with
``Projector().inverse`` (12 significant digits, about 1e-6 m here), with the ids and tags the
INTERACTION maps use: nodes from 1000, ways from 10000, lanelets from 30000, regulatory elements
from 50000; lanelet relations ``type=lanelet subtype=road one_way=yes``; bounds ``line_thin``
(``solid``/``dashed``) or ``curbstone``; ``right_of_way`` elements with ``right_of_way``/``yield``/
``ref_line`` members, referenced from their lanelets as ``regulatory_element``.

Besides the OSM text each :class:`TinyMap` keeps the ground truth the tests compare against:
the generating centre line and width of every lanelet and the intended successor relation.

Regenerate the committed files with ``python tests/maps_factory.py`` (run from the repository root);
``tests/test_lanelet2.py`` checks that the committed files equal what this module produces.
"""

from __future__ import annotations

import math
import sys
from dataclasses import dataclass, field
from pathlib import Path
from typing import Callable, Sequence

import numpy as np

if __name__ == "__main__":  # run as a script: make the repository importable
    sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from converters.lanelet2 import Projector  # noqa: E402

MAPS_DIR = Path(__file__).resolve().parent / "data" / "maps"

Tags = tuple[tuple[str, str], ...]

SOLID: Tags = (("subtype", "solid"), ("type", "line_thin"))
DASHED: Tags = (("subtype", "dashed"), ("type", "line_thin"))
CURB: Tags = (("subtype", "low"), ("type", "curbstone"))
VIRTUAL: Tags = (("type", "virtual"),)
LANELET_TAGS: Tags = (("location", "urban"), ("one_way", "yes"), ("region", "us-ca"), ("subtype", "road"),
                      ("type", "lanelet"))


@dataclass
class WaySpec:
    nodes: list[int]
    tags: Tags


@dataclass
class LaneletSpec:
    """A lanelet as drawn: member ways, tags, and the ground truth geometry along the driving direction."""

    left: int
    right: int | None  # None: the member is left out (for error cases)
    tags: Tags
    centre: np.ndarray | None  # (n, 2) generating centre line, driving direction; None for non-vehicle lanelets
    width: float
    regs: list[int] = field(default_factory=list)


@dataclass
class RelationSpec:
    """Any other relation: members as (type, ref, role) and tags."""

    members: list[tuple[str, int, str]]
    tags: Tags


@dataclass
class TinyMap:
    """A map under construction plus its ground truth."""

    name: str
    nodes: dict[int, tuple[float, float]] = field(default_factory=dict)
    ways: dict[int, WaySpec] = field(default_factory=dict)
    lanelets: dict[int, LaneletSpec] = field(default_factory=dict)
    relations: dict[int, RelationSpec] = field(default_factory=dict)  # regulatory elements and areas
    successors: dict[int, tuple[int, ...]] = field(default_factory=dict)  # intended lanelet successors
    _next: dict[str, int] = field(default_factory=lambda: {"node": 1000, "way": 10000, "lanelet": 30000,
                                                            "area": 40000, "reg": 50000})

    # ---- primitives ---------------------------------------------------------------------------
    def _take(self, kind: str) -> int:
        i = self._next[kind]
        self._next[kind] += 1
        return i

    def node(self, xy: Sequence[float]) -> int:
        nid = self._take("node")
        self.nodes[nid] = (float(xy[0]), float(xy[1]))
        return nid

    def bound(self, pts: np.ndarray, first: int | None = None, last: int | None = None) -> list[int]:
        """Nodes for a polyline; ``first``/``last`` reuse existing nodes for its end points."""
        ids = []
        for k, p in enumerate(pts):
            if k == 0 and first is not None:
                ids.append(first)
            elif k == len(pts) - 1 and last is not None:
                ids.append(last)
            else:
                ids.append(self.node(p))
        return ids

    def way(self, node_ids: Sequence[int], tags: Tags) -> int:
        wid = self._take("way")
        self.ways[wid] = WaySpec(list(node_ids), tags)
        return wid

    def lanelet(self, left: int, right: int, centre: np.ndarray | None, width: float,
                tags: Tags = LANELET_TAGS, regs: Sequence[int] = ()) -> int:
        lid = self._take("lanelet")
        self.lanelets[lid] = LaneletSpec(left, right, tags, None if centre is None else np.asarray(centre, float),
                                         width, list(regs))
        return lid

    def speed_limit(self, sign_type: str) -> int:
        rid = self._take("reg")
        self.relations[rid] = RelationSpec([], (("sign_type", sign_type), ("subtype", "speed_limit"),
                                                ("type", "regulatory_element")))
        return rid

    def right_of_way(self, priority: Sequence[int], yield_: Sequence[int], ref_line: int) -> int:
        """A right_of_way element; it is also added to the regulatory elements of its lanelets."""
        rid = self._take("reg")
        members = [("way", ref_line, "ref_line")]
        members += [("relation", p, "right_of_way") for p in priority]
        members += [("relation", y, "yield") for y in yield_]
        self.relations[rid] = RelationSpec(members, (("subtype", "right_of_way"), ("type", "regulatory_element")))
        for lid in (*priority, *yield_):
            self.lanelets[lid].regs.append(rid)
        return rid

    def all_way_stop(self, yield_: Sequence[int], ref_lines: Sequence[int]) -> int:
        """An all_way_stop element over the approach lanelets ``yield_`` (stop lines ``ref_lines``);
        it is also added to the regulatory elements of its lanelets."""
        rid = self._take("reg")
        members = [("way", r, "ref_line") for r in ref_lines] + [("relation", y, "yield") for y in yield_]
        self.relations[rid] = RelationSpec(members, (("subtype", "all_way_stop"), ("type", "regulatory_element")))
        for lid in yield_:
            self.lanelets[lid].regs.append(rid)
        return rid

    def area(self, outer: Sequence[int], subtype: str = "keepout") -> int:
        aid = self._take("area")
        self.relations[aid] = RelationSpec([("way", w, "outer") for w in outer],
                                           (("location", "urban"), ("subtype", subtype), ("type", "multipolygon")))
        return aid

    # ---- output -------------------------------------------------------------------------------
    def osm_text(self) -> str:
        proj = Projector()
        ids = sorted(self.nodes)
        xy = np.array([self.nodes[i] for i in ids], dtype=float).reshape(-1, 2)
        lat, lon = proj.inverse(xy[:, 0], xy[:, 1])
        out = ['<?xml version="1.0"?>', '<osm version="0.6" generator="lanelet2">']
        for nid, la, lo in zip(ids, np.atleast_1d(lat), np.atleast_1d(lon)):
            out.append(f'  <node id="{nid}" visible="true" version="1" lat="{_deg(la)}" lon="{_deg(lo)}" />')
        for wid in sorted(self.ways):
            w = self.ways[wid]
            out.append(f'  <way id="{wid}" visible="true" version="1">')
            out += [f'    <nd ref="{n}" />' for n in w.nodes]
            out += [f'    <tag k="{k}" v="{v}" />' for k, v in w.tags]
            out.append("  </way>")
        for lid in sorted(self.lanelets):
            ll = self.lanelets[lid]
            out.append(f'  <relation id="{lid}" visible="true" version="1">')
            out.append(f'    <member type="way" ref="{ll.left}" role="left" />')
            if ll.right is not None:
                out.append(f'    <member type="way" ref="{ll.right}" role="right" />')
            out += [f'    <member type="relation" ref="{r}" role="regulatory_element" />' for r in ll.regs]
            out += [f'    <tag k="{k}" v="{v}" />' for k, v in ll.tags]
            out.append("  </relation>")
        for rid in sorted(self.relations):
            rel = self.relations[rid]
            out.append(f'  <relation id="{rid}" visible="true" version="1">')
            out += [f'    <member type="{t}" ref="{r}" role="{role}" />' for t, r, role in rel.members]
            out += [f'    <tag k="{k}" v="{v}" />' for k, v in rel.tags]
            out.append("  </relation>")
        out.append("</osm>")
        return "\n".join(out) + "\n"

    def write(self, folder: Path) -> Path:
        folder.mkdir(parents=True, exist_ok=True)
        path = folder / f"{self.name}.osm"
        path.write_text(self.osm_text())
        return path

    # ---- ground truth helpers -----------------------------------------------------------------
    @property
    def vehicle_lanelets(self) -> list[int]:
        return [lid for lid, ll in self.lanelets.items() if ll.centre is not None]

    def way_xy(self, wid: int) -> np.ndarray:
        return np.array([self.nodes[n] for n in self.ways[wid].nodes], dtype=float)


def _deg(v: float) -> str:
    return format(float(v), ".12g")


# ---- geometry ---------------------------------------------------------------------------------
def line(a: Sequence[float], b: Sequence[float], n: int) -> np.ndarray:
    """``n`` evenly spaced points from ``a`` to ``b``."""
    t = np.linspace(0.0, 1.0, n)[:, None]
    return (1 - t) * np.asarray(a, float) + t * np.asarray(b, float)


def bezier(p0: Sequence[float], p1: Sequence[float], p2: Sequence[float], p3: Sequence[float], n: int) -> np.ndarray:
    t = np.linspace(0.0, 1.0, n)[:, None]
    p0, p1, p2, p3 = (np.asarray(p, float) for p in (p0, p1, p2, p3))
    return (1 - t) ** 3 * p0 + 3 * t * (1 - t) ** 2 * p1 + 3 * t ** 2 * (1 - t) * p2 + t ** 3 * p3


def arc(centre: Sequence[float], radius: float, a0: float, a1: float, n: int) -> np.ndarray:
    """Counter-clockwise arc from angle ``a0`` to ``a1`` (radians)."""
    a = np.linspace(a0, a1, n)
    return np.column_stack([centre[0] + radius * np.cos(a), centre[1] + radius * np.sin(a)])


def offset(pts: np.ndarray, d: float) -> np.ndarray:
    """Offset a polyline by ``d`` to its left (negative: right), vertex normals from central differences."""
    tan = np.gradient(pts, axis=0)
    tan /= np.hypot(tan[:, 0], tan[:, 1])[:, None]
    normal = np.column_stack([-tan[:, 1], tan[:, 0]])
    return pts + d * normal


def dense(pts: np.ndarray, step: float = 0.1) -> np.ndarray:
    """The polyline resampled every ~``step`` metres (vertices kept)."""
    out = [pts[:1]]
    for a, b in zip(pts[:-1], pts[1:]):
        n = max(1, int(math.ceil(np.hypot(*(b - a)) / step)))
        t = np.linspace(0.0, 1.0, n + 1)[1:, None]
        out.append(a + t * (b - a))
    return np.concatenate(out)


def _rot(v: Sequence[float], angle: float) -> np.ndarray:
    c, s = math.cos(angle), math.sin(angle)
    return np.array([c * v[0] - s * v[1], s * v[0] + c * v[1]])


def _strip(m: TinyMap, centre: np.ndarray, width: float, left_tags: Tags, right_tags: Tags,
           left_ends: tuple[int | None, int | None] = (None, None),
           right_ends: tuple[int | None, int | None] = (None, None),
           regs: Sequence[int] = ()) -> int:
    """A lanelet of constant ``width`` around ``centre`` with new bound ways (end nodes may be shared)."""
    left = m.way(m.bound(offset(centre, width / 2), *left_ends), left_tags)
    right = m.way(m.bound(offset(centre, -width / 2), *right_ends), right_tags)
    return m.lanelet(left, right, centre, width, regs=regs)


def _ends(m: TinyMap, lid: int) -> tuple[int, int, int, int]:
    """(left first, left last, right first, right last) node ids of a lanelet drawn by :func:`_strip`."""
    ll = m.lanelets[lid]
    lw, rw = m.ways[ll.left].nodes, m.ways[ll.right].nodes
    return lw[0], lw[-1], rw[0], rw[-1]


# ---- the maps ---------------------------------------------------------------------------------
STRAIGHT_WIDTH = 3.5
STRAIGHT_HEADING = math.radians(30.0)
STRAIGHT_START = (200.0, 50.0)


def straight() -> TinyMap:
    """Two lanelets in a chain along a 30-degree heading: 100 m then 60 m, 3.5 m wide, 25 mph."""
    m = TinyMap("straight")
    u = np.array([math.cos(STRAIGHT_HEADING), math.sin(STRAIGHT_HEADING)])
    p0 = np.array(STRAIGHT_START)
    speed = m.speed_limit("25mph")
    a = _strip(m, line(p0, p0 + 100 * u, 11), STRAIGHT_WIDTH, SOLID, CURB, regs=[speed])
    _, ll, _, rl = _ends(m, a)
    b = _strip(m, line(p0 + 100 * u, p0 + 160 * u, 7), STRAIGHT_WIDTH, SOLID, CURB,
               left_ends=(ll, None), right_ends=(rl, None), regs=[speed])
    m.successors = {a: (b,), b: ()}
    return m


def two_lanes() -> TinyMap:
    """Two 80 m two-lane pairs, 3.5 m lanes: one sharing a dashed middle way, one sharing a solid one."""
    m = TinyMap("two_lanes_dashed")
    w = 3.5
    for y0, middle_tags in ((-40.0, DASHED), (-10.0, SOLID)):
        x0 = 100.0
        c_right = line((x0, y0), (x0 + 80, y0), 9)
        c_left = line((x0, y0 + w), (x0 + 80, y0 + w), 9)
        middle = m.way(m.bound(offset(c_right, w / 2)), middle_tags)
        outer_right = m.way(m.bound(offset(c_right, -w / 2)), CURB)
        outer_left = m.way(m.bound(offset(c_left, w / 2)), SOLID)
        r = m.lanelet(middle, outer_right, c_right, w)
        left = m.lanelet(outer_left, middle, c_left, w)
        m.successors.update({r: (), left: ()})
    return m


MERGE_WIDTH = 3.5


def merge() -> TinyMap:
    """Main lanelet and a side lanelet converging onto the same end nodes, then one lanelet; side yields."""
    m = TinyMap("merge")
    w = MERGE_WIDTH
    x0, y0 = 300.0, -200.0
    main = _strip(m, line((x0, y0), (x0 + 80, y0), 9), w, SOLID, CURB)
    ml0, ml1, mr0, mr1 = _ends(m, main)
    side_c = bezier((x0, y0 - 22), (x0 + 30, y0 - 22), (x0 + 50, y0), (x0 + 80, y0), 33)
    side = _strip(m, side_c, w, CURB, CURB, left_ends=(None, ml1), right_ends=(None, mr1))
    after = _strip(m, line((x0 + 80, y0), (x0 + 140, y0), 7), w, SOLID, CURB,
                   left_ends=(ml1, None), right_ends=(mr1, None))
    stop = m.way([m.node((x0 + 40, y0 - 13)), m.node((x0 + 44, y0 - 16.5))], VIRTUAL)
    m.right_of_way(priority=[main], yield_=[side], ref_line=stop)
    m.successors = {main: (after,), side: (after,), after: ()}
    return m


def diverge() -> TinyMap:
    """One lanelet followed by two lanelets starting at its end cross-section (straight on, bend right)."""
    m = TinyMap("diverge")
    w = 3.5
    x0, y0 = -300.0, 150.0
    before = _strip(m, line((x0, y0), (x0 + 80, y0), 9), w, SOLID, CURB)
    _, bl1, _, br1 = _ends(m, before)
    straight_on = _strip(m, line((x0 + 80, y0), (x0 + 160, y0), 9), w, SOLID, CURB,
                         left_ends=(bl1, None), right_ends=(br1, None))
    bend = _strip(m, bezier((x0 + 80, y0), (x0 + 110, y0), (x0 + 130, y0 - 22), (x0 + 160, y0 - 22), 33), w,
                  CURB, CURB, left_ends=(bl1, None), right_ends=(br1, None))
    m.successors = {before: (bend, straight_on), straight_on: (), bend: ()}
    return m


def merge_then_diverge(gap: float = 1.0) -> TinyMap:
    """A side lanelet merging into a main one, a ``gap`` m lanelet, then a diverge (straight on, bend
    right): two junctions joined by a very short road, as on FT's ring; the side yields to the main."""
    m = TinyMap(f"merge_then_diverge_{gap:g}")
    w = MERGE_WIDTH
    x0, y0 = 300.0, 200.0
    main = _strip(m, line((x0, y0), (x0 + 80, y0), 9), w, SOLID, CURB)
    ml0, ml1, mr0, mr1 = _ends(m, main)
    side_c = bezier((x0, y0 - 22), (x0 + 30, y0 - 22), (x0 + 50, y0), (x0 + 80, y0), 33)
    side = _strip(m, side_c, w, CURB, CURB, left_ends=(None, ml1), right_ends=(None, mr1))
    x1 = x0 + 80 + gap
    short = _strip(m, line((x0 + 80, y0), (x1, y0), 3), w, SOLID, CURB, left_ends=(ml1, None), right_ends=(mr1, None))
    _, sl1, _, sr1 = _ends(m, short)
    straight_on = _strip(m, line((x1, y0), (x1 + 80, y0), 9), w, SOLID, CURB,
                         left_ends=(sl1, None), right_ends=(sr1, None))
    bend = _strip(m, bezier((x1, y0), (x1 + 30, y0), (x1 + 50, y0 - 22), (x1 + 80, y0 - 22), 33), w,
                  CURB, CURB, left_ends=(sl1, None), right_ends=(sr1, None))
    stop = m.way([m.node((x0 + 40, y0 - 13)), m.node((x0 + 44, y0 - 16.5))], VIRTUAL)
    m.right_of_way(priority=[main], yield_=[side], ref_line=stop)
    m.successors = {main: (short,), side: (short,), short: (straight_on, bend), straight_on: (), bend: ()}
    return m


RING_CENTRE = (-150.0, -250.0)
RING_RADIUS = 15.0
RING_WIDTH = 4.0
RING_ARMS_DEG = (0.0, 120.0, 240.0)
RING_DELTA_DEG = 35.0  # exits leave at arm - delta, entries merge at arm + delta (counter-clockwise ring)
ARM_OFFSET = 4.0  # lateral offset of the entry/exit centre lines from the arm axis
ARM_LENGTH = 60.0


@dataclass(frozen=True)
class RoundaboutIds:
    section: tuple[int, ...]  # ring lanelet from arm - delta to arm + delta (entry merges at its end)
    gap: tuple[int, ...]  # ring lanelet from arm + delta to next arm - delta
    entry: tuple[int, ...]
    exit: tuple[int, ...]
    right_of_way: tuple[int, ...]


def roundabout_ids() -> RoundaboutIds:
    n = len(RING_ARMS_DEG)
    lid = lambda k: tuple(30000 + k * n + i for i in range(n))  # noqa: E731
    return RoundaboutIds(lid(0), lid(1), lid(2), lid(3), tuple(50000 + i for i in range(n)))


def roundabout(delta_deg: float = RING_DELTA_DEG, name: str = "roundabout") -> TinyMap:
    """A single-lane three-arm roundabout, ring radius 15 m, 4 m lanes; each entry yields to the ring.
    ``delta_deg``: the exits leave the ring this far before their arm and the entries merge this far
    after it (counter-clockwise)."""
    m = TinyMap(name)
    c = np.array(RING_CENTRE)
    n = len(RING_ARMS_DEG)
    th = [math.radians(a) for a in RING_ARMS_DEG]
    d = math.radians(delta_deg)
    w = RING_WIDTH
    r_in, r_out = RING_RADIUS - w / 2, RING_RADIUS + w / 2
    # cross-section nodes on the ring: (inner = left, outer = right) at arm - delta and arm + delta
    xs_exit = [(m.node(c + r_in * np.array([math.cos(t - d), math.sin(t - d)])),
                m.node(c + r_out * np.array([math.cos(t - d), math.sin(t - d)]))) for t in th]
    xs_entry = [(m.node(c + r_in * np.array([math.cos(t + d), math.sin(t + d)])),
                 m.node(c + r_out * np.array([math.cos(t + d), math.sin(t + d)]))) for t in th]

    def ring(a0: float, a1: float, start: tuple[int, int], end: tuple[int, int]) -> int:
        k = max(3, int(math.ceil(math.degrees(a1 - a0) / 5.0)) + 1)
        centre = arc(c, RING_RADIUS, a0, a1, k)
        left = m.way(m.bound(arc(c, r_in, a0, a1, k), start[0], end[0]), SOLID)
        right = m.way(m.bound(arc(c, r_out, a0, a1, k), start[1], end[1]), CURB)
        return m.lanelet(left, right, centre, w)

    section = [ring(th[i] - d, th[i] + d, xs_exit[i], xs_entry[i]) for i in range(n)]
    gap = [ring(th[i] + d, th[(i + 1) % n] - d + (2 * math.pi if i == n - 1 else 0.0), xs_entry[i],
                xs_exit[(i + 1) % n]) for i in range(n)]
    entry, exit_ = [], []
    for i, t in enumerate(th):
        u = np.array([math.cos(t), math.sin(t)])
        nrm = np.array([-u[1], u[0]])
        p_end = c + RING_RADIUS * np.array([math.cos(t + d), math.sin(t + d)])
        tan_end = _rot(np.array([math.cos(t + d), math.sin(t + d)]), math.pi / 2)
        centre = bezier(c + ARM_LENGTH * u + ARM_OFFSET * nrm, c + 35 * u + ARM_OFFSET * nrm,
                        p_end - 5 * tan_end, p_end, 41)
        entry.append(_strip(m, centre, w, SOLID, CURB, left_ends=(None, xs_entry[i][0]),
                            right_ends=(None, xs_entry[i][1])))
    for i, t in enumerate(th):
        u = np.array([math.cos(t), math.sin(t)])
        nrm = np.array([-u[1], u[0]])
        p_start = c + RING_RADIUS * np.array([math.cos(t - d), math.sin(t - d)])
        tan_start = _rot(np.array([math.cos(t - d), math.sin(t - d)]), math.pi / 2)
        centre = bezier(p_start, p_start + 5 * tan_start, c + 35 * u - ARM_OFFSET * nrm,
                        c + ARM_LENGTH * u - ARM_OFFSET * nrm, 41)
        exit_.append(_strip(m, centre, w, SOLID, CURB, left_ends=(xs_exit[i][0], None),
                            right_ends=(xs_exit[i][1], None)))
    for i, t in enumerate(th):
        # the entry's stop line, a few metres before its merge point
        k = 30
        lw, rw = m.ways[m.lanelets[entry[i]].left].nodes, m.ways[m.lanelets[entry[i]].right].nodes
        stop = m.way([m.node(m.nodes[lw[k]]), m.node(m.nodes[rw[k]])], VIRTUAL)
        m.right_of_way(priority=[section[i]], yield_=[entry[i]], ref_line=stop)
    m.successors = {}
    for i in range(n):
        m.successors[section[i]] = (gap[i],)
        m.successors[entry[i]] = (gap[i],)
        m.successors[gap[i]] = tuple(sorted((section[(i + 1) % n], exit_[(i + 1) % n])))
        m.successors[exit_[i]] = ()
    ids = roundabout_ids()
    assert (tuple(section), tuple(gap), tuple(entry), tuple(exit_)) == (ids.section, ids.gap, ids.entry, ids.exit)
    return m


@dataclass(frozen=True)
class CrossroadsIds:
    """The lanelets of :func:`crossroads` by arm (w, s, e, n) and role."""

    w_through: int  # approach from the west, right lane: priority road 1 (west -> east)
    w_left: int  # approach from the west, left lane: turns left (north), yields
    s_through: int  # approach from the south, right lane: priority road 2 (south -> north)
    s_left: int  # approach from the south, left lane: turns left (west), yields
    e_in: int  # approach from the east (straight on, west), yields
    n_in: int  # approach from the north (straight on, south), yields
    w_e: int  # passage west -> east (priority road 1)
    w_n: int  # passage west -> north (left turn)
    s_n: int  # passage south -> north (priority road 2)
    s_w: int  # passage south -> west (left turn)
    e_w: int  # passage east -> west
    n_s: int  # passage north -> south
    e_out: int
    n_out: int
    w_out: int
    s_out: int
    right_of_way: tuple[int, ...]  # (w_left, s_left, e_in, n_in yield)


CROSS_CENTRE = (600.0, 600.0)
CROSS_HALF = 12.0  # the junction box: +- this around the centre (m)
CROSS_ARM = 60.0  # approaches and exits reach this far from the centre (m)
CROSS_WIDTH = 3.5


def crossroads(all_way_stop: bool = False) -> tuple[TinyMap, CrossroadsIds]:
    """A four-arm junction whose two priority roads cross each other, the GL pattern: priority road 1
    runs west -> east, priority road 2 south -> north (through lanes, passages ``w_e`` and ``s_n``). The
    west and south approaches have a second, left-turn lane beside the through lane (one SUMO edge
    carries lanelets of both roles); each left turn yields to the other priority road, the east and
    north approaches (straight on) yield too: four yielding lanes with stop lines. The yields go round
    (the west approach yields to the south one, the south approach to the west one), which one
    priority per edge cannot say. Lanes 3.5 m, right-hand traffic, junction box 24 m. With
    ``all_way_stop`` the junction is an all-way stop instead (one element over all six approach lanes,
    no right_of_way elements; ``right_of_way`` then holds that element's id). Returns the map and
    its lanelet ids."""
    m = TinyMap("crossroads")
    c = np.array(CROSS_CENTRE)
    w, h, arm = CROSS_WIDTH, CROSS_HALF, CROSS_ARM
    n_pts = 9

    def pt(x: float, y: float) -> np.ndarray:
        return c + np.array([x, y])

    def pair(a0: np.ndarray, a1: np.ndarray, left_of: np.ndarray) -> tuple[int, int]:
        """Two same-direction approach lanes from ``a0`` to ``a1`` (right lane centre line), the left one
        ``left_of`` (a unit vector to the driver's left) beside it, sharing their middle way."""
        c_right = line(a0, a1, n_pts)
        c_left = c_right + w * left_of
        middle = m.way(m.bound(c_right + w / 2 * left_of), SOLID)
        right = m.lanelet(middle, m.way(m.bound(c_right - w / 2 * left_of), CURB), c_right, w)
        left = m.lanelet(m.way(m.bound(c_left + w / 2 * left_of), SOLID), middle, c_left, w)
        return right, left

    def single(a0: np.ndarray, a1: np.ndarray) -> int:
        return _strip(m, line(a0, a1, n_pts), w, SOLID, CURB)

    east, north = np.array([1.0, 0.0]), np.array([0.0, 1.0])
    # approaches (end at the junction box), then exits (start there)
    w_through, w_left = pair(pt(-arm, -1.5 * w), pt(-h, -1.5 * w), north)
    s_through, s_left = pair(pt(1.5 * w, -arm), pt(1.5 * w, -h), -east)
    e_in = single(pt(arm, w / 2), pt(h, w / 2))
    n_in = single(pt(-w / 2, arm), pt(-w / 2, h))
    e_out = single(pt(h, -1.5 * w), pt(arm, -1.5 * w))
    n_out = single(pt(1.5 * w, h), pt(1.5 * w, arm))
    w_out = single(pt(-h, w / 2), pt(-arm, w / 2))
    s_out = single(pt(-w / 2, -h), pt(-w / 2, -arm))

    def passage(src: int, dst: int, centre: np.ndarray) -> int:
        sl0, sl1, sr0, sr1 = _ends(m, src)
        dl0, dl1, dr0, dr1 = _ends(m, dst)
        return _strip(m, centre, w, SOLID, CURB, left_ends=(sl1, dl0), right_ends=(sr1, dr0))

    def turn(a: np.ndarray, da: np.ndarray, b: np.ndarray, db: np.ndarray) -> np.ndarray:
        k = 0.55 * float(np.hypot(*(b - a)))
        return bezier(a, a + k * da, b - k * db, b, 33)

    w_e = passage(w_through, e_out, line(pt(-h, -1.5 * w), pt(h, -1.5 * w), 17))
    s_n = passage(s_through, n_out, line(pt(1.5 * w, -h), pt(1.5 * w, h), 17))
    e_w = passage(e_in, w_out, line(pt(h, w / 2), pt(-h, w / 2), 17))
    n_s = passage(n_in, s_out, line(pt(-w / 2, h), pt(-w / 2, -h), 17))
    w_n = passage(w_left, n_out, turn(pt(-h, -w / 2), east, pt(1.5 * w, h), north))
    s_w = passage(s_left, w_out, turn(pt(w / 2, -h), north, pt(-h, w / 2), -east))

    def stop(lid: int) -> int:
        lw, rw = m.ways[m.lanelets[lid].left].nodes, m.ways[m.lanelets[lid].right].nodes
        return m.way([m.node(m.nodes[lw[-1]]), m.node(m.nodes[rw[-1]])], VIRTUAL)

    approaches = (w_through, w_left, s_through, s_left, e_in, n_in)
    rows = (m.all_way_stop(approaches, [stop(lid) for lid in approaches]),) if all_way_stop else (
        m.right_of_way(priority=[s_n], yield_=[w_left], ref_line=stop(w_left)),
        m.right_of_way(priority=[w_e], yield_=[s_left], ref_line=stop(s_left)),
        m.right_of_way(priority=[s_n], yield_=[e_in], ref_line=stop(e_in)),
        m.right_of_way(priority=[w_e], yield_=[n_in], ref_line=stop(n_in)),
    )
    m.successors = {w_through: (w_e,), w_left: (w_n,), s_through: (s_n,), s_left: (s_w,), e_in: (e_w,),
                    n_in: (n_s,), w_e: (e_out,), w_n: (n_out,), s_n: (n_out,), s_w: (w_out,), e_w: (w_out,),
                    n_s: (s_out,), e_out: (), n_out: (), w_out: (), s_out: ()}
    return m, CrossroadsIds(w_through, w_left, s_through, s_left, e_in, n_in, w_e, w_n, s_n, s_w, e_w, n_s,
                            e_out, n_out, w_out, s_out, rows)


REVERSED_LEN = 50.0


def reversed_bounds() -> TinyMap:
    """Driving direction +x everywhere, 3.5 m lanes, 50 m lanelets.

    * 30000: both bound ways drawn against the driving direction (towards -x); its ``left`` member is
      the geometric-left way (y + 1.75), as in the INTERACTION maps.
    * 30001 (successor of 30000): only its right bound way is drawn backwards.
    * 30002: the left neighbour of 30000, drawn normally; its right bound is 30000's left way (dashed,
      hence drawn backwards for 30002 too), so 30000 and 30002 form one two-lane bundle.
    """
    m = TinyMap("reversed_bounds")
    w = 3.5
    x0, y0 = 50.0, 400.0
    ca = line((x0, y0), (x0 + REVERSED_LEN, y0), 6)
    cb = line((x0 + REVERSED_LEN, y0), (x0 + 2 * REVERSED_LEN, y0), 6)
    cc = line((x0, y0 + w), (x0 + REVERSED_LEN, y0 + w), 6)
    la, ra = m.bound(offset(ca, w / 2)), m.bound(offset(ca, -w / 2))
    lb = m.bound(offset(cb, w / 2), first=la[-1])
    rb = m.bound(offset(cb, -w / 2), first=ra[-1])
    shared = m.way(la[::-1], DASHED)
    a = m.lanelet(shared, m.way(ra[::-1], CURB), ca, w)
    b = m.lanelet(m.way(lb, SOLID), m.way(rb[::-1], CURB), cb, w)
    c = m.lanelet(m.way(m.bound(offset(cc, w / 2)), SOLID), shared, cc, w)
    m.successors = {a: (b,), b: (), c: ()}
    return m


#: name -> factory of every committed map
FACTORIES: dict[str, Callable[[], TinyMap]] = {
    "straight": straight,
    "two_lanes_dashed": two_lanes,
    "merge": merge,
    "diverge": diverge,
    "roundabout": roundabout,
    "reversed_bounds": reversed_bounds,
}


def build(name: str) -> TinyMap:
    return FACTORIES[name]()


def map_path(name: str) -> Path:
    return MAPS_DIR / f"{name}.osm"


def write_all(folder: Path = MAPS_DIR) -> list[Path]:
    return [f().write(folder) for f in FACTORIES.values()]


if __name__ == "__main__":
    for p in write_all():
        print(p)
