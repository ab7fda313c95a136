"""Synchronism of container and payload on the calibrated grounds, free of units.

:func:`drop_on` runs one drop on a calibrated ground, :func:`overlap_coefficient` and
:func:`overlap_table` give the unit-free (normalized) synchronism, and
:func:`best_unit_scale` tests whether any single unit maps the computed synchronism onto
the printed Table "tab:title1". Re-exported by :mod:`decel.paper.grounds`.
"""

from __future__ import annotations

import math
from functools import cache

import numpy as np

from decel import _validate as v
from decel.analysis.ground import GROUNDS, ground, on_ground
from decel.model.params import DropParams
from decel.paper.grounds.tables import _FINE_STEP, RTOL, T_END, TABLE_V0, default_base
from decel.solvers.drop import simulate

__all__ = ["drop_on", "overlap_coefficient", "overlap_table", "best_unit_scale"]


def drop_on(name: str, *, V0: float, base: DropParams | None = None,
            variant: str = "consistent", max_step: float = math.inf):
    """:func:`decel.simulate` of ``base`` on the calibrated ground ``name`` at ``V0`` [m/s].
    ``T_END`` and ``RTOL`` as the tables; ``max_step`` [s] bounds the step (dense samples).

    Parameters
    ----------
    name : str
        A ground of :data:`~decel.analysis.ground.GROUNDS` (its calibrated model,
        :func:`~decel.analysis.ground.ground`).
    V0 : float
        Impact speed [m/s], > 0.
    base : DropParams or None, optional
        The base drop; None (default) for :func:`default_base`.
    variant : str, optional
        The model variant, ``"consistent"`` (default) or ``"paper"``.
    max_step : float, optional
        Largest solver step [s]; default ``inf`` (no bound).

    Returns
    -------
    DropResult
        The drop from t = 0 to ``T_END`` = 3 s, relative tolerance ``RTOL``.

    Raises
    ------
    ValueError
        If ``V0`` is not > 0, or for an unknown or uncalibrated ground.
    SolverError
        If the drop fails (e.g. the deflection reaches ``L0``).

    Examples
    --------
    >>> r = drop_on("concrete", V0=10.0)
    >>> r.status, bool(r.synchronism_time > 0.0)
    ('success', True)
    """
    V0 = v.positive("V0", V0, "m/s")
    base = default_base() if base is None else base
    p = on_ground(base, ground(name)).replace(V0=V0)
    return simulate(p, t_end=T_END, variant=variant, rtol=RTOL, max_step=max_step)


def overlap_coefficient(result, *, T: float | None = None) -> float:
    """Unit-free synchronism: ``int Z' z' dt / sqrt(int Z'^2 dt int z'^2 dt)`` over ``[0, T]``.
    ``T`` [s] defaults to the result's ``synchronism_time`` (one payload oscillation; its
    detection depends on the sampling where the payload sticks, so :func:`overlap_table` takes
    it from the table drops and the integrals from a finely sampled run); the integrals are
    trapezoid sums over the result's samples (simulate with a small ``max_step`` for accuracy),
    so by the Cauchy-Schwarz inequality the value lies in [-1, 1]: -1 when the two velocities
    are exactly opposed, 0 when they do not overlap. Raises ValueError without a full oscillation.

    Parameters
    ----------
    result : DropResult
        A computed drop (:func:`drop_on`); its ``t`` [s], ``Zdot`` and ``zdot`` [m/s] are
        read, and ``synchronism_time`` [s] when ``T`` is None.
    T : float or None, optional
        End of the integrals [s], > 0; None (default) for ``result.synchronism_time``.

    Returns
    -------
    float
        The coefficient [-], in [-1, 1].

    Raises
    ------
    ValueError
        If ``T`` is not > 0, if ``T`` is None and the payload did not complete an
        oscillation, or if a velocity vanishes on ``[0, T]``.

    Examples
    --------
    >>> r = drop_on("concrete", V0=10.0, max_step=1e-4)
    >>> bool(-1.0 <= overlap_coefficient(r) <= 1.0)
    True
    """
    T = getattr(result, "synchronism_time", None) if T is None else v.positive("T", T, "s")
    if T is None:
        raise ValueError("result: the payload did not complete an oscillation (no T)")
    keep = result.t <= T
    t, Zd, zd = result.t[keep], result.Zdot[keep], result.zdot[keep]
    num = np.trapezoid(Zd * zd, t)
    den = math.sqrt(np.trapezoid(Zd * Zd, t) * np.trapezoid(zd * zd, t))
    if den == 0.0:
        raise ValueError("result: a velocity vanishes on [0, T]; the coefficient is undefined")
    return float(num / den)


@cache
def overlap_table() -> np.ndarray:
    """:func:`overlap_coefficient` [-] of the calibrated grounds, rows V0, columns GROUNDS.
    ``T`` of each cell is the one of Table "tab:title1" (:func:`impact`); the integrals come
    from a drop sampled at steps of at most ``_FINE_STEP``.

    Returns
    -------
    numpy.ndarray
        Read-only coefficients [-], shape ``(len(TABLE_V0), len(GROUNDS))`` = (3, 4), each
        in [-1, 1] (cached).
    """
    out = np.empty((len(TABLE_V0), len(GROUNDS)))
    for j, name in enumerate(GROUNDS):
        for i, V0 in enumerate(TABLE_V0):
            r0 = drop_on(name, V0=V0)
            T = r0.synchronism_time
            if T is None:  # the oscillation ends with the payload sticking: its second stop
                T = [e.t for e in r0.events if e.kind == "z-turn"][1]
            p = on_ground(default_base(), ground(name)).replace(V0=V0)
            r = simulate(p, t_end=T + _FINE_STEP, rtol=RTOL, max_step=_FINE_STEP)
            out[i, j] = overlap_coefficient(r, T=T)
    out.setflags(write=False)
    return out


def best_unit_scale(computed, printed) -> tuple[float, np.ndarray]:
    """The one factor ``u`` that best maps ``computed`` onto ``printed`` (least squares of the
    relative misfit), and that misfit ``(u computed - printed) / |printed|`` per cell [-].

    A test independent of the unknown unit of Table "tab:title1": if no single ``u`` makes
    the cells agree, no choice of unit does.

    Parameters
    ----------
    computed : array_like
        The computed cells (any unit, e.g. [m^2/s]), finite, not all zero.
    printed : array_like
        The printed cells, finite and non-zero, as many as ``computed`` (flattened alike).

    Returns
    -------
    u : float
        The factor [unit of ``printed`` per unit of ``computed``] minimising the sum of
        squared relative misfits.
    misfit : numpy.ndarray
        ``(u computed - printed) / |printed|`` [-], flattened, one entry per cell.

    Raises
    ------
    ValueError
        For arrays of different sizes or with non-finite entries, an all-zero ``computed``
        or a zero in ``printed``.

    Examples
    --------
    >>> u, r = best_unit_scale([1.0, 2.0], [10.0, 20.0])
    >>> round(u, 12), np.abs(r).max() < 1e-12
    (10.0, np.True_)
    """
    c = np.asarray(computed, dtype=float).ravel()
    p = np.asarray(printed, dtype=float).ravel()
    if c.shape != p.shape or not (np.all(np.isfinite(c)) and np.all(np.isfinite(p))):
        raise ValueError("computed, printed: must be finite arrays of the same size")
    if not np.any(c) or not np.all(p):
        raise ValueError("computed all zero or a printed zero: no relative scale is defined")
    q = c / p
    u = float(np.sum(q) / np.sum(q * q))
    return u, (u * c - p) / np.abs(p)
