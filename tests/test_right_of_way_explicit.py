"""The map's right of way carried into the network whatever the junction's shape
(:mod:`converters.right_of_way`), judged from the compiled junctions' request tables
(:mod:`converters.request_table`), on hand-made maps (``tests/maps_factory.py``)."""

from __future__ import annotations

from pathlib import Path

import pytest
from lxml import etree

import maps_factory as mf
from converters.network import NetworkConfig
from converters.request_table import HOLDS, MISSING, check_scenario, read_request_net
from converters.scenario import ConvertRequest, convert_scenario
from shail_sumo.cli import print_summary


def _convert(osm: Path, out: Path, scene: str, network: NetworkConfig | None = None) -> dict:
    return convert_scenario(ConvertRequest(osm, out, {}, scene=scene, network=network))


def _prohibitions(plain_con: Path) -> list[tuple[str, str]]:
    root = etree.parse(str(plain_con)).getroot()
    return [(p.get("prohibitor"), p.get("prohibited")) for p in root.iterfind("prohibition")]


@pytest.fixture(scope="session")
def crossroads(tmp_path_factory: pytest.TempPathFactory) -> tuple[Path, Path, dict, mf.CrossroadsIds]:
    """The GL pattern converted once: (map, scenario directory, manifest, lanelet ids)."""
    d = tmp_path_factory.mktemp("crossroads")
    m, ids = mf.crossroads()
    osm = m.write(d)
    out = d / "scenario"
    return osm, out, _convert(osm, out, "crossroads"), ids


def test_crossing_priority_roads_hold_with_explicit_prohibitions(crossroads: tuple[Path, Path, dict, mf.CrossroadsIds]
                                                                 ) -> None:
    """Four arms, two priority roads that cross, four yielding lanes with stop lines, and yields that go
    round (the west approach's left turn yields to the south approach, the south approach's left turn to
    the west one): one priority per edge gets one of them wrong. Every pair holds in the request table
    of the compiled junction, and the manifest names the pair that needed an explicit prohibition."""
    osm, out, manifest, ids = crossroads
    check = check_scenario(out, osm)
    assert [(p.element, p.verdict) for p in check.pairs] == [(e, HOLDS) for e in ids.right_of_way]
    assert all(p.foe_pairs for p in check.pairs)  # each pair has a conflicting link pair, judged
    assert len({p.junctions for p in check.pairs}) == 1  # all in one junction
    rows = {r["id"]: r for r in manifest["network"]["right_of_way"]}
    explicit = {e: r["explicit"] for e, r in rows.items() if r["explicit"]}
    assert explicit == {ids.right_of_way[0]: [[ids.w_left, ids.s_n]]}
    (prohibitor, prohibited), = rows[ids.right_of_way[0]]["prohibitions"]
    w_edge, s_edge, n_edge = "30000+30001", "30002+30003", str(ids.n_out)
    assert (prohibitor, prohibited) == (f"{s_edge}->{n_edge}", f"{w_edge}->{n_edge}")
    assert all(p["verdict"] == HOLDS for r in rows.values() for p in r["pairs"])
    assert manifest["network"]["right_of_way_warnings"] == []
    # the west left turn waits for the south through lane, and not the reverse
    net = read_request_net(out / "crossroads.net.xml")
    (jl,) = [j for j in net.junctions.values() if any(lk.from_edge == w_edge for lk in j.links)]
    left = next(lk for lk in jl.links if lk.from_lanelet == ids.w_left)
    through = next(lk for lk in jl.links if lk.from_lanelet == ids.s_through)
    assert jl.waits_for(left.index, through.index) and not jl.waits_for(through.index, left.index)


def test_the_plain_xml_carries_the_prohibitions_and_conversions_are_identical(
        crossroads: tuple[Path, Path, dict, mf.CrossroadsIds], tmp_path: Path) -> None:
    """The prohibitions reach netconvert's connections file, and two conversions of the map write the
    same network byte for byte."""
    from converters.lanelet2 import read_lanelet_map
    from converters.network import build_network

    osm, out, manifest, ids = crossroads
    build, _ = build_network(read_lanelet_map(osm), tmp_path / "again.net.xml", keep_plain=True)
    assert _prohibitions(tmp_path / "again.con.xml") == [
        (pr.attrs()["prohibitor"], pr.attrs()["prohibited"]) for pr in build.prohibitions]
    assert [pr.label() for pr in build.prohibitions] == ["30002+30003->30007 before 30000+30001->30007"]
    second = tmp_path / "second"
    _convert(osm, second, "crossroads")
    assert (second / "crossroads.net.xml").read_bytes() == (out / "crossroads.net.xml").read_bytes()


def test_summary_counts_the_elements_carried_explicitly(crossroads: tuple[Path, Path, dict, mf.CrossroadsIds],
                                                        capsys: pytest.CaptureFixture[str]) -> None:
    _, out, manifest, _ = crossroads
    print_summary(manifest, out)
    said = " ".join(capsys.readouterr().out.split())
    assert "right of way 4/4 elements carried (1 with explicit prohibitions)" in said


def test_roundabout_entries_merging_in_junctions_with_the_ring_hold(tmp_path: Path) -> None:
    """A roundabout whose ring sections are so short (exits leave 15 degrees before their arm, entries
    merge 15 degrees after it) that each becomes part of one junction with its entry's merge and its
    exit's diverge: the priority lanelet (the ring section) is a passage of that junction, and every
    entry yields to the ring."""
    m = mf.roundabout(15.0, "tight_roundabout")
    osm = m.write(tmp_path)
    out = tmp_path / "scenario"
    manifest = _convert(osm, out, "tight_roundabout", NetworkConfig(join_short_roads=10.0))
    ids = mf.roundabout_ids()
    check = check_scenario(out, osm)
    assert [p.verdict for p in check.pairs] == [HOLDS] * 3
    net = read_request_net(out / "tight_roundabout.net.xml")
    carried = set(net.lane_lanelet.values())
    for p, section, entry in zip(check.pairs, ids.section, ids.entry):
        assert (p.yield_lanelet, p.priority_lanelet) == (entry, section)
        assert section not in carried  # the ring section runs inside the junction
        assert len(p.junctions) == 1 and p.foe_pairs
    assert manifest["network"]["right_of_way_warnings"] == []


def test_a_ring_joined_into_one_junction_is_split_again_and_every_pair_holds(tmp_path: Path,
                                                                             capsys: pytest.CaptureFixture[str]) -> None:
    """Joined into a single junction (--join-short-roads 14), a roundabout's long passages meet twice
    (a car going round past another's entry, and that one past the first's), and one request table
    holds one order per link pair: the converter keeps the short ring roads that joined the entries'
    junctions, every pair holds, and the manifest and the summary say which roads it kept."""
    m = mf.roundabout()
    osm = m.write(tmp_path)
    out = tmp_path / "scenario"
    manifest = _convert(osm, out, "roundabout", NetworkConfig(join_short_roads=14.0))
    ids = mf.roundabout_ids()
    net = manifest["network"]
    assert net["counts"]["junctions"] == 3 * 2  # each entry's merge and each exit's diverge
    check = check_scenario(out, osm)
    assert [p.verdict for p in check.pairs] == [HOLDS] * 3
    assert len({p.junctions for p in check.pairs}) == 3  # three junctions, one per entry
    assert net["right_of_way_warnings"] == []
    assert set(net["right_of_way_kept_roads"]) >= set(ids.gap)
    print_summary(manifest, out)
    said = " ".join(capsys.readouterr().out.split())
    assert "junctions kept apart for the right of way" in said and str(ids.gap[0]) in said
    # the default join keeps the ring's roads by itself: nothing to split, no key in the manifest
    default = _convert(osm, tmp_path / "default", "roundabout")
    assert "right_of_way_kept_roads" not in default["network"]


def test_an_element_whose_lanelet_no_connection_follows_is_warned(tmp_path: Path,
                                                                  capsys: pytest.CaptureFixture[str]) -> None:
    """A right_of_way element whose priority lanelet lies apart from the network (no connection follows
    it): the pair is not carried, and the manifest and the summary name the element, the lanelet and why."""
    m = mf.merge()
    side = 30001
    lone = mf._strip(m, mf.line((500.0, 300.0), (560.0, 300.0), 7), 3.5, mf.SOLID, mf.CURB)
    stop = m.way([m.node((505.0, 298.0)), m.node((505.0, 302.0))], mf.VIRTUAL)
    element = m.right_of_way(priority=[lone], yield_=[side], ref_line=stop)
    osm = m.write(tmp_path)
    out = tmp_path / "scenario"
    manifest = _convert(osm, out, "merge")
    (warning,) = manifest["network"]["right_of_way_warnings"]
    assert warning.startswith(f"right_of_way {element}: yield lanelet {side} / priority lanelet {lone} is not carried")
    assert f"no link follows priority lanelet {lone}" in warning and "predecessor or successor" in warning
    rec = next(r for r in manifest["network"]["right_of_way"] if r["id"] == element)
    assert rec["pairs"] == [{"yield": side, "priority": lone, "verdict": MISSING}] and rec["explicit"] == []
    print_summary(manifest, out)
    said = " ".join(capsys.readouterr().out.split())
    assert f"right of way not carried: right_of_way {element}: yield lanelet {side}" in said
    assert "right of way 1/2 elements carried" in said


def test_an_all_way_stop_becomes_a_sumo_allway_stop_junction_where_every_vehicle_halts(tmp_path: Path) -> None:
    """A four-arm junction under one all_way_stop element (Lanelet2's all-way stop: every approach
    has a stop line): SUMO's ``allway_stop`` junction, so every link waits for its foes in the order of
    arrival (state ``w``), the manifest and the summary name it, and a vehicle driving through halts
    at the stop line before it enters, although nothing else is on the road."""
    from shail_sumo.sim.session import SumoSession

    m, ids = mf.crossroads(all_way_stop=True)
    osm = m.write(tmp_path)
    out = tmp_path / "scenario"
    manifest = _convert(osm, out, "allway")
    (stop,) = manifest["network"]["all_way_stops"]
    assert stop["id"] == ids.right_of_way[0] and len(stop["junctions"]) == 1
    assert sorted(stop["lanelets"]) == sorted([ids.w_through, ids.w_left, ids.s_through, ids.s_left, ids.e_in,
                                               ids.n_in])
    (junction,) = stop["junctions"]
    root = etree.parse(str(out / "allway.net.xml")).getroot()
    assert root.find(f"junction[@id='{junction}']").get("type") == "allway_stop"
    states = {c.get("state") for c in root.iterfind("connection") if not c.get("from").startswith(":")
              and root.find(f"edge[@id='{c.get('from')}']").get("to") == junction}
    assert states == {"w"}
    assert not any(j.get("type") == "allway_stop" for j in root.iterfind("junction") if j.get("id") != junction)
    # SUMO halts a lone vehicle at the stop line, then lets it through
    to_node = {e.get("id"): e.get("to") for e in root.iterfind("edge") if not e.get("id").startswith(":")}
    w_edge = next(e for e in to_node if str(ids.w_through) in e.split("+"))
    with SumoSession(out / "allway.net.xml") as s:
        t = s.traci
        route = list(t.simulation.findRoute(w_edge, str(ids.e_out)).edges)
        (approach,) = [e for e in route if to_node[e] == junction]
        t.route.add("r", route)
        t.vehicle.add("v", "r", departSpeed="10", departLane="0")
        speeds, passed = [], False
        for _ in range(400):
            t.simulationStep()
            if "v" not in t.vehicle.getIDList():
                break
            road = t.vehicle.getRoadID("v")
            if road == approach:
                speeds.append(t.vehicle.getSpeed("v"))
            passed |= road == str(ids.e_out)
    assert passed and speeds and min(speeds) < 0.1 < max(speeds)
