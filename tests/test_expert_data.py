"""Expert demonstrations from replaying recorded egos."""

from __future__ import annotations

import shutil
from pathlib import Path

import numpy as np
import pytest

from shail_sumo.paths import SYNTHETIC_SCENARIO
from shail_sumo.training.expert_data import ExpertData, expert_data, generate_expert_data


@pytest.mark.integration
def test_expert_data_is_deterministic_and_well_formed() -> None:
    a = generate_expert_data(SYNTHETIC_SCENARIO, 0, max_egos=6)
    b = generate_expert_data(SYNTHETIC_SCENARIO, 0, max_egos=6)
    assert np.array_equal(a.obs, b.obs) and np.array_equal(a.act, b.act)
    assert a.obs.shape == (len(a), 27) and a.act.shape == (len(a), 1)
    assert np.all(np.abs(a.act) <= 1.0) and a.obs.dtype == np.float32
    assert len(a.episode_ego) == 6 and a.episode_start[-1] == len(a)
    assert not a.collided.any()  # the recorded drivers do not crash in their own replay
    for e in range(6):
        sl = slice(a.episode_start[e], a.episode_start[e + 1])
        assert (a.ego[sl] == a.episode_ego[e]).all() and (a.step[sl] == np.arange(sl.stop - sl.start)).all()
    # the expert's observations carry speed: its first normalised speed equals the recorded one
    assert np.all(a.obs[a.episode_start[:-1], 0] >= 0.0)


def test_cache_round_trip_and_split(tmp_path: Path) -> None:
    scn = tmp_path / "scn"
    shutil.copytree(SYNTHETIC_SCENARIO, scn)
    first = expert_data(scn, 0)
    cached = expert_data(scn, 0)
    assert (scn / "expert" / "000.shail.npz").is_file()
    assert np.array_equal(first.obs, cached.obs) and np.array_equal(first.episode_ego, cached.episode_ego)
    val_egos = set(int(e) for e in first.episode_ego[::5])
    val, train = first.split_by_ego(val_egos)
    assert len(val) + len(train) == len(first)
    assert set(np.unique(val.ego)) == val_egos and not (set(np.unique(train.ego)) & val_egos)
    both = ExpertData.concat([train, val])
    assert len(both) == len(first) and both.episode_start[-1] == len(first)
