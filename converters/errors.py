"""The project's small exception hierarchy, shared by both packages.

It lives in ``converters`` (the lower layer, which imports nothing of ``shail_sumo``);
:mod:`converters.errors` re-exports the same classes, so either import path names one class.
Every message is one line that names the bad value, where it is, and how to fix it.
The CLI turns any :class:`ShailSumoError` into that line on stderr and exit code 2.
"""

from __future__ import annotations


class ShailSumoError(Exception):
    """Base class of every error this project raises on purpose."""


class InputError(ShailSumoError):
    """A user-supplied file, path or value is missing or malformed."""


class MapError(InputError):
    """A Lanelet2 map cannot be read or is inconsistent (dangling reference, not Lanelet2)."""


class TracksError(InputError):
    """A recorded-tracks CSV cannot be read or fails validation."""


class ConversionError(ShailSumoError):
    """The conversion itself failed (netconvert error, recordings that do not fit the map)."""


class ConfigError(ShailSumoError):
    """A configuration value is out of range or inconsistent."""
