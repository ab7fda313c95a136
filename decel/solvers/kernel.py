"""The event-driven drop, compiled: one algorithm for one drop and for many (numba).

This is the algorithm of the readable reference path (``engine="reference"`` of
:func:`decel.solvers.drop.simulate`: segments between events, the Dormand-Prince 5(4)
stepper of :mod:`decel.solvers.stepper`, the guards and switches of :mod:`decel.model.events`,
stick/slip, the peak refinement of :mod:`decel.solvers.peaks`, the synchronism of
:mod:`decel.model.synchrony`), written once on plain floats and arrays so that numba compiles
it. The reference and this kernel take the same steps; ``tests/test_kernel.py`` holds them
equal on every preset (events, peaks, budget) to 1e-9.

Contract (shared with the reference through :mod:`decel.solvers.settings`):

- parameters: one float array in the order of :data:`decel.solvers.settings.PARAM_FIELDS`
  (derived from :class:`~decel.model.params.DropParams`);
- events: codes of :class:`decel.solvers.settings.EventKind` (the rows of
  :data:`decel.model.events.EVENT_TABLE`);
- failures: codes of :class:`decel.solvers.settings.Status`, each with its message;
- constants: :data:`decel.solvers.settings.SETTINGS`.

Everything is compiled on first use and cached on disk (``cache=True``), so a fresh process
loads it in well under a second; ``python -m decel.bench`` reports cold and warm times. Where
numba finds no writable cache folder (a read-only install, with neither the package's
``__pycache__`` nor ``NUMBA_CACHE_DIR`` nor the user's cache folder writable) the kernel is
compiled in memory on first use in each process instead, with one warning that says so.

Events (the guarantee, stated in the README's "What the event detection guarantees"): every
guard is watched from the start of each segment whatever its sign (:func:`_offsets`,
:func:`_violated_at_start`), and a step whose guard is positive at both ends is screened for
a dip (the curvature of the last three values, the exact slopes of length and speed guards,
:func:`_guard_slope`) and searched on its interpolant where the screens allow one
(:func:`_dip`).

Threads and processes: :func:`run_many` spreads the drops over the cores (numba's threading
layer); :func:`run_many_serial` runs them one after the other, for the workers of an
executor (``decel.sweep(..., executor=...)``), which bring their own parallelism. A process
forked after a parallel kernel ran cannot use GNU OpenMP again, but it can run the serial
kernel, so a fork-based process pool works after local sweeps.
"""

from __future__ import annotations

import math
import warnings

import numpy as np
from numba import njit, prange

from decel.model.events import LIFT_DEFLECTION, REGRIP_AT_REST
from decel.solvers.settings import (
    I_A,
    I_B,
    I_K,
    I_L0,
    I_M,
    I_V0,
    SETTINGS,
    EventKind,
    I_a,
    I_alpha,
    I_b,
    I_Ba,
    I_c,
    I_c_wall,
    I_Delta,
    I_delta,
    I_e_c,
    I_g,
    I_gap,
    I_h_wall,
    I_k,
    I_k_wall,
    I_l0,
    I_l1,
    I_m,
    I_payload,
    I_payload_height,
    Status,
    guard_family,
    guard_scale,
    parabola_dips,
)
from decel.solvers.stepper import (
    DP_A,
    DP_B,
    DP_C,
    DP_E,
    DP_P,
    GOLDEN,
    LAST_STEP_SLACK,
    MAX_FACTOR,
    MIN_FACTOR,
    ORDER_EXP,
    SAFETY,
)

__all__ = ["run_drop", "run_many", "run_many_serial", "sample_forces", "refine_peaks",
           "sample_budget", "fill_release", "synchronism_of", "forces", "N_OUT_SCALARS"]

_NO_CACHE_WARNED = []  # one warning per process when no cache folder can be written


def _jit(**options):
    """``numba.njit(cache=True, **options)`` where numba can write its cache, else
    ``numba.njit(**options)`` (compiled in memory on first use), with one warning."""
    def decorate(fn):
        try:
            return njit(cache=True, **options)(fn)
        except RuntimeError as err:
            if "no locator available" not in str(err):
                raise
            if not _NO_CACHE_WARNED:
                _NO_CACHE_WARNED.append(True)
                warnings.warn(f"decel: numba finds no writable cache folder for {__file__}; "
                              "the drop engine is compiled in memory on first use in each "
                              "process (set NUMBA_CACHE_DIR to a writable folder to keep it)",
                              RuntimeWarning, stacklevel=2)
            return njit(**options)(fn)
    return decorate


_N = 14  # state length [-] (decel.model.equations.N_STATE)
_NG = 13  # guard kinds [-]
_TOUCH, _LIFT, _BOTTOM, _PHASE = int(EventKind.touch), int(EventKind.lift), \
    int(EventKind.bottom), int(EventKind.phase)
_ZTURN, _ZREL, _zTURN, _zREL = int(EventKind.Z_turn), int(EventKind.Z_release), \
    int(EventKind.z_turn), int(EventKind.z_release)
_RELEASE, _REGRIP, _WALL, _WALL_OFF = int(EventKind.release), int(EventKind.regrip), \
    int(EventKind.wall), int(EventKind.wall_off)
_OK, _BOTTOMED, _ZENO, _SEGMENTS, _STEPS, _UNDERFLOW, _NONFINITE, _FULL = (
    int(Status.success), int(Status.bottomed_out), int(Status.zeno), int(Status.too_many_segments),
    int(Status.too_many_steps), int(Status.step_underflow), int(Status.non_finite),
    int(Status.buffer_full))
_CRUSHED = int(Status.crushed)
_CRUSH = int(EventKind.crush)
_MAX_SEGMENTS = SETTINGS.max_segments
_MAX_ZERO = SETTINGS.max_zero_segments
_MAX_STEPS = SETTINGS.max_steps
_SUB = SETTINGS.refine_substeps
_BAND = SETTINGS.peak_band
_NPEAK = SETTINGS.peak_steps
_ZRES = SETTINGS.z_resolution
_ROOT_ITERS = SETTINGS.root_iterations
_ROOT_XTOL = SETTINGS.root_xtol
_TOUCH_TIME = SETTINGS.touch_time
_NERR = SETTINGS.error_components
_LIFT_DEFLECTION = LIFT_DEFLECTION
_GUARD_BAND = SETTINGS.guard_band
_DIP_ITERS = SETTINGS.dip_iterations
_ROOT_RTOL = 4.0 * np.finfo(float).eps
_A = np.zeros((7, 6))
for _i, _row in enumerate(DP_A):
    for _j, _x in enumerate(_row):
        _A[_i, _j] = _x
_B = np.array(DP_B)
_C = np.array(DP_C)
_E = np.array(DP_E)
_P = np.array(DP_P)
#: number of scalars returned per drop by :func:`run_many` [-]
N_OUT_SCALARS = 16


# ----------------------------------------------------------------------------- the model
@_jit()
def _sgn(x):
    return 1 if x > 0.0 else -1


@_jit()
def _direction(v, current):
    """The sliding direction of velocity ``v``: its sign, or ``current`` when ``v`` is
    exactly 0 (a turn has just set it to zero: the direction the turn chose holds)."""
    if v > 0.0:
        return 1
    if v < 0.0:
        return -1
    return current


@_jit()
def _wall(y, par, contact, wall):
    """``(force, damping, through_ground)`` of :func:`decel.model.equations.wall_force`."""
    if wall == 0 or par[I_payload] == 0.0:
        return 0.0, 0.0, False
    c = par[I_L0] - par[I_h_wall] - 0.5 * par[I_payload_height]
    if contact:
        e, e_dot = par[I_L0] - y[0], -y[1]
    else:
        e, e_dot = 0.0, 0.0
    if wall < 0:
        d, d_dot = e - c - y[2], e_dot - y[3]
        damp = par[I_c_wall] * d * d_dot
        return par[I_k_wall] * d + damp, damp, contact
    d, d_dot = y[2] - c, y[3]
    damp = par[I_c_wall] * d * d_dot
    return -(par[I_k_wall] * d + damp), damp, False


@_jit()
def _penetrations(y, par, contact):
    """``(d_bottom, d_bottom', d_top, d_top')`` [m, m/s] (the model's ``wall_penetration``)."""
    c = par[I_L0] - par[I_h_wall] - 0.5 * par[I_payload_height]
    if contact:
        e, e_dot = par[I_L0] - y[0], -y[1]
    else:
        e, e_dot = 0.0, 0.0
    return e - c - y[2], e_dot - y[3], y[2] - c, y[3]


@_jit()
def forces(y, par, contact, phase, sZ, sz, paper, grip, wall):
    """Forces and accelerations of one mode, compiled (:func:`decel.model.equations.forces`).

    Parameters
    ----------
    y : numpy.ndarray
        State (:data:`decel.model.equations.N_STATE` entries; the first four are read:
        ``Z`` [m], ``Z'`` [m/s], ``z`` [m], ``z'`` [m/s]).
    par : numpy.ndarray
        Parameter row in :data:`decel.solvers.settings.PARAM_FIELDS` order [SI].
    contact, phase, sZ, sz, paper, grip, wall : int
        The mode (:class:`decel.model.equations.Mode`) and ``paper`` (1 for the paper
        variant) [-].

    Returns
    -------
    tuple of float
        ``(Zdd, zdd, phi_Z, phi_z, elastic, spring, ground, wall, wall_damping)``:
        accelerations [m/s^2] and forces [N], as :func:`decel.model.equations.forces`.
    """
    Z, Zd, z, zd = y[0], y[1], y[2], y[3]
    M, g = par[I_M], par[I_g]
    F_Z = -M * g - par[I_Ba] * sZ * Zd * Zd
    elastic = 0.0
    phi_Z = 0.0
    grips = contact and (grip or paper)
    if grips:
        e = par[I_L0] - Z
        if e < 0.0:
            e = 0.0
        r = math.sqrt(e)
        if phase == 1:
            elastic = par[I_a] * r + par[I_K] * e + par[I_b] * e * e
        else:
            elastic = 4.0 * par[I_a] * r + par[I_K] * e + par[I_c]
        F_Z += elastic - par[I_A] * Zd - par[I_B] * sZ * Zd * Zd
        phi_Z = -par[I_Delta] * sZ
    if par[I_payload] == 0.0:
        if sZ == 0:
            return 0.0, 0.0, -F_Z, 0.0, elastic, 0.0, elastic - par[I_A] * Zd - F_Z, 0.0, 0.0
        N = elastic - par[I_A] * Zd - par[I_B] * sZ * Zd * Zd + phi_Z if grips else 0.0
        return (F_Z + phi_Z) / M, 0.0, phi_Z, 0.0, elastic, 0.0, N, 0.0, 0.0
    m = par[I_m]
    s = math.sqrt(z * z + par[I_l1] * par[I_l1])
    f = -4.0 * par[I_k] * z * (s - par[I_l0]) / s
    P0 = f - par[I_alpha] * zd
    if not paper:
        w, w_damp, w_gnd = _wall(y, par, contact, wall)
        W_gnd = w if w_gnd else 0.0
        if not w_gnd:
            P0 += w
        Q = -m * g + W_gnd
        if sz != 0:
            phi_z = -par[I_delta] * sz
            if sZ != 0:
                Zdd = (F_Z + phi_Z - P0 - phi_z) / M
            else:
                Zdd = 0.0
                phi_Z = -(F_Z - P0 - phi_z)
            zdd = (Q + P0 + phi_z) / m - Zdd
        else:
            zdd = 0.0
            if sZ != 0:
                Zdd = (F_Z + phi_Z + Q) / (M + m)
            else:
                Zdd = 0.0
                phi_Z = -(F_Z + Q)
            phi_z = m * Zdd - Q - P0
        N = elastic - par[I_A] * Zd - par[I_B] * sZ * Zd * Zd + phi_Z if grips else 0.0
        return Zdd, zdd, phi_Z, phi_z, elastic, f, N, w, w_damp
    if sZ != 0:
        Zdd = (F_Z + phi_Z - f) / M
    else:
        Zdd = 0.0
        phi_Z = -(F_Z - f)
    if sz != 0:
        phi_z = -par[I_delta] * sz
        zdd = (-m * g + P0 + phi_z) / (M + m)
    else:
        zdd = 0.0
        phi_z = m * g - P0
    N = elastic - par[I_A] * Zd - par[I_B] * sZ * Zd * Zd + phi_Z if grips else 0.0
    return Zdd, zdd, phi_Z, phi_z, elastic, f, N, 0.0, 0.0


@_jit()
def _rhs(y, par, contact, phase, sZ, sz, paper, grip, wall, out):
    """:func:`decel.model.equations.rhs` into ``out``."""
    Zd, zd = y[1], y[3]
    fr = forces(y, par, contact, phase, sZ, sz, paper, grip, wall)
    grips = contact and (grip or paper)
    aZ = abs(Zd)
    payload = par[I_payload] != 0.0
    out[0] = Zd
    out[1] = fr[0]
    out[2] = zd
    out[3] = fr[1]
    out[4] = par[I_A] * Zd * Zd if grips else 0.0
    out[5] = par[I_B] * aZ * Zd * Zd if grips else 0.0
    out[6] = -fr[2] * Zd
    out[7] = par[I_Ba] * aZ * Zd * Zd
    out[8] = par[I_alpha] * zd * zd if payload else 0.0
    out[9] = -fr[3] * zd if payload else 0.0
    out[10] = -fr[5] * Zd if paper else 0.0
    out[11] = Zd * zd
    out[12] = 0.0
    out[13] = 0.0
    if not paper:
        if wall != 0 and payload:
            pen = _penetrations(y, par, contact)
            out[12] = fr[8] * (pen[1] if wall < 0 else pen[3])


# ----------------------------------------------------------------------------- the stepper
@_jit()
def _step(t, y, f0, h, par, contact, phase, sZ, sz, paper, grip, wall, K, ynew, err, tmp):
    """One Dormand-Prince step (:func:`decel.solvers.stepper.dp_step`): K[0] = f0 on entry;
    fills K[1..6], ``ynew`` and ``err``."""
    K[0, :] = f0
    for s in range(1, 6):
        for j in range(_N):
            acc = 0.0
            for q in range(s):
                acc += _A[s, q] * K[q, j]
            tmp[j] = y[j] + h * acc
        _rhs(tmp, par, contact, phase, sZ, sz, paper, grip, wall, K[s])
    for j in range(_N):
        ynew[j] = y[j] + h * (_B[0] * K[0, j] + _B[2] * K[2, j] + _B[3] * K[3, j]
                              + _B[4] * K[4, j] + _B[5] * K[5, j])
    _rhs(ynew, par, contact, phase, sZ, sz, paper, grip, wall, K[6])
    for j in range(_N):
        err[j] = h * (_E[0] * K[0, j] + _E[2] * K[2, j] + _E[3] * K[3, j] + _E[4] * K[4, j]
                      + _E[5] * K[5, j] + _E[6] * K[6, j])


@_jit()
def _dense(y, K, h, s, out):
    """Dense-output state at fraction ``s`` of a step (:func:`decel.solvers.stepper.dp_dense`)."""
    w0 = s * (_P[0, 0] + s * (_P[0, 1] + s * (_P[0, 2] + s * _P[0, 3])))
    w2 = s * (_P[2, 0] + s * (_P[2, 1] + s * (_P[2, 2] + s * _P[2, 3])))
    w3 = s * (_P[3, 0] + s * (_P[3, 1] + s * (_P[3, 2] + s * _P[3, 3])))
    w4 = s * (_P[4, 0] + s * (_P[4, 1] + s * (_P[4, 2] + s * _P[4, 3])))
    w5 = s * (_P[5, 0] + s * (_P[5, 1] + s * (_P[5, 2] + s * _P[5, 3])))
    w6 = s * (_P[6, 0] + s * (_P[6, 1] + s * (_P[6, 2] + s * _P[6, 3])))
    for j in range(_N):
        out[j] = y[j] + h * (w0 * K[0, j] + w2 * K[2, j] + w3 * K[3, j]
                             + w4 * K[4, j] + w5 * K[5, j] + w6 * K[6, j])


# ----------------------------------------------------------------------------- guards
@_jit()
def _guard(kind, y, par, contact, phase, sZ, sz, paper, grip, wall):
    """Value of guard ``kind`` (:data:`decel.model.events.EVENT_TABLE`) at state ``y``."""
    if kind == _TOUCH:
        return y[0] - par[I_L0]
    if kind == _LIFT:
        return par[I_L0] - y[0]
    if kind == _BOTTOM:
        return y[0]
    if kind == _CRUSH:
        c = par[I_L0] - par[I_h_wall] - 0.5 * par[I_payload_height]
        return 2.0 * c - (par[I_L0] - y[0])
    if kind == _PHASE:
        s = 1.0 if phase == 1 else -1.0
        return s * (par[I_e_c] - (par[I_L0] - y[0]))
    if kind == _ZTURN:
        return sZ * y[1]
    if kind == _zTURN:
        return sz * y[3]
    if kind == _WALL:
        pen = _penetrations(y, par, contact)
        return -max(pen[0], pen[2])
    if kind == _WALL_OFF:
        pen = _penetrations(y, par, contact)
        return pen[0] if wall < 0 else pen[2]
    if kind == _REGRIP:
        return -forces(y, par, contact, phase, _direction(y[1], sZ), sz, paper, True,
                       wall)[6]
    fr = forces(y, par, contact, phase, sZ, sz, paper, grip, wall)
    if kind == _RELEASE:
        return fr[6]
    if kind == _ZREL:
        return par[I_Delta] - abs(fr[2])
    return par[I_delta] - abs(fr[3])


@_jit()
def _guard_slope(kind, y, f, par, contact, phase, sZ, sz, wall):
    """Time derivative of guard ``kind`` at state ``y`` with derivative ``f``, for the guards
    of lengths and speeds (exact: they are linear in the state); NaN for the force guards,
    whose derivative is not at hand."""
    if kind == _TOUCH or kind == _BOTTOM or kind == _CRUSH:
        return y[1]
    if kind == _LIFT:
        return -y[1]
    if kind == _PHASE:
        return y[1] if phase == 1 else -y[1]
    if kind == _ZTURN:
        return sZ * f[1]
    if kind == _zTURN:
        return sz * f[3]
    if kind == _WALL or kind == _WALL_OFF:
        pen = _penetrations(y, par, contact)
        bottom = -y[1] - y[3] if contact else -y[3]  # d/dt of e - c - z
        if kind == _WALL:
            return -bottom if pen[0] >= pen[2] else -y[3]
        return bottom if wall < 0 else y[3]
    return math.nan


@_jit()
def _guard_list(par, contact, phase, sZ, sz, paper, grip, wall, kinds):
    """The guards of a mode, in the order of :meth:`decel.model.events.Switcher.guards`;
    returns their number (kinds written into ``kinds``)."""
    n = 0
    if contact:
        kinds[n] = _LIFT
        kinds[n + 1] = _BOTTOM
        n += 2
        if not math.isinf(par[I_e_c]):
            kinds[n] = _PHASE
            n += 1
        if not paper and par[I_payload] != 0.0:
            kinds[n] = _CRUSH
            n += 1
        if not paper:
            kinds[n] = _RELEASE if grip else _REGRIP
            n += 1
    else:
        kinds[n] = _TOUCH
        n += 1
    if sZ == 0:
        kinds[n] = _ZREL
        n += 1
    elif (contact and grip and (par[I_Delta] > 0.0 or par[I_B] > 0.0)) or par[I_Ba] > 0.0:
        kinds[n] = _ZTURN
        n += 1
    if par[I_payload] != 0.0 and par[I_delta] > 0.0:
        kinds[n] = _zREL if sz == 0 else _zTURN
        n += 1
    if not paper and par[I_payload] != 0.0:
        kinds[n] = _WALL if wall == 0 else _WALL_OFF
        n += 1
    return n


@_jit()
def _g_dense(kind, off, s, y, K, h, par, contact, phase, sZ, sz, paper, grip, wall, tmp):
    """Guard ``kind`` plus ``off`` at fraction ``s`` of a step, on its dense output."""
    _dense(y, K, h, s, tmp)
    return _guard(kind, tmp, par, contact, phase, sZ, sz, paper, grip, wall) + off


@_jit()
def _root(kind, off, g1, s1, y, K, h, par, contact, phase, sZ, sz, paper, grip, wall, tmp):
    """Fraction of the step in ``[0, s1]`` where the guard plus ``off`` vanishes (``g1`` its
    value at ``s1``, not positive): :func:`decel.solvers.stepper._root` with scipy's ``brentq``
    (xtol 1e-15, rtol 4 eps), step for step."""
    if g1 == 0.0:
        return s1
    lo = _g_dense(kind, off, 0.0, y, K, h, par, contact, phase, sZ, sz, paper, grip, wall, tmp)
    if lo <= 0.0:
        return 0.0
    hi = _g_dense(kind, off, s1, y, K, h, par, contact, phase, sZ, sz, paper, grip, wall, tmp)
    if hi > 0.0:
        return s1
    xpre, xcur = 0.0, s1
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
        fcur = _g_dense(kind, off, xcur, y, K, h, par, contact, phase, sZ, sz, paper, grip, wall,
                        tmp)
    return xcur


@_jit()
def _dip(kind, off, g0, gm, g1, y, K, h, par, contact, phase, sZ, sz, paper, grip, wall,
         tmp):
    """The grazing check of one accepted step whose guard is positive at both ends.

    ``gm`` is the guard at the step's midpoint on the dense output; when the parabola
    through the three values (``g0``, ``gm``, ``g1``) comes within its own curvature of zero,
    the interpolant's minimum is searched by golden section. Returns the fraction of the step
    at which the guard is not positive (the minimum found, or the midpoint), or -1 when it
    stays positive.
    """
    if gm <= 0.0:
        return 0.5
    if not _parabola_dips(g0, gm, g1):
        return -1.0
    a, b = 0.0, 1.0
    c = b - GOLDEN * (b - a)
    d = a + GOLDEN * (b - a)
    gc = _g_dense(kind, off, c, y, K, h, par, contact, phase, sZ, sz, paper, grip, wall, tmp)
    gd = _g_dense(kind, off, d, y, K, h, par, contact, phase, sZ, sz, paper, grip, wall, tmp)
    for _ in range(_DIP_ITERS):
        if gc <= 0.0:
            return c
        if gd <= 0.0:
            return d
        if gc < gd:
            b, d, gd = d, c, gc
            c = b - GOLDEN * (b - a)
            gc = _g_dense(kind, off, c, y, K, h, par, contact, phase, sZ, sz, paper, grip, wall,
                          tmp)
        else:
            a, c, gc = c, d, gd
            d = a + GOLDEN * (b - a)
            gd = _g_dense(kind, off, d, y, K, h, par, contact, phase, sZ, sz, paper, grip, wall,
                          tmp)
    return c if gc <= 0.0 else (d if gd <= 0.0 else -1.0)


_guard_scale = _jit()(guard_scale)
_guard_family = _jit()(guard_family)
_parabola_dips = _jit()(parabola_dips)


@_jit()
def _band(kind, par, rtol):
    """How far below zero a guard at a segment's start is still on its boundary [its unit]:
    ``guard_band rtol`` times its scale (the event that started the segment is located on
    the dense output and reached by a true step, which differ by about the local error)."""
    weight = (par[I_M] + (par[I_m] if par[I_payload] != 0.0 else 0.0)) * par[I_g]
    return _GUARD_BAND * rtol * _guard_scale(kind, par[I_L0], par[I_V0],
                                                              weight)


@_jit()
def _offsets(ng, kinds, g_start, par, rtol, prev_event, offs, bands):
    """``offs[i]``, the shift of guard ``i`` at a segment's start (``prev_event``: the event
    that started it, -1 for none): a guard of its family that is not positive starts at
    plus its band; any other guard in ``[-band, 0]`` is shifted by its band; else 0. A
    guard so shifted is watched from the segment's start. ``bands[i]`` gets its band."""
    for i in range(ng):
        band = _band(kinds[i], par, rtol)
        bands[i] = band
        offs[i] = 0.0
        if prev_event >= 0 and _guard_family(kinds[i]) == _guard_family(prev_event):
            if g_start[i] <= 0.0:
                offs[i] = band - g_start[i]
        elif -band <= g_start[i] <= 0.0:
            offs[i] = band


@_jit()
def _violated_at_start(ng, g_prev, bands):
    """Index of the guard most violated at a segment's start (below minus its band,
    ``bands[i]`` of :func:`_offsets`; the largest violation relative to the band), or -1:
    the new mode does not hold at all, so that event fires at once."""
    worst, found = -1.0, -1
    for i in range(ng):
        rel = g_prev[i] / bands[i]
        if rel < worst:
            worst, found = rel, i
    return found


# ----------------------------------------------------------------------------- switches
@_jit()
def _container_turn(y, par, contact, phase, sZ, sz, paper, grip, wall):
    if contact and grip and par[I_Delta] > 0.0:
        held = forces(y, par, contact, phase, 0, sz, paper, grip, wall)[2]
        return 0 if abs(held) <= par[I_Delta] else -_sgn(held)
    acc = forces(y, par, contact, phase, 1, sz, paper, grip, wall)[0]
    return _sgn(acc) if acc != 0.0 else -sZ


@_jit()
def _payload_turn(y, par, contact, phase, sZ, sz, paper, grip, wall):
    if par[I_payload] == 0.0:
        return 1
    if par[I_delta] > 0.0:
        held = forces(y, par, contact, phase, sZ, 0, paper, grip, wall)[3]
        return 0 if abs(held) <= par[I_delta] else -_sgn(held)
    acc = forces(y, par, contact, phase, sZ, 1, paper, grip, wall)[1]
    return _sgn(acc) if acc != 0.0 else -sz


# ----------------------------------------------------------------------------- one segment
@_jit()
def _error_norm(err, atol, rtol, y, ynew):
    acc = 0.0
    for j in range(_NERR):
        sc = atol[j] + rtol * max(abs(y[j]), abs(ynew[j]))
        acc += (err[j] / sc) ** 2
    return math.sqrt(acc / _NERR)


@_jit()
def _to_event(t, y, f, t_hit, rtol, atol, max_step, par, contact, phase, sZ, sz, paper, grip,
              wall, work):
    """Error-controlled steps from ``(t, y)`` to ``t_hit`` without guards (the sub-segment of
    :func:`decel.solvers.stepper.integrate_segment`); returns (status, nfev) and leaves the
    state at ``t_hit`` in ``y``."""
    K, ynew, err, tmp = work[0], work[1][0], work[1][1], work[1][2]
    h = t_hit - t
    nfev = 1
    rejected = False
    steps = 0
    while t < t_hit:
        if steps >= _MAX_STEPS:
            return _STEPS, nfev
        h = min(h, max_step)
        remaining = t_hit - t
        tiny = 16.0 * np.spacing(max(abs(t), 1.0))
        if remaining <= tiny:
            break
        last = h >= remaining * (1.0 - LAST_STEP_SLACK)
        if last:
            h = remaining
        if h <= tiny:
            return _UNDERFLOW, nfev
        _step(t, y, f, h, par, contact, phase, sZ, sz, paper, grip, wall, K, ynew, err, tmp)
        nfev += 6
        en = _error_norm(err, atol, rtol, y, ynew)
        if not math.isfinite(en):
            return _NONFINITE, nfev
        if en > 1.0:
            h *= max(MIN_FACTOR, SAFETY * en**ORDER_EXP)
            rejected = True
            continue
        t = t_hit if last else t + h
        y[:] = ynew
        f[:] = K[6]
        steps += 1
        grow = min(MAX_FACTOR, SAFETY * en**ORDER_EXP) if en > 0.0 else MAX_FACTOR
        h *= min(grow, 1.0) if rejected else grow
        rejected = False
    return _OK, nfev


# ----------------------------------------------------------------------------- one drop
@_jit()
def run_drop(par, y0, paper, t_end, rtol, atol, max_step, t_eval, ts, ys, seg_of, seg_t,
             seg_mode, ev_t, ev_kind, ev_speed, series, counts):
    """Integrate one drop; the samples, segments, events and series go into the arrays given.

    ``counts`` receives the numbers of samples, segments and events written, nfev and
    nsteps; see :func:`decel.solvers.drop.simulate` for the wrapper.
    Returns ``(status, t_fail)``; status :class:`~decel.solvers.settings.Status`
    (``buffer_full``: an output array was too short; call again with larger ones).

    Parameters
    ----------
    par : numpy.ndarray
        The drop's parameters in the order of :data:`decel.solvers.settings.PARAM_FIELDS`
        (:func:`decel.solvers.settings.param_array`) [SI unit of each field].
    y0 : numpy.ndarray
        Initial state, 12 entries (:func:`decel.solvers.drop.initial_state`)
        [m, m/s, m, m/s, J (seven entries), m^2/s].
    paper : bool
        True for the ``"paper"`` variant, False for ``"consistent"`` [-].
    t_end : float
        Simulated time [s], > 0.
    rtol : float
        Relative tolerance [-].
    atol : numpy.ndarray
        Absolute tolerance of each of the 12 state components [unit of that component].
    max_step : float
        Largest step [s]; ``inf`` for no limit.
    t_eval : numpy.ndarray
        Increasing times [s] in ``[0, t_end]`` at which ``series`` is filled; may be empty.
    ts : numpy.ndarray
        Output, float64 of length ``cap_s``: the sample times [s] (a time repeats at each
        event).
    ys : numpy.ndarray
        Output, float64 of shape ``(cap_s, 12)``: the state at each sample [state units].
    seg_of : numpy.ndarray
        Output, int64 of length ``cap_s``: the index of each sample's segment [-].
    seg_t : numpy.ndarray
        Output, float64 of shape ``(cap_g, 2)``: start and end time of each segment [s].
    seg_mode : numpy.ndarray
        Output, int64 of shape ``(cap_g, 4)``: each segment's mode, ``(contact (1 or 0),
        phase, sZ, sz)`` [-].
    ev_t : numpy.ndarray
        Output, float64 of length ``cap_e``: the time of each event [s].
    ev_kind : numpy.ndarray
        Output, int64 of length ``cap_e``: the :class:`~decel.solvers.settings.EventKind`
        code of each event [-].
    series : numpy.ndarray
        Output, float64 of shape ``(4, len(t_eval))``: ``Z`` [m], ``z`` [m], ``Z''``
        [m/s^2] and ``Z'' + z''`` [m/s^2] at ``t_eval`` (dense output).
    counts : numpy.ndarray
        Output, int64 of length >= 5: samples, segments, events, nfev, nsteps [-].

    Returns
    -------
    status : int
        The :class:`~decel.solvers.settings.Status` code [-].
    t_fail : float
        Time at which the run stopped [s]: the end time on success, else where it failed
        (for ``zeno``, the start of the last segment).
    """
    cap_s, cap_g, cap_e = ts.shape[0], seg_t.shape[0], ev_t.shape[0]
    n_eval = t_eval.shape[0]
    K = np.zeros((7, _N))
    vec = np.zeros((4, _N))
    ynew, err, tmp, dtmp = vec[0], vec[1], vec[2], vec[3]
    subK = np.zeros((7, _N))
    subv = np.zeros((3, _N))
    f = np.zeros(_N)
    y = y0.copy()
    kinds = np.zeros(_NG, dtype=np.int64)
    g_prev = np.zeros(_NG)
    g_new = np.zeros(_NG)
    armed = np.zeros(_NG, dtype=np.bool_)
    offs = np.zeros(_NG)
    bands = np.zeros(_NG)
    ymid = np.zeros(_N)
    g_back = np.zeros(_NG)  # each guard one accepted step before g_prev (same segment)
    h_back = 0.0  # the step between g_back and g_prev [s]; 0 when not at hand
    contact = par[I_gap] == 0.0
    phase, sZ, sz = 1, -1, 1
    grip, wall = True, 0
    sz = _payload_turn(y, par, contact, phase, sZ, sz, paper, grip, wall)
    h_touch = rtol * _TOUCH_TIME
    t = 0.0
    h = h_touch if contact else -1.0
    n_s = n_g = n_e = 0
    prev_event = -1  # the event that started the current segment
    nfev = nsteps = zero_run = 0
    ptr = 0
    if n_eval > 0:
        _rhs(y, par, contact, phase, sZ, sz, paper, grip, wall, f)
        while ptr < n_eval and t_eval[ptr] <= 0.0:
            series[0, ptr] = y[0]
            series[1, ptr] = y[2]
            series[2, ptr] = f[1]
            series[3, ptr] = f[1] + f[3]
            ptr += 1
    while True:
        if n_g >= _MAX_SEGMENTS:
            return _SEGMENTS, t
        if n_g >= cap_g:
            return _FULL, t
        ng = _guard_list(par, contact, phase, sZ, sz, paper, grip, wall, kinds)
        # ------------------------------------------------ integrate_segment
        t0 = t
        _rhs(y, par, contact, phase, sZ, sz, paper, grip, wall, f)
        seg_nfev = 1
        if h < 0.0:
            d0 = d1 = 0.0
            for j in range(_NERR):
                sc = atol[j] + rtol * abs(y[j])
                d0 += (y[j] / sc) ** 2
                d1 += (f[j] / sc) ** 2
            d0 = math.sqrt(d0 / _NERR)
            d1 = math.sqrt(d1 / _NERR)
            h = 1e-6 if d0 < 1e-5 or d1 < 1e-5 else 0.01 * d0 / d1
            h = min(h, t_end - t)
        h = min(h, max_step, t_end - t)
        for i in range(ng):
            g_prev[i] = _guard(kinds[i], y, par, contact, phase, sZ, sz, paper, grip, wall)
        # a guard on its boundary (within the band below zero) is watched from the start,
        # shifted by the band; one below the band fires at once (_violated_at_start)
        _offsets(ng, kinds, g_prev, par, rtol, prev_event, offs, bands)
        for i in range(ng):
            g_prev[i] += offs[i]
            armed[i] = g_prev[i] > 0.0
        h_back = 0.0
        # a guard already violated at the start fires there: the mode holds for no time,
        # a zero-length segment that leaves no sample
        violated = _violated_at_start(ng, g_prev, bands)
        fired = kinds[violated] if violated >= 0 else -1
        if fired < 0:
            if n_s >= cap_s:
                return _FULL, t
            ts[n_s] = t
            ys[n_s] = y
            seg_of[n_s] = n_g
            n_s += 1
        seg_steps = 0
        rejected = False
        while fired < 0 and t < t_end:
            if seg_steps >= _MAX_STEPS:
                return _STEPS, t
            h = min(h, max_step)
            remaining = t_end - t
            tiny = 16.0 * np.spacing(max(abs(t), 1.0))
            if remaining <= tiny:
                break
            last = h >= remaining * (1.0 - LAST_STEP_SLACK)
            if last:
                h = remaining
            if h <= tiny:
                return _UNDERFLOW, t
            _step(t, y, f, h, par, contact, phase, sZ, sz, paper, grip, wall, K, ynew, err, tmp)
            seg_nfev += 6
            en = _error_norm(err, atol, rtol, y, ynew)
            if not math.isfinite(en):
                return _NONFINITE, t
            if en > 1.0:
                h *= max(MIN_FACTOR, SAFETY * en**ORDER_EXP)
                rejected = True
                continue
            first = -1
            t_hit = math.inf
            have_mid = False
            for i in range(ng):
                g_new[i] = _guard(kinds[i], ynew, par, contact, phase, sZ, sz, paper, grip,
                                  wall) + offs[i]
            for i in range(ng):
                if not armed[i]:
                    continue
                if g_new[i] <= 0.0:
                    s_hit = _root(kinds[i], offs[i], g_new[i], 1.0, y, K, h, par, contact,
                                  phase, sZ, sz, paper, grip, wall, dtmp)
                else:  # positive at both ends: a dip below zero inside the step?
                    # a guard of a length or a speed falls at the start and rises at the end
                    # around an interior minimum; for one that does not, there is none
                    if h_back > 0.0:
                        # the guard's curvature from its last three values: a parabola of
                        # that curvature through both ends stays above zero when they are
                        # more than four times its sag h^2 |g''| / 8 up
                        curv = 2.0 * ((g_new[i] - g_prev[i]) / h - (g_prev[i] - g_back[i])
                                      / h_back) / (h + h_back)
                        if min(g_prev[i], g_new[i]) > 0.5 * abs(curv) * h * h:
                            continue
                    d0 = _guard_slope(kinds[i], y, K[0], par, contact, phase, sZ, sz, wall)
                    if not math.isnan(d0):
                        d1 = _guard_slope(kinds[i], ynew, K[6], par, contact, phase, sZ, sz,
                                          wall)
                        if d0 >= 0.0 or d1 <= 0.0:
                            continue
                    if not have_mid:
                        _dense(y, K, h, 0.5, ymid)
                        have_mid = True
                    gm = _guard(kinds[i], ymid, par, contact, phase, sZ, sz, paper, grip,
                                wall) + offs[i]
                    s_neg = _dip(kinds[i], offs[i], g_prev[i], gm, g_new[i], y, K, h, par,
                                 contact, phase, sZ, sz, paper, grip, wall, dtmp)
                    if s_neg < 0.0:
                        continue
                    s_hit = _root(kinds[i], offs[i], -1.0, s_neg, y, K, h, par, contact,
                                  phase, sZ, sz, paper, grip, wall, dtmp)
                if t + s_hit * h < t_hit:
                    first = i
                    t_hit = t + s_hit * h
            t1 = t_hit if first >= 0 else (t_end if last else t + h)
            while ptr < n_eval and t_eval[ptr] <= t1:
                _dense(y, K, h, (t_eval[ptr] - t) / h, dtmp)
                _rhs(dtmp, par, contact, phase, sZ, sz, paper, grip, wall, tmp)
                series[0, ptr] = dtmp[0]
                series[1, ptr] = dtmp[2]
                series[2, ptr] = tmp[1]
                series[3, ptr] = tmp[1] + tmp[3]
                ptr += 1
            if first >= 0:
                dt = t_hit - t
                if dt > 0.0:
                    st, sub_nfev = _to_event(t, y, f, t_hit, rtol, atol, max_step, par, contact,
                                             phase, sZ, sz, paper, grip, wall, (subK, subv))
                    if st != _OK:
                        return st, t
                    seg_nfev += sub_nfev - 1
                t = t_hit
                fired = kinds[first]
                seg_steps += 1
                break
            h_next = h
            for i in range(ng):
                if offs[i] != 0.0 and g_new[i] - offs[i] > 0.0:  # positive now: unshifted
                    g_new[i] -= offs[i]
                    offs[i] = 0.0
                    h_next = 0.0  # the values jumped: no curvature from them
                if g_new[i] > 0.0:
                    armed[i] = True
                g_back[i] = g_prev[i]
                g_prev[i] = g_new[i]
            h_back = h_next
            t = t_end if last else t + h
            y[:] = ynew
            f[:] = K[6]
            if n_s >= cap_s:
                return _FULL, t
            ts[n_s] = t
            ys[n_s] = y
            seg_of[n_s] = n_g
            n_s += 1
            seg_steps += 1
            grow = min(MAX_FACTOR, SAFETY * en**ORDER_EXP) if en > 0.0 else MAX_FACTOR
            h *= min(grow, 1.0) if rejected else grow
            rejected = False
        if fired >= 0 and violated < 0:
            if n_s >= cap_s:
                return _FULL, t
            ts[n_s] = t
            ys[n_s] = y
            seg_of[n_s] = n_g
            n_s += 1
        # ------------------------------------------------ end of the segment
        nfev += seg_nfev
        nsteps += seg_steps
        seg_t[n_g, 0] = t0
        seg_t[n_g, 1] = t
        seg_mode[n_g, 0] = 1 if contact else 0
        seg_mode[n_g, 1] = phase
        seg_mode[n_g, 2] = sZ
        seg_mode[n_g, 3] = sz
        seg_mode[n_g, 4] = 1 if grip else 0
        seg_mode[n_g, 5] = wall
        n_g += 1
        zero_run = zero_run + 1 if t == t0 else 0
        counts[0], counts[1], counts[2], counts[3], counts[4] = n_s, n_g, n_e, nfev, nsteps
        if zero_run > _MAX_ZERO:
            return _ZENO, t0
        if fired < 0:
            break
        if n_e >= cap_e:
            return _FULL, t
        ev_t[n_e] = t
        ev_kind[n_e] = fired
        ev_speed[n_e] = math.nan
        n_e += 1
        counts[2] = n_e
        # ------------------------------------------------ the switch
        if fired == _TOUCH:
            contact, phase, sZ, grip = True, 1, _sgn(y[1]), True
        elif fired == _LIFT:
            contact, phase, sZ, grip = False, 1, _sgn(y[1]), True
        elif fired == _BOTTOM:
            return _BOTTOMED, t
        elif fired == _CRUSH:
            return _CRUSHED, t
        elif fired == _PHASE:
            phase = 3 - phase
        elif fired == _ZTURN:
            y[1] = 0.0
            sZ = _container_turn(y, par, contact, phase, sZ, sz, paper, grip, wall)
        elif fired == _ZREL:
            sZ = -_sgn(forces(y, par, contact, phase, sZ, sz, paper, grip, wall)[2])
        elif fired == _zTURN:
            y[3] = 0.0
            sz = _payload_turn(y, par, contact, phase, sZ, sz, paper, grip, wall)
        elif fired == _zREL:
            sz = -_sgn(forces(y, par, contact, phase, sZ, sz, paper, grip, wall)[3])
        elif fired == _RELEASE:
            if par[I_L0] - y[0] <= _LIFT_DEFLECTION * par[I_L0]:  # at e = 0: a plain lift
                contact, phase, sZ, grip = False, 1, _sgn(y[1]), True
                ev_kind[n_e - 1] = _LIFT
            elif sZ == 0:  # stuck on the ground, released: the ground's force fell
                grip, sZ = False, 1  # through zero, the rest lift it: upwards
            else:
                grip, sZ = False, _direction(y[1], sZ)
        elif fired == _REGRIP:
            grip = True
            if abs(y[1]) <= REGRIP_AT_REST * par[I_V0]:  # at rest: a turn as well
                y[1] = 0.0
                sZ = _container_turn(y, par, contact, phase, sZ, sz, paper, grip, wall)
            else:
                sZ = _direction(y[1], sZ)
        elif fired == _WALL:
            pen = _penetrations(y, par, contact)
            wall = -1 if abs(pen[0]) <= abs(pen[2]) else 1
            ev_speed[n_e - 1] = pen[1] if wall < 0 else pen[3]
        else:
            wall = 0
        if fired == _TOUCH:
            h = min(h, h_touch)
        prev_event = ev_kind[n_e - 1]
    counts[0], counts[1], counts[2], counts[3], counts[4] = n_s, n_g, n_e, nfev, nsteps
    return _OK, t


# ----------------------------------------------------------------------------- after the run
@_jit()
def sample_forces(par, paper, ys, seg_of, seg_mode, n):
    """``Z''``, ``z''`` [m/s^2], the elastic contact force [N] and the shell phase (0 in
    flight) at the first ``n`` samples, each in the mode of its segment.

    Parameters
    ----------
    par : numpy.ndarray
        The drop's parameters in the order of :data:`decel.solvers.settings.PARAM_FIELDS`
        [SI unit of each field].
    paper : bool
        True for the ``"paper"`` variant, False for ``"consistent"`` [-].
    ys : numpy.ndarray
        States, shape ``(>= n, 12)`` [state units] (``ys`` of :func:`run_drop`).
    seg_of : numpy.ndarray
        Segment index of each sample, int64 [-].
    seg_mode : numpy.ndarray
        Mode of each segment, int64 of shape ``(segments, 4)``: ``(contact, phase, sZ, sz)``
        [-].
    n : int
        Number of samples to evaluate [-].

    Returns
    -------
    Zdd : numpy.ndarray
        Container acceleration ``Z''`` at each sample, length ``n`` [m/s^2].
    zdd : numpy.ndarray
        Payload acceleration relative to the container ``z''``, length ``n`` [m/s^2].
    fc : numpy.ndarray
        Elastic contact force of the ground, length ``n`` [N].
    ph : numpy.ndarray
        Shell phase, int64 of length ``n``: 0 airborne (or off the ground), 1 or 2 while
        the ground pushes [-].
    gf : numpy.ndarray
        Normal force of the ground on the container, length ``n`` [N].
    wf : numpy.ndarray
        Force of the wall on the payload, length ``n`` [N], upward positive.
    """
    Zdd = np.empty(n)
    zdd = np.empty(n)
    fc = np.empty(n)
    gf = np.empty(n)
    wf = np.empty(n)
    ph = np.empty(n, dtype=np.int64)
    for i in range(n):
        md = seg_mode[seg_of[i]]
        contact, grip = md[0] == 1, md[4] == 1
        fr = forces(ys[i], par, contact, md[1], md[2], md[3], paper, grip, md[5])
        Zdd[i], zdd[i], fc[i], gf[i], wf[i] = fr[0], fr[1], fr[4], fr[6], fr[7]
        ph[i] = md[1] if contact and (grip or paper) else 0
    return Zdd, zdd, fc, ph, gf, wf


@_jit()
def _refine_window(par, paper, t0, y0, t1, md, payload):
    """:func:`decel.solvers.peaks.refine_window` (``-inf`` for an empty step)."""
    if t1 <= t0:
        return -math.inf
    contact, phase, sZ, sz = md[0] == 1, md[1], md[2], md[3]
    grip, wall = md[4] == 1, md[5]
    h = (t1 - t0) / _SUB
    K = np.zeros((7, _N))
    ynew = np.zeros(_N)
    err = np.zeros(_N)
    tmp = np.zeros(_N)
    y = y0.copy()
    f = np.zeros(_N)
    _rhs(y, par, contact, phase, sZ, sz, paper, grip, wall, f)
    a = np.empty(_SUB + 1)
    a[0] = abs(f[1] + f[3]) if payload else abs(f[1])
    for j in range(_SUB):
        _step(t0 + j * h, y, f, h, par, contact, phase, sZ, sz, paper, grip, wall, K, ynew, err,
              tmp)
        y[:] = ynew
        f[:] = K[6]
        a[j + 1] = abs(f[1] + f[3]) if payload else abs(f[1])
    j = int(np.argmax(a))
    peak = a[j]
    if 0 < j < _SUB:
        c2 = (a[j + 1] - 2.0 * peak + a[j - 1]) / (2.0 * h * h)
        c1 = (a[j + 1] - a[j - 1]) / (2.0 * h)
        if c2 < 0.0:
            peak = max(peak - c1 * c1 / (4.0 * c2), peak)
    return peak


@_jit()
def _refined_peak(par, paper, ts, ys, seg_of, seg_mode, n, a, payload):
    """:func:`decel.solvers.peaks.refine_peak` on the first ``n`` samples of ``a``."""
    amax = -math.inf
    for i in range(n):
        amax = max(amax, abs(a[i]))
    score = np.full(max(n - 1, 0), -math.inf)
    for k in range(n - 1):
        if seg_of[k + 1] == seg_of[k] and ts[k + 1] > ts[k]:
            e = max(abs(a[k + 1]), abs(a[k]))
            if e >= (1.0 - _BAND) * amax:
                score[k] = e
    order = np.argsort(-score, kind="mergesort")
    best = amax
    for r in range(min(_NPEAK, order.shape[0])):
        k = order[r]
        if not math.isfinite(score[k]):
            break
        best = max(best, _refine_window(par, paper, ts[k], ys[k], ts[k + 1],
                                        seg_mode[seg_of[k]], payload))
    return best


@_jit()
def refine_peaks(par, paper, ts, ys, seg_of, seg_mode, n, Zdd, acc):
    """Refined peaks ``(max |Z''|, max |Z'' + z''|)`` [m/s^2] of one drop's samples.

    Parameters
    ----------
    par : numpy.ndarray
        The drop's parameters in the order of :data:`decel.solvers.settings.PARAM_FIELDS`
        [SI unit of each field].
    paper : bool
        True for the ``"paper"`` variant, False for ``"consistent"`` [-].
    ts : numpy.ndarray
        Sample times [s] (``ts`` of :func:`run_drop`).
    ys : numpy.ndarray
        States at ``ts``, shape ``(>= n, 12)`` [state units].
    seg_of : numpy.ndarray
        Segment index of each sample, int64 [-].
    seg_mode : numpy.ndarray
        Mode of each segment, int64 of shape ``(segments, 4)``: ``(contact, phase, sZ, sz)``
        [-].
    n : int
        Number of valid samples [-].
    Zdd : numpy.ndarray
        Container acceleration ``Z''`` at the samples [m/s^2] (:func:`sample_forces`).
    acc : numpy.ndarray
        Absolute payload acceleration ``Z'' + z''`` at the samples [m/s^2].

    Returns
    -------
    tuple of float
        The refined largest ``|Z''|`` and ``|Z'' + z''|`` [m/s^2]
        (:func:`decel.solvers.peaks.refine_peak`).
    """
    return (_refined_peak(par, paper, ts, ys, seg_of, seg_mode, n, Zdd, False),
            _refined_peak(par, paper, ts, ys, seg_of, seg_mode, n, acc, True))


@_jit()
def _shell_energy(Z, par):
    """Shell energy [J] of the geometric deflection at height ``Z`` [m]
    (:func:`decel.model.energy.shell_energy`)."""
    e = max(par[I_L0] - Z, 0.0)
    a, K, b, c, e_c = par[I_a], par[I_K], par[I_b], par[I_c], par[I_e_c]
    u1 = 2.0 / 3.0 * a * e**1.5 + 0.5 * K * e * e + b / 3.0 * e**3
    if math.isfinite(e_c) and e > e_c:
        u1c = 2.0 / 3.0 * a * e_c**1.5 + 0.5 * K * e_c * e_c + b / 3.0 * e_c**3
        u2c = 8.0 / 3.0 * a * e_c**1.5 + 0.5 * K * e_c * e_c + c * e_c
        return 8.0 / 3.0 * a * e**1.5 + 0.5 * K * e * e + c * e + u1c - u2c
    return u1


@_jit()
def fill_release(par, ys, seg_of, seg_mode, n):
    """Write ``D_release`` [J] into ``ys[:n, 13]`` from the samples
    (:func:`decel.model.energy.release_losses`).

    Parameters
    ----------
    par : numpy.ndarray
        Parameter row in :data:`decel.solvers.settings.PARAM_FIELDS` order [SI].
    ys : numpy.ndarray
        Samples, one state per row; column 13 is written [J].
    seg_of : numpy.ndarray
        Segment index of every sample [-].
    seg_mode : numpy.ndarray
        Mode of every segment, one row ``(contact, phase, sZ, sz, grip, wall)`` [-].
    n : int
        Number of samples filled [-].
    """
    base, start, current = 0.0, 0.0, -1
    for i in range(n):
        md = seg_mode[seg_of[i]]
        if md[0] == 1 and md[4] == 0:
            U = _shell_energy(ys[i, 0], par)
            if seg_of[i] != current:
                if current >= 0:  # straight from one off-the-ground segment into the next
                    base = ys[i - 1, 13]
                current, start = seg_of[i], U
            ys[i, 13] = base + start - U
        else:
            if current >= 0:
                base, current = ys[i - 1, 13], -1
            ys[i, 13] = base


@_jit()
def _total_energy(y, par, paper):
    """Kinetic + gravity + springs + shell energy [J] (:func:`decel.model.energy.budget`)."""
    Z, Zd, z, zd = y[0], y[1], y[2], y[3]
    M, g = par[I_M], par[I_g]
    m = par[I_m] if par[I_payload] != 0.0 else 0.0
    if not paper:
        kin = 0.5 * M * Zd * Zd + 0.5 * m * (Zd + zd) ** 2
        grav = M * g * Z + m * g * (Z + z)
    else:
        kin = 0.5 * M * Zd * Zd + 0.5 * (M + m) * zd * zd
        grav = M * g * Z + m * g * z
    springs = 0.0
    if par[I_payload] != 0.0:
        s = math.sqrt(z * z + par[I_l1] * par[I_l1])
        springs = 2.0 * par[I_k] * ((s - par[I_l0]) ** 2 - (par[I_l1] - par[I_l0]) ** 2)
    e = max(par[I_L0] - Z, 0.0)
    a, K, b, c, e_c = par[I_a], par[I_K], par[I_b], par[I_c], par[I_e_c]
    u1 = 2.0 / 3.0 * a * e**1.5 + 0.5 * K * e * e + b / 3.0 * e**3
    shell = u1
    if math.isfinite(e_c) and e > e_c:
        u1c = 2.0 / 3.0 * a * e_c**1.5 + 0.5 * K * e_c * e_c + b / 3.0 * e_c**3
        u2c = 8.0 / 3.0 * a * e_c**1.5 + 0.5 * K * e_c * e_c + c * e_c
        shell = 8.0 / 3.0 * a * e**1.5 + 0.5 * K * e * e + c * e + u1c - u2c
    wall = 0.0
    if not paper and par[I_payload] != 0.0:
        c = par[I_L0] - par[I_h_wall] - 0.5 * par[I_payload_height]
        d = max(e - c - z, z - c, 0.0)
        wall = 0.5 * par[I_k_wall] * d * d
    return kin + grav + springs + shell + wall


@_jit()
def sample_budget(par, paper, ys, n):
    """``(e0, closure)`` [J]: the initial total energy and the largest ``|residual|`` of the
    budget over the first ``n`` samples.

    Parameters
    ----------
    par : numpy.ndarray
        The drop's parameters in the order of :data:`decel.solvers.settings.PARAM_FIELDS`
        [SI unit of each field].
    paper : bool
        True for the ``"paper"`` variant, False for ``"consistent"`` [-].
    ys : numpy.ndarray
        States, shape ``(>= n, 12)`` [state units]; the dissipated and coupling work are
        read from entries 4..10 [J].
    n : int
        Number of valid samples [-], >= 1.

    Returns
    -------
    e0 : float
        Total mechanical energy at the first sample [J].
    closure : float
        Largest ``|total + dissipated - coupling_work - e0|`` over the samples [J]
        (:func:`decel.model.energy.budget`).
    """
    e0 = _total_energy(ys[0], par, paper)
    worst = 0.0
    for i in range(n):
        y = ys[i]
        r = (_total_energy(y, par, paper) + y[4] + y[5] + y[6] + y[7] + y[8] + y[9] + y[12]
             + y[13] - y[10] - e0)
        worst = max(worst, abs(r))
    return e0, worst


@_jit()
def synchronism_of(ts, ys, n):
    """``(T, value)`` of :class:`decel.model.synchrony.SyncTracker` (NaN if incomplete).

    Parameters
    ----------
    ts : numpy.ndarray
        Sample times [s].
    ys : numpy.ndarray
        States at ``ts``, shape ``(>= n, 12)`` [state units]; ``z`` [m], ``zd`` [m/s] and
        ``S`` [m^2/s] are read.
    n : int
        Number of valid samples [-].

    Returns
    -------
    T : float
        Time of the payload's second turning point [s]; NaN if it was not reached.
    value : float
        The synchronism integral ``int_0^T Z' z' dt`` [m^2/s]; NaN if incomplete.
    """
    prev = 0.0
    t_a = zd_a = S_a = 0.0
    z_ref = ys[0, 2]
    turns = 0
    for i in range(n):
        t, zd, S, z = ts[i], ys[i, 3], ys[i, 11], ys[i, 2]
        if prev != 0.0 and (zd == 0.0 or (zd > 0.0) != (prev > 0.0)) and abs(
                z - z_ref) >= _ZRES:
            turns += 1
            z_ref = z
            if turns == 2:
                frac = 1.0 if zd == 0.0 else zd_a / (zd_a - zd)
                return t_a + (t - t_a) * frac, S_a + (S - S_a) * frac
        prev = zd
        t_a, zd_a, S_a = t, zd, S
    return math.nan, math.nan


@_jit()
def _one_lane(par, y0, paper, t_end, rtol, atol, max_step, t_eval, cap, series, out, yend):
    """One drop of :func:`run_many` with sample buffers of ``cap`` (grown until they fit)."""
    while True:
        ts = np.empty(cap)
        ys = np.empty((cap, _N))
        seg_of = np.empty(cap, dtype=np.int64)
        seg_t = np.empty((cap, 2))
        seg_mode = np.empty((cap, 6), dtype=np.int64)
        ev_t = np.empty(cap)
        ev_kind = np.empty(cap, dtype=np.int64)
        ev_speed = np.empty(cap)
        counts = np.zeros(5, dtype=np.int64)
        status, t_fail = run_drop(par, y0, paper, t_end, rtol, atol, max_step, t_eval, ts, ys,
                                  seg_of, seg_t, seg_mode, ev_t, ev_kind, ev_speed, series,
                                  counts)
        if status != _FULL:
            break
        cap *= 4
    n = counts[0]
    out[:] = math.nan
    out[0] = status
    out[1] = t_fail
    out[2] = counts[3]
    out[3] = counts[4]
    out[4] = counts[2]
    if status != _OK:
        for i in range(series.shape[1]):
            if t_eval[i] > t_fail:
                series[:, i] = math.nan
        yend[:] = math.nan
        return
    fill_release(par, ys, seg_of, seg_mode, n)
    Zdd, zdd, fc, ph, gf, wf = sample_forces(par, paper, ys, seg_of, seg_mode, n)
    acc = Zdd + zdd
    out[5], out[6] = refine_peaks(par, paper, ts, ys, seg_of, seg_mode, n, Zdd[:n], acc[:n])
    out[7], out[8] = sample_budget(par, paper, ys, n)
    out[9], out[10] = synchronism_of(ts, ys, n)
    lo = ys[0, 2]
    for i in range(n):
        lo = min(lo, ys[i, 2])
    out[11] = lo
    out[12] = gf.min() if n > 0 else 0.0
    strikes, fastest = 0, 0.0
    for i in range(counts[2]):
        if ev_kind[i] == _WALL:
            strikes += 1
            fastest = max(fastest, ev_speed[i])
    out[13] = strikes
    out[14] = fastest
    out[15] = np.abs(wf).max() if n > 0 else 0.0
    yend[:] = ys[n - 1]


@_jit(parallel=True)
def run_many(pars, y0s, paper, t_end, rtol, atols, max_step, t_eval, cap):
    """Many drops, one per row of ``pars`` (and of ``y0s``, ``atols``), spread over the cores.

    Returns ``(out, yend, series)``: ``out`` (n, :data:`N_OUT_SCALARS`) holds per drop the
    status code, the failure time [s], nfev, nsteps, events, the refined peaks of ``|Z''|``
    and ``|Z'' + z''|`` [m/s^2], ``e0`` and the budget closure [J], the synchronism ``T``
    [s] and value [m^2/s], the lowest ``z`` [m], the smallest ground force [N], the number of
    wall strikes [-], the fastest strike [m/s] and the largest wall force [N]; ``yend``
    (n, 14) the final states;
    ``series`` (n, 4, len(t_eval)) ``Z``, ``z``, ``Z''``, ``Z'' + z''`` at ``t_eval``.

    Parameters
    ----------
    pars : numpy.ndarray
        Parameter rows, shape ``(n, len(PARAM_FIELDS))``, in the order of
        :data:`decel.solvers.settings.PARAM_FIELDS` [SI unit of each field].
    y0s : numpy.ndarray
        Initial states, shape ``(n, 12)`` [m, m/s, m, m/s, J (seven entries), m^2/s].
    paper : bool
        True for the ``"paper"`` variant, False for ``"consistent"`` [-].
    t_end : float
        Simulated time of every drop [s], > 0.
    rtol : float
        Relative tolerance [-].
    atols : numpy.ndarray
        Absolute tolerances, shape ``(n, 12)`` [unit of each state component].
    max_step : float
        Largest step [s]; ``inf`` for no limit.
    t_eval : numpy.ndarray
        Increasing times [s] in ``[0, t_end]`` at which the series are kept; may be empty.
    cap : int
        First length of each drop's sample buffers [-] (grown 4x until the drop fits).

    Returns
    -------
    out : numpy.ndarray
        Shape ``(n, N_OUT_SCALARS)``, per drop: status code [-], failure time [s] (the end
        time on success), nfev [-], nsteps [-], events [-], peak ``|Z''|`` [m/s^2], peak
        ``|Z'' + z''|`` [m/s^2], ``e0`` [J], closure [J], synchronism ``T`` [s] and value
        [m^2/s] (NaN if incomplete), lowest ``z`` [m]; columns 5.. are NaN for a failed
        drop.
    yend : numpy.ndarray
        Final states, shape ``(n, 12)`` [state units]; NaN for a failed drop.
    series : numpy.ndarray
        Shape ``(n, 4, len(t_eval))``: ``Z`` [m], ``z`` [m], ``Z''`` [m/s^2] and
        ``Z'' + z''`` [m/s^2] at ``t_eval``; NaN after a failed drop's failure time.
    """
    out, yend, series = _many_outputs(pars.shape[0], t_eval.shape[0])
    for i in prange(pars.shape[0]):
        _one_lane(pars[i], y0s[i], paper, t_end, rtol, atols[i], max_step, t_eval, cap,
                  series[i], out[i], yend[i])
    return out, yend, series


@_jit()
def run_many_serial(pars, y0s, paper, t_end, rtol, atols, max_step, t_eval, cap):
    """:func:`run_many` on one thread: the same drops, one after the other; for an
    executor's workers (no threading layer is used, so it runs in a process forked after a
    parallel kernel, and in many threads at once).

    Parameters
    ----------
    pars, y0s, paper, t_end, rtol, atols, max_step, t_eval, cap
        As :func:`run_many` (SI units).

    Returns
    -------
    out, yend, series : numpy.ndarray
        As :func:`run_many`.
    """
    out, yend, series = _many_outputs(pars.shape[0], t_eval.shape[0])
    for i in range(pars.shape[0]):
        _one_lane(pars[i], y0s[i], paper, t_end, rtol, atols[i], max_step, t_eval, cap,
                  series[i], out[i], yend[i])
    return out, yend, series


@_jit()
def _many_outputs(n, n_eval):
    """The result arrays of :func:`run_many` for ``n`` drops and ``n_eval`` sample times."""
    return (np.empty((n, N_OUT_SCALARS)), np.empty((n, _N)),
            np.full((n, 4, n_eval), math.nan))
