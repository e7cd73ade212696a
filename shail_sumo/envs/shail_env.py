"""``ShailSumo-v0``: the ego of an INTERACTION recording in a SUMO co-simulation, as a Gymnasium env.

Action: ``Box([-1], [1])``, scaled to +-10 m/s^2 of longitudinal acceleration along the ego's
recorded path. Observation: a registered feature layout (default ``"shail"``, see
:mod:`shail_sumo.features.observations`). Terminated when the ego reaches the end of its recorded
path (success) or collides; truncated at ``time_limit_s`` or when the recording runs out.

Reward (named parts in ``info["reward_parts"]``, as HighwayEnv does; imitation learners replace it):
``progress`` = metres advanced / 10, ``collision`` = -1 on the step the ego collides.

Rendering (``render_mode``, :class:`RenderConfig`): ``"rgb_array"``: ``render()`` returns a
top-down frame (:mod:`shail_sumo.evaluation.drawing`: ``render_size`` pixels, ``render_view_m``
metres across, centred on the ego; the overlay shows time, speed, and what the options env executes).
``"human"``: the episode is shown while it runs, in ``sumo-gui`` (which tracks the ego; the GUI
waits ``gui_delay_ms`` per step) or in a matplotlib window of those frames at ``render_fps``;
``human_backend="auto"`` takes sumo-gui where a display is set and the binary exists, else matplotlib.
"""

from __future__ import annotations

import math
import time
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Sequence

import gymnasium as gym
import numpy as np

from shail_sumo.errors import ConfigError, InputError, ShailSumoError
from shail_sumo.evaluation.drawing import SceneDrawer, ViewConfig, drawer_for
from shail_sumo.features.observations import get_observation, shail_observation_fast
from shail_sumo.sim.cosim import TRAFFIC_MODES, CoSimConfig, CoSimulation, StepResult
from shail_sumo.sim.path import A_MAX, DT
from shail_sumo.sim.session import GuiConfig, display_available

RENDER_MODES = ("rgb_array", "human")
HUMAN_BACKENDS = ("auto", "sumo-gui", "matplotlib")
GUI_VIEW = "View #0"  # sumo-gui's first view


@dataclass(frozen=True)
class EnvConfig:
    """Episode-level settings."""

    time_limit_s: float = 100.0
    min_ego_frames: int = 10
    observation: str = "shail"

    def __post_init__(self) -> None:
        if self.time_limit_s <= 0:
            raise ConfigError(f"time_limit_s={self.time_limit_s} must be > 0 seconds")
        if self.min_ego_frames < 2:
            raise ConfigError(f"min_ego_frames={self.min_ego_frames} must be >= 2")


@dataclass(frozen=True)
class RenderConfig:
    """How the env renders (see the module docstring); ``mode`` None: not at all."""

    mode: str | None = None
    size: tuple[int, int] = (600, 600)
    view_m: float = 80.0
    human_backend: str = "auto"
    gui_delay_ms: int = 100

    def __post_init__(self) -> None:
        if self.mode is not None and self.mode not in RENDER_MODES:
            raise ConfigError(f"render_mode={self.mode!r}: use one of {', '.join(RENDER_MODES)} or None")
        if self.human_backend not in HUMAN_BACKENDS:
            raise ConfigError(f"human_backend={self.human_backend!r}: use one of {', '.join(HUMAN_BACKENDS)}")
        GuiConfig(self.gui_delay_ms)  # checks the delay
        view = ViewConfig(self.size, self.view_m)  # checks size and view
        object.__setattr__(self, "size", view.size)
        object.__setattr__(self, "view_m", view.view_m)

    def view(self) -> ViewConfig:
        """The frames' :class:`~shail_sumo.evaluation.drawing.ViewConfig`."""
        return ViewConfig(self.size, self.view_m)

    def backend(self) -> str | None:
        """The human window: ``"sumo-gui"`` or ``"matplotlib"`` (``"auto"`` resolved); None unless human."""
        if self.mode != "human":
            return None
        if self.human_backend != "auto":
            return self.human_backend
        return "sumo-gui" if display_available() and _has_sumo_gui() else "matplotlib"


def _has_sumo_gui() -> bool:
    from shail_sumo.sumo_home import sumo_binary

    try:
        sumo_binary("sumo-gui")
    except ShailSumoError:
        return False
    return True


class ShailSumoEnv(gym.Env):
    """See the module docstring. One instance per process (libsumo); use SubprocVecEnv to scale."""

    metadata = {"render_modes": list(RENDER_MODES), "render_fps": int(round(1.0 / DT))}

    def __init__(self, scenario: str | Path, recordings: Sequence[int] = (0,), reactive: bool = True,
                 observation: str = "shail", time_limit_s: float = 100.0, egos: Sequence[int] | None = None,
                 min_ego_frames: int = 10, cosim: CoSimConfig | None = None, ego_driver: str = "path",
                 render_mode: str | None = None, render_size: tuple[int, int] = (600, 600),
                 render_view_m: float = 80.0, human_backend: str = "auto", gui_delay_ms: int = 100,
                 traffic: str | None = None) -> None:
        super().__init__()
        self.config = EnvConfig(time_limit_s, min_ego_frames, observation)
        self.obs_spec = get_observation(observation)
        if traffic is not None and traffic not in TRAFFIC_MODES:
            raise ConfigError(f"traffic={traffic!r}: use one of {', '.join(TRAFFIC_MODES)}")
        if traffic is None:  # reactive=... (and a cosim's sumo_traffic) say it
            traffic = "sumo" if cosim is not None and cosim.sumo_traffic else ("reactive" if reactive else "replay")
        cfg = CoSimConfig(**{**(cosim.__dict__ if cosim is not None else {}), **TRAFFIC_MODES[traffic],
                             "ego_driver": ego_driver})
        self.sim = CoSimulation(scenario, recordings, cfg)
        # the default layout comes with each step, computed in the simulation's scene kernel
        self.sim.shail_observation = self.obs_spec.fn is shail_observation_fast
        self.action_space = gym.spaces.Box(-1.0, 1.0, shape=(1,), dtype=np.float32)
        self.observation_space = gym.spaces.Box(np.asarray(self.obs_spec.low, np.float32),
                                                np.asarray(self.obs_spec.high, np.float32), dtype=np.float32)
        pairs = []
        for r in self.sim.recordings:
            allowed = self.sim.data[r].egos(min_ego_frames)
            if egos is not None:
                allowed = np.array([e for e in allowed if int(e) in set(int(x) for x in egos)], dtype=np.int64)
            pairs.extend((r, int(e)) for e in allowed)
        if not pairs:
            raise InputError(f"no eligible ego in recordings {self.sim.recordings} of {scenario}; "
                             "relax egos/min_ego_frames or convert more tracks")
        self.ego_choices = pairs
        self._last: StepResult | None = None
        self._steps = 0
        self._max_steps = int(round(time_limit_s / DT))
        self._note: tuple[str, ...] = ()
        self._path_xy: np.ndarray | None = None
        self._window: Any = None  # the matplotlib (figure, image) of human mode
        self._shown_at = 0.0
        self.configure_render(render_mode, render_size, render_view_m, human_backend, gui_delay_ms)

    @property
    def scenario_dir(self) -> str:
        """The converted scenario this env simulates."""
        return str(self.sim.scenario)

    @property
    def traffic(self) -> str:
        """What the other vehicles do: ``"replay"``, ``"reactive"`` or ``"sumo"``."""
        return self.sim.config.traffic

    # ------------------------------------------------------------------------------------------
    def reset(self, *, seed: int | None = None, options: dict[str, Any] | None = None):
        super().reset(seed=seed)
        options = options or {}
        if "ego" in options:
            ego = int(options["ego"])
            rec = int(options.get("recording", self.sim.recordings[0]))
            if rec not in self.sim.data:
                raise InputError(f"recording {rec:03d} is not loaded; choose one of {self.sim.recordings}")
            if ego not in self.sim.data[rec].vehicles:
                self.sim.data[rec].index_of(ego)  # raises for an unknown track
                raise InputError(f"ego {ego} of recording {rec:03d} has no route; choose a matched track")
        else:
            rec, ego = self.ego_choices[int(self.np_random.integers(len(self.ego_choices)))]
        self.recording, self.ego = rec, ego
        res = self.sim.reset(rec, ego, options.get("start_frame"))
        self._last = res
        self._steps = 0
        self._s0 = self.sim.ego_s
        self._note = ()
        self._path_xy = None
        if self.render_mode == "human":
            if self._backend == "sumo-gui":
                self._track_in_gui()
            else:
                self._show()
        return self._observation(res), self._info(res, 0.0, {"progress": 0.0, "collision": 0.0})

    def step(self, action):
        if self._last is None:
            raise InputError("step() called before reset(); call env.reset() first")
        if type(action) is np.ndarray and action.shape == (1,):  # what SB3 and the benchmarks pass
            a = float(action[0])
        else:
            a = float(np.asarray(action, dtype=np.float64).reshape(-1)[0])
        if not math.isfinite(a):
            raise InputError(f"action {action!r} is not finite; give a number in [-1, 1]")
        s_before = self.sim.ego_s
        res = self.sim.step(A_MAX * min(max(a, -1.0), 1.0))
        self._steps += 1
        self._last = res
        collided = res.collision.ego_collided
        parts = {"progress": (self.sim.ego_s - s_before) / 10.0, "collision": -1.0 if collided else 0.0}
        reward = parts["progress"] + parts["collision"]
        terminated = bool(collided or res.reached_end)
        truncated = bool(not terminated and (self._steps >= self._max_steps
                                             or self.sim.frame + 1 >= self.sim.rec.frame_end))
        if self.render_mode == "human" and self._backend == "matplotlib":
            self._show()
        return self._observation(res), float(reward), terminated, truncated, self._info(res, reward, parts)

    def _observation(self, res: StepResult) -> np.ndarray:
        obs = res.observation
        return self.obs_spec.fn(res.snapshot) if obs is None else obs

    def _info(self, res: StepResult, reward: float, parts: dict[str, float]) -> dict[str, Any]:
        snap = res.snapshot
        x, y = snap.ego_xy.tolist()
        collision = res.collision
        info = {  # one dict display, with the usual step's CollisionReport().as_info() spelled out
            "recording": self.recording, "ego": self.ego, "t": snap.t, "x": x, "y": y,
            "heading": snap.ego_heading, "speed": snap.ego_speed, "accel": snap.ego_accel, "s": self.sim.ego_s,
            "path_length": self.sim.ego_path.length, "success": bool(res.reached_end and not collision.ego_collided),
            "handovers": res.handovers, "handovers_total": self.sim.handover_total,
            "reactive_ids": res.reactive_ids, "reward_parts": parts,
            "induced_collision": bool(res.induced_pairs), "induced_pairs": [list(p) for p in res.induced_pairs],
            "collision": False, "ego_collision": False, "ego_at_fault": False, "collision_ids": [],
            "at_fault_ids": [], "not_at_fault_ids": [], "other_collision_pairs": 0,
        }
        if collision.ego_collided or collision.other_pairs:
            info.update(collision.as_info())
        return info

    def prediction_scene(self):
        """The safety layer's view of the last step (:meth:`CoSimulation.prediction_scene`)."""
        return self.sim.prediction_scene()

    # ------------------------------------------------------------------------------------------
    def configure_render(self, render_mode: str | None = None, render_size: tuple[int, int] = (600, 600),
                         render_view_m: float = 80.0, human_backend: str = "auto", gui_delay_ms: int = 100) -> None:
        """Set how the env renders (the constructor's render arguments). sumo-gui or not is fixed
        while the simulation runs: change it before the first reset, or after close()."""
        cfg = RenderConfig(render_mode, render_size, render_view_m, human_backend, gui_delay_ms)
        backend = cfg.backend()
        gui = GuiConfig(cfg.gui_delay_ms) if backend == "sumo-gui" else None
        session = self.sim.session
        if session is not None and session.is_open and gui != self.sim.gui:
            raise InputError(f"render_mode={render_mode!r} with human_backend={human_backend!r} changes whether SUMO "
                             "runs in sumo-gui, which cannot change while the simulation runs; call "
                             "configure_render() before reset(), or close() the env first")
        self.sim.gui = gui
        self.render_config = cfg
        self.render_mode = cfg.mode
        self._backend = backend
        self._drawer: SceneDrawer | None = None

    def set_render_note(self, lines: Sequence[str] = ()) -> None:
        """Lines the frame's overlay shows below time and speed until the next reset (the options
        env: the option executing)."""
        self._note = tuple(str(s) for s in lines)

    @property
    def render_note(self) -> tuple[str, ...]:
        return self._note

    def render(self) -> np.ndarray | None:
        """``"rgb_array"``: the frame of the last step, uint8 (height, width, 3). ``"human"``: the
        window is updated with every step already, so this returns None, as with no render mode."""
        if self.render_mode is None:
            gym.logger.warn("render() without a render mode returns nothing; make the env with "
                            "render_mode='rgb_array' or 'human'")
            return None
        if self.render_mode == "human":
            return None
        return self.frame()

    def frame(self) -> np.ndarray:
        """The top-down frame of the last reset or step (any render mode)."""
        if self._last is None:
            raise InputError("render() called before reset(); call env.reset() first")
        if self._drawer is None:
            self._drawer = drawer_for(self.sim.scenario, self.render_config.view())
        if self._path_xy is None:
            p = self.sim.ego_path
            self._path_xy = np.column_stack([p.x, p.y])
        snap = self._last.snapshot
        lines = (f"t {snap.t:.1f} s   v {snap.ego_speed:.1f} m/s", f"recording {self.recording:03d}  ego {self.ego}",
                 *self._note)
        x, y = snap.ego_xy.tolist()
        return self._drawer.draw((x, y, snap.ego_heading, snap.ego_length, snap.ego_width), snap.table,
                                 snap.reactive, lines, path=self._path_xy,
                                 collided=bool(self._last.collision.ego_collided))

    def _track_in_gui(self) -> None:
        """sumo-gui's view: ``render_view_m`` metres around the ego, following it."""
        x, y = self._last.snapshot.ego_xy.tolist()
        half = 0.5 * self.render_config.view_m
        gui = self.sim.t.gui
        gui.setBoundary(GUI_VIEW, x - half, y - half, x + half, y + half)
        gui.trackVehicle(GUI_VIEW, str(self.sim.ego_id))

    def _show(self) -> None:
        """Human mode, matplotlib: the frame in the window, at ``render_fps`` at most."""
        import matplotlib
        import matplotlib.pyplot as plt
        from matplotlib.backends import BackendFilter, backend_registry

        frame = self.frame()
        if self._window is None or not plt.fignum_exists(self._window[0].number):
            h, w = frame.shape[:2]
            fig = plt.figure(figsize=(w / 100.0, h / 100.0), dpi=100)
            ax = fig.add_axes((0.0, 0.0, 1.0, 1.0))
            ax.set_axis_off()
            self._window = (fig, ax.imshow(frame, interpolation="nearest"))
        fig, im = self._window
        im.set_data(frame)
        if matplotlib.get_backend().lower() in backend_registry.list_builtin(BackendFilter.INTERACTIVE):
            wait = 1.0 / self.metadata["render_fps"] - (time.perf_counter() - self._shown_at)
            plt.pause(max(wait, 1e-3))
        else:  # no window to show (Agg): the figure is drawn all the same
            fig.canvas.draw()
        self._shown_at = time.perf_counter()

    def close(self) -> None:
        if self._window is not None:
            import matplotlib.pyplot as plt

            plt.close(self._window[0])
            self._window = None
        self.sim.close()
        super().close()
