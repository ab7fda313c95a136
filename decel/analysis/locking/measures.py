"""Phase locking of container and payload: measures of opposition over the first oscillation.

The paper claims (Sec. "Study of the influence ...", Fig. "diffgeomfluid342534") that "the
center lines of the contour levels always coincide in the first oscillation", a "lock in of
the phase of the two sub-systems", and that container and payload are "almost always in
opposition of phase". Two measures make these words computable from the series of a drop:

- the **ridge offset** ``t_p - t_c`` [s]: ``t_c`` is the time of the largest container
  acceleration ``Z''`` in the container's first contact (its first oscillation, the ridge of
  the dashed contours), ``t_p`` the time of the largest absolute payload acceleration
  ``Z'' + z''`` in the payload's first oscillation (the ridge of the solid contours). Both are
  refined by a parabola through the best sample and its two neighbours (:func:`ridge_time`).
  "The centre lines coincide" means an offset of 0.
- the **zero-lag correlation** [-]: the time-weighted (trapezoidal) Pearson correlation of two
  series over the payload's first oscillation (:func:`correlation`): +1 in phase, -1 in
  opposition, ``cos(2 pi d / P)`` for two sines of period ``P`` shifted by ``d`` over whole
  periods. It is computed for the accelerations ``Z''`` and ``Z'' + z''`` and for the
  positions ``Z`` and ``Z + z`` (the conclusions' "amplitude").

The payload's **first oscillation** is ``[0, t_top]``: from the impact through the bottom of
its first swing relative to the container (the first local minimum of ``z``) to the top that
follows (the next local maximum), :func:`first_oscillation`. (The package's
``synchronism_time``, the second sign change of ``z'``, is not used: in the undamped
consistent drops started at ``z_eq``, ``z'`` is positive for the first ~0.02 ms after impact,
before the contact force has built up, so that count ends at the bottom, half a swing.)
Swings below ``Z_RESOLUTION`` = 1 um are not motion (the batched engine's ``z`` wanders by
round-off, ~1e-16 m, where the scalar one keeps it exactly). Where the top is not reached by
the end of the run, the window is the whole run; where the payload never moves relative to
the container (the paper variant started at ``z_eq``: ``z`` stays ``z_eq``), the window is
the container's first contact, the only oscillation there is.

These functions work on sampled series (times [s], positions [m], accelerations [m/s^2]);
:mod:`decel.analysis.locking.sweeps` applies them to a :class:`~decel.solvers.drop.DropResult`
(:func:`~decel.analysis.locking.sweeps.drop_locking`), to every grid point of a
:class:`~decel.sweep.SweepResult` (:func:`~decel.analysis.locking.sweeps.sweep_locking`) and to the
cached k sweeps of the contour panels. Both are re-exported by :mod:`decel.analysis.locking`.
"""

from __future__ import annotations

import numpy as np

from decel import _validate as v

__all__ = ["correlation", "ridge_time", "first_contact", "first_oscillation", "Z_RESOLUTION"]

Z_RESOLUTION = 1e-6  # smallest relative swing taken for motion (swings are mm to cm) [m]


def _series(name: str, t, a) -> tuple[np.ndarray, np.ndarray]:
    t = np.asarray(t, dtype=float).ravel()
    a = np.asarray(a, dtype=float).ravel()
    if t.size < 3:
        raise ValueError(f"t [s]: needs at least 3 samples, got {t.size}")
    if a.shape != t.shape:
        raise ValueError(f"{name}: {a.size} samples for {t.size} times")
    if not (np.all(np.isfinite(t)) and np.all(np.isfinite(a))):
        raise ValueError(f"t [s], {name}: must be finite (a failed drop has NaN series)")
    if np.any(np.diff(t) < 0.0):
        raise ValueError("t [s]: must be non-decreasing")
    return t, a


def _window(t: np.ndarray, t0: float | None, t1: float | None) -> np.ndarray:
    lo = t[0] if t0 is None else v.finite("t0", t0, "s")
    hi = t[-1] if t1 is None else v.finite("t1", t1, "s")
    if not hi > lo:
        raise ValueError(f"t1 [s] = {hi!r}: must be > t0 [s] = {lo!r}")
    inside = (t >= lo) & (t <= hi)
    if np.count_nonzero(inside) < 3:
        raise ValueError(f"window [{lo!r}, {hi!r}] s: fewer than 3 samples inside")
    return inside


def _at(t: np.ndarray, a: np.ndarray, x: float, side: str) -> float:
    """``a`` at ``x`` (inside ``[t[0], t[-1]]``) by linear interpolation; at a repeated time,
    the value after it (``side="right"``, a window's start) or before it (``"left"``, its end).
    """
    if side == "right":
        i = min(int(np.searchsorted(t, x, side="right")) - 1, t.size - 2)
    else:
        i = max(int(np.searchsorted(t, x, side="left")) - 1, 0)
    dt = t[i + 1] - t[i]
    s = 0.0 if dt <= 0.0 else min(max((x - t[i]) / dt, 0.0), 1.0)
    return float(a[i] + s * (a[i + 1] - a[i]))


def _clip(t: np.ndarray, series, t0, t1):
    """The samples strictly inside ``[t0, t1]`` with both ends added by interpolation."""
    inside = _window(t, t0, t1)
    lo = t[0] if t0 is None else float(t0)
    hi = t[-1] if t1 is None else float(t1)
    strict = inside & (t > lo) & (t < hi)
    tt = np.concatenate(([lo], t[strict], [hi]))
    out = [np.concatenate(([_at(t, a, lo, "right")], a[strict], [_at(t, a, hi, "left")]))
           for a in series]
    return tt, out


def correlation(t, a, b, *, t0: float | None = None, t1: float | None = None) -> float:
    """Zero-lag correlation [-] of the series ``a`` and ``b`` sampled at ``t`` [s].

    The Pearson coefficient with trapezoidal time weights over the samples in ``[t0, t1]``
    (default: all): ``int (a - <a>)(b - <b>) dt / sqrt(int (a - <a>)^2 dt int (b - <b>)^2 dt)``
    with ``<.>`` the time mean. +1: in phase; -1: opposition of phase. Repeated times (the
    two sides of an event in a :class:`~decel.solvers.drop.DropResult`) carry no weight of their
    own.
    A series that is constant in the window has no phase: ValueError.

    Parameters
    ----------
    t : array_like
        Sample times [s], at least 3, finite and non-decreasing.
    a, b : array_like
        The two series sampled at ``t`` (each in its own unit, e.g. [m/s^2] or [m]).
    t0, t1 : float or None, optional
        Start and end of the window [s], ``t1 > t0``; None (default) for the first and the
        last sample time. The series are interpolated linearly at both ends.

    Returns
    -------
    float
        The correlation coefficient [-], in [-1, 1].

    Raises
    ------
    ValueError
        If ``t`` has fewer than 3 samples, is not finite or decreases somewhere, if a series
        has another length or is not finite (a failed drop has NaN series), or if ``t0`` or
        ``t1`` is not finite, ``t1 <= t0`` or the window holds fewer than 3 samples.
        Also if ``a`` or ``b`` is constant over the window.

    Examples
    --------
    >>> import numpy as np
    >>> t = np.linspace(0.0, 1.0, 2001)
    >>> s = np.sin(2 * np.pi * t)
    >>> round(correlation(t, s, -s), 6), round(correlation(t, s, np.sin(2 * np.pi * t - 1)), 4)
    (-1.0, 0.5403)
    """
    t, a = _series("a", t, a)
    _, b = _series("b", t, b)
    t, (a, b) = _clip(t, (a, b), t0, t1)
    w = np.zeros_like(t)
    dt = np.diff(t)
    w[:-1] += 0.5 * dt
    w[1:] += 0.5 * dt
    total = w.sum()
    da = a - np.dot(w, a) / total
    db = b - np.dot(w, b) / total
    saa, sbb = np.dot(w, da * da), np.dot(w, db * db)
    for name, s, x in (("a", saa, a), ("b", sbb, b)):
        if not s > 1e-24 * total * max(float(np.max(np.abs(x))), 1e-300) ** 2:
            raise ValueError(f"{name}: constant over the window, no phase to compare")
    return float(np.clip(np.dot(w, da * db) / np.sqrt(saa * sbb), -1.0, 1.0))


def ridge_time(t, a, *, t0: float | None = None, t1: float | None = None) -> float:
    """Time [s] of the largest value of ``a`` among the samples in ``[t0, t1]``.

    The best sample is refined by the vertex of the parabola through it and its two
    neighbours when they are distinct in time and inside the window (the vertex then lies
    between them); at a window edge or an event (a repeated time) the sample time is kept.

    Parameters
    ----------
    t : array_like
        Sample times [s], at least 3, finite and non-decreasing.
    a : array_like
        The series sampled at ``t`` (any unit, e.g. an acceleration [m/s^2]).
    t0, t1 : float or None, optional
        Start and end of the window [s], ``t1 > t0``; None (default) for the first and the
        last sample time.

    Returns
    -------
    float
        Time [s] of the largest sample of ``a`` in the window, refined by the parabola's
        vertex as above (kept within the two neighbours).

    Raises
    ------
    ValueError
        If ``t`` has fewer than 3 samples, is not finite or decreases somewhere, if a series
        has another length or is not finite (a failed drop has NaN series), or if ``t0`` or
        ``t1`` is not finite, ``t1 <= t0`` or the window holds fewer than 3 samples.

    Examples
    --------
    >>> import numpy as np
    >>> t = np.linspace(0.0, 1.0, 11)
    >>> round(ridge_time(t, -(t - 0.537) ** 2), 12)
    0.537
    """
    t, a = _series("a", t, a)
    inside = np.flatnonzero(_window(t, t0, t1))
    j = int(inside[np.argmax(a[inside])])
    if j - 1 < inside[0] or j + 1 > inside[-1]:
        return float(t[j])
    (ta, tb, tc), (fa, fb, fc) = t[j - 1:j + 2], a[j - 1:j + 2]
    if not ta < tb < tc:
        return float(t[j])
    # vertex of the interpolating parabola (divided differences)
    d1, d2 = (fb - fa) / (tb - ta), (fc - fb) / (tc - tb)
    curv = (d2 - d1) / (tc - ta)
    if not curv < 0.0:
        return float(tb)
    return float(np.clip(0.5 * (ta + tb) - d1 / (2.0 * curv), ta, tc))


def first_contact(t, Z, *, L0: float) -> tuple[float, float]:
    """Start and end [s] of the container's first contact from samples of its height ``Z``
    [m]: the first stretch of samples with ``Z <= L0`` [m], its ends placed where the straight
    line between neighbouring samples crosses ``L0`` (``t[0]`` if it starts in contact,
    ``t[-1]`` if it never lifts off).

    Parameters
    ----------
    t : array_like
        Sample times [s], at least 3, finite and non-decreasing.
    Z : array_like
        Container height sampled at ``t`` [m].
    L0 : float
        Height of the container's centre above its lowest point [m], > 0: contact while
        ``Z <= L0``.

    Returns
    -------
    tuple of float
        ``(start, end)`` of the first contact [s].

    Raises
    ------
    ValueError
        If ``Z`` never reaches ``L0`` (no contact), if ``L0`` is not > 0, or for bad samples
        (``t`` with fewer than 3 samples, not finite or decreasing; ``Z`` of another length
        or not finite).

    Examples
    --------
    >>> import numpy as np
    >>> t = np.linspace(0.0, 1.0, 11)
    >>> [round(x, 12) for x in first_contact(t, np.abs(t - 0.25) - 0.1, L0=0.1)]
    [0.05, 0.45]
    """
    t, Z = _series("Z", t, Z)
    L0 = v.positive("L0", L0, "m")
    on = np.flatnonzero(Z <= L0)
    if on.size == 0:
        raise ValueError(f"Z [m]: never <= L0 [m] = {L0!r}, no contact")
    i0 = int(on[0])
    off = np.flatnonzero(Z[i0:] > L0)

    def cross(i: int) -> float:  # L0 crossed between samples i - 1 and i
        dz = Z[i] - Z[i - 1]
        return float(t[i - 1] + (t[i] - t[i - 1]) * (L0 - Z[i - 1]) / dz)

    start = float(t[0]) if i0 == 0 else cross(i0)
    end = float(t[-1]) if off.size == 0 else cross(i0 + int(off[0]))
    return start, end


def first_oscillation(t, z) -> float | None:
    """End [s] of the payload's first relative oscillation from samples of ``z`` [m]: the time
    of the first maximum of ``z`` after its first minimum, or None if the run ends before it.

    A minimum counts once ``z`` has risen ``Z_RESOLUTION`` above it, a maximum once ``z`` has
    fallen ``Z_RESOLUTION`` below it, so round-off and the payload's nanometre twitch at
    impact are not taken for swings; the maximum's time is refined by :func:`ridge_time`.

    Parameters
    ----------
    t : array_like
        Sample times [s], at least 3, finite and non-decreasing.
    z : array_like
        Payload position relative to the container sampled at ``t`` [m].

    Returns
    -------
    float or None
        Time [s] of the first maximum of ``z`` after its first minimum (both by the
        ``Z_RESOLUTION`` rule above); None if no such minimum or maximum is reached by the
        last sample.

    Raises
    ------
    ValueError
        For bad samples (``t`` with fewer than 3 samples, not finite or decreasing; ``z`` of
        another length or not finite).

    Examples
    --------
    >>> import numpy as np
    >>> t = np.linspace(0.0, 3.0, 3001)
    >>> z = 1e-3 * (t - np.sin(2 * np.pi * t))       # minimum at 0.2246 s, maximum at 0.7754 s
    >>> round(first_oscillation(t, z), 4)
    0.7754
    """
    t, z = _series("z", t, z)
    rise = np.flatnonzero(z - np.minimum.accumulate(z) > Z_RESOLUTION)
    if rise.size == 0:
        return None
    i_b = int(np.argmin(z[:rise[0] + 1]))  # the first minimum
    tail = z[i_b:]
    fall = np.flatnonzero(np.maximum.accumulate(tail) - tail > Z_RESOLUTION)
    if fall.size == 0:
        return None
    i_t = i_b + int(np.argmax(tail[:fall[0] + 1]))  # the maximum that follows
    lo, hi = max(i_t - 1, i_b), min(i_t + 1, t.size - 1)
    return ridge_time(t[lo:hi + 1], z[lo:hi + 1]) if hi - lo == 2 else float(t[i_t])


def _moved(z) -> bool:
    """Whether the payload moved relative to the container by more than Z_RESOLUTION."""
    return bool(np.ptp(np.asarray(z, dtype=float)) > Z_RESOLUTION)
