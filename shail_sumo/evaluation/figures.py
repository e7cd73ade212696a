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
from shail_sumo.evaluation.table import MODEL_ORDER

#: (summary key, axis label, scale) of the bar panels.
BAR_METRICS = (("success_rate", "Success %", 100.0), ("travel_distance", "Travel distance (m)", 1.0),
               ("rmse_10s", "RMSE at 10 s (m)", 1.0), ("accel_jsd", "Accel. JSD", 1.0))


def _models(results: dict[str, dict[str, dict]]) -> list[str]:
    found = {m for exp in results.values() for m in exp}
    return sorted(found, key=lambda m: (MODEL_ORDER.index(m) if m in MODEL_ORDER else 99, m))


def _label(model: str) -> str:
    return "Expert" if model == "expert" else model.upper()


def pooled_accelerations(runs: Sequence[Path]) -> dict[tuple[str, str], np.ndarray]:
    """(experiment, model) -> every executed per-step acceleration of its runs (seeds pooled), plus
    (experiment, "expert") from the expert replays stored beside each run."""
    out: dict[tuple[str, str], list[np.ndarray]] = {}
    for run in runs:
        run = Path(run)
        cfg = json.loads((run / "config.json").read_text())
        key = (cfg["experiment"], cfg["model"])
        out.setdefault(key, []).extend(ep.step_accel for ep in read_episodes_csv(run / "episodes.csv"))
        exp_key = (cfg["experiment"], "expert")
        if exp_key not in out and (run / "expert_episodes.csv").is_file():
            out[exp_key] = [ep.step_accel for ep in read_episodes_csv(run / "expert_episodes.csv")]
    return {k: np.concatenate(v) if v else np.zeros(0) for k, v in out.items()}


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
            mean = [results[exp][m][key]["mean"] * scale if m in results[exp] else np.nan for m in models]
            # whiskers only for seeded models (a deterministic model is one run, no spread to show)
            err = [results[exp][m][key]["two_sigma"] * scale
                   if m in results[exp] and results[exp][m][key]["n_seeds"] > 1 else np.nan for m in models]
            ax.bar(x + (i - (len(exps) - 1) / 2) * width, mean, width, yerr=err, capsize=2, label=f"exp. {exp}")
        ax.set_xticks(x, [_label(m) for m in models], rotation=30)
        ax.set_title(label)
        ax.grid(axis="y", alpha=0.3)
        if col == 0:
            ax.legend(fontsize=8)
    centres = 0.5 * (DEFAULT_ACCEL_BINS[1:] + DEFAULT_ACCEL_BINS[:-1])
    half = len(BAR_METRICS) // max(len(exps), 1)
    for i, exp in enumerate(exps):
        ax = fig.add_subplot(grid[1, i * half:(i + 1) * half] if half > 1 else grid[1, i])
        for m in models:
            a = accels.get((exp, m))
            if a is None or a.size == 0:
                continue
            ax.step(centres, accel_histogram(a), where="mid", lw=2.2 if m == "expert" else 1.2,
                    color="k" if m == "expert" else None, label=_label(m))
        ax.set_yscale("log")
        ax.set_xlim(-6, 6)
        ax.set_xlabel("acceleration (m/s², 0.25 m/s² bins of the JSD)")
        ax.set_ylabel("share of steps")
        ax.set_title(f"experiment {exp}: acceleration distributions")
        ax.legend(fontsize=8)
        ax.grid(alpha=0.3)
    out = Path(path)
    out.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(out, dpi=110)
    plt.close(fig)
    return out
