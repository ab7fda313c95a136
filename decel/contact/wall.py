"""The payload-wall contact from a measurable coefficient of restitution.

The wall law ``"restitution"`` of :class:`decel.model.params.DropParams` is Hunt and
Crossley's form with a linear spring,

``F = k d (1 + chi d' / v_in)``,

where ``d`` [m] is the penetration, ``k`` [N/m] the contact stiffness (``k_wall``) and
``v_in`` [m/s] the impact speed of the current strike (the engine keeps it as
``Mode.strike``). Lankarani and Nikravesh (1990, J. Mech. Des. 112, 369) derived
``chi = 3 (1 - e^2) / 4`` for the Hertz exponent 3/2 and restitution ``e`` near 1; it drifts
at low ``e`` (Flores et al. 2011, Mech. Mach. Theory 46, 1359) and is not the value for a
linear spring. Scaling ``d = v_in sqrt(m / k) x`` and ``t = sqrt(m / k) tau`` turns a free
strike into ``x'' = -x (1 + chi x')`` with ``x(0) = 0``, ``x'(0) = 1``: its restitution
``-x'(end)`` depends on ``chi`` alone, whatever the mass, the stiffness and the speed.
Its first integral, ``u du / (1 + chi u) = -x dx`` with ``u = x'``, taken from entry
(``x = 0``, ``u = 1``) to exit (``x = 0``, ``u = -e``), gives the restitution in closed form:

``chi (1 + e) = ln((1 + chi) / (1 - chi e))``, with ``0 <= chi < 1 / e``

(the force ``k d (1 + chi u)`` stays compressive, since ``u >= -e > -1 / chi``).
:func:`damping_factor` solves it for the ``chi`` of a requested ``e`` (so the law returns
``e`` at every speed), :func:`free_strike_restitution` integrates the strike as a check, and
:func:`lankarani_nikravesh` gives the published estimate beside it.
"""

from __future__ import annotations

import math
from dataclasses import replace
from functools import lru_cache
from types import MappingProxyType

import numpy as np
from scipy.integrate import solve_ivp
from scipy.optimize import brentq

from decel import _validate as v

__all__ = ["damping_factor", "free_strike_restitution", "lankarani_nikravesh",
           "RESTITUTION_RANGE", "BOOK_WALL", "book_wall", "WALL_ALTERNATIVES",
           "free_strike_peak"]

#: the restitutions the law is set up for [-] (below 0.05 the damping grows without bound)
RESTITUTION_RANGE = (0.05, 1.0)
#: the wall law of the book's earlier editions (Hunt and Crossley with a constant damping;
#: the paper gives none), kept as a named entry so that every before/after is computed:
#: the fields of :class:`decel.model.params.DropParams` it sets
BOOK_WALL = MappingProxyType({"wall_law": "hunt-crossley", "k_wall": 1.0e6, "c_wall": 1.0e5})
#: plausible walls around the default (restitution 0.5, ``k_wall`` = 1e6 N/m), one change at
#: a time, and the book's earlier law: name -> the fields of
#: :class:`decel.model.params.DropParams` it sets (the wall readings of the ledger,
#: :mod:`decel.paper.claims.walls`)
WALL_ALTERNATIVES = MappingProxyType({
    "restitution 0.2": MappingProxyType({"wall_law": "restitution", "wall_restitution": 0.2}),
    "restitution 0.8": MappingProxyType({"wall_law": "restitution", "wall_restitution": 0.8}),
    "stiffness x0.1": MappingProxyType({"k_wall": 1.0e5}),
    "stiffness x10": MappingProxyType({"k_wall": 1.0e7}),
    "book's Hunt-Crossley": BOOK_WALL,
})
_EPS_POLE = 1e-14  # distance of the upper end from the pole chi = 1 / e [-]


def _scaled_strike(chi: float):
    """The scaled free strike ``x'' = -x (1 + chi x')``, ``x(0) = 0``, ``x'(0) = 1``, up to
    the penetration's return to zero (scipy's result, with its dense output)."""

    def rhs(t, y):
        return [y[1], -y[0] * (1.0 + chi * y[1])]

    def back(t, y):
        return y[0]

    back.terminal, back.direction = True, -1.0
    return solve_ivp(rhs, (0.0, 50.0), [0.0, 1.0], events=back, rtol=1e-11, atol=1e-13,
                     first_step=1e-6, max_step=0.01, dense_output=True)


def free_strike_restitution(chi: float) -> float:
    """Restitution [-] of a free strike on ``F = k d (1 + chi d' / v_in)``.

    Parameters
    ----------
    chi : float
        Damping factor [-], >= 0.

    Returns
    -------
    float
        ``-x'`` when the penetration returns to zero, for ``x'' = -x (1 + chi x')``,
        ``x(0) = 0``, ``x'(0) = 1`` [-] (0 if the wall holds the payload).

    Examples
    --------
    >>> free_strike_restitution(0.0)      # no damping: elastic
    1.0
    """
    chi = v.nonnegative("chi", chi, "-")
    if chi == 0.0:
        return 1.0
    sol = _scaled_strike(chi)
    if sol.t_events[0].size == 0:
        return 0.0  # the wall kept the payload (no rebound within 50 time units)
    return float(-sol.y_events[0][0][1])


@lru_cache(maxsize=256)
def free_strike_peak(restitution: float) -> float:
    """Peak force of a free strike on the ``"restitution"`` law, over ``v_in sqrt(k m)`` [-].

    In the scaled strike ``x'' = -x (1 + chi x')`` the force is ``x (1 + chi x')``; a strike
    of a mass ``m`` [kg] at ``v_in`` [m/s] on stiffness ``k`` [N/m] peaks at
    ``v_in sqrt(k m)`` times this factor, so its peak acceleration is
    ``v_in sqrt(k / m)`` times it. A lossier wall stops the payload in a shorter depth, and
    its damping force peaks early: the factor rises as the restitution falls (1 at e = 1,
    about 1.03 at 0.5, 1.42 at 0.2).

    Parameters
    ----------
    restitution : float
        Coefficient of restitution ``e`` [-], in [0.05, 1].

    Returns
    -------
    float
        ``max x (1 + chi x')`` over the strike [-].

    Examples
    --------
    >>> free_strike_peak(1.0)
    1.0
    """
    chi = damping_factor(restitution)
    if chi == 0.0:
        return 1.0
    sol = _scaled_strike(chi)
    t = np.linspace(0.0, sol.t[-1], 20001)
    x, u = sol.sol(t)
    return float(np.max(x * (1.0 + chi * u)))


@lru_cache(maxsize=4096)
def damping_factor(restitution: float) -> float:
    """The damping factor ``chi`` [-] of the ``"restitution"`` wall law for ``restitution``.

    Parameters
    ----------
    restitution : float
        Coefficient of restitution ``e`` [-], in [0.05, 1].

    Returns
    -------
    float
        The root of ``chi (1 + e) = ln((1 + chi) / (1 - chi e))`` in ``(0, 1 / e)`` (0 for
        ``e = 1``), so that :func:`free_strike_restitution` ``(chi) = e`` [-].

    Raises
    ------
    ValueError
        For a restitution outside [0.05, 1].

    Examples
    --------
    >>> chi = damping_factor(0.5)
    >>> round(free_strike_restitution(chi), 8)
    0.5
    """
    e = v.in_range("restitution", restitution, RESTITUTION_RANGE[0] - 1e-12,
                   RESTITUTION_RANGE[1] + 1e-12, "-")
    if e >= 1.0:
        return 0.0

    def excess(chi):  # first integral of the strike, zero at the requested e
        return math.log1p(chi) - math.log1p(-chi * e) - chi * (1.0 + e)

    # half the small-chi root 3 (1 - e^2) / (2 (1 + e^3)) of the excess's cubic expansion,
    # where the excess is still negative
    low = 0.75 * (1.0 - e * e) / (1.0 + e ** 3)
    return brentq(excess, low, (1.0 - _EPS_POLE) / e, xtol=1e-15)


def lankarani_nikravesh(restitution: float) -> float:
    """Lankarani and Nikravesh's damping factor ``3 (1 - e^2) / 4`` [-] (Hertz exponent 3/2,
    ``e`` near 1), for comparison with :func:`damping_factor`.

    Parameters
    ----------
    restitution : float
        Coefficient of restitution ``e`` [-], in (0, 1].

    Returns
    -------
    float
        ``chi`` [-].

    Examples
    --------
    >>> lankarani_nikravesh(0.5)
    0.5625
    """
    e = v.in_range("restitution", restitution, 0.0, 1.0 + 1e-12, "-")
    return 0.75 * (1.0 - e * e)


def book_wall(p):
    """``p`` with the wall law of the book's earlier editions (:data:`BOOK_WALL`).

    Parameters
    ----------
    p : DropParams
        A drop.

    Returns
    -------
    DropParams
        ``dataclasses.replace(p, **BOOK_WALL)``.

    Examples
    --------
    >>> from decel.model.params import DropParams
    >>> book_wall(DropParams()).wall_law
    'hunt-crossley'
    """
    return replace(p, **BOOK_WALL)
