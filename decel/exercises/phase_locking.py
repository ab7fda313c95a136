"""Answer checkers of the chapter "Phase locking" (book/phase_locking.ipynb).

Every answer is computed on demand with :mod:`decel.analysis.locking`, :mod:`decel.springs` and
:func:`decel.simulate` from the inputs named here and quoted in the exercise texts.

Examples
--------
>>> from decel.exercises import check
>>> check("phase_locking-ex1", 0.5).correct
False
"""

from __future__ import annotations

import math

import numpy as np

from decel.analysis.locking import correlation, sweep_locking
from decel.exercises.base import Exercise
from decel.paper.contours import panel_times
from decel.paper.presets import CONTOUR_T_END
from decel.paper.presets import PRESETS as presets
from decel.solvers import simulate, sweep
from decel.springs import linear_stiffness

__all__ = ["EXERCISES", "EX1_SHIFT", "EX_PANEL", "EX3_K"]

EX1_SHIFT = 0.3  # time shift of exercise 1 as a fraction of the period [-]
EX_PANEL = "contour-eps3500-H1"  # the panel of exercises 2 to 4 (top left)
EX3_K = 2000.0  # spring stiffness of exercises 3 and 4 [N/m]
_EX1_SAMPLES = 20_001  # samples over the three periods of exercise 1 [-]
_EX1_PERIODS = 3  # whole periods of exercise 1 [-]
_EX2_T_END = 1e-4  # a short run: only the first sample is read [s]
_MS = 1e3  # seconds -> milliseconds [ms/s]


def _ex1() -> float:

    t = np.linspace(0.0, float(_EX1_PERIODS), _EX1_SAMPLES)  # period 1 s
    return correlation(t, np.sin(2 * np.pi * t), np.sin(2 * np.pi * (t - EX1_SHIFT)))


def _ex2() -> float:

    p = presets[EX_PANEL].replace(payload_start="unloaded")
    return float(simulate(p, t_end=_EX2_T_END, variant="paper").zddot[0])


def ex3_offset() -> float:
    """Ridge offset ``t_p - t_c`` [ms] of :data:`EX_PANEL` at :data:`EX3_K`, consistent."""
    s = sweep(presets[EX_PANEL], over={"k": [EX3_K]}, t_end=CONTOUR_T_END,
              t_eval=panel_times(), workers=1)
    return float(sweep_locking(s)["ridge_offset"][0]) * _MS


def _ex4() -> float:

    p = presets[EX_PANEL]
    ks = linear_stiffness(k=EX3_K, m=p.m, l0=p.l0, l1=p.l1, g=p.g)
    return 0.5 * math.pi * math.sqrt(p.m / ks) * _MS


EXERCISES = {
    "phase_locking-ex1": Exercise(answer=_ex1, unit="-", rtol=0.01, hint=(
        "Over whole periods the mean of sin(x) sin(x - phi) is cos(phi)/2 and the mean of "
        "sin^2 is 1/2; phi = 2 pi d / P.")),
    "phase_locking-ex2": Exercise(answer=_ex2, unit="m/s^2", rtol=0.01, hint=(
        "At z = 0 the springs are unloaded, f(0) = 0, and z' = 0: only -m g is left on the "
        "right of (M + m) z'' = ... ; mind the sign (upward positive).")),
    "phase_locking-ex3": Exercise(answer=ex3_offset, unit="ms", rtol=0.02, hint=(
        "decel.sweep(presets[...], over={'k': [2000.0]}, t_end=CONTOUR_T_END, "
        "t_eval=decel.paper.contours.panel_times()) then decel.analysis.locking.sweep_locking(...)"
        "['ridge_offset'], in ms.")),
    "phase_locking-ex4": Exercise(answer=_ex4, unit="ms", rtol=0.01, hint=(
        "A quarter period is (pi/2) sqrt(m / k_s) with k_s = -f'(z_eq) "
        "(decel.springs.linear_stiffness), not k.")),
}
