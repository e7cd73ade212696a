"""Rendering of ``ShailSumo-v0`` (rgb_array frames, the human window, video) and its sumo-gui
session, on the embedded synthetic scene."""

from __future__ import annotations

import shutil
import subprocess
import time
import warnings
from pathlib import Path
from typing import Iterator

import gymnasium as gym
import matplotlib
import numpy as np
import pytest

import shail_sumo  # noqa: F401 - registers ShailSumo-v0
from shail_sumo.envs.options_env import ShailOptionsEnv
from shail_sumo.envs.shail_env import RenderConfig, ShailSumoEnv
from shail_sumo.errors import ConfigError, InputError
from shail_sumo.evaluation.drawing import EGO, OTHER, REACTIVE, ViewConfig, drawer_for
from shail_sumo.features.options import OptionSet
from shail_sumo.paths import SYNTHETIC_SCENARIO
from shail_sumo.sim.session import GuiConfig, SimulationError, SumoSession

matplotlib.use("Agg")  # the human window's figure is drawn without a display

SCN = SYNTHETIC_SCENARIO


def _colour_mask(frame: np.ndarray, colour: tuple[int, int, int]) -> np.ndarray:
    return np.all(frame == np.array(colour, np.uint8), axis=2)


def _render_warnings(env: gym.Env) -> list[str]:
    """check_env on ``env``; the warnings it gives about rendering (an env made without gym.make
    has no spec, so check_env cannot make it again in the other render modes: that one is expected)."""
    from gymnasium.utils.env_checker import check_env

    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        check_env(env)
    return [str(w.message) for w in caught
            if "render" in str(w.message).lower() and "alternative render modes" not in str(w.message)]


def test_env_checker_passes_with_rgb_array_frames() -> None:
    env = ShailSumoEnv(SCN, [0], render_mode="rgb_array", time_limit_s=3.0, render_size=(160, 120))
    try:
        assert _render_warnings(env) == []
        env.reset(seed=1)
        frame = env.render()
        assert frame.shape == (120, 160, 3) and frame.dtype == np.uint8
    finally:
        env.close()


def test_env_checker_passes_in_human_mode_with_the_matplotlib_window() -> None:
    import matplotlib.pyplot as plt

    before = set(plt.get_fignums())  # figures other tests of the run left open are not the env's
    env = ShailSumoEnv(SCN, [0], render_mode="human", human_backend="matplotlib", time_limit_s=3.0,
                       render_size=(160, 120))
    try:
        assert _render_warnings(env) == []
        env.reset(seed=2)
        env.step(np.array([0.2], np.float32))
        (num,) = set(plt.get_fignums()) - before
        image = plt.figure(num).axes[0].images[0].get_array()
        assert np.array_equal(np.asarray(image), env.frame())  # the window shows the last step's frame
        assert env.render() is None
    finally:
        env.close()
    assert set(plt.get_fignums()) == before


@pytest.mark.integration
def test_made_env_renders_ego_centred_frames_of_the_asked_size() -> None:
    env = gym.make("ShailSumo-v0", scenario=str(SCN), recordings=[0], render_mode="rgb_array", time_limit_s=5.0,
                   render_size=(320, 240), render_view_m=60.0)
    try:
        env.reset(seed=0)
        for _ in range(15):
            env.step(np.array([0.5], np.float32))
            frame = env.render()
            assert frame.shape == (240, 320, 3) and frame.dtype == np.uint8
            assert tuple(frame[120, 160]) == EGO  # the view follows the ego
        first, last = env.unwrapped.frame(), None
        for _ in range(10):
            env.step(np.array([1.0], np.float32))
        last = env.render()
        assert not np.array_equal(first, last)
    finally:
        env.close()
    plain = ShailSumoEnv(SCN, [0], time_limit_s=2.0)
    try:
        plain.reset(seed=0)
        with pytest.warns(UserWarning, match="without a render mode"):
            assert plain.render() is None
    finally:
        plain.close()


def test_handed_over_cars_are_drawn_in_the_reactive_colour() -> None:
    env = ShailSumoEnv(SCN, [0], render_mode="rgb_array", time_limit_s=10.0, render_view_m=120.0)
    try:
        env.reset(seed=0)
        for _ in range(60):
            *_, info = env.step(np.array([0.3], np.float32))
            if info["reactive_ids"]:
                break
        assert info["reactive_ids"], "no handover within 6 s; the test needs a reactive car"
        frame = env.render()
        assert _colour_mask(frame, REACTIVE).sum() > 20
        snap = env.sim.last.snapshot
        drawer = drawer_for(SCN, env.render_config.view())
        ego = (*snap.ego_xy.tolist(), snap.ego_heading, snap.ego_length, snap.ego_width)
        replayed = drawer.draw(ego, snap.table, np.zeros(snap.n, bool))  # the same cars, none handed over
        assert _colour_mask(replayed, REACTIVE).sum() == 0
        assert _colour_mask(replayed, OTHER).sum() > _colour_mask(frame, OTHER).sum()
    finally:
        env.close()


def test_options_env_frames_name_the_executing_option() -> None:
    options = OptionSet()
    names = [n.split(" ")[0] for n in options.names()]
    env = ShailOptionsEnv(ShailSumoEnv(SCN, [0], render_mode="rgb_array", time_limit_s=10.0,
                                       render_size=(300, 300)), options)
    try:
        assert env.render_mode == "rgb_array"
        env.reset(seed=0)
        env.step(3)
        assert env.unwrapped.render_note == (f"option {names[3]}",)
        frame = env.render()
        assert frame.shape == (300, 300, 3) and tuple(frame[150, 150]) == EGO
        env.step(5)
        assert env.unwrapped.render_note == (f"option {names[5]}",)
        now = env.render()
        env.unwrapped.set_render_note([f"option {names[3]}"])  # the same scene with the other option
        other = env.render()
        changed = np.any(now != other, axis=2)
        bottom = drawer_for(SCN, ViewConfig((300, 300))).text_box(["time", "ego", "option"])[3]
        assert changed.any() and not changed[bottom + 1:].any()  # only the overlay's lines differ
    finally:
        env.close()


def test_record_video_writes_an_mp4(tmp_path: Path) -> None:
    from gymnasium.wrappers import RecordVideo

    env = RecordVideo(ShailSumoEnv(SCN, [0], render_mode="rgb_array", time_limit_s=2.0, render_size=(320, 240)),
                      str(tmp_path / "video"), episode_trigger=lambda e: True, disable_logger=True)
    try:
        env.reset(seed=0)
        done = False
        while not done:
            *_, te, tr, _ = env.step(np.array([0.3], np.float32))
            done = te or tr
    finally:
        env.close()
    (video,) = (tmp_path / "video").glob("*.mp4")
    assert video.stat().st_size > 2000


def test_the_sumo_gui_command_line() -> None:
    net = SCN / "SYN_Roundabout.net.xml"
    args = SumoSession(net, [Path("v.add.xml")], gui=GuiConfig(delay_ms=40)).args()
    assert Path(args[0]).name == "sumo-gui" and Path(args[0]).is_file()
    assert args[args.index("-n") + 1] == str(net) and args[args.index("-a") + 1] == "v.add.xml"
    assert "--start" in args and "--quit-on-end" in args and args[args.index("--delay") + 1] == "40"
    plain = SumoSession(net).args()
    assert Path(plain[0]).name == "sumo" and "--start" not in plain and "--delay" not in plain
    with pytest.raises(ConfigError, match="delay_ms=-1"):
        GuiConfig(delay_ms=-1)


def test_human_backend_auto_takes_sumo_gui_only_with_a_display(monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.delenv("DISPLAY", raising=False)
    monkeypatch.delenv("WAYLAND_DISPLAY", raising=False)
    assert RenderConfig("human").backend() == "matplotlib"
    monkeypatch.setenv("DISPLAY", ":0")
    assert RenderConfig("human").backend() == "sumo-gui"
    assert RenderConfig("human", human_backend="matplotlib").backend() == "matplotlib"
    assert RenderConfig("rgb_array").backend() is None


@pytest.mark.integration
def test_sumo_gui_that_cannot_start_is_a_simulation_error(monkeypatch: pytest.MonkeyPatch) -> None:
    env = ShailSumoEnv(SCN, [0], render_mode="human", human_backend="sumo-gui", gui_delay_ms=0, time_limit_s=2.0)
    try:
        assert env.sim.gui == GuiConfig(0)
        monkeypatch.delenv("DISPLAY", raising=False)
        monkeypatch.delenv("WAYLAND_DISPLAY", raising=False)
        with pytest.raises(SimulationError, match="DISPLAY is not set"):
            env.reset(seed=0)
        monkeypatch.setenv("DISPLAY", ":97")  # no X server there
        with pytest.raises(SimulationError, match="sumo-gui did not start"):
            env.reset(seed=0)
        env.configure_render("rgb_array")  # libsumo again: nothing of the failed GUI is left running
        env.reset(seed=0)
        assert env.render().shape == (600, 600, 3)
        with pytest.raises(InputError, match="cannot change while the simulation runs"):
            env.configure_render("human", human_backend="sumo-gui")
    finally:
        env.close()


@pytest.fixture
def virtual_display(monkeypatch: pytest.MonkeyPatch) -> Iterator[str]:
    """An Xvfb display for sumo-gui (the test is skipped where Xvfb is not installed)."""
    if shutil.which("Xvfb") is None:
        pytest.skip("Xvfb is not installed (apt-get install xvfb)")
    for n in range(90, 130):
        if not Path(f"/tmp/.X11-unix/X{n}").exists() and not Path(f"/tmp/.X{n}-lock").exists():
            break
    proc = subprocess.Popen(["Xvfb", f":{n}", "-screen", "0", "1024x768x24", "-nolisten", "tcp"],
                            stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    try:
        for _ in range(100):
            if Path(f"/tmp/.X11-unix/X{n}").exists():
                break
            time.sleep(0.05)
        monkeypatch.setenv("DISPLAY", f":{n}")
        yield f":{n}"
    finally:
        proc.terminate()
        proc.wait(timeout=10)


def test_human_mode_runs_the_episode_in_sumo_gui_tracking_the_ego(virtual_display: str, tmp_path: Path) -> None:
    env = ShailSumoEnv(SCN, [0], render_mode="human", gui_delay_ms=0, time_limit_s=2.0)
    try:
        assert env.sim.gui == GuiConfig(0)  # auto: a display is set and sumo-gui is installed
        env.reset(seed=0)
        gui = env.sim.t.gui
        assert env.sim.t.__name__ == "traci" and gui.getTrackedVehicle("View #0") == str(env.ego)
        shot = tmp_path / "view.png"
        gui.screenshot("View #0", str(shot))
        done = False
        while not done:
            *_, te, tr, info = env.step(np.array([0.3], np.float32))
            done = te or tr
        assert tr and info["t"] > 0 and env.render() is None
        env.reset(seed=1)
        assert gui.getTrackedVehicle("View #0") == str(env.ego)
    finally:
        env.close()
    assert shot.stat().st_size > 1000


def test_bad_render_settings_are_config_errors() -> None:
    with pytest.raises(ConfigError, match="render_mode='video'"):
        RenderConfig("video")
    with pytest.raises(ConfigError, match=r"render size \(10, 10\)"):
        RenderConfig("rgb_array", size=(10, 10))
    with pytest.raises(ConfigError, match="human_backend='tk'"):
        RenderConfig("human", human_backend="tk")
    with pytest.raises(ConfigError, match="render view 0"):
        ViewConfig(view_m=0)
    env = ShailSumoEnv(SCN, [0], render_mode="rgb_array", time_limit_s=2.0)
    try:
        with pytest.raises(InputError, match="before reset"):
            env.render()
    finally:
        env.close()
