"""shail-sumo: SUMO co-simulation of INTERACTION scenes for safe, human-like driving policies."""

from __future__ import annotations

__version__ = "0.1.0"
