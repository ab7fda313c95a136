"""Peak accelerations refined between the steps, compiled.

A peak read off the accepted steps depends on where the steps fell. :func:`refine_peaks`
re-integrates the few steps around the largest samples with fixed sub-steps and fits a
parabola through the largest sub-step value, so the reported peak is the peak of the
motion, not of the sampling (``tests/test_drop.py`` holds it against ``max_step`` runs).
"""

from __future__ import annotations

import math

import numpy as np

from decel._jit import jit
from decel.model.equations import rhs_into
from decel.model.layout import N_STATE, Mode, State
from decel.solvers.settings import SETTINGS
from decel.solvers.stepper import dp_step

__all__ = ["refine_peaks", "mode_of", "REFINE_SUBSTEPS", "PEAK_BAND", "PEAK_STEPS"]

REFINE_SUBSTEPS = SETTINGS.refine_substeps  # fixed sub-steps per step of the refinement [-]
PEAK_BAND = SETTINGS.peak_band  # refine steps whose ends reach (1 - this) x the largest [-]
PEAK_STEPS = SETTINGS.peak_steps  # at most this many candidate steps are refined [-]
_SUB, _BAND, _NPEAK = REFINE_SUBSTEPS, PEAK_BAND, PEAK_STEPS
_N = N_STATE
_ZD, _zD = int(State.Zd), int(State.zd)


@jit()
def mode_of(md):
    """The :class:`~decel.model.layout.Mode` of a segment's record
    (:data:`~decel.model.layout.MODE_DTYPE`).

    Parameters
    ----------
    md : numpy.record
        One segment's record [-].

    Returns
    -------
    Mode
        The segment's mode.
    """
    return Mode(md["contact"], md["phase"], md["sZ"], md["sz"], md["grip"], md["wall"],
                md["strike"], md["crushing"])


@jit()
def _refine_window(par, paper, t0, y0, t1, md, payload):
    """The largest acceleration inside one step ``[t0, t1]`` of mode record ``md``, from
    ``y0``: ``SETTINGS.refine_substeps`` fixed Dormand-Prince sub-steps and a parabola
    through the largest sub-step value and its neighbours [m/s^2] (``-inf`` for an empty
    step). ``payload``: the payload's ``|Z'' + z''|``, else the container's ``|Z''|``."""
    if t1 <= t0:
        return -math.inf
    mode = mode_of(md)
    h = (t1 - t0) / _SUB
    K = np.zeros((7, _N))
    ynew = np.zeros(_N)
    err = np.zeros(_N)
    tmp = np.zeros(_N)
    y = y0.copy()
    f = np.zeros(_N)
    rhs_into(y, par, mode, paper, f)
    a = np.empty(_SUB + 1)
    a[0] = abs(f[_ZD] + f[_zD]) if payload else abs(f[_ZD])
    for j in range(_SUB):
        dp_step(y, f, h, par, mode, paper, K, ynew, err, tmp)
        y[:] = ynew
        f[:] = K[6]
        a[j + 1] = abs(f[_ZD] + f[_zD]) if payload else abs(f[_ZD])
    j = int(np.argmax(a))
    peak = a[j]
    if 0 < j < _SUB:
        c2 = (a[j + 1] - 2.0 * peak + a[j - 1]) / (2.0 * h * h)
        c1 = (a[j + 1] - a[j - 1]) / (2.0 * h)
        if c2 < 0.0:
            peak = max(peak - c1 * c1 / (4.0 * c2), peak)
    return peak


@jit()
def _refined_peak(par, paper, ts, ys, seg_of, seg_mode, n, a, payload):
    """The refined largest ``|a|`` of the first ``n`` samples [m/s^2]: every step whose end
    samples reach ``1 - SETTINGS.peak_band`` of the largest sample (at most
    ``SETTINGS.peak_steps`` of them, largest first) is refined by :func:`_refine_window`."""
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


@jit()
def refine_peaks(par, paper, ts, ys, seg_of, seg_mode, n, Zdd, acc):
    """Refined peaks ``(max |Z''|, max |Z'' + z''|)`` [m/s^2] of one drop's samples.

    Parameters
    ----------
    par : numpy.record
        The drop's parameter record (:func:`decel.model.layout.param_record`) [SI].
    paper : bool
        True for the ``"paper"`` variant, False for ``"consistent"`` [-].
    ts : numpy.ndarray
        Sample times [s] (``ts`` of :func:`run_drop`).
    ys : numpy.ndarray
        States at ``ts``, shape ``(>= n, N_STATE)`` [state units].
    seg_of : numpy.ndarray
        Segment index of each sample, int64 [-].
    seg_mode : numpy.ndarray
        Mode of each segment, records of :data:`decel.model.layout.MODE_DTYPE` [-].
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
        (:func:`_refined_peak`).
    """
    return (_refined_peak(par, paper, ts, ys, seg_of, seg_mode, n, Zdd, False),
            _refined_peak(par, paper, ts, ys, seg_of, seg_mode, n, acc, True))
