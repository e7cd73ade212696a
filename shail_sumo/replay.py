"""Headless replay of a converted recording with the SUMO binary (no libsumo: that is ``sim/``'s)."""

from __future__ import annotations

import subprocess
import tempfile
from pathlib import Path

from lxml import etree

from shail_sumo.errors import InputError, ShailSumoError
from shail_sumo.sumo_home import sumo_binary


def replay_headless(scenario: Path, recording: int) -> dict[str, object]:
    """Run ``sumo -c recordings/NNN.sumocfg`` to the end; return SUMO's own statistics."""
    cfg = scenario / "recordings" / f"{recording:03d}.sumocfg"
    if not cfg.is_file():
        raise InputError(f"{cfg}: no such recording in the scenario; convert it first (convert-scenario)")
    with tempfile.TemporaryDirectory() as tmp:
        stats = Path(tmp) / "stats.xml"
        proc = subprocess.run(
            [sumo_binary("sumo"), "-c", str(cfg), "--statistic-output", str(stats), "--no-warnings", "true",
             "--duration-log.statistics", "true", "--duration-log.disable", "true"],
            capture_output=True, text=True,
        )
        if proc.returncode != 0:
            last = (proc.stderr or proc.stdout).strip().splitlines()[-1:] or [f"exit {proc.returncode}"]
            raise ShailSumoError(f"sumo failed on {cfg}: {last[0]}")
        root = etree.parse(str(stats)).getroot()
    veh = root.find("vehicles")
    trips = root.find("vehicleTripStatistics")
    safety = root.find("safety")
    tele = root.find("teleports")
    out: dict[str, object] = {
        "vehicles loaded": int(veh.get("loaded")),
        "vehicles inserted": int(veh.get("inserted")),
        "vehicles arrived": int(veh.get("loaded")) - int(veh.get("running")) - int(veh.get("waiting")),
        "collisions (SUMO)": int(safety.get("collisions")) if safety is not None else "n/a",
        "emergency braking events": int(safety.get("emergencyBraking", 0)) if safety is not None else "n/a",
        "teleports": int(tele.get("total")) if tele is not None else 0,
    }
    if trips is not None:
        out["mean trip duration (s)"] = trips.get("duration")
        out["mean route length (m)"] = trips.get("routeLength")
        out["mean speed (m/s)"] = trips.get("speed")
        out["mean waiting time (s)"] = trips.get("waitingTime")
    return out
