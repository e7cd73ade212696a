"""Our map reader (:mod:`converters.lanelet2`) against the official ``lanelet2`` package (PyPI, 1.2.3).

On every shared INTERACTION map both readers are given the same file and the same origin (INTERACTION:
lat 0, lon 0; lanelet2: ``UtmProjector(Origin(0, 0))``) and must agree on

* the lanelets (same ids), their bound ways and the orientation of both bounds, node by node;
* the projected coordinates of every node (within 1 cm; measured: below 1e-9 m on all six maps, also
  for origins in the neighbouring UTM zone and in the southern hemisphere);
* the regulatory elements (same ids and subtypes; for ``right_of_way`` the same priority and yield
  lanelets and the same ``ref_line``), the elements each lanelet references, the lanelet subtype,
  ``one_way`` and speed limit;
* the centre lines, see :func:`test_centre_lines_are_built_from_the_same_bounds` and
  :func:`test_converter_centre_lines_against_lanelet2` for what "the same" can mean there.

What lanelet2 itself rejects or repairs is stated by the tests: it loads the six shared maps
without a single error; it inverts many bound ways (our reader flips exactly the same ones, see
``INVERTED``); on the hand-made defect maps it reports errors and keeps a lanelet with an empty bound
where our reader refuses the map, and it drops the same regulatory element members as ours.
"""

from __future__ import annotations

import functools
from pathlib import Path

import numpy as np
import pytest

lanelet2 = pytest.importorskip(
    "lanelet2", reason="the official lanelet2 package is not installed (dev extra: pip install -e .[dev])"
)
from lanelet2.io import Origin as L2Origin  # noqa: E402
from lanelet2.projection import UtmProjector  # noqa: E402

import maps_factory as mf  # noqa: E402
from converters.lanelet2 import LaneletMap, Origin, read_lanelet_map  # noqa: E402
from shail_sumo.errors import MapError  # noqa: E402

from shared_data import DATA  # noqa: E402

CM = 0.01


MAPS = DATA / "maps"
SHARED = ("DR_CHN_Merging_ZS", "DR_DEU_Merging_MT", "DR_USA_Intersection_EP0", "DR_USA_Intersection_MA",
          "DR_USA_Roundabout_EP", "DR_USA_Roundabout_FT")


def _shared_maps(fn):
    """Mark a test as needing the INTERACTION maps and parametrise it over the six shared maps."""
    fn = pytest.mark.parametrize("name", SHARED)(fn)
    fn = pytest.mark.skipif(not MAPS.is_dir(), reason=f"INTERACTION maps not found in {MAPS} "
                            "(set SHAIL_SUMO_DATA_ROOT to the folder holding maps/)")(fn)
    return pytest.mark.dataset(fn)


def _load_l2(path: Path, lat: float = 0.0, lon: float = 0.0):
    """lanelet2's map and its list of load errors (``loadRobust`` keeps going where ``load`` raises)."""
    return lanelet2.io.loadRobust(str(path), UtmProjector(L2Origin(lat, lon)))


@functools.lru_cache(maxsize=None)
def _pair(name: str) -> tuple[LaneletMap, object, tuple[str, ...]]:
    """(our map, lanelet2's map, lanelet2's errors) of one shared map, loaded once per session."""
    path = MAPS / f"{name}.osm"
    if not path.is_file():
        pytest.skip(f"INTERACTION map {path} not found")
    l2, errors = _load_l2(path)
    return read_lanelet_map(path), l2, tuple(errors)


def _xy(linestring) -> np.ndarray:
    return np.array([[p.x, p.y] for p in linestring], dtype=float).reshape(-1, 2)


def _ids(primitives) -> list[int]:
    return [p.id for p in primitives]


def _point_to_polyline(p: np.ndarray, xy: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Distance of every point of ``p`` (m, 2) to the polyline ``xy`` (n, 2), and the unit direction of
    the nearest segment."""
    a, b = xy[:-1][None], xy[1:][None]
    ab = b - a
    len2 = np.maximum(np.sum(ab * ab, axis=2), 1e-18)
    u = np.clip(np.sum((p[:, None] - a) * ab, axis=2) / len2, 0.0, 1.0)
    d = np.hypot(*(a + u[..., None] * ab - p[:, None]).transpose(2, 0, 1))
    k = np.argmin(d, axis=1)
    t = ab[0, k] / np.sqrt(len2[0, k])[:, None]
    return d[np.arange(len(p)), k], t


def _hausdorff(a: np.ndarray, b: np.ndarray) -> float:
    return float(max(_point_to_polyline(a, b)[0].max(), _point_to_polyline(b, a)[0].max()))


def _our_centre(lt) -> np.ndarray:
    """The centre line the converter builds for a lanelet (the bounds paired at equal length fractions,
    the midpoint projected onto both bounds, every 0.5 m): our reader itself has none."""
    from converters.network import NetworkConfig, _sample_unit

    return _sample_unit([lt], NetworkConfig()).centres[0]


# ----------------------------------------------------------------------------------------------
# shared maps: loading, lanelets, projection
# ----------------------------------------------------------------------------------------------
@_shared_maps
def test_lanelet2_loads_the_shared_map_without_errors_and_finds_the_same_lanelets(name: str) -> None:
    """lanelet2 rejects nothing on any shared map (``loadRobust`` returns no error); it keeps the same
    lanelets, all ways, and turns the multipolygons into areas, which our reader skips and counts."""
    ours, l2, errors = _pair(name)
    assert errors == ()
    assert {lt.id for lt in l2.laneletLayer} == set(ours.lanelets)
    assert {w.id for w in l2.lineStringLayer} == set(ours.ways)
    assert len(l2.areaLayer) == ours.skipped.get("area", 0)
    assert set(ours.skipped) <= {"area"} and ours.warnings == ()


@_shared_maps
def test_same_projected_coordinates(name: str) -> None:
    """Every node within 1 cm (measured: < 1e-9 m, both are UTM zone 31N minus the origin)."""
    ours, l2, _ = _pair(name)
    pts = {p.id: (p.x, p.y) for p in l2.pointLayer}
    assert set(pts) == set(ours.node_xy)
    ids = sorted(pts)
    d = np.hypot(*(np.array([pts[i] for i in ids]) - np.array([ours.node_xy[i] for i in ids])).T)
    assert d.max() < CM, f"node {ids[int(np.argmax(d))]} is {d.max():.3f} m apart"


@_shared_maps
@pytest.mark.parametrize("lat, lon", [(0.005, -0.003), (-0.005, 0.002)])
def test_same_projected_coordinates_for_other_origins(name: str, lat: float, lon: float) -> None:
    """An origin west of 0 deg puts the map in UTM zone 30 (its nodes lie in zone 31), one south of the
    equator in the southern hemisphere (its nodes lie north): both readers use the origin's zone and
    hemisphere for every node and agree within 1 cm (measured: < 1e-9 m)."""
    path = MAPS / f"{name}.osm"
    l2, errors = _load_l2(path, lat, lon)
    ours = read_lanelet_map(path, origin=Origin(lat, lon))
    assert errors == []
    d = max(np.hypot(p.x - ours.node_xy[p.id][0], p.y - ours.node_xy[p.id][1]) for p in l2.pointLayer)
    assert d < CM


# ----------------------------------------------------------------------------------------------
# shared maps: bounds
# ----------------------------------------------------------------------------------------------
#: lanelets whose (left, right) bound way lanelet2 inverts on loading, i.e. the way is drawn against the
#: driving direction: lanelet2 repairs those on every shared map (the counts here, the ids in the test).
INVERTED = {
    "DR_CHN_Merging_ZS": (1, 10),
    "DR_DEU_Merging_MT": (9, 10),
    "DR_USA_Intersection_EP0": (25, 22),
    "DR_USA_Intersection_MA": (12, 3),
    "DR_USA_Roundabout_EP": (20, 22),
    "DR_USA_Roundabout_FT": (6, 9),
}


def _assert_same_bounds(ours: LaneletMap, l2) -> tuple[set[int], set[int]]:
    """Same bound ways, node sequences and coordinates (1 cm) for every lanelet; returns the lanelets
    whose left / right way lanelet2 inverted, after checking that ours flipped exactly those."""
    inv_left, inv_right = set(), set()
    for lid, lt in ours.lanelets.items():
        ll = l2.laneletLayer[lid]
        for side, mine, theirs in (("left", lt.left, ll.leftBound), ("right", lt.right, ll.rightBound)):
            assert theirs.id == mine.id, f"lanelet {lid}: {side} bound is way {theirs.id} in lanelet2, {mine.id} in ours"
            assert tuple(_ids(theirs)) == mine.nodes, f"lanelet {lid}: {side} bound nodes or orientation differ"
            err = float(np.abs(_xy(theirs) - mine.xy).max())
            assert err < CM, f"lanelet {lid}: {side} bound is {err:.3f} m off"
            flipped = mine.nodes != ours.ways[mine.id].nodes
            assert theirs.inverted() == flipped, f"lanelet {lid}: {side} bound inverted by only one reader"
            if flipped:
                (inv_left if side == "left" else inv_right).add(lid)
    return inv_left, inv_right


@_shared_maps
def test_same_bound_ways_orientation_and_coordinates(name: str) -> None:
    """Both bounds of every lanelet: the same way, the same node order (orientation) and coordinates
    within 1 cm (measured: < 1e-9 m). lanelet2 never inverts a whole lanelet here; it inverts the bound
    ways drawn against the driving direction (``INVERTED``), and ours flips exactly the same ways."""
    ours, l2, _ = _pair(name)
    inv_left, inv_right = _assert_same_bounds(ours, l2)
    assert not any(ll.inverted() for ll in l2.laneletLayer)
    assert (len(inv_left), len(inv_right)) == INVERTED[name]


# ----------------------------------------------------------------------------------------------
# shared maps: centre lines
# ----------------------------------------------------------------------------------------------
@_shared_maps
def test_centre_lines_are_built_from_the_same_bounds(name: str) -> None:
    """lanelet2's ``centerline`` is a polyline through midpoints of one left and one right bound *node*
    (it walks both bounds, each step pairing the nearest node ahead on either side whose connection
    crosses no bound). This holds within 1 cm with our oriented bounds: its ends are the midpoints of our
    bounds' ends, and every vertex the midpoint of our left node i and right node j, i and j never going
    back (measured: < 1e-9 m on every lanelet of every map)."""
    ours, l2, _ = _pair(name)
    for lid, lt in ours.lanelets.items():
        c = _xy(l2.laneletLayer[lid].centerline)
        left, right = lt.left.xy, lt.right.xy
        assert np.hypot(*(c[0] - (left[0] + right[0]) / 2)) < CM, f"lanelet {lid}: centre lines start apart"
        assert np.hypot(*(c[-1] - (left[-1] + right[-1]) / 2)) < CM, f"lanelet {lid}: centre lines end apart"
        mids = (left[:, None, :] + right[None, :, :]) / 2.0
        last = (0, 0)
        for k, p in enumerate(c):
            d = np.hypot(*(mids - p).transpose(2, 0, 1))
            i, j = np.unravel_index(int(np.argmin(d)), d.shape)
            assert d[i, j] < CM, f"lanelet {lid}: centre vertex {k} is no midpoint of our bound nodes"
            assert i >= last[0] and j >= last[1], f"lanelet {lid}: centre vertex {k} goes back along a bound"
            last = (i, j)


#: Measured Hausdorff distance (m) between the converter's centre line and lanelet2's, per map: (median
#: over lanelets, max over lanelets, lanelet with the max). The assertions allow the max rounded up to
#: the next 5 cm, the median up to the next 1 cm.
CENTRE_HAUSDORFF = {
    "DR_CHN_Merging_ZS": (0.059, 0.402, 30028),
    "DR_DEU_Merging_MT": (0.042, 0.355, 30000),
    "DR_USA_Intersection_EP0": (0.033, 0.869, 30010),
    "DR_USA_Intersection_MA": (0.141, 1.445, 30033),
    "DR_USA_Roundabout_EP": (0.062, 1.624, 30020),
    "DR_USA_Roundabout_FT": (0.154, 1.777, 30045),
}
#: Lanelets with a lanelet2 centre vertex farther from ours than half its chord's along-lane extent plus
#: 1 cm (see the test). All are junction or roundabout lanelets whose bounds are not parallel there (the
#: lane widens to 5-10 m, or one bound turns a corner, at up to 82 deg to the other): between two
#: non-parallel lines "the middle" depends on how points are paired across, and the two constructions
#: pair differently. Measured at those vertices: 3 to 53 cm, and 1.65 m on FT 30016 (a 9 m wide corner).
CENTRE_EXCEPTIONS = {
    "DR_CHN_Merging_ZS": set(),
    "DR_DEU_Merging_MT": set(),
    "DR_USA_Intersection_EP0": {30006, 30007, 30008, 30010, 30033, 30049, 30054},
    "DR_USA_Intersection_MA": {30005, 30006, 30026, 30053},
    "DR_USA_Roundabout_EP": {30011, 30019, 30023, 30025, 30037, 30041, 30043, 30056},
    "DR_USA_Roundabout_FT": {30003, 30016},
}


@_shared_maps
def test_converter_centre_lines_against_lanelet2(name: str) -> None:
    """The converter's centre line (``converters.network``: bounds paired at equal length fractions, the
    midpoint projected onto both bounds, sampled every 0.5 m) is *not* within 1 cm of lanelet2's: the two
    are different constructions, not one computed differently. lanelet2's vertices are midpoints of bound
    node pairs (see the test above), so on the sparse INTERACTION bounds (2 to 23 nodes) they are
    midpoints of chords that run obliquely across the lane. The ends agree exactly; in between
    (measured, ``CENTRE_HAUSDORFF``) the median lanelet differs by 3 to 15 cm, the worst by 0.36 and
    0.40 m on the two merging maps and by 0.87 to 1.78 m on the intersections and roundabouts.

    That the difference is lanelet2's chord midpoints: a chord from left node L to right node R whose
    ends lie ``a`` apart along the lane has its midpoint on the centre line when the bounds are
    parallel, and off it by a * s / 2 where both bounds diverge at slope s. So where the bounds are
    near parallel every lanelet2 vertex lies within a / 2 + 1 cm of our centre line: on every lanelet
    of the merging maps, and on all but the lanelets with non-parallel bounds in ``CENTRE_EXCEPTIONS``."""
    ours, l2, _ = _pair(name)
    h, violating = {}, set()
    for lid, lt in ours.lanelets.items():
        theirs, mine = _xy(l2.laneletLayer[lid].centerline), _our_centre(lt)
        h[lid] = _hausdorff(theirs, mine)
        d, t = _point_to_polyline(theirs, mine)
        left, right = lt.left.xy, lt.right.xy
        mids = (left[:, None, :] + right[None, :, :]) / 2.0
        for k, p in enumerate(theirs):
            e = np.hypot(*(mids - p).transpose(2, 0, 1))
            i, j = np.unravel_index(int(np.argmin(e)), e.shape)
            along = abs(float(np.dot(left[i] - right[j], t[k])))
            if d[k] > along / 2 + CM:
                violating.add(lid)
    median, worst, worst_id = CENTRE_HAUSDORFF[name]
    got_worst = max(h, key=h.get)
    got = (float(np.median(list(h.values()))), h[got_worst], got_worst)
    assert got[0] <= np.ceil(median * 100) / 100 + 1e-9, f"median Hausdorff {got[0]:.3f} m (recorded {median})"
    assert got[1] <= np.ceil(worst * 20) / 20 + 1e-9, f"max Hausdorff {got[1]:.3f} m at {got_worst} (recorded {worst})"
    assert violating <= CENTRE_EXCEPTIONS[name], f"new centre line disagreements: {sorted(violating - CENTRE_EXCEPTIONS[name])}"


# ----------------------------------------------------------------------------------------------
# shared maps: regulatory elements and lanelet attributes
# ----------------------------------------------------------------------------------------------
def _assert_same_right_of_way(ours: LaneletMap, l2) -> None:
    l2_rows = {r.id: r for r in l2.regulatoryElementLayer if isinstance(r, lanelet2.core.RightOfWay)}
    assert set(l2_rows) == {r.id for r in ours.right_of_way}
    for row in ours.right_of_way:
        r = l2_rows[row.id]
        assert sorted(_ids(r.rightOfWayLanelets())) == sorted(row.priority), f"element {row.id}: priority"
        assert sorted(_ids(r.yieldLanelets())) == sorted(row.yield_), f"element {row.id}: yield"
        assert sorted(_ids(r.parameters["ref_line"]) if "ref_line" in r.parameters else []) == sorted(row.ref_lines)


@_shared_maps
def test_same_regulatory_elements_and_members(name: str) -> None:
    """The same element ids and subtypes; ``right_of_way``: the same priority (``rightOfWayLanelets``)
    and yield lanelets and ``ref_line`` ways; every lanelet references the same elements in the same
    order. Our reader keeps the other elements (``speed_limit``, ``all_way_stop``) by subtype only;
    lanelet2 also parses the yield lanelets and ref_lines of ``all_way_stop`` (with repeated ref_lines
    on EP0, MA and EP, one per yield lanelet), which nothing here compares."""
    ours, l2, _ = _pair(name)
    subtype = {r.id: r.attributes["subtype"] for r in l2.regulatoryElementLayer}
    assert subtype == {**{r.id: "right_of_way" for r in ours.right_of_way}, **ours.traffic_signs}
    _assert_same_right_of_way(ours, l2)
    for lid, lt in ours.lanelets.items():
        assert tuple(_ids(l2.laneletLayer[lid].regulatoryElements)) == lt.regulatory_elements, f"lanelet {lid}"


@_shared_maps
def test_same_lanelet_subtype_one_way_and_speed_limit(name: str) -> None:
    """Subtype and ``one_way`` as lanelet2 reads them (the tag, and its traffic rules' ``isOneWay``), and
    the speed limit the traffic rules take from the ``speed_limit`` element's ``sign_type`` (km/h there,
    m/s in ours; '15mph', '80kmh'). lanelet2 ships German rules only; a sign's limit overrides them."""
    ours, l2, _ = _pair(name)
    rules = lanelet2.traffic_rules.create(lanelet2.traffic_rules.Locations.Germany,
                                          lanelet2.traffic_rules.Participants.Vehicle)
    for lid, lt in ours.lanelets.items():
        ll = l2.laneletLayer[lid]
        assert ll.attributes["subtype"] == lt.subtype
        assert (ll.attributes["one_way"] != "no" if "one_way" in ll.attributes else True) == lt.one_way
        assert rules.isOneWay(ll) == lt.one_way, f"lanelet {lid}"
        assert lt.speed_limit is not None, f"lanelet {lid}: every shared lanelet names a speed_limit element"
        assert abs(rules.speedLimit(ll).speedLimit - lt.speed_limit * 3.6) < 1e-6, f"lanelet {lid}"


# ----------------------------------------------------------------------------------------------
# hand-made maps
# ----------------------------------------------------------------------------------------------
@pytest.mark.parametrize("name", sorted(mf.FACTORIES))
def test_tiny_maps_agree(name: str) -> None:
    """The committed hand-made maps: no lanelet2 error, same lanelets, bounds (also ``reversed_bounds``,
    where lanelet2 inverts the left way of 30000 and the right ways of 30000-30002, as ours does),
    coordinates, elements and centre-line construction."""
    path = mf.map_path(name)
    l2, errors = _load_l2(path)
    ours = read_lanelet_map(path)
    assert errors == []
    assert {lt.id for lt in l2.laneletLayer} == set(ours.lanelets)
    inv = _assert_same_bounds(ours, l2)
    if name == "reversed_bounds":
        assert inv == ({30000}, {30000, 30001, 30002})
    _assert_same_right_of_way(ours, l2)
    for lid, lt in ours.lanelets.items():
        ll = l2.laneletLayer[lid]
        assert tuple(_ids(ll.regulatoryElements)) == lt.regulatory_elements
        c = _xy(ll.centerline)
        assert np.hypot(*(c[0] - (lt.left.xy[0] + lt.right.xy[0]) / 2)) < CM
        assert np.hypot(*(c[-1] - (lt.left.xy[-1] + lt.right.xy[-1]) / 2)) < CM


def _merge_with_defect(defect: str) -> mf.TinyMap:
    """The merge map, its right_of_way element 50000 given one defective member (as in test_lanelet2)."""
    m = mf.merge()
    rel = m.relations[50000]
    ref_line = next(ref for t, ref, role in rel.members if role == "ref_line")
    if defect == "way as right_of_way":  # the stop line, also the ref_line, as a priority lanelet
        rel.members = list(rel.members) + [("way", ref_line, "right_of_way")]
    elif defect == "unknown role":
        rel.members = list(rel.members) + [("way", ref_line, "priority")]
    elif defect == "missing yield lanelet":
        rel.members = [(t, 30099 if role == "yield" else r, role) for t, r, role in rel.members]
    return m


@pytest.mark.parametrize("defect", ["way as right_of_way", "unknown role", "missing yield lanelet"])
def test_defective_right_of_way_member(tmp_path: Path, defect: str) -> None:
    """What lanelet2 does with a defective ``right_of_way`` member, against our warnings.

    * a way in the ``right_of_way`` role: lanelet2 reports nothing and keeps the way among the element's
      parameters, but ``rightOfWayLanelets()`` lists only the lanelets; ours warns and drops the member.
      The priority lanelets agree.
    * a member in a role lanelet2 does not define (``priority``): lanelet2 keeps it as a parameter
      silently; ours warns and ignores it. The members agree.
    * a missing yield lanelet: lanelet2 reports errors and drops the element (a right_of_way needs a
      yield lanelet), its lanelets keep naming it; ours warns and drops the element too, its lanelets
      keep naming it too."""
    path = _merge_with_defect(defect).write(tmp_path)
    l2, errors = _load_l2(path)
    ours = read_lanelet_map(path)
    assert len(ours.warnings) == (2 if defect == "missing yield lanelet" else 1)
    _assert_same_right_of_way(ours, l2)
    for lid, lt in ours.lanelets.items():
        assert tuple(_ids(l2.laneletLayer[lid].regulatoryElements)) == lt.regulatory_elements
    params = {r.id: r.parameters for r in l2.regulatoryElementLayer}
    if defect == "way as right_of_way":
        assert errors == []
        assert sorted(_ids(params[50000]["right_of_way"])) == sorted([30000, 10006])
        assert {type(p).__name__ for p in params[50000]["right_of_way"]} == {"ConstLanelet", "ConstLineString3d"}
    elif defect == "unknown role":
        assert errors == [] and _ids(params[50000]["priority"]) == [10006]
    else:
        assert "Relation references nonexistent relation 30099" in "\n".join(errors)
        assert "A maneuver must refer to at least one lanelet that has to yield" in "\n".join(errors)
        assert params == {} and ours.right_of_way == ()


#: defect -> (lanelet2's error lines, the lanelet2 lanelet that keeps an empty or 1-node bound, our MapError)
BROKEN = {
    "missing way": (["Relation has nonexistent member 19999", "Lanelet has not exactly one right border"],
                    (30001, "right", 0), "lanelet 30001 right bound references missing way 19999"),
    "missing node": (["Way references nonexisting points", "Ways must have at least one point"],
                     (30000, "right", 0), "way 10001 references missing node 1999"),
    "no bound": (["Lanelet has not exactly one right border"], (30000, "right", 0),
                 "lanelet 30000 lacks a left or right bound"),
    "short bound": ([], (30000, "left", 1), "lanelet 30000 has a bound with fewer than 2 nodes"),
}


def _broken_straight(what: str) -> mf.TinyMap:
    m = mf.straight()
    if what == "missing way":
        m.lanelets[30001].right = 19999
    elif what == "missing node":
        m.ways[10001].nodes.insert(3, 1999)
    elif what == "no bound":
        m.lanelets[30000].right = None
    elif what == "short bound":
        m.ways[10000].nodes = m.ways[10000].nodes[:1]
    elif what == "missing regulatory element":
        m.lanelets[30001].regs.append(59999)
    return m


@pytest.mark.parametrize("what", sorted(BROKEN))
def test_broken_bounds_lanelet2_repairs_ours_refuses(tmp_path: Path, what: str) -> None:
    """A bound naming a missing way or node, a missing bound, a one-node bound: lanelet2 reports errors
    (none for the one-node bound) and keeps the lanelet with an empty (one-node) bound; our reader
    refuses the map with a MapError, since such a lanelet cannot be converted."""
    path = _broken_straight(what).write(tmp_path)
    l2, errors = _load_l2(path)
    says, (lid, side, n), ours_says = BROKEN[what]
    for s in says:
        assert any(s in e for e in errors), (s, errors)
    assert bool(errors) == bool(says)
    assert {ll.id for ll in l2.laneletLayer} == {30000, 30001}
    ll = l2.laneletLayer[lid]
    assert len(ll.leftBound if side == "left" else ll.rightBound) == n
    with pytest.raises(MapError, match=ours_says):
        read_lanelet_map(path)


def test_lanelet_naming_a_missing_regulatory_element(tmp_path: Path) -> None:
    """Both readers report it (lanelet2: an error line; ours: a warning) and drop the reference."""
    path = _broken_straight("missing regulatory element").write(tmp_path)
    l2, errors = _load_l2(path)
    ours = read_lanelet_map(path)
    assert any("Relation references nonexistent relation 59999" in e for e in errors)
    assert any("missing regulatory element 59999" in w for w in ours.warnings)
    assert tuple(_ids(l2.laneletLayer[30001].regulatoryElements)) == ours.lanelets[30001].regulatory_elements == (50000,)


def test_origin_far_from_the_map_lanelet2_rejects_every_node() -> None:
    """lanelet2's UTM projector refuses points outside the legal range of the origin's zone: with an origin
    at lon 6.5 (zone 32) every node of a map near lon 0 is an error and lanelet2 keeps no point at all.
    Our reader accepts any origin inside UTM coverage and projects the nodes into that zone regardless."""
    path = mf.map_path("straight")
    l2, errors = _load_l2(path, 0.0, 6.5)
    ours = read_lanelet_map(path, origin=Origin(0.0, 6.5))
    assert any("out of legal range for UTM zone 32" in e for e in errors)
    assert len(l2.pointLayer) == 0
    assert len(ours.node_xy) == len(mf.straight().nodes)
