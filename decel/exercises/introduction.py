"""Answer checkers of the exercises of the introduction (``introduction-ex1`` ...).

Every answer is computed by ``decel`` when asked for; the drop is the paper's energy-balance
example (``decel.presets["energy-balance"]``: M = 1 kg, m = 0.5 kg, k = 1200 N/m, l0 = l1 =
0.09 m, impact after a 2 m fall).

Examples
--------
>>> from decel.exercises import check
>>> bool(check("introduction-ex1", 1.0))
False
"""

from __future__ import annotations

from dataclasses import replace

from decel.exercises.base import Exercise
from decel.model.params import impact_speed
from decel.paper.presets import PRESETS as presets
from decel.solvers import simulate
from decel.springs import equilibrium_small_limits

__all__ = ["EXERCISES", "SOFT_K", "DROP_HEIGHT", "T_END"]

DROP_HEIGHT = 2.0  # drop height of exercises 1 and 2 [m]
SOFT_K = 600.0  # the softer spring of exercise 3 [N/m]
T_END = 0.3  # simulated time of exercise 3 [s]


def _impact_speed() -> float:

    return impact_speed(DROP_HEIGHT)


def _energy_to_absorb() -> float:

    p = presets["energy-balance"]
    return 0.5 * (p.M + p.m) * impact_speed(DROP_HEIGHT, p.g) ** 2


def _soft_peak_g() -> float:

    p = replace(presets["energy-balance"], k=SOFT_K)
    r = simulate(p, t_end=T_END, variant="consistent")
    return r.peak_payload_acceleration / p.g


def _sag_leading_order() -> float:

    p = presets["energy-balance"]
    return equilibrium_small_limits(k=p.k, m=p.m, l0=p.l0, l1=p.l1, g=p.g)[1]


EXERCISES = {
    "introduction-ex1": Exercise(
        answer=_impact_speed, unit="m/s", rtol=0.01,
        hint="energy conservation in a drag-free fall: m g H = m V0^2 / 2."),
    "introduction-ex2": Exercise(
        answer=_energy_to_absorb, unit="J", rtol=0.01,
        hint="the container and the payload both arrive at V0; count both masses."),
    "introduction-ex3": Exercise(
        answer=_soft_peak_g, unit="g", rtol=0.02,
        hint="simulate replace(presets['energy-balance'], k=600.0) with variant='consistent' "
             "and divide peak_payload_acceleration by g."),
    "introduction-ex4": Exercise(
        answer=_sag_leading_order, unit="m", rtol=0.005,
        hint="with l1 = l0 the linear term of f(z) vanishes; balance the cubic term "
             "-2 k z^3 / l0^2 against m g (z is negative)."),
}
