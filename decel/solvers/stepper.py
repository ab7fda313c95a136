"""An explicit Dormand-Prince 5(4) integrator for one smooth segment, with guard events.

The coupled model is smooth only between events (contact on/off, shell phase change,
Coulomb stick/slip). :func:`integrate_segment` integrates ``y' = fun(t, y)`` from ``t0``
until ``t_end`` or until one of the *guards* ``g_i(y)`` -- functions that stay positive while
the segment's mode is valid -- crosses zero from above (direction -1, terminal). The event
time is found on the method's 4th-order dense output and the state there is then reached by
a true Runge-Kutta step, so no step ever straddles a kink.

It is the same method, error norm and step-size control as ``scipy.integrate.RK45``
(Dormand & Prince 1980; Hairer, Norsett & Wanner, *Solving ODEs I*, II.4-5), written on
plain Python floats because the model has only a handful of components: per step this costs
a fraction of ``solve_ivp``'s array overhead. ``tests/test_integrate.py`` checks it against
``solve_ivp`` and closed forms.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence
from dataclasses import dataclass

from scipy.optimize import brentq

from decel.solvers.settings import SETTINGS, parabola_dips

__all__ = ["SegmentResult", "integrate_segment", "SolverError", "dp_step", "dp_dense", "DP_A",
           "DP_B", "DP_C", "DP_E", "DP_P", "SAFETY", "MIN_FACTOR", "MAX_FACTOR", "ORDER_EXP",
           "LAST_STEP_SLACK", "GOLDEN"]

# Dormand-Prince 5(4) tableau (identical to scipy.integrate.RK45)
DP_C = (0.0, 1 / 5, 3 / 10, 4 / 5, 8 / 9, 1.0)
DP_A = (
    (),
    (1 / 5,),
    (3 / 40, 9 / 40),
    (44 / 45, -56 / 15, 32 / 9),
    (19372 / 6561, -25360 / 2187, 64448 / 6561, -212 / 729),
    (9017 / 3168, -355 / 33, 46732 / 5247, 49 / 176, -5103 / 18656),
)
DP_B = (35 / 384, 0.0, 500 / 1113, 125 / 192, -2187 / 6784, 11 / 84)
DP_E = (-71 / 57600, 0.0, 71 / 16695, -71 / 1920, 17253 / 339200, -22 / 525, 1 / 40)
# dense output: y(t + s h) = y + h sum_j K_j sum_k P[j][k] s^(k+1)
DP_P = (
    (1.0, -8048581381 / 2820520608, 8663915743 / 2820520608, -12715105075 / 11282082432),
    (0.0, 0.0, 0.0, 0.0),
    (0.0, 131558114200 / 32700410799, -68118460800 / 10900136933, 87487479700 / 32700410799),
    (0.0, -1754552775 / 470086768, 14199869525 / 1410260304, -10690763975 / 1880347072),
    (0.0, 127303824393 / 49829197408, -318862633887 / 49829197408, 701980252875 / 199316789632),
    (0.0, -282668133 / 205662961, 2019193451 / 616988883, -1453857185 / 822651844),
    (0.0, 40617522 / 29380423, -110615467 / 29380423, 69997945 / 29380423),
)
SAFETY = 0.9  # step-size safety factor [-]
MIN_FACTOR = 0.2  # smallest step-size ratio after a rejected step [-]
MAX_FACTOR = 10.0  # largest step-size ratio after an accepted step [-]
ORDER_EXP = -1.0 / 5.0  # exponent of the error in the step-size update (order 4 + 1)
LAST_STEP_SLACK = 1e-6  # a step this close (relative) to the end is stretched to it [-]


class SolverError(RuntimeError):
    """The integration could not continue; the message says at which time and why.

    Parameters
    ----------
    message : str
        ``"t = <time> s: <reason>"``, the simulated time [s] at which it stopped and why.
    """


@dataclass(frozen=True)
class SegmentResult:
    """Output of one segment: accepted step points, end state and which guard fired.

    Attributes
    ----------
    ts : list of float
        Accepted times [s], ``ts[0] = t0``; the last is ``t_end`` or the event time.
    ys : list of list of float
        States at ``ts`` [state units]; ``ys[-1]`` is the state at the segment's end.
    fired : int or None
        Index of the guard that ended the segment, None if ``t_end`` was reached [-].
    h : float
        Last step size tried [s] (a good first step for the next segment).
    nfev : int
        Right-hand-side evaluations [-].
    nsteps : int
        Accepted steps [-].
    """

    ts: list[float]  # accepted times [s], ts[0] = t0
    ys: list[list[float]]  # states at ts
    fired: int | None  # index of the guard that ended the segment, None if t_end reached
    h: float  # last step size tried [s] (a good first step for the next segment)
    nfev: int  # right-hand-side evaluations
    nsteps: int  # accepted steps


def dp_step(fun, t, y, f0, h):
    """One Dormand-Prince step: returns (y_new, f_new, err, K).

    The stage sums are unrolled over ``zip`` (the readable form is
    ``y + h * sum_q A[s][q] K[q]``) because this loop is the integrator's hot path.

    Parameters
    ----------
    fun : callable
        Right-hand side ``fun(t, y)``, a list of floats [state units / s].
    t : float
        Time at the start of the step [s].
    y : sequence of float
        State at ``t`` [state units].
    f0 : sequence of float
        ``fun(t, y)`` [state units / s] (reused, not re-evaluated).
    h : float
        Step size [s].

    Returns
    -------
    y_new : list of float
        5th-order state at ``t + h`` [state units].
    f_new : list of float
        ``fun(t + h, y_new)`` [state units / s] (the first stage of the next step).
    err : list of float
        Estimate of the local error of ``y_new`` (5th minus 4th order) [state units].
    K : tuple of list of float
        The seven stage derivatives [state units / s], for :func:`dp_dense`.
    """
    (a10,), (a20, a21), (a30, a31, a32), (a40, a41, a42, a43), (
        a50, a51, a52, a53, a54) = DP_A[1:]
    b0, _, b2, b3, b4, b5 = DP_B
    e0, _, e2, e3, e4, e5, e6 = DP_E
    c = DP_C
    k0 = f0
    k1 = fun(t + c[1] * h, [yj + h * a10 * q0 for yj, q0 in zip(y, k0)])
    k2 = fun(t + c[2] * h, [yj + h * (a20 * q0 + a21 * q1) for yj, q0, q1 in zip(y, k0, k1)])
    k3 = fun(t + c[3] * h, [yj + h * (a30 * q0 + a31 * q1 + a32 * q2)
                            for yj, q0, q1, q2 in zip(y, k0, k1, k2)])
    k4 = fun(t + c[4] * h, [yj + h * (a40 * q0 + a41 * q1 + a42 * q2 + a43 * q3)
                            for yj, q0, q1, q2, q3 in zip(y, k0, k1, k2, k3)])
    k5 = fun(t + h, [yj + h * (a50 * q0 + a51 * q1 + a52 * q2 + a53 * q3 + a54 * q4)
                     for yj, q0, q1, q2, q3, q4 in zip(y, k0, k1, k2, k3, k4)])
    y_new = [yj + h * (b0 * q0 + b2 * q2 + b3 * q3 + b4 * q4 + b5 * q5)
             for yj, q0, q2, q3, q4, q5 in zip(y, k0, k2, k3, k4, k5)]
    k6 = fun(t + h, y_new)
    err = [h * (e0 * q0 + e2 * q2 + e3 * q3 + e4 * q4 + e5 * q5 + e6 * q6)
           for q0, q2, q3, q4, q5, q6 in zip(k0, k2, k3, k4, k5, k6)]
    return y_new, k6, err, (k0, k1, k2, k3, k4, k5, k6)


def dp_dense(y, K, h, s):
    """Dense-output state at fraction ``s`` in [0, 1] of a step of size ``h`` from ``y``.

    Parameters
    ----------
    y : sequence of float
        State at the start of the step [state units].
    K : sequence of sequence of float
        The seven stage derivatives of the step (:func:`dp_step`) [state units / s].
    h : float
        Step size [s].
    s : float
        Fraction of the step [-], in [0, 1].

    Returns
    -------
    list of float
        The 4th-order interpolated state at ``t + s h`` [state units].
    """
    w0, _, w2, w3, w4, w5, w6 = (
        s * (P[0] + s * (P[1] + s * (P[2] + s * P[3]))) for P in DP_P
    )
    k0, _, k2, k3, k4, k5, k6 = K
    return [yj + h * (w0 * q0 + w2 * q2 + w3 * q3 + w4 * q4 + w5 * q5 + w6 * q6)
            for yj, q0, q2, q3, q4, q5, q6 in zip(y, k0, k2, k3, k4, k5, k6)]


def integrate_segment(
    fun: Callable[[float, Sequence[float]], list[float]],
    t0: float,
    y0: Sequence[float],
    t_end: float,
    *,
    rtol: float,
    atol: Sequence[float],
    guards: Sequence[Callable[[Sequence[float]], float]] = (),
    h0: float | None = None,
    max_step: float = math.inf,
    max_steps: int = 1_000_000,
    n_err: int | None = None,
    fire_below: Sequence[float] | None = None,
    boundary: Sequence[bool] | None = None,
) -> SegmentResult:
    """Integrate ``y' = fun(t, y)`` from ``t0`` to ``t_end`` or to the first guard crossing.

    Parameters
    ----------
    fun : callable
        Right-hand side ``fun(t, y)``, returns a list of floats [state units / s].
    t0 : float
        Start time [s].
    y0 : sequence of float
        Initial state [state units].
    t_end : float
        End time [s], ``t_end > t0``.
    rtol : float
        Relative tolerance [-].
    atol : sequence of float
        Absolute tolerance per component [state units].
    guards : sequence of callable, optional
        Functions of the state, positive while the segment is valid [any unit]. A guard
        that is not positive at ``t0`` is armed only once it has become positive (unless
        ``fire_below`` says it fires at once). An armed guard fires where it reaches zero:
        at a step's end, or inside a step whose ends are positive when the step's dense
        output dips below zero (the grazing check, :func:`_dip`).
    h0 : float, optional
        First step [s]; chosen from the initial derivative when None.
    max_step : float, optional
        Largest step [s].
    max_steps : int, optional
        Limit on accepted steps [-].
    n_err : int, optional
        Only the first ``n_err`` components enter the error norm (default: all, as
        scipy's RK45). The others are quadratures that ride on the steps without steering
        them, as SUNDIALS CVODES does by default for its quadrature variables
        (``errconQ`` off) [-].
    fire_below : sequence of float, optional
        Per guard, a band ``tol > 0`` [the guard's unit]: a guard below ``-tol`` at ``t0``
        fires at ``t0`` (the segment has zero length; the most violated relative to its
        band wins); one in ``[-tol, 0]`` is on its boundary and is watched from the start
        as ``guard + tol`` until it has been positive. Default: none fires at the start,
        and a guard not positive at ``t0`` is armed once positive.
    boundary : sequence of bool, optional
        With ``fire_below``: per guard, whether it belongs to the event that started the
        segment (it sits on its boundary): not positive at ``t0``, it is watched shifted
        to start at ``+tol`` (it fires when it falls by more than ``tol``) until it has
        been positive; it never fires at ``t0``.

    Returns
    -------
    SegmentResult
        The last entry of ``ys`` is the state at the segment's end.

    Raises
    ------
    ValueError
        If ``fun`` or ``atol`` do not have the length of ``y0``.
    SolverError
        More than ``max_steps`` steps, a step size that underflows the time, or a
        non-finite state or derivative.

    Examples
    --------
    >>> r = integrate_segment(lambda t, y: [y[1], -y[0]], 0.0, [1.0, 0.0], 10.0,
    ...                       rtol=1e-10, atol=[1e-12, 1e-12], guards=[lambda y: y[0]])
    >>> round(r.ts[-1], 9), r.fired    # first zero of cos(t) is pi/2
    (1.570796327, 0)
    """
    n = len(y0)
    m = n if n_err is None else int(n_err)
    y = [float(x) for x in y0]
    t = float(t0)
    f = fun(t, y)
    nfev = 1
    if len(f) != n or len(atol) != n:
        raise ValueError(f"fun returned {len(f)} and atol has {len(atol)} components; "
                         f"the state has {n}")
    if h0 is None:
        scale = [atol[j] + rtol * abs(y[j]) for j in range(m)]
        d0 = math.sqrt(sum((y[j] / scale[j]) ** 2 for j in range(m)) / m)
        d1 = math.sqrt(sum((f[j] / scale[j]) ** 2 for j in range(m)) / m)
        h0 = 1e-6 if d0 < 1e-5 or d1 < 1e-5 else 0.01 * d0 / d1
        h0 = min(h0, t_end - t)
    h = min(h0, max_step, t_end - t)
    g_prev = [g(y) for g in guards]
    ts, ys = [t], [y]
    if fire_below is not None:
        on_edge = list(boundary) if boundary is not None else [False] * len(guards)
        violated = [(g_prev[i] / tol, i) for i, tol in enumerate(fire_below)
                    if g_prev[i] < -tol and not on_edge[i]]
        if violated:  # the mode holds for no time: a segment without samples
            return SegmentResult([], [], min(violated)[1], h, nfev, 0)
        # a guard on its boundary is watched from the start, shifted to start at +tol; any
        # other in [-tol, 0] is shifted by tol
        offs = [(tol - g0 if g0 <= 0.0 else 0.0) if edge else
                (tol if -tol <= g0 <= 0.0 else 0.0)
                for g0, tol, edge in zip(g_prev, fire_below, on_edge)]
        g_prev = [g0 + off for g0, off in zip(g_prev, offs)]
        raw = list(guards)  # watched shifted by offs[i] (read live: a shift ends at 0)
        guards = [lambda yy, i=i: raw[i](yy) + offs[i] for i in range(len(raw))]
    else:
        offs = [0.0] * len(guards)
    armed = [v > 0.0 for v in g_prev]
    nsteps = 0
    rejected = False
    while t < t_end:
        if nsteps >= max_steps:
            raise SolverError(f"t = {t:.9g} s: more than max_steps = {max_steps} steps")
        h = min(h, max_step)
        remaining = t_end - t
        tiny = 16.0 * math.ulp(max(abs(t), 1.0))
        if remaining <= tiny:  # an event fell on t_end to rounding: the segment is done
            break
        last = h >= remaining * (1.0 - LAST_STEP_SLACK)
        if last:  # land exactly on t_end rather than leave a sliver of a step
            h = remaining
        if h <= tiny:
            raise SolverError(f"t = {t:.9g} s: step size {h:.3g} s underflows the time")
        y_new, f_new, err, K = dp_step(fun, t, y, f, h)
        nfev += 6
        en = math.sqrt(
            sum((ej / (aj + rtol * max(abs(yj), abs(yn)))) ** 2
                for ej, aj, yj, yn in zip(err[:m], atol[:m], y[:m], y_new[:m])) / m
        )
        if not math.isfinite(en):
            raise SolverError(
                f"t = {t:.9g} s: non-finite state or derivative in a step of {h:.3g} s")
        if en > 1.0:
            h *= max(MIN_FACTOR, SAFETY * en**ORDER_EXP)
            rejected = True
            continue
        # accepted step: look for a guard crossing inside it
        g_new = [g(y_new) for g in guards]
        first, t_hit = None, math.inf
        for i, g in enumerate(guards):
            if not armed[i]:
                continue
            def dense(s, g=g, y=y, K=K, h=h):
                return g(dp_dense(y, K, h, s))
            if g_new[i] <= 0.0:
                s_hit = _root(dense, g_new[i], 1.0)
            else:  # positive at both ends: a dip below zero inside the step?
                s_neg = _dip(dense, g_prev[i], g_new[i])
                if s_neg < 0.0:
                    continue
                s_hit = _root(dense, -1.0, s_neg)
            if t + s_hit * h < t_hit:
                first, t_hit = i, t + s_hit * h
        if first is not None:
            dt = t_hit - t
            if dt > 0.0:  # reach the event by error-controlled steps (one, almost always)
                sub = integrate_segment(fun, t, y, t_hit, rtol=rtol, atol=atol, h0=dt,
                                        max_step=max_step, n_err=n_err)
                y_hit = sub.ys[-1]
                nfev += sub.nfev - 1
            else:
                y_hit = y
            ts.append(t_hit)
            ys.append(y_hit)
            return SegmentResult(ts, ys, first, h, nfev, nsteps + 1)
        for i in range(len(guards)):
            if offs[i] != 0.0 and g_new[i] - offs[i] > 0.0:  # positive now: unshifted
                g_new[i] -= offs[i]
                offs[i] = 0.0
            if g_new[i] > 0.0:
                armed[i] = True
        g_prev = g_new
        t, y, f = (t_end if last else t + h), y_new, f_new
        ts.append(t)
        ys.append(y)
        nsteps += 1
        grow = min(MAX_FACTOR, SAFETY * en**ORDER_EXP) if en > 0.0 else MAX_FACTOR
        h *= min(grow, 1.0) if rejected else grow  # no growth right after a rejection
        rejected = False
    return SegmentResult(ts, ys, None, h, nfev, nsteps)


def _root(fn, g1: float, s1: float) -> float:
    """Fraction s in [0, s1] of the step at which the dense-output guard ``fn(s)`` vanishes
    (``g1``, not positive, its value at ``s1``)."""
    if g1 == 0.0:
        return s1
    lo = fn(0.0)
    if lo <= 0.0:  # rounding at an armed start: take the step start
        return 0.0
    hi = fn(s1)
    if hi > 0.0:  # dense output disagrees with the step end in the last bits
        return s1
    return brentq(fn, 0.0, s1, xtol=1e-15, rtol=4 * math.ulp(1.0))


GOLDEN = 0.5 * (math.sqrt(5.0) - 1.0)  # golden-section ratio of the grazing check [-]


def _dip(fn, g0: float, g1: float) -> float:
    """The grazing check of one accepted step whose guard is positive at both ends.

    The guard ``fn(s)`` is evaluated at the step's midpoint on the dense output; when the
    parabola through the three values comes within its own curvature of zero, the
    interpolant's minimum is searched by golden section (``SETTINGS.dip_iterations``).

    Parameters
    ----------
    fn : callable
        The guard on the step's dense output, a function of the step fraction ``s`` [-].
    g0, g1 : float
        Its values at the step's start and end, both positive [the guard's unit].

    Returns
    -------
    float
        The fraction of the step at which the guard is not positive (the minimum found, or
        the midpoint), or -1 when it stays positive [-].
    """
    gm = fn(0.5)
    if gm <= 0.0:
        return 0.5
    if not parabola_dips(g0, gm, g1):
        return -1.0
    a, b = 0.0, 1.0
    c, d = b - GOLDEN * (b - a), a + GOLDEN * (b - a)
    gc, gd = fn(c), fn(d)
    for _ in range(SETTINGS.dip_iterations):
        if gc <= 0.0:
            return c
        if gd <= 0.0:
            return d
        if gc < gd:
            b, d, gd = d, c, gc
            c = b - GOLDEN * (b - a)
            gc = fn(c)
        else:
            a, c, gc = c, d, gd
            d = a + GOLDEN * (b - a)
            gd = fn(d)
    return c if gc <= 0.0 else (d if gd <= 0.0 else -1.0)
