"""Many drops over a parameter grid: :func:`sweep` and its :class:`SweepResult`.

The grid is the Cartesian product of the values given for one or more fields of
:class:`~decel.model.params.DropParams`. All grid points are integrated together by the batched
engine (:mod:`decel.solvers.batch.lanes`, the same algorithm as :func:`decel.simulate`, lane by
lane),
split over worker processes (both cores by default), so no Python work is done per time
step and per drop.
"""

from __future__ import annotations

import itertools
import os
from collections.abc import Mapping, Sequence
from concurrent.futures import ProcessPoolExecutor
from dataclasses import dataclass, fields
from multiprocessing import get_context
from types import MappingProxyType

import numpy as np

from decel import _validate as v
from decel.model.energy import DISSIPATION_KEYS, budget
from decel.model.equations import VARIANTS
from decel.model.params import UNITS, DropParams
from decel.solvers.batch.lanes import run_lanes
from decel.solvers.batch.model import LaneParams
from decel.springs import equilibrium

__all__ = ["sweep", "sweep_points", "SweepResult"]

_MIN_LANES_PER_WORKER = 64  # below this many drops per worker, one process is faster [-]
_SERIES = ("Z", "z", "Zddot", "payload_acceleration")


@dataclass(frozen=True)
class SweepResult:
    """Results of :func:`sweep`, each array shaped like the grid (``shape``).
    axes : mapping field -> the values swept (grid axis order).
    peak_container_acceleration, peak_payload_acceleration : largest ``|Z''|`` and
        ``|Z'' + z''|`` [m/s^2] (as :class:`decel.solvers.drop.DropResult`).
    synchronism, synchronism_time : the paper's ``int_0^T Z' z' dt`` [m^2/s] and ``T`` [s]
        (:mod:`decel.model.synchrony`); ``synchronism_complete`` is False where the payload had
        not completed an oscillation (the value there is NaN by that documented rule).
    energy : mapping of arrays [J]: ``"initial"``, ``"final"``, ``"dissipated"`` and one
        entry per dissipation channel at ``t_end``, ``"coupling_work"``, ``"closure"`` (the
        largest ``|residual|`` of the budget over the run).
    status : ``"success"`` or the reason a drop stopped (then its numbers are NaN).
    t_eval, series : with ``t_eval`` [s], arrays ``Z``, ``z``, ``Zddot``,
        ``payload_acceleration`` of shape ``shape + (len(t_eval),)``.
    """
    axes: MappingProxyType
    shape: tuple[int, ...]
    peak_container_acceleration: np.ndarray
    peak_payload_acceleration: np.ndarray
    synchronism: np.ndarray
    synchronism_time: np.ndarray
    synchronism_complete: np.ndarray
    energy: MappingProxyType
    status: np.ndarray
    nsteps: np.ndarray
    t_eval: np.ndarray | None
    series: MappingProxyType | None
    base: DropParams
    points: tuple[DropParams, ...]
    variant: str

    def params_at(self, *index: int) -> DropParams:
        """The :class:`DropParams` of one grid point (its index along each axis)."""
        return self.points[int(np.ravel_multi_index(index, self.shape))]


def _grid(params: DropParams, over: Mapping[str, Sequence[float]]):
    if not isinstance(params, DropParams):
        raise ValueError(f"params = {params!r}: must be a decel.DropParams")
    if not isinstance(over, Mapping) or not over:
        raise ValueError(f"over = {over!r}: must be a non-empty mapping field -> values")
    numeric = [f.name for f in fields(DropParams) if f.name in UNITS]
    axes = {}
    for name, vals in over.items():
        if name not in numeric:
            raise ValueError(f"over: {name!r} is not a numeric DropParams field; known: "
                             f"{', '.join(numeric)}")
        arr = np.asarray(vals, dtype=float).ravel()
        if arr.size == 0:
            raise ValueError(f"over[{name!r}] [{UNITS[name]}]: no values")
        axes[name] = arr
    shape = tuple(a.size for a in axes.values())
    points = [params.replace(**dict(zip(axes, combo)))
              for combo in itertools.product(*(a.tolist() for a in axes.values()))]
    return axes, shape, points


def _z0(p: DropParams) -> float:
    if p.payload and p.payload_start == "equilibrium":

        return equilibrium(k=p.k, m=p.m, l0=p.l0, l1=p.l1, g=p.g)
    return 0.0


def _run_chunk(args):
    points, kw = args
    lanes = LaneParams.stack(points)
    z0 = np.array([_z0(p) for p in points])
    return run_lanes(lanes, z0, **kw)


def sweep(
    params: DropParams,
    *,
    over: Mapping[str, Sequence[float]],
    t_end: float,
    variant: str = "consistent",
    rtol: float = 1e-8,
    atol: float | None = None,
    t_eval: Sequence[float] | None = None,
    workers: int | None = None,
) -> SweepResult:
    """Run one drop per point of the grid ``over`` (fields of ``params`` -> values).
    Parameters
    ----------
    params : the base drop; every grid point is ``params.replace(field=value, ...)``.
    over : e.g. ``{"k": np.linspace(500, 3000, 200)}`` or several fields (Cartesian grid).
    t_end : simulated time [s]; variant, rtol, atol : as :func:`decel.simulate`.
    t_eval : times [s] in [0, t_end] at which to keep the series (optional).
    workers : processes to use (default: the machine's cores, at most 2 here); 1 runs inline.

    Examples
    --------
    >>> import decel
    >>> s = decel.sweep(decel.presets["energy-balance"], over={"k": [800.0, 1600.0]},
    ...                 t_end=0.05, workers=1)
    >>> s.shape, s.status.tolist()
    ((2,), ['success', 'success'])
    """
    axes, shape, points = _grid(params, over)
    return _run_points(points, axes, shape, params, t_end=t_end, variant=variant, rtol=rtol,
                       atol=atol, t_eval=t_eval, workers=workers)


def sweep_points(
    points: Sequence[DropParams],
    *,
    t_end: float,
    variant: str = "consistent",
    rtol: float = 1e-8,
    atol: float | None = None,
    t_eval: Sequence[float] | None = None,
    workers: int | None = None,
) -> SweepResult:
    """Run one drop per entry of ``points`` (any DropParams, not a grid), all batched.
    The result has ``shape == (len(points),)`` and ``axes == {"point": 0 .. n-1}``;
    ``params_at(i)`` is ``points[i]``. Use it when the drops differ in several fields at
    once, e.g. the four panels of a figure in one call. Arguments as :func:`sweep`.

    Examples
    --------
    >>> import decel
    >>> pts = [decel.presets["contour-eps3500-H1"], decel.presets["contour-eps6000-H1-damped"]]
    >>> decel.sweep_points(pts, t_end=0.05, workers=1).status.tolist()
    ['success', 'success']
    """
    points = list(points)
    if not points or not all(isinstance(q, DropParams) for q in points):
        raise ValueError("points: must be a non-empty sequence of decel.model.params.DropParams")
    axes = {"point": np.arange(len(points), dtype=float)}
    return _run_points(points, axes, (len(points),), points[0], t_end=t_end, variant=variant,
                       rtol=rtol, atol=atol, t_eval=t_eval, workers=workers)


def _run_points(points, axes, shape, base, *, t_end, variant, rtol, atol, t_eval, workers):
    t_end = v.positive("t_end", t_end, "s")
    v.choice("variant", variant, VARIANTS)
    rtol = v.in_range("rtol", rtol, 0.0, 0.1, "-")
    atol_rel = rtol if atol is None else v.positive("atol", atol, "-")
    te = None
    if t_eval is not None:
        te = np.asarray(t_eval, dtype=float).ravel()
        if te.size == 0 or not np.all(np.isfinite(te)) or te.min() < 0.0 or te.max() > t_end:
            raise ValueError(f"t_eval [s]: must be finite values in [0, t_end = {t_end}]")
        if np.any(np.diff(te) <= 0.0):
            raise ValueError("t_eval [s]: must be strictly increasing")
    if workers is None:
        workers = min(os.cpu_count() or 1, 2)
    workers = int(v.positive("workers", workers, "-"))
    n = len(points)
    workers = max(1, min(workers, n // _MIN_LANES_PER_WORKER))
    kw = dict(t_end=t_end, variant=variant, rtol=rtol, atol_rel=atol_rel, t_eval=te)
    chunks = [points[i::workers] for i in range(workers)]  # interleaved: balanced costs
    if workers == 1:
        parts = [_run_chunk((points, kw))]
    else:
        with ProcessPoolExecutor(workers, mp_context=get_context("fork")) as ex:
            parts = list(ex.map(_run_chunk, [(c, kw) for c in chunks]))
    order = np.concatenate([np.arange(i, n, workers) for i in range(workers)])
    inv = np.empty(n, dtype=int)
    inv[order] = np.arange(n)

    def per_lane(key):
        return np.concatenate([p[key] for p in parts])[inv].reshape(shape)

    y_end = np.concatenate([p["state_end"] for p in parts], axis=1)[:, inv]
    energy = {"initial": per_lane("e0"), "closure": per_lane("closure")}

    lanes = LaneParams.stack(points)
    final = budget(y_end, lanes, variant, e0=energy["initial"].ravel())
    energy["final"] = final["total"].reshape(shape)
    for key in DISSIPATION_KEYS:
        energy[key] = final[key].reshape(shape)
    energy["dissipated"] = final["dissipated"].reshape(shape)
    energy["coupling_work"] = final["coupling_work"].reshape(shape)
    series = None
    if te is not None:
        series = {k: np.concatenate([p[k] for p in parts], axis=0)[inv].reshape(
            shape + (te.size,)) for k in _SERIES}
        for arr in series.values():
            arr.setflags(write=False)
    sync = per_lane("synchronism")
    out = dict(
        peak_container_acceleration=per_lane("peak_container_acceleration"),
        peak_payload_acceleration=per_lane("peak_payload_acceleration"),
        synchronism=sync, synchronism_time=per_lane("synchronism_time"),
        synchronism_complete=~np.isnan(sync), status=per_lane("status"),
        nsteps=per_lane("nsteps"),
    )
    for arr in list(out.values()) + list(energy.values()):
        arr.setflags(write=False)
    return SweepResult(
        axes=MappingProxyType({k: a.copy() for k, a in axes.items()}), shape=shape,
        energy=MappingProxyType(energy), t_eval=te,
        series=None if series is None else MappingProxyType(series), base=base,
        points=tuple(points), variant=variant, **out,
    )
