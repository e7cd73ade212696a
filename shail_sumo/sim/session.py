"""The single place that starts and closes SUMO (libsumo: one simulation per process).

Vector environments must therefore be subprocesses (SB3 ``SubprocVecEnv``); a second session in the
same process is refused with a clear error.

With a :class:`GuiConfig` the session runs ``sumo-gui`` instead, driven over a TraCI socket by the
``traci`` package, which speaks libsumo's API: the simulation is the same, and the GUI shows it
(started at once, ``--delay`` ms per step, closed with the session). libsumo has no GUI.
"""

from __future__ import annotations

import os
from dataclasses import dataclass
from pathlib import Path
from typing import Sequence

from shail_sumo.errors import ConfigError, ShailSumoError
from shail_sumo.sumo_home import sumo_binary

STEP_LENGTH = 0.1
#: seconds the session waits for sumo-gui to open its TraCI port (it loads the network first)
GUI_CONNECT_S = 30

_ACTIVE: "SumoSession | None" = None


class SimulationError(ShailSumoError):
    """SUMO could not be started or failed during a step."""


@dataclass(frozen=True)
class GuiConfig:
    """The session in ``sumo-gui``: ``delay_ms`` milliseconds of the GUI's delay per simulation step."""

    delay_ms: int = 100

    def __post_init__(self) -> None:
        if not isinstance(self.delay_ms, int) or isinstance(self.delay_ms, bool) or self.delay_ms < 0:
            raise ConfigError(f"gui delay_ms={self.delay_ms!r}: give a whole number of milliseconds >= 0, e.g. 100")


def display_available() -> bool:
    """Whether this process has a display a GUI can open (``DISPLAY`` or ``WAYLAND_DISPLAY`` set)."""
    return bool(os.environ.get("DISPLAY") or os.environ.get("WAYLAND_DISPLAY"))


class SumoSession:
    """A libsumo simulation: ``with SumoSession(net, additional) as s: s.step()``; with ``gui`` a
    ``sumo-gui`` one over TraCI (:class:`GuiConfig`).

    Teleports are off, collisions are left to our own geometry (SUMO's collision check only warns),
    step length 0.1 s. ``close()`` may be called any number of times.
    """

    def __init__(self, net_file: Path, additional: Sequence[Path] = (), begin: float = 0.0,
                 extra_args: Sequence[str] = (), gui: GuiConfig | None = None) -> None:
        self.net_file = Path(net_file)
        self.additional = [Path(a) for a in additional]
        self.begin = begin
        self.extra_args = list(extra_args)
        self.gui = gui
        self._open = False
        self.traci = None  # the libsumo module (or, with gui, the traci module) while open

    def args(self) -> list[str]:
        """The SUMO command line (``sumo``, or ``sumo-gui`` with its GUI options)."""
        binary = sumo_binary("sumo-gui" if self.gui is not None else "sumo")
        a = [binary, "-n", str(self.net_file), "--step-length", f"{STEP_LENGTH}",
             "--begin", f"{self.begin:.1f}", "--time-to-teleport", "-1", "--no-step-log", "true",
             "--no-warnings", "true",
             "--default.action-step-length", f"{STEP_LENGTH}", "--seed", "0"]
        if self.additional:
            a += ["-a", ",".join(str(p) for p in self.additional)]
        if self.gui is not None:
            a += ["--start", "--quit-on-end", "--delay", str(self.gui.delay_ms)]
        return a + self.extra_args

    def start(self) -> "SumoSession":
        global _ACTIVE
        if self._open:
            return self
        if _ACTIVE is not None:
            raise SimulationError(
                "a SUMO simulation is already running in this process (libsumo allows one per process); "
                "close it first or run environments in subprocesses (SubprocVecEnv)"
            )
        if self.gui is not None:
            self.traci = self._start_gui()
        else:
            import libsumo

            try:
                libsumo.start(self.args())
            except libsumo.TraCIException as exc:
                raise SimulationError(f"SUMO did not start on {self.net_file}: {exc}") from exc
            self.traci = libsumo
        self._open = True
        _ACTIVE = self
        return self

    def _start_gui(self):
        """sumo-gui on a free port, connected with ``traci``; the module, which the caller uses as
        it uses libsumo."""
        if not display_available():
            raise SimulationError("sumo-gui needs a display and DISPLAY is not set; run on a desktop or under "
                                  "xvfb-run, or render with human_backend='matplotlib'")
        import traci
        from sumolib.miscutils import getFreeSocketPort

        try:
            traci.start(self.args(), port=getFreeSocketPort(), numRetries=GUI_CONNECT_S)
        except (traci.TraCIException, traci.FatalTraCIError, OSError) as exc:
            raise SimulationError(f"sumo-gui did not start on {self.net_file} ({exc}); check that DISPLAY="
                                  f"{os.environ.get('DISPLAY', '')!r} is a display this process can open") from exc
        return traci

    def close(self) -> None:
        global _ACTIVE
        if not self._open:
            return
        try:
            self.traci.close()
        finally:
            self._open = False
            self.traci = None
            if _ACTIVE is self:
                _ACTIVE = None

    @property
    def is_open(self) -> bool:
        return self._open

    def __enter__(self) -> "SumoSession":
        return self.start()

    def __exit__(self, *exc: object) -> None:
        self.close()

    def __del__(self) -> None:  # pragma: no cover - best effort at interpreter exit
        try:
            self.close()
        except Exception:
            pass
