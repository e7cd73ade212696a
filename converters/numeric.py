"""numpy's ``interp`` arithmetic, bit for bit, as compiled (numba) scalar functions.

Shared by the converter's traffic lane fit (:mod:`converters.kernels`) and the simulator's kernels
(:mod:`shail_sumo.features.kernels`, which re-exports them), so both interpolate a recorded path
exactly alike. ``tests/test_kernels.py`` checks :func:`_interp` against ``numpy.interp``.

Compiled on first use and cached on disk next to this module (``cache=True``).
"""

from __future__ import annotations

import numpy as np
from numba import njit


@njit(cache=True, nogil=True)
def _locate(x: float, xp: np.ndarray) -> int:
    """The segment of ``xp`` (ascending) that :func:`_interp` uses for ``x``: one less than the
    first index with ``xp[index] > x``."""
    lo, hi = 0, xp.shape[0]
    while lo < hi:
        mid = (lo + hi) // 2
        if xp[mid] > x:
            hi = mid
        else:
            lo = mid + 1
    return lo - 1


@njit(cache=True, nogil=True)
def _interp_at(j: int, x: float, xp: np.ndarray, fp: np.ndarray) -> float:
    """:func:`_interp` with the segment ``j = _locate(x, xp)`` already found."""
    n = xp.shape[0]
    if j <= 0 and x < xp[0]:
        return fp[0]
    if j >= n - 1:
        return fp[n - 1]
    if xp[j] == x:
        return fp[j]
    slope = (fp[j + 1] - fp[j]) / (xp[j + 1] - xp[j])
    return slope * (x - xp[j]) + fp[j]


@njit(cache=True, nogil=True)
def _interp(x: float, xp: np.ndarray, fp: np.ndarray) -> float:
    """``np.interp(x, xp, fp)`` for one x inside [xp[0], xp[-1]], with numpy's exact arithmetic."""
    return _interp_at(_locate(x, xp), x, xp, fp)
