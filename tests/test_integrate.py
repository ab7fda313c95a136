"""Tests of decel.solvers.stepper: the Dormand-Prince 5(4) segment integrator with guard events.

Checks against closed forms (harmonic oscillator), the convergence order of the method,
event location, arming of guards, agreement with scipy's RK45 and the SolverError messages.
"""

from __future__ import annotations

import math
import re

import numpy as np
import pytest
from scipy.integrate import RK45, solve_ivp

from decel.solvers.stepper import SolverError, integrate_segment

OMEGA = 1.0  # angular frequency of the test oscillator [rad/s]


def oscillator(t, y):
    """Harmonic oscillator y0'' = -y0, y = [x, v]; x = cos t for x(0) = 1, v(0) = 0."""
    return [y[1], -OMEGA * OMEGA * y[0]]


def van_der_pol(t, y, mu=1.0):
    """A smooth nonlinear test problem (Van der Pol oscillator, mu = 1)."""
    return [y[1], mu * (1.0 - y[0] ** 2) * y[1] - y[0]]


def _error_at(rtol, t_end=10.0):
    r = integrate_segment(oscillator, 0.0, [1.0, 0.0], t_end, rtol=rtol,
                          atol=[rtol * 1e-2, rtol * 1e-2])
    x, v = r.ys[-1]
    return max(abs(x - math.cos(t_end)), abs(v + math.sin(t_end))), r.nsteps


# ----------------------------------------------------------------------------- accuracy


@pytest.mark.parametrize("rtol", [1e-5, 1e-7, 1e-9, 1e-11])
def test_oscillator_matches_cos_sin(rtol):
    err, _ = _error_at(rtol)
    # global error of a tolerance-proportional method: a modest multiple of the tolerance
    assert err < 100.0 * rtol


def test_error_decreases_with_rtol():
    errs = [_error_at(r)[0] for r in (1e-4, 1e-6, 1e-8, 1e-10)]
    assert all(e2 < e1 for e1, e2 in zip(errs, errs[1:], strict=False))
    # over 6 decades of tolerance the error falls by at least 4 decades
    assert errs[-1] < 1e-4 * errs[0]


def test_adaptive_error_vs_step_count_is_fifth_order():
    """err ~ N^-p with p close to 5 when the tolerance is varied."""
    data = [_error_at(r) for r in (1e-5, 1e-7, 1e-9, 1e-11)]
    err = np.array([d[0] for d in data])
    n = np.array([d[1] for d in data], dtype=float)
    slope = np.polyfit(np.log(n), np.log(err), 1)[0]
    assert -6.5 < slope < -4.0, slope


def test_fixed_step_convergence_order_is_five():
    """With max_step = h0 = h and a loose tolerance every step is accepted at size h."""
    errs = []
    for h in (0.2, 0.1, 0.05, 0.025):
        r = integrate_segment(oscillator, 0.0, [1.0, 0.0], 2 * math.pi, rtol=0.1,
                              atol=[1.0, 1.0], h0=h, max_step=h)
        assert max(np.diff(r.ts)) <= h * (1 + 1e-12)
        errs.append(abs(r.ys[-1][0] - 1.0) + abs(r.ys[-1][1]))
    orders = [math.log2(e1 / e2) for e1, e2 in zip(errs, errs[1:], strict=False)]
    for p in orders:
        assert 4.6 < p < 5.4, orders


def test_result_bookkeeping():
    r = integrate_segment(oscillator, 0.5, [1.0, 0.0], 3.0, rtol=1e-8, atol=[1e-10, 1e-10])
    assert r.ts[0] == 0.5 and r.ys[0] == [1.0, 0.0]
    assert r.ts[-1] == 3.0  # the end time is hit exactly
    assert r.fired is None
    assert all(b > a for a, b in zip(r.ts, r.ts[1:], strict=False))
    assert len(r.ts) == len(r.ys) == r.nsteps + 1
    # 6 evaluations per tried step (FSAL) plus the first one
    assert r.nfev >= 6 * r.nsteps + 1 and (r.nfev - 1) % 6 == 0
    x, v = r.ys[-1]
    assert x == pytest.approx(math.cos(2.5), abs=1e-7)
    assert v == pytest.approx(-math.sin(2.5), abs=1e-7)


# ----------------------------------------------------------------------------- guard events


def test_guard_first_zero_of_cos():
    r = integrate_segment(oscillator, 0.0, [1.0, 0.0], 10.0, rtol=1e-12, atol=[1e-14, 1e-14],
                          guards=[lambda y: y[0]])
    assert r.fired == 0
    assert r.ts[-1] == pytest.approx(math.pi / 2, abs=1e-10)
    x, v = r.ys[-1]
    assert abs(x) < 1e-10
    assert v == pytest.approx(-1.0, abs=1e-10)


def test_earliest_of_several_guards_fires():
    # -sin t + 0.5 first vanishes at pi/6, before cos t at pi/2
    r = integrate_segment(oscillator, 0.0, [1.0, 0.0], 10.0, rtol=1e-12, atol=[1e-14, 1e-14],
                          guards=[lambda y: y[0], lambda y: y[1] + 0.5])
    assert r.fired == 1
    assert r.ts[-1] == pytest.approx(math.pi / 6, abs=1e-10)


def test_guard_negative_at_start_is_armed_only_once_positive():
    # x = -cos t: the guard x is negative on [0, pi/2), positive until 3 pi/2
    r = integrate_segment(oscillator, 0.0, [-1.0, 0.0], 10.0, rtol=1e-12, atol=[1e-14, 1e-14],
                          guards=[lambda y: y[0]])
    assert r.fired == 0
    assert r.ts[-1] == pytest.approx(1.5 * math.pi, abs=1e-10)


def test_guard_zero_at_start_is_not_fired_at_start():
    # x = sin t: the guard x is 0 at t0 (an event just happened), next falls through 0 at pi
    r = integrate_segment(oscillator, 0.0, [0.0, 1.0], 10.0, rtol=1e-12, atol=[1e-14, 1e-14],
                          guards=[lambda y: y[0]])
    assert r.fired == 0
    assert r.ts[-1] == pytest.approx(math.pi, abs=1e-10)


def test_guard_rising_through_zero_does_not_fire():
    # x = -cos t rises through 0 at pi/2 (direction +1): only falling crossings end a segment
    r = integrate_segment(oscillator, 0.0, [-1.0, 0.0], 4.0, rtol=1e-10, atol=[1e-12, 1e-12],
                          guards=[lambda y: y[0]])
    assert r.fired is None and r.ts[-1] == 4.0


def _scipy_dopri_step(fun, t, y, h):
    """One Dormand-Prince step with scipy's own RK45 tableau (independent of decel)."""
    y = np.asarray(y, dtype=float)
    K = np.zeros((RK45.n_stages, y.size))
    K[0] = fun(t, y)
    for s in range(1, RK45.n_stages):
        K[s] = fun(t + RK45.C[s] * h, y + h * (RK45.A[s, :s] @ K[:s]))
    return y + h * (RK45.B @ K)


def test_state_at_event_comes_from_a_true_step():
    r = integrate_segment(van_der_pol, 0.0, [2.0, 0.0], 10.0, rtol=1e-6, atol=[1e-9, 1e-9],
                          guards=[lambda y: y[0]])
    assert r.fired == 0
    t_prev, y_prev, t_hit = r.ts[-2], r.ys[-2], r.ts[-1]
    expected = _scipy_dopri_step(lambda t, y: van_der_pol(t, y), t_prev, y_prev, t_hit - t_prev)
    np.testing.assert_allclose(r.ys[-1], expected, rtol=1e-13, atol=1e-15)
    # and the event is where the reference solution crosses zero
    ref = solve_ivp(van_der_pol, (0.0, 10.0), [2.0, 0.0], method="DOP853", rtol=1e-13,
                    atol=1e-14, events=lambda t, y: y[0])
    assert t_hit == pytest.approx(ref.t_events[0][0], abs=1e-6)


# ----------------------------------------------------------------------------- against scipy


@pytest.mark.parametrize("rtol", [1e-4, 1e-6, 1e-8, 1e-10])
def test_agrees_with_solve_ivp_rk45(rtol):
    atol = 1e-3 * rtol
    r = integrate_segment(van_der_pol, 0.0, [2.0, 0.0], 10.0, rtol=rtol, atol=[atol, atol],
                          h0=1e-3)
    s = solve_ivp(van_der_pol, (0.0, 10.0), [2.0, 0.0], method="RK45", rtol=rtol, atol=atol,
                  first_step=1e-3)
    # the same method and controller: step counts and solutions agree closely
    assert abs(r.nsteps - (len(s.t) - 1)) <= max(2, 0.05 * r.nsteps)
    np.testing.assert_allclose(r.ys[-1], s.y[:, -1], rtol=0, atol=100 * rtol)


def test_same_step_sequence_as_solve_ivp_rk45():
    rtol, atol = 1e-6, 1e-9
    r = integrate_segment(van_der_pol, 0.0, [2.0, 0.0], 10.0, rtol=rtol, atol=[atol, atol],
                          h0=1e-3)
    s = solve_ivp(van_der_pol, (0.0, 10.0), [2.0, 0.0], method="RK45", rtol=rtol, atol=atol,
                  first_step=1e-3)
    assert r.nfev == s.nfev
    np.testing.assert_allclose(r.ts, s.t, rtol=0, atol=1e-11)


# ----------------------------------------------------------------------------- errors

_T_IN_MESSAGE = re.compile(r"t = ([-+0-9.eE]+) s")


def _time_in(exc: SolverError) -> float:
    m = _T_IN_MESSAGE.search(str(exc))
    assert m, f"message does not name the time: {exc}"
    return float(m.group(1))


def test_max_steps_exceeded_names_time():
    with pytest.raises(SolverError, match=r"more than max_steps = 3") as info:
        integrate_segment(oscillator, 0.0, [1.0, 0.0], 100.0, rtol=1e-8, atol=[1e-10, 1e-10],
                          max_steps=3, h0=0.01, max_step=0.01)
    assert _time_in(info.value) == pytest.approx(0.03, rel=1e-9)


def test_infinite_rhs_names_time():
    def fun(t, y):
        return [math.inf if t > 1.0 else 1.0]

    with pytest.raises(SolverError, match=r"non-finite") as info:
        integrate_segment(fun, 0.0, [0.0], 2.0, rtol=1e-8, atol=[1e-10], max_step=0.01)
    assert 0.99 - 1e-9 <= _time_in(info.value) <= 1.0


def test_nan_rhs_names_time():
    def fun(t, y):
        return [math.nan if t > 0.5 else -y[0]]

    with pytest.raises(SolverError, match=r"non-finite") as info:
        integrate_segment(fun, 0.0, [1.0], 2.0, rtol=1e-8, atol=[1e-10], max_step=0.01)
    assert 0.49 - 1e-9 <= _time_in(info.value) <= 0.5


def test_blow_up_names_time():
    # y' = y^2, y(0) = 1 blows up at t = 1
    with pytest.raises(SolverError) as info:
        integrate_segment(lambda t, y: [y[0] ** 2], 0.0, [1.0], 2.0, rtol=1e-8, atol=[1e-10])
    assert _time_in(info.value) == pytest.approx(1.0, abs=1e-6)


# ----------------------------------------------------------------------------- sqrt(e) contact
# The Hertz force a sqrt(e) has an infinite stiffness at e = 0: an RK step that starts or
# ends there converges at a low order and its embedded error estimate is unreliable.

HERTZ_A = 6000.0  # Hertz coefficient per unit mass of the test problem [m^(1/2)/s^2]


def _hertz(t, y):
    """Deflection e = y[0] under e'' = -A sqrt(e) (contact), y = [e, e']."""
    return [y[1], -HERTZ_A * math.sqrt(max(y[0], 0.0))]


@pytest.mark.parametrize("rtol", [1e-8, 1e-10])
def test_small_first_step_from_contact_start_is_accurate(rtol):
    """Start at e = 0: with a tiny h0 the maximum deflection (3 w^2 / (4 A))^(2/3) is exact.

    (With the default h0 the first step's error is ~130 rtol, the same as solve_ivp's RK45:
    the driver must pass a small h0 when a contact segment starts; see tests/test_drop.py.)
    """
    worst = 0.0
    for w in np.geomspace(0.1, 10.0, 5):
        r = integrate_segment(_hertz, 0.0, [0.0, w], 1.0, rtol=rtol, atol=[rtol * 1e-2, rtol * w],
                              guards=[lambda y: y[1]], h0=1e-9)
        e_max = (3 * w * w / (4 * HERTZ_A)) ** (2 / 3)
        worst = max(worst, abs(r.ys[-1][0] - e_max) / e_max)
    assert worst < 20 * rtol


@pytest.mark.parametrize("rtol", [1e-8, 1e-10])
def test_state_at_event_next_to_sqrt_kink_is_accurate(rtol):
    """Lift-off: e falls through 0 with speed sqrt(w^2 + (4/3) A e0^(3/2)) (energy)."""
    worst = 0.0
    for e0 in np.geomspace(1e-6, 1e-2, 41):
        r = integrate_segment(_hertz, 0.0, [e0, -1.0], 1.0, rtol=rtol,
                              atol=[rtol * 1e-2, rtol], guards=[lambda y: y[0]])
        v_exact = math.sqrt(1.0 + 4 / 3 * HERTZ_A * e0**1.5)
        worst = max(worst, abs(abs(r.ys[-1][1]) - v_exact) / v_exact)
    assert worst < 30 * rtol
