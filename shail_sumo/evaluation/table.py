"""The paper's results table from evaluation directories (``shail-sumo evaluate --out DIR``).

Runs are grouped by (experiment, model); learned models' seeds are aggregated as mean +- 2 sigma
(numpy population std, like the reference). Columns as in the paper: Success %, Travel Dist.,
RMSE10s, |dV_avg|, Accel. JSD.
"""

from __future__ import annotations

import json
from pathlib import Path
from typing import Sequence

from shail_sumo.errors import InputError
from shail_sumo.evaluation.metrics import aggregate_seeds

COLUMNS = (("success_rate", "Success %", 100.0, 1), ("travel_distance", "Travel Dist.", 1.0, 1),
           ("rmse_10s", "RMSE10s", 1.0, 1), ("delta_v_avg", "|ΔV_avg|", 1.0, 2), ("accel_jsd", "Accel. JSD", 1.0, 3),
           ("ego_at_fault_collision_rate", "At-fault %", 100.0, 1),
           ("induced_collision_rate", "Induced %", 100.0, 1), ("scene_collision_rate", "Any coll. %", 100.0, 1))
#: the side-by-side table's metrics, each under both traffic modes (:func:`render_modes`)
MODE_COLUMNS = (("success_rate", "Success %", 100.0, 1), ("ego_at_fault_collision_rate", "At-fault %", 100.0, 1),
                ("induced_collision_rate", "Induced %", 100.0, 1), ("scene_collision_rate", "Any coll. %", 100.0, 1),
                ("handover_episode_rate", "Handover ep. %", 100.0, 1), ("accel_jsd", "Accel. JSD", 1.0, 3))
#: the suffix of an experiment's group evaluated in pure replay (``--traffic replay``)
REPLAY = " (replay)"
#: the suffix of an experiment's group evaluated in SUMO-driven traffic (``--traffic sumo``)
SUMO_TRAFFIC = " (SUMO traffic)"
MODEL_ORDER = ("expert", "idm", "sumo", "bc", "gail", "hail", "shail")


def row_key(eval_config: dict) -> str:
    """The table row of an evaluation: its model, or for options models their variant
    (``shail-constant``, ``shail-smooth``, ablations ``shail-constant-no_tail`` ...)."""
    return eval_config.get("label") or eval_config["model"]


def group_of(eval_config: dict) -> str:
    """The table group of an evaluation: its experiment (or where a generalisation test ran), with
    :data:`REPLAY` appended when it ran in pure replay, :data:`SUMO_TRAFFIC` in SUMO-driven traffic."""
    exp = eval_config.get("tested_on") or eval_config["experiment"]
    if eval_config.get("sumo_traffic", False):
        scale = float(eval_config.get("traffic_scale", 1.0))
        return exp + (SUMO_TRAFFIC if scale == 1.0 else f" (SUMO traffic x {scale:g})")
    return exp if eval_config.get("reactive", True) else exp + REPLAY


def model_rank(key: str) -> tuple[int, str]:
    base = key.split("-")[0]
    return (MODEL_ORDER.index(base) if base in MODEL_ORDER else 99, key)


def row_name(key: str) -> str:
    if key == "expert":
        return "Expert"
    base, _, variant = key.partition("-")
    return base.upper() + (f" ({variant.replace('-', ', ')})" if variant else "")


def collect(runs: Sequence[Path]) -> dict[str, dict[str, dict]]:
    """experiment -> model -> metric -> {mean, two_sigma, n_seeds}, from evaluation directories."""
    groups: dict[tuple[str, str], list[dict]] = {}
    for run in runs:
        run = Path(run)
        summary, config = run / "summary.json", run / "config.json"
        if not summary.is_file() or not config.is_file():
            raise InputError(f"{run}: not an evaluation directory (needs summary.json and config.json); "
                             "pass directories written by 'shail-sumo evaluate --out'")
        cfg = json.loads(config.read_text())
        groups.setdefault((group_of(cfg), row_key(cfg)), []).append(json.loads(summary.read_text()))
    out: dict[str, dict[str, dict]] = {}
    for (exp, model), summaries in sorted(groups.items()):
        out.setdefault(exp, {})[model] = aggregate_seeds(summaries)
    return out


def _cell(stats: dict | None, scale: float, digits: int, latex: bool) -> str:
    if stats is None:  # an evaluation whose summary lacks the metric
        return "–"
    mean, two = stats["mean"] * scale, stats["two_sigma"] * scale
    pm = r" $\pm$ " if latex else " ± "
    return f"{mean:.{digits}f}" if stats["n_seeds"] <= 1 else f"{mean:.{digits}f}{pm}{two:.{digits}f}"


def render(results: dict[str, dict[str, dict]], fmt: str = "md") -> str:
    """The table as Markdown (``md``) or a LaTeX ``tabular`` (``latex``)."""
    if fmt not in ("md", "latex"):
        raise InputError(f"--format {fmt!r}: use md or latex")
    latex = fmt == "latex"
    lines = []
    head = ["Exp.", "Model"] + [c[1] for c in COLUMNS]
    if latex:
        lines += [r"\begin{tabular}{ll" + "r" * len(COLUMNS) + "}", r"\toprule",
                  " & ".join(h.replace("%", r"\%").replace("ΔV", r"$\Delta V$") for h in head) + r" \\", r"\midrule"]
    else:
        lines += ["| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
    for exp in sorted(results):
        models = sorted(results[exp], key=model_rank)
        for model in models:
            stats = results[exp][model]
            name = row_name(model)
            cells = [exp, name] + [_cell(stats.get(key), scale, d, latex) for key, _, scale, d in COLUMNS]
            lines.append(" & ".join(cells) + r" \\" if latex else "| " + " | ".join(cells) + " |")
    if latex:
        lines += [r"\bottomrule", r"\end{tabular}"]
    return "\n".join(lines) + "\n"


def render_modes(results: dict[str, dict[str, dict]]) -> str:
    """The Markdown table of every experiment evaluated under both traffic modes, side by side (as
    nuPlan reports its non-reactive and reactive scores): per model, each of :data:`MODE_COLUMNS`
    in pure replay, then in the reactive world. Empty when no experiment has both."""
    exps = sorted(e for e in results if not e.endswith(REPLAY) and e + REPLAY in results)
    if not exps:
        return ""
    head = ["Exp.", "Model"] + [f"{label} {mode}" for _, label, _, _ in MODE_COLUMNS for mode in ("replay", "reactive")]
    lines = ["| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
    for exp in exps:
        replay, world = results[exp + REPLAY], results[exp]
        for model in sorted(set(replay) | set(world), key=model_rank):
            cells = [exp, row_name(model)]
            for key, _, scale, d in MODE_COLUMNS:
                for rows in (replay, world):
                    cells.append(_cell(rows[model].get(key), scale, d, False) if model in rows else "–")
            lines.append("| " + " | ".join(cells) + " |")
    return "\n".join(lines) + "\n"
