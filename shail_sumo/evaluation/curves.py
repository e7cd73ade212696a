"""Training curves from the runs' TensorBoard logs: per model and experiment, the mean and 2 sigma over
seeds of the discriminator's reward (``gail/mean_reward``) and of the share of training episodes that
ended without an ego collision (``train/collision_free``; runs whose logs lack it have only the
reward), against low-level environment steps.

``shail-sumo curves RUN... --out curves.png``. Runs are grouped like the results table's rows (model,
and for options models their variant); the x axis of options models is their low-level steps
(``options/low_level_steps``), not SB3's count of decisions.

TensorBoard logs are megabytes; a run's curves alone are kilobytes. ``--save`` writes them into
``RUN/curves.json`` (:data:`CURVES_FILE`), and a folder with ``config.json`` and ``curves.json`` but no
logs (a committed policy under ``docs/runs/``) is read from that file, so figures can be redrawn from a
clean checkout.
"""

from __future__ import annotations

import json
from pathlib import Path
from typing import Sequence

import numpy as np

from shail_sumo.errors import InputError

#: (TensorBoard tag, panel title) of the curves.
CURVES = (("gail/mean_reward", "discriminator reward (mean over a rollout's samples)"),
          ("train/collision_free", "training episodes ended without an ego collision"))

#: Tags whose values are shares: their 2 sigma band is drawn clipped to [0, 1].
SHARE_TAGS = frozenset({"train/collision_free"})

#: A run's curves without its TensorBoard logs: {"format": ..., "curves": {tag: {"steps": [...], "values": [...]}}}
#: (steps: low-level environment steps).
CURVES_FILE = "curves.json"
CURVES_FORMAT = "shail-sumo-curves/1"


def read_scalars(run: Path, tags: Sequence[str]) -> dict[str, tuple[np.ndarray, np.ndarray]]:
    """tag -> (steps, values) of one run, from every event file under ``RUN/tensorboard`` (in step
    order; a step logged twice keeps its last value)."""
    from tensorboard.backend.event_processing.event_file_loader import EventFileLoader

    files = sorted(Path(run).glob("tensorboard/**/events.out.tfevents*"))
    if not files:
        raise InputError(f"{run}: no TensorBoard logs under {run}/tensorboard; pass a run directory of "
                         "'shail-sumo train --model gail|hail|shail'")
    found: dict[str, dict[int, float]] = {t: {} for t in tags}
    for f in files:
        for event in EventFileLoader(str(f)).Load():
            for v in event.summary.value:
                if v.tag in found:
                    value = v.simple_value if v.HasField("simple_value") else float(np.asarray(_tensor(v)).reshape(-1)[0])
                    found[v.tag][int(event.step)] = float(value)
    return {t: (np.array(sorted(d), float), np.array([d[k] for k in sorted(d)], float)) for t, d in found.items() if d}


def _tensor(v) -> np.ndarray:
    from tensorboard.util import tensor_util

    return tensor_util.make_ndarray(v.tensor)


def run_curves(run: Path) -> tuple[str, str, dict[str, tuple[np.ndarray, np.ndarray]]]:
    """(experiment, table row, tag -> (low-level steps, values)) of one training run."""
    from shail_sumo.evaluation.evaluate import options_label

    cfg_path = Path(run) / "config.json"
    if not cfg_path.is_file():
        raise InputError(f"{run}: no config.json; pass a run directory of 'shail-sumo train'")
    cfg = json.loads(cfg_path.read_text())
    row = options_label(cfg) if cfg.get("model") in ("hail", "shail") else cfg.get("model", "?")
    exp = cfg.get("experiment", "?")
    saved = Path(run) / CURVES_FILE
    if not any(Path(run).glob("tensorboard/**/events.out.tfevents*")) and saved.is_file():
        return exp, row, _read_saved(saved)
    scalars = read_scalars(Path(run), [t for t, _ in CURVES] + ["options/low_level_steps"])
    ll = scalars.pop("options/low_level_steps", None)
    out = {}
    for tag, (steps, values) in scalars.items():
        x = np.interp(steps, ll[0], ll[1]) if ll is not None and len(ll[0]) else steps
        out[tag] = (x, values)
    return exp, row, out


def save_curves(run: Path) -> Path:
    """Write ``RUN/curves.json`` from the run's TensorBoard logs (what :func:`run_curves` reads: the
    curves' tags against low-level steps, every logged point); returns its path."""
    _, _, curves = run_curves(Path(run))
    path = Path(run) / CURVES_FILE
    doc = {"format": CURVES_FORMAT,
           "curves": {tag: {"steps": x.tolist(), "values": y.tolist()} for tag, (x, y) in sorted(curves.items())}}
    tmp = path.with_name(f".{CURVES_FILE}.tmp")
    tmp.write_text(json.dumps(doc, separators=(",", ":")) + "\n")
    tmp.replace(path)
    return path


def _read_saved(path: Path) -> dict[str, tuple[np.ndarray, np.ndarray]]:
    try:
        doc = json.loads(path.read_text())
        if doc.get("format") != CURVES_FORMAT:
            raise ValueError(f"format {doc.get('format')!r}")
        out = {tag: (np.asarray(c["steps"], float), np.asarray(c["values"], float)) for tag, c in doc["curves"].items()}
        if any(len(x) != len(y) or not len(x) for x, y in out.values()):
            raise ValueError("steps and values differ in length or are empty")
    except (ValueError, KeyError, TypeError, AttributeError) as exc:
        raise InputError(f"{path}: not a curves file of shail-sumo ({exc}); write it again with "
                         "'shail-sumo curves RUN --save --out FIG.png' from the run's TensorBoard logs") from None
    return out


def seed_band(seeds: Sequence[tuple[np.ndarray, np.ndarray]], points: int = 100,
              share: bool = False) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """(grid, mean, mean - 2 sigma, mean + 2 sigma) of several seeds' (x, y) curves, each interpolated on
    a common grid from 0 to the shortest run's last x; for a share (``share``) the band is clipped to
    [0, 1], as no seed can leave it."""
    end = min(x[-1] for x, _ in seeds)
    grid = np.linspace(0.0, end, points)
    ys = np.stack([np.interp(grid, x, y) for x, y in seeds])
    mean, two_sigma = ys.mean(axis=0), 2.0 * ys.std(axis=0)
    low, high = mean - two_sigma, mean + two_sigma
    if share:
        low, high = np.clip(low, 0.0, 1.0), np.clip(high, 0.0, 1.0)
    return grid, mean, low, high


def curves_figure(runs: Sequence[Path], path: str | Path, points: int = 100) -> Path:
    """One column per experiment, one row per curve: each table row's mean over its seeds (line) and
    2 sigma (band), every run interpolated on a common grid of low-level steps."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    from shail_sumo.evaluation.table import model_rank, row_name

    groups: dict[tuple[str, str], list[dict]] = {}
    for run in runs:
        exp, row, curves = run_curves(Path(run))
        groups.setdefault((exp, row), []).append(curves)
    exps = sorted({e for e, _ in groups})
    fig, axes = plt.subplots(len(CURVES), len(exps), figsize=(6.0 * len(exps), 3.6 * len(CURVES)), squeeze=False,
                             constrained_layout=True)
    rows = sorted({r for _, r in groups}, key=model_rank)
    colours = {r: plt.cm.tab10(i % 10) for i, r in enumerate(rows)}
    for j, exp in enumerate(exps):
        for i, (tag, title) in enumerate(CURVES):
            ax = axes[i][j]
            for row in rows:
                seeds = [c[tag] for c in groups.get((exp, row), []) if tag in c]
                if not seeds:
                    continue
                grid, mean, low, high = seed_band(seeds, points, share=tag in SHARE_TAGS)
                n = len(seeds)
                ax.plot(grid, mean, color=colours[row], label=f"{row_name(row)} ({n} seed{'s' if n != 1 else ''})")
                ax.fill_between(grid, low, high, color=colours[row], alpha=0.2, lw=0)
            ax.set_title(f"{exp}: {title}")
            ax.set_xlabel("low-level environment steps")
            if ax.lines:
                ax.legend(fontsize=8)
            else:
                ax.text(0.5, 0.5, "not logged by these runs", ha="center", va="center", transform=ax.transAxes)
    out = Path(path)
    out.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(out, dpi=110)
    plt.close(fig)
    return out
