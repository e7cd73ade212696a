"""Plain XML (nodes, edges, connections) written from a network plan, compiled by the packaged
netconvert, and the compiled net.xml finished (see :mod:`converters.network`). The plan is a
:class:`converters.network.NetworkBuild`; it is named in annotations only, so nothing here imports
:mod:`converters.network`."""

from __future__ import annotations

import os
import re
import subprocess
from dataclasses import dataclass, field
from pathlib import Path
from typing import Sequence

import numpy as np
from lxml import etree

from converters.errors import ConversionError
from converters.geometry import cumulative_length, simplify_keep
from converters.right_of_way import Prohibition
from converters.sumo_home import sumo_binary

# --------------------------------------------------------------------------------------------
# plain XML + netconvert


def _fmt_shape(xy: np.ndarray) -> str:
    return " ".join(f"{x:.3f},{y:.3f}" for x, y in xy)


def _hull(points: np.ndarray) -> np.ndarray:
    """Convex hull (monotone chain) of (n, 2) points, counter-clockwise."""
    pts = np.unique(np.round(points, 3), axis=0)
    if len(pts) < 3:
        return pts
    pts = pts[np.lexsort((pts[:, 1], pts[:, 0]))]

    def cross(o, a, b):
        return (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0])

    lower: list = []
    for p in pts:
        while len(lower) >= 2 and cross(lower[-2], lower[-1], p) <= 0:
            lower.pop()
        lower.append(p)
    upper: list = []
    for p in pts[::-1]:
        while len(upper) >= 2 and cross(upper[-2], upper[-1], p) <= 0:
            upper.pop()
        upper.append(p)
    return np.array(lower[:-1] + upper[:-1])


def write_plain_xml(build: NetworkBuild, prefix: Path, prohibitions: Sequence[Prohibition] = ()) -> dict[str, Path]:
    """Write ``prefix.nod.xml``, ``.edg.xml``, ``.con.xml`` (with ``prohibitions`` as ``<prohibition>``
    elements after the connections); returns the paths."""
    nod = etree.Element("nodes")
    for nid, n in build.nodes.items():
        attrs = {"id": nid, "x": f"{n['x']:.3f}", "y": f"{n['y']:.3f}", "type": n.get("type", "priority")}
        if n["kind"] == "junction":
            attrs["shape"] = _fmt_shape(_hull(n["points"]))
            attrs["rightOfWay"] = "edgePriority"
        else:
            c = np.array([n["x"], n["y"]])
            sq = c + 0.3 * np.array([[-1, -1], [1, -1], [1, 1], [-1, 1]])
            attrs["shape"] = _fmt_shape(sq)
        etree.SubElement(nod, "node", attrs)
    edg = etree.Element("edges")
    for eid, e in build.edges.items():
        el = etree.SubElement(edg, "edge", {
            "id": eid, "from": e["from"], "to": e["to"], "priority": str(e["priority"]),
            "numLanes": str(len(e["lanes"])), "speed": f"{e['speed']:.2f}", "spreadType": "center",
            "shape": _fmt_shape(e["shape"]),
        })
        for k, ln in enumerate(e["lanes"]):
            la = {"index": str(k), "width": f"{ln['width']:.2f}", "speed": f"{ln['speed']:.2f}"}
            if len(e["lanes"]) > 1:
                la["shape"] = _fmt_shape(ln["shape"])
                # permitted classes; an empty set does not survive netconvert, so a solid line lets
                # only emergency vehicles across
                la["changeLeft"] = "all" if ln["change_left"] else "emergency"
                la["changeRight"] = "all" if ln["change_right"] else "emergency"
            lane = etree.SubElement(el, "lane", la)
            etree.SubElement(lane, "param", {"key": "lanelet", "value": str(ln["lanelet"])})
        etree.SubElement(el, "param", {"key": "lanelets", "value": " ".join(str(ln["lanelet"]) for ln in e["lanes"])})
    con = etree.Element("connections")
    for c in build.connections:
        attrs = {"from": c["from"], "to": c["to"], "fromLane": str(c["fromLane"]), "toLane": str(c["toLane"])}
        if c["internal"]:
            attrs["shape"] = _fmt_shape(c["shape"])
        el = etree.SubElement(con, "connection", attrs)
        if c["via"]:
            etree.SubElement(el, "param", {"key": "via", "value": " ".join(str(v) for v in c["via"])})
    for pr in prohibitions:
        etree.SubElement(con, "prohibition", pr.attrs())
    paths = {"nod": prefix.with_suffix(".nod.xml"), "edg": prefix.with_suffix(".edg.xml"), "con": prefix.with_suffix(".con.xml")}
    for key, tree in (("nod", nod), ("edg", edg), ("con", con)):
        etree.ElementTree(tree).write(str(paths[key]), pretty_print=True, xml_declaration=True, encoding="UTF-8")
    return paths


NETCONVERT_OPTIONS = (
    "--offset.disable-normalization", "true",
    "--no-turnarounds", "true",
    "--junctions.corner-detail", "5",
    "--junctions.internal-link-detail", "20",
    "--default.junctions.radius", "0.1",
    "--junctions.limit-turn-speed", "-1",
    "--geometry.avoid-overlap", "false",
    "--check-lane-foes.all", "true",
    "--no-warnings", "false",
)


def run_netconvert(paths: dict[str, Path], net_path: Path) -> list[str]:
    """Compile plain XML into ``net_path``; returns netconvert's warnings, raises on errors."""
    cmd = [sumo_binary("netconvert"), "-n", str(paths["nod"]), "-e", str(paths["edg"]), "-x", str(paths["con"]),
           "-o", str(net_path), *NETCONVERT_OPTIONS]
    proc = subprocess.run(cmd, capture_output=True, text=True, env={**os.environ, "LC_ALL": "C"})
    text = proc.stdout + proc.stderr
    errors = [ln for ln in text.splitlines() if ln.startswith("Error")]
    if proc.returncode != 0 or errors:
        first = errors[0] if errors else text.strip().splitlines()[-1] if text.strip() else f"exit {proc.returncode}"
        raise ConversionError(f"netconvert failed on {paths['edg'].name}: {first}; report the map that triggers it")
    return [re.sub(r"\s+", " ", ln.strip()) for ln in text.splitlines() if ln.startswith("Warning")]


def _finish_net_file(build: NetworkBuild, net_path: Path) -> None:
    """Add ``<param key="via">`` (lanelets a connection passes inside its junction) to the net.xml;
    netconvert drops connection params from plain XML. Also drops netconvert's leading comment (its
    run time and the temporary input paths), so that a conversion is reproducible byte for byte and
    names no folder of the machine that ran it."""
    via = {(c["from"], c["to"], str(c["fromLane"]), str(c["toLane"])): c["via"] for c in build.connections if c["via"]}
    inferred = {(c["from"], c["to"], str(c["fromLane"]), str(c["toLane"])) for c in build.connections if c.get("inferred")}
    root = etree.parse(str(net_path)).getroot()
    for el in root.iterfind("connection"):
        key = (el.get("from"), el.get("to"), el.get("fromLane"), el.get("toLane"))
        if key in via:
            etree.SubElement(el, "param", {"key": "via", "value": " ".join(str(v) for v in via[key])})
        if key in inferred:
            etree.SubElement(el, "param", {"key": "inferred", "value": "traffic"})
    _own_internal_lengths(root)
    # the root alone: the comment before it is left out
    net_path.write_bytes(etree.tostring(root, xml_declaration=True, encoding="UTF-8") + b"\n")


@dataclass(frozen=True)
class MidRoadTurn:
    """Recorded traffic turned from lanelet ``from_lanelet`` (at normalised position ``from_t`` of its
    unit) onto ``to_lanelet`` (at ``to_t``) in the middle of both, e.g. a U-turn across a two-way road.
    Both roads are cut there at one node and a connection inferred from traffic added between them;
    ``xy`` are the recorded points of the turn."""

    from_lanelet: int
    from_t: float
    to_lanelet: int
    to_t: float
    xy: np.ndarray = field(repr=False, compare=False)


@dataclass(frozen=True)
class InferredConnection:
    """A connection the map lacks, inferred from recorded traffic: a vehicle left lane ``from_lane`` of
    ``from_edge`` at its end and entered ``to_lane`` of ``to_edge`` at its start through one junction.
    ``xy`` are its recorded points in between (the internal lane's shape runs through them)."""

    from_edge: str
    from_lane: int
    to_edge: str
    to_lane: int
    xy: np.ndarray = field(repr=False, compare=False)


def add_inferred_connections(build: NetworkBuild, inferred: Sequence[InferredConnection]) -> list[dict]:
    """Append ``inferred`` to the plan's connections (each once; both edges must meet at one junction);
    returns the records for the manifest (``junction`` is the SUMO node)."""
    have = {(c["from"], c["fromLane"], c["to"], c["toLane"]) for c in build.connections}
    out = []
    for ic in inferred:
        key = (ic.from_edge, ic.from_lane, ic.to_edge, ic.to_lane)
        a, b = build.edges.get(ic.from_edge), build.edges.get(ic.to_edge)
        if key in have or a is None or b is None or a["to"] != b["from"]:
            continue
        if not (0 <= ic.from_lane < len(a["lanes"]) and 0 <= ic.to_lane < len(b["lanes"])):
            continue
        have.add(key)
        start = np.asarray(a["lanes"][ic.from_lane]["shape"], float)[-1]
        end = np.asarray(b["lanes"][ic.to_lane]["shape"], float)[0]
        shape = np.vstack([start[None, :], np.asarray(ic.xy, float).reshape(-1, 2), end[None, :]])
        build.connections.append({"from": ic.from_edge, "fromLane": ic.from_lane, "to": ic.to_edge,
                                  "toLane": ic.to_lane, "shape": simplify_keep(shape, 0.05), "internal": True,
                                  "from_lanelet": a["lanes"][ic.from_lane]["lanelet"], "via": [], "node": a["to"],
                                  "inferred": True})
        out.append({"from": ic.from_edge, "fromLane": ic.from_lane, "to": ic.to_edge, "toLane": ic.to_lane,
                    "junction": a["to"]})
    return out


def _own_internal_lengths(root: etree._Element) -> None:
    """netconvert puts straight junction passages from one edge to the same next edge on one internal
    edge and gives all its lanes their average length, however different their shapes (a passage drawn
    out through a neighbouring lanelet and back). SUMO moves vehicles by ``length``, so each internal
    lane of such an edge gets its own shape's length (lane changes never happen inside a junction)."""
    for e in root.iterfind("edge"):
        if e.get("function") != "internal":
            continue
        lanes = e.findall("lane")
        if len(lanes) < 2:
            continue
        for ln in lanes:
            pts = np.array([[float(v) for v in p.split(",")[:2]] for p in ln.get("shape").split()])
            own = float(cumulative_length(pts)[-1]) if len(pts) > 1 else 0.0
            if abs(own - float(ln.get("length"))) > 0.01:
                ln.set("length", f"{max(own, 0.1):.2f}")
