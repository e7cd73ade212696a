"""The shared config value checks."""

from __future__ import annotations

import math

import pytest

from shail_sumo.checks import check_int, check_number
from shail_sumo.errors import ConfigError


@pytest.mark.parametrize("value, minimum", [(0, 1), (True, 0), (1.0, 1), ("2", 1), (-1, 0)])
def test_check_int_rejects(value: object, minimum: int) -> None:
    with pytest.raises(ConfigError, match=rf"X\.n={value!r} must be an integer >= {minimum}"):
        check_int("X", "n", value, minimum)


def test_check_int_accepts_the_bound() -> None:
    check_int("X", "n", 0, minimum=0)
    check_int("X", "n", 7)


@pytest.mark.parametrize("value, minimum, strict", [(0.0, 0.0, True), (-0.1, 0.0, False), (math.nan, None, True),
                                                    (math.inf, 0.0, True), (False, None, True), ("1", None, True)])
def test_check_number_rejects(value: object, minimum: float | None, strict: bool) -> None:
    with pytest.raises(ConfigError, match=r"X\.v=.* must be a finite number"):
        check_number("X", "v", value, minimum, strict)


def test_check_number_accepts_and_hints() -> None:
    check_number("X", "v", 0.0, minimum=0.0, strict=False)
    check_number("X", "v", 3, minimum=0.0)
    with pytest.raises(ConfigError, match="; use a positive length$"):
        check_number("X", "v", -1.0, minimum=0.0, hint="use a positive length")
