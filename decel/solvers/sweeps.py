"""Many drops: :func:`sweep` over a parameter grid, :func:`sweep_points` over any list.

Every drop runs the compiled event-driven kernel (:mod:`decel.solvers.kernel`, the algorithm
of :func:`decel.simulate` step for step), locally on numba's threads over all cores, or in
chunks on any ``concurrent.futures.Executor`` given as ``executor`` (a process pool, or a
Dask cluster through ``dask.distributed.Client(...).get_executor()``). Only reduced results
come back (peaks, synchronism, budget closure and final energies, status), and the series at
``t_eval`` when asked for.
"""

from __future__ import annotations

import itertools
import math
import threading
from collections.abc import Mapping, Sequence
from concurrent.futures import Executor
from dataclasses import dataclass, fields
from types import MappingProxyType

import numba
import numpy as np

from decel import _validate as v
from decel.model.energy import DISSIPATION_KEYS, budget
from decel.model.equations import N_STATE, VARIANTS
from decel.model.layout import Out, Series, State, derive, param_record, param_records
from decel.model.params import UNITS, DropParams
from decel.solvers import kernel
from decel.solvers.drop import check_start, initial_state
from decel.solvers.settings import (
    RTOL_DEFAULT,
    RTOL_RANGE,
    Status,
    tolerance_scales,
)

__all__ = ["sweep", "sweep_points", "SweepResult", "GridPoints"]

_CHUNK = 2048  # most drops in one task of an executor [-]
_SAMPLE_CAPACITY = 1024  # first size of a drop's sample buffers in the kernel (grown) [-]
_SERIES = tuple(row.name for row in Series)  # the series' names, in the kernel's order


@dataclass(frozen=True)
class SweepResult:
    """Results of :func:`sweep`, each array shaped like the grid (``shape``).

    All arrays are read-only; where a drop failed its numbers are NaN (see ``status``).

    Attributes
    ----------
    axes : mapping of str to numpy.ndarray
        Field -> the values swept (grid axis order) [unit of the field,
        :data:`decel.model.params.UNITS`]; ``{"point": 0 .. n-1}`` [-] for
        :func:`sweep_points`.
    shape : tuple of int
        The grid's shape [-].
    peak_container_acceleration : numpy.ndarray
        Largest ``|Z''|`` [m/s^2] (as :class:`decel.solvers.drop.DropResult`).
    peak_payload_acceleration : numpy.ndarray
        Largest ``|Z'' + z''|`` [m/s^2] (as :class:`decel.solvers.drop.DropResult`).
    synchronism : numpy.ndarray
        The paper's ``int_0^T Z' z' dt`` [m^2/s] (:mod:`decel.model.synchrony`); NaN where
        the payload had not completed an oscillation (by that documented rule).
    synchronism_time : numpy.ndarray
        Its ``T`` [s]; NaN where incomplete.
    synchronism_complete : numpy.ndarray
        Bool [-]: False where the payload had not completed an oscillation.
    energy : mapping of str to numpy.ndarray
        Arrays [J]: ``"initial"``, ``"final"``, ``"dissipated"`` and one entry per
        dissipation channel at ``t_end``, ``"coupling_work"``, ``"closure"`` (the largest
        ``|residual|`` of the budget over the run).
    status : numpy.ndarray
        Object array of str [-]: ``"success"`` or the reason a drop stopped, with its time
        (then its numbers are NaN).
    status_code : numpy.ndarray
        The :class:`decel.solvers.settings.Status` code of each drop [-] (int).
    nsteps : numpy.ndarray
        Accepted steps of each drop [-] (int).
    lowest_z : numpy.ndarray
        The lowest payload position relative to the container centre over the run [m].
    lowest_ground_force : numpy.ndarray
        The smallest normal force of the ground over the run [N] (0 if it ever flies; a
        negative value means the ground pulled, which only the paper variant allows).
    wall_strikes : numpy.ndarray
        Number of payload-wall strikes [-] (consistent variant).
    fastest_strike : numpy.ndarray
        The largest impact speed of a strike [m/s] (0 without strikes).
    largest_wall_force : numpy.ndarray
        The largest wall force on the payload [N].
    densified : numpy.ndarray
        Times a liner was crushed to its densification [-] (wall law ``"liner"``).
    t_eval : numpy.ndarray or None
        The times [s] at which the series were kept; None without ``t_eval``.
    series : mapping of str to numpy.ndarray, or None
        With ``t_eval``, arrays ``"Z"`` [m], ``"z"`` [m], ``"Zddot"`` [m/s^2],
        ``"payload_acceleration"`` [m/s^2] of shape ``shape + (len(t_eval),)``; else None.
    base : DropParams
        The base drop (for :func:`sweep_points`, the first point).
    points : sequence of DropParams
        The drop of every grid point, in C order of the grid (a :class:`GridPoints` for
        :func:`sweep`, built on demand; a tuple for :func:`sweep_points`).
    variant : str
        ``"consistent"`` or ``"paper"`` [-].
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
    status_code: np.ndarray
    nsteps: np.ndarray
    lowest_z: np.ndarray
    lowest_ground_force: np.ndarray
    wall_strikes: np.ndarray
    fastest_strike: np.ndarray
    largest_wall_force: np.ndarray
    densified: np.ndarray
    t_eval: np.ndarray | None
    series: MappingProxyType | None
    base: DropParams
    points: Sequence[DropParams]
    variant: str

    def params_at(self, *index: int) -> DropParams:
        """The :class:`DropParams` of one grid point (its index along each axis).

        Parameters
        ----------
        *index : int
            The point's index along each axis of the grid [-].

        Returns
        -------
        DropParams
            The drop run at that point.
        """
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
    for name, arr in axes.items():  # every value on its own (field, unit and value named)
        for x in arr.tolist():
            params.replace(**{name: x})
    if len(set(axes) & _JOINTLY_CHECKED) > 1:  # checks that tie fields together: every point
        for combo in itertools.product(*(a.tolist() for a in axes.values())):
            params.replace(**dict(zip(axes, combo)))
    return axes, shape, GridPoints(params, axes, shape)


#: fields that DropParams checks together (l1 >= l0, the rattle space, a contact stiffness)
_JOINTLY_CHECKED = frozenset({"l0", "l1", "L0", "h_wall", "payload_height", "a", "b", "K"})


class GridPoints(Sequence):
    """The drops of a grid, in C order, as a read-only sequence of :class:`DropParams`
    built on demand (a design grid of 100,000 points needs no 100,000 objects).

    Parameters
    ----------
    base : DropParams
        The drop every point changes.
    axes : mapping of str to numpy.ndarray
        Field -> values [SI unit of the field], in grid-axis order.
    shape : tuple of int
        The grid's shape [-].
    """

    def __init__(self, base: DropParams, axes, shape):
        self.base, self.axes, self.shape = base, dict(axes), tuple(shape)

    def __len__(self) -> int:
        return int(np.prod(self.shape))

    def __getitem__(self, i):
        if isinstance(i, slice):
            return [self[j] for j in range(*i.indices(len(self)))]
        idx = np.unravel_index(int(i) % len(self) if i < 0 else int(i), self.shape)
        return self.base.replace(**{n: float(a[k]) for (n, a), k in zip(self.axes.items(),
                                                                          idx)})

    def param_rows(self) -> np.recarray:
        """The parameter records of every point (:func:`decel.model.layout.param_record`),
        the swept fields set and the derived ones (the rattle space, the restitution wall's
        damping factor) computed again."""
        rows = np.repeat(np.array([param_record(self.base)]), len(self)).view(np.recarray)
        mesh = np.meshgrid(*self.axes.values(), indexing="ij")
        for name, values in zip(self.axes, mesh):
            rows[name] = values.ravel()
        derive(rows)
        return rows


def _lane_inputs(points, atol_rel):
    """Per-lane parameter rows, initial states and absolute tolerances."""
    if isinstance(points, GridPoints):
        pars = points.param_rows()
        col = pars
        y0s = np.zeros((len(points), N_STATE))
        y0s[:, State.Z], y0s[:, State.Zd] = col["L0"] + col["gap"], -col["V0"]
        base = points.base
        if base.payload and base.payload_start == "equilibrium":
            springs = np.column_stack([col[n] for n in ("k", "m", "l0", "l1", "g")])
            unique, inverse = np.unique(springs, axis=0, return_inverse=True)
            y0s[:, State.z] = np.array([initial_state(base.replace(
                **dict(zip(("k", "m", "l0", "l1", "g"), row.tolist()))))[2]
                for row in unique])[inverse.ravel()]
    else:
        pars = param_records(points)
        y0s = np.array([initial_state(p) for p in points])
    atols = atol_rel * tolerance_scales(*(pars[f] for f in ("M", "m", "L0", "l1", "V0")))
    return pars, y0s, atols


def _run_chunk(pars, y0s, atols, paper, t_end, rtol, max_step, t_eval):
    """One chunk of drops on the serial compiled kernel (the task an executor runs: the
    executor's workers are the parallelism; no threading layer is touched, so a worker
    forked after a local sweep, or one of many threads, runs it safely)."""
    return kernel.run_many_serial(pars, y0s, paper, t_end, rtol, atols, max_step, t_eval,
                                  _SAMPLE_CAPACITY)


#: one local (multi-threaded) sweep at a time per process: numba's ``workqueue`` threading
#: layer aborts when two threads enter a parallel kernel at once, and each sweep already
#: uses every core
_LOCAL = threading.Lock()


def _run_local(pars, y0s, atols, paper, t_end, rtol, max_step, t_eval, workers):
    """All drops on the parallel compiled kernel, over ``workers`` threads (None: all)."""
    with _LOCAL:
        threads = numba.get_num_threads()
        numba.set_num_threads(min(workers or threads, numba.config.NUMBA_NUM_THREADS))
        try:
            return kernel.run_many(pars, y0s, paper, t_end, rtol, atols, max_step, t_eval,
                                   _SAMPLE_CAPACITY)
        finally:
            numba.set_num_threads(threads)


def sweep(
    params: DropParams,
    *,
    over: Mapping[str, Sequence[float]],
    t_end: float,
    variant: str = "consistent",
    rtol: float = RTOL_DEFAULT,
    atol_scale: float | None = None,
    t_eval: Sequence[float] | None = None,
    workers: int | None = None,
    executor: Executor | None = None,
) -> SweepResult:
    """Run one drop per point of the grid ``over`` (fields of ``params`` -> values).

    Parameters
    ----------
    params : DropParams
        The base drop; every grid point is ``params.replace(field=value, ...)``.
    over : mapping of str to sequence of float
        Numeric fields -> values, each in the unit of its field
        (:data:`decel.model.params.UNITS`), e.g. ``{"k": np.linspace(500, 3000, 200)}``
        [N/m] or several fields (Cartesian grid).
    t_end : float
        Simulated time [s], > 0.
    variant : str, optional
        ``"consistent"`` (default) or ``"paper"``, as :func:`decel.simulate` [-].
    rtol : float, optional
        Relative tolerance [-], in (0, 0.1), as :func:`decel.simulate`.
    atol_scale : float, optional
        Dimensionless scale of the absolute tolerance [-], as :func:`decel.simulate`;
        default ``rtol``.
    t_eval : sequence of float, optional
        Strictly increasing times [s] in [0, t_end] at which to keep the series.
    workers : int, optional
        Threads of the local compiled engine [-] (default: numba's, all cores); with an
        ``executor``, the chunks are sized for this many workers.
    executor : concurrent.futures.Executor, optional
        Any ``concurrent.futures.Executor`` (a process pool, a thread pool, a Dask client's
        ``get_executor()``): the drops go to it in chunks of at most 2048; default local.
        It works also after local sweeps: each task runs the serial kernel
        (:func:`decel.solvers.kernel.run_many_serial`), which a process forked after a
        local sweep (which started GNU OpenMP) can run. Local sweeps called from several
        threads at once run one at a time (each already uses every core).

    Returns
    -------
    SweepResult
        The reduced results of every drop, arrays of the grid's shape.

    Raises
    ------
    ValueError
        Bad arguments (a failed drop does not raise: see ``SweepResult.status``).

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
                       atol_scale=atol_scale, t_eval=t_eval, workers=workers,
                       executor=executor)


def sweep_points(
    points: Sequence[DropParams],
    *,
    t_end: float,
    variant: str = "consistent",
    rtol: float = RTOL_DEFAULT,
    atol_scale: float | None = None,
    t_eval: Sequence[float] | None = None,
    workers: int | None = None,
    executor: Executor | None = None,
) -> SweepResult:
    """Run one drop per entry of ``points`` (any DropParams, not a grid), all batched.

    The result has ``shape == (len(points),)`` and ``axes == {"point": 0 .. n-1}``;
    ``params_at(i)`` is ``points[i]``. Use it when the drops differ in several fields at
    once, e.g. the four panels of a figure in one call. Arguments as :func:`sweep`.

    Parameters
    ----------
    points : sequence of DropParams
        The drops, a non-empty sequence.
    t_end : float
        Simulated time [s], > 0.
    variant : str, optional
        ``"consistent"`` (default) or ``"paper"`` [-].
    rtol : float, optional
        Relative tolerance [-], in (0, 0.1).
    atol_scale : float, optional
        Dimensionless scale of the absolute tolerance [-]; default ``rtol``.
    t_eval : sequence of float, optional
        Strictly increasing times [s] in [0, t_end] at which to keep the series.
    workers : int, optional
        Threads of the local compiled engine, or the workers the chunks are sized for [-].
    executor : concurrent.futures.Executor, optional
        Runs the drops in chunks of at most 2048; default local.

    Returns
    -------
    SweepResult
        The reduced results, arrays of shape ``(len(points),)``.

    Raises
    ------
    ValueError
        Bad arguments (a failed drop does not raise: see ``SweepResult.status``).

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
                       rtol=rtol, atol_scale=atol_scale, t_eval=t_eval, workers=workers,
                       executor=executor)


def _run_points(points, axes, shape, base, *, t_end, variant, rtol, atol_scale, t_eval, workers,
                executor):
    t_end = v.positive("t_end", t_end, "s")
    v.choice("variant", variant, VARIANTS)
    rtol = v.in_range("rtol", rtol, *RTOL_RANGE, "-")
    atol_rel = rtol if atol_scale is None else v.positive("atol_scale", atol_scale, "-")
    te = np.zeros(0)
    if t_eval is not None:
        te = np.asarray(t_eval, dtype=float).ravel()
        if te.size == 0 or not np.all(np.isfinite(te)) or te.min() < 0.0 or te.max() > t_end:
            raise ValueError(f"t_eval [s]: must be finite values in [0, t_end = {t_end}]")
        if np.any(np.diff(te) <= 0.0):
            raise ValueError("t_eval [s]: must be strictly increasing")
    if workers is not None:
        if isinstance(workers, bool) or not isinstance(workers, (int, np.integer)) or workers < 1:
            raise ValueError(f"workers = {workers!r}: must be a whole number >= 1")
    if executor is not None and not isinstance(executor, Executor):
        raise ValueError(f"executor = {executor!r}: must be a concurrent.futures.Executor")
    n = len(points)
    pars, y0s, atols = _lane_inputs(points, atol_rel)
    if variant == "consistent":  # no drop may start with its payload inside the wall
        outside = np.flatnonzero(pars.payload & (np.abs(y0s[:, State.z]) >= pars.clearance))
        if outside.size:
            first = int(outside[0])
            try:
                check_start(points[first], variant, float(y0s[first, State.z]))
            except ValueError as err:
                raise ValueError(f"point {first} (and {outside.size - 1} more) of {n}: "
                                 f"{err}") from None
    paper = variant == "paper"
    args = (paper, t_end, rtol, math.inf, te)
    if executor is None:
        out, yend, ser = _run_local(pars, y0s, atols, *args, workers)
    else:
        size = max(1, min(_CHUNK, -(-n // (4 * (workers or 1)))))
        bounds = [(i, min(i + size, n)) for i in range(0, n, size)]
        futures = [executor.submit(_run_chunk, pars[a:b], y0s[a:b], atols[a:b], *args)
                   for a, b in bounds]
        parts = [f.result() for f in futures]
        out = np.concatenate([p[0] for p in parts])
        yend = np.concatenate([p[1] for p in parts])
        ser = np.concatenate([p[2] for p in parts])
    codes = out[:, Out.status].astype(int)
    status = np.full(codes.size, "success", dtype=object)
    for i in np.flatnonzero(codes != Status.success):  # the failures' messages
        status[i] = f"t = {out[i, Out.t_fail]:.9g} s: {Status(int(codes[i])).message}"
    status = status.reshape(shape)

    def lane(col):
        x = out[:, col].copy()
        x[codes != Status.success] = np.nan
        return x.reshape(shape)

    energy = {"initial": lane(Out.e0), "closure": lane(Out.closure)}
    final = budget(yend.T, np.asarray(pars), variant, e0=out[:, Out.e0])
    energy["final"] = final["total"].reshape(shape)
    for key in DISSIPATION_KEYS:
        energy[key] = final[key].reshape(shape)
    energy["dissipated"] = final["dissipated"].reshape(shape)
    energy["coupling_work"] = final["coupling_work"].reshape(shape)
    series = None
    if t_eval is not None:
        series = {k: ser[:, i].reshape(shape + (te.size,)) for i, k in enumerate(_SERIES)}
        for arr in series.values():
            arr.setflags(write=False)
    sync = lane(Out.sync)
    result = dict(
        peak_container_acceleration=lane(Out.peak_container),
        peak_payload_acceleration=lane(Out.peak_payload),
        synchronism=sync, synchronism_time=lane(Out.sync_time),
        synchronism_complete=~np.isnan(sync), status=status, status_code=codes.reshape(shape),
        nsteps=out[:, Out.nsteps].astype(int).reshape(shape), lowest_z=lane(Out.lowest_z),
        lowest_ground_force=lane(Out.lowest_ground_force),
        wall_strikes=lane(Out.wall_strikes), fastest_strike=lane(Out.fastest_strike),
        largest_wall_force=lane(Out.largest_wall_force),
        densified=lane(Out.densified),
    )
    for arr in list(result.values()) + list(energy.values()):
        arr.setflags(write=False)
    return SweepResult(
        axes=MappingProxyType({k: a.copy() for k, a in axes.items()}), shape=shape,
        energy=MappingProxyType(energy), t_eval=None if t_eval is None else te,
        series=None if series is None else MappingProxyType(series), base=base,
        points=points if isinstance(points, GridPoints) else tuple(points), variant=variant,
        **result,
    )
