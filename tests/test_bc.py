"""Behaviour cloning: Gaussian MLP policy, ego validation split, early stopping, determinism."""

from __future__ import annotations

from pathlib import Path
from types import SimpleNamespace

import numpy as np
import pytest
import torch

from shail_sumo.errors import ConfigError, InputError
from shail_sumo.policies.bc import GaussianMLPPolicy
from shail_sumo.training.bc import BCConfig, bc_agent, split_egos, train_bc
from shail_sumo.training.expert_data import ExpertData


def synthetic(n_egos: int = 40, steps: int = 100, noise: float = 0.05, dim: int = 27, seed: int = 1,
              related: bool = True) -> tuple[ExpertData, np.ndarray]:
    """Random observations; act = tanh(w . obs) + noise (or pure noise), clipped to [-1, 1].
    Returns (data, noise-free action)."""
    rng = np.random.default_rng(seed)
    n = n_egos * steps
    obs = rng.normal(size=(n, dim)).astype(np.float32)
    w = rng.normal(size=dim) / np.sqrt(dim)
    clean = np.tanh(obs @ w) if related else np.zeros(n)
    act = np.clip(clean + noise * rng.normal(size=n), -1, 1).astype(np.float32).reshape(n, 1)
    ego = np.repeat(np.arange(100, 100 + n_egos), steps).astype(np.int64)
    starts = np.arange(0, n + 1, steps, dtype=np.int64)
    data = ExpertData(obs, act, ego, np.tile(np.arange(steps), n_egos).astype(np.int32), starts,
                      np.arange(100, 100 + n_egos, dtype=np.int64), np.zeros(n_egos, bool), np.zeros(n, np.int64))
    return data, clean.astype(np.float32)


FAST = BCConfig(lr=3e-3, batch_size=256, max_epochs=40, patience=8)


@pytest.mark.integration
def test_training_fits_held_out_egos() -> None:
    data, clean = synthetic()
    policy, h = train_bc(data, FAST)
    assert h["best_val_nll"] < h["initial_val_nll"] - 1.0, h  # well below the start (~0.9 -> < -0.1)
    assert min(h["val_nll"]) == pytest.approx(h["best_val_nll"])
    val = np.isin(data.ego, h["val_egos"])
    pred = policy.act_deterministic(data.obs[val])[:, 0]
    assert pred.shape == (int(val.sum()),) and np.all(np.abs(pred) <= 1.0)
    assert np.corrcoef(pred, clean[val])[0, 1] > 0.9
    # the restored weights are the best epoch's: recomputing the validation NLL gives best_val_nll
    with torch.no_grad():
        v = float(policy.nll(torch.from_numpy(data.obs[val]), torch.from_numpy(data.act[val])))
    assert v == pytest.approx(h["best_val_nll"], rel=1e-5, abs=1e-6)


def test_ego_split_is_disjoint_and_sized() -> None:
    data, _ = synthetic(n_egos=40, steps=5)
    for frac, want in ((0.2, 8), (0.5, 20), (0.01, 1), (0.99, 39)):
        val, train = split_egos(data, frac, seed=3)
        assert len(val) == want and not set(val) & set(train)
        assert sorted(val + train) == list(range(100, 140))
    assert split_egos(data, 0.2, 3) == split_egos(data, 0.2, 3)
    assert split_egos(data, 0.2, 3)[0] != split_egos(data, 0.2, 4)[0]
    calls: list[tuple[int, int]] = []
    _, h = train_bc(data, BCConfig(max_epochs=1, seed=3), progress=lambda n, t: calls.append((n, t)))
    assert calls == [(1, 1)]  # one progress report per epoch
    assert h["val_egos"] == split_egos(data, 0.2, 3)[0]
    assert h["n_val_pairs"] == 8 * 5 and h["n_train_pairs"] == 32 * 5
    one, _ = data.split_by_ego({100})
    with pytest.raises(InputError, match="at least 2 egos"):
        train_bc(one, BCConfig(max_epochs=1))


def test_early_stopping_on_tiny_noisy_data() -> None:
    data, _ = synthetic(n_egos=10, steps=20, noise=0.5, related=False)
    cfg = BCConfig(lr=1e-2, batch_size=32, max_epochs=2000, patience=5, hidden=64)
    policy, h = train_bc(data, cfg)
    assert h["stopped_early"] and h["epochs"] < cfg.max_epochs
    assert 0 <= h["best_epoch"] < h["epochs"] - 1
    assert h["epochs"] - 1 - h["best_epoch"] == cfg.patience
    assert h["val_nll"][-1] > h["best_val_nll"]


def test_same_seed_is_bit_exact_and_other_seed_differs() -> None:
    data, _ = synthetic(n_egos=12, steps=30)
    cfg = BCConfig(lr=3e-3, batch_size=64, max_epochs=5)
    a, ha = train_bc(data, cfg)
    b, hb = train_bc(data, cfg)
    c, hc = train_bc(data, BCConfig(lr=3e-3, batch_size=64, max_epochs=5, seed=1))
    sa, sb, sc = a.state_dict(), b.state_dict(), c.state_dict()
    assert all(torch.equal(sa[k], sb[k]) for k in sa) and ha["val_nll"] == hb["val_nll"]
    assert not all(torch.equal(sa[k], sc[k]) for k in sa)
    assert torch.get_num_threads() >= 1 and not torch.are_deterministic_algorithms_enabled()


def test_save_load_round_trip_and_agent(tmp_path: Path) -> None:
    data, _ = synthetic(n_egos=6, steps=20)
    policy, _ = train_bc(data, BCConfig(lr=3e-3, batch_size=64, max_epochs=3))
    path = tmp_path / "m" / "bc.pt"
    policy.save(path)
    back = GaussianMLPPolicy.load(path)
    assert back.config == policy.config
    assert np.array_equal(back.act_deterministic(data.obs), policy.act_deterministic(data.obs))
    assert back.act_deterministic(data.obs[0]).shape == (1,)
    # the agent acts on the observation the env returned
    a = bc_agent(back)(SimpleNamespace(), data.obs[3], {})
    assert isinstance(a, float) and a == pytest.approx(float(policy.act_deterministic(data.obs[3])[0]))
    with pytest.raises(InputError, match="does not exist"):
        GaussianMLPPolicy.load(tmp_path / "missing.pt")
    bad = tmp_path / "bad.pt"
    bad.write_bytes(b"not a torch file")
    with pytest.raises(InputError, match="cannot be read"):
        GaussianMLPPolicy.load(bad)
    other = tmp_path / "other.pt"
    torch.save({"weights": 1}, other)
    with pytest.raises(InputError, match="is not a"):
        GaussianMLPPolicy.load(other)
    with pytest.raises(InputError, match="does not fit"):
        policy.act_deterministic(np.zeros(5, np.float32))


def test_log_std_is_clamped() -> None:
    policy = GaussianMLPPolicy(3, 1, hidden=4)
    with torch.no_grad():
        policy.head.bias[1] = 50.0
        _, hi = policy(torch.zeros(2, 3))
        policy.head.bias[1] = -50.0
        _, lo = policy(torch.zeros(2, 3))
    assert torch.all(hi == 2.0) and torch.all(lo == -5.0)


@pytest.mark.parametrize("kw, name", [
    ({"hidden": 0}, "hidden"), ({"layers": 1.5}, "layers"), ({"lr": 0.0}, "lr"), ({"lr": float("nan")}, "lr"),
    ({"batch_size": -1}, "batch_size"), ({"max_epochs": 0}, "max_epochs"), ({"patience": 0}, "patience"),
    ({"val_fraction": 0.0}, "val_fraction"), ({"val_fraction": 1.0}, "val_fraction"),
    ({"weight_decay": -1e-3}, "weight_decay"), ({"seed": -1}, "seed"), ({"seed": True}, "seed"),
])
def test_config_validation(kw: dict, name: str) -> None:
    with pytest.raises(ConfigError, match=name):
        BCConfig(**kw)


@pytest.mark.integration
def test_real_demonstrations_improve_validation_nll(tmp_path: Path) -> None:
    from shail_sumo.paths import SYNTHETIC_SCENARIO
    from shail_sumo.training.expert_data import generate_expert_data

    data = generate_expert_data(SYNTHETIC_SCENARIO, 0, max_egos=12)
    cfg = BCConfig(lr=1e-3, batch_size=128, max_epochs=15, patience=15)
    policy, h = train_bc(data, cfg, log_dir=tmp_path / "tb")
    print(f"real data: {h['n_train_pairs']} train / {h['n_val_pairs']} val pairs, val NLL "
          f"{h['initial_val_nll']:.3f} -> {h['best_val_nll']:.3f} (epoch {h['best_epoch']}), {h['seconds']:.2f} s")
    assert len(h["val_egos"]) == round(0.2 * 12) and h["n_train_pairs"] + h["n_val_pairs"] == len(data)
    assert h["best_val_nll"] < h["initial_val_nll"] - 0.3
    assert h["best_epoch"] >= 0
    assert any(p.name.startswith("events.out.tfevents") for p in (tmp_path / "tb").iterdir())
    assert (tmp_path / "tb" / "history.json").is_file()
    assert np.all(np.abs(policy.act_deterministic(data.obs)) <= 1.0)
