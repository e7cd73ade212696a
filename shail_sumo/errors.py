"""The project's small exception hierarchy: the classes of :mod:`converters.errors` (the lower layer,
where they live), re-exported, so ``shail_sumo.errors.InputError`` is ``converters.errors.InputError``.

Every message is one line that names the bad value, where it is, and how to fix it.
The CLI turns any :class:`ShailSumoError` into that line on stderr and exit code 2.
"""

from __future__ import annotations

from converters.errors import (ConfigError, ConversionError, InputError, MapError, ShailSumoError,
                               TracksError)

__all__ = ["ConfigError", "ConversionError", "InputError", "MapError", "ShailSumoError", "TracksError"]
