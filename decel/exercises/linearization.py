"""Answer checkers of the chapter "Equilibrium and linearization" (book/linearization.ipynb).

- ``linearization-ex2``: the undamped payload-mode frequency [Hz] of the consistent model
  linearized about rest, for the parameters of Fig. diffgeomfluidB
  (:func:`decel.model.linearize.figure_params`);
- ``linearization-ex4``: the damping ratio [-] of that payload mode (consistent model,
  Fig. diffgeomfluidA parameters, ``alpha = 5`` N s/m, ``A = 0``).

Exercises 1 and 3 (derive, interpret) have no numeric answer. Every answer is computed by
:mod:`decel.model.linearize` when a value is checked.

Examples
--------
>>> from decel.exercises import check
>>> bool(check("linearization-ex2", payload_mode_hz("B")))
True
"""

from __future__ import annotations

import math

import numpy as np

from decel.exercises.base import Exercise
from decel.model import linearize as lin

__all__ = ["EXERCISES", "payload_mode_hz", "payload_damping_ratio"]

_EX4_ALPHA = 5.0  # payload damping of exercise 4 [N s/m]


def payload_mode_hz(figure_label: str) -> float:
    """Undamped payload-mode frequency [Hz] of the consistent linear model of a figure.

    The lower of the two undamped natural frequencies, ``min |Im lambda| / (2 pi)``, of
    :func:`decel.model.linearize.eigenvalues` for :func:`decel.model.linearize.figure_params`.

    Parameters
    ----------
    figure_label : str
        ``"A"``, ``"B"`` or ``"C"``, the paper's Fig. diffgeomfluidA/B/C.

    Returns
    -------
    float
        The payload-mode frequency [Hz].

    Examples
    --------
    >>> round(payload_mode_hz("B"), 2)
    6.78
    """
    w = lin.eigenvalues(lin.figure_params(figure_label), variant="consistent")
    return float(np.min(np.abs(w.imag)) / (2.0 * math.pi))


def payload_damping_ratio(figure_label: str, *, alpha: float) -> float:
    """Damping ratio ``-Re lambda / |lambda|`` [-] of the payload mode (consistent, ``A = 0``).

    ``alpha`` [N s/m] is the payload damping; the other parameters are those of
    :func:`decel.model.linearize.figure_params`.

    Parameters
    ----------
    figure_label : str
        ``"A"``, ``"B"`` or ``"C"``, the paper's Fig. diffgeomfluidA/B/C.
    alpha : float
        Payload damping [N s/m].

    Returns
    -------
    float
        The damping ratio of the eigenvalue of smallest modulus, clipped at 0 [-].

    Examples
    --------
    >>> round(payload_damping_ratio("A", alpha=5.0), 3)
    0.104
    """
    p = lin.figure_params(figure_label).replace(alpha=alpha)
    w = lin.eigenvalues(p, variant="consistent")
    slow = w[np.argmin(np.abs(w))]
    return float(max(-slow.real / abs(slow), 0.0))


EXERCISES = {
    "linearization-ex2": Exercise(
        answer=lambda: payload_mode_hz("B"),
        unit="Hz",
        rtol=0.01,
        hint="the suspension's linear stiffness is ks = -f'(z_eq) at f(z_eq) = m g, not k; "
             "the payload mode is the lower root of M m w^4 - (kc m + ks (M + m)) w^2 "
             "+ kc ks = 0 (consistent model), and f = w / (2 pi)",
    ),
    "linearization-ex4": Exercise(
        answer=lambda: payload_damping_ratio("A", alpha=_EX4_ALPHA),
        unit="-",
        rtol=0.02,
        hint="with the container held by the stiff ground the payload is a mass m on a "
             "spring ks with a damper alpha: zeta is close to alpha / (2 sqrt(ks m)); take "
             "the eigenvalue of smallest modulus and compute -Re(lambda) / |lambda|",
    ),
}
