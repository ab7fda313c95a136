"""The paper's synchronism integral, Eq. "444ut": ``int_0^T Z'(t) z'(t) dt``.

``T`` is "a period of the payload oscillation": here the time of the payload's second
*turning point* after the start, one full relative oscillation. A turning point is where
the relative velocity ``z'`` reaches zero from a non-zero value: either a sign change
between two samples (placed by linear interpolation of ``z'``) or a sample where ``z'`` is
exactly zero after a non-zero one (a ``z-turn`` event, where the payload reverses or
sticks). Leaving a zero (a release from sticking, or the start at rest) is not a turning
point, and neither is a reversal within 1 micrometre of the previous turning point (or of the
start), so a numerical twitch right after impact does not count as a half oscillation. The
integral itself is the state entry ``S`` (``S' = Z' z'``, integrated with the
motion), read at ``T`` by linear interpolation (``S'`` vanishes at ``T``, so this is
accurate to second order). Where the payload has not reached its second turning point by
the end of the run, the integral is reported as not available (``None`` / a False mask),
never guessed.

:func:`synchronism_at` is the compiled rule the engine runs on its samples;
:func:`synchronism` runs it on sample arrays.
"""

from __future__ import annotations

import math
from collections.abc import Sequence

import numpy as np

from decel._jit import jit

__all__ = ["synchronism", "synchronism_at", "Z_RESOLUTION"]


Z_RESOLUTION = 1e-6  # smallest relative travel [m] between two counted turning points


@jit()
def synchronism_at(t, zd, S, z, n):
    """``(T, value)`` [s, m^2/s] from the first ``n`` samples (NaN, NaN if incomplete).

    Parameters
    ----------
    t, zd, S, z : numpy.ndarray
        Sample times [s], the relative payload velocity [m/s], the integral ``S``
        [m^2/s] and the relative payload position [m].
    n : int
        Number of samples read [-].

    Returns
    -------
    tuple of float
        The time of the second turning point [s] and ``S`` there [m^2/s].
    """
    prev = 0.0
    t_a = zd_a = S_a = 0.0
    z_ref = z[0] if n > 0 else 0.0
    turns = 0
    for i in range(n):
        if prev != 0.0 and (zd[i] == 0.0 or (zd[i] > 0.0) != (prev > 0.0)) and abs(
                z[i] - z_ref) >= Z_RESOLUTION:
            turns += 1
            z_ref = z[i]
            if turns == 2:
                frac = 1.0 if zd[i] == 0.0 else zd_a / (zd_a - zd[i])
                return t_a + (t[i] - t_a) * frac, S_a + (S[i] - S_a) * frac
        prev = zd[i]
        t_a, zd_a, S_a = t[i], zd[i], S[i]
    return math.nan, math.nan


def synchronism(t: Sequence[float], zd: Sequence[float], S: Sequence[float],
                z: Sequence[float] | None = None) -> tuple[float | None, float | None]:
    """``(T, integral)`` [s, m^2/s] from sample arrays, or ``(None, None)`` if incomplete.

    Parameters
    ----------
    t : sequence of float
        Sample times [s], non-decreasing.
    zd : sequence of float
        Payload velocity relative to the container at ``t`` [m/s].
    S : sequence of float
        The state entry ``S = int Z' z' dt`` at ``t`` [m^2/s].
    z : sequence of float, optional
        Payload position relative to the container at ``t`` [m]; when omitted, ``zd`` is
        integrated by the trapezoidal rule from ``z = 0``.

    Returns
    -------
    T : float or None
        Time of the payload's second turning point [s]; None if not reached.
    integral : float or None
        ``S`` at ``T`` [m^2/s]; None if not reached.

    Examples
    --------
    >>> import numpy as np
    >>> tt = np.linspace(0.0, 2.0, 2001)          # zd = -sin(2 pi t): one period is 1 s
    >>> T, val = synchronism(tt, -np.sin(2 * np.pi * tt), np.zeros_like(tt))
    >>> round(T, 6), val
    (1.0, 0.0)
    """
    if z is None:  # positions not given: integrate the velocity (trapezoid)
        tt, vv = np.asarray(t, dtype=float), np.asarray(zd, dtype=float)
        z = np.concatenate([[0.0], np.cumsum(0.5 * (vv[1:] + vv[:-1]) * np.diff(tt))])
    arrs = [np.ascontiguousarray(x, dtype=float).ravel() for x in (t, zd, S, z)]
    T, value = synchronism_at(*arrs, arrs[0].size)
    if math.isnan(T):
        return None, None
    return float(T), float(value)
