"""The ground tables' drops: the first impact of the base on each ground at the tables' V0.

Table "tab:title2" (peak payload acceleration) and Table "tab:title1" (synchronism) of the
paper, as printed (:data:`TABLE_PEAK_G`, :data:`TABLE_SYNCHRONISM`), and computed for the
grounds of :mod:`decel.analysis.ground` over the first impact (:func:`impact`): every cell is
one :func:`decel.simulate` (:func:`table_drops`, cached). Re-exported by :mod:`decel.paper.grounds`.
"""

from __future__ import annotations

import math
from functools import cache

import numpy as np

from decel import _validate as v
from decel.analysis.ground import GROUNDS, Ground, ground, on_ground
from decel.constants import G
from decel.model.params import DropParams
from decel.paper.presets import PRESETS
from decel.solvers.drop import SolverError, simulate

__all__ = ["default_base", "TABLE_V0", "TABLE_PEAK_G", "TABLE_SYNCHRONISM", "T_END", "RTOL",
           "impact", "peaks", "table_drops", "peak_table", "synchronism_table"]

T_END = 3.0  # longest run of a table drop [s]; the first impact ends at the next landing
RTOL = 1e-7  # relative tolerance of the table and calibration drops [-]
_BEFORE_TOUCH = 1e-6  # the first-impact run ends this long before the next landing [s]
_FINE_STEP = 5e-5  # largest step of the finely sampled drops [s]
TABLE_V0 = (2.0, 10.0, 15.0)  # impact speeds of the rows of both tables [m/s]
#: Table "tab:title2" as printed: peak payload |Z'' + z''| [g], rows V0, columns GROUNDS
TABLE_PEAK_G = np.array([[24.9, 18.3, 19.3, 8.39],
                         [105.0, 77.0, 54.2, 61.3],
                         [257.0, 159.0, 126.0, 142.0]])
#: Table "tab:title1" as printed: int_0^T Z' z' dt (units not printed), rows V0, cols GROUNDS
TABLE_SYNCHRONISM = np.array([[0.848, 47.7, 1.36, 24.2],
                              [-14.3, 49.3, 2.21, 29.9],
                              [-26.2, 50.4, 4.04, 30.8]])
for _table in (TABLE_PEAK_G, TABLE_SYNCHRONISM):
    _table.setflags(write=False)


def default_base() -> DropParams:
    """The base drop of the calibration: preset concrete-2m, payload from unloaded springs.

    Returns
    -------
    DropParams
        ``decel.presets["concrete-2m"]`` with ``payload_start="unloaded"`` (``z(0) = 0``);
        its ``V0`` [m/s] is replaced by each table's speed where it is used.
    """
    return PRESETS["concrete-2m"].replace(payload_start="unloaded")


def impact(params: DropParams, *, variant: str = "consistent") -> tuple[float, float]:
    """(peak payload ``max |Z'' + z''|`` over the first impact [m/s^2], synchronism [m^2/s]).
    The first impact lasts from ``t = 0`` until the container touches the ground again (or
    ``T_END``): a later landing is another impact, at another speed, so it does not belong
    to the row "V0" of Table "tab:title2" (in this model a later landing can give a larger
    payload peak, because the payload is then already oscillating). The synchronism
    ``int_0^T Z' z' dt`` is over the first payload oscillation (:mod:`decel.model.synchrony`; where
    that oscillation ends with the payload sticking, up to its second stop, see
    :func:`_stuck_synchronism`).
    NaN where the drop failed (the deflection reached ``L0``: no peak) or, for the
    synchronism, where the payload did not complete an oscillation.

    Parameters
    ----------
    params : DropParams
        The drop (its ground and ``V0`` [m/s] already set, e.g. by
        :func:`~decel.analysis.ground.on_ground`).
    variant : str, optional
        The model variant, ``"consistent"`` (default) or ``"paper"``.

    Returns
    -------
    peak : float
        Peak payload acceleration ``max |Z'' + z''|`` over the first impact [m/s^2]; NaN
        where the drop failed.
    synchronism : float
        ``int_0^T Z' z' dt`` over the first payload oscillation [m^2/s]; NaN where the
        drop failed or the payload did not complete an oscillation.

    Raises
    ------
    ValueError
        For an unknown ``variant``.

    Examples
    --------
    >>> peak, sync = impact(default_base().replace(V0=2.0))
    >>> bool(peak > 0.0), bool(sync < 0.0)
    (True, True)
    """
    v.choice("variant", variant, ("paper", "consistent"))
    try:
        r = simulate(params, t_end=T_END, variant=variant, rtol=RTOL)
    except SolverError:
        return math.nan, math.nan
    sync = math.nan if r.synchronism is None else float(r.synchronism)
    turns = [e.t for e in r.events if e.kind == "z-turn"]
    if r.synchronism is None and len(turns) >= 2:
        sync = _stuck_synchronism(params, turns[1], variant)
    touches = [e.t for e in r.events if e.kind == "touch" and e.t > 0.0]
    if touches:  # the refined peak of a run that stops just before the next landing
        r = simulate(params, t_end=touches[0] - _BEFORE_TOUCH, variant=variant, rtol=RTOL)
    return float(r.peak_payload_acceleration), sync


def _stuck_synchronism(params: DropParams, T: float, variant: str) -> float:
    """``int_0^T Z' z' dt`` [m^2/s] up to the second stop of the payload ``T`` [s].
    :mod:`decel.model.synchrony` counts sign changes of ``z'``; when the payload's second stop
    ends in sticking (``z' = 0`` from then on) it sees no second change and reports no
    value, although the oscillation is complete. Here the integral is a trapezoid sum over a
    finely sampled run (steps <= ``_FINE_STEP``), used only in that case.
    """
    r = simulate(params, t_end=T + _FINE_STEP, variant=variant, rtol=RTOL,
                 max_step=_FINE_STEP)
    keep = r.t <= T
    return float(np.trapezoid((r.Zdot * r.zdot)[keep], r.t[keep]))


def _impacts(params: DropParams, variant: str) -> np.ndarray:
    """``impact`` at each V0 of the tables: array (len(TABLE_V0), 2) [g, m^2/s]."""
    out = np.array([impact(params.replace(V0=V0), variant=variant) for V0 in TABLE_V0])
    out[:, 0] /= G
    return out


def peaks(base: DropParams, ground: Ground, *, variant: str = "consistent") -> np.ndarray:
    """First-impact peak payload ``max |Z'' + z''|`` [g] of ``base`` on ``ground`` at the V0
    of the tables (:func:`impact`; NaN where the drop failed).

    Parameters
    ----------
    base : DropParams
        The base drop (on concrete).
    ground : Ground
        The ground to put it on (:func:`~decel.analysis.ground.on_ground`).
    variant : str, optional
        The model variant, ``"consistent"`` (default) or ``"paper"``.

    Returns
    -------
    numpy.ndarray
        Peaks [g] (``G`` = 9.81 m/s^2), shape ``(len(TABLE_V0),)`` = (3,), one per V0 of
        ``TABLE_V0``.

    Examples
    --------
    >>> p = peaks(default_base(), Ground(name="concrete"))
    >>> p.shape, bool(p[0] < p[1] < p[2])
    ((3,), True)
    """
    return _impacts(on_ground(base, ground), variant)[:, 0]


@cache
def table_drops(grounds: tuple[Ground, ...] | None = None, *, base: DropParams | None = None,
                variant: str = "consistent") -> np.ndarray:
    """:func:`impact` of every cell of both tables (cached): array (V0, ground, 2) [g, m^2/s].
    ``grounds`` defaults to the calibrated ones (:func:`ground`), ``base`` to
    :func:`default_base`. Each drop is a :func:`decel.simulate` (not one :func:`decel.sweep`:
    the first-impact window ends at a different time in every drop).

    Parameters
    ----------
    grounds : tuple of Ground or None, optional
        The grounds of the columns; None (default) for the calibrated ones
        (:func:`~decel.analysis.ground.ground` of each of ``GROUNDS``).
    base : DropParams or None, optional
        The base drop; None (default) for :func:`default_base`.
    variant : str, optional
        The model variant, ``"consistent"`` (default) or ``"paper"``.

    Returns
    -------
    numpy.ndarray
        Read-only array of shape ``(len(TABLE_V0), len(grounds), 2)``: ``[..., 0]`` the
        first-impact peak payload acceleration [g], ``[..., 1]`` the synchronism [m^2/s]
        (NaN where undefined, see :func:`impact`).
    """
    base = default_base() if base is None else base
    if grounds is None:
        grounds = tuple(ground(n) for n in GROUNDS)
    out = np.stack([_impacts(on_ground(base, g), variant) for g in grounds], axis=1)
    out.setflags(write=False)
    return out


def peak_table(grounds: tuple[Ground, ...] | None = None, *, base: DropParams | None = None,
               variant: str = "consistent") -> np.ndarray:
    """Table "tab:title2" computed: first-impact peak payload acceleration [g], rows V0,
    columns grounds (:func:`table_drops`).

    Parameters
    ----------
    grounds : tuple of Ground or None, optional
        The grounds of the columns; None (default) for the calibrated ones
        (:func:`~decel.analysis.ground.ground` of each of ``GROUNDS``).
    base : DropParams or None, optional
        The base drop; None (default) for :func:`default_base`.
    variant : str, optional
        The model variant, ``"consistent"`` (default) or ``"paper"``.

    Returns
    -------
    numpy.ndarray
        Peaks [g], shape ``(len(TABLE_V0), len(grounds))`` (NaN where the drop failed).
    """
    return table_drops(grounds, base=base, variant=variant)[:, :, 0]


def synchronism_table(grounds: tuple[Ground, ...] | None = None, *,
                      base: DropParams | None = None, variant: str = "consistent") -> np.ndarray:
    """Table "tab:title1" computed: ``int_0^T Z' z' dt`` [m^2/s] (NaN: no full oscillation).

    Parameters
    ----------
    grounds : tuple of Ground or None, optional
        The grounds of the columns; None (default) for the calibrated ones
        (:func:`~decel.analysis.ground.ground` of each of ``GROUNDS``).
    base : DropParams or None, optional
        The base drop; None (default) for :func:`default_base`.
    variant : str, optional
        The model variant, ``"consistent"`` (default) or ``"paper"``.

    Returns
    -------
    numpy.ndarray
        Synchronism [m^2/s], shape ``(len(TABLE_V0), len(grounds))``, rows V0, columns
        grounds (:func:`table_drops`).
    """
    return table_drops(grounds, base=base, variant=variant)[:, :, 1]
