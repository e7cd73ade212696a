"""Tests of :mod:`converters.lanelet2`: projection, bound orientation, regulatory elements, errors.

The tiny maps under ``tests/data/maps`` are produced by ``tests/maps_factory.py``; the first test
checks that the committed files are exactly what the factory writes. The factory also supplies the
ground truth (the centre line every lanelet was drawn around) that orientation checks compare with.
"""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest
from pyproj import Transformer

import maps_factory as mf
from converters.lanelet2 import Lanelet, LaneletMap, Origin, Projector, read_lanelet_map
from shail_sumo.errors import InputError, MapError

from shared_data import DATA


FT_MAP = DATA / "maps" / "DR_USA_Roundabout_FT.osm"
MPH = 0.44704


def _read(name: str) -> LaneletMap:
    return read_lanelet_map(mf.map_path(name))


def _write(tmp_path: Path, m: mf.TinyMap) -> Path:
    return m.write(tmp_path)


def _cross(lt: Lanelet) -> float:
    """Mean cross product of the driving direction with (left - right): > 0 when left is on the left."""
    t = np.linspace(0.0, 1.0, 21)
    left, right = _resample(lt.left.xy, t), _resample(lt.right.xy, t)
    centre = (left + right) / 2
    d = np.gradient(centre, axis=0)
    lat = left - right
    return float(np.mean(d[:, 0] * lat[:, 1] - d[:, 1] * lat[:, 0]))


def _resample(xy: np.ndarray, t: np.ndarray) -> np.ndarray:
    s = np.concatenate([[0.0], np.cumsum(np.hypot(*np.diff(xy, axis=0).T))])
    u = t * s[-1]
    return np.column_stack([np.interp(u, s, xy[:, 0]), np.interp(u, s, xy[:, 1])])


# ----------------------------------------------------------------------------------------------
# committed maps
# ----------------------------------------------------------------------------------------------
@pytest.mark.parametrize("name", sorted(mf.FACTORIES))
def test_committed_map_equals_factory_output(name: str) -> None:
    path = mf.map_path(name)
    assert path.is_file(), f"{path} missing; run python tests/maps_factory.py"
    assert path.read_text() == mf.build(name).osm_text(), f"{path} is stale; run python tests/maps_factory.py"


@pytest.mark.parametrize("name", sorted(mf.FACTORIES))
def test_nodes_land_on_the_drawn_local_metres(name: str) -> None:
    """Writing lat/lon with 12 significant digits and projecting back loses far less than a millimetre."""
    tm, lm = mf.build(name), _read(name)
    assert set(lm.node_xy) == set(tm.nodes)
    err = max(math.hypot(lm.node_xy[n][0] - x, lm.node_xy[n][1] - y) for n, (x, y) in tm.nodes.items())
    assert err < 1e-4


# ----------------------------------------------------------------------------------------------
# projection
# ----------------------------------------------------------------------------------------------
def test_projector_matches_pyproj_utm_minus_origin() -> None:
    fwd = Transformer.from_crs("EPSG:4326", "EPSG:32631", always_xy=True)
    e0, n0 = fwd.transform(0.0, 0.0)
    lat, lon = np.array([0.00911042581, -0.004, 0.0]), np.array([0.00903120257, 0.012, 0.0])
    e, n = fwd.transform(lon, lat)
    x, y = Projector().forward(lat, lon)
    np.testing.assert_allclose(x, np.asarray(e) - e0, atol=1e-6)
    np.testing.assert_allclose(y, np.asarray(n) - n0, atol=1e-6)
    assert abs(x[2]) < 1e-9 and abs(y[2]) < 1e-9  # the origin is (0, 0)
    # about 111 km per degree of latitude near the equator, the metric scale of UTM (k0 = 0.9996) included
    assert 1006.0 < x[0] < 1006.7 and 1008.0 < y[0] < 1008.7


def test_projector_inverse_round_trips() -> None:
    p = Projector()
    x, y = np.array([-350.0, 0.0, 1234.5]), np.array([420.0, 0.0, -987.6])
    lat, lon = p.inverse(x, y)
    x2, y2 = p.forward(lat, lon)
    np.testing.assert_allclose(x2, x, atol=1e-6)
    np.testing.assert_allclose(y2, y, atol=1e-6)


def test_projector_uses_the_zone_of_the_origin() -> None:
    p = Projector(Origin(48.137, 11.575))  # Munich: UTM 32N
    assert p.zone == 32
    x, y = p.forward(np.array([48.137]), np.array([11.575]))
    assert abs(x[0]) < 1e-6 and abs(y[0]) < 1e-6
    x, y = p.forward(np.array([48.137 + 0.001]), np.array([11.575]))
    assert abs(math.hypot(x[0], y[0]) - 111.2) < 0.5 and y[0] > 110.0  # grid north is ~2 degrees off here


@pytest.mark.parametrize("lat, lon", [(85.0, 0.0), (-81.0, 0.0), (0.0, 181.0)])
def test_origin_outside_utm_is_a_map_error(lat: float, lon: float) -> None:
    with pytest.raises(MapError, match="outside UTM coverage"):
        Origin(lat, lon)


@pytest.mark.dataset
@pytest.mark.skipif(not FT_MAP.is_file(), reason=f"INTERACTION map not found at {FT_MAP} "
                    "(set SHAIL_SUMO_DATA_ROOT to the folder holding maps/)")
def test_real_ft_map_node_1000_and_contents() -> None:
    m = read_lanelet_map(FT_MAP)
    x, y = m.node_xy[1000]
    assert abs(x - 1006.34) < 0.01 and abs(y - 1008.36) < 0.01
    fwd = Transformer.from_crs("EPSG:4326", "EPSG:32631", always_xy=True)
    e0, n0 = fwd.transform(0.0, 0.0)
    e, n = fwd.transform(0.00903120257, 0.00911042581)
    assert abs(x - (e - e0)) < 1e-6 and abs(y - (n - n0)) < 1e-6
    assert m.counts()["right_of_way"] == 7
    assert m.skipped.get("area") == 6
    assert all(abs(lt.speed_limit - 25 * MPH) < 1e-9 for lt in m.lanelets.values() if 50000 in lt.regulatory_elements)
    assert len(m.lanelets) == 48


@pytest.mark.dataset
@pytest.mark.skipif(not FT_MAP.is_file(), reason=f"INTERACTION map not found at {FT_MAP} "
                    "(set SHAIL_SUMO_DATA_ROOT to the folder holding maps/)")
def test_real_ft_map_every_left_bound_is_on_the_left() -> None:
    m = read_lanelet_map(FT_MAP)
    assert [lid for lid, lt in m.lanelets.items() if _cross(lt) <= 0] == []


# ----------------------------------------------------------------------------------------------
# lanelets and bounds
# ----------------------------------------------------------------------------------------------
@pytest.mark.parametrize("name", sorted(n for n in mf.FACTORIES if n != "reversed_bounds"))
def test_bounds_keep_their_ways_and_run_along_the_drawn_centre(name: str) -> None:
    tm, lm = mf.build(name), _read(name)
    assert sorted(lm.lanelets) == sorted(tm.vehicle_lanelets)
    for lid, spec in tm.lanelets.items():
        lt = lm.lanelets[lid]
        assert (lt.left.id, lt.right.id) == (spec.left, spec.right)
        assert lt.left.nodes == tuple(tm.ways[spec.left].nodes)
        assert lt.right.nodes == tuple(tm.ways[spec.right].nodes)
        start, end = (lt.left.xy[0] + lt.right.xy[0]) / 2, (lt.left.xy[-1] + lt.right.xy[-1]) / 2
        assert np.hypot(*(start - spec.centre[0])) < 1e-3 and np.hypot(*(end - spec.centre[-1])) < 1e-3
        assert _cross(lt) > 0, f"lanelet {lid}: left bound is not on the left"
        assert lt.subtype == "road" and lt.one_way


def test_both_bounds_drawn_backwards_are_reversed_in_place() -> None:
    tm, lm = mf.build("reversed_bounds"), _read("reversed_bounds")
    spec, lt = tm.lanelets[30000], lm.lanelets[30000]
    # driven towards +x, the left member (y = 401.75) on the left
    assert (lt.left.id, lt.right.id) == (spec.left, spec.right)
    assert lt.left.nodes == tuple(tm.ways[spec.left].nodes[::-1])
    assert lt.right.nodes == tuple(tm.ways[spec.right].nodes[::-1])
    assert lt.left.xy[-1, 0] > lt.left.xy[0, 0] and lt.right.xy[-1, 0] > lt.right.xy[0, 0]
    assert np.all(lt.left.xy[:, 1] > lt.right.xy[:, 1])
    assert _cross(lt) > 0


def test_both_bounds_drawn_backwards_still_drive_the_intended_way() -> None:
    """Whatever happens to the sides, the driving direction of the doubly reversed lanelet is +x."""
    lt = _read("reversed_bounds").lanelets[30000]
    assert lt.left.xy[-1, 0] - lt.left.xy[0, 0] == pytest.approx(mf.REVERSED_LEN, abs=1e-3)
    assert lt.right.xy[-1, 0] - lt.right.xy[0, 0] == pytest.approx(mf.REVERSED_LEN, abs=1e-3)
    assert set(lt.end_nodes) == set(_read("reversed_bounds").lanelets[30001].start_nodes)


@pytest.mark.parametrize("lid", [30001, 30002])
def test_right_bound_drawn_backwards_is_flipped(lid: int) -> None:
    tm, lm = mf.build("reversed_bounds"), _read("reversed_bounds")
    spec, lt = tm.lanelets[lid], lm.lanelets[lid]
    assert (lt.left.id, lt.right.id) == (spec.left, spec.right)
    assert lt.left.nodes == tuple(tm.ways[spec.left].nodes)
    assert lt.right.nodes == tuple(tm.ways[spec.right].nodes[::-1])
    assert lt.right.xy[-1, 0] > lt.right.xy[0, 0]
    assert np.all(lt.left.xy[:, 1] > lt.right.xy[:, 1])
    assert _cross(lt) > 0


def test_left_and_right_members_swapped_keep_left_on_the_left(tmp_path: Path) -> None:
    """A lanelet whose ``left`` member is the geometric right way (both drawn +x) is the lanelet driven -x."""
    m = mf.straight()
    a = m.lanelets[30000]
    a.left, a.right = a.right, a.left
    m.lanelets.pop(30001)
    m.relations.clear()
    a.regs.clear()
    lt = read_lanelet_map(_write(tmp_path, m)).lanelets[30000]
    assert _cross(lt) > 0
    assert lt.left.xy[-1, 0] < lt.left.xy[0, 0]  # driven against the drawing direction


def test_start_and_end_cross_sections_are_order_free_node_pairs() -> None:
    lm = _read("merge")
    main, side, after = lm.lanelets[30000], lm.lanelets[30001], lm.lanelets[30002]
    assert main.end_nodes == side.end_nodes == after.start_nodes
    assert main.end_nodes[0] < main.end_nodes[1]
    assert set(main.end_nodes) == {main.left.nodes[-1], main.right.nodes[-1]}
    assert main.start_nodes != side.start_nodes
    rb = _read("reversed_bounds")
    assert rb.lanelets[30000].end_nodes == rb.lanelets[30001].start_nodes


def test_shared_dashed_and_solid_ways() -> None:
    lm = _read("two_lanes_dashed")
    r, l = lm.lanelets[30000], lm.lanelets[30001]
    assert r.left.id == l.right.id and r.left.nodes == l.right.nodes
    assert r.left.dashed and r.left.type == "line_thin" and r.left.subtype == "dashed"
    assert r.right.type == "curbstone" and not r.right.dashed
    r2, l2 = lm.lanelets[30002], lm.lanelets[30003]
    assert r2.left.id == l2.right.id and not r2.left.dashed and r2.left.subtype == "solid"


# ----------------------------------------------------------------------------------------------
# regulatory elements, speed limits, skipped relations
# ----------------------------------------------------------------------------------------------
def test_right_of_way_element_with_its_members() -> None:
    tm, lm = mf.build("merge"), _read("merge")
    assert len(lm.right_of_way) == 1
    row = lm.right_of_way[0]
    stop = next(r for t, r, role in tm.relations[50000].members if role == "ref_line")
    assert (row.id, row.priority, row.yield_, row.ref_lines) == (50000, (30000,), (30001,), (stop,))
    assert lm.ways[stop].virtual
    assert 50000 in lm.lanelets[30000].regulatory_elements and 50000 in lm.lanelets[30001].regulatory_elements
    assert 50000 not in lm.lanelets[30002].regulatory_elements
    assert lm.traffic_signs == {}
    assert lm.counts() == {"nodes": len(tm.nodes), "ways": len(tm.ways), "lanelets": 3, "right_of_way": 1,
                           "other_regulatory_elements": 0}


def test_roundabout_entries_yield_to_the_ring() -> None:
    ids = mf.roundabout_ids()
    lm = _read("roundabout")
    rows = {r.id: r for r in lm.right_of_way}
    assert sorted(rows) == list(ids.right_of_way)
    for k, rid in enumerate(ids.right_of_way):
        assert rows[rid].priority == (ids.section[k],) and rows[rid].yield_ == (ids.entry[k],)
        assert len(rows[rid].ref_lines) == 1


def test_speed_limit_from_sign_type_25mph() -> None:
    lm = _read("straight")
    assert lm.traffic_signs == {50000: "speed_limit"}
    for lt in lm.lanelets.values():
        assert lt.regulatory_elements == (50000,)
        assert lt.speed_limit == pytest.approx(25 * MPH)
        assert lt.speed_limit == pytest.approx(11.176, abs=1e-3)


@pytest.mark.parametrize("sign, expected", [
    ("25mph", 25 * MPH), ("15 MPH", 15 * MPH), ("80kmh", 80 / 3.6), ("50 km/h", 50 / 3.6), ("50", 50 / 3.6),
    ("10mps", 10.0), ("fast", None),
])
def test_speed_limit_sign_types(tmp_path: Path, sign: str, expected: float | None) -> None:
    m = mf.straight()
    m.relations[50000].tags = (("sign_type", sign), ("subtype", "speed_limit"), ("type", "regulatory_element"))
    lt = read_lanelet_map(_write(tmp_path, m)).lanelets[30000]
    assert lt.speed_limit == (None if expected is None else pytest.approx(expected))


def test_speed_limit_tag_on_the_lanelet(tmp_path: Path) -> None:
    m = mf.straight()
    m.relations.clear()
    for ll in m.lanelets.values():
        ll.regs.clear()
    m.lanelets[30001].tags = mf.LANELET_TAGS + (("speed_limit", "30mph"),)
    lm = read_lanelet_map(_write(tmp_path, m))
    assert lm.lanelets[30000].speed_limit is None
    assert lm.lanelets[30001].speed_limit == pytest.approx(30 * MPH)


def _with_extras(m: mf.TinyMap) -> mf.TinyMap:
    """Add a crosswalk, a bicycle lane, a keepout area and a right_of_way naming the crosswalk."""
    def strip(y: float, subtype: str) -> int:
        left = m.way(m.bound(mf.line((0, y + 1.5), (0 + 10, y + 1.5), 2)), mf.SOLID)
        right = m.way(m.bound(mf.line((0, y - 1.5), (0 + 10, y - 1.5), 2)), mf.SOLID)
        tags = tuple((k, subtype if k == "subtype" else v) for k, v in mf.LANELET_TAGS)
        return m.lanelet(left, right, None, 3.0, tags=tags)

    cross = strip(-30.0, "crosswalk")
    strip(-40.0, "bicycle_lane")
    ring = m.bound(np.array([[0, 0], [5, 0], [5, 5], [0, 5]], float))
    m.area([m.way(ring + ring[:1], mf.CURB)])
    stop = m.way([m.node((1.0, 1.0)), m.node((2.0, 2.0))], mf.VIRTUAL)
    m.right_of_way(priority=[cross], yield_=[30000], ref_line=stop)
    return m


def test_areas_and_non_vehicle_lanelets_are_skipped_and_counted(tmp_path: Path) -> None:
    lm = read_lanelet_map(_write(tmp_path, _with_extras(mf.straight())))
    assert sorted(lm.lanelets) == [30000, 30001]
    assert lm.skipped == {"area": 1, "lanelet subtype crosswalk": 1, "lanelet subtype bicycle_lane": 1}
    assert lm.counts()["lanelets"] == 2
    (row,) = lm.right_of_way
    assert row.priority == () and row.yield_ == (30000,)  # the crosswalk is not a vehicle lanelet
    assert lm.traffic_signs == {50000: "speed_limit"}


def test_unknown_relation_types_are_counted(tmp_path: Path) -> None:
    m = mf.straight()
    m.relations[59999] = mf.RelationSpec([("way", 10000, "member")], (("type", "route"),))
    lm = read_lanelet_map(_write(tmp_path, m))
    assert lm.skipped == {"relation type route": 1}


def test_only_non_vehicle_lanelets_is_a_map_error(tmp_path: Path) -> None:
    m = mf.straight()
    for ll in m.lanelets.values():
        ll.tags = tuple((k, "crosswalk" if k == "subtype" else v) for k, v in ll.tags)
    path = _write(tmp_path, m)
    with pytest.raises(MapError, match="no vehicle lanelets") as info:
        read_lanelet_map(path)
    assert str(path) in str(info.value) and "\n" not in str(info.value)


# ----------------------------------------------------------------------------------------------
# errors: one line naming the file and the problem
# ----------------------------------------------------------------------------------------------
def _break_straight(what: str) -> mf.TinyMap:
    m = mf.straight()
    if what == "missing way":
        m.lanelets[30001].right = 19999
    elif what == "missing node":
        m.ways[10001].nodes.insert(3, 1999)
    elif what == "missing regulatory element":
        m.lanelets[30001].regs.append(59999)
    elif what == "no lanelets":
        m.lanelets.clear()
        m.relations.clear()
    elif what == "no bound":
        m.lanelets[30000].right = None  # no right member
    elif what == "short bound":
        m.ways[10000].nodes = m.ways[10000].nodes[:1]
    return m


def _map_error(path: Path, strict: bool = False) -> str:
    with pytest.raises(MapError) as info:
        read_lanelet_map(path, strict=strict)
    msg = str(info.value)
    assert "\n" not in msg, msg
    assert str(path) in msg, msg
    assert isinstance(info.value, InputError)
    return msg


def test_missing_file(tmp_path: Path) -> None:
    msg = _map_error(tmp_path / "nope.osm")
    assert "not found" in msg


def test_directory_instead_of_file(tmp_path: Path) -> None:
    assert "not found" in _map_error(tmp_path)


def test_not_xml(tmp_path: Path) -> None:
    path = tmp_path / "junk.osm"
    path.write_text("this is not <xml at all\n")
    assert "not well-formed XML" in _map_error(path)


def test_root_not_osm(tmp_path: Path) -> None:
    path = tmp_path / "other.osm"
    path.write_text('<?xml version="1.0"?>\n<map><node id="1" lat="0" lon="0"/></map>\n')
    assert "root element is <map>, not <osm>" in _map_error(path)


def test_no_nodes(tmp_path: Path) -> None:
    path = tmp_path / "empty.osm"
    path.write_text('<?xml version="1.0"?>\n<osm version="0.6"/>\n')
    assert "no <node> elements" in _map_error(path)


def test_bad_node_coordinates(tmp_path: Path) -> None:
    path = tmp_path / "badnode.osm"
    path.write_text('<?xml version="1.0"?>\n<osm version="0.6">\n  <node id="1000" lat="north" lon="0"/>\n</osm>\n')
    msg = _map_error(path)
    assert f"{path}:3:" in msg and "numeric lat/lon" in msg


@pytest.mark.parametrize("what, fragment", [
    ("no lanelets", "no lanelet relations (type=lanelet)"),
    ("missing way", "lanelet 30001 right bound references missing way 19999"),
    ("missing node", "way 10001 references missing node 1999"),
    ("no bound", "lanelet 30000 lacks a left or right bound"),
    ("short bound", "lanelet 30000 has a bound with fewer than 2 nodes"),
])
def test_broken_references(tmp_path: Path, what: str, fragment: str) -> None:
    assert fragment in _map_error(_write(tmp_path, _break_straight(what)))


def test_right_of_way_naming_a_missing_lanelet(tmp_path: Path) -> None:
    """strict: the map is refused; by default the member and its element are dropped with a warning."""
    m = mf.merge()
    rel = m.relations[50000]
    rel.members = [(t, 30099 if role == "yield" else r, role) for t, r, role in rel.members]
    path = _write(tmp_path, m)
    msg = _map_error(path, strict=True)
    assert "right_of_way element 50000 names missing lanelet 30099 as 'yield'" in msg
    lmap = read_lanelet_map(path)
    assert lmap.right_of_way == () and len(lmap.lanelets) == len(read_lanelet_map(_write(tmp_path / "ok", mf.merge())).lanelets)
    assert any("names missing lanelet 30099 as 'yield'" in w for w in lmap.warnings)
    assert any("element 50000 dropped: no yield lanelet left" in w for w in lmap.warnings)


def _with_second_element(m: "mf.TinyMap") -> tuple[int, int]:
    """A copy of the merge's right_of_way element under another id, referenced from its yield lanelet."""
    rid = 50000
    new = max(m.relations) + 1
    spec = m.relations[rid]
    m.relations[new] = mf.RelationSpec(list(spec.members), spec.tags)
    yield_id = next(ref for t, ref, role in spec.members if role == "yield")
    m.lanelets[yield_id].regs.append(new)
    return rid, new


@pytest.mark.parametrize("defect, says", [
    ("way as right_of_way", "names way"),
    ("missing member", "names missing lanelet 30099"),
    ("unknown role", "role 'priority'"),
])
def test_a_defective_right_of_way_member_costs_the_member_not_the_map(tmp_path: Path, defect: str, says: str) -> None:
    m = mf.merge()
    bad, good = _with_second_element(m)
    rel = m.relations[bad]
    ref_line = next(ref for t, ref, role in rel.members if role == "ref_line")
    if defect == "way as right_of_way":  # as on one public map: the stop line, also the ref_line, as a lanelet
        rel.members = list(rel.members) + [("way", ref_line, "right_of_way")]
    elif defect == "missing member":
        rel.members = list(rel.members) + [("relation", 30099, "right_of_way")]
    else:
        rel.members = list(rel.members) + [("way", ref_line, "priority")]
    path = _write(tmp_path, m)
    if defect == "unknown role":  # ignored with a warning, strict or not (Lanelet2 does the same)
        assert any(says in w for w in read_lanelet_map(path, strict=True).warnings)
    else:
        assert says in _map_error(path, strict=True)
    lmap = read_lanelet_map(path)
    assert len(lmap.warnings) == 1 and says in lmap.warnings[0] and f"element {bad}" in lmap.warnings[0]
    by_id = {r.id: r for r in lmap.right_of_way}
    assert set(by_id) == {bad, good}  # the defective element keeps its good members, the other is untouched
    assert by_id[bad].priority == by_id[good].priority and by_id[bad].yield_ == by_id[good].yield_


def test_a_lanelet_naming_a_missing_regulatory_element_warns(tmp_path: Path) -> None:
    path = _write(tmp_path, _break_straight("missing regulatory element"))
    assert "lanelet 30001 references missing regulatory element 59999" in _map_error(path, strict=True)
    lmap = read_lanelet_map(path)
    assert any("missing regulatory element 59999" in w for w in lmap.warnings) and 30001 in lmap.lanelets


def test_error_lines_point_into_the_file(tmp_path: Path) -> None:
    path = _write(tmp_path, _break_straight("missing way"))
    msg = _map_error(path)
    line = int(msg.split(":")[1])
    assert 'ref="19999"' in path.read_text().splitlines()[line - 1]
