"""The contour panels of Fig. "diffgeomfluid342534": k sweeps of four presets, cached.

:func:`panel_sweep` runs (and caches per process) the k sweep of one panel, on the axes
:func:`panel_k` [N/m] and :func:`panel_times` [s]; :func:`panel_locking` applies the phase
measures of :mod:`decel.analysis.locking` to it.
"""

from __future__ import annotations

import math
from functools import cache

import numpy as np

from decel import _validate as v
from decel.analysis.locking import sweep_locking
from decel.contact.wall import WALL_ALTERNATIVES
from decel.model import VARIANTS
from decel.paper.presets import CONTOUR_K_RANGE, CONTOUR_PANELS, CONTOUR_T_END, PRESETS
from decel.solvers import sweep

__all__ = ["panel_sweep", "panel_locking", "panel_k", "panel_times", "N_K", "DT_EVAL",
           "PANEL_STARTS", "PANEL_WORKERS"]

N_K = 200  # spring stiffness values per contour panel [-]
DT_EVAL = 2.5e-4  # spacing of the sampled series of a contour panel [s]
#: threads of a panel sweep (None: all cores, the compiled kernel's default)
PANEL_WORKERS = None
PANEL_STARTS = ("equilibrium", "unloaded")  # payload starts offered by panel_sweep


def panel_k(k_range: tuple[float, float] = CONTOUR_K_RANGE) -> np.ndarray:
    """The k axis [N/m] of a contour panel: ``N_K`` values over ``k_range``.

    Parameters
    ----------
    k_range : tuple of float, optional
        Smallest and largest stiffness [N/m], 0 < lo < hi; default ``CONTOUR_K_RANGE``
        (250 ... 5000 N/m, the book's reading: the paper prints no range).

    Returns
    -------
    numpy.ndarray
        ``N_K`` = 200 evenly spaced spring stiffnesses [N/m], both ends included.

    Raises
    ------
    ValueError
        For a range that is not two increasing positive stiffnesses.
    """
    lo, hi = _k_range(k_range)
    return np.linspace(lo, hi, N_K)


def _k_range(k_range) -> tuple[float, float]:
    try:
        lo, hi = (float(x) for x in k_range)
    except (TypeError, ValueError):
        raise ValueError(f"k_range [N/m] = {k_range!r}: must be two stiffnesses (lo, hi)"
                         ) from None
    if not 0.0 < lo < hi < math.inf:
        raise ValueError(f"k_range [N/m] = {k_range!r}: must satisfy 0 < lo < hi")
    return lo, hi


def panel_times() -> np.ndarray:
    """The time axis [s] of a contour panel: 0 to ``CONTOUR_T_END`` every ``DT_EVAL``.

    Returns
    -------
    numpy.ndarray
        Times [s] ``0, DT_EVAL, ..., n DT_EVAL`` with ``n = round(CONTOUR_T_END / DT_EVAL)``
        (601 samples, 0 to 0.15 s every 0.25 ms).
    """

    n = int(round(CONTOUR_T_END / DT_EVAL))
    return np.linspace(0.0, n * DT_EVAL, n + 1)


def panel_sweep(name: str, *, variant: str, payload_start: str = "equilibrium",
                k_range: tuple[float, float] = CONTOUR_K_RANGE, wall: str = ""):
    """The k sweep of one panel of Fig. "diffgeomfluid342534" (cached per process).

    Parameters
    ----------
    name : str
        One of :data:`decel.paper.presets.CONTOUR_PANELS` (a preset name).
    variant : str
        ``"paper"`` or ``"consistent"``.
    payload_start : str, optional
        ``"equilibrium"`` (default; the paper's ``z(0) = z_eq``) or ``"unloaded"``.
    k_range : tuple of float, optional
        The k axis's ends [N/m] (:func:`panel_k`); default ``CONTOUR_K_RANGE``.
    wall : str, optional
        A key of :data:`decel.contact.wall.WALL_ALTERNATIVES` for another payload-wall law;
        "" (default) for the preset's.

    Returns
    -------
    SweepResult
        Over ``{"k": panel_k(k_range)}`` [N/m], ``t_end = CONTOUR_T_END`` [s], series at
        :func:`panel_times` [s]; one compiled call on ``PANEL_WORKERS`` threads.

    Raises
    ------
    ValueError
        For a ``name``, ``variant`` or ``payload_start`` not among the allowed values.
    """

    v.choice("name", name, CONTOUR_PANELS)
    v.choice("variant", variant, VARIANTS)
    v.choice("payload_start", payload_start, PANEL_STARTS)
    if wall:
        v.choice("wall", wall, tuple(WALL_ALTERNATIVES))
    return _panel_sweep(name, variant, payload_start, _k_range(k_range), wall)


@cache
def _panel_sweep(name: str, variant: str, payload_start: str,
                 k_range: tuple[float, float] = CONTOUR_K_RANGE, wall: str = ""):

    base = PRESETS[name].replace(payload_start=payload_start,
                                 **(WALL_ALTERNATIVES[wall] if wall else {}))
    return sweep(base, over={"k": panel_k(k_range)}, t_end=CONTOUR_T_END, variant=variant,
                 t_eval=panel_times(), workers=PANEL_WORKERS)


def panel_locking(name: str, *, variant: str, payload_start: str = "equilibrium",
                  k_range: tuple[float, float] = CONTOUR_K_RANGE,
                  wall: str = "") -> dict[str, np.ndarray]:
    """:func:`sweep_locking` of :func:`panel_sweep` (cached per process).

    Parameters
    ----------
    name : str
        One of :data:`decel.paper.presets.CONTOUR_PANELS` (a preset name).
    variant : str
        ``"paper"`` or ``"consistent"``.
    payload_start : str, optional
        ``"equilibrium"`` (default; the paper's ``z(0) = z_eq``) or ``"unloaded"``.
    k_range : tuple of float, optional
        The k axis's ends [N/m] (:func:`panel_k`); default ``CONTOUR_K_RANGE``.
    wall : str, optional
        A key of :data:`decel.contact.wall.WALL_ALTERNATIVES`, or "" (default) for the
        preset's wall (:func:`panel_sweep`).

    Returns
    -------
    dict of str to numpy.ndarray
        The phase measures keyed as the fields of
        :class:`~decel.analysis.locking.sweeps.Locking`, each of shape ``(N_K,)`` along
        :func:`panel_k`: times [s] (``ridge_container``, ``ridge_payload``,
        ``ridge_offset``, ``window_end``), correlations [-] and ``complete`` (bool).

    Raises
    ------
    ValueError
        For an argument not among the allowed values, or where a measure is undefined
        (:func:`~decel.analysis.locking.sweeps.sweep_locking`).

    Examples
    --------
    >>> m = panel_locking("contour-eps3500-H1", variant="paper")
    >>> m["ridge_offset"].shape, float(abs(m["ridge_offset"]).max())
    ((200,), 0.0)
    """
    panel_sweep(name, variant=variant, payload_start=payload_start,
                k_range=k_range, wall=wall)  # validates, runs once
    return _panel_locking(name, variant, payload_start, _k_range(k_range), wall)


@cache
def _panel_locking(name: str, variant: str, payload_start: str,
                   k_range: tuple[float, float] = CONTOUR_K_RANGE,
                   wall: str = "") -> dict[str, np.ndarray]:
    return sweep_locking(_panel_sweep(name, variant, payload_start, k_range, wall))
