"""Peak accelerations of :func:`decel.solvers.batch.lanes.run_lanes`: candidate steps and their
refinement.

The largest ``|Z''|`` or ``|Z'' + z''|`` [m/s^2] per lane: the largest stored sample, raised
by re-integrating the steps near it in fixed sub-steps (the vectorized twin of
:func:`decel.solvers.drop._refine_window`). :func:`candidate_steps` is also used by
:mod:`decel.solvers.drop`.
"""

from __future__ import annotations

import numpy as np

from decel.solvers.batch.model import LaneParams, rhs
from decel.solvers.batch.stepper import _step
from decel.solvers.peaks import REFINE_SUBSTEPS, candidate_steps

__all__ = ["refine_window"]




def refine_window(t0, y0, t1, mode, p: LaneParams, paper: bool, payload: bool):
    """Largest ``|Z''|`` (``payload=False``) or ``|Z'' + z''|`` [m/s^2] over one step per lane.

    Integrates each lane again from ``(t0, y0)`` to ``t1`` in 8 fixed Dormand-Prince
    sub-steps in the lane's ``mode`` and puts a parabola through the largest sub-sample and
    its neighbours. Lanes with ``t1 <= t0`` give ``-inf``. The vectorized twin of
    :func:`decel.solvers.drop._refine_window`.
    """
    n = np.size(t0)
    out = np.full(n, -np.inf)
    ok = t1 > t0
    if not np.any(ok):
        return out
    idx = np.flatnonzero(ok)
    pl = p.take(idx)
    md = tuple(m[idx] for m in mode)
    h = (t1[idx] - t0[idx]) / REFINE_SUBSTEPS
    y = y0[:, idx]
    f = rhs(y, pl, *md, paper)
    vals = [np.abs(f[1] + f[3]) if payload else np.abs(f[1])]
    for _ in range(REFINE_SUBSTEPS):
        y, f, _, _ = _step(y, f, h, pl, md, paper)
        vals.append(np.abs(f[1] + f[3]) if payload else np.abs(f[1]))
    a = np.array(vals)  # (sub-steps + 1, lanes)
    j = np.argmax(a, axis=0)
    cols = np.arange(a.shape[1])
    peak = a[j, cols]
    inner = (j > 0) & (j < REFINE_SUBSTEPS)
    jm, jp = np.clip(j - 1, 0, REFINE_SUBSTEPS), np.clip(j + 1, 0, REFINE_SUBSTEPS)
    am, ap = a[jm, cols], a[jp, cols]
    c2 = (ap - 2.0 * peak + am) / (2.0 * h * h)
    c1 = (ap - am) / (2.0 * h)
    with np.errstate(divide="ignore", invalid="ignore"):
        vertex = np.where(inner & (c2 < 0.0), peak - c1 * c1 / (4.0 * c2), peak)
    out[idx] = np.maximum(vertex, peak)
    return out




def _refined_peaks(store, count, p: LaneParams, paper: bool, payload: bool):
    """Peak of ``|Z''|`` or ``|Z'' + z''|`` per lane: the largest sample, raised by refining
    the candidate steps (:func:`candidate_steps`, :func:`refine_window`) all in one call."""
    a = store["ap"] if payload else store["aZ"]
    lanes, ks, amax = candidate_steps(store["t"], store["seg"], a, count)
    if lanes.size == 0:
        return amax
    y0 = store["y"][:, lanes, ks]
    mode = tuple(m[lanes, ks] for m in store["mode"])
    vals = refine_window(store["t"][lanes, ks], y0, store["t"][lanes, ks + 1], mode,
                         p.take(lanes), paper, payload)
    out = amax.copy()
    np.maximum.at(out, lanes, vals)
    return out
