"""How a drop's wall strike moves with the wall law: the payload's peak over restitution and
contact stiffness, beside the free-strike estimate ``v_in sqrt(k_wall / m) f(e)``
(:func:`decel.contact.wall.free_strike_peak`).
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from decel.constants import G
from decel.contact.wall import book_wall, free_strike_peak, free_strike_restitution
from decel.model.params import DropParams
from decel.solvers.drop import simulate
from decel.solvers.sweeps import sweep

__all__ = ["StrikeMap", "strike_map", "book_wall_point", "T_STRIKE"]

T_STRIKE = 0.3  # simulated time of each drop of a strike map [s]


@dataclass(frozen=True)
class StrikeMap:
    """The payload's peak over a grid of wall laws (arrays of shape ``(n_k, n_e)``).

    Attributes
    ----------
    restitution : numpy.ndarray
        The restitutions, shape ``(n_e,)`` [-].
    stiffness : numpy.ndarray
        The contact stiffnesses, shape ``(n_k,)`` [N/m].
    peak_g : numpy.ndarray
        Peak payload acceleration of the whole drop [g].
    strike_speed : numpy.ndarray
        The fastest strike's impact speed [m/s] (0 without a strike).
    estimate_g : numpy.ndarray
        The free-strike estimate ``v_in sqrt(k_wall / m) f(e) / g`` [g] at that speed.
    """

    restitution: np.ndarray
    stiffness: np.ndarray
    peak_g: np.ndarray
    strike_speed: np.ndarray
    estimate_g: np.ndarray


def strike_map(base: DropParams, *, restitutions: Sequence[float],
               stiffnesses: Sequence[float], t_end: float = T_STRIKE) -> StrikeMap:
    """The drop ``base`` (consistent variant) on the restitution wall law over a grid.

    Parameters
    ----------
    base : DropParams
        The drop (its wall law is replaced by ``"restitution"``).
    restitutions : sequence of float
        Restitutions [-], each in [0.05, 1].
    stiffnesses : sequence of float
        Contact stiffnesses ``k_wall`` [N/m], each > 0.
    t_end : float, optional
        Simulated time [s]; default :data:`T_STRIKE`.

    Returns
    -------
    StrikeMap
        Peaks [g], strike speeds [m/s] and free-strike estimates [g].

    Examples
    --------
    >>> import decel
    >>> sm = strike_map(decel.presets["concrete-2m"], restitutions=[0.5], stiffnesses=[1e6])
    >>> bool(sm.peak_g[0, 0] > 100.0)
    True
    """
    e = np.asarray(restitutions, dtype=float)
    k = np.asarray(stiffnesses, dtype=float)
    p = base.replace(wall_law="restitution")
    s = sweep(p, over={"k_wall": k.tolist(), "wall_restitution": e.tolist()}, t_end=t_end)
    peak = np.asarray(s.peak_payload_acceleration) / G
    speed = np.asarray(s.fastest_strike, dtype=float)
    speed = np.where(np.isfinite(speed), speed, 0.0)
    f = np.array([free_strike_peak(float(x)) for x in e])
    est = speed * np.sqrt(k[:, None] / p.m) * f[None, :] / G
    return StrikeMap(restitution=e, stiffness=k, peak_g=peak, strike_speed=speed,
                     estimate_g=est)


def book_wall_point(base: DropParams, *, t_end: float = T_STRIKE) -> tuple[float, float]:
    """The drop ``base`` on the book's earlier Hunt-Crossley wall
    (:data:`decel.contact.wall.BOOK_WALL`): the restitution of its fastest strike [-] and
    its peak payload acceleration [g].

    Hunt and Crossley's ``k d + c d d'`` is the restitution law with ``chi = c v_in / k``,
    so its restitution at the strike speed is
    :func:`decel.contact.wall.free_strike_restitution` of that ``chi``.

    Parameters
    ----------
    base : DropParams
        The drop.
    t_end : float, optional
        Simulated time [s]; default :data:`T_STRIKE`.

    Returns
    -------
    tuple of float
        ``(restitution [-], peak [g])``; the restitution is NaN if it never strikes.
    """
    p = book_wall(base)
    r = simulate(p, t_end=t_end)
    speeds = [e.speed for e in r.events if e.kind == "wall" and e.speed]
    e = (free_strike_restitution(p.c_wall * max(speeds) / p.k_wall) if speeds
         else float("nan"))
    return e, r.peak_payload_acceleration / G
