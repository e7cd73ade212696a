"""Realism of SUMO-driven traffic (``--traffic sumo``) against the recording.

    python benchmarks/sumo_traffic_realism.py SCENARIO:RECORDINGS [...] [--traffic-scale F ...] [--json OUT]
    python benchmarks/sumo_traffic_realism.py out/FT:0-4 out/EP:0-4 out/EP0:0-4 out/MA:0-4 \
        --json benchmarks/results/sumo_traffic_realism.json

Every routed vehicle of a recording enters at its recorded time, place and speed and SUMO drives it
to its route's end, with no ego (:meth:`CoSimulation.drive_traffic`); its simulated motion is then
compared with its recorded one. Per scene, recordings pooled:

* ``position_error_5s`` / ``position_error_10s`` (m): the simulated centre against the recorded one
  5 s and 10 s after the vehicle entered SUMO (vehicles recorded that long): median and 90th percentile;
* ``speed_jsd``: Jensen-Shannon divergence of the simulated and the recorded speeds of every
  vehicle-step (0.5 m/s bins, 0-20 m/s);
* ``time_gap_jsd``: the same divergence of the time gaps to the vehicle ahead (:func:`time_gaps`;
  0.25 s bins, 0-6 s), simulated against recorded, over every step;
* ``travel_time_error``: (simulated - recorded) / recorded travel time per vehicle that left before
  the recording ends: median and 90th percentile;
* ``throughput``: per entry edge with at least 5 vehicles, those that left by the recording's end,
  recorded against simulated, and the largest relative difference;
* ``overlaps``: pairs of vehicles whose boxes overlapped at some step and steps with any (the
  geometric test the metrics use; SUMO's collision check is off), ``waiting_at_end``: vehicles that
  never found room to enter, ``teleports``: 0 (SUMO runs with ``--time-to-teleport -1``).

With ``--traffic-scale 1 1.5 2`` each scene is measured at F times the recorded demand (extra vehicles
copying recorded ones' routes, entry places and speeds at other recorded vehicles' entry times).

Targets (the SUMO-traffic issue): speed JSD <= 0.05, median travel-time error <= 10 %, no overlaps.
Prints a table; ``--json`` writes every number with the command.
"""

from __future__ import annotations

import argparse
import json
import sys
import time
from collections import Counter
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from shail_sumo.evaluation.metrics import js_divergence  # noqa: E402
from shail_sumo.paths import parse_numbers  # noqa: E402
from shail_sumo.sim.cosim import TRAFFIC_MODES, CoSimConfig, CoSimulation  # noqa: E402

SPEED_BINS = np.arange(0.0, 20.5, 0.5)
GAP_BINS = np.arange(0.0, 6.25, 0.25)


def time_gaps(x: np.ndarray, y: np.ndarray, h: np.ndarray, v: np.ndarray, length: np.ndarray) -> np.ndarray:
    """The time gaps (s) of the vehicles of one moment that follow another: for each vehicle faster
    than 1 m/s, the nearest one ahead of it (within 1.5 m of its heading line, heading within 30
    degrees), bumper to bumper, over its speed; gaps above 6 s left out."""
    if len(x) < 2:
        return np.empty(0)
    dx, dy = x[None, :] - x[:, None], y[None, :] - y[:, None]
    c, s = np.cos(h)[:, None], np.sin(h)[:, None]
    lon, lat = dx * c + dy * s, -dx * s + dy * c
    dh = np.abs((h[None, :] - h[:, None] + np.pi) % (2 * np.pi) - np.pi)
    gap = lon - 0.5 * (length[:, None] + length[None, :])
    ok = (lon > 0) & (np.abs(lat) < 1.5) & (dh < np.radians(30.0))
    np.fill_diagonal(ok, False)
    nearest = np.where(ok, gap, np.inf).min(axis=1)
    tg = np.maximum(nearest, 0.0) / np.maximum(v, 1e-6)
    return tg[(v > 1.0) & np.isfinite(tg) & (tg <= 6.0)]


def _recorded_at(rec, k: int, t: float) -> tuple[float, float] | None:
    j = int(round(t * 10)) - int(rec.first_frame[k])
    if 0 <= j < int(rec.trk_n[k]):
        r = int(rec.trk_start[k]) + j
        return float(rec.trk_x[r]), float(rec.trk_y[r])
    return None


def measure(scenario: Path, recordings: list[int], traffic_scale: float = 1.0) -> dict:
    """The realism numbers of one scene, its ``recordings`` pooled (with ``traffic_scale`` F > 1 the
    extra vehicles count in the speeds, the throughput, the overlaps and the waiting; the position
    and travel-time errors are the recorded vehicles')."""
    sim = CoSimulation(scenario, recordings, CoSimConfig(**TRAFFIC_MODES["sumo"]))
    err5, err10, tt_err, v_sim, v_rec, g_sim, g_rec = [], [], [], [], [], [], []
    overlaps = overlap_steps = waiting = n = 0
    thr_rec: Counter = Counter()
    thr_sim: Counter = Counter()
    t0 = time.perf_counter()
    for r in recordings:
        run = sim.drive_traffic(r, trajectories=True, traffic_scale=traffic_scale)
        rec = sim.data[r]
        overlaps += len(run["overlaps"])
        overlap_steps += run["overlap_steps"]
        end = max(v["recorded_exit_s"] for v in run["vehicles"])
        for f in range(rec.frame0, rec.frame_end):  # the recorded time gaps
            rows = rec.row_table[rec.rows_at(f)]
            g_rec.append(time_gaps(rows[:, 0], rows[:, 1], rows[:, 2], rows[:, 3], rows[:, 4]))
        moments: dict[float, list[tuple[float, float, float, float, float]]] = {}
        for v in run["vehicles"]:  # the simulated ones, moment by moment
            ln = float(rec.length[rec.index_of(v["track"])])
            for t, x, y, h, s in zip(v["t"].tolist(), v["x"].tolist(), v["y"].tolist(), v["h"].tolist(), v["v"].tolist()):
                if t == t:  # not the NaN of a vehicle that never entered
                    moments.setdefault(t, []).append((x, y, h, s, ln))
        for rows in moments.values():
            a = np.array(rows)
            g_sim.append(time_gaps(a[:, 0], a[:, 1], a[:, 2], a[:, 3], a[:, 4]))
        for v in run["vehicles"]:
            n += 1
            k = rec.index_of(v["track"])
            if v["copy"] == 0:
                v_rec.append(rec.trk_v[int(rec.trk_start[k]):int(rec.trk_start[k]) + int(rec.trk_n[k])])
            if v["entered_sumo_s"] is None:
                waiting += 1
                continue
            v_sim.append(v["v"])
            for dt, out in ((5.0, err5), (10.0, err10)) if v["copy"] == 0 else ():
                t = v["entered_sumo_s"] + dt
                want = _recorded_at(rec, k, t)
                i = int(np.searchsorted(v["t"], t - 1e-6))
                if want is not None and i < len(v["t"]) and abs(v["t"][i] - t) < 1e-6:
                    out.append(float(np.hypot(v["x"][i] - want[0], v["y"][i] - want[1])))
            if v["recorded_exit_s"] < end:  # it left within the recording
                thr_rec[v["route"][0]] += 1
                thr_sim[v["route"][0]] += v["arrived_s"] is not None and v["arrived_s"] <= end
                if v["arrived_s"] is not None and v["copy"] == 0:
                    rec_tt = v["recorded_exit_s"] - v["entered_s"]
                    tt_err.append((v["arrived_s"] - v["entered_sumo_s"] - rec_tt) / max(rec_tt, 0.1))
    h_sim = np.histogram(np.clip(np.concatenate(v_sim), 0, 20), SPEED_BINS)[0]
    h_rec = np.histogram(np.clip(np.concatenate(v_rec), 0, 20), SPEED_BINS)[0]
    busy = {e: (thr_rec[e], thr_sim[e]) for e in sorted(thr_rec) if thr_rec[e] >= 5}
    gh_sim = np.histogram(np.concatenate(g_sim), GAP_BINS)[0]
    gh_rec = np.histogram(np.concatenate(g_rec), GAP_BINS)[0]

    def q(a: list[float]) -> dict[str, float | None]:
        return {"median": float(np.median(a)) if a else None, "p90": float(np.percentile(a, 90)) if a else None,
                "n": len(a)}

    return {"scenario": str(scenario), "recordings": recordings, "traffic_scale": traffic_scale, "vehicles": n, "seconds": time.perf_counter() - t0,
            "position_error_5s": q(err5), "position_error_10s": q(err10), "speed_jsd": js_divergence(h_sim, h_rec),
            "time_gap_jsd": js_divergence(gh_sim, gh_rec),
            "travel_time_error": q(tt_err),
            "throughput": {"per_entry": {e: {"recorded": a, "sumo": b} for e, (a, b) in busy.items()},
                           "worst_relative": max((abs(b - a) / a for a, b in busy.values()), default=None)},
            "overlaps": {"pairs": overlaps, "steps": overlap_steps}, "waiting_at_end": waiting, "teleports": 0}


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("scenes", nargs="+", help="SCENARIO:RECORDINGS, e.g. out/FT:0-4")
    ap.add_argument("--traffic-scale", type=float, nargs="+", default=[1.0],
                    help="factors of the recorded demand, each measured (e.g. 1 1.5 2)")
    ap.add_argument("--json", type=Path, default=None)
    args = ap.parse_args(argv)
    results = []
    for item in args.scenes:
        scen, _, recs = item.rpartition(":")
        if not scen:
            scen, recs = item, "0"
        for f in args.traffic_scale:
            results.append(measure(Path(scen), parse_numbers(recs, "recordings", 999, "0-4"), f))
    print("| scene | F | vehicles | pos. err 5 s (med / p90, m) | 10 s | speed JSD | time-gap JSD | travel time err (med / p90) "
          "| worst throughput err | overlap pairs | waiting |")
    print("|---|---|---|---|---|---|---|---|---|---|---|")
    for r in results:
        p5, p10, tt = r["position_error_5s"], r["position_error_10s"], r["travel_time_error"]
        worst = r["throughput"]["worst_relative"]
        print(f"| {Path(r['scenario']).name} {','.join(map(str, r['recordings']))} | {r['traffic_scale']:g} | {r['vehicles']} "
              f"| {p5['median']:.2f} / {p5['p90']:.2f} | {p10['median']:.2f} / {p10['p90']:.2f} | {r['speed_jsd']:.3f} | {r['time_gap_jsd']:.3f} "
              f"| {100 * tt['median']:+.1f} % / {100 * tt['p90']:+.1f} % "
              f"| {'-' if worst is None else f'{100 * worst:.1f} %'} | {r['overlaps']['pairs']} | {r['waiting_at_end']} |")
    if args.json:
        args.json.parent.mkdir(parents=True, exist_ok=True)
        cmd = " ".join(["python benchmarks/sumo_traffic_realism.py", *args.scenes, "--traffic-scale",
                        *(f"{f:g}" for f in args.traffic_scale), "--json", str(args.json)])
        args.json.write_text(json.dumps({"command": cmd, "results": results}, indent=1))
    return 0


if __name__ == "__main__":
    sys.exit(main())
