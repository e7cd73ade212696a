"""A diagonal-Gaussian MLP policy over the normalised action (the policy behaviour cloning fits).

Like the reference's ``SetPolicy`` (12 -> 40 -> tanh -> 40 -> tanh -> 2, outputting the mean and
log standard deviation of a diagonal Gaussian in normalised action space), but sized for our
observation (27 numbers for the ``"shail"`` observation by default). Deterministic evaluation uses
the mean, clipped to the action range [-1, 1] (no tanh squashing).

Saved as one :func:`torch.save` file holding ``{"format", "config", "state_dict"}``, where
``config`` is a JSON-able dict of the constructor's arguments.
"""

from __future__ import annotations

import os
from pathlib import Path
from typing import Any

import numpy as np
import torch
from torch import nn

from shail_sumo.errors import InputError

FORMAT = "shail-sumo-bc-policy/1"
LOG_STD_MIN = -5.0
LOG_STD_MAX = 2.0
_LOG_2PI = float(np.log(2.0 * np.pi))


class GaussianMLPPolicy(nn.Module):
    """obs -> ``layers`` x [Linear(hidden), tanh] -> Linear(2 * act_dim) = (mean, log_std)."""

    def __init__(self, obs_dim: int = 27, act_dim: int = 1, hidden: int = 40, layers: int = 2) -> None:
        super().__init__()
        for name, v in (("obs_dim", obs_dim), ("act_dim", act_dim), ("hidden", hidden), ("layers", layers)):
            if isinstance(v, bool) or not isinstance(v, int) or v < 1:
                raise InputError(f"GaussianMLPPolicy {name}={v!r} must be an integer >= 1")
        self.config: dict[str, int] = {"obs_dim": obs_dim, "act_dim": act_dim, "hidden": hidden, "layers": layers}
        mods: list[nn.Module] = []
        d = obs_dim
        for _ in range(layers):
            mods += [nn.Linear(d, hidden), nn.Tanh()]
            d = hidden
        self.body = nn.Sequential(*mods)
        self.head = nn.Linear(d, 2 * act_dim)

    @property
    def obs_dim(self) -> int:
        """Length of the observation vector."""
        return self.config["obs_dim"]

    @property
    def act_dim(self) -> int:
        """Length of the action vector."""
        return self.config["act_dim"]

    def forward(self, obs: torch.Tensor) -> tuple[torch.Tensor, torch.Tensor]:
        """(mean, log_std), each (B, act_dim); log_std clamped to [-5, 2]."""
        out = self.head(self.body(obs))
        mean, log_std = out[..., : self.act_dim], out[..., self.act_dim:]
        return mean, torch.clamp(log_std, LOG_STD_MIN, LOG_STD_MAX)

    def nll(self, obs: torch.Tensor, act: torch.Tensor) -> torch.Tensor:
        """Mean over the batch of the Gaussian negative log-likelihood of ``act`` (summed over dims)."""
        mean, log_std = self(obs)
        z = (act - mean) * torch.exp(-log_std)
        return (0.5 * z.pow(2) + log_std + 0.5 * _LOG_2PI).sum(dim=-1).mean()

    def act_deterministic(self, obs: np.ndarray) -> np.ndarray:
        """The mean action clipped to [-1, 1]: (act_dim,) for one (D,) observation, (B, act_dim) for (B, D)."""
        x = np.asarray(obs, dtype=np.float32)
        if x.ndim not in (1, 2) or x.shape[-1] != self.obs_dim:
            raise InputError(f"observation of shape {x.shape} does not fit the policy; expected ({self.obs_dim},) "
                             f"or (B, {self.obs_dim})")
        with torch.no_grad():
            mean, _ = self(torch.from_numpy(x))
        return np.clip(mean.numpy().astype(np.float32), -1.0, 1.0)

    def save(self, path: str | os.PathLike[str]) -> None:
        """Write the weights and the config to ``path`` (parent folders are created)."""
        path = Path(path)
        path.parent.mkdir(parents=True, exist_ok=True)
        state = {k: v.detach().clone() for k, v in self.state_dict().items()}
        torch.save({"format": FORMAT, "config": dict(self.config), "state_dict": state}, path)

    @classmethod
    def load(cls, path: str | os.PathLike[str]) -> "GaussianMLPPolicy":
        """Read a policy written by :meth:`save`; a missing or invalid file raises :class:`InputError`."""
        path = Path(path)
        if not path.is_file():
            raise InputError(f"BC policy file {path} does not exist; train one first or fix the path")
        try:
            blob: Any = torch.load(path, map_location="cpu", weights_only=True)
        except Exception as e:  # noqa: BLE001 - any unreadable file is an input error
            msg = str(e).splitlines()[0] if str(e) else type(e).__name__
            raise InputError(f"BC policy file {path} cannot be read ({msg}); re-save it with GaussianMLPPolicy.save") from None
        if not isinstance(blob, dict) or blob.get("format") != FORMAT or not isinstance(blob.get("config"), dict) \
                or not isinstance(blob.get("state_dict"), dict):
            raise InputError(f"BC policy file {path} is not a {FORMAT} file; re-save it with GaussianMLPPolicy.save")
        try:
            policy = cls(**blob["config"])
            policy.load_state_dict(blob["state_dict"])
        except (TypeError, RuntimeError, InputError) as e:
            msg = str(e).splitlines()[0] if str(e) else type(e).__name__
            raise InputError(f"BC policy file {path} has inconsistent weights or config ({msg})") from None
        policy.eval()
        return policy
