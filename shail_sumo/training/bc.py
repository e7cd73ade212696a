"""Behaviour cloning: minibatch Adam on the Gaussian NLL, validated on held-out egos, early stopping.

This replaces the reference's BC (``II/bc-experiment.py``: 300 full-batch Adam steps on all expert
pairs, no validation; reference notes 4.2 and B14). Here a fraction of the *egos* (whole vehicles,
not steps, so validation pairs are not near-duplicates of training pairs) is held out, chosen with
the seed; the validation NLL is computed after every epoch; training stops when it has not
improved for ``patience`` epochs and the best-validation weights are restored.

Training is deterministic given the seed: the initial weights come from ``torch.manual_seed(seed)``
(inside a forked RNG, so the caller's global torch RNG is untouched), the ego split and the
minibatch order from ``numpy.random.default_rng(seed)``, and it runs single-threaded with
deterministic algorithms (the previous torch settings are restored afterwards).
"""

from __future__ import annotations

import copy
import json
import time
from dataclasses import asdict, dataclass
from pathlib import Path
from typing import Any, Callable

import numpy as np
import torch

from shail_sumo.checks import check_int, check_number
from shail_sumo.errors import ConfigError, InputError
from shail_sumo.policies.bc import GaussianMLPPolicy
from shail_sumo.training.expert_data import ExpertData


@dataclass(frozen=True)
class BCConfig:
    """Hyper-parameters of :func:`train_bc` (validated on construction)."""

    hidden: int = 40
    layers: int = 2
    lr: float = 3e-4
    batch_size: int = 512
    max_epochs: int = 200
    patience: int = 15
    val_fraction: float = 0.2  # fraction of egos held out for validation
    weight_decay: float = 0.0
    seed: int = 0

    def __post_init__(self) -> None:
        for name in ("hidden", "layers", "batch_size", "max_epochs", "patience"):
            check_int("BCConfig", name, getattr(self, name))
        check_int("BCConfig", "seed", self.seed, minimum=0)
        check_number("BCConfig", "lr", self.lr, minimum=0.0)
        check_number("BCConfig", "val_fraction", self.val_fraction, minimum=0.0)
        if self.val_fraction >= 1.0:
            raise ConfigError(f"BCConfig.val_fraction={self.val_fraction!r} must be strictly between 0 and 1")
        check_number("BCConfig", "weight_decay", self.weight_decay, minimum=0.0, strict=False)


def split_egos(data: ExpertData, val_fraction: float, seed: int) -> tuple[list[int], list[int]]:
    """(validation egos, training egos), both sorted: ``round(val_fraction * n)`` egos (at least one,
    leaving at least one for training) drawn with ``numpy.random.default_rng(seed)``."""
    egos = np.unique(np.asarray(data.ego, np.int64))
    if len(egos) < 2:
        raise InputError(f"behaviour cloning needs demonstrations of at least 2 egos to hold some out; got {len(egos)}")
    n_val = min(max(1, int(round(val_fraction * len(egos)))), len(egos) - 1)
    rng = np.random.default_rng(seed)
    val = np.sort(rng.choice(egos, size=n_val, replace=False))
    train = np.setdiff1d(egos, val)
    return [int(e) for e in val], [int(e) for e in train]


def _check_data(data: ExpertData) -> None:
    obs, act = np.asarray(data.obs), np.asarray(data.act)
    if obs.ndim != 2 or act.ndim != 2 or len(obs) != len(act) or len(obs) != len(data.ego):
        raise InputError(f"expert data has inconsistent shapes obs {obs.shape}, act {act.shape}, ego "
                         f"{np.shape(data.ego)}; expected (N, D), (N, A), (N,)")
    if len(obs) == 0:
        raise InputError("expert data is empty; generate demonstrations first")
    if not (np.isfinite(obs).all() and np.isfinite(act).all()):
        raise InputError("expert data holds NaN or infinite observations/actions; regenerate it")


def _nll(policy: GaussianMLPPolicy, obs: torch.Tensor, act: torch.Tensor, chunk: int = 65536) -> float:
    """Mean NLL over a whole set, evaluated in chunks without gradients."""
    with torch.no_grad():
        tot = 0.0
        for i in range(0, len(obs), chunk):
            tot += float(policy.nll(obs[i:i + chunk], act[i:i + chunk])) * len(obs[i:i + chunk])
    return tot / len(obs)


def train_bc(data: ExpertData, cfg: BCConfig, log_dir: Path | None = None,
             progress: Callable[[int, int], None] | None = None) -> tuple[GaussianMLPPolicy, dict[str, Any]]:
    """Fit a :class:`GaussianMLPPolicy` to ``data``; returns (policy with the best-validation weights,
    history).

    History keys: ``train_nll`` / ``val_nll`` (per epoch, after the epoch's updates),
    ``initial_train_nll`` / ``initial_val_nll`` (before any update), ``best_epoch`` (index into
    ``val_nll``), ``best_val_nll``, ``epochs`` (run), ``stopped_early``, ``n_train_pairs``,
    ``n_val_pairs``, ``val_egos``, ``train_egos``, ``seconds``, ``config``. With ``log_dir``,
    TensorBoard scalars ``bc/train_nll`` and ``bc/val_nll`` and ``history.json`` are written there.
    """
    if not isinstance(cfg, BCConfig):
        raise ConfigError(f"train_bc needs a BCConfig, got {type(cfg).__name__}")
    _check_data(data)
    t0 = time.perf_counter()
    val_egos, train_egos = split_egos(data, cfg.val_fraction, cfg.seed)
    val_d, train_d = data.split_by_ego(set(val_egos))
    obs_tr = torch.from_numpy(np.ascontiguousarray(train_d.obs, np.float32))
    act_tr = torch.from_numpy(np.ascontiguousarray(train_d.act, np.float32))
    obs_va = torch.from_numpy(np.ascontiguousarray(val_d.obs, np.float32))
    act_va = torch.from_numpy(np.ascontiguousarray(val_d.act, np.float32))
    n = len(obs_tr)

    prev_threads = torch.get_num_threads()
    prev_det = torch.are_deterministic_algorithms_enabled()
    writer = None
    if log_dir is not None:
        from torch.utils.tensorboard import SummaryWriter

        Path(log_dir).mkdir(parents=True, exist_ok=True)
        writer = SummaryWriter(log_dir=str(log_dir))
    hist: dict[str, Any] = {"train_nll": [], "val_nll": []}
    try:
        torch.set_num_threads(1)
        torch.use_deterministic_algorithms(True, warn_only=True)
        with torch.random.fork_rng(devices=[]):
            torch.manual_seed(cfg.seed)
            policy = GaussianMLPPolicy(int(obs_tr.shape[1]), int(act_tr.shape[1]), cfg.hidden, cfg.layers)
        opt = torch.optim.Adam(policy.parameters(), lr=cfg.lr, weight_decay=cfg.weight_decay)
        rng = np.random.default_rng(cfg.seed)

        policy.eval()
        hist["initial_train_nll"] = _nll(policy, obs_tr, act_tr)
        hist["initial_val_nll"] = best = _nll(policy, obs_va, act_va)
        best_state = copy.deepcopy(policy.state_dict())
        best_epoch, since = -1, 0
        if writer is not None:
            writer.add_scalar("bc/train_nll", hist["initial_train_nll"], 0)
            writer.add_scalar("bc/val_nll", best, 0)
        for epoch in range(cfg.max_epochs):
            policy.train()
            perm = torch.from_numpy(rng.permutation(n))
            tot = 0.0
            for i in range(0, n, cfg.batch_size):
                idx = perm[i:i + cfg.batch_size]
                loss = policy.nll(obs_tr[idx], act_tr[idx])
                opt.zero_grad(set_to_none=True)
                loss.backward()
                opt.step()
                tot += float(loss.detach()) * len(idx)
            policy.eval()
            tr, va = tot / n, _nll(policy, obs_va, act_va)
            hist["train_nll"].append(tr)
            hist["val_nll"].append(va)
            if writer is not None:
                writer.add_scalar("bc/train_nll", tr, epoch + 1)
                writer.add_scalar("bc/val_nll", va, epoch + 1)
            if progress is not None:
                progress(epoch + 1, cfg.max_epochs)
            if va < best:
                best, best_epoch, since = va, epoch, 0
                best_state = copy.deepcopy(policy.state_dict())
            else:
                since += 1
                if since >= cfg.patience:
                    break
        policy.load_state_dict(best_state)
        policy.eval()
    finally:
        torch.set_num_threads(prev_threads)
        torch.use_deterministic_algorithms(prev_det)
        if writer is not None:
            writer.close()
    hist.update({
        "best_epoch": best_epoch, "best_val_nll": best, "epochs": len(hist["val_nll"]),
        "stopped_early": len(hist["val_nll"]) < cfg.max_epochs, "n_train_pairs": int(n),
        "n_val_pairs": int(len(obs_va)), "val_egos": val_egos, "train_egos": train_egos,
        "seconds": time.perf_counter() - t0, "config": asdict(cfg),
    })
    if log_dir is not None:
        (Path(log_dir) / "history.json").write_text(json.dumps(hist, indent=1))
    return policy, hist


def bc_agent(policy: GaussianMLPPolicy) -> Callable[[Any, np.ndarray, dict], float]:
    """An evaluation agent: the policy's deterministic normalised action on the env's current observation."""
    policy.eval()

    def act(env: Any, obs: np.ndarray, info: dict) -> float:
        return float(policy.act_deterministic(np.asarray(obs, np.float32))[0])

    return act
