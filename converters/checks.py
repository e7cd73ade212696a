"""The value checks the configs' ``__post_init__`` share: one-line :class:`ConfigError` messages that
name the config, the field and the bad value. Shared by both packages; :mod:`converters.checks`
re-exports them."""

from __future__ import annotations

import math

from converters.errors import ConfigError


def check_int(owner: str, name: str, value: object, minimum: int = 1) -> None:
    """``value`` is an int (not a bool) >= ``minimum``."""
    if isinstance(value, bool) or not isinstance(value, int) or value < minimum:
        raise ConfigError(f"{owner}.{name}={value!r} must be an integer >= {minimum}")


def check_number(owner: str, name: str, value: object, minimum: float | None = None, strict: bool = True,
                 hint: str = "") -> None:
    """``value`` is a finite real (not a bool), and > ``minimum`` (``strict``) or >= it, if given."""
    ok = not isinstance(value, bool) and isinstance(value, (int, float)) and math.isfinite(value)
    if ok and minimum is not None:
        ok = value > minimum if strict else value >= minimum
    if not ok:
        bound = "" if minimum is None else f" {'>' if strict else '>='} {minimum:g}"
        raise ConfigError(f"{owner}.{name}={value!r} must be a finite number{bound}{'; ' + hint if hint else ''}")
