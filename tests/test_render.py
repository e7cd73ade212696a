"""One episode drawn on the map (``shail_sumo.evaluation.render``), on the embedded synthetic scene."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from shail_sumo.errors import InputError
from shail_sumo.evaluation.render import record_episode, render, render_models
from shail_sumo.paths import SYNTHETIC_SCENARIO

SHAIL_RUN = Path(__file__).resolve().parents[1] / "docs" / "runs" / "shail_smooth_A_1"


def _first_ego() -> int:
    import numpy as np

    data = np.load(SYNTHETIC_SCENARIO / "recordings" / "000.tracks.npz")
    return int(data["track_id"][0])


def test_an_expert_episode_is_recorded_step_by_step() -> None:
    ego = _first_ego()
    frames = record_episode(SYNTHETIC_SCENARIO, 0, ego, "expert", time_limit_s=8.0)
    t = np.array([f.t for f in frames])
    assert len(frames) > 10 and np.allclose(np.diff(t), 0.1, atol=1e-6)
    assert t[-1] - t[0] <= 8.0 + 1e-6
    assert all(f.option is None and f.masked == () for f in frames)
    data = np.load(SYNTHETIC_SCENARIO / "recordings" / "000.tracks.npz")
    k = int(np.flatnonzero(data["track_id"] == ego)[0])
    x0 = data["x"][data["offsets"][k]]
    assert abs(frames[0].ego[0] - x0) < 0.5  # the episode starts where the recording has the ego


def test_options_episodes_carry_the_executed_and_masked_options() -> None:
    frames = record_episode(SYNTHETIC_SCENARIO, 0, _first_ego(), "shail", SHAIL_RUN, time_limit_s=8.0)
    assert all(f.option is not None for f in frames[1:])
    assert {f.option.split(" ")[0] for f in frames[1:]} <= {f"v{v}_t0.5" for v in (0, 1, 2, 4, 6, 8, 10)}
    assert all("HardBrake" not in m for f in frames for m in f.masked)  # HardBrake is never masked


def test_render_writes_a_strip_and_a_gif(tmp_path: Path) -> None:
    from PIL import Image

    png, gif = render_models(SYNTHETIC_SCENARIO, 0, _first_ego(), ["expert", "idm"], [SHAIL_RUN],
                             tmp_path / "out" / "episode.gif")
    assert png.is_file() and gif.is_file()
    with Image.open(gif) as im:
        assert im.n_frames > 5
    with pytest.raises(InputError, match="use expert, idm or sumo"):
        render_models(SYNTHETIC_SCENARIO, 0, _first_ego(), ["gail"], [], tmp_path / "x.gif")
    with pytest.raises(InputError, match="at least one"):
        render({}, SYNTHETIC_SCENARIO, tmp_path / "y.gif")
