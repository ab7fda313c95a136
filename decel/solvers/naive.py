"""The naive way, kept for comparison: ``solve_ivp`` with ``sign()`` terms and no events.

Coulomb friction and the contact switch evaluated inside one right-hand side make the
integrand discontinuous wherever a velocity crosses zero. While a body is held by friction
its velocity hovers at zero, ``sign()`` flips at every step and the error control shrinks the
step until the jump fits in the absolute tolerance: plain ``solve_ivp`` then crawls.
:func:`decel.simulate` avoids this with events (:mod:`decel.model.events`);
``python -m decel.bench --naive SPAN`` and the chapter "The coupled model" time the two.
"""

from __future__ import annotations

import numpy as np
from scipy.integrate import solve_ivp

from decel import _validate as v
from decel.model.equations import Mode, rhs
from decel.model.params import DropParams
from decel.solvers.drop import initial_state

__all__ = ["solve_with_sign"]


def solve_with_sign(params: DropParams, *, t_span: float, rtol: float = 1e-8,
                    atol: float = 1e-11):
    """Integrate a drop with ``scipy.integrate.solve_ivp`` (RK45), signs inside the rhs.

    Parameters
    ----------
    params : DropParams
        The drop (consistent variant; the state of :func:`decel.solvers.drop.initial_state`).
    t_span : float
        Simulated span [s], > 0. Keep it short: a stuck body needs steps of ~1e-11 s.
    rtol : float
        Relative tolerance [-].
    atol : float
        Absolute tolerance, the same for every state component [SI units of each].

    Returns
    -------
    scipy.integrate.OdeResult
        ``solve_ivp``'s result (``t``, ``y``, ``nfev``, ``status``).

    Examples
    --------
    >>> import decel
    >>> sol = solve_with_sign(decel.presets["energy-balance"], t_span=1e-4)
    >>> sol.status
    0
    """
    if not isinstance(params, DropParams):
        raise ValueError(f"params = {params!r}: must be a decel.DropParams")
    t_span = v.positive("t_span", t_span, "s")
    rtol = v.in_range("rtol", rtol, 0.0, 0.1, "-")
    atol = v.positive("atol", atol, "SI")
    p = params

    def fun(t, y):
        Z, Zd, z, zd = y[:4]
        contact = 0.0 <= Z <= p.L0
        mode = Mode(contact, 1, int(np.sign(Zd)) or 1, int(np.sign(zd)) or 1)
        return rhs(t, list(y), p, mode, "consistent")

    return solve_ivp(fun, (0.0, t_span), initial_state(p), rtol=rtol, atol=atol)
