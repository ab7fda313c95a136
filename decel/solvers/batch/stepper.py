"""The vectorized Dormand-Prince 5(4) step, dense output and event sub-integration.

One NumPy call per Runge-Kutta stage for all lanes (columns) at once, with the tableau
and step-size control of :mod:`decel.solvers.stepper`; used by
:func:`decel.solvers.batch.lanes.run_lanes`,
:mod:`decel.solvers.batch.events` and :mod:`decel.solvers.batch.peaks`. Times in [s], states in the
SI
units of :mod:`decel.model.equations`.
"""

from __future__ import annotations

import numpy as np

from decel.solvers import stepper as _rk
from decel.solvers.batch.model import rhs

_A = [np.array(a) for a in _rk.DP_A]
_B = np.array(_rk.DP_B)
_E = np.array(_rk.DP_E)
_C = np.array(_rk.DP_C)
_P = np.array(_rk.DP_P)  # (7, 4)


_AM = np.zeros((6, 6))  # the tableau's A as a matrix (row s: the weights of stages 0..s-1)
for _s in range(1, 6):
    _AM[_s, :_s] = _A[_s]
_BM = np.array([_B[0], 0.0, _B[2], _B[3], _B[4], _B[5]])
_EM = np.array(_rk.DP_E)


def _step(y, f, h, p, mode, paper):
    """Vectorized Dormand-Prince step of sizes ``h`` (n,): (y_new, f_new, err, K).

    The stages live in one array ``K`` (7, state, lanes); each stage's combination
    ``sum_q A[s][q] K[q]`` is one matrix product instead of s NumPy calls.
    """
    K = np.empty((7,) + y.shape)
    K2 = K.reshape(7, -1)  # a view: row q is stage q, flattened
    K[0] = f
    for s in range(1, 6):
        dy = (_AM[s, :s] @ K2[:s]).reshape(y.shape)
        K[s] = rhs(y + h * dy, p, *mode, paper)
    y_new = y + h * (_BM @ K2[:6]).reshape(y.shape)
    K[6] = rhs(y_new, p, *mode, paper)
    err = h * (_EM @ K2).reshape(y.shape)
    return y_new, K[6], err, K


def _dense(y, K, h, s):
    """Dense output at fractions ``s`` (n,) of the steps."""
    w = (_P @ np.vstack([s, s**2, s**3, s**4]))  # (7, n)
    return y + h * np.einsum("qn,qjn->jn", w, np.asarray(K))


def _advance(y, f, t0, t1, h0, p, mode, paper, rtol, atol, max_step):
    """Error-controlled steps from ``t0`` to exactly ``t1`` per lane (no guards).

    The vectorized twin of the sub-integration :func:`decel.solvers.stepper.integrate_segment`
    makes to reach an event; returns the states at ``t1`` and the rhs evaluations used.
    """
    n = y.shape[1]
    y, f, t = y.copy(), f.copy(), t0.copy()
    h = np.minimum(h0, max_step)
    used = np.zeros(n, dtype=int)
    rejected = np.zeros(n, dtype=bool)
    live = t < t1
    while np.any(live):
        L = np.flatnonzero(live)
        hL = np.minimum(h[L], max_step)
        rem = t1[L] - t[L]
        last = hL >= rem * (1.0 - _rk.LAST_STEP_SLACK)
        hL = np.where(last, rem, hL)
        md = tuple(m[L] for m in mode)
        yn, fn, err, _ = _step(y[:, L], f[:, L], hL, p.take(L), md, paper)
        used[L] += 6
        en = np.sqrt(np.mean((err / (atol[:, L] + rtol * np.maximum(np.abs(y[:, L]),
                                                                    np.abs(yn)))) ** 2, axis=0))
        with np.errstate(divide="ignore"):
            grow = np.where(en > 0.0, _rk.SAFETY * en**_rk.ORDER_EXP, _rk.MAX_FACTOR)
        rej = en > 1.0
        h[L[rej]] = hL[rej] * np.maximum(_rk.MIN_FACTOR, grow[rej])
        acc = ~rej
        A = L[acc]
        y[:, A], f[:, A] = yn[:, acc], fn[:, acc]
        t[A] = np.where(last[acc], t1[A], t[A] + hL[acc])
        g = np.where(rejected[A], np.minimum(grow[acc], 1.0), np.minimum(grow[acc],
                                                                          _rk.MAX_FACTOR))
        h[A] = hL[acc] * g
        rejected[L[rej]] = True
        rejected[A] = False
        live = t < t1
    return y, used
