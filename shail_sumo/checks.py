"""The value checks the configs' ``__post_init__`` share: those of :mod:`converters.checks` (the lower
layer, where they live), re-exported."""

from __future__ import annotations

from converters.checks import check_int, check_number

__all__ = ["check_int", "check_number"]
