"""One episode drawn on the map: the same ego driven by several models side by side, with the other
vehicles, and for options models (HAIL, SHAIL) the option executed and the options masked at every
decision. A PNG strip of frames (rows: times, columns: models) and an animated GIF.

``shail-sumo render --scenario DIR --recording N --ego ID [--models expert,idm] [--run RUN ...] --out f.gif``

Each model's episode runs in a fresh worker process (libsumo: one simulation per process), with the
evaluation's settings (reactive traffic on, deterministic policy, 100 s of low-level time).
"""

from __future__ import annotations

import json
from dataclasses import dataclass
from pathlib import Path
from typing import Sequence

import numpy as np

from shail_sumo.errors import InputError


@dataclass(frozen=True)
class Frame:
    """One low-level step: the ego's and the others' poses; for options models the executed option and
    the options masked at the decision that started it."""

    t: float
    ego: tuple[float, float, float, float, float, float]  # x, y, heading, length, width, speed
    others: np.ndarray  # (n, 6): x, y, heading, speed, length, width
    reactive: np.ndarray  # (n,) handed over to SUMO
    collided: bool
    option: str | None = None
    masked: tuple[str, ...] = ()


def _record(scenario: str, recording: int, ego: int, model: str, run_dir: str | None, time_limit_s: float) -> dict:
    """In a worker: run the episode and return its frames (plain data, picklable)."""
    from shail_sumo.evaluation.evaluate import EvalConfig, episode_setup

    cfg = EvalConfig(scenario, "A", model, run_dir=run_dir, time_limit_s=time_limit_s, test_recordings=(recording,))
    env, run = episode_setup(cfg, model)
    snaps: list[tuple] = []

    def grab(info: dict) -> None:
        s = env.sim.last.snapshot
        snaps.append((s.t, (float(s.ego_xy[0]), float(s.ego_xy[1]), float(s.ego_heading), float(s.ego_length),
                            float(s.ego_width), float(s.ego_speed)), np.array(s.table, float), np.array(s.reactive, bool),
                      bool(info.get("ego_collision", False))))

    reset, step = env.reset, env.step

    def reset_and_grab(*a, **k):
        obs, info = reset(*a, **k)
        grab(info)
        return obs, info

    def step_and_grab(action):
        out = step(action)
        grab(out[4])
        return out

    env.reset, env.step = reset_and_grab, step_and_grab  # the options env calls these too
    _, decisions = run(ego)
    names = None
    if decisions:
        run_cfg = json.loads((Path(run_dir) / "config.json").read_text())
        from shail_sumo.features.options import OptionSet

        o = run_cfg["options_env"]["options"]
        names = OptionSet(speeds=tuple(o["speeds"]), durations=tuple(o["durations"])).names()
    return {"snaps": snaps, "decisions": decisions, "names": names}


def record_episode(scenario: Path, recording: int, ego: int, model: str, run_dir: Path | None = None,
                   time_limit_s: float = 100.0) -> list[Frame]:
    """The frames of one deterministic episode of ``model`` (expert, idm, sumo, or a run's learned
    model) for ``ego``, recorded in a worker process."""
    from shail_sumo.isolation import run_isolated

    out = run_isolated(_record, str(scenario), int(recording), int(ego), model,
                       None if run_dir is None else str(run_dir), float(time_limit_s))
    if not out.ok:
        raise InputError(f"episode of {model} (recording {recording:03d}, ego {ego}) failed: {out.error}")
    data = out.value
    frames = []
    decisions = sorted(data["decisions"], key=lambda d: d[2])
    names = data["names"]
    k = 0
    current: tuple[str | None, tuple[str, ...]] = (None, ())
    for t, ego_pose, table, reactive, collided in data["snaps"]:
        while names and k < len(decisions) and decisions[k][2] <= t - 0.05:
            _, _, _, option, executed, _, _, mask = decisions[k]
            current = (names[executed], tuple(names[i] for i, m in enumerate(mask) if m == "0"))
            k += 1
        frames.append(Frame(t, ego_pose, table, reactive, collided, *current))
    return frames


def _box(x: float, y: float, heading: float, length: float, width: float) -> np.ndarray:
    c, s = np.cos(heading), np.sin(heading)
    dx = np.array([[0.5, 0.5], [-0.5, 0.5], [-0.5, -0.5], [0.5, -0.5]]) * [length, width]
    return np.column_stack([x + dx[:, 0] * c - dx[:, 1] * s, y + dx[:, 0] * s + dx[:, 1] * c])


def render(episodes: dict[str, list[Frame]], scenario: Path, out_gif: Path, strip_frames: int = 6,
           gif_step_s: float = 0.5) -> tuple[Path, Path]:
    """Draw ``episodes`` (model label -> frames) side by side: a PNG strip (``out_gif`` with suffix
    .png; rows at ``strip_frames`` evenly spaced times) and a GIF (a frame every ``gif_step_s``)."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib.animation import FuncAnimation, PillowWriter
    from matplotlib.patches import Polygon

    from shail_sumo.evaluation.figures import _lane_shapes

    if not episodes or any(not f for f in episodes.values()):
        raise InputError("render needs at least one model with at least one recorded step")
    lanes = _lane_shapes(Path(scenario))
    path_xy = np.array([f.ego[:2] for frames in episodes.values() for f in frames])
    lo, hi = path_xy.min(axis=0) - 20.0, path_xy.max(axis=0) + 20.0
    labels = list(episodes)
    t0 = min(f[0].t for f in episodes.values())
    t1 = max(f[-1].t for f in episodes.values())

    def at(frames: list[Frame], t: float) -> Frame:
        i = int(np.searchsorted([f.t for f in frames], t - 1e-6))
        return frames[min(i, len(frames) - 1)]

    def draw(ax, label: str, t: float) -> None:
        ax.clear()
        for ln in lanes:
            ax.plot(ln[:, 0], ln[:, 1], color="0.8", lw=0.6, zorder=1)
        frames = episodes[label]
        f = at(frames, t)
        trail = np.array([g.ego[:2] for g in frames if g.t <= f.t])
        ax.plot(trail[:, 0], trail[:, 1], color="tab:blue", lw=1.2, zorder=2)
        for row, react in zip(f.others, f.reactive):
            x, y, h, _, length, width = row
            ax.add_patch(Polygon(_box(x, y, h, length, width), closed=True, zorder=3,
                                 fc="tab:orange" if react else "0.45", ec="none"))
        x, y, h, length, width, v = f.ego
        ax.add_patch(Polygon(_box(x, y, h, length, width), closed=True, zorder=4,
                             fc="tab:red" if f.collided else "tab:blue", ec="k", lw=0.6))
        title = f"{label}  t={f.t - t0:.1f} s  v={v:.1f} m/s"
        if f.option is not None:
            title += f"\noption {f.option.split(' ')[0]}; masked: {', '.join(m.split(' ')[0] for m in f.masked) or 'none'}"
        ax.set_title(title, fontsize=8)
        ax.set_xlim(lo[0], hi[0])
        ax.set_ylim(lo[1], hi[1])
        ax.set_aspect("equal")
        ax.set_xticks([])
        ax.set_yticks([])

    out_gif = Path(out_gif)
    out_gif.parent.mkdir(parents=True, exist_ok=True)
    times = np.linspace(t0, t1, strip_frames)
    aspect = float((hi[1] - lo[1]) / max(hi[0] - lo[0], 1e-6))
    panel_w = 3.6
    panel_h = panel_w * aspect + 0.7  # the map's own aspect, and room for the title
    fig, axes = plt.subplots(strip_frames, len(labels), figsize=(panel_w * len(labels), panel_h * strip_frames),
                             squeeze=False)
    for i, t in enumerate(times):
        for j, label in enumerate(labels):
            draw(axes[i][j], label, float(t))
    fig.suptitle("ego blue (red: in a collision), replayed cars grey, cars handed over to SUMO orange", fontsize=9)
    fig.tight_layout()
    png = out_gif.with_suffix(".png")
    fig.savefig(png, dpi=90)
    plt.close(fig)
    fig, axes = plt.subplots(1, len(labels), figsize=(panel_w * len(labels), panel_h + 0.3), squeeze=False)
    gif_times = np.arange(t0, t1 + 1e-9, gif_step_s)

    def update(k: int):
        for j, label in enumerate(labels):
            draw(axes[0][j], label, float(gif_times[k]))
        return []

    FuncAnimation(fig, update, frames=len(gif_times)).save(str(out_gif), writer=PillowWriter(fps=int(round(1 / gif_step_s))))
    plt.close(fig)
    return png, out_gif


def render_models(scenario: Path, recording: int, ego: int, models: Sequence[str], runs: Sequence[Path],
                  out_gif: Path) -> tuple[Path, Path]:
    """Record ``models`` (expert, idm, sumo) and the learned models of ``runs`` for one ego and draw them."""
    from shail_sumo.evaluation.evaluate import options_label

    episodes: dict[str, list[Frame]] = {}
    for m in models:
        if m not in ("expert", "idm", "sumo"):
            raise InputError(f"--models {m!r}: use expert, idm or sumo (learned models come with --run)")
        episodes[{"expert": "Expert", "idm": "IDM", "sumo": "SUMO driver"}[m]] = record_episode(scenario, recording, ego, m)
    for run in runs:
        cfg_path = Path(run) / "config.json"
        if not cfg_path.is_file():
            raise InputError(f"--run {run}: no config.json; pass a run directory of 'shail-sumo train'")
        cfg = json.loads(cfg_path.read_text())
        model = cfg.get("model")
        label = options_label(cfg) if model in ("hail", "shail") else str(model)
        episodes[label.upper()] = record_episode(scenario, recording, ego, model, Path(run))
    return render(episodes, scenario, out_gif)
