"""Expert demonstrations: (observation, action) pairs from replaying every recorded ego in the env.

Each routed ego of a recording is driven by its derived expert accelerations
(:func:`shail_sumo.sim.path.expert_accelerations`) through ``ShailSumoEnv`` with reactive traffic
*off* (pure replay: the demonstrations are the recorded behaviour in the recorded scene, as the
reference's expert data), from its first recorded frame until its path or the time limit ends.

Cached per recording as ``<scenario>/expert/NNN.<observation>.npz`` with arrays

* ``obs`` (N, D) float32 — the observation the expert acted on,
* ``act`` (N, 1) float32 — its normalised action (acceleration / 10 m/s^2),
* ``ego`` (N,) int64 — the track id of each pair, ``step`` (N,) int32 — step index in its episode,
* ``episode_start`` (E + 1,) int64 — pairs of episode e are ``episode_start[e]:episode_start[e + 1]``,
* ``episode_ego`` (E,) int64, ``collided`` (E,) bool,

plus a JSON string ``meta`` (scenario manifest hash, observation name, time limit, format version).
The same inputs give byte-identical arrays (the cache is checked against ``meta``).
"""

from __future__ import annotations

import hashlib
import json
import os
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from shail_sumo.errors import InputError

FORMAT = "shail-sumo-expert/1"


@dataclass(frozen=True, eq=False)
class ExpertData:
    """Demonstrations of one or more recordings (see the module docstring for the fields)."""

    obs: np.ndarray
    act: np.ndarray
    ego: np.ndarray
    step: np.ndarray
    episode_start: np.ndarray
    episode_ego: np.ndarray
    collided: np.ndarray
    recording: np.ndarray  # (N,) recording of each pair

    def __len__(self) -> int:
        return len(self.act)

    @staticmethod
    def concat(parts: "list[ExpertData]") -> "ExpertData":
        if not parts:
            raise InputError("no expert data to concatenate; give at least one recording")
        offs = np.cumsum([0] + [len(p) for p in parts[:-1]])
        starts = np.concatenate([p.episode_start[:-1] + o for p, o in zip(parts, offs)] + [[sum(len(p) for p in parts)]])
        return ExpertData(
            np.concatenate([p.obs for p in parts]), np.concatenate([p.act for p in parts]),
            np.concatenate([p.ego for p in parts]), np.concatenate([p.step for p in parts]),
            starts.astype(np.int64), np.concatenate([p.episode_ego for p in parts]),
            np.concatenate([p.collided for p in parts]), np.concatenate([p.recording for p in parts]),
        )

    def split_by_ego(self, egos: set[int]) -> tuple["ExpertData", "ExpertData"]:
        """(pairs of the given egos, the rest): a validation split by vehicle, not by step."""
        m = np.isin(self.ego, list(egos))
        return self._subset(m), self._subset(~m)

    def _subset(self, mask: np.ndarray) -> "ExpertData":
        keep_ep = [e for e in range(len(self.episode_ego)) if mask[self.episode_start[e]:self.episode_start[e + 1]].all()
                   and self.episode_start[e + 1] > self.episode_start[e]]
        lens = [int(self.episode_start[e + 1] - self.episode_start[e]) for e in keep_ep]
        starts = np.concatenate([[0], np.cumsum(lens)]).astype(np.int64)
        return ExpertData(self.obs[mask], self.act[mask], self.ego[mask], self.step[mask], starts,
                          self.episode_ego[keep_ep], self.collided[keep_ep], self.recording[mask])


def _meta(scenario: Path, recording: int, observation: str, time_limit_s: float) -> dict:
    manifest = (Path(scenario) / "manifest.json").read_bytes()
    return {"format": FORMAT, "manifest_sha256": hashlib.sha256(manifest).hexdigest(), "recording": recording,
            "observation": observation, "time_limit_s": time_limit_s}


def generate_expert_data(scenario: str | os.PathLike[str], recording: int, observation: str = "shail",
                         time_limit_s: float = 100.0, max_egos: int | None = None) -> ExpertData:
    """Replay every eligible ego of ``recording`` with its expert actions (needs its own process:
    it opens a SUMO session)."""
    from shail_sumo.envs.shail_env import ShailSumoEnv

    env = ShailSumoEnv(scenario, [recording], reactive=False, observation=observation, time_limit_s=time_limit_s)
    obs_l, act_l, ego_l, step_l, starts, eps, collided = [], [], [], [], [0], [], []
    try:
        rec = env.sim.data[recording]
        for ego in rec.egos(env.config.min_ego_frames)[:max_egos]:
            ego = int(ego)
            obs, _ = env.reset(options={"ego": ego, "recording": recording})
            acc, _ = rec.expert_for(ego)
            k, done, hit = 0, False, False
            while not done:
                a = float(acc[k]) / 10.0 if k < len(acc) else 0.0
                obs_l.append(obs)
                act_l.append(a)
                ego_l.append(ego)
                step_l.append(k)
                obs, _, te, tr, info = env.step(np.array([a], np.float32))
                hit = hit or bool(info["ego_collision"])
                k += 1
                done = te or tr
            starts.append(len(act_l))
            eps.append(ego)
            collided.append(hit)
    finally:
        env.close()
    n = len(act_l)
    return ExpertData(np.asarray(obs_l, np.float32).reshape(n, -1), np.asarray(act_l, np.float32).reshape(n, 1),
                      np.asarray(ego_l, np.int64), np.asarray(step_l, np.int32), np.asarray(starts, np.int64),
                      np.asarray(eps, np.int64), np.asarray(collided, bool), np.full(n, recording, np.int64))


def expert_data(scenario: str | os.PathLike[str], recording: int, observation: str = "shail",
                time_limit_s: float = 100.0, refresh: bool = False) -> ExpertData:
    """Cached :func:`generate_expert_data` (``<scenario>/expert/NNN.<observation>.npz``)."""
    scenario = Path(scenario)
    path = scenario / "expert" / f"{recording:03d}.{observation}.npz"
    meta = _meta(scenario, recording, observation, time_limit_s)
    if path.is_file() and not refresh:
        with np.load(path) as z:
            if json.loads(str(z["meta"])) == meta:
                return ExpertData(z["obs"], z["act"], z["ego"], z["step"], z["episode_start"], z["episode_ego"],
                                  z["collided"], np.full(len(z["act"]), recording, np.int64))
    data = generate_expert_data(scenario, recording, observation, time_limit_s)
    path.parent.mkdir(parents=True, exist_ok=True)
    tmp = path.with_name(f"{path.stem}.{os.getpid()}.tmp.npz")  # its own: evaluations run side by side
    np.savez(tmp, obs=data.obs, act=data.act, ego=data.ego, step=data.step, episode_start=data.episode_start,
             episode_ego=data.episode_ego, collided=data.collided, meta=np.array(json.dumps(meta, sort_keys=True)))
    tmp.replace(path)
    return data


def training_expert_data(scenarios: "list[str] | tuple[str, ...]", recordings) -> ExpertData:
    """The demonstrations a run learns from: ``recordings`` of every scene in ``scenarios``, in order."""
    return ExpertData.concat([expert_data(sc, r) for sc in scenarios for r in recordings])
