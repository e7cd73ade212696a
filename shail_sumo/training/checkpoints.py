"""Checkpoints of adversarial training runs, and what a dead ``SubprocVecEnv`` worker means.

A checkpoint is ``RUN/checkpoint/``: the generator (``model.zip``: SB3's own save, optimiser state
included), the discriminator (``discriminator.pt``: network, optimiser, its sampling RNG), the RNG
states of torch, numpy and Python (``rng.pt``), and ``state.json`` (low-level steps and rollouts
done). It is written into a temporary folder and renamed into place, so a run killed at any moment
leaves either the previous checkpoint or the new one, never half of one.

Resuming restores all of that; the environments start fresh episodes (their SUMO state is not
saved), so a resumed run reaches the same step count as an uninterrupted one but not the same weights.
"""

from __future__ import annotations

import json
import random
import shutil
from pathlib import Path
from typing import Any

import numpy as np

from shail_sumo.errors import InputError
from shail_sumo.sim.session import SimulationError

CHECKPOINT = "checkpoint"


class WorkerCrashError(SimulationError):
    """A training environment's process died (a native crash inside SUMO)."""


def save_checkpoint(run_dir: Path, model, disc, steps: int, rollouts: int) -> Path:
    """Write ``run_dir/checkpoint`` atomically (see the module docstring); returns its path."""
    import torch

    run_dir = Path(run_dir)
    tmp = run_dir / f".{CHECKPOINT}.tmp"
    if tmp.exists():
        shutil.rmtree(tmp)
    tmp.mkdir(parents=True)
    model.save(tmp / "model.zip")
    torch.save({"net": disc.net.state_dict(), "opt": disc.opt.state_dict(), "rng": disc.rng.bit_generator.state},
               tmp / "discriminator.pt")
    torch.save({"torch": torch.get_rng_state(), "numpy": np.random.get_state(), "python": random.getstate()},
               tmp / "rng.pt")
    (tmp / "state.json").write_text(json.dumps({"steps": int(steps), "rollouts": int(rollouts)}) + "\n")
    final = run_dir / CHECKPOINT
    old = run_dir / f".{CHECKPOINT}.old"
    if old.exists():
        shutil.rmtree(old)
    if final.exists():
        final.rename(old)
    tmp.rename(final)
    if old.exists():
        shutil.rmtree(old)
    return final


def checkpoint_state(run_dir: Path) -> dict[str, Any] | None:
    """``state.json`` of the run's checkpoint, or None when it has none."""
    f = Path(run_dir) / CHECKPOINT / "state.json"
    if not f.is_file():
        old = Path(run_dir) / f".{CHECKPOINT}.old" / "state.json"  # killed between the two renames
        if not old.is_file():
            return None
        (Path(run_dir) / f".{CHECKPOINT}.old").rename(Path(run_dir) / CHECKPOINT)
    return json.loads(f.read_text())


def start_run(run_dir: Path, resume: bool) -> tuple[Path, dict[str, Any] | None]:
    """The run directory (created) and, when resuming, its checkpoint's state (an
    :class:`InputError` when there is none)."""
    run_dir = Path(run_dir)
    run_dir.mkdir(parents=True, exist_ok=True)
    state = checkpoint_state(run_dir) if resume else None
    if resume and state is None:
        raise InputError(f"{run_dir}: no checkpoint to resume from (RUN/checkpoint/state.json); train it anew")
    return run_dir, state


def restore_discriminator_and_rngs(run_dir: Path, disc) -> None:
    """Load the checkpoint's discriminator (network, optimiser, RNG) into ``disc`` and restore the
    global RNG states."""
    import torch

    ck = Path(run_dir) / CHECKPOINT
    try:
        d = torch.load(ck / "discriminator.pt", weights_only=False)
        r = torch.load(ck / "rng.pt", weights_only=False)
        disc.net.load_state_dict(d["net"])
        disc.opt.load_state_dict(d["opt"])
    except Exception as exc:  # a truncated or foreign file: the checkpoint cannot be used
        raise InputError(f"{ck}: checkpoint cannot be read ({type(exc).__name__}); delete the folder to "
                         "restart the run from scratch") from None
    disc.rng.bit_generator.state = d["rng"]
    torch.set_rng_state(r["torch"])
    np.random.set_state(r["numpy"])
    random.setstate(r["python"])


def load_model(cls, run_dir: Path, env, disc):
    """The checkpoint's SB3 model (``cls``: PPO, MaskablePPO) on ``env``, with ``disc`` and the global
    RNGs restored (:func:`restore_discriminator_and_rngs`)."""
    model = cls.load(Path(run_dir) / CHECKPOINT / "model.zip", env=env, device="cpu",
                     tensorboard_log=str(Path(run_dir) / "tensorboard"))
    restore_discriminator_and_rngs(run_dir, disc)
    return model


def finish_run(run_dir: Path, model, disc, steps: int, rollouts: int) -> None:
    """The trained run's ``policy.zip`` and ``discriminator.pt``, and its last checkpoint."""
    import torch

    model.save(Path(run_dir) / "policy.zip")
    torch.save(disc.net.state_dict(), Path(run_dir) / "discriminator.pt")
    save_checkpoint(run_dir, model, disc, steps, rollouts)


def dead_worker(venv) -> tuple[int, int] | None:
    """``(index, exit code)`` of the first dead process of a (wrapped) ``SubprocVecEnv``, or None."""
    inner = venv
    while not hasattr(inner, "processes") and hasattr(inner, "venv"):
        inner = inner.venv
    for i, proc in enumerate(getattr(inner, "processes", [])):
        proc.join(timeout=0.5)
        if proc.exitcode is not None:
            return i, proc.exitcode
    return None


#: what a ``SubprocVecEnv`` raises in the trainer when one of its workers has died
PIPE_ERRORS = (EOFError, ConnectionError, BrokenPipeError)


def stop_on_dead_worker(env, model, disc, run_dir: Path, steps: int, rollouts: int, exc: BaseException) -> None:
    """After a pipe error of the vector env: save the last consistent state (``steps``, ``rollouts``)
    and raise :class:`WorkerCrashError` naming the dead worker's recording, ego and episode time;
    re-raise ``exc`` when no worker died (another failure)."""
    dead = dead_worker(env)
    if dead is None:
        raise exc
    save_checkpoint(run_dir, model, disc, steps, rollouts)
    raise WorkerCrashError(crash_message(dead[0], dead[1], env.last_infos[dead[0]], steps, run_dir)) from exc


def close_quietly(env) -> None:
    """Close a vector env whose worker may be dead."""
    try:
        env.close()
    except PIPE_ERRORS:
        pass


def crash_message(index: int, code: int, info: dict | None, steps: int, run_dir: Path) -> str:
    """The one line ``train`` stops with when worker ``index`` died with exit ``code``; ``info``: the
    last step info that worker returned (its recording, ego and episode time)."""
    from shail_sumo.isolation import describe_exit

    where = "before its first step"
    if info:
        where = (f"in recording {int(info.get('recording', -1)):03d}, ego {info.get('ego')}, after t = "
                 f"{float(info.get('t', 0.0)):.1f} s of its episode")
    return (f"training environment {index} died ({describe_exit(code)}) {where}; checkpoint at {steps} "
            f"low-level steps saved: continue with 'shail-sumo train --resume {run_dir}'")
