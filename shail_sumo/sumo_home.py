"""Locate the SUMO installation that came from PyPI (eclipse-sumo): :mod:`converters.sumo_home` (the
lower layer, where it lives), re-exported; the same cached functions.

This module does not import libsumo (only ``shail_sumo.sim`` does).
"""

from __future__ import annotations

from converters.sumo_home import sumo_binary, sumo_home

__all__ = ["sumo_binary", "sumo_home"]
