"""The request-table check of right of way (:mod:`converters.request_table`): the bit order of SUMO's
request rows, the verdicts on a hand-written network, and a real conversion of a tiny merge."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

import maps_factory as mf
from converters.lanelet2 import Lanelet, LaneletMap, Origin, RightOfWay, Way
from converters.request_table import (
    HOLDS, INVERTED, MISSING, NO_CONFLICT, NOT_FOES, check_pairs, check_scenario, read_request_net, summarise,
)
from converters.scenario import ConvertRequest, convert_scenario
from shail_sumo.errors import InputError

# Junction J has four incoming lanes a_0, b_0, c_0, d_0 (links 0-3, one each, in incLanes order).
# Foes: 0-2 and 1-3. Link 0 waits for link 2; link 3 waits for link 1. Row strings are read right to
# left (the last character is link 0), so none of them reads the same both ways.
ROWS = {  # index: (response, foes)
    0: ("0100", "0100"),
    1: ("0000", "1000"),
    2: ("0000", "0001"),
    3: ("0010", "0010"),
}
# incoming lane -> lanelet; 6 is recorded on link 0's passage (<param key="via">), 7 is carried by no
# lane and lies along link 3's passage (which has no record), 5 is followed by no link at all, 8 lies
# along the end of link 2's passage (recorded), after it crosses link 0.
# The foes meet: link 2 comes round from y = 60 and crosses link 0 at (8, 0); link 1 comes round from
# y = 30 and crosses link 3 at (5, 90). Links 0 and 1, 1 and 2, 2 and 3 do not meet.
LANE_LANELET = {"a": 1, "b": 2, "c": 3, "d": 4}
PASSAGES = {  # link index: (from edge, internal shape, recorded via lanelets or None)
    0: ("a", "0.00,0.00 10.00,0.00", "1 6"),
    1: ("b", "0.00,30.00 -5.00,30.00 -5.00,95.00 5.00,95.00 5.00,85.00", "2"),
    2: ("c", "0.00,60.00 15.00,60.00 15.00,-5.00 8.00,-5.00 8.00,10.00", "3 8"),
    3: ("d", "0.00,90.00 10.00,90.00", None),
}


def _net_xml() -> str:
    out = ['<?xml version="1.0" encoding="UTF-8"?>', '<net version="1.20">',
           '  <location netOffset="0.00,0.00" convBoundary="-50.00,-50.00,150.00,150.00" '
           'origBoundary="-50.00,-50.00,150.00,150.00" projParameter="!"/>']
    for k, (edge, shape, _) in PASSAGES.items():
        out.append(f'  <edge id=":J_{k}" function="internal">')
        out.append(f'    <lane id=":J_{k}_0" index="0" speed="10.00" length="10.00" shape="{shape}"/>')
        out.append("  </edge>")
    for k, (edge, shape, _) in PASSAGES.items():
        y = 30.0 * k
        out.append(f'  <edge id="{edge}" from="s{k}" to="J" priority="1">')
        out.append(f'    <lane id="{edge}_0" index="0" speed="10.00" length="20.00" '
                   f'shape="-20.00,{y:.2f} 0.00,{y:.2f}">')
        out.append(f'      <param key="lanelet" value="{LANE_LANELET[edge]}"/>')
        out.append("    </lane>")
        out.append("  </edge>")
        out.append(f'  <edge id="o{edge}" from="J" to="e{k}" priority="1">')
        out.append(f'    <lane id="o{edge}_0" index="0" speed="10.00" length="20.00" '
                   f'shape="10.00,{y:.2f} 30.00,{y:.2f}"/>')
        out.append("  </edge>")
    inc = " ".join(f"{e}_0" for e, _, _ in PASSAGES.values())
    ints = " ".join(f":J_{k}_0" for k in PASSAGES)
    out.append(f'  <junction id="J" type="priority" x="5.00" y="45.00" incLanes="{inc}" intLanes="{ints}" '
               'shape="0.00,-5.00 10.00,-5.00 10.00,95.00 0.00,95.00">')
    for k, (resp, foes) in ROWS.items():
        out.append(f'    <request index="{k}" response="{resp}" foes="{foes}" cont="0"/>')
    out.append("  </junction>")
    for k in PASSAGES:
        y = 30.0 * k
        out.append(f'  <junction id="s{k}" type="dead_end" x="-20.00" y="{y:.2f}" incLanes="" intLanes="" '
                   f'shape="-20.00,{y - 1:.2f} -20.00,{y + 1:.2f}"/>')
        out.append(f'  <junction id="e{k}" type="dead_end" x="30.00" y="{y:.2f}" incLanes="o{PASSAGES[k][0]}_0" '
                   f'intLanes="" shape="30.00,{y - 1:.2f} 30.00,{y + 1:.2f}"/>')
    for k, (edge, _, via) in PASSAGES.items():
        param = f'<param key="via" value="{via}"/>' if via else ""
        out.append(f'  <connection from="{edge}" to="o{edge}" fromLane="0" toLane="0" via=":J_{k}_0" dir="s" '
                   f'state="m">{param}</connection>')
        out.append(f'  <connection from=":J_{k}" to="o{edge}" fromLane="0" toLane="0" dir="s" state="M"/>')
    out.append("</net>")
    return "\n".join(out) + "\n"


def _strip(lid: int, a: tuple[float, float], b: tuple[float, float], width: float = 3.0) -> Lanelet:
    pa, pb = np.asarray(a, float), np.asarray(b, float)
    d = (pb - pa) / np.hypot(*(pb - pa))
    n = np.array([-d[1], d[0]]) * width / 2
    t = np.linspace(0.0, 1.0, 5)[:, None]
    centre = (1 - t) * pa + t * pb
    left = Way(10 * lid, tuple(range(100 * lid, 100 * lid + 5)), centre + n, "line_thin", "solid")
    right = Way(10 * lid + 1, tuple(range(100 * lid + 5, 100 * lid + 10)), centre - n, "line_thin", "solid")
    return Lanelet(lid, left, right, "road", True, None, ())


def _lanelet_map() -> LaneletMap:
    lanelets = {
        1: _strip(1, (-20, 0), (0, 0)),
        2: _strip(2, (-10, -10), (-10, 10)),  # crosses lanelet 1
        3: _strip(3, (-20, 60), (0, 60)),
        4: _strip(4, (-20, 90), (0, 90)),
        5: _strip(5, (200, 200), (220, 200)),
        6: _strip(6, (0, 0), (10, 0)),
        7: _strip(7, (0, 90), (10, 90)),  # along link 3's passage
        8: _strip(8, (8, 3), (8, 10)),  # along the end of link 2's passage, after it crosses link 0
    }
    rows = (
        RightOfWay(50000, (3,), (1,), ()),  # link 0 waits for link 2
        RightOfWay(50001, (4,), (2,), ()),  # link 3 (priority) waits for link 1 (yield)
        RightOfWay(50002, (2,), (1,), ()),  # links 0, 1 no foes, lanelets 1, 2 cross
        RightOfWay(50003, (5,), (3,), ()),  # lanelet 5: no link
        RightOfWay(50004, (3,), (2,), ()),  # links 1, 2 no foes, apart
        RightOfWay(50005, (3,), (6,), ()),  # 6 recorded on link 0
        RightOfWay(50006, (2,), (7,), ()),  # 7 by geometry on link 3, which waits for link 1 (on 2)
    )
    return LaneletMap(Path("hand.osm"), Origin(), {}, {}, lanelets, rows, {}, {})


def _with_rows(lmap: LaneletMap, rows: tuple[RightOfWay, ...]) -> LaneletMap:
    return LaneletMap(lmap.path, lmap.origin, {}, {}, lmap.lanelets, rows, {}, {})


@pytest.fixture()
def hand_net(tmp_path: Path) -> Path:
    path = tmp_path / "hand.net.xml"
    path.write_text(_net_xml())
    return path


def test_request_rows_read_right_to_left(hand_net: Path) -> None:
    net = read_request_net(hand_net)
    j = net.junctions["J"]
    assert [lk.from_lane_id for lk in j.links] == ["a_0", "b_0", "c_0", "d_0"]
    assert j.waits_for(0, 2) and not j.waits_for(2, 0) and not j.waits_for(0, 1)
    assert j.waits_for(3, 1) and not j.waits_for(1, 3)
    assert j.are_foes(0, 2) and j.are_foes(2, 0) and j.are_foes(1, 3) and not j.are_foes(0, 1)
    assert [lk.passed for lk in j.links] == [(1, 6), (2,), (3, 8), None]
    assert [lk.from_lanelet for lk in j.links] == [1, 2, 3, 4]


def test_bit_order_agrees_with_sumolib(hand_net: Path) -> None:
    sumolib = pytest.importorskip("sumolib")
    net = sumolib.net.readNet(str(hand_net), withInternal=True)
    node = net.getNode("J")
    conns = [net.getLane(f"{e}_0").getOutgoing()[0] for e, _, _ in PASSAGES.values()]
    j = read_request_net(hand_net).junctions["J"]
    for i, ci in enumerate(conns):
        assert node.getLinkIndex(ci) == i
        for k, ck in enumerate(conns):
            assert node.forbids(ck, ci) == j.waits_for(i, k)
            assert node.areFoes(i, k) == j.are_foes(i, k)


def test_verdicts_on_the_hand_written_net(hand_net: Path) -> None:
    pairs = {(p.element, p.yield_lanelet, p.priority_lanelet): p for p in check_pairs(read_request_net(hand_net),
                                                                                      _lanelet_map())}
    assert pairs[(50000, 1, 3)].verdict == HOLDS
    assert pairs[(50000, 1, 3)].foe_pairs == (("J:0 a_0->oa_0", "J:2 c_0->oc_0"),)
    inverted = pairs[(50001, 2, 4)]
    assert inverted.verdict == INVERTED and inverted.wrong_pairs == (("J:1 b_0->ob_0", "J:3 d_0->od_0"),)
    assert pairs[(50002, 1, 2)].verdict == NOT_FOES and pairs[(50002, 1, 2)].lanelets_meet
    assert pairs[(50003, 3, 5)].verdict == MISSING and "priority lanelet 5" in pairs[(50003, 3, 5)].reason
    assert pairs[(50004, 2, 3)].verdict == NO_CONFLICT
    assert pairs[(50005, 6, 3)].verdict == HOLDS  # through the recorded passage lanelets
    assert pairs[(50006, 7, 2)].verdict == HOLDS  # lanelet 7 found along link 3 (no record) by geometry
    s = summarise(tuple(pairs.values()))
    assert (s.pairs, s.holds, s.inverted, s.not_foes, s.no_conflict, s.missing, s.failing) == (7, 3, 1, 1, 1, 1, 3)


def test_links_that_meet_before_the_priority_lanelet_are_not_the_elements(hand_net: Path) -> None:
    """Link 2 follows lanelet 8 (recorded) only after it has crossed link 0: that crossing is not
    the business of an element whose priority lanelet is 8, so the pair has nothing to judge there."""
    lmap = _with_rows(_lanelet_map(), (RightOfWay(60000, (8,), (1,), ()),))
    (pair,) = check_pairs(read_request_net(hand_net), lmap)
    assert "J:2 c_0->oc_0" in pair.priority_links
    assert pair.verdict == NO_CONFLICT and pair.foe_pairs == ()


def test_the_element_on_whose_lanelet_links_meet_decides(hand_net: Path) -> None:
    """Links 0 and 2 cross on lanelet 6 (link 0's passage). One element makes link 0's lanelet 1 yield
    to lanelet 3 (link 2 comes from it: the crossing lies after it); another makes lanelet 3 yield to
    lanelet 6, on which the crossing lies: the second decides the crossing, and the first has nothing
    left to judge."""
    alone = _with_rows(_lanelet_map(), (RightOfWay(60000, (3,), (1,), ()),))
    (pair,) = check_pairs(read_request_net(hand_net), alone)
    assert pair.verdict == HOLDS and pair.foe_pairs == (("J:0 a_0->oa_0", "J:2 c_0->oc_0"),)
    both = _with_rows(_lanelet_map(), (RightOfWay(60000, (3,), (1,), ()), RightOfWay(60001, (6,), (3,), ())))
    first, second = check_pairs(read_request_net(hand_net), both)
    assert first.verdict == NO_CONFLICT and first.foe_pairs == ()
    assert second.verdict == INVERTED  # link 0 (on lanelet 6) waits for link 2
    assert second.wrong_pairs == (("J:2 c_0->oc_0", "J:0 a_0->oa_0"),)


def test_geometry_matching_ignores_the_records(hand_net: Path) -> None:
    pairs = {(p.element, p.yield_lanelet): p for p in check_pairs(read_request_net(hand_net), _lanelet_map(),
                                                                  match="geometry")}
    # lanelet 6 runs along link 0's passage: found by geometry too
    assert pairs[(50005, 6)].verdict == HOLDS
    with pytest.raises(InputError, match="matching"):
        check_pairs(read_request_net(hand_net), _lanelet_map(), match="nearest")  # type: ignore[arg-type]


def test_request_rows_that_do_not_fit_the_links_are_refused(tmp_path: Path) -> None:
    path = tmp_path / "bad.net.xml"
    path.write_text(_net_xml().replace('    <request index="3" response="0010" foes="0010" cont="0"/>\n', ""))
    with pytest.raises(InputError, match="junction J has 4 links"):
        read_request_net(path)
    with pytest.raises(InputError, match="not found"):
        read_request_net(tmp_path / "none.net.xml")


def test_a_converted_merge_holds_and_a_lanelet_without_links_is_missing(tmp_path: Path) -> None:
    m = mf.merge()
    main, side = 30000, 30001
    lone = mf._strip(m, mf.line((500.0, 300.0), (560.0, 300.0), 7), 3.5, mf.SOLID, mf.CURB)
    stop = m.way([m.node((505.0, 298.0)), m.node((505.0, 302.0))], mf.VIRTUAL)
    m.right_of_way(priority=[lone], yield_=[side], ref_line=stop)
    osm = m.write(tmp_path)
    out = tmp_path / "scenario"
    convert_scenario(ConvertRequest(osm, out, {}, scene="merge"))
    check = check_scenario(out, osm)
    verdicts = {(p.yield_lanelet, p.priority_lanelet): p.verdict for p in check.pairs}
    assert verdicts == {(side, main): HOLDS, (side, lone): MISSING}
    merge_pair = next(p for p in check.pairs if p.priority_lanelet == main)
    assert merge_pair.lanelets_meet and merge_pair.foe_pairs and merge_pair.junctions == (merge_pair.manifest_junction,)
    assert check.summary.failing == 1


@pytest.mark.integration
def test_conversion_is_the_same_under_every_hash_seed(tmp_path: Path) -> None:
    """GL's "yields to" order has cycles (two edges each yield to the other); where it is cut must
    not depend on Python's string hashing, so two processes with different hash seeds write the same
    network."""
    import os
    import subprocess
    import sys

    from shail_sumo.paths import default_data_root

    osm = default_data_root() / "maps" / "DR_USA_Intersection_GL.osm"
    if not osm.is_file():
        pytest.skip(f"the shared INTERACTION data is absent ({osm} not found)")
    nets = []
    for seed in ("1", "2"):
        out = tmp_path / f"GL{seed}"
        subprocess.run([sys.executable, "-m", "shail_sumo.cli", "convert-scenario", "--map", str(osm), "--out", str(out),
                        "--quiet"], check=True, env={**os.environ, "PYTHONHASHSEED": seed})
        nets.append((out / "DR_USA_Intersection_GL.net.xml").read_bytes())
    assert nets[0] == nets[1]
