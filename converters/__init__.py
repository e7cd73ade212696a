"""INTERACTION (Lanelet2 maps + track CSVs) -> SUMO scenario converters.

Pure functions over explicit paths; the single entry point is :func:`converters.scenario.convert_scenario`.
"""

from __future__ import annotations

CONVERTER_VERSION = "0.4.0"
