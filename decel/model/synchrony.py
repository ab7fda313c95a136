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
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np

__all__ = ["SyncTracker", "synchronism", "Z_RESOLUTION"]


Z_RESOLUTION = 1e-6  # smallest relative travel [m] between two counted turning points


class SyncTracker:
    """Streaming form: feed samples ``(t, zd, S, z)`` in order; ``T`` and ``value`` appear at
    the second turning point of ``zd`` (the batched sweep does the same per lane).

    Attributes
    ----------
    turns : int
        Turning points of the payload counted so far [-] (at most 2).
    T : float or None
        Time of the second turning point [s]; None until it is reached.
    value : float or None
        The synchronism integral ``S`` at ``T`` [m^2/s]; None until ``T`` is reached.
    prev_zd : float
        Relative payload velocity of the previous sample [m/s].
    t_a, zd_a, S_a : float
        Time [s], relative velocity [m/s] and integral [m^2/s] of the previous sample.
    z_ref : float or None
        Payload position at the first sample or at the last counted turning point [m];
        None before the first sample.
    """

    def __init__(self) -> None:
        self.prev_zd = 0.0  # zd of the previous sample
        self.t_a = self.zd_a = self.S_a = 0.0  # the previous sample
        self.z_ref: float | None = None  # z at the start or at the last counted turn
        self.turns = 0
        self.T: float | None = None
        self.value: float | None = None

    def feed(self, t: float, zd: float, S: float, z: float) -> None:
        """Take the next sample; ignored once ``T`` is known.

        Parameters
        ----------
        t : float
            Time of the sample [s], not before the previous one.
        zd : float
            Payload velocity relative to the container [m/s].
        S : float
            The state entry ``S = int Z' z' dt`` [m^2/s].
        z : float
            Payload position relative to the container [m].
        """
        if self.T is not None:
            return
        if self.z_ref is None:
            self.z_ref = z
        if self.prev_zd != 0.0 and (zd == 0.0 or (zd > 0.0) != (self.prev_zd > 0.0)) and abs(
                z - self.z_ref) >= Z_RESOLUTION:
            self.turns += 1
            self.z_ref = z
            if self.turns == 2:
                frac = 1.0 if zd == 0.0 else self.zd_a / (self.zd_a - zd)
                self.T = self.t_a + (t - self.t_a) * frac
                self.value = self.S_a + (S - self.S_a) * frac
        self.prev_zd = zd
        self.t_a, self.zd_a, self.S_a = t, zd, S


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
    tr = SyncTracker()
    for a, b, c, d in zip(t, zd, S, z):
        tr.feed(float(a), float(b), float(c), float(d))
    return tr.T, tr.value
