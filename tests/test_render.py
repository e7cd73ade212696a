"""One episode drawn on the map (``shail_sumo.evaluation.render``), on the embedded synthetic scene."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from shail_sumo.errors import InputError
from shail_sumo.evaluation.drawing import ViewConfig, drawer_for
from shail_sumo.evaluation.render import Frame, record_episode, render, render_models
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


def _frames(n: int, x0: float, option: str | None = None) -> list[Frame]:
    others = np.array([[x0 + 8.0, 1000.0, 0.0, 5.0, 4.5, 1.8], [x0 - 9.0, 1003.0, 0.0, 5.0, 4.5, 1.8]])
    return [Frame(0.1 * i, (x0 + 0.5 * i, 1000.0, 0.0, 4.6, 1.9, 5.0), others + [0.5 * i, 0, 0, 0, 0, 0],
                  np.array([False, i > 3]), False, option, ("v8_t0.5",) if option else ()) for i in range(n)]


def test_strip_and_gif_panels_are_the_shared_drawing(tmp_path: Path) -> None:
    from PIL import Image

    episodes = {"Expert": _frames(12, 1000.0), "SHAIL": _frames(10, 1020.0, "v4_t0.5")}
    png, gif = render(episodes, SYNTHETIC_SCENARIO, tmp_path / "e.gif", strip_frames=3, gif_step_s=0.5,
                      size=(200, 160), view_m=50.0)
    with Image.open(gif) as im:
        assert im.size == (2 * 200, 160) and im.n_frames == 3  # t = 0, 0.5, 1.0 s; the models side by side
        first = np.array(im.convert("RGB"))
    drawer = drawer_for(SYNTHETIC_SCENARIO, ViewConfig((200, 160), 50.0))
    f = episodes["SHAIL"][0]
    panel = drawer.draw(f.ego[:5], f.others, f.reactive, ["SHAIL", "t 0.0 s   v 5.0 m/s", "option v4_t0.5",
                                                          "masked: v8_t0.5"], trail=np.array([f.ego[:2]]))
    # the GIF's panel is the drawing, to within its 256-colour palette's rounding
    assert np.abs(first[:, 200:].astype(int) - panel).max() <= 8
    with Image.open(png) as strip:
        assert strip.width == 2 * 200 and strip.height > 3 * 160
        rows = np.array(strip.convert("RGB"))[strip.height - 3 * 160:]
    assert np.array_equal(rows[:160, 201:], panel[:, 1:])  # below the legend: the first time's panels


@pytest.mark.integration
def test_render_writes_a_strip_and_a_gif(tmp_path: Path) -> None:
    from PIL import Image

    png, gif = render_models(SYNTHETIC_SCENARIO, 0, _first_ego(), ["expert", "idm"], [SHAIL_RUN],
                             tmp_path / "out" / "episode.gif")
    assert png.is_file() and gif.is_file()
    with Image.open(gif) as im:
        assert im.n_frames > 5 and im.size == (3 * 400, 400)  # three models' frames side by side
    with pytest.raises(InputError, match="use expert, idm or sumo"):
        render_models(SYNTHETIC_SCENARIO, 0, _first_ego(), ["gail"], [], tmp_path / "x.gif")
    with pytest.raises(InputError, match="at least one"):
        render({}, SYNTHETIC_SCENARIO, tmp_path / "y.gif")
