"""Figures of the results table: metric bars per model (mean with 2 sigma over seeds) and the pooled
acceleration distributions of every model against the expert's, on the JSD's own bins.

``shail-sumo table RUNS... --figure results.png`` draws both panels into one PNG. matplotlib is
imported here only (Agg backend, no display needed).
"""

from __future__ import annotations

import json
from pathlib import Path
from typing import Sequence

import numpy as np

from shail_sumo.evaluation.metrics import DEFAULT_ACCEL_BINS, accel_histogram, read_episodes_csv
from shail_sumo.evaluation.table import group_of, model_rank, row_key, row_name

#: (summary key, axis label, scale) of the bar panels.
BAR_METRICS = (("success_rate", "Success %", 100.0), ("travel_distance", "Travel distance (m)", 1.0),
               ("rmse_10s", "RMSE at 10 s (m)", 1.0), ("accel_jsd", "Accel. JSD", 1.0),
               ("induced_collision_rate", "Induced collisions %", 100.0))


def _models(results: dict[str, dict[str, dict]]) -> list[str]:
    found = {m for exp in results.values() for m in exp}
    return sorted(found, key=model_rank)


def _label(model: str) -> str:
    return row_name(model)


def pooled_accelerations(runs: Sequence[Path]) -> dict[tuple[str, str], np.ndarray]:
    """(experiment, model) -> every executed per-step acceleration of its runs (seeds pooled), plus
    (experiment, "expert") from the expert replays stored beside each run."""
    out: dict[tuple[str, str], list[np.ndarray]] = {}
    for run in runs:
        run = Path(run)
        cfg = json.loads((run / "config.json").read_text())
        exp = group_of(cfg)  # grouped as the table does
        key = (exp, row_key(cfg))
        out.setdefault(key, []).extend(ep.step_accel for ep in read_episodes_csv(run / "episodes.csv"))
        exp_key = (exp, "expert")
        if exp_key not in out and (run / "expert_episodes.csv").is_file():
            out[exp_key] = [ep.step_accel for ep in read_episodes_csv(run / "expert_episodes.csv")]
    return {k: np.concatenate(v) if v else np.zeros(0) for k, v in out.items()}


def _exp_name(exp: str) -> str:
    """``experiment A``; a generalisation test's group (``C on DR_USA_Roundabout_EP 004``) as it is."""
    return f"experiment {exp}" if len(exp) <= 2 else exp


def results_figure(results: dict[str, dict[str, dict]], runs: Sequence[Path], path: str | Path) -> Path:
    """Bars of :data:`BAR_METRICS` per model and experiment, and one acceleration-distribution panel
    per experiment; written as PNG to ``path``."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    exps = sorted(results)
    models = _models(results)
    accels = pooled_accelerations(runs)
    fig = plt.figure(figsize=(4.0 * len(BAR_METRICS), 7.5), constrained_layout=True)
    grid = fig.add_gridspec(2, max(len(BAR_METRICS), len(exps)))
    width = 0.8 / max(len(exps), 1)
    x = np.arange(len(models))
    for col, (key, label, scale) in enumerate(BAR_METRICS):
        ax = fig.add_subplot(grid[0, col])
        for i, exp in enumerate(exps):
            cells = [results[exp].get(m, {}).get(key) for m in models]
            mean = [c["mean"] * scale if c else np.nan for c in cells]
            # whiskers only for seeded models (a deterministic model is one run, no spread to show)
            err = [c["two_sigma"] * scale if c and c["n_seeds"] > 1 else np.nan for c in cells]
            ax.bar(x + (i - (len(exps) - 1) / 2) * width, mean, width, yerr=err, capsize=2, label=_exp_name(exp))
        ax.set_xticks(x, [_label(m) for m in models], rotation=35, ha="right", rotation_mode="anchor", fontsize=8)
        ax.set_title(label)
        ax.grid(axis="y", alpha=0.3)
        if col == 0:  # long group names (generalisation tests) go below the panel
            ax.legend(fontsize=8, **({} if all(len(e) <= 2 for e in exps) else
                                     {"loc": "upper center", "bbox_to_anchor": (0.5, -0.3)}))
    centres = 0.5 * (DEFAULT_ACCEL_BINS[1:] + DEFAULT_ACCEL_BINS[:-1])
    half = len(BAR_METRICS) // max(len(exps), 1)
    for i, exp in enumerate(exps):
        ax = fig.add_subplot(grid[1, i * half:(i + 1) * half] if half > 1 else grid[1, i])
        for m in models:
            a = accels.get((exp, m))
            if a is None or a.size == 0:
                continue
            ax.step(centres, accel_histogram(a), where="mid", lw=2.2 if m == "expert" else 1.2,
                    color="k" if m == "expert" else f"C{models.index(m) % 10}", label=_label(m))
        ax.set_yscale("log")
        ax.set_xlim(-6, 6)
        ax.set_xlabel("acceleration (m/s², 0.25 m/s² bins of the JSD)")
        ax.set_ylabel("share of steps")
        ax.set_title(f"{_exp_name(exp)}: acceleration distributions" if len(exp) <= 2 else
                     f"{exp}:\nacceleration distributions", fontsize=None if len(exp) <= 2 else 9)
        ax.legend(fontsize=8)
        ax.grid(alpha=0.3)
    out = Path(path)
    out.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(out, dpi=110)
    plt.close(fig)
    return out


def _read_decisions(run: Path) -> list[dict]:
    import csv

    with (Path(run) / "decisions.csv").open(newline="", encoding="utf-8") as fh:
        return list(csv.DictReader(fh))


def _lane_shapes(scenario: Path) -> list[np.ndarray]:
    from lxml import etree

    manifest = json.loads((Path(scenario) / "manifest.json").read_text())
    root = etree.parse(str(Path(scenario) / manifest["network"]["file"])).getroot()
    return [np.array([[float(v) for v in p.split(",")[:2]] for p in lane.get("shape").split()])
            for lane in root.iter("lane")]


def safety_figure(eval_dirs: Sequence[Path], scenario: Path, path: str | Path, ego: int | None = None) -> Path:
    """SHAIL's safety layer at work, from the ``decisions.csv`` of options-model evaluations: per
    option the share of decisions at which it was masked and at which it was chosen, the share of
    options cut short by early termination, and one episode drawn on the map (the SUMO network's
    lanes) with the option executed at every step. ``ego``: the episode drawn (default: of the
    first evaluation, the one that used the most different options, then masked the most)."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    from shail_sumo.errors import InputError

    eval_dirs = [Path(d) for d in eval_dirs]
    for d in eval_dirs:
        if not (d / "decisions.csv").is_file():
            raise InputError(f"{d}: no decisions.csv; pass evaluations of hail or shail runs ('shail-sumo evaluate --run')")
    per_run = [_read_decisions(d) for d in eval_dirs]
    rows = [r for run in per_run for r in run]
    if not rows:
        raise InputError(f"{eval_dirs[0]}: decisions.csv is empty; evaluate on at least one ego")
    cfg = json.loads((eval_dirs[0] / "config.json").read_text())
    run_cfg = json.loads((Path(cfg["run_dir"]) / "config.json").read_text())
    from shail_sumo.features.options import OptionSet

    names = OptionSet.from_dict(run_cfg["options_env"]["options"]).names()
    k = len(names)
    masks = np.array([[c == "1" for c in r["mask"]] for r in rows])
    chosen = np.bincount([int(r["executed"]) for r in rows], minlength=k) / len(rows)
    aborted = np.mean([r["aborted"] == "1" for r in rows])
    fig = plt.figure(figsize=(15, 5.5), constrained_layout=True)
    grid = fig.add_gridspec(1, 3, width_ratios=[1, 1, 1.4])
    ax = fig.add_subplot(grid[0, 0])
    x = np.arange(k)
    ax.bar(x - 0.2, 100 * (1 - masks.mean(0)), 0.4, label="masked (unsafe)")
    ax.bar(x + 0.2, 100 * chosen, 0.4, label="chosen")
    ax.set_xticks(x, [n.replace(" (HardBrake)", "\nHardBrake") for n in names], rotation=45, fontsize=8)
    ax.set_ylabel("% of decisions")
    ax.set_title(f"{len(rows)} decisions, {len(eval_dirs)} run(s): options cut short\nby early termination: "
                 f"{100 * aborted:.1f} %")
    ax.legend(fontsize=8)
    ax.grid(axis="y", alpha=0.3)
    ax = fig.add_subplot(grid[0, 1])
    n_safe = masks.sum(1)
    ax.hist(n_safe, bins=np.arange(0.5, k + 1.5), rwidth=0.8)
    ax.set_xlabel("safe options at a decision")
    ax.set_ylabel("decisions")
    ax.set_yscale("log")
    ax.set_title("how many options the mask leaves")
    ax.grid(alpha=0.3)
    first = per_run[0]
    if ego is None:
        used: dict[int, set] = {}
        masked: dict[int, int] = {}
        for r in first:
            used.setdefault(int(r["ego"]), set()).add(r["executed"])
            masked[int(r["ego"])] = masked.get(int(r["ego"]), 0) + r["mask"].count("0")
        ego = max(used, key=lambda e: (len(used[e]), masked[e], -e))
    dec = [r for r in first if int(r["ego"]) == ego]
    if not dec:
        raise InputError(f"ego {ego} is not in {eval_dirs[0]}/decisions.csv; pick one of its egos")
    eps = [e for e in read_episodes_csv(eval_dirs[0] / "episodes.csv") if e.ego == ego]
    ep = eps[0]
    step_option = np.concatenate([np.full(int(r["duration"]), int(r["executed"])) for r in dec])
    ax = fig.add_subplot(grid[0, 2])
    lo, hi = np.array([ep.x.min(), ep.y.min()]) - 25, np.array([ep.x.max(), ep.y.max()]) + 25
    for shape in _lane_shapes(scenario):
        if ((shape >= lo) & (shape <= hi)).all(axis=1).any():
            ax.plot(shape[:, 0], shape[:, 1], color="0.8", lw=0.8, zorder=1)
    cmap = plt.get_cmap("viridis", k)
    n = min(len(step_option), len(ep.x) - 1)
    for i in range(n):
        ax.plot(ep.x[i:i + 2], ep.y[i:i + 2], color=cmap(step_option[i]), lw=3, zorder=2)
    t_dec = np.cumsum([0] + [int(r["duration"]) for r in dec])
    cut = [t_dec[j + 1] for j, r in enumerate(dec) if r["aborted"] == "1" and t_dec[j + 1] < len(ep.x)]
    ax.scatter(ep.x[cut], ep.y[cut], marker="x", color="r", s=30, zorder=3, label="early termination")
    if ep.collided:
        ax.scatter(ep.x[-1:], ep.y[-1:], marker="*", color="k", s=120, zorder=4, label="collision")
    ax.set_xlim(lo[0], hi[0])
    ax.set_ylim(lo[1], hi[1])
    ax.set_aspect("equal")
    sm = plt.cm.ScalarMappable(cmap=cmap, norm=plt.Normalize(-0.5, k - 0.5))
    bar = fig.colorbar(sm, ax=ax, ticks=range(k), fraction=0.04)
    bar.ax.set_yticklabels([nm.split(" ")[0] for nm in names], fontsize=7)
    ax.set_title(f"ego {ego} (recording {ep.recording:03d}): option executed along its path")
    ax.legend(fontsize=8, loc="lower right")
    out = Path(path)
    out.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(out, dpi=110)
    plt.close(fig)
    return out
