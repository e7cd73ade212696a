"""Map-match recorded tracks to connected sequences of SUMO edges (their routes).

Hidden-Markov matching over *states*: normal edges and junction passages (a connection from edge e
to edge f through its internal lanes). Each (thinned) recorded point scores its candidate states by
how far it lies outside the state's lanes and by heading agreement; transitions follow the network
(stay, go to a connected state, skip one) and anything else costs a large jump penalty. The best
state sequence is collapsed to edges and any remaining gap is bridged by a shortest path, so every
route is connected. Vehicles that cut across wide lanelets or wobble (tracking noise) only pay
emission cost, never break the route.
"""

from __future__ import annotations

from collections import defaultdict, deque
from dataclasses import dataclass, field, replace

import numpy as np

from converters.geometry import point_segment_distance, point_segment_distance_pairs, wrap_angle
from converters.sumonet import NetLane, SumoNet
from converters.tracks import Track


@dataclass(frozen=True)
class MatchConfig:
    """Scoring of the matcher (metres, radians)."""

    thin_spacing: float = 1.0  # keep one point per this much travel
    search_radius: float = 3.0  # beyond half the lane width
    sigma_out: float = 0.75  # metres outside a lane that cost 1
    heading_weight: float = 12.0
    off_cost: float = 30.0  # a point with no candidate
    jump_cost: float = 60.0
    skip_cost: float = 3.0
    step_cost: float = 0.3
    turnaround_cost: float = 25.0  # a U-turn must be clearly better than the alternatives
    cell: float = 4.0
    #: a route that advances more than ``detour_ratio`` x the recorded travel + ``detour_slack`` metres
    #: between two consecutive matched points makes a manoeuvre nobody drove there (a turnaround, a
    #: loop): the route is cut at it and its longest well-matched part kept
    detour_ratio: float = 1.3
    detour_slack: float = 15.0
    #: a missing link may become an inferred connection when the vehicle leaves its edge and enters
    #: the next one within this many metres of their ends (and both ends meet at one junction)
    link_reach: float = 12.0
    #: a turn across opposite lanes mid-road (see MissingLink.turned) of at most this much travel
    turn_reach: float = 30.0

    def __post_init__(self) -> None:
        from converters.errors import ConfigError

        if self.thin_spacing <= 0 or self.cell <= 0 or self.search_radius < 0:
            raise ConfigError("MatchConfig spacing, cell and radius must be positive; use lengths in metres > 0")
        if self.detour_ratio < 1.0 or self.detour_slack < 0 or self.link_reach < 0:
            raise ConfigError(f"MatchConfig detour_ratio {self.detour_ratio} must be >= 1 and detour_slack "
                              f"{self.detour_slack}, link_reach {self.link_reach} >= 0; use e.g. 1.3, 15 m and 12 m")


@dataclass(frozen=True)
class MissingLink:
    """Where a track leaves the network's connectivity: it was last on ``from_edge`` (lane ``from_lane``)
    and next on ``to_edge``; ``xy`` are the recorded points in between (the lanes the vehicle used).
    ``joinable`` when both edges meet at one junction and the vehicle left and entered them near their
    ends, so a connection between them would carry what was driven."""

    from_edge: str
    from_lane: int
    to_edge: str
    to_lane: int
    xy: np.ndarray = field(repr=False, compare=False)
    joinable: bool = False
    from_pos: float = 0.0  # where the track left from_edge and entered to_edge (m along their lanes)
    to_pos: float = 0.0
    #: the two lanes run opposite ways there and the track turned from one onto the other nearby
    #: (a U-turn across the road, or a turn across the opposite lane into a driveway)
    turned: bool = False


def _front(tr: Track) -> np.ndarray:
    """The front bumper at the track's first point (SUMO's depart position is the vehicle's front)."""
    return np.array([tr.x[0], tr.y[0]]) + 0.5 * tr.length * np.array([np.cos(tr.psi[0]), np.sin(tr.psi[0])])


@dataclass(frozen=True)
class State:
    """An edge (``to`` is None) or a passage from ``edge`` to ``to`` through internal lanes."""

    edge: str
    to: str | None
    lanes: tuple[NetLane, ...] = field(repr=False)


@dataclass(frozen=True)
class MatchResult:
    track_id: int
    edges: tuple[str, ...]
    ok: bool
    reason: str
    depart_lane: int
    depart_pos: float
    arrival_pos: float
    in_lane_fraction: float  # of thinned points within their state's lanes (half width + 0.5 m)
    mean_offset: float  # mean distance outside the lanes (m)
    repaired_gaps: int
    detours_cut: int = 0  # manoeuvres nobody drove cut out of the route (see MatchConfig.detour_ratio)
    missing: tuple[MissingLink, ...] = ()  # where the track left the network's connectivity

    def quality(self) -> dict:
        return {
            "ok": self.ok, "reason": self.reason, "edges": len(self.edges),
            "in_lane_fraction": round(self.in_lane_fraction, 4), "mean_offset_m": round(self.mean_offset, 3),
            "repaired_gaps": self.repaired_gaps, "detours_cut": self.detours_cut,
        }


class Matcher:
    """Pre-indexes a network once; :meth:`match` then runs per track."""

    def __init__(self, net: SumoNet, cfg: MatchConfig = MatchConfig()) -> None:
        self.net = net
        self.cfg = cfg
        states: list[State] = [State(e, None, lanes) for e, lanes in net.edges.items()]
        seen: set[tuple[str, str]] = set()
        passage_lanes: dict[tuple[str, str], list[NetLane]] = {}
        for c in net.connections:
            if c.via:
                passage_lanes.setdefault((c.from_edge, c.to_edge), []).extend(net.internal[v] for v in c.via)
        for key, lanes in passage_lanes.items():
            if key not in seen:
                seen.add(key)
                states.append(State(key[0], key[1], tuple(lanes)))
        self.states = states
        self.index = {(s.edge, s.to): i for i, s in enumerate(states)}
        n = len(states)
        succ_edges = net.successors()
        self.edge_succ = succ_edges
        self._passage_len: dict[tuple[str, str], float] = {}
        trans = np.full((n, n), cfg.jump_cost)
        np.fill_diagonal(trans, 0.0)
        nxt: list[set[int]] = [set() for _ in range(n)]
        for i, s in enumerate(states):
            if s.to is None:
                for f in succ_edges.get(s.edge, ()):
                    nxt[i].add(self.index[(f, None)])
                    if (s.edge, f) in self.index:
                        nxt[i].add(self.index[(s.edge, f)])
            else:
                nxt[i].add(self.index[(s.to, None)])
        uturn = {(c.from_edge, c.to_edge) for c in net.connections if c.dir == "t"} - {
            (c.from_edge, c.to_edge) for c in net.connections if c.dir != "t"}

        def step(i: int, j: int) -> float:
            a, b = states[i], states[j]
            key = (a.edge, a.to) if a.to is not None else (a.edge, b.to if b.to is not None else b.edge)
            return cfg.turnaround_cost if key in uturn else cfg.step_cost

        for i in range(n):
            for j in nxt[i]:
                trans[i, j] = min(trans[i, j], step(i, j))
                for k in nxt[j]:
                    if k != i:
                        trans[i, k] = min(trans[i, k], cfg.skip_cost + step(i, j) + step(j, k) - 2 * cfg.step_cost)
        self.trans = trans
        # segments of every state, for vectorised distances
        seg_a, seg_b, seg_w, seg_state = [], [], [], []
        for i, s in enumerate(states):
            for ln in s.lanes:
                if len(ln.shape) < 2:
                    continue
                seg_a.append(ln.shape[:-1])
                seg_b.append(ln.shape[1:])
                seg_w.append(np.full(len(ln.shape) - 1, ln.width))
                seg_state.append(np.full(len(ln.shape) - 1, i))
        self.seg_a = np.concatenate(seg_a)
        self.seg_b = np.concatenate(seg_b)
        self.seg_w = np.concatenate(seg_w)
        self.seg_state = np.concatenate(seg_state)
        d = self.seg_b - self.seg_a
        self.seg_heading = np.arctan2(d[:, 1], d[:, 0])
        # grid index: cell -> segment indices within reach
        lo = np.minimum(self.seg_a, self.seg_b).min(axis=0) - 20.0
        self.origin = lo
        reach = self.seg_w / 2 + cfg.search_radius
        cmin = np.floor((np.minimum(self.seg_a, self.seg_b) - reach[:, None] - lo) / cfg.cell).astype(int)
        cmax = np.floor((np.maximum(self.seg_a, self.seg_b) + reach[:, None] - lo) / cfg.cell).astype(int)
        grid: dict[tuple[int, int], list[int]] = {}
        for k in range(len(self.seg_a)):
            for gx in range(cmin[k, 0], cmax[k, 0] + 1):
                for gy in range(cmin[k, 1], cmax[k, 1] + 1):
                    grid.setdefault((gx, gy), []).append(k)
        self.grid = {key: np.array(v) for key, v in grid.items()}

    # ----------------------------------------------------------------------------------------
    def _candidates_all(self, xy: np.ndarray, psi: np.ndarray, moving: np.ndarray
                        ) -> list[tuple[np.ndarray, np.ndarray, np.ndarray]]:
        """Candidate states of each point of a track: per point (state ids, emission costs, distance
        outside the lane), each state once with its best segment's cost, in state order. The lane segments
        come from the grid cell of the point; all (point, segment) pairs are scored in one vectorised pass."""
        keys = np.floor((xy - self.origin) / self.cfg.cell).astype(int)
        found = [self.grid.get((int(kx), int(ky))) for kx, ky in keys]
        counts = np.array([0 if g is None else len(g) for g in found], dtype=int)
        empty = (np.zeros(0, int), np.zeros(0), np.zeros(0))
        if counts.sum() == 0:
            return [empty] * len(xy)
        pt = np.repeat(np.arange(len(xy)), counts)
        segs = np.concatenate([g for g in found if g is not None])
        d = point_segment_distance_pairs(xy[pt], self.seg_a[segs], self.seg_b[segs])
        outside = np.maximum(0.0, d - self.seg_w[segs] / 2)
        ok = outside <= self.cfg.search_radius
        pt, segs, d, outside = pt[ok], segs[ok], d[ok], outside[ok]
        cost = (outside / self.cfg.sigma_out) ** 2 + 0.05 * (d / np.maximum(self.seg_w[segs] / 2, 0.5)) ** 2
        turn = self.cfg.heading_weight * (1.0 - np.cos(wrap_angle(self.seg_heading[segs] - psi[pt])))
        cost = np.where(moving[pt], cost + turn, cost)
        st = self.seg_state[segs]
        order = np.lexsort((cost, st, pt))
        pt, st, cost, outside = pt[order], st[order], cost[order], outside[order]
        first = np.ones(len(st), dtype=bool)  # each (point, state) once: its cheapest segment
        first[1:] = (st[1:] != st[:-1]) | (pt[1:] != pt[:-1])
        pt, st, cost, outside = pt[first], st[first], cost[first], outside[first]
        bounds = np.searchsorted(pt, np.arange(len(xy) + 1))
        return [(st[i:j], cost[i:j], outside[i:j]) if j > i else empty for i, j in zip(bounds[:-1], bounds[1:])]

    def _thin(self, tr: Track) -> np.ndarray:
        xy = np.column_stack([tr.x, tr.y])
        keep = [0]
        acc = 0.0
        step = np.hypot(*np.diff(xy, axis=0).T) if len(xy) > 1 else np.zeros(0)
        for i, ds in enumerate(step, start=1):
            acc += ds
            if acc >= self.cfg.thin_spacing:
                keep.append(i)
                acc = 0.0
        if keep[-1] != len(xy) - 1:
            keep.append(len(xy) - 1)
        return np.array(keep)

    def match(self, tr: Track) -> MatchResult:
        """Match one track; the result's ``ok`` is False (with a reason) when no connected route exists."""
        idx = self._thin(tr)
        xy = np.column_stack([tr.x[idx], tr.y[idx]])
        psi = tr.psi[idx]
        speed = tr.speed[idx]
        cands = self._candidates_all(xy, psi, speed > 1.0)
        # Viterbi; an empty candidate set is an "off" state carrying the previous best forward
        prev_states: np.ndarray | None = None
        prev_cost: np.ndarray | None = None
        back: list[tuple[np.ndarray, np.ndarray]] = []
        off_points = 0
        for st, em, _ in cands:
            if len(st) == 0:
                off_points += 1
                back.append((np.zeros(0, int), np.zeros(0, int)))
                if prev_cost is not None:
                    prev_cost = prev_cost + self.cfg.off_cost
                continue
            if prev_states is None:
                cost = em.copy()
                arg = np.full(len(st), -1)
            else:
                tot = prev_cost[:, None] + self.trans[prev_states[:, None], st[None, :]]  # np.ix_, without its overhead
                arg = np.argmin(tot, axis=0)
                cost = tot[arg, np.arange(len(st))] + em
            back.append((st, arg))
            prev_states, prev_cost = st, cost
        if prev_states is None:
            return MatchResult(tr.track_id, (), False, "no recorded point lies near any lane", 0, 0.0, 0.0, 0.0, float("nan"), 0)
        # backtrack
        seq: list[int] = [-1] * len(back)
        j = int(np.argmin(prev_cost))
        for t in range(len(back) - 1, -1, -1):
            st, arg = back[t]
            if len(st) == 0:
                continue
            seq[t] = int(st[j])
            if arg[j] >= 0:
                j = int(arg[j])
            else:
                # the first non-empty step; earlier entries are all empty
                break
        point_states = seq
        # quality of the chosen states
        outs = []
        for t, s in enumerate(point_states):
            if s < 0:
                continue
            st, _, out = cands[t]
            k = np.flatnonzero(st == s)
            outs.append(float(out[k[0]]) if len(k) else self.cfg.search_radius)
        outs_a = np.array(outs) if outs else np.array([np.inf])
        in_lane = float(np.mean(outs_a <= 0.5)) * (len(outs) / len(point_states))
        # collapse to edges, cutting the track where no network path joins consecutive states;
        # the longest connected part (by points) becomes the route
        segments: list[tuple[list[str], list[tuple[int, int]], int]] = []  # (edges, (point, state), gaps)
        cur: list[str] = []
        cur_states: list[tuple[int, int]] = []
        gaps = 0
        pending: str | None = None  # target of the junction passage the vehicle is in
        missing: list[MissingLink] = []

        def add(e: str, t: int) -> None:
            nonlocal cur, cur_states, gaps
            if cur and cur[-1] == e:
                return
            if not cur or e in self.edge_succ.get(cur[-1], ()):
                cur.append(e)
                return
            if e in cur[-4:]:  # back-and-forth from tracking noise: drop the detour
                del cur[len(cur) - cur[::-1].index(e) :]
                return
            path = self._shortest(cur[-1], e)
            if path is not None:
                cur.extend(path[1:])
                gaps += 1
            else:
                if cur_states:
                    after = [(t2, point_states[t2]) for t2 in range(t, len(point_states)) if point_states[t2] >= 0]
                    missing.append(self._missing_link(xy, cur_states, after))
                segments.append((cur, cur_states, gaps))
                cur, cur_states, gaps = [e], [], 0

        for t, s in enumerate(point_states):
            if s < 0:
                continue
            state = self.states[s]
            if (pending is not None and not (state.to is not None and state.edge == cur[-1]) and state.edge != pending
                    and state.edge not in self.edge_succ.get(cur[-1], ())):
                add(pending, t)  # left the passage: commit where it led (unless it went straight on to another
                # successor of the passage's own edge: then the passage was an overlapping one of that edge)
            if pending is not None and state.edge == pending:
                pending = None
            add(state.edge, t)
            # overlapping passages from one edge are told apart only by where the vehicle goes next
            pending = state.to
            cur_states.append((t, s))
        if pending is not None:
            add(pending, len(point_states))
        segments.append((cur, cur_states, gaps))
        # manoeuvres nobody drove (the route runs far further than the track between two points)
        detours = 0
        parts: list[tuple[list[str], list[tuple[int, int]], int]] = []
        for edges_, pts_, gaps_ in segments:
            pieces, cuts = self._cut_detours(edges_, pts_, xy)
            detours += len(cuts)
            for before, after in cuts:
                missing.append(self._missing_link(xy, before, after))
            parts.extend((e_, p_, gaps_) for e_, p_ in pieces)
        route, kept, gaps = max(parts, key=lambda g: (self._covered(g[1], xy), len(g[1])))
        kept_states = [st for _, st in kept]
        reason = ""
        if len(parts) > 1:
            dropped = sum(len(g[1]) for g in parts) - len(kept_states)
            what = f"{len(segments) - 1} cut" + (f", {detours} detour{'s' if detours > 1 else ''} cut" if detours else "")
            reason = f"partial: {dropped} of {len(idx)} points not joined to the route ({what})"
        if not route:
            return MatchResult(tr.track_id, (), False, "no edge matched", 0, 0.0, 0.0, in_lane, float(np.mean(outs_a)), 0)
        first_state = self.states[kept_states[0]] if kept_states else self.states[next(s for s in point_states if s >= 0)]
        depart_lane, depart_pos = self._depart(tr, first_state)
        arrival_pos = self._position(route[-1], np.array([tr.x[-1], tr.y[-1]]))[1]
        return MatchResult(tr.track_id, tuple(route), True, reason, depart_lane, depart_pos, arrival_pos, in_lane,
                           float(np.mean(outs_a)), gaps, detours, tuple(missing))

    def reposition(self, tr: Track, result: MatchResult) -> MatchResult | None:
        """``result``'s route (matched on another geometry of this network: same edges and connections)
        with its depart and arrival positions taken on this network's lanes; ``None`` when the route does
        not exist here (an edge or a connection is missing)."""
        if not result.ok:
            return result
        route = result.edges
        if any(e not in self.net.edges for e in route) or any(b not in self.edge_succ.get(a, ()) for a, b in zip(route, route[1:])):
            return None
        depart_lane, depart_pos = self._position(route[0], _front(tr))
        arrival_pos = self._position(route[-1], np.array([tr.x[-1], tr.y[-1]]))[1]
        return replace(result, depart_lane=depart_lane, depart_pos=depart_pos, arrival_pos=arrival_pos)

    # ----------------------------------------------------------------------------------------
    def _junction_length(self, a: str, b: str) -> float:
        """Length of the shortest junction passage from edge ``a`` to edge ``b`` (0 without one)."""
        key = (a, b)
        if key not in self._passage_len:
            lens = [sum(self.net.internal[v].length for v in c.via) for c in self.net.connections
                    if c.from_edge == a and c.to_edge == b]
            self._passage_len[key] = min(lens) if lens else 0.0
        return self._passage_len[key]

    def _arcs(self, route: list[str], pts: list[tuple[int, int]], xy: np.ndarray) -> list[tuple[int, float]]:
        """(route index, arc length along the route) of each matched point, found monotonically; a
        point whose edge is not on the route after the previous point's gets index -1."""
        cum = [0.0]
        for k in range(len(route) - 1):
            cum.append(cum[-1] + self.net.edges[route[k]][0].length + self._junction_length(route[k], route[k + 1]))
        found: list[tuple[int, int]] = []  # (route index or -1, point index into xy)
        at = 0
        for t, s in pts:
            try:
                at = route.index(self.states[s].edge, at)
                found.append((at, t))
            except ValueError:
                found.append((-1, t))
        on_edge: dict[str, list[int]] = defaultdict(list)  # edge -> indices into pts needing a position
        for j, ((k, t), (_, s)) in enumerate(zip(found, pts)):
            if k >= 0 and self.states[s].to is None:
                on_edge[self.states[s].edge].append(j)
        pos: dict[int, float] = {}
        for edge, js in on_edge.items():
            for j, (_, p) in zip(js, self._positions(edge, xy[[found[j][1] for j in js]])):
                pos[j] = p
        out = []
        for j, ((k, _), (_, s)) in enumerate(zip(found, pts)):
            if k < 0:
                out.append((-1, 0.0))
                continue
            st = self.states[s]
            out.append((k, cum[k] + (self.net.edges[st.edge][0].length if st.to is not None else pos[j])))
        return out

    def _cut_detours(self, route: list[str], pts: list[tuple[int, int]], xy: np.ndarray
                     ) -> tuple[list[tuple[list[str], list[tuple[int, int]]]], list[tuple[list[tuple[int, int]], list[tuple[int, int]]]]]:
        """Split a connected route where it advances far further than the track between two matched
        points; returns the parts (edges, points) and, per cut, the points before and after it."""
        if len(pts) < 2:
            return [(route, pts)], []
        arcs = self._arcs(route, pts, xy)
        travel = np.concatenate([[0.0], np.cumsum(np.hypot(*np.diff(xy, axis=0).T))])
        cuts: list[int] = []  # index into pts where a new part starts
        prev = None
        for j, (k, a) in enumerate(arcs):
            if k < 0:
                continue
            in_passage = self.states[pts[j][1]].to is not None
            if prev is not None and (not cuts or cuts[-1] <= prev[0]):
                pj, pk, pa = prev
                driven = travel[pts[j][0]] - travel[pts[pj][0]]
                # a point in a passage sits at the passage's start: its arc is a lower bound
                if a - pa > self.cfg.detour_ratio * driven + self.cfg.detour_slack:
                    cuts.append(j)
            if not in_passage:  # compare against edge points only
                prev = (j, k, a)
        if not cuts:
            return [(route, pts)], []
        parts, pairs = [], []
        bounds = [0] + cuts + [len(pts)]
        for lo, hi in zip(bounds[:-1], bounds[1:]):
            ks = [arcs[j][0] for j in range(lo, hi) if arcs[j][0] >= 0]
            if not ks:
                continue
            last = max(ks)
            if self.states[pts[hi - 1][1]].to is not None and last + 1 < len(route):
                last += 1  # ends inside a passage: keep where it leads
            parts.append((route[min(ks) : last + 1], pts[lo:hi]))
        for j in cuts:
            pairs.append((pts[:j], pts[j:]))
        return parts, pairs

    @staticmethod
    def _covered(pts: list[tuple[int, int]], xy: np.ndarray) -> float:
        """Recorded travel between a part's first and last matched point."""
        if len(pts) < 2:
            return 0.0
        a, b = pts[0][0], pts[-1][0]
        return float(np.hypot(*np.diff(xy[a : b + 1], axis=0).T).sum())

    def _missing_link(self, xy: np.ndarray, before: list[tuple[int, int]], after: list[tuple[int, int]]) -> MissingLink:
        """The link a track needed between its last point on an edge before a break and its first point on
        an edge after it (points inside junction passages do not count: they say where it was, not where
        it went)."""
        last_t, s = next(((t, s) for t, s in reversed(before) if self.states[s].to is None), before[-1])
        next_t, s2 = next(((t, s) for t, s in after if self.states[s].to is None), after[0] if after else (last_t, s))
        from_edge = self.states[s].edge
        to_edge = self.states[s2].edge if self.states[s2].to is None else self.states[s2].to
        from_lane, from_pos = self._position(from_edge, xy[last_t])
        to_lane, to_pos = self._position(to_edge, xy[next_t])
        reach = self.cfg.link_reach
        joinable = (from_edge != to_edge and self.net.edge_to.get(from_edge) == self.net.edge_from.get(to_edge)
                    and self.net.edges[from_edge][0].length - from_pos <= reach and to_pos <= reach)
        turned = False
        if not joinable and from_edge != to_edge:
            da = self._lane_direction(from_edge, from_lane, from_pos)
            db = self._lane_direction(to_edge, to_lane, to_pos)
            seg = xy[last_t : next_t + 1]
            travel = float(np.hypot(*np.diff(seg, axis=0).T).sum()) if len(seg) > 1 else 0.0
            turned = (float(np.dot(da, db)) < -0.7 and travel <= self.cfg.turn_reach
                      and float(np.hypot(*(xy[next_t] - xy[last_t]))) <= self.cfg.link_reach)
        return MissingLink(from_edge, from_lane, to_edge, to_lane, xy[last_t : next_t + 1].copy(), joinable,
                           from_pos, to_pos, turned)

    def _lane_direction(self, edge: str, lane: int, pos: float) -> np.ndarray:
        """Unit driving direction of a lane at ``pos`` metres along it."""
        shape = self.net.edges[edge][lane].shape
        s = np.concatenate([[0.0], np.cumsum(np.hypot(*np.diff(shape, axis=0).T))])
        length = self.net.edges[edge][lane].length
        k = int(np.clip(np.searchsorted(s, pos * s[-1] / max(length, 1e-9)) - 1, 0, len(shape) - 2))
        d = shape[k + 1] - shape[k]
        return d / max(float(np.hypot(*d)), 1e-9)

    def _shortest(self, a: str, b: str, max_depth: int = 8) -> list[str] | None:
        prev = {a: None}
        q = deque([(a, 0)])
        while q:
            x, d = q.popleft()
            if x == b:
                out = [b]
                while prev[out[-1]] is not None:
                    out.append(prev[out[-1]])
                return out[::-1]
            if d >= max_depth:
                continue
            for y in self.edge_succ.get(x, ()):
                if y not in prev:
                    prev[y] = x
                    q.append((y, d + 1))
        return None

    def _position(self, edge: str, p: np.ndarray) -> tuple[int, float]:
        """Closest lane of ``edge`` to ``p`` and the position along it (clipped to the lane)."""
        return self._positions(edge, p[None, :])[0]

    def _positions(self, edge: str, pts: np.ndarray) -> list[tuple[int, float]]:
        """:meth:`_position` of each of the points ``pts`` (n, 2), all on one edge, in one pass per lane."""
        best_d = np.full(len(pts), np.inf)
        best = [(0, 0.0)] * len(pts)
        for ln in self.net.edges[edge]:
            d, u = point_segment_distance(pts, ln.shape[:-1], ln.shape[1:])
            ks = np.argmin(d, axis=1)
            seg = np.hypot(*np.diff(ln.shape, axis=0).T)
            scale = ln.length / max(seg.sum(), 1e-9)
            for i, k in enumerate(ks):
                if d[i, k] < best_d[i]:
                    pos = float(seg[:k].sum() + u[i, k] * seg[k]) * scale
                    best_d[i] = d[i, k]
                    best[i] = (ln.index, min(max(pos, 0.0), ln.length))
        return best

    def _depart(self, tr: Track, first: State) -> tuple[int, float]:
        """Depart lane and front-bumper position on the route's first edge."""
        lane, pos = self._position(first.edge, _front(tr))
        if first.to is not None:  # starts inside a junction: enter at the end of the incoming edge
            pos = self.net.edges[first.edge][lane].length
        return lane, pos
