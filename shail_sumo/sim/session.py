"""The single place that starts and closes SUMO (libsumo: one simulation per process).

Vector environments must therefore be subprocesses (SB3 ``SubprocVecEnv``); a second session in the
same process is refused with a clear error.
"""

from __future__ import annotations

from pathlib import Path
from typing import Sequence

from shail_sumo.errors import ShailSumoError
from shail_sumo.sumo_home import sumo_binary

STEP_LENGTH = 0.1

_ACTIVE: "SumoSession | None" = None


class SimulationError(ShailSumoError):
    """SUMO could not be started or failed during a step."""


class SumoSession:
    """A libsumo simulation: ``with SumoSession(net, additional) as s: s.step()``.

    Teleports are off, collisions are left to our own geometry (SUMO's collision check only warns),
    step length 0.1 s. ``close()`` may be called any number of times.
    """

    def __init__(self, net_file: Path, additional: Sequence[Path] = (), begin: float = 0.0,
                 extra_args: Sequence[str] = ()) -> None:
        self.net_file = Path(net_file)
        self.additional = [Path(a) for a in additional]
        self.begin = begin
        self.extra_args = list(extra_args)
        self._open = False
        self.traci = None  # the libsumo module while open

    def args(self) -> list[str]:
        a = [sumo_binary("sumo"), "-n", str(self.net_file), "--step-length", f"{STEP_LENGTH}",
             "--begin", f"{self.begin:.1f}", "--time-to-teleport", "-1", "--no-step-log", "true",
             "--no-warnings", "true",
             "--default.action-step-length", f"{STEP_LENGTH}", "--seed", "0"]
        if self.additional:
            a += ["-a", ",".join(str(p) for p in self.additional)]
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
        import libsumo

        try:
            libsumo.start(self.args())
        except libsumo.TraCIException as exc:
            raise SimulationError(f"SUMO did not start on {self.net_file}: {exc}") from exc
        self.traci = libsumo
        self._open = True
        _ACTIVE = self
        return self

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
