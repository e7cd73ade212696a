"""Tests of the embedded synthetic scene: ``converters/synthetic.py`` and ``scenarios/synthetic/``.

The committed files are checked as a dataset would be (lxml parse, INTERACTION projection, CSV
layout, 10 Hz frames); the generator is checked for determinism on a short run and for producing
exactly the committed map geometry.
"""

from __future__ import annotations

import csv
import json
import math
import re
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pytest
from lxml import etree

from converters.synthetic import (
    CENTER,
    CSV_HEADER,
    LANE_WIDTH,
    RING_RADIUS,
    SCENE_NAME,
    SceneMap,
    build_network,
    build_scene_map,
    generate_synthetic_scene,
    latlon_to_local,
    local_to_latlon,
)
from shail_sumo.errors import InputError

ROOT = Path(__file__).resolve().parents[1]
DATA = ROOT / "scenarios" / "synthetic"
MAP = DATA / "maps" / f"{SCENE_NAME}.osm"
TRACKS = DATA / "recorded_trackfiles" / SCENE_NAME
RECORDINGS = range(5)
FRAMES = 3000


# ----------------------------------------------------------------------------------------------
# Fixtures: the committed map and recordings, parsed independently of the generator
# ----------------------------------------------------------------------------------------------
@dataclass
class Osm:
    root: etree._Element
    nodes: dict[int, np.ndarray]
    ways: dict[int, list[int]]
    way_tags: dict[int, dict[str, str]]
    lanelets: dict[int, tuple[list[int], list[int]]]  # id -> (left node ids, right node ids)
    lanelet_regs: dict[int, list[int]]
    regelems: dict[int, tuple[dict[str, str], list[tuple[str, str, int]]]]  # tags, (type, role, ref)

    def polygon(self, lid: int) -> np.ndarray:
        left, right = self.lanelets[lid]
        return np.array([self.nodes[n] for n in left] + [self.nodes[n] for n in reversed(right)])

    def centre(self, lid: int) -> np.ndarray:
        """Approximate centre line: mid-points of the bounds resampled to 20 points each."""
        left, right = self.lanelets[lid]
        return (_resample(np.array([self.nodes[n] for n in left]))
                + _resample(np.array([self.nodes[n] for n in right]))) / 2.0

    def start(self, lid: int) -> tuple[int, int]:
        left, right = self.lanelets[lid]
        return left[0], right[0]

    def end(self, lid: int) -> tuple[int, int]:
        left, right = self.lanelets[lid]
        return left[-1], right[-1]

    def successors(self, lid: int) -> list[int]:
        return [other for other in self.lanelets if self.start(other) == self.end(lid)]

    def predecessors(self, lid: int) -> list[int]:
        return [other for other in self.lanelets if self.end(other) == self.start(lid)]


def _resample(pts: np.ndarray, n: int = 20) -> np.ndarray:
    seg = np.linalg.norm(np.diff(pts, axis=0), axis=1)
    cum = np.concatenate([[0.0], np.cumsum(seg)])
    s = np.linspace(0.0, cum[-1], n)
    return np.column_stack([np.interp(s, cum, pts[:, 0]), np.interp(s, cum, pts[:, 1])])


@pytest.fixture(scope="session")
def osm() -> Osm:
    root = etree.parse(str(MAP)).getroot()
    nodes = {int(n.get("id")): np.array(latlon_to_local(float(n.get("lat")), float(n.get("lon"))))
             for n in root.iter("node")}
    ways = {int(w.get("id")): [int(nd.get("ref")) for nd in w.iter("nd")] for w in root.iter("way")}
    way_tags = {int(w.get("id")): {t.get("k"): t.get("v") for t in w.iter("tag")} for w in root.iter("way")}
    lanelets: dict[int, tuple[list[int], list[int]]] = {}
    lanelet_regs: dict[int, list[int]] = {}
    regelems: dict[int, tuple[dict[str, str], list[tuple[str, str, int]]]] = {}
    for rel in root.iter("relation"):
        rid = int(rel.get("id"))
        tags = {t.get("k"): t.get("v") for t in rel.iter("tag")}
        members = [(m.get("type"), m.get("role"), int(m.get("ref"))) for m in rel.iter("member")]
        if tags.get("type") == "lanelet":
            roles = {role: ref for typ, role, ref in members if typ == "way"}
            lanelets[rid] = (ways[roles["left"]], ways[roles["right"]])
            lanelet_regs[rid] = [ref for typ, role, ref in members if role == "regulatory_element"]
        else:
            regelems[rid] = (tags, members)
    return Osm(root, nodes, ways, way_tags, lanelets, lanelet_regs, regelems)


@dataclass
class Recording:
    header: str
    lines: list[str]
    track: np.ndarray
    frame: np.ndarray
    ts: np.ndarray
    agent: list[str]
    xy: np.ndarray
    v: np.ndarray
    psi: np.ndarray
    speed: np.ndarray
    ground_truth: dict[str, list[int]]


@pytest.fixture(scope="session")
def recordings() -> dict[int, Recording]:
    out = {}
    for rec in RECORDINGS:
        text = (TRACKS / f"vehicle_tracks_{rec:03d}.csv").read_text()
        header, *lines = text.splitlines()
        rows = list(csv.reader(lines))
        num = np.array([[float(r[i]) for i in (0, 1, 2, 4, 5, 6, 7, 8)] for r in rows])
        gt = json.loads((TRACKS / f"ground_truth_{rec:03d}.json").read_text())
        out[rec] = Recording(
            header, lines, num[:, 0].astype(int), num[:, 1].astype(int), num[:, 2].astype(int),
            [r[3] for r in rows], num[:, 3:5], num[:, 5:7], num[:, 7], np.hypot(num[:, 5], num[:, 6]), gt,
        )
    return out


@pytest.fixture(scope="session")
def generator_map(tmp_path_factory: pytest.TempPathFactory) -> SceneMap:
    work = tmp_path_factory.mktemp("syn_net")
    return build_scene_map(build_network(work))


def _inside_any(points: np.ndarray, polygons: list[np.ndarray]) -> np.ndarray:
    """Boolean mask: points inside at least one polygon (even-odd rule, bbox prefilter)."""
    inside = np.zeros(len(points), dtype=bool)
    for poly in polygons:
        lo, hi = poly.min(axis=0), poly.max(axis=0)
        cand = np.where(~inside & np.all((points >= lo) & (points <= hi), axis=1))[0]
        if cand.size == 0:
            continue
        x, y = points[cand, 0], points[cand, 1]
        hit = np.zeros(cand.size, dtype=bool)
        x1, y1 = poly[:, 0], poly[:, 1]
        x2, y2 = np.roll(x1, -1), np.roll(y1, -1)
        for a, b, c, d in zip(x1, y1, x2, y2):
            if b == d:
                continue
            crosses = ((b > y) != (d > y)) & (x < (c - a) * (y - b) / (d - b) + a)
            hit ^= crosses
        inside[cand[hit]] = True
    return inside


def _radius(p: np.ndarray) -> np.ndarray:
    return np.hypot(p[..., 0] - CENTER[0], p[..., 1] - CENTER[1])


# ----------------------------------------------------------------------------------------------
# Generator
# ----------------------------------------------------------------------------------------------
def test_generation_is_deterministic(tmp_path: Path) -> None:
    a, b = tmp_path / "a", tmp_path / "b"
    sa = generate_synthetic_scene(a, recordings=(0, 1), duration_s=30.0)
    sb = generate_synthetic_scene(b, recordings=(0, 1), duration_s=30.0)
    assert sa["recordings"] == sb["recordings"]
    files_a = sorted(p.relative_to(a) for p in a.rglob("*") if p.is_file())
    files_b = sorted(p.relative_to(b) for p in b.rglob("*") if p.is_file())
    assert files_a == files_b
    assert Path("maps", f"{SCENE_NAME}.osm") in files_a
    assert Path("recorded_trackfiles", SCENE_NAME, "vehicle_tracks_001.csv") in files_a
    assert Path("recorded_trackfiles", SCENE_NAME, "ground_truth_001.json") in files_a
    for rel in files_a:
        assert (a / rel).read_bytes() == (b / rel).read_bytes(), rel
    lines = (a / "recorded_trackfiles" / SCENE_NAME / "vehicle_tracks_000.csv").read_text().splitlines()
    assert lines[0] == CSV_HEADER and len(lines) > 100
    assert max(int(line.split(",")[1]) for line in lines[1:]) == 300
    # the short run's map is the committed map (the map does not depend on the recordings)
    assert (a / "maps" / f"{SCENE_NAME}.osm").read_bytes() == MAP.read_bytes()
    # regenerating in place replaces the previous output; leftovers of the staging are gone
    generate_synthetic_scene(a, recordings=(0,), duration_s=5.0)
    assert not (a / "recorded_trackfiles" / SCENE_NAME / "vehicle_tracks_001.csv").exists()
    assert sorted(p.name for p in tmp_path.iterdir()) == ["a", "b"]


def test_refuses_to_replace_foreign_folder(tmp_path: Path) -> None:
    (tmp_path / "keep.txt").write_text("not a scene")
    with pytest.raises(InputError):
        generate_synthetic_scene(tmp_path, recordings=(0,), duration_s=5.0)
    assert (tmp_path / "keep.txt").exists()


def test_projection_round_trip_is_mm_exact() -> None:
    for x, y in [(1000.0, 1000.0), (887.123, 1111.987), (1112.5, 886.25)]:
        lat, lon = local_to_latlon(x, y)
        back = latlon_to_local(float(format(lat, ".12g")), float(format(lon, ".12g")))
        assert math.dist(back, (x, y)) < 1e-3


# ----------------------------------------------------------------------------------------------
# Committed map
# ----------------------------------------------------------------------------------------------
def test_map_format(osm: Osm) -> None:
    text = MAP.read_text()
    assert text.startswith('<?xml version="1.0"?>\n<osm version="0.6" generator="lanelet2">\n')
    assert osm.root.get("version") == "0.6" and osm.root.get("generator") == "lanelet2"
    digits = []
    for node in osm.root.iter("node"):
        assert set(node.attrib) == {"id", "visible", "version", "lat", "lon"}
        assert len(node) == 0
        for key in ("lat", "lon"):
            digits.append(len(node.get(key).lstrip("-0.").replace(".", "")))
    # 12 significant digits (fewer only where trailing zeros were dropped)
    assert max(digits) == 12 and np.mean(np.array(digits) >= 11) > 0.95
    assert min(osm.nodes) == 1000 and max(osm.nodes) < 10000
    assert min(osm.ways) == 10000 and max(osm.ways) < 30000
    assert min(osm.lanelets) == 30000 and max(osm.lanelets) < 50000
    assert min(osm.regelems) == 50000
    assert sorted(osm.nodes) == list(range(1000, 1000 + len(osm.nodes)))
    assert len(osm.lanelets) == 32
    used_nodes = {n for nodes in osm.ways.values() for n in nodes}
    assert used_nodes == set(osm.nodes)
    for rel in osm.root.iter("relation"):
        if rel.get("id") in {str(i) for i in osm.lanelets}:
            tags = [(t.get("k"), t.get("v")) for t in rel.iter("tag")]
            assert tags == [("location", "urban"), ("one_way", "yes"), ("region", "us-ca"),
                            ("subtype", "road"), ("type", "lanelet")]
    allowed = {("line_thin", "solid"), ("line_thin", "dashed"), ("curbstone", "low"), ("virtual", None),
               ("traffic_sign", "usR1-2")}
    for tags in osm.way_tags.values():
        assert (tags.get("type"), tags.get("subtype")) in allowed, tags
    # the scene sits around local (1000, 1000)
    xy = np.array(list(osm.nodes.values()))
    assert np.all(np.abs(xy - np.array(CENTER)) < 130.0)


def test_map_matches_generator_geometry(osm: Osm, generator_map: SceneMap) -> None:
    assert set(osm.nodes) == set(generator_map.nodes)
    err = max(math.dist(osm.nodes[nid], xy) for nid, xy in generator_map.nodes.items())
    assert err < 1e-3, f"max projection error {err * 1000:.3f} mm"
    assert {wid: list(w.nodes) for wid, w in generator_map.ways.items()} == osm.ways
    for lid, ll in generator_map.lanelets.items():
        assert osm.lanelets[lid] == (osm.ways[ll.left], osm.ways[ll.right])
        assert osm.lanelet_regs[lid] == list(ll.regulatory_elements)


def test_lanelet_topology(osm: Osm) -> None:
    ends: dict[tuple[int, int], list[int]] = {}
    starts: dict[tuple[int, int], list[int]] = {}
    for lid in osm.lanelets:
        ends.setdefault(osm.end(lid), []).append(lid)
        starts.setdefault(osm.start(lid), []).append(lid)
        left, right = osm.lanelets[lid]
        width = np.linalg.norm(osm.nodes[left[0]] - osm.nodes[right[0]])
        assert abs(width - LANE_WIDTH) < 0.05
        # left bound is on the left of the driving direction
        c = osm.centre(lid)
        d = c[1] - c[0]
        lv = osm.nodes[left[0]] - c[0]
        assert d[0] * lv[1] - d[1] * lv[0] > 0
    merges = [lids for lids in ends.values() if len(lids) == 2]
    diverges = [lids for lids in starts.values() if len(lids) == 2]
    assert len(merges) == 4 and len(diverges) == 4
    assert all(len(lids) <= 2 for lids in [*ends.values(), *starts.values()])
    # the drivable network is one strongly connected ring with 4 sources and 4 sinks
    sources = [lid for lid in osm.lanelets if not osm.predecessors(lid)]
    sinks = [lid for lid in osm.lanelets if not osm.successors(lid)]
    assert len(sources) == 4 and len(sinks) == 4
    for lid in sources:
        assert _radius(osm.centre(lid)[0]) > RING_RADIUS + 60
    for lid in sinks:
        assert _radius(osm.centre(lid)[-1]) > RING_RADIUS + 60


def test_right_of_way_elements(osm: Osm) -> None:
    speed = [rid for rid, (tags, _) in osm.regelems.items() if tags.get("subtype") == "speed_limit"]
    assert len(speed) == 1 and osm.regelems[speed[0]][0] == {
        "sign_type": "25mph", "subtype": "speed_limit", "type": "regulatory_element"}
    assert all(speed[0] in regs for regs in osm.lanelet_regs.values())
    rows = {rid: members for rid, (tags, members) in osm.regelems.items() if tags.get("subtype") == "right_of_way"}
    assert len(rows) == 4
    half = LANE_WIDTH / 2
    for rid, members in rows.items():
        roles: dict[str, list[int]] = {}
        for _, role, ref in members:
            roles.setdefault(role, []).append(ref)
        assert sorted(roles) == ["ref_line", "refers", "right_of_way", "yield"]
        (yld,), (prio,) = roles["yield"], roles["right_of_way"]
        # yield lanelet = entry passage: from outside the ring onto the ring, fed by an arm
        yc = osm.centre(yld)
        assert _radius(yc[0]) > RING_RADIUS + half + 1.0
        assert abs(_radius(yc[-1]) - RING_RADIUS) < 0.3
        (pred,) = osm.predecessors(yld)
        assert _radius(osm.centre(pred)[0]) > RING_RADIUS + 60
        # right-of-way lanelet is on the ring and merges with the yield lanelet
        pc = osm.centre(prio)
        assert np.all(np.abs(_radius(pc) - RING_RADIUS) < 1.0)
        assert osm.end(prio) == osm.end(yld)
        assert all(np.all(np.abs(_radius(osm.centre(s)) - RING_RADIUS) < 1.0) for s in osm.successors(yld))
        assert rid in osm.lanelet_regs[yld] and rid in osm.lanelet_regs[prio]
        (ref_line,), (sign,) = roles["ref_line"], roles["refers"]
        assert tuple(osm.ways[ref_line]) == osm.start(yld)
        assert osm.way_tags[sign] == {"type": "traffic_sign", "subtype": "usR1-2"}
        assert np.linalg.norm(osm.nodes[osm.ways[sign][1]] - osm.nodes[osm.start(yld)[1]]) < 3.0


# ----------------------------------------------------------------------------------------------
# Committed recordings
# ----------------------------------------------------------------------------------------------
_NUMBER = re.compile(r"^-?\d+(\.\d{0,2}[1-9])?$")


def test_csv_layout_and_frames(recordings: dict[int, Recording]) -> None:
    for rec, r in recordings.items():
        assert r.header == CSV_HEADER
        ids = np.unique(r.track)
        assert len(ids) >= 100, f"recording {rec}: {len(ids)} vehicles"
        assert ids.tolist() == list(range(1, len(ids) + 1))
        order = np.lexsort((r.frame, r.track))
        assert np.array_equal(order, np.arange(len(order))), "rows not sorted by track, frame"
        assert np.array_equal(r.ts, r.frame * 100)
        assert 1 <= r.frame.min() <= 50 and r.frame.max() == FRAMES  # the scene starts empty
        first = np.array([r.frame[r.track == t].min() for t in ids])
        assert np.all(np.diff(first) >= 0), "track ids not in order of appearance"
        same = r.track[1:] == r.track[:-1]
        assert np.all(np.diff(r.frame)[same] == 1), "frames of a track are not consecutive 10 Hz"
        assert set(r.agent) == {"car"}
        for line in r.lines[:: max(1, len(r.lines) // 2000)]:
            for value in line.split(",")[4:]:
                assert _NUMBER.match(value), value
        assert np.all((r.psi >= -math.pi - 5e-4) & (r.psi <= math.pi + 5e-4))  # (-pi, pi], 3 decimals
        assert np.allclose(r.v, r.speed[:, None] * np.column_stack([np.cos(r.psi), np.sin(r.psi)]), atol=0.02)
        # displacement between frames agrees with the recorded speed
        disp = np.linalg.norm(np.diff(r.xy, axis=0), axis=1)[same]
        mean_speed = (r.speed[1:] + r.speed[:-1])[same] / 2
        assert np.percentile(np.abs(disp - 0.1 * mean_speed), 99) < 0.05
        lengths = np.array([float(line.split(",")[9]) for line in r.lines])
        widths = np.array([float(line.split(",")[10]) for line in r.lines])
        assert lengths.min() >= 3.8 and lengths.max() <= 5.5 and widths.min() >= 1.6 and widths.max() <= 2.1
        assert len(np.unique(lengths)) > 30, "vehicles are not heterogeneous"


def test_points_inside_lanelets(osm: Osm, recordings: dict[int, Recording]) -> None:
    polygons = [osm.polygon(lid) for lid in sorted(osm.lanelets)]
    for rec, r in recordings.items():
        share = _inside_any(r.xy, polygons).mean()
        assert share >= 0.995, f"recording {rec}: {share:.4f} of centre points inside lanelets"


def test_ground_truth_sequences(osm: Osm, recordings: dict[int, Recording]) -> None:
    entries = {lid for lid in osm.lanelets if not osm.predecessors(lid)}
    exits = {lid for lid in osm.lanelets if not osm.successors(lid)}
    movements: set[tuple[int, int]] = set()
    for rec, r in recordings.items():
        assert sorted(r.ground_truth, key=int) == [str(t) for t in range(1, r.track.max() + 1)]
        inside = 0
        for tid, seq in r.ground_truth.items():
            assert seq[0] in entries
            for a, b in zip(seq, seq[1:]):
                assert b in osm.successors(a), (rec, tid, a, b)
            mask = r.track == int(tid)
            if r.frame[mask].max() < FRAMES:  # left the network before the end: a whole route
                assert seq[-1] in exits, (rec, tid)
                movements.add((seq[0], seq[-1]))
            inside += _inside_any(r.xy[mask], [osm.polygon(lid) for lid in seq]).sum()
        assert inside / len(r.track) >= 0.995
    # all 12 entry -> other exit movements occur
    crossings = {(a, b) for a, b in movements if np.linalg.norm(osm.centre(a)[0] - osm.centre(b)[-1]) > 20}
    assert len(crossings) == 12


def test_vehicles_yield_at_entries(osm: Osm, recordings: dict[int, Recording]) -> None:
    """Entering vehicles stand (< 0.5 m/s for >= 1 s) at the yield line while ring traffic passes."""
    yields = []
    for tags, members in osm.regelems.values():
        if tags.get("subtype") != "right_of_way":
            continue
        yld = next(ref for _, role, ref in members if role == "yield")
        line = np.mean([osm.nodes[n] for n in osm.start(yld)], axis=0)
        merge = np.mean([osm.nodes[n] for n in osm.end(yld)], axis=0)
        yields.append((line, merge))
    for rec, r in recordings.items():
        events = 0
        on_ring = (np.abs(_radius(r.xy) - RING_RADIUS) < LANE_WIDTH / 2) & (r.speed > 2.0)
        for line, merge in yields:
            waiting = (r.speed < 0.5) & (np.linalg.norm(r.xy - line, axis=1) < 8.0) & (
                _radius(r.xy) > RING_RADIUS + LANE_WIDTH / 2)
            passing = on_ring & (np.linalg.norm(r.xy - merge, axis=1) < 15.0)
            passing_frames = set(r.frame[passing].tolist())
            for tid in np.unique(r.track[waiting]):
                frames = r.frame[waiting & (r.track == tid)]
                if len(frames) >= 10 and passing_frames.intersection(frames.tolist()):
                    events += 1
        assert events >= 5, f"recording {rec}: only {events} yielding vehicles"
        # nobody stands on the ring itself
        ring = np.abs(_radius(r.xy) - RING_RADIUS) < 1.0
        assert (r.speed[ring] < 0.5).mean() < 0.01
