"""Peak refinement of :func:`decel.solvers.drop.simulate`: the largest accelerations between steps.

The largest ``|Z''|`` and ``|Z'' + z''|`` [m/s^2] of a drop are refined by integrating the
candidate steps again in fixed sub-steps (:func:`refine_peak`, :func:`refine_window`), so
they do not depend on where the steps fell. The compiled twin is in :mod:`decel.solvers.kernel`.
Re-exported by :mod:`decel.solvers.drop`.
"""

from __future__ import annotations

import math

import numpy as np

from decel.model.equations import rhs
from decel.solvers.settings import SETTINGS
from decel.solvers.stepper import dp_step

__all__ = ["refine_peak", "refine_window", "candidate_steps", "REFINE_SUBSTEPS"]

REFINE_SUBSTEPS = SETTINGS.refine_substeps  # fixed sub-steps per step of the refinement [-]
PEAK_BAND = SETTINGS.peak_band  # refine steps whose ends reach (1 - this) x the largest [-]
PEAK_STEPS = SETTINGS.peak_steps  # at most this many candidate steps are refined [-]


def refine_window(p, variant, t0, y0, t1, mode, payload: bool) -> float:
    """Largest ``|Z''|`` (or ``|Z'' + z''|``) [m/s^2] over one step from ``(t0, y0)`` to
    ``t1`` in ``mode``: 8 fixed Dormand-Prince sub-steps and a parabola through the best
    sub-sample and its neighbours (``-inf`` for an empty step). The compiled twin is
    ``decel.solvers.kernel._refine_window``.

    Parameters
    ----------
    p : DropParams
        The drop.
    variant : str
        ``"paper"`` or ``"consistent"`` [-].
    t0 : float
        Start of the step [s].
    y0 : sequence of float
        State at ``t0`` [m, m/s, m, m/s, J (seven entries), m^2/s].
    t1 : float
        End of the step [s].
    mode : Mode
        The mode of the step's segment.
    payload : bool
        True for ``|Z'' + z''|``, False for ``|Z''|`` [-].

    Returns
    -------
    float
        The largest acceleration magnitude over the step [m/s^2]; ``-inf`` if ``t1 <= t0``.
    """
    if t1 <= t0:
        return -math.inf
    h = (t1 - t0) / REFINE_SUBSTEPS

    def fun(t, y):
        return rhs(t, y, p, mode, variant)

    def acc(f):
        return abs(f[1] + f[3]) if payload else abs(f[1])

    y = list(y0)
    f = fun(t0, y)
    a = [acc(f)]
    for j in range(REFINE_SUBSTEPS):
        y, f, _, _ = dp_step(fun, t0 + j * h, y, f, h)
        a.append(acc(f))
    j = int(np.argmax(a))
    peak = a[j]
    if 0 < j < REFINE_SUBSTEPS:
        c2 = (a[j + 1] - 2.0 * peak + a[j - 1]) / (2.0 * h * h)
        c1 = (a[j + 1] - a[j - 1]) / (2.0 * h)
        if c2 < 0.0:
            peak = max(peak - c1 * c1 / (4.0 * c2), peak)
    return peak


def refine_peak(p, variant, ts, seg_of, ys, segments, values, payload: bool) -> float:
    """Largest ``|Z''|`` (or ``|Z'' + z''|`` with ``payload``) [m/s^2], refined.

    The candidate steps (two consecutive samples of one segment whose larger end value
    reaches 99 % of the largest sample; at most 8, :func:`candidate_steps`) are
    integrated again in fine sub-steps (:func:`refine_window`), so the peak depends neither
    on where the steps fell nor on which side of an event it lies (``python -m decel.bench``
    reports the peaks against a run at rtol 1e-12). The batched sweep uses the same rule.

    Parameters
    ----------
    p : DropParams
        The drop.
    variant : str
        ``"paper"`` or ``"consistent"`` [-].
    ts : sequence of float
        Sample times [s].
    seg_of : sequence of int
        Index into ``segments`` of each sample's segment [-].
    ys : sequence of sequence of float
        States at ``ts`` [m, m/s, m, m/s, J (seven entries), m^2/s].
    segments : sequence of Segment
        The segments (each with its ``mode``).
    values : sequence of float
        The sampled acceleration, ``Z''`` or ``Z'' + z''`` to match ``payload`` [m/s^2].
    payload : bool
        True for the payload's ``|Z'' + z''|``, False for the container's ``|Z''|`` [-].

    Returns
    -------
    float
        The refined peak, at least the largest ``|values|`` [m/s^2].
    """
    a = np.asarray(values, dtype=float)[None, :]
    lanes, ks, amax = candidate_steps(np.asarray(ts)[None, :], np.asarray(seg_of)[None, :], a,
                                      np.array([a.shape[1]]))
    best = float(amax[0])
    for k in ks.tolist():
        mode = segments[seg_of[k]].mode
        best = max(best, refine_window(p, variant, ts[k], ys[k], ts[k + 1], mode, payload))
    return best


def candidate_steps(t, seg, a, count):
    """Steps worth refining for the peak of ``|a|``: indices k of steps (k, k+1).

    A step is two consecutive samples of one segment with ``t[k+1] > t[k]``; it is a
    candidate when the larger of its end values reaches ``(1 - 1e-2)`` times the largest
    sample (an interior maximum above the samples lies in such a step: over one step at the
    tolerances used, ``|a|`` changes near its peak by far less than 1 %). At most the 8 best,
    by their larger end value (ties by order). Arrays have shape (lanes, samples); ``count``
    is the number of valid samples per lane. Returns (lane, k) index arrays and the
    largest ``|a|`` per lane.

    Parameters
    ----------
    t : numpy.ndarray
        Sample times [s], shape (lanes, samples).
    seg : numpy.ndarray
        Segment index of each sample [-], shape (lanes, samples).
    a : numpy.ndarray
        Sampled values, shape (lanes, samples) [any unit; here m/s^2].
    count : numpy.ndarray
        Number of valid samples of each lane [-], shape (lanes,).

    Returns
    -------
    lanes : numpy.ndarray
        Lane of each candidate step [-].
    ks : numpy.ndarray
        Index ``k`` of each candidate step ``(k, k+1)`` [-], best first within a lane.
    amax : numpy.ndarray
        The largest ``|a|`` of each lane's valid samples, shape (lanes,) [unit of ``a``].
    """
    n, cap = a.shape
    k = np.arange(cap - 1)
    valid = k[None, :] < (count[:, None] - 1)
    step = valid & (seg[:, 1:] == seg[:, :-1]) & (t[:, 1:] > t[:, :-1])
    end_max = np.maximum(np.abs(a[:, 1:]), np.abs(a[:, :-1]))
    amax = np.max(np.where(np.arange(cap)[None, :] < count[:, None], np.abs(a), -np.inf), axis=1)
    cand = step & (end_max >= (1.0 - PEAK_BAND) * amax[:, None])
    score = np.where(cand, end_max, -np.inf)
    order = np.argsort(-score, axis=1, kind="stable")[:, :PEAK_STEPS]
    lanes = np.repeat(np.arange(n), order.shape[1])
    ks = order.ravel()
    keep = np.isfinite(score[lanes, ks])
    return lanes[keep], ks[keep], amax
