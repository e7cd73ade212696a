"""Export SUMO's FCD trace for every routed ego of every given scenario recording (the Expert policy,
reactive traffic on) and check each trace against the recording; prints the count per recording.

    python benchmarks/fcd_all.py out/FT:0-4 out/EP:0-4 out/EP0:0 out/MA:0 [--jobs 2] [--json FILE]

Exactness, per trace: the centre of every non-ego vehicle (SUMO's front bumper moved back by half
its length) against its recorded centre at the same recorded time, and the ego's against its
recorded centre (the Expert drives the recorded accelerations along the recorded path, so it
drifts a little). Handed-over vehicles leave the recording on purpose: the non-ego error is taken over
the traces without a handover (their count is reported). Reported:
traces written, failures (with their reason), p99/max of the non-ego error, p99 of the ego's.
"""

from __future__ import annotations

import argparse
import json
import math
import sys
import tempfile
import time
from pathlib import Path

import numpy as np
from lxml import etree

REPO = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(REPO))

from shail_sumo.paths import parse_recordings  # noqa: E402
from shail_sumo.sim.data import load_recording  # noqa: E402
from shail_sumo.sim.fcd import expert_policy, export_fcd_batch  # noqa: E402


def trace_errors(path: Path, rec, ego: int, handed_over: set[int] | None = None) -> tuple[np.ndarray, np.ndarray]:
    """(non-ego errors, ego errors) in m of one FCD trace against the recording."""
    k_of = {int(t): k for k, t in enumerate(rec.track_ids)}
    others, own = [], []
    for _, el in etree.iterparse(str(path), tag="timestep"):
        frame = int(round(float(el.get("time")) * 10))
        for v in el.iter("vehicle"):
            tid = int(v.get("id"))
            k = k_of[tid]
            j = frame - int(rec.first_frame[k])
            if not 0 <= j < int(rec.trk_n[k]):
                continue
            x, y = rec.trk_x[rec.trk_start[k] + j], rec.trk_y[rec.trk_start[k] + j]
            h = math.radians(90.0 - float(v.get("angle")))
            cx = float(v.get("x")) - 0.5 * rec.length[k] * math.cos(h)
            cy = float(v.get("y")) - 0.5 * rec.length[k] * math.sin(h)
            (own if tid == ego else others).append(math.hypot(cx - x, cy - y))
        el.clear()
    return np.array(others), np.array(own)


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("scenarios", nargs="+", help="SCENARIO_DIR:RECORDINGS, e.g. out/FT:0-4")
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--json", type=Path, default=None, help="write the results here")
    args = ap.parse_args()
    results = []
    for spec in args.scenarios:
        scen, _, recs = spec.partition(":")
        for r in parse_recordings(recs or "0"):
            rec = load_recording(Path(scen), r)
            egos = [int(e) for e in rec.egos(min_frames=2)]
            t0 = time.perf_counter()
            with tempfile.TemporaryDirectory() as tmp:
                rows = export_fcd_batch(Path(scen), r, egos, lambda: expert_policy, Path(tmp), jobs=args.jobs)
                errs, ego_errs = [], []
                for row in rows:
                    if row["status"] == "ok":
                        o, e = trace_errors(Path(tmp) / row["file"], rec, row["ego"])
                        if not row["handovers"]:  # handed-over vehicles leave the recording on purpose
                            errs.append(o)
                        ego_errs.append(e)
            failed = [(row["ego"], row["error"]) for row in rows if row["status"] != "ok"]
            o = np.concatenate(errs) if errs else np.zeros(1)
            e = np.concatenate(ego_errs) if ego_errs else np.zeros(1)
            res = {"scenario": scen, "recording": r, "egos": len(egos), "ok": len(rows) - len(failed),
                   "failed": failed, "traces_without_handover": len(errs), "non_ego_p99_m": float(np.percentile(o, 99)), "non_ego_max_m": float(o.max()),
                   "ego_p99_m": float(np.percentile(e, 99)), "wall_s": round(time.perf_counter() - t0, 1)}
            results.append(res)
            print(f"{scen} {r:03d}: {res['ok']}/{res['egos']} traces, {len(failed)} failed {failed[:3]}; "
                  f"non-ego p99 {100 * res['non_ego_p99_m']:.2f} cm; ego p99 {res['ego_p99_m']:.3f} m "
                  f"({res['wall_s']} s)", flush=True)
    total = sum(r["egos"] for r in results)
    ok = sum(r["ok"] for r in results)
    print(f"all: {ok} of {total} egos exported")
    if args.json:
        args.json.write_text(json.dumps({"results": results, "ok": ok, "egos": total}, indent=1) + "\n")
    return 0 if ok == total else 1


if __name__ == "__main__":
    sys.exit(main())
