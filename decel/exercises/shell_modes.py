"""Answer checkers of the chapter "Shell modes of the container" (book/shell_modes.ipynb).

- ``shell_modes-ex1`` (derive): the upper membrane root ``Omega`` [-] of mode n = 2 at
  nu = 0.35, from the closed form of the membrane limit ``tau -> 0``;
- ``shell_modes-ex2`` (compute): the lowest (flexural) frequency [Hz] of mode n = 2 of the
  paper's shell geometry made of data-sheet acrylic, E = 3.0 GPa, classical theory;
- ``shell_modes-ex4`` (interpret): the Young's modulus [Pa] the fitted prefactor of Table
  "tab:eee" would mean with the printed rho, nu and R = 0.12 m.

Every answer is computed by :mod:`decel` when a value is checked.

Examples
--------
>>> from decel.exercises import check
>>> bool(check("shell_modes-ex1", 1.0))
False
"""

from __future__ import annotations

from decel.exercises.base import Exercise
from decel.paper.claims.part1 import shell_table_changed
from decel.paper.presets import PRINTED_SHELL as S
from decel.shell import dimensionless_roots, frequency_prefactor, mode_frequencies

__all__ = ["EXERCISES", "DATASHEET_E", "EX1_MODE", "EX1_NU", "EX2_MODE"]

DATASHEET_E = 3.0e9  # Young's modulus of cast acrylic, mid data-sheet range 2.8-3.3 GPa [Pa]
EX1_MODE = 2  # mode index of exercise 1 [-]
EX1_NU = 0.35  # Poisson ratio of exercise 1 [-]
EX2_MODE = 2  # mode index of exercise 2 [-]


def _ex1() -> float:

    return float(dimensionless_roots(EX1_MODE, nu=EX1_NU, thickness=0.0)[1])


def _ex2() -> float:

    f = mode_frequencies(EX2_MODE, E=DATASHEET_E, rho=S["rho"], nu=S["nu"], R=S["R"], h=S["h"],
                         theory="classical")
    return float(f[0])


def _ex4() -> float:

    fitted = shell_table_changed()[1]
    printed = frequency_prefactor(E=S["E"], rho=S["rho"], nu=S["nu"], R=S["R"])
    return float(S["E"] * (fitted / printed) ** 2)  # the prefactor scales as sqrt(E)


EXERCISES = {
    "shell_modes-ex1": Exercise(
        answer=_ex1, unit="-", rtol=1e-3,
        hint="set tau = 0: the quadratic in Omega^2 has b = 1 + 3 nu + L and "
             "c = (1 - nu^2)(L - 2) with L = n (n + 1); take the larger root, then its "
             "square root.",
    ),
    "shell_modes-ex2": Exercise(
        answer=_ex2, unit="Hz", rtol=0.01,
        hint="f = Omega c_p / (2 pi R) with c_p = sqrt(E / (rho (1 - nu^2))); the lowest root "
             "of n = 2 with tau = h^2 / (12 R^2); decel.shell.mode_frequencies does it.",
    ),
    "shell_modes-ex4": Exercise(
        answer=_ex4, unit="Pa", rtol=0.02,
        hint="the prefactor is sqrt(E / (rho (1 - nu^2))) / (2 pi R): it scales as sqrt(E), so "
             "E scales as the square of the ratio fitted / printed prefactor.",
    ),
}
