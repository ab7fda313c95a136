"""The Dormand-Prince 5(4) stepper of one smooth segment and its event location, compiled.

The coupled model is smooth only between events (contact on/off, shell phase change,
Coulomb stick/slip, wall strikes). Within a segment the engine (:mod:`decel.solvers.kernel`)
takes error-controlled steps of :func:`dp_step`; a guard (:mod:`decel.model.events`) that
changes sign in a step, or dips below zero inside it (:func:`dip_on_step`), is located on the
step's 4th-order dense output (:func:`dp_dense`) by Brent's method (:func:`root_on_step`),
and the state there is reached by true steps (:func:`step_to`), so no step ever straddles a
kink.

It is the method, error norm and step-size control of ``scipy.integrate.RK45`` (Dormand &
Prince 1980; Hairer, Norsett & Wanner, *Solving ODEs I*, II.4-5) and the root finder of
``scipy.optimize.brentq``, written on plain floats and arrays so that numba compiles them
(``tests/test_integrate.py`` holds them against ``solve_ivp``, ``brentq`` and closed forms).
"""

from __future__ import annotations

import math

import numpy as np

from decel._jit import jit
from decel.model.equations import rhs_into
from decel.model.events import guard_at
from decel.model.layout import N_STATE
from decel.solvers.settings import SETTINGS, Status, guard_family, guard_scale, parabola_dips

__all__ = ["SolverError", "DP_A", "DP_B", "DP_C", "DP_E", "DP_P", "SAFETY", "MIN_FACTOR",
           "MAX_FACTOR", "ORDER_EXP", "LAST_STEP_SLACK", "GOLDEN", "dp_step", "dp_dense",
           "error_norm", "fit_step", "shrink_step", "grow_step", "FIT_STEP", "FIT_AT_END",
           "FIT_UNDERFLOW", "root_on_step", "dip_on_step", "rise_on_step", "step_to", "first_step",
           "guard_offsets", "violated_at_start"]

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


GOLDEN = 0.5 * (math.sqrt(5.0) - 1.0)  # golden-section ratio of the grazing check [-]

_N = N_STATE
_A = np.zeros((7, 6))
for _i, _row in enumerate(DP_A):
    for _j, _x in enumerate(_row):
        _A[_i, _j] = _x
_B = np.array(DP_B)
_E = np.array(DP_E)
_P = np.array(DP_P)
_NERR = SETTINGS.error_components
_MAX_STEPS = SETTINGS.max_steps
_ROOT_ITERS = SETTINGS.root_iterations
_ROOT_XTOL = SETTINGS.root_xtol
_ROOT_RTOL = 4.0 * np.finfo(float).eps  # scipy brentq's default rtol [-]
_GUARD_BAND = SETTINGS.guard_band
_DIP_ITERS = SETTINGS.dip_iterations
_OK, _STEPS, _UNDERFLOW, _NONFINITE = (int(Status.success), int(Status.too_many_steps),
                                       int(Status.step_underflow), int(Status.non_finite))


class SolverError(RuntimeError):
    """The integration could not continue; the message says at which time and why.

    Parameters
    ----------
    message : str
        ``"t = <time> s: <reason>"``, the simulated time [s] at which it stopped and why.
    """



@jit()
def dp_step(y, f0, h, par, mode, paper, K, ynew, err, tmp):
    """One Dormand-Prince step of size ``h`` [s] from ``y`` (derivative ``f0``): fills the
    stages ``K`` (7 x N_STATE; ``K[0] = f0``, ``K[6]`` the derivative at ``ynew``), the new
    state ``ynew`` and the error estimate ``err``; ``tmp`` is scratch.

    Parameters
    ----------
    y : numpy.ndarray
        The state at the start [state units].
    f0 : numpy.ndarray
        ``dy/dt`` there [state units / s].
    h : float
        Step size [s].
    par : numpy.record
        The drop's parameter record (:func:`decel.model.layout.param_record`) [SI].
    mode : Mode
        The segment's mode (:class:`~decel.model.layout.Mode`).
    paper : bool
        True for the ``"paper"`` variant, False for ``"consistent"`` [-].
    K, ynew, err, tmp : numpy.ndarray
        Outputs and scratch, as above [state units, state units / s].
    """
    K[0, :] = f0
    for s in range(1, 6):
        for j in range(_N):
            acc = 0.0
            for q in range(s):
                acc += _A[s, q] * K[q, j]
            tmp[j] = y[j] + h * acc
        rhs_into(tmp, par, mode, paper, K[s])
    for j in range(_N):
        ynew[j] = y[j] + h * (_B[0] * K[0, j] + _B[2] * K[2, j] + _B[3] * K[3, j]
                              + _B[4] * K[4, j] + _B[5] * K[5, j])
    rhs_into(ynew, par, mode, paper, K[6])
    for j in range(_N):
        err[j] = h * (_E[0] * K[0, j] + _E[2] * K[2, j] + _E[3] * K[3, j] + _E[4] * K[4, j]
                      + _E[5] * K[5, j] + _E[6] * K[6, j])


@jit()
def dp_dense(y, K, h, s, out):
    """Dense-output state at fraction ``s`` in [0, 1] of a step (4th order) into ``out``.

    Parameters
    ----------
    y : numpy.ndarray
        The state at the start of the step [state units].
    K : numpy.ndarray
        The step's seven stages, shape ``(7, N_STATE)`` (:func:`dp_step`) [state units / s].
    h : float
        The step size [s].
    s : float
        Fraction of the step [-].
    out : numpy.ndarray
        Output, the state there [state units].
    """
    w0 = s * (_P[0, 0] + s * (_P[0, 1] + s * (_P[0, 2] + s * _P[0, 3])))
    w2 = s * (_P[2, 0] + s * (_P[2, 1] + s * (_P[2, 2] + s * _P[2, 3])))
    w3 = s * (_P[3, 0] + s * (_P[3, 1] + s * (_P[3, 2] + s * _P[3, 3])))
    w4 = s * (_P[4, 0] + s * (_P[4, 1] + s * (_P[4, 2] + s * _P[4, 3])))
    w5 = s * (_P[5, 0] + s * (_P[5, 1] + s * (_P[5, 2] + s * _P[5, 3])))
    w6 = s * (_P[6, 0] + s * (_P[6, 1] + s * (_P[6, 2] + s * _P[6, 3])))
    for j in range(_N):
        out[j] = y[j] + h * (w0 * K[0, j] + w2 * K[2, j] + w3 * K[3, j]
                             + w4 * K[4, j] + w5 * K[5, j] + w6 * K[6, j])


FIT_STEP, FIT_AT_END, FIT_UNDERFLOW = 0, 1, 2  # what fit_step found [-]


@jit()
def fit_step(t, h, t_to, max_step):
    """The step to try from ``t`` towards ``t_to`` [s]: ``h`` capped by ``max_step`` and
    stretched to land on ``t_to`` when within ``LAST_STEP_SLACK`` of it.

    Parameters
    ----------
    t : float
        The time [s].
    h : float
        The step the controller proposes [s].
    t_to : float
        The end of the stretch [s].
    max_step : float
        Largest step [s].

    Returns
    -------
    tuple
        ``(h, last, fit)``: the step [s], whether it lands on ``t_to`` [-], and
        ``FIT_STEP`` (take it), ``FIT_AT_END`` (``t_to`` is reached within round-off) or
        ``FIT_UNDERFLOW`` (the step underflows the time) [-].
    """
    h = min(h, max_step)
    remaining = t_to - t
    tiny = 16.0 * np.spacing(max(abs(t), 1.0))
    if remaining <= tiny:
        return h, False, FIT_AT_END
    last = h >= remaining * (1.0 - LAST_STEP_SLACK)
    if last:
        h = remaining
    if h <= tiny:
        return h, last, FIT_UNDERFLOW
    return h, last, FIT_STEP


@jit()
def shrink_step(h, en):
    """The step to retry after a rejected step.

    Parameters
    ----------
    h : float
        The rejected step [s].
    en : float
        Its error norm [-], > 1.

    Returns
    -------
    float
        The smaller step [s].
    """
    return h * max(MIN_FACTOR, SAFETY * en**ORDER_EXP)


@jit()
def grow_step(h, en, rejected):
    """The next step after an accepted one (not growing right after a rejection).

    Parameters
    ----------
    h : float
        The accepted step [s].
    en : float
        Its error norm [-], <= 1.
    rejected : bool
        A step was rejected before this one was accepted [-].

    Returns
    -------
    float
        The next step [s].
    """
    grow = min(MAX_FACTOR, SAFETY * en**ORDER_EXP) if en > 0.0 else MAX_FACTOR
    return h * (min(grow, 1.0) if rejected else grow)


@jit()
def error_norm(err, atol, rtol, y, ynew):
    """RMS of the error over the first ``SETTINGS.error_components`` entries, each scaled
    by ``atol + rtol max(|y|, |ynew|)`` (scipy's norm) [-]; <= 1 accepts the step.

    Parameters
    ----------
    err : numpy.ndarray
        The step's error estimate [state units].
    atol : numpy.ndarray
        Absolute tolerances [state units].
    rtol : float
        Relative tolerance [-].
    y, ynew : numpy.ndarray
        The states at the step's ends [state units].

    Returns
    -------
    float
        The scaled RMS error [-].
    """
    acc = 0.0
    for j in range(_NERR):
        sc = atol[j] + rtol * max(abs(y[j]), abs(ynew[j]))
        acc += (err[j] / sc) ** 2
    return math.sqrt(acc / _NERR)


@jit()
def first_step(y, f, atol, rtol, t_left):
    """Hairer's starting step [s] (``scipy``'s ``select_initial_step``, first estimate),
    at most ``t_left``.

    Parameters
    ----------
    y, f : numpy.ndarray
        The state and its derivative [state units, state units / s].
    atol : numpy.ndarray
        Absolute tolerances [state units].
    rtol : float
        Relative tolerance [-].
    t_left : float
        Time left to integrate [s].

    Returns
    -------
    float
        The first step [s].
    """
    d0 = d1 = 0.0
    for j in range(_NERR):
        sc = atol[j] + rtol * abs(y[j])
        d0 += (y[j] / sc) ** 2
        d1 += (f[j] / sc) ** 2
    d0 = math.sqrt(d0 / _NERR)
    d1 = math.sqrt(d1 / _NERR)
    h = 1e-6 if d0 < 1e-5 or d1 < 1e-5 else 0.01 * d0 / d1
    return min(h, t_left)


@jit()
def _g_dense(kind, off, s, y, K, h, par, mode, paper, tmp):
    """Guard ``kind`` plus ``off`` at fraction ``s`` of a step, on its dense output."""
    dp_dense(y, K, h, s, tmp)
    return guard_at(kind, tmp, par, mode, paper) + off


@jit()
def root_on_step(kind, off, s0, g1, s1, y, K, h, par, mode, paper, tmp):
    """Fraction of the step in ``[s0, s1]`` where the guard plus ``off`` vanishes (``g1`` its
    value at ``s1``, not positive; positive at ``s0``), on the step's dense output: scipy's
    ``brentq`` (xtol 1e-15, rtol 4 eps), step for step [-].

    Parameters
    ----------
    kind : int
        The guard's :class:`~decel.model.events.EventKind` code [-].
    off : float
        The guard's shift [its unit].
    g1 : float
        The shifted guard at ``s1`` [its unit], <= 0.
    s0, s1 : float
        Ends of the bracket, fractions of the step [-].
    y : numpy.ndarray
        The state at the start of the step [state units].
    K : numpy.ndarray
        The step's seven stages, shape ``(7, N_STATE)`` (:func:`dp_step`) [state units / s].
    h : float
        The step size [s].
    par : numpy.record
        The drop's parameter record (:func:`decel.model.layout.param_record`) [SI].
    mode : Mode
        The segment's mode (:class:`~decel.model.layout.Mode`).
    paper : bool
        True for the ``"paper"`` variant, False for ``"consistent"`` [-].
    tmp : numpy.ndarray
        Scratch [state units].

    Returns
    -------
    float
        The fraction of the step at the root [-].
    """
    if g1 == 0.0:
        return s1
    lo = _g_dense(kind, off, s0, y, K, h, par, mode, paper, tmp)
    if lo <= 0.0:
        return s0
    hi = _g_dense(kind, off, s1, y, K, h, par, mode, paper, tmp)
    if hi > 0.0:
        return s1
    xpre, xcur = s0, s1
    fpre, fcur = lo, hi
    xblk = fblk = spre = scur = 0.0
    for _ in range(_ROOT_ITERS):
        if fpre != 0.0 and fcur != 0.0 and (fpre < 0.0) != (fcur < 0.0):
            xblk, fblk = xpre, fpre
            spre = scur = xcur - xpre
        if abs(fblk) < abs(fcur):
            xpre, xcur, xblk = xcur, xblk, xcur
            fpre, fcur, fblk = fcur, fblk, fcur
        delta = (_ROOT_XTOL + _ROOT_RTOL * abs(xcur)) / 2.0
        sbis = (xblk - xcur) / 2.0
        if fcur == 0.0 or abs(sbis) < delta:
            return xcur
        if abs(spre) > delta and abs(fcur) < abs(fpre):
            if xpre == xblk:
                stry = -fcur * (xcur - xpre) / (fcur - fpre)
            else:
                dpre = (fpre - fcur) / (xpre - xcur)
                dblk = (fblk - fcur) / (xblk - xcur)
                stry = -fcur * (fblk * dblk - fpre * dpre) / (dblk * dpre * (fblk - fpre))
            if 2.0 * abs(stry) < min(abs(spre), 3.0 * abs(sbis) - delta):
                spre = scur
                scur = stry
            else:
                spre = sbis
                scur = sbis
        else:
            spre = sbis
            scur = sbis
        xpre, fpre = xcur, fcur
        if abs(scur) > delta:
            xcur += scur
        else:
            xcur += delta if sbis > 0.0 else -delta
        fcur = _g_dense(kind, off, xcur, y, K, h, par, mode, paper, tmp)
    return xcur


@jit()
def dip_on_step(kind, off, g0, gm, g1, y, K, h, par, mode, paper, tmp):
    """The grazing check of one accepted step whose guard is positive at both ends.

    ``gm`` is the guard at the step's midpoint on the dense output; when the parabola
    through the three values (``g0``, ``gm``, ``g1``) comes within its own curvature of zero,
    the interpolant's minimum is searched by golden section. Returns the fraction of the step
    at which the guard is not positive (the minimum found, or the midpoint), or -1 when it
    stays positive.

    Parameters
    ----------
    kind : int
        The guard's :class:`~decel.model.events.EventKind` code [-].
    off : float
        The guard's shift [its unit].
    g0, gm, g1 : float
        The shifted guard at the start, midpoint and end [its unit].
    y : numpy.ndarray
        The state at the start of the step [state units].
    K : numpy.ndarray
        The step's seven stages, shape ``(7, N_STATE)`` (:func:`dp_step`) [state units / s].
    h : float
        The step size [s].
    par : numpy.record
        The drop's parameter record (:func:`decel.model.layout.param_record`) [SI].
    mode : Mode
        The segment's mode (:class:`~decel.model.layout.Mode`).
    paper : bool
        True for the ``"paper"`` variant, False for ``"consistent"`` [-].
    tmp : numpy.ndarray
        Scratch [state units].

    Returns
    -------
    float
        A fraction of the step where the guard is not positive, or -1 [-].
    """
    if gm <= 0.0:
        return 0.5
    if not parabola_dips(g0, gm, g1):
        return -1.0
    return _golden(kind, off, 1.0, y, K, h, par, mode, paper, tmp)


@jit()
def rise_on_step(kind, g0, gm, g1, y, K, h, par, mode, paper, tmp):
    """The mirror of :func:`dip_on_step` for a guard not positive at both ends of a step:
    where does it rise above zero inside it? A guard shifted at a segment's start (on its
    boundary, :func:`guard_offsets`) that becomes positive and falls back within one step
    crosses zero on the way down: that is its event (a container that turns and turns back
    inside one step), not the later instant the shifted guard would fire.

    Parameters
    ----------
    kind : int
        The guard's :class:`~decel.model.events.EventKind` code [-].
    g0, gm, g1 : float
        The (unshifted) guard at the start, midpoint and end, ``g0`` and ``g1`` not
        positive [its unit].
    y : numpy.ndarray
        The state at the start of the step [state units].
    K : numpy.ndarray
        The step's seven stages, shape ``(7, N_STATE)`` [state units / s].
    h : float
        The step size [s].
    par : numpy.record
        The drop's parameter record [SI].
    mode : Mode
        The segment's mode.
    paper : bool
        True for the ``"paper"`` variant [-].
    tmp : numpy.ndarray
        Scratch [state units].

    Returns
    -------
    float
        A fraction of the step where the guard is positive, or -1 [-].
    """
    if gm > 0.0:
        return 0.5
    if not parabola_dips(-g0, -gm, -g1):
        return -1.0
    return _golden(kind, 0.0, -1.0, y, K, h, par, mode, paper, tmp)


@jit()
def _golden(kind, off, sgn, y, K, h, par, mode, paper, tmp):
    """Golden-section search of the minimum of ``sgn (guard + off)`` on a step's dense
    output; returns the first fraction found where it is not positive (``sgn = 1``: a dip)
    or negative (``sgn = -1``: a rise above zero), else -1 [-]."""
    a, b = 0.0, 1.0
    c = b - GOLDEN * (b - a)
    d = a + GOLDEN * (b - a)
    gc = sgn * _g_dense(kind, off, c, y, K, h, par, mode, paper, tmp)
    gd = sgn * _g_dense(kind, off, d, y, K, h, par, mode, paper, tmp)
    for _ in range(_DIP_ITERS):
        if gc <= 0.0 and (sgn > 0.0 or gc < 0.0):
            return c
        if gd <= 0.0 and (sgn > 0.0 or gd < 0.0):
            return d
        if gc < gd:
            b, d, gd = d, c, gc
            c = b - GOLDEN * (b - a)
            gc = sgn * _g_dense(kind, off, c, y, K, h, par, mode, paper, tmp)
        else:
            a, c, gc = c, d, gd
            d = a + GOLDEN * (b - a)
            gd = sgn * _g_dense(kind, off, d, y, K, h, par, mode, paper, tmp)
    if gc <= 0.0 and (sgn > 0.0 or gc < 0.0):
        return c
    if gd <= 0.0 and (sgn > 0.0 or gd < 0.0):
        return d
    return -1.0



@jit()
def _band(kind, par, rtol):
    """How far below zero a guard at a segment's start is still on its boundary [its unit]:
    ``guard_band rtol`` times its scale (the event that started the segment is located on
    the dense output and reached by a true step, which differ by about the local error)."""
    weight = (par.M + (par.m if par.payload else 0.0)) * par.g
    return _GUARD_BAND * rtol * guard_scale(kind, par.L0, par.V0, weight)


@jit()
def guard_offsets(ng, kinds, g_start, par, rtol, prev_event, offs, bands):
    """``offs[i]``, the shift of guard ``i`` at a segment's start (``prev_event``: the event
    that started it, -1 for none): a guard of its family that is not positive starts at
    plus its band; any other guard in ``[-band, 0]`` is shifted by its band; else 0. A
    guard so shifted is watched from the segment's start. ``bands[i]`` gets its band.

    Parameters
    ----------
    ng : int
        Number of guards [-].
    kinds : numpy.ndarray
        Their :class:`~decel.model.events.EventKind` codes [-].
    g_start : numpy.ndarray
        Their values at the segment's start [their units].
    par : numpy.record
        The drop's parameter record (:func:`decel.model.layout.param_record`) [SI].
    rtol : float
        Relative tolerance [-].
    prev_event : int
        The code of the event that started the segment, -1 for none [-].
    offs, bands : numpy.ndarray
        Outputs: each guard's shift and band [its unit].
    """
    for i in range(ng):
        band = _band(kinds[i], par, rtol)
        bands[i] = band
        offs[i] = 0.0
        if prev_event >= 0 and guard_family(kinds[i]) == guard_family(prev_event):
            if g_start[i] <= 0.0:
                offs[i] = band - g_start[i]
        elif -band <= g_start[i] <= 0.0:
            offs[i] = band


@jit()
def violated_at_start(ng, g_prev, bands):
    """Index of the guard most violated at a segment's start (below minus its band,
    ``bands[i]`` of :func:`guard_offsets`; the largest violation relative to the band), or
    -1: the new mode does not hold at all, so that event fires at once.

    Parameters
    ----------
    ng : int
        Number of guards [-].
    g_prev : numpy.ndarray
        The shifted guards at the segment's start [their units].
    bands : numpy.ndarray
        Their bands [their units].

    Returns
    -------
    int
        The guard's index, or -1 [-].
    """
    worst, found = -1.0, -1
    for i in range(ng):
        rel = g_prev[i] / bands[i]
        if rel < worst:
            worst, found = rel, i
    return found


@jit()
def step_to(t, y, f, t_hit, rtol, atol, max_step, par, mode, paper, K, vec):
    """Error-controlled steps from ``(t, y)`` (derivative ``f``) to ``t_hit`` without
    guards: the state at a located event is reached by true steps. Returns ``(status,
    nfev)`` and leaves the state at ``t_hit`` in ``y`` and its derivative in ``f``; ``K``
    (7 x N_STATE) and ``vec`` (3 x N_STATE) are scratch.

    Parameters
    ----------
    t : float
        Start time [s].
    y, f : numpy.ndarray
        The state and its derivative, updated in place [state units, state units / s].
    t_hit : float
        End time [s].
    rtol : float
        Relative tolerance [-].
    atol : numpy.ndarray
        Absolute tolerances [state units].
    max_step : float
        Largest step [s].
    par : numpy.record
        The drop's parameter record (:func:`decel.model.layout.param_record`) [SI].
    mode : Mode
        The segment's mode (:class:`~decel.model.layout.Mode`).
    paper : bool
        True for the ``"paper"`` variant, False for ``"consistent"`` [-].
    K, vec : numpy.ndarray
        Scratch.

    Returns
    -------
    tuple of int
        The :class:`~decel.solvers.settings.Status` code and the evaluations [-].
    """
    ynew, err, tmp = vec[0], vec[1], vec[2]
    h = t_hit - t
    nfev = 1
    rejected = False
    steps = 0
    while t < t_hit:
        if steps >= _MAX_STEPS:
            return _STEPS, nfev
        h, last, fit = fit_step(t, h, t_hit, max_step)
        if fit == FIT_AT_END:
            break
        if fit == FIT_UNDERFLOW:
            return _UNDERFLOW, nfev
        dp_step(y, f, h, par, mode, paper, K, ynew, err, tmp)
        nfev += 6
        en = error_norm(err, atol, rtol, y, ynew)
        if not math.isfinite(en):
            return _NONFINITE, nfev
        if en > 1.0:
            h = shrink_step(h, en)
            rejected = True
            continue
        t = t_hit if last else t + h
        y[:] = ynew
        f[:] = K[6]
        steps += 1
        h = grow_step(h, en, rejected)
        rejected = False
    return _OK, nfev
