"""Tests of decel.solvers.stepper: the compiled Dormand-Prince 5(4) step and event location.

The stepper integrates the drop's own right-hand side, so it is tested on a drop with a
closed form: an empty container held in ground contact by a linear law (``a = b = 0``,
``K > 0``, no damping or friction) oscillates harmonically about ``Z_eq = L0 - M g / K``.
Checked: the closed form, the fifth order of the step and the fourth of its dense output, the
step sequence of scipy's RK45 (same tableau, error norm and controller), Brent's root on the
interpolant against scipy's ``brentq``, and the grazing check (a guard positive at both ends
of a step that dips below zero inside it).
"""

from __future__ import annotations

import math

import numpy as np
import pytest
from scipy.integrate import solve_ivp
from scipy.optimize import brentq

from decel.model.equations import Mode, rhs, rhs_into
from decel.model.events import EventKind, guard_at
from decel.model.layout import N_STATE, State, param_record
from decel.model.params import DropParams
from decel.solvers.settings import SETTINGS
from decel.solvers.stepper import (
    DP_A,
    DP_B,
    DP_C,
    dip_on_step,
    dp_dense,
    dp_step,
    error_norm,
    root_on_step,
    step_to,
)

K_LIN = 400.0  # linear contact stiffness [N/m]
P = DropParams(payload=False, a=0.0, b=0.0, K=K_LIN, A=0.0, Delta=0.0, Ba=0.0, V0=1.0)
MODE = Mode(True, 1, -1, 1)  # in contact, sliding downwards (no friction: the sign is unused)
OMEGA = math.sqrt(K_LIN / P.M)  # angular frequency [rad/s]
Z_EQ = P.L0 - P.M * P.g / K_LIN  # equilibrium height [m], 24.5 mm below contact
V_START = 0.2  # downward speed at the equilibrium at t = 0 [m/s]: amplitude 10 mm < 24.5 mm


def exact(t):
    """Closed form ``(Z, Zd)`` from ``Z = Z_eq``, ``Zd = -V_START`` at t = 0 [m, m/s]: the
    container stays in contact (``Z < L0``), where the force is linear."""
    b = -V_START / OMEGA
    return Z_EQ + b * math.sin(OMEGA * t), OMEGA * b * math.cos(OMEGA * t)


def start():
    y = np.zeros(N_STATE)
    y[State.Z], y[State.Zd] = Z_EQ, -V_START
    return y


def f_of(y):
    f = np.zeros(N_STATE)
    rhs_into(y, param_record(P), MODE, False, f)
    return f


def fixed_steps(h, n):
    """``n`` steps of size ``h`` [s] from the start; returns the state and the stages of the
    last step (and the state before it)."""
    par, y = param_record(P), start()
    f = f_of(y)
    K = np.zeros((7, N_STATE))
    ynew, err, tmp = np.zeros(N_STATE), np.zeros(N_STATE), np.zeros(N_STATE)
    y_before = y.copy()
    for _ in range(n):
        y_before = y.copy()
        dp_step(y, f, h, par, MODE, False, K, ynew, err, tmp)
        y, f = ynew.copy(), K[6].copy()
    return y, K, y_before


def test_tableau_is_consistent():
    for c, row in zip(DP_C, DP_A):
        assert sum(row) == pytest.approx(c, abs=1e-15)
    assert sum(DP_B) == pytest.approx(1.0, abs=1e-15)


@pytest.mark.parametrize("n", [40, 80])
def test_fixed_steps_follow_the_closed_form(n):
    T = 2.0 * math.pi / OMEGA  # one period
    y, _, _ = fixed_steps(T / n, n)
    Z, Zd = exact(T)
    assert abs(y[State.Z] - Z) < 1e-5 * V_START / OMEGA
    assert y[State.Zd] == pytest.approx(Zd, abs=1e-5 * V_START)


def test_step_is_fifth_order_and_dense_output_fourth():
    T = 2.0 * math.pi / OMEGA
    errs, dense_errs = [], []
    for n in (16, 32, 64):
        h = T / n
        y, K, y_before = fixed_steps(h, n)
        Z, Zd = exact(T)
        # both: at a zero crossing of Z the leading (amplitude) error shows in Zd only
        errs.append(max(abs(y[State.Z] - Z), abs(y[State.Zd] - Zd) / OMEGA))
        out = np.zeros(N_STATE)
        dp_dense(y_before, K, h, 0.5, out)  # midpoint of the last step
        dense_errs.append(abs(out[State.Z] - exact(T - 0.5 * h)[0]))
        dp_dense(y_before, K, h, 1.0, out)
        assert out[State.Z] == pytest.approx(y[State.Z], abs=1e-15)  # ends on the step
    order = math.log2(errs[1] / errs[2])
    assert 4.6 < order < 5.6, errs  # global error of a 5th-order step
    dense_order = math.log2(dense_errs[1] / dense_errs[2])
    assert dense_order > 3.6, dense_errs  # local error of the 4th-order interpolant: h^5


@pytest.mark.parametrize("rtol", [1e-6, 1e-9])
def test_error_control_takes_scipys_rk45_steps(rtol):
    """Same tableau, error norm (over SETTINGS.error_components entries) and controller as
    scipy's RK45: from the same first step both need the same evaluations, to the same end."""
    n_err = SETTINGS.error_components
    atol = np.full(N_STATE, rtol * 1e-3)
    T = 1.5 * 2.0 * math.pi / OMEGA
    y, f = start(), f_of(start())
    K, vec = np.zeros((7, N_STATE)), np.zeros((3, N_STATE))
    status, nfev = step_to(0.0, y, f, T, rtol, atol, math.inf, param_record(P), MODE, False,
                           K, vec)
    assert status == 0

    def fun(t, yy):
        return rhs(t, np.concatenate([yy, np.zeros(N_STATE - n_err)]), P, MODE,
                   "consistent")[:n_err]

    ref = solve_ivp(fun, (0.0, T), start()[:n_err], method="RK45", rtol=rtol,
                    atol=atol[:n_err], first_step=T)
    assert ref.status == 0
    assert nfev == ref.nfev
    np.testing.assert_allclose(y[:n_err], ref.y[:, -1], rtol=1e-12, atol=1e-14)
    Z, Zd = exact(T)
    assert y[State.Z] == pytest.approx(Z, abs=200 * rtol * V_START / OMEGA)


def test_error_norm_is_the_rms_of_the_scaled_error():
    y = np.ones(N_STATE)
    err = np.full(N_STATE, 2e-6)
    atol = np.full(N_STATE, 1e-6)
    assert error_norm(err, atol, 1e-6, y, y) == pytest.approx(1.0)  # 2e-6 / (1e-6 + 1e-6)


def _one_step(t0, h):
    par, y = param_record(P), start()
    y[State.Z], y[State.Zd] = exact(t0)
    f = f_of(y)
    K = np.zeros((7, N_STATE))
    ynew, err, tmp = np.zeros(N_STATE), np.zeros(N_STATE), np.zeros(N_STATE)
    dp_step(y, f, h, par, MODE, False, K, ynew, err, tmp)
    return par, y, K, ynew


def test_root_on_the_interpolant_is_brentqs():
    """The time the container comes to rest (the Z-turn guard sZ Zd = -Zd falls to zero) in
    one step that spans it, located on the dense output: Brent's method as scipy's."""
    t_turn = 0.5 * math.pi / OMEGA  # Zd = 0 at the bottom
    t0, h = t_turn - 0.06 / OMEGA, 0.1 / OMEGA
    par, y, K, ynew = _one_step(t0, h)
    kind = int(EventKind.Z_turn)
    g1 = guard_at(kind, ynew, par, MODE, False)
    assert guard_at(kind, y, par, MODE, False) > 0.0 > g1
    tmp = np.zeros(N_STATE)
    s = root_on_step(kind, 0.0, 0.0, g1, 1.0, y, K, h, par, MODE, False, tmp)

    def g(frac):
        out = np.zeros(N_STATE)
        dp_dense(y, K, h, frac, out)
        return guard_at(kind, out, par, MODE, False)

    assert s == pytest.approx(brentq(g, 0.0, 1.0, xtol=1e-15), abs=4e-15)
    assert t0 + s * h == pytest.approx(t_turn, rel=1e-8)


@pytest.mark.parametrize("overshoot, found", [(2e-6, True), (-2e-6, False)])
def test_grazing_check_finds_a_dip_inside_a_step(overshoot, found):
    """Held in contact, the container rises to ``Z_eq + amplitude``; with the amplitude
    ``overshoot`` above ``L0 - Z_eq``, the lift guard ``L0 - Z`` is positive at both ends of a
    step around the top and negative inside it. The check must find such a dip, and report
    none when the top stays below ``L0``."""
    amp = (P.L0 - Z_EQ) + overshoot
    t_top = math.pi / OMEGA  # Z = Z_eq + amp there, starting from the bottom at t = 0
    h = 0.3 / OMEGA
    par = param_record(P)
    y = np.zeros(N_STATE)
    y[State.Z] = Z_EQ - amp * math.cos(OMEGA * (t_top - 0.5 * h))
    y[State.Zd] = OMEGA * amp * math.sin(OMEGA * (t_top - 0.5 * h))
    f = f_of(y)
    K = np.zeros((7, N_STATE))
    ynew, err, tmp = np.zeros(N_STATE), np.zeros(N_STATE), np.zeros(N_STATE)
    dp_step(y, f, h, par, MODE, False, K, ynew, err, tmp)
    kind = int(EventKind.lift)
    g0, g1 = guard_at(kind, y, par, MODE, False), guard_at(kind, ynew, par, MODE, False)
    assert g0 > 0.0 and g1 > 0.0
    mid = np.zeros(N_STATE)
    dp_dense(y, K, h, 0.5, mid)
    gm = guard_at(kind, mid, par, MODE, False)
    s = dip_on_step(kind, 0.0, g0, gm, g1, y, K, h, par, MODE, False, tmp)
    if found:
        assert 0.0 < s < 1.0
        dp_dense(y, K, h, s, mid)
        assert guard_at(kind, mid, par, MODE, False) <= 0.0
    else:
        assert s == -1.0
