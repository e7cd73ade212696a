"""A light, fast reader of the parts of a compiled ``.net.xml`` the converter needs (lxml only)."""

from __future__ import annotations

import os
from collections import defaultdict
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
from lxml import etree


def parse_shape(text: str) -> np.ndarray:
    """SUMO shape string ``"x,y x,y ..."`` -> (n, 2) float array."""
    return np.array([[float(v) for v in p.split(",")[:2]] for p in text.split()], dtype=float).reshape(-1, 2)


@dataclass(frozen=True)
class NetLane:
    id: str
    edge: str
    index: int
    shape: np.ndarray = field(repr=False)
    width: float
    length: float
    lanelet: int | None
    speed: float = 13.89


@dataclass(frozen=True)
class NetConnection:
    from_edge: str
    to_edge: str
    from_lane: int
    to_lane: int
    via: tuple[str, ...]  # internal lane ids in driving order
    state: str
    dir: str = "s"  # SUMO's direction letter: s, l, r, L, R, t (turnaround)


@dataclass(frozen=True)
class SumoNet:
    """Normal edges with their lanes, internal lanes, and connections between normal edges."""

    edges: dict[str, tuple[NetLane, ...]]
    internal: dict[str, NetLane]
    connections: tuple[NetConnection, ...]
    edge_from: dict[str, str]
    edge_to: dict[str, str]

    def successors(self) -> dict[str, set[str]]:
        out: dict[str, set[str]] = defaultdict(set)
        for c in self.connections:
            out[c.from_edge].add(c.to_edge)
        return out


def read_sumo_net(path: str | os.PathLike[str]) -> SumoNet:
    """Read a ``.net.xml`` into :class:`SumoNet`."""
    root = etree.parse(str(Path(path))).getroot()
    edges: dict[str, tuple[NetLane, ...]] = {}
    internal: dict[str, NetLane] = {}
    edge_from: dict[str, str] = {}
    edge_to: dict[str, str] = {}
    for e in root.iterfind("edge"):
        eid = e.get("id")
        func = e.get("function", "normal")
        lanes = []
        for ln in e.iterfind("lane"):
            lanelet = None
            for prm in ln.iterfind("param"):
                if prm.get("key") == "lanelet":
                    lanelet = int(prm.get("value"))
            lanes.append(NetLane(ln.get("id"), eid, int(ln.get("index")), parse_shape(ln.get("shape")),
                                 float(ln.get("width", "3.2")), float(ln.get("length")), lanelet,
                                 float(ln.get("speed", "13.89"))))
        if func == "internal":
            for lane in lanes:
                internal[lane.id] = lane
        elif func == "normal":
            edges[eid] = tuple(sorted(lanes, key=lambda x: x.index))
            edge_from[eid], edge_to[eid] = e.get("from"), e.get("to")
    # connections between normal edges; follow internal chains for their via lanes
    internal_next: dict[str, str] = {}
    raw = []
    for c in root.iterfind("connection"):
        fr, to = c.get("from"), c.get("to")
        if fr in edges:
            raw.append(c)
        elif fr.startswith(":"):
            via = c.get("via")
            src = f"{fr}_{c.get('fromLane')}"
            internal_next[src] = via if via else f"{to}_{c.get('toLane')}"
    conns = []
    for c in raw:
        fr, to = c.get("from"), c.get("to")
        if to not in edges:
            continue
        via = []
        v = c.get("via")
        while v and v in internal and len(via) < 20:
            via.append(v)
            v = internal_next.get(v)
        conns.append(NetConnection(fr, to, int(c.get("fromLane")), int(c.get("toLane")), tuple(via), c.get("state", ""),
                                     c.get("dir", "s")))
    return SumoNet(edges, internal, tuple(conns), edge_from, edge_to)
