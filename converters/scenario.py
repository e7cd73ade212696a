"""The converter's single entry point: INTERACTION map (+ recordings) -> SUMO scenario directory.

Output layout (a contract other tools read)::

    DIR/manifest.json            sources with sha256, converter version, counts, per-track match quality
    DIR/<scene>.net.xml
    DIR/recordings/NNN.rou.xml   one <vehicle id="<track_id>"> per matched track
    DIR/recordings/NNN.tracks.npz recorded trajectories for exact replay (see ``write_tracks``)
    DIR/recordings/NNN.sumocfg   ``sumo-gui -c`` on it opens the scene and plays the traffic

Writing is atomic: everything is built in a hidden sibling directory and swapped in at the end, so a
failed run leaves no partial DIR and never damages an earlier good one.
"""

from __future__ import annotations

import hashlib
import json
import os
import shutil
import tempfile
import time
from dataclasses import dataclass, field
from pathlib import Path
from typing import Callable, Sequence

import numpy as np
from lxml import etree

from converters import CONVERTER_VERSION
from converters.errors import ConversionError, InputError
from converters.lanelet2 import Origin, read_lanelet_map
from converters.matching import MatchConfig, Matcher, MatchResult
from converters.network import InferredConnection, MidRoadTurn, NetworkConfig, build_network
from converters.sumonet import SumoNet, read_sumo_net
from converters.tracks import Recording, Track, read_tracks
from converters.traffic_lanes import LaneFit, TrafficLaneConfig, apply_lanes, fit_lanes, stream_partings

#: Lane centre-line geometries (``ConvertRequest.lane_geometry``); ``auto``: ``traffic`` where there are
#: recordings, else ``lanelet``.
LANE_GEOMETRIES = ("auto", "lanelet", "traffic")

#: What the traffic geometry comes with unless a config says otherwise (measured on FT 000-004 with
#: ``benchmarks/fidelity.py --all``:
#: route length error median 1.7-2.0 %, p90 6.4-7.4 %, against 5.0-6.4 / 12.1-14.5 % without them and
#: 6.9-7.7 / 12.0-15.0 % with the lanelet geometry; README "Lane geometry"):
#: road pieces shorter than this between two junctions become junction (``NetworkConfig.join_short_roads``)
TRAFFIC_JOIN_SHORT_ROADS = 6.0
#: and where streams through a lane drive more than this apart, that stretch becomes junction
#: (``TrafficLaneConfig.stream_tolerance``)
TRAFFIC_STREAM_TOLERANCE = 3.0

#: A recording fits its map when at least this share of its (thinned) points lies in the matched lanes.
MIN_FIT_FRACTION = 0.5

# vType parameters: the SHAIL paper's IDM (v0 8.94 m/s, s0 3 m, T 0.5 s, a 3 m/s2, b 2.5 m/s2, delta 4)
IDM_VTYPE = {"carFollowModel": "IDM", "accel": "3.0", "decel": "2.5", "tau": "0.5", "minGap": "3.0",
             "delta": "4", "emergencyDecel": "9.0", "sigma": "0", "speedFactor": "1", "vClass": "passenger"}


@dataclass(frozen=True)
class ConvertRequest:
    """What to convert: a map, optional recordings (number -> CSV path), where to write."""

    map_path: Path
    out_dir: Path
    recordings: dict[int, Path] = field(default_factory=dict)
    scene: str | None = None
    origin: Origin = Origin()
    #: ``None``: the lane geometry's default (with ``traffic``: roads shorter than
    #: :data:`TRAFFIC_JOIN_SHORT_ROADS` joined into junctions; with ``lanelet``: ``NetworkConfig()``)
    network: NetworkConfig | None = None
    matching: MatchConfig = MatchConfig()
    #: a defect of a regulatory element refuses the map (else it costs the member or element, with a warning)
    strict: bool = False
    #: where tracks leave the network's connectivity from one edge's end to another's start at one
    #: junction, add that connection (flagged in the manifest as inferred from traffic) and match again
    infer_connections: bool = True
    #: lane centre lines: ``lanelet`` (the lanelets' centre lines), ``traffic`` (where the recorded
    #: traffic drives, see :mod:`converters.traffic_lanes`; needs recordings) or ``auto`` (``traffic``
    #: where there are recordings, else ``lanelet``)
    lane_geometry: str = "auto"
    #: ``None``: the lane geometry's default (with ``traffic``: stream junctions at
    #: :data:`TRAFFIC_STREAM_TOLERANCE`; with ``lanelet``: none)
    traffic: TrafficLaneConfig | None = None

    def __post_init__(self) -> None:
        for n in self.recordings:
            if not 0 <= n <= 999:
                raise InputError(f"recording number {n} is outside 0-999; use 3-digit recording numbers")
        if self.lane_geometry not in LANE_GEOMETRIES:
            raise InputError(f"lane geometry {self.lane_geometry!r} is unknown; use one of {', '.join(LANE_GEOMETRIES)}")
        if self.lane_geometry == "traffic" and not self.recordings:
            raise InputError("lane geometry 'traffic' fits lanes to recorded traffic and needs recordings; "
                             "give --recordings (or --tracks), or use --lane-geometry lanelet")
        if self.traffic_config.stream_tolerance > 0 and self.geometry != "traffic":
            raise InputError(f"stream junctions ({self.traffic_config.stream_tolerance:g} m) are found in the recorded "
                             "traffic and go with the traffic lane geometry; add --lane-geometry traffic (and "
                             "recordings) or drop --stream-junctions")

    @property
    def geometry(self) -> str:
        """The lane geometry used: ``lane_geometry`` with ``auto`` resolved."""
        if self.lane_geometry == "auto":
            return "traffic" if self.recordings else "lanelet"
        return self.lane_geometry

    @property
    def network_config(self) -> NetworkConfig:
        """``network``, or the lane geometry's default."""
        if self.network is not None:
            return self.network
        return NetworkConfig(join_short_roads=TRAFFIC_JOIN_SHORT_ROADS) if self.geometry == "traffic" else NetworkConfig()

    @property
    def traffic_config(self) -> TrafficLaneConfig:
        """``traffic``, or the lane geometry's default."""
        if self.traffic is not None:
            return self.traffic
        if self.geometry == "traffic":
            return TrafficLaneConfig(stream_tolerance=TRAFFIC_STREAM_TOLERANCE)
        return TrafficLaneConfig()

    @property
    def scene_name(self) -> str:
        return self.scene or self.map_path.stem


def recordings_from_root(data_root: Path, scene: str, numbers: Sequence[int]) -> tuple[Path, dict[int, Path]]:
    """Resolve ``maps/<scene>.osm`` and ``recorded_trackfiles/<scene>/vehicle_tracks_NNN.csv``."""
    map_path = data_root / "maps" / f"{scene}.osm"
    if not map_path.is_file():
        avail = sorted(p.stem for p in (data_root / "maps").glob("*.osm")) if (data_root / "maps").is_dir() else []
        hint = f"scenes there: {', '.join(avail)}" if avail else "the data root needs maps/<scene>.osm"
        raise InputError(f"{map_path}: map not found; {hint}")
    recs = {}
    for n in numbers:
        p = data_root / "recorded_trackfiles" / scene / f"vehicle_tracks_{n:03d}.csv"
        if not p.is_file():
            raise InputError(f"{p}: recording {n:03d} of {scene} not found; check --recordings")
        recs[n] = p
    return map_path, recs


def sha256(path: Path) -> str:
    h = hashlib.sha256()
    with open(path, "rb") as f:
        for chunk in iter(lambda: f.read(1 << 20), b""):
            h.update(chunk)
    return h.hexdigest()


Progress = Callable[[str, float], None]


def convert_scenario(req: ConvertRequest, progress: Progress | None = None) -> dict:
    """Convert and write ``req.out_dir`` atomically; returns the manifest."""
    say = progress or (lambda msg, frac: None)
    out = req.out_dir.resolve()
    out.parent.mkdir(parents=True, exist_ok=True)
    tmp = Path(tempfile.mkdtemp(prefix=f".{out.name}.tmp-", dir=out.parent))
    tmp.chmod(0o755)
    try:
        manifest = _convert_into(req, tmp, say)
        _swap_in(tmp, out)
    except BaseException:
        shutil.rmtree(tmp, ignore_errors=True)
        raise
    return manifest


def _swap_in(tmp: Path, out: Path) -> None:
    backup = None
    if out.exists():
        backup = out.parent / f".{out.name}.old-{os.getpid()}"
        out.rename(backup)
    try:
        tmp.rename(out)
    except BaseException:
        if backup is not None:
            backup.rename(out)
        raise
    if backup is not None:
        shutil.rmtree(backup, ignore_errors=True)


def _convert_into(req: ConvertRequest, work: Path, say: Progress) -> dict:
    t0 = time.perf_counter()
    scene = req.scene_name
    say("reading map", 0.0)
    lmap = read_lanelet_map(req.map_path, req.origin, strict=req.strict)
    recordings: dict[int, Recording] = {}
    for k, (n, path) in enumerate(sorted(req.recordings.items())):
        say(f"reading recording {n:03d}", 0.05 + 0.05 * k / max(1, len(req.recordings)))
        recordings[n] = read_tracks(path)
    say("building network", 0.1)
    net_path = work / f"{scene}.net.xml"
    build, warnings = build_network(lmap, net_path, req.network_config)
    net = read_sumo_net(net_path)
    results = _match_all(recordings, Matcher(net, req.matching), say, 0.3, 0.2) if recordings else {}
    inferred, used_by = _inferred(results) if req.infer_connections else ([], {})
    turns, turned_by = _turns(results, build, net) if req.infer_connections else ([], {})
    if inferred or turns:
        say("adding connections inferred from traffic", 0.5)
        build, warnings = build_network(lmap, net_path, req.network_config, inferred=inferred, turns=turns)
        net = read_sumo_net(net_path)
        # connections added at junctions keep every edge: only the tracks that left the network's
        # connectivity are matched again; mid-road turns cut edges (new ids): all are
        again = None if turns else {(n, r.track_id) for n, rs in results.items() for r in rs if r.missing}
        results = _match_all(recordings, Matcher(net, req.matching), say, 0.5, 0.2, results, again)
    fit = LaneFit()
    stretches = (stream_partings(build, _routed(recordings, results), req.traffic_config)
                 if req.geometry == "traffic" else {})
    if stretches:
        # where streams part or meet inside a lanelet, that stretch becomes junction (a passage per stream)
        say("making junctions where streams part", 0.6)
        build, warnings = build_network(lmap, net_path, req.network_config, inferred=inferred, turns=turns, stretches=stretches)
        net = read_sumo_net(net_path)
        # the topology stays but for the stretches: routes keep their edges (those that lost one are matched again)
        results = _reposition_all(recordings, Matcher(net, req.matching), results)
    if req.geometry == "traffic":
        say("fitting lanes to the recorded traffic", 0.7)
        fit = fit_lanes(build, _routed(recordings, results), req.traffic_config)
        build, warnings = build_network(lmap, net_path, req.network_config, inferred=inferred, turns=turns,
                                        lanes=lambda b: apply_lanes(b, fit, req.traffic_config), stretches=stretches)
        net = read_sumo_net(net_path)
        # the topology stays: every route keeps its edges (matched where the lanes cover the lanelets, so
        # a lane moved to one stream of traffic cannot pull another stream onto a wrong route) and takes
        # its positions on the moved lanes
        say("placing routes on the fitted lanes", 0.75)
        results = _reposition_all(recordings, Matcher(net, req.matching), results)
    manifest: dict = {
        "format": "shail-sumo-scenario/1",
        "converter_version": CONVERTER_VERSION,
        "sumo_version": _sumo_version(),
        "scene": scene,
        "origin": {"lat": req.origin.lat, "lon": req.origin.lon},
        "sources": [{"role": "map", "name": req.map_path.name, "sha256": sha256(req.map_path)}],
        "network": {
            "file": net_path.name,
            "counts": {"edges": len(net.edges), "internal_lanes": len(net.internal), "connections": len(net.connections),
                       "junctions": sum(1 for n in build.nodes.values() if n["kind"] == "junction")},
            "map_counts": lmap.counts(),
            "map_skipped": dict(lmap.skipped),
            "map_warnings": list(lmap.warnings),
            "lane_geometry": {"kind": req.geometry, "requested": req.lane_geometry, **fit.manifest()},
            "join_short_roads_m": req.network_config.join_short_roads,
            "stream_tolerance_m": req.traffic_config.stream_tolerance,
            "stream_junctions": {uid: [[round(a, 2), round(b, 2)] for a, b in v] for uid, v in sorted(stretches.items())},
            "right_of_way": [_jsonable(r) for r in build.right_of_way],
            "right_of_way_warnings": list(build.right_of_way_warnings),
            **({"right_of_way_kept_roads": list(build.kept_roads)} if build.kept_roads else {}),
            "all_way_stops": _all_way_stop_records(lmap, build),
            "inferred_connections": _inferred_records(build, used_by, turned_by),
            "netconvert_warnings": warnings,
            "edges": {eid: [ln.lanelet for ln in lanes] for eid, lanes in net.edges.items()},
        },
        "recordings": {},
    }
    if recordings:
        (work / "recordings").mkdir()
    for k, (n, rec) in enumerate(sorted(recordings.items())):
        say(f"writing recording {n:03d}", 0.9 + 0.1 * k / len(recordings))
        tag = f"{n:03d}"
        write_routes(rec, results[n], work / "recordings" / f"{tag}.rou.xml", net)
        write_tracks(rec, work / "recordings" / f"{tag}.tracks.npz")
        write_sumocfg(work / "recordings" / f"{tag}.sumocfg", net_path.name, f"{tag}.rou.xml", rec)
        manifest["sources"].append({"role": f"recording {tag}", "name": rec.path.name, "sha256": sha256(rec.path)})
        matched = [r for r in results[n] if r.ok]
        manifest["recordings"][tag] = {
            "csv": rec.path.name,
            "routes": f"recordings/{tag}.rou.xml",
            "tracks": f"recordings/{tag}.tracks.npz",
            "sumocfg": f"recordings/{tag}.sumocfg",
            "counts": {"rows": rec.n_rows, "vehicle_tracks": len(rec.tracks), "matched": len(matched),
                       "failed": len(results[n]) - len(matched), "skipped_agents": dict(rec.skipped)},
            "time": {"start_s": rec.t_min, "end_s": rec.t_max},
            "match_quality": {str(r.track_id): r.quality() for r in results[n]},
        }
    manifest["elapsed_s"] = round(time.perf_counter() - t0, 3)
    (work / "manifest.json").write_text(json.dumps(manifest, indent=1, sort_keys=False) + "\n")
    say("done", 1.0)
    return manifest


def _match_all(recordings: dict[int, Recording], matcher: Matcher, say: Progress, at: float, span: float,
               before: dict[int, list[MatchResult]] | None = None, only: set[tuple[int, int]] | None = None
               ) -> dict[int, list[MatchResult]]:
    """Match every track of every recording (with ``only``: those (recording, track id), keeping the
    rest of ``before``); a recording that does not fit the map is an input error."""
    out = {}
    for k, (n, rec) in enumerate(sorted(recordings.items())):
        say(f"matching recording {n:03d}", at + span * k / len(recordings))
        if only is None or before is None:
            out[n] = [matcher.match(tr) for tr in rec.tracks]
        else:
            out[n] = [matcher.match(tr) if (n, tr.track_id) in only else r for tr, r in zip(rec.tracks, before[n])]
        _check_fit(rec, out[n])
    return out


def _reposition_all(recordings: dict[int, Recording], matcher: Matcher, results: dict[int, list[MatchResult]]
                    ) -> dict[int, list[MatchResult]]:
    """Every route of ``results`` placed on ``matcher``'s network (same topology, other lane shapes);
    a track whose route does not exist there is matched again."""
    out = {}
    for n, rec in sorted(recordings.items()):
        out[n] = []
        for tr, r in zip(rec.tracks, results[n]):
            moved = matcher.reposition(tr, r)
            out[n].append(moved if moved is not None else matcher.match(tr))
        _check_fit(rec, out[n])
    return out


def _routed(recordings: dict[int, Recording], results: dict[int, list[MatchResult]]) -> list[tuple[Track, tuple[str, ...]]]:
    """Each matched track with its route."""
    out = []
    for n, rec in sorted(recordings.items()):
        by_id = {tr.track_id: tr for tr in rec.tracks}
        out += [(by_id[r.track_id], r.edges) for r in results[n] if r.ok]
    return out


def _turns(results: dict[int, list[MatchResult]], build, net: SumoNet) -> tuple[list[MidRoadTurn], dict[tuple[int, int], list[str]]]:
    """Where tracks turned across opposite lanes mid-road (``MissingLink.turned``): per pair of lanelets,
    one turn at the median of the tracks' positions, shaped by the first track (by recording, id).
    Returns them and the tracks ("NNN:id") per (from lanelet, to lanelet)."""
    def where(edge: str, lane: int, pos: float) -> tuple[int, float]:
        e = build.edges[edge]
        u = build.units[e["unit"]]
        piece = next(p for p in build.pieces[e["unit"]] if p.edge_id == edge)
        f = min(max(pos / max(net.edges[edge][lane].length, 1e-9), 0.0), 1.0)
        return e["lanes"][lane]["lanelet"], (piece.first + f * (piece.last - piece.first)) / (len(u.s) - 1)

    found: dict[tuple[int, int], list[tuple[float, float, np.ndarray]]] = {}
    by: dict[tuple[int, int], list[str]] = {}
    for n in sorted(results):
        for r in sorted(results[n], key=lambda r: r.track_id):
            for ml in r.missing:
                if not ml.turned or ml.from_edge not in build.edges or ml.to_edge not in build.edges:
                    continue
                la, ta = where(ml.from_edge, ml.from_lane, ml.from_pos)
                lb, tb = where(ml.to_edge, ml.to_lane, ml.to_pos)
                found.setdefault((la, lb), []).append((ta, tb, ml.xy))
                by.setdefault((la, lb), []).append(f"{n:03d}:{r.track_id}")
    turns = [MidRoadTurn(la, float(np.median([t[0] for t in v])), lb, float(np.median([t[1] for t in v])), v[0][2])
             for (la, lb), v in sorted(found.items())]
    return turns, by


def _all_way_stop_records(lmap, build) -> list[dict]:
    """Per ``all_way_stop`` element of the map: its approach lanelets and the junctions it makes
    SUMO ``allway_stop`` junctions (every vehicle stops there, then goes in the order of arrival)."""
    return [{"id": s.id, "lanelets": list(s.lanelets),
             "junctions": sorted(nid for nid, n in build.nodes.items() if s.id in n.get("all_way_stop", ()))}
            for s in lmap.all_way_stops]


def _inferred_records(build, used_by: dict[tuple, list[str]], turned_by: dict[tuple[int, int], list[str]]) -> list[dict]:
    """The manifest's list of connections inferred from traffic, with the tracks that drove them."""
    out = []
    for c in build.connections:
        if not c.get("inferred"):
            continue
        key = (c["from"], c["fromLane"], c["to"], c["toLane"])
        lanelets = (build.edges[c["from"]]["lanes"][c["fromLane"]]["lanelet"],
                    build.edges[c["to"]]["lanes"][c["toLane"]]["lanelet"])
        mid_road = key not in used_by
        out.append({"from": c["from"], "fromLane": c["fromLane"], "to": c["to"], "toLane": c["toLane"],
                    "junction": c["node"], "source": "traffic", "kind": "mid-road turn" if mid_road else "junction",
                    "tracks": turned_by.get(lanelets, []) if mid_road else used_by[key]})
    return out


def _inferred(results: dict[int, list[MatchResult]]) -> tuple[list[InferredConnection], dict[tuple, list[str]]]:
    """Connections the tracks needed where they left the network's connectivity at one junction (from
    one edge's end to another's start); the first track (by recording, then id) gives the shape.
    Returns them and, per connection, the tracks ("NNN:id") that needed it."""
    conns: dict[tuple, InferredConnection] = {}
    used_by: dict[tuple, list[str]] = {}
    for n in sorted(results):
        for r in sorted(results[n], key=lambda r: r.track_id):
            for ml in r.missing:
                if not ml.joinable:
                    continue
                key = (ml.from_edge, ml.from_lane, ml.to_edge, ml.to_lane)
                conns.setdefault(key, InferredConnection(ml.from_edge, ml.from_lane, ml.to_edge, ml.to_lane, ml.xy))
                used_by.setdefault(key, []).append(f"{n:03d}:{r.track_id}")
    return list(conns.values()), used_by


def _jsonable(obj: object) -> object:
    if isinstance(obj, dict):
        return {k: _jsonable(v) for k, v in obj.items()}
    if isinstance(obj, (list, tuple)):
        return [_jsonable(v) for v in obj]
    if isinstance(obj, np.generic):
        return obj.item()
    return obj


def _sumo_version() -> str:
    try:
        from importlib.metadata import version

        return version("eclipse-sumo")
    except Exception:  # pragma: no cover
        return "unknown"


def _check_fit(rec: Recording, results: list[MatchResult]) -> None:
    """Recordings that do not fit the map at all (wrong scene or origin) are an input error."""
    if not results:
        return
    fit = float(np.mean([r.in_lane_fraction for r in results]))
    if fit < MIN_FIT_FRACTION:
        raise ConversionError(
            f"{rec.path}: only {100 * fit:.0f} % of recorded points lie on the map's lanes; "
            "the recording belongs to another scene or map origin (check --scene / --map and --origin)"
        )


def write_routes(rec: Recording, results: list[MatchResult], path: Path, net: SumoNet) -> None:
    """One vType and one vehicle per matched track, sorted by departure.

    ``speedFactor`` lets a vehicle reach its recorded top speed on its route's slowest lane (SUMO
    refuses a recorded departure speed above the lane limit otherwise).
    """
    root = etree.Element("routes")
    by_id = {tr.track_id: tr for tr in rec.tracks}
    ok = sorted((r for r in results if r.ok), key=lambda r: (by_id[r.track_id].t[0], r.track_id))
    for r in ok:
        tr = by_id[r.track_id]
        attrs = {"id": f"t{r.track_id}", "length": f"{tr.length:.2f}", "width": f"{tr.width:.2f}",
                 "maxSpeed": f"{max(15.0, float(tr.speed.max()) * 1.2):.2f}", **IDM_VTYPE}
        etree.SubElement(root, "vType", attrs)
    for r in ok:
        tr = by_id[r.track_id]
        slowest = min(ln.speed for e in r.edges for ln in net.edges[e])
        factor = max(1.0, 1.05 * float(tr.speed.max()) / max(slowest, 0.1))
        veh = etree.SubElement(root, "vehicle", {
            "id": str(r.track_id), "type": f"t{r.track_id}", "depart": f"{tr.t[0]:.1f}",
            "departLane": str(r.depart_lane), "departPos": f"{r.depart_pos:.2f}",
            "departSpeed": f"{max(0.0, float(tr.speed[0])):.2f}", "arrivalPos": f"{r.arrival_pos:.2f}",
            "insertionChecks": "none", "speedFactor": f"{factor:.3f}",
        })
        etree.SubElement(veh, "route", {"edges": " ".join(r.edges)})
    etree.ElementTree(root).write(str(path), pretty_print=True, xml_declaration=True, encoding="UTF-8")


def write_tracks(rec: Recording, path: Path) -> None:
    """Recorded trajectories for exact replay, concatenated per track.

    Arrays: ``track_id``, ``length``, ``width`` (n,); ``offsets`` (n+1,) so that track k's samples are
    ``offsets[k]:offsets[k+1]``; per sample ``frame``, ``t`` (s), ``x``, ``y`` (centre, m), ``speed``
    (m/s), ``heading`` (rad, counter-clockwise from +x), ``vx``, ``vy``.
    """
    tr = rec.tracks
    offsets = np.concatenate([[0], np.cumsum([len(t) for t in tr])]).astype(np.int64)

    def cat(name: str) -> np.ndarray:
        return np.concatenate([getattr(t, name) for t in tr]) if tr else np.zeros(0)

    np.savez_compressed(
        path,
        track_id=np.array([t.track_id for t in tr], dtype=np.int64),
        length=np.array([t.length for t in tr]), width=np.array([t.width for t in tr]),
        offsets=offsets, frame=cat("frame").astype(np.int64), t=cat("t"), x=cat("x"), y=cat("y"),
        speed=np.concatenate([t.speed for t in tr]) if tr else np.zeros(0), heading=cat("psi"),
        vx=cat("vx"), vy=cat("vy"),
    )


def write_sumocfg(path: Path, net_name: str, routes_name: str, rec: Recording) -> None:
    """A configuration ``sumo-gui -c`` opens: the scene with its traffic, 0.1 s steps, no teleports."""
    cfg = etree.Element("configuration")
    inp = etree.SubElement(cfg, "input")
    etree.SubElement(inp, "net-file", {"value": f"../{net_name}"})
    etree.SubElement(inp, "route-files", {"value": routes_name})
    tm = etree.SubElement(cfg, "time")
    etree.SubElement(tm, "begin", {"value": f"{np.floor(rec.t_min):.0f}" if rec.tracks else "0"})
    etree.SubElement(tm, "end", {"value": f"{np.ceil(rec.t_max) + 60:.0f}" if rec.tracks else "3600"})
    etree.SubElement(tm, "step-length", {"value": "0.1"})
    proc = etree.SubElement(cfg, "processing")
    etree.SubElement(proc, "time-to-teleport", {"value": "-1"})
    etree.SubElement(proc, "collision.action", {"value": "warn"})
    etree.SubElement(proc, "collision.mingap-factor", {"value": "0"})
    etree.SubElement(proc, "default.speeddev", {"value": "0"})
    rep = etree.SubElement(cfg, "report")
    etree.SubElement(rep, "no-step-log", {"value": "true"})
    etree.ElementTree(cfg).write(str(path), pretty_print=True, xml_declaration=True, encoding="UTF-8")
