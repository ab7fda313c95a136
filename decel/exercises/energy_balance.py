"""Answer checkers of the chapter "Energy balance" (book/energy_balance.ipynb).

Every answer is computed on demand with :func:`decel.simulate` and the chapter's figure
helpers from the inputs stated in the exercise; no result is written here.

- ``energy_balance-ex1`` (derive): the total dissipation rate [W] just after impact,
  preset "energy-balance", consistent variant;
- ``energy_balance-ex2`` (compute): the energy [J] dissipated by Stokes damping from the
  impact to the first lift-off, same drop;
- ``energy_balance-ex3`` (interpret): the largest change [J] of the paper variant's energy
  during the first contact with every damping term off (``A = Delta = alpha = delta = 0``).

Examples
--------
>>> from decel.exercises import check
>>> bool(check("energy_balance-ex2", EXERCISES["energy_balance-ex2"].answer()))
True
"""

from __future__ import annotations

import numpy as np

from decel.analysis.dissipation import dissipation_rates
from decel.exercises.base import Exercise
from decel.paper.presets import PRESETS as presets
from decel.solvers.drop import simulate

__all__ = ["EXERCISES", "EX_PRESET", "EX_T_END", "EX1_RTOL", "undamped_params", "first_lift"]

EX_PRESET = "energy-balance"  # the drop of every exercise [-]
EX_T_END = 0.03  # long enough for the first contact of the preset [s]
EX1_RTOL = 1e-3  # the Coulomb term is 0.2 % of the rate at impact: 1 % would hide it [-]


def undamped_params():
    """The preset of the exercises with every damping term off (exercise 3).

    Returns
    -------
    decel.model.params.DropParams
        Preset :data:`EX_PRESET` with ``A = Delta = alpha = delta = 0`` and an elastic wall
        stop (restitution 1): nothing dissipates.
    """
    return presets[EX_PRESET].replace(A=0.0, Delta=0.0, alpha=0.0, delta=0.0,
                                      wall_restitution=1.0)


def _run(params, variant: str):

    return simulate(params, t_end=EX_T_END, variant=variant)


def first_lift(r) -> float:
    """Time [s] of the first lift-off of a :class:`decel.solvers.drop.DropResult`.

    Parameters
    ----------
    r : decel.solvers.drop.DropResult
        The run.

    Returns
    -------
    float
        The time of its first ``lift`` event [s].

    Raises
    ------
    ValueError
        If the container has not lifted off by the end of the run.
    """
    lifts = [e.t for e in r.events if e.kind == "lift"]
    if not lifts:
        raise ValueError(f"t_end [s] = {float(r.t[-1])!r}: the container has not lifted off")
    return lifts[0]


def _ex1() -> float:

    r = _run(presets[EX_PRESET], "consistent")
    return float(dissipation_rates(r)["dissipated"][0])


def _ex2() -> float:

    r = _run(presets[EX_PRESET], "consistent")
    return float(np.interp(first_lift(r), r.t, r.energy["stokes"]))


def _ex3() -> float:
    r = _run(undamped_params(), "paper")
    sel = r.t <= first_lift(r)
    return float(np.max(np.abs(r.energy["total"][sel] - r.energy["total"][0])))


EXERCISES = {
    "energy_balance-ex1": Exercise(answer=_ex1, unit="W", rtol=EX1_RTOL, hint=(
        "Power = force times the velocity it opposes. Just after impact Z' = -V0 and "
        "z' = 0: only the ground terms A Z'^2 and Delta |Z'| are non-zero.")),
    "energy_balance-ex2": Exercise(answer=_ex2, unit="J", rtol=0.01, hint=(
        "Simulate the preset (consistent), find the first 'lift' event and read "
        "r.energy['stokes'] there (np.interp).")),
    "energy_balance-ex3": Exercise(answer=_ex3, unit="J", rtol=0.01, hint=(
        "With z = z_eq the reaction on the container is f(z_eq) = m g, so the paper's energy "
        "changes by W = m g (L0 - Z); it is largest at the deepest deflection.")),
}
