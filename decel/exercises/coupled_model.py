"""Answer checkers of the chapter "The coupled impact model" (book/coupled_model.ipynb).

- ``coupled_model-ex2``: the impact speed [m/s] of the whole container (2.516 kg, no
  payload motion) after a 2 m fall with quadratic air drag of drag coefficient
  ``C_D = 0.47`` on the printed equatorial radius 0.16 m (:func:`drag_impact_speed`);
- ``coupled_model-ex3``: the coupling work [J] of the paper variant, fitted concrete set,
  at the apex of the first bounce (:func:`coupling_work_at_apex`);
- ``coupled_model-ex4``: the largest payload friction ``delta`` [N] for which the paper
  variant's payload, started with unloaded springs, moves at all (:func:`paper_release_delta`).

Exercise 1 (derive) has no numeric answer. Every answer is computed by ``decel`` when a value
is checked.

Examples
--------
>>> from decel.exercises import check
>>> bool(check("coupled_model-ex4", paper_release_delta()))
True
"""

from __future__ import annotations

import math

import numpy as np

from decel import _validate as v
from decel.analysis.phases import crossings
from decel.constants import RHO_AIR
from decel.exercises.base import Exercise
from decel.figures.concrete import R_PERP
from decel.paper.presets import PresetMap
from decel.solvers.drop import simulate

__all__ = ["EXERCISES", "R_PERP", "air_drag", "drag_impact_speed", "coupling_work_at_apex",
           "paper_release_delta"]

_EX2_CD = 0.47  # drag coefficient of exercise 2, a smooth sphere at Re ~ 1e4..1e5 [-]
_EX2_H = 2.0  # drop height of exercise 2 [m]
_V_START = 1e-9  # downward speed at release, > 0 as DropParams requires [m/s]
_APEX_SPAN = 1.0  # simulated span that holds the first apex of the concrete drop [s]
_APEX_STEP = 1e-3  # largest step, so that linear interpolation of W is accurate in flight [s]


def air_drag(*, C_D: float, R: float = R_PERP, rho: float = RHO_AIR) -> float:
    """The paper's quadratic air-drag coefficient ``B_a = rho C_D pi R^2 / 2`` [kg/m].

    ``C_D`` [-] drag coefficient, ``R`` [m] radius of the frontal area, ``rho`` [kg/m^3].

    Parameters
    ----------
    C_D : float
        Drag coefficient, > 0 [-].
    R : float, optional
        Radius of the frontal area, > 0 [m]; default :data:`R_PERP` (0.16 m).
    rho : float, optional
        Density of the air, > 0 [kg/m^3]; default :data:`decel.constants.RHO_AIR` (1.2).

    Returns
    -------
    float
        The drag coefficient ``B_a`` [kg/m].

    Examples
    --------
    >>> round(air_drag(C_D=0.47), 5)
    0.02268
    """
    C_D = v.positive("C_D", C_D, "-")
    R = v.positive("R", R, "m")
    rho = v.positive("rho", rho, "kg/m^3")
    return rho * C_D * math.pi * R * R / 2.0


def drag_impact_speed(*, C_D: float, H: float) -> float:
    """Impact speed [m/s] of the whole concrete-drop container (container + payload mass,
    no payload motion) released at rest ``H`` [m] above the ground, with ``B_a`` of
    :func:`air_drag` for ``C_D`` [-]; from :func:`decel.simulate` (the ``touch`` event).

    Parameters
    ----------
    C_D : float
        Drag coefficient, > 0 [-].
    H : float
        Release height of the container's lowest point above the ground, > 0 [m].

    Returns
    -------
    float
        The downward speed at the first touch-down [m/s].

    Examples
    --------
    >>> round(drag_impact_speed(C_D=1e-12, H=2.0), 4)   # no drag: sqrt(2 g H)
    6.2642
    """
    H = v.positive("H", H, "m")
    base = PresetMap()["concrete-2m"]
    p = base.replace(M=base.M + base.m, payload=False, gap=H, V0=_V_START, A=0.0, Delta=0.0,
                     Ba=air_drag(C_D=C_D))
    r = simulate(p, t_end=math.sqrt(2.0 * H / p.g) * 2.0)
    t_touch = next(e.t for e in r.events if e.kind == "touch")
    i = int(np.searchsorted(r.t, t_touch))
    return float(-r.Zdot[i])


def coupling_work_at_apex() -> float:
    """Coupling work ``W`` [J] of the paper variant (fitted concrete set, preset start) at
    the first maximum of ``Z`` after the impact (:mod:`decel.model.energy`); dense samples
    (``max_step`` 1 ms), since a free flight is otherwise taken in a few long steps.

    Returns
    -------
    float
        The coupling work at the apex [J] (negative: the container has risen above ``L0``).
    """
    r = simulate(PresetMap()["concrete-2m"], t_end=_APEX_SPAN, variant="paper",
                 max_step=_APEX_STEP)
    t_apex = float(crossings(r.t, r.Zdot, -1)[0])
    return float(np.interp(t_apex, r.t, r.energy["coupling_work"]))


def paper_release_delta() -> float:
    """Largest ``delta`` [N] for which the paper variant's payload leaves ``z = 0``: the
    printed payload equation is autonomous, so with unloaded springs (``f(0) = 0``) the
    Coulomb force can hold it iff ``delta >= m g``; the answer is ``m g`` of the fitted set.

    Returns
    -------
    float
        ``m g`` of the fitted set [N].
    """
    p = PresetMap()["concrete-2m"]
    return p.m * p.g


EXERCISES = {
    "coupled_model-ex2": Exercise(
        answer=lambda: drag_impact_speed(C_D=_EX2_CD, H=_EX2_H), unit="m/s", rtol=1e-3,
        hint="B_a = rho C_D pi R^2 / 2 with R = 0.16 m and rho = 1.2 kg/m^3; the falling "
             "mass is M + m = 2.516 kg; with drag the speed after a fall H is "
             "v_t sqrt(1 - exp(-2 g H / v_t^2)), v_t = sqrt((M + m) g / B_a)",
    ),
    "coupled_model-ex3": Exercise(
        answer=coupling_work_at_apex, unit="J", rtol=1e-3,
        hint="in the paper variant the payload is held at z_eq by its friction, so f(z) = m g "
             "throughout and W = -int f Z' dt = -m g (Z - Z(0)); take Z at the apex (negative W)",
    ),
    "coupled_model-ex4": Exercise(
        answer=paper_release_delta, unit="N", rtol=1e-3,
        hint="at z = 0 the printed payload equation reads (M + m) z'' = -m g - delta sign(z'): "
             "friction can hold the payload if delta is at least the net force it must balance",
    ),
}
