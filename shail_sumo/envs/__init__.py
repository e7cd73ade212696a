"""Gymnasium adapters. ``import shail_sumo`` registers ``ShailSumo-v0``."""

from __future__ import annotations
