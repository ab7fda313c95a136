"""Calibration of a drop model on a measured trace, and synthetic traces to test it on.

- :func:`model_channels`: what an accelerometer on the container and on the payload would
  record for a drop (sampled at given times, the impact at ``t0``, through the sensor's
  low-pass filter);
- :func:`synthetic_trace`: a :class:`~decel.fit.trace.Trace` made from known parameters, with
  the noise, sampling rate and low-pass of a real sensor;
- :func:`calibrate`: fit named fields of a :class:`~decel.model.params.DropParams` (and the
  impact instant) to a trace by :func:`scipy.optimize.least_squares`, with standard errors
  and correlations from the Jacobian;
- :func:`posterior`: the same problem sampled by ``emcee`` (optional, slower).

Accelerations are kinematic (upward positive, free fall ``-g``, at rest 0): an
accelerometer's reading (specific force) minus ``g``.
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field, fields
from types import MappingProxyType

import emcee
import numpy as np
from scipy.optimize import least_squares, minimize
from scipy.signal import butter, sosfilt, sosfilt_zi
from scipy.stats import qmc

from decel import _validate as v
from decel.constants import VARIANTS, G
from decel.fit.trace import CHANNELS, Trace, onset
from decel.model.params import UNITS, DropParams
from decel.solvers.drop import SolverError
from decel.solvers.sweeps import sweep_points

__all__ = ["model_channels", "synthetic_trace", "calibrate", "Calibration", "posterior",
           "Posterior", "FILTER_ORDER", "T0_WINDOW", "FAILED_RESIDUAL", "AT_BOUND"]

FILTER_ORDER = 2  # order of the sensor's Butterworth low-pass [-]
T0_WINDOW = 5e-3  # the impact instant is fitted within this distance of its first guess [s]
_MODEL_STEP = 1e-4  # largest spacing of the fine grid the model is read on [s]
_FINE = 2  # model samples per trace sample on the filter's grid [-]
_NOISE_FLOOR = 1e-4  # smallest channel noise, as a fraction of the channel's peak [-]
_FREE_FALL_SAMPLES = 10  # pre-impact samples needed to estimate a channel's noise [-]
_DIFF_STEP = 1e-3  # finite-difference step of the Jacobian in the fields (log: relative) [-]
_XTOL = 1e-12  # tolerances of the local search (the valleys of a stick-slip model are long) [-]
_POLISH_FEV = 400  # drops of the derivative-free polish [-]
_SIMPLEX = 0.02  # size of the polish's start simplex, as a share of each search range [-]
_T0_STEP = 0.25  # finite-difference step of the impact instant, in sample intervals [-]
_NUMERIC = tuple(f.name for f in fields(DropParams) if f.name in UNITS)
#: residual of every sample [noise units] for a candidate whose drop fails (bottoms out):
#: the candidate is infeasible, its cost far above any drop that runs [-]
FAILED_RESIDUAL = 1e3
#: an estimate within this share of its search range (log where fitted in log) of a bound is
#: pinned at it: not a success [-]
AT_BOUND = 1e-3


def _lowpass(a: np.ndarray, fs: float, cutoff: float | None) -> np.ndarray:
    """A causal Butterworth low-pass (a sensor's), started at rest on the first value."""
    if cutoff is None:
        return a
    sos = butter(FILTER_ORDER, cutoff, fs=fs, output="sos")
    out, _ = sosfilt(sos, a, zi=sosfilt_zi(sos) * a[0])
    return out


def _check_cutoff(cutoff: float | None, fs: float, what: str) -> None:
    """A low-pass below the Nyquist frequency ``fs / 2`` [Hz] of ``what``, or a ValueError."""
    if cutoff is None:
        return
    cutoff = v.positive("cutoff", cutoff, "Hz")
    if cutoff >= 0.5 * fs:
        raise ValueError(f"cutoff [Hz] = {cutoff!r}: at or above the Nyquist frequency "
                         f"{0.5 * fs:.6g} Hz of {what}; a sensor's low-pass lies below it")


def _grid(t: np.ndarray) -> np.ndarray:
    """A uniform grid over ``t``, :data:`_FINE` points per sample interval (at most 0.1 ms)."""
    dt = float(np.median(np.diff(t)))
    h = min(dt, _MODEL_STEP) / _FINE
    n = int(math.ceil((t[-1] - t[0]) / h)) + 1
    return t[0] + h * np.arange(n)


def _fine_series(points: Sequence[DropParams], tau: np.ndarray, variant: str,
                 channels: Sequence[str], strict: bool = True) -> np.ndarray:
    """Accelerations [m/s^2] of each drop on the grid ``tau`` (time since impact), shape
    ``(len(points), len(channels), tau.size)``: ``-g`` before the impact, the integrator's
    dense output after it (smooth in the parameters: no interpolation of adaptive steps).
    A drop that fails raises :class:`SolverError` if ``strict``, else its rows are NaN."""
    out = np.empty((len(points), len(channels), tau.size))
    after = tau >= 0.0
    for i, p in enumerate(points):
        out[i, :, ~after] = -p.g
    if not after.any():
        return out
    t_eval = tau[after]
    if t_eval[0] > 0.0:
        t_eval = np.concatenate([[0.0], t_eval])
    s = sweep_points(list(points), t_end=float(t_eval[-1]), variant=variant, t_eval=t_eval,
                     workers=1 if len(points) == 1 else None)
    failed = np.array([x != "success" for x in s.status])
    if strict and failed.any():
        raise SolverError(f"model drop failed: {s.status[int(np.argmax(failed))]}")
    keys = {"container": "Zddot", "payload": "payload_acceleration"}
    skip = t_eval.size - int(np.count_nonzero(after))
    for j, c in enumerate(channels):
        out[:, j, after] = np.asarray(s.series[keys[c]])[:, skip:]
    out[failed] = np.nan
    return out


def _record(series: np.ndarray, grid: np.ndarray, t: np.ndarray,
            cutoff: float | None) -> np.ndarray:
    """Filter the fine series along its last axis and read it at ``t``."""
    fs = 1.0 / (grid[1] - grid[0])
    flat = series.reshape(-1, series.shape[-1])
    out = np.empty((flat.shape[0], t.size))
    for i, a in enumerate(flat):
        out[i] = np.interp(t, grid, _lowpass(a, fs, cutoff))
    return out.reshape(series.shape[:-1] + (t.size,))


def model_channels(params: DropParams, t, *, t0: float = 0.0, cutoff: float | None = None,
                   variant: str = "consistent", channels: Sequence[str] = CHANNELS
                   ) -> dict[str, np.ndarray]:
    """The accelerations [m/s^2] a sensor on each body records at times ``t`` [s].

    The container touches the ground at ``t0`` (before it, both bodies fall freely, ``-g``);
    the drop after it is the integrator's dense output (:func:`decel.sweep_points` with
    ``t_eval``) on a uniform grid finer than ``t``, passed through a causal Butterworth
    low-pass of order :data:`FILTER_ORDER` (the sensor), and read at ``t``.

    Parameters
    ----------
    params : DropParams
        The drop (its ``V0`` is the impact speed).
    t : array_like
        Sample times [s], increasing.
    t0 : float, optional
        Impact instant [s]; default 0.
    cutoff : float or None, optional
        The sensor's -3 dB frequency [Hz], below the Nyquist frequency of the fine grid;
        None (default) for no filter.
    variant : str, optional
        ``"consistent"`` (default) or ``"paper"``.
    channels : sequence of str, optional
        Among ``"container"`` (``Z''``) and ``"payload"`` (``Z'' + z''``); default both.

    Returns
    -------
    dict of str to numpy.ndarray
        Channel -> acceleration at ``t`` [m/s^2].

    Raises
    ------
    SolverError
        If the model drop fails.

    Examples
    --------
    >>> import numpy as np, decel
    >>> t = np.linspace(-0.005, 0.05, 551)
    >>> a = model_channels(decel.presets["energy-balance"], t)
    >>> round(float(a["container"][0]), 2), round(float(a["container"].max()) / 9.81)
    (-9.81, 102)
    """
    v.choice("variant", variant, VARIANTS)
    channels = tuple(channels)
    for c in channels:
        v.choice("channel", c, CHANNELS)
    if not math.isfinite(t0):
        raise ValueError(f"t0 [s] = {t0!r}: the impact instant must be finite")
    t = np.asarray(t, dtype=float)
    grid = _grid(t)
    _check_cutoff(cutoff, 1.0 / (grid[1] - grid[0]), "the model's fine grid")
    rec = _record(_fine_series([params], grid - t0, variant, channels), grid, t, cutoff)[0]
    return {c: rec[j] for j, c in enumerate(channels)}


def synthetic_trace(params: DropParams, *, t_end: float, rate: float = 10_000.0,
                    noise: float = 0.5 * G, cutoff: float | None = 2_000.0,
                    t_before: float = 5e-3, t0: float = 0.0, seed: int = 0,
                    channels: Sequence[str] = CHANNELS, variant: str = "consistent") -> Trace:
    """A trace made from known parameters, as a sensor would record it.

    Parameters
    ----------
    params : DropParams
        The true drop.
    t_end : float
        Recorded time after the impact [s], > 0.
    rate : float, optional
        Sampling rate [Hz]; default 10 kHz.
    noise : float, optional
        Standard deviation of the white measurement noise [m/s^2], >= 0; default 0.5 g.
    cutoff : float or None, optional
        The sensor's low-pass [Hz] (:func:`model_channels`); default 2 kHz.
    t_before : float, optional
        Recorded free fall before the impact [s], >= 0; default 5 ms.
    t0 : float, optional
        The impact instant on the trace's clock [s]; default 0.
    seed : int, optional
        Seed of the noise generator [-].
    channels : sequence of str, optional
        The channels recorded; default both.
    variant : str, optional
        The model variant that makes the trace; default ``"consistent"``.

    Returns
    -------
    Trace
        Samples from ``t0 - t_before`` to ``t0 + t_end`` at ``rate``.

    Examples
    --------
    >>> import decel
    >>> tr = synthetic_trace(decel.presets["energy-balance"], t_end=0.05, seed=1)
    >>> tr.channels, tr.t.size
    (('container', 'payload'), 551)
    """
    t_end = v.positive("t_end", t_end, "s")
    rate = v.positive("rate", rate, "Hz")
    noise = v.nonnegative("noise", noise, "m/s^2")
    t_before = v.nonnegative("t_before", t_before, "s")
    n = int(round((t_before + t_end) * rate)) + 1
    t = t0 - t_before + np.arange(n) / rate
    clean = model_channels(params, t, t0=t0, cutoff=cutoff, variant=variant,
                           channels=channels)
    rng = np.random.default_rng(seed)
    noisy = {c: a + noise * rng.standard_normal(a.shape) for c, a in clean.items()}
    return Trace(t, **noisy)


@dataclass(frozen=True)
class Calibration:
    """The result of :func:`calibrate` (values in SI units of each field).

    Attributes
    ----------
    params : DropParams
        The fitted drop (the start with the fitted fields replaced).
    fit : tuple of str
        The fitted fields, in the order of ``correlation``.
    estimates, stderr : mapping of str to float
        Field -> estimate and its standard error [the field's unit], from the Jacobian at the
        optimum and the residual variance, widened by ``stderr_inflation`` for correlated
        residuals.
    correlation : numpy.ndarray
        Correlation matrix of the estimates [-], in the order of ``fit``: entries near +-1
        mark parameters the trace cannot tell apart.
    t0, t0_stderr : float
        The fitted impact instant on the trace's clock and its standard error [s].
    residuals : mapping of str to numpy.ndarray
        Channel -> measured minus fitted acceleration at the trace's samples [m/s^2].
    noise : mapping of str to float
        Channel -> the noise level used as its weight [m/s^2].
    condition : float
        Condition number of ``J^T J`` [-] (large: some combination is not determined).
    nfev : int
        Model drops run by the search (global points, and per local step the residual and
        the Jacobian's columns) [-].
    success : bool
        Whether ``least_squares`` reported convergence and no estimate is pinned at a bound.
    message : str
        Its message, or why the fit is not a success.
    at_bound : tuple of str
        The fields whose estimate lies within :data:`AT_BOUND` of its search range of a
        bound (then ``success`` is False).
    autocorrelation : mapping of str to float
        Channel -> lag-one autocorrelation of its residuals [-] (0 for white noise).
    stderr_inflation : float
        The factor ``sqrt((1 + rho) / (1 - rho))`` of the most correlated channel's
        ``rho`` (at least 1) the standard errors were widened by [-].
    failed_starts : int
        Global start points whose drop failed to run, scored infeasible [-].
    impact : str
        How the impact instant was found (:meth:`decel.fit.trace.Trace.impact`).
    """

    params: DropParams
    fit: tuple[str, ...]
    estimates: Mapping[str, float]
    stderr: Mapping[str, float]
    correlation: np.ndarray
    t0: float
    t0_stderr: float
    residuals: Mapping[str, np.ndarray]
    noise: Mapping[str, float]
    condition: float
    nfev: int
    success: bool
    message: str
    at_bound: tuple[str, ...] = ()
    autocorrelation: Mapping[str, float] = field(default_factory=lambda: MappingProxyType({}))
    stderr_inflation: float = 1.0
    failed_starts: int = 0
    impact: str = ""

    def relative_stderr(self) -> dict[str, float]:
        """Field -> standard error over the estimate's magnitude [-] (inf for 0)."""
        return {k: (self.stderr[k] / abs(x) if x != 0.0 else math.inf)
                for k, x in self.estimates.items()}


def _check_fit(params: DropParams, fit, bounds) -> tuple[tuple[str, ...], np.ndarray,
                                                         np.ndarray, np.ndarray]:
    if not isinstance(params, DropParams):
        raise ValueError(f"params = {type(params).__name__} object: must be a DropParams")
    if isinstance(fit, str) or not isinstance(fit, Sequence) or not fit:
        raise ValueError(f"fit = {fit!r}: must be a non-empty sequence of DropParams field "
                         "names")
    names = tuple(fit)
    for name in names:
        if name not in _NUMERIC:
            raise ValueError(f"fit: {name!r} is not a numeric DropParams field; known: "
                             f"{', '.join(_NUMERIC)}")
    if len(set(names)) != len(names):
        raise ValueError(f"fit = {names!r}: a field is named twice")
    bounds = {} if bounds is None else dict(bounds)
    for name in bounds:
        if name not in names:
            raise ValueError(f"bounds: {name!r} is not among the fitted fields {names}")
    x0 = np.array([float(getattr(params, n)) for n in names])
    lo, hi = np.empty_like(x0), np.empty_like(x0)
    for i, name in enumerate(names):
        unit = UNITS[name]
        if name in bounds:
            try:
                lo[i], hi[i] = (float(b) for b in bounds[name])
            except (TypeError, ValueError):
                raise ValueError(f"bounds[{name!r}] [{unit}] = {bounds[name]!r}: must be "
                                 "(lo, hi)") from None
        elif x0[i] > 0.0:
            lo[i], hi[i] = x0[i] / 10.0, x0[i] * 10.0
        else:
            raise ValueError(f"bounds[{name!r}] [{unit}]: needed, the start value is "
                             f"{float(x0[i])!r} (the default bounds are x0/10 ... 10 x0)")
        if not (lo[i] < hi[i] and lo[i] >= 0.0):
            raise ValueError(f"bounds[{name!r}] [{unit}] = ({float(lo[i])!r}, "
                             f"{float(hi[i])!r}): must satisfy 0 <= lo < hi")
        if not lo[i] <= x0[i] <= hi[i]:
            raise ValueError(f"params.{name} [{unit}] = {float(x0[i])!r}: outside its bounds "
                             f"({float(lo[i])!r}, {float(hi[i])!r})")
    return names, x0, lo, hi


def _noise(trace: Trace, name: str) -> float:
    """The channel's noise [m/s^2]: the pre-impact free fall's (:meth:`Trace.impact`, robust
    to the rising edge), at least a ten-thousandth of the channel's peak."""
    a = getattr(trace, name)
    floor = _NOISE_FLOOR * float(np.max(np.abs(a + G)))
    return max(trace.impact(name).noise, floor)


class _Problem:
    """Residuals of one calibration: parameters in log space where their lower bound is > 0."""

    def __init__(self, trace, params, names, lo, hi, cutoff, variant, noise):
        self.trace, self.params, self.names = trace, params, names
        self.cutoff, self.variant, self.noise = cutoff, variant, noise
        self.log = lo > 0.0
        self.lo, self.hi = lo, hi
        self.grid = _grid(trace.t)
        self.data = np.stack([getattr(trace, c) for c in trace.channels])
        self.scale = np.array([noise[c] for c in trace.channels])[:, None]

    def to_u(self, x):
        return np.where(self.log, np.log(np.where(self.log, x, 1.0)), x)

    def to_x(self, u):
        return np.where(self.log, np.exp(np.where(self.log, u, 0.0)), u)

    def drop(self, x) -> DropParams:
        return self.params.replace(**{n: float(val) for n, val in zip(self.names, x)})

    def records(self, xs, t0, t=None):
        """Recorded channels of the drops ``xs`` at the trace's times (or ``t``)."""
        series = _fine_series([self.drop(x) for x in xs], self.grid - t0, self.variant,
                              self.trace.channels, strict=False)
        out = np.full(series.shape[:-1] + (self.trace.t.size if t is None else len(t),),
                      np.nan)
        ok = ~np.isnan(series).any(axis=(1, 2))
        if ok.any():
            out[ok] = _record(series[ok], self.grid, self.trace.t if t is None else t,
                              self.cutoff)
        return out

    def residuals(self, w):
        key = tuple(np.asarray(w, dtype=float).tolist())
        if key != getattr(self, "_key", None):
            rec = self.records([self.to_x(w[:-1])], w[-1])[0]
            res = ((self.data - rec) / self.scale).ravel()
            if not np.all(np.isfinite(res)):  # the drop failed: infeasible, not fatal
                res = np.full(res.shape, FAILED_RESIDUAL)
            self._key, self._res = key, res
        return self._res

    def jacobian(self, w):
        """Forward differences, the field columns in one batched call: a relative step in
        the fields, a quarter sample in ``t0`` (a shift of the recorded signal)."""
        w = np.asarray(w, dtype=float)
        u, t0 = w[:-1], w[-1]
        f0 = self.residuals(w).copy()
        steps = _DIFF_STEP * np.maximum(1.0, np.abs(u))
        xs = []
        for i, h in enumerate(steps):
            ui = u.copy()
            ui[i] += h
            xs.append(self.to_x(ui))
        rec = self.records(xs, t0)
        J = np.empty((f0.size, w.size))
        for i, h in enumerate(steps):
            J[:, i] = (((self.data - rec[i]) / self.scale).ravel() - f0) / h
        J[~np.isfinite(J)] = 0.0  # a neighbour that fails carries no slope
        dt = _T0_STEP / self.trace.rate  # a later impact shifts the record: r(t) -> r(t - dt)
        shifted = self.records([self.to_x(u)], t0, t=self.trace.t - dt)[0]
        J[:, -1] = (((self.data - shifted) / self.scale).ravel() - f0) / dt
        J[~np.isfinite(J)] = 0.0
        return J


def _lag1(r: np.ndarray) -> float:
    """Lag-one autocorrelation [-] of the residuals ``r``."""
    r = np.asarray(r, dtype=float) - float(np.mean(r))
    den = float(r @ r)
    return float(r[1:] @ r[:-1]) / den if den > 0.0 else 0.0


def _simplex(w: np.ndarray, lo: np.ndarray, hi: np.ndarray) -> np.ndarray:
    """A start simplex around ``w``: 2 % of each search range (the last, t0, a sample)."""
    steps = _SIMPLEX * (hi - lo)
    out = np.tile(w, (w.size + 1, 1))
    for i in range(w.size):
        out[i + 1, i] = w[i] + steps[i] if w[i] + steps[i] <= hi[i] else w[i] - steps[i]
    return out


def calibrate(trace: Trace, params: DropParams, *, fit: Sequence[str],
              bounds: Mapping[str, tuple[float, float]] | None = None,
              cutoff: float | None = None, variant: str = "consistent", starts: int = 32,
              refine: int = 3, seed: int = 0) -> Calibration:
    """Fit fields of ``params`` (and the impact instant) to a measured ``trace``.

    The model is :func:`model_channels` on the trace's own samples; each channel's residual
    is weighted by its noise (the robust spread of its free-fall samples before the impact,
    :meth:`~decel.fit.trace.Trace.impact`; a trace must start before the impact). A start
    point whose drop fails to run (the shell bottoms out) is scored infeasible, not fatal. An
    estimate pinned at a bound makes the fit no success (``at_bound``, ``message``), and the
    error bars are widened when the residuals are correlated (``stderr_inflation``). The
    impact instant ``t0`` is a nuisance parameter started where the model's onset lines up
    with the trace's (:func:`~decel.fit.trace.onset`) and kept within :data:`T0_WINDOW` of it.
    The search is global, then local: ``starts`` scrambled Sobol
    points over the bounds (and the start itself) are run in one batched call, and
    :func:`scipy.optimize.least_squares` (trust region reflective, bounded; fields with a
    positive lower bound are fitted in log) refines the ``refine`` best of them; the drop
    model is non-smooth where a body sticks, so one local search can end in a local
    minimum. The
    standard errors are ``sqrt(diag(s^2 (J^T J)^-1))`` with ``s^2`` the residual variance per
    degree of freedom.

    Parameters
    ----------
    trace : Trace
        The measured drop.
    params : DropParams
        The drop to start from; its unfitted fields are kept as they are.
    fit : sequence of str
        The numeric fields of ``DropParams`` to fit.
    bounds : mapping of str to (float, float), optional
        Field -> (lo, hi) [the field's unit], 0 <= lo < hi; default ``x0/10 ... 10 x0`` (a
        field that starts at 0 needs explicit bounds).
    cutoff : float or None, optional
        The sensor's low-pass [Hz], applied to the model as to the measurement; None
        (default) if the trace is unfiltered.
    variant : str, optional
        ``"consistent"`` (default) or ``"paper"``.
    starts : int, optional
        Sobol points of the global stage, >= 0 (0: start from ``params`` only) [-].
    refine : int, optional
        Best points refined by least squares, >= 1 [-].
    seed : int, optional
        Seed of the scrambled Sobol sequence [-].

    Returns
    -------
    Calibration
        The fitted drop, estimates, standard errors, correlations and residuals.

    Raises
    ------
    ValueError
        For a ``trace`` that is not a Trace or holds no pre-impact free fall, an unknown or
        repeated field, bad bounds, a start outside them, or a ``cutoff`` at or above the
        trace's Nyquist frequency.
    SolverError
        If the start drop, or every start point, fails to run.

    Examples
    --------
    >>> import decel
    >>> true = decel.presets["energy-balance"]
    >>> tr = synthetic_trace(true, t_end=0.03, noise=2.0, cutoff=None, seed=3)
    >>> cal = calibrate(tr, true.replace(A=60.0), fit=["A"])
    >>> abs(cal.estimates["A"] - true.A) < 3 * cal.stderr["A"]
    True
    """
    if not isinstance(trace, Trace):
        raise ValueError(f"trace = {type(trace).__name__} object: must be a decel.fit.Trace")
    v.choice("variant", variant, VARIANTS)
    names, x0, lo, hi = _check_fit(params, fit, bounds)
    _check_cutoff(cutoff, trace.rate, "the trace")
    first = trace.impact()  # a trace must start in free fall, before the impact
    t_guess = onset(trace.t, getattr(trace, trace.channels[0]))
    noise = {c: _noise(trace, c) for c in trace.channels}
    prob = _Problem(trace, params, names, lo, hi, cutoff, variant, noise)
    # start the impact instant where the model's own onset lines up with the trace's
    start_rec = prob.records([x0], 0.0)[0][0]
    if not np.all(np.isfinite(start_rec)):
        raise SolverError(f"the start drop fails to run (the shell bottoms out): params "
                          f"{dict(zip(names, x0.tolist()))}")
    t0_start = t_guess - onset(trace.t, start_rec)
    starts, refine = int(starts), int(refine)
    if starts < 0 or refine < 1:
        raise ValueError(f"starts = {starts}, refine = {refine}: need starts >= 0, refine >= 1")
    u_lo, u_hi = prob.to_u(lo), prob.to_u(hi)
    cand = [prob.to_u(x0)]
    if starts:
        unit = qmc.Sobol(d=len(names), scramble=True, seed=seed).random(starts)
        cand += list(u_lo + unit * (u_hi - u_lo))
    rec = prob.records([prob.to_x(u) for u in cand], t0_start)
    costs = [float(np.sum(((prob.data - r) / prob.scale) ** 2)) for r in rec]
    costs = [c if math.isfinite(c) else math.inf for c in costs]  # a failed drop: infeasible
    failed = int(sum(not math.isfinite(c) for c in costs))
    if failed == len(costs):
        raise SolverError(f"every one of the {len(costs)} start points fails to run (the "
                          "shell bottoms out); narrow the bounds")
    order = np.argsort(costs)[:refine]
    w_lo = np.append(u_lo, t0_start - T0_WINDOW)
    w_hi = np.append(u_hi, t0_start + T0_WINDOW)
    sol, nfev = None, len(cand)
    for i in order:
        trial = least_squares(prob.residuals, np.append(cand[i], t0_start), jac=prob.jacobian,
                              bounds=(w_lo, w_hi), method="trf", x_scale="jac",
                              xtol=_XTOL, ftol=_XTOL, gtol=_XTOL)
        nfev += int(trial.nfev) * (len(names) + 2)
        if sol is None or trial.cost < sol.cost:
            sol = trial
    # polish without derivatives (a stick that starts or ends is a kink of the cost, where
    # the Gauss-Newton steps stall), then a last local step for the Jacobian at the optimum
    def cost(w):
        w = np.clip(w, w_lo, w_hi)
        r = prob.residuals(w)
        return float(r @ r)

    nm = minimize(cost, sol.x, method="Nelder-Mead",
                  options={"initial_simplex": _simplex(sol.x, w_lo, w_hi),
                           "xatol": 1e-6, "fatol": 1e-3, "maxfev": _POLISH_FEV})
    nfev += int(nm.nfev)
    if nm.fun < 2.0 * sol.cost:
        sol = least_squares(prob.residuals, np.clip(nm.x, w_lo, w_hi), jac=prob.jacobian,
                            bounds=(w_lo, w_hi), method="trf", x_scale="jac",
                            xtol=_XTOL, ftol=_XTOL, gtol=_XTOL)
        nfev += int(sol.nfev) * (len(names) + 2)
    prob.residuals(sol.x)
    x = prob.to_x(sol.x[:-1])
    # covariance in the search variables (log fields, t0 in samples: all of order one, so
    # J^T J is well scaled), then carried to the fields' units: dx = x du where fitted in log
    t_unit = 1.0 / trace.rate
    J = sol.jac * np.append(np.ones(len(names)), t_unit)
    dof = max(sol.fun.size - J.shape[1], 1)
    s2 = float(sol.fun @ sol.fun) / dof
    JTJ = J.T @ J
    cov_u = s2 * np.linalg.pinv(JTJ, rcond=1e-13, hermitian=True)
    scale = np.append(np.where(prob.log, x, 1.0), t_unit)
    cov = cov_u * np.outer(scale, scale)
    se_white = np.sqrt(np.clip(np.diag(cov), 0.0, None))
    with np.errstate(divide="ignore", invalid="ignore"):
        corr = cov / np.outer(se_white, se_white)
    corr = corr[:-1, :-1]
    fitted = prob.drop(x)
    rec = prob.records([x], sol.x[-1])[0]
    model = {c: rec[j] for j, c in enumerate(trace.channels)}
    # correlated residuals carry less information than white ones: widen the error bars by
    # the AR(1) factor sqrt((1 + rho) / (1 - rho)) of the most correlated channel
    rho = {c: _lag1(getattr(trace, c) - model[c]) for c in trace.channels}
    worst = max(max(rho.values()), 0.0)
    inflation = math.sqrt((1.0 + worst) / (1.0 - worst)) if worst < 1.0 else math.inf
    se = se_white * inflation
    frac = (sol.x[:-1] - u_lo) / (u_hi - u_lo)
    pinned = tuple(n for n, f in zip(names, frac) if f <= AT_BOUND or f >= 1.0 - AT_BOUND)
    success, message = bool(sol.success), str(sol.message)
    if pinned:
        where = ", ".join(f"{n} = {x[names.index(n)]:.6g} [{UNITS[n]}] at its "
                          + ("lower" if frac[names.index(n)] <= AT_BOUND else "upper")
                          + " bound" for n in pinned)
        success, message = False, (f"not a fit: {where}; the optimum may lie beyond it "
                                   "(widen the bounds), and its error bar means nothing there")
    return Calibration(
        params=fitted, fit=names,
        estimates=MappingProxyType({n: float(val) for n, val in zip(names, x)}),
        stderr=MappingProxyType({n: float(s) for n, s in zip(names, se[:-1])}),
        correlation=corr, t0=float(sol.x[-1]), t0_stderr=float(se[-1]),
        residuals=MappingProxyType({c: getattr(trace, c) - model[c] for c in trace.channels}),
        noise=MappingProxyType(noise), condition=float(np.linalg.cond(JTJ)),
        nfev=nfev, success=success, message=message, at_bound=pinned,
        autocorrelation=MappingProxyType(rho), stderr_inflation=inflation,
        failed_starts=failed, impact=first.how)


@dataclass(frozen=True)
class Posterior:
    """Samples of :func:`posterior` (values in the fields' units).

    Attributes
    ----------
    fit : tuple of str
        The sampled fields, in the order of the columns of ``samples``.
    samples : numpy.ndarray
        Shape ``(n, len(fit))``: the chains after the burn-in, flattened.
    acceptance : float
        Mean acceptance fraction of the walkers [-].
    """

    fit: tuple[str, ...]
    samples: np.ndarray
    acceptance: float

    def interval(self, name: str, level: float = 0.95) -> tuple[float, float]:
        """Central credible interval of one field [its unit].

        Parameters
        ----------
        name : str
            One of ``fit``.
        level : float, optional
            Probability inside the interval, in (0, 1); default 0.95.

        Returns
        -------
        tuple of float
            The ``(1 - level)/2`` and ``(1 + level)/2`` quantiles.
        """
        level = v.in_range("level", level, 0.0, 1.0, "-")
        col = self.samples[:, self.fit.index(name)]
        return (float(np.quantile(col, 0.5 - level / 2)),
                float(np.quantile(col, 0.5 + level / 2)))


def posterior(trace: Trace, result: Calibration, *, walkers: int = 12, steps: int = 300,
              burn: int = 100, seed: int = 0, bounds: Mapping[str, tuple[float, float]]
              | None = None, cutoff: float | None = None,
              variant: str = "consistent") -> Posterior:
    """Sample the fitted fields' posterior by ``emcee`` (affine-invariant ensemble sampler).

    The likelihood is Gaussian with an unknown noise scale per channel, marginalised with
    Jeffreys' prior ``1/sigma``: ``log L = -sum_c (n_c / 2) log(sum_i r_ci^2)`` over each
    channel's ``n_c`` residuals, so the posterior's width follows the misfit the model
    actually leaves, not an assumed noise; the prior on the fields is uniform within the
    bounds (as in :func:`calibrate`); the impact instant is held at ``result.t0``. Every
    evaluation is one drop, so this takes ``walkers * steps`` drops.

    Parameters
    ----------
    trace : Trace
        The measured drop.
    result : Calibration
        A calibration of ``trace`` (:func:`calibrate`); the walkers start around it.
    walkers, steps, burn : int, optional
        Walkers (at least twice the fitted fields), steps per walker, and discarded first
        steps [-].
    seed : int, optional
        Seed of the walkers' start and moves [-].
    bounds : mapping, optional
        As in :func:`calibrate`.
    cutoff : float or None, optional
        As in :func:`calibrate`.
    variant : str, optional
        As in :func:`calibrate`.

    Returns
    -------
    Posterior
        The samples after the burn-in.
    """
    names, _, lo, hi = _check_fit(result.params, list(result.fit), bounds)
    walkers, steps, burn = (int(x) for x in (walkers, steps, burn))
    if walkers < 2 * len(names):
        raise ValueError(f"walkers = {walkers}: need at least 2 x {len(names)} fitted fields")
    if not 0 <= burn < steps:
        raise ValueError(f"burn = {burn}: must lie in [0, steps = {steps})")
    prob = _Problem(trace, result.params, names, lo, hi, cutoff, variant, dict(result.noise))

    n_chan = len(trace.channels)

    def log_prob(x):
        if np.any(x < lo) or np.any(x > hi):
            return -np.inf
        r = prob.residuals(np.append(prob.to_u(x), result.t0)).reshape(n_chan, -1)
        ssr = np.sum(r * r, axis=1)
        return float(-0.5 * r.shape[1] * np.sum(np.log(ssr)))

    rng = np.random.default_rng(seed)
    best = np.array([result.estimates[n] for n in names])
    spread = np.array([max(result.stderr[n], 1e-6 * abs(result.estimates[n]) + 1e-12)
                       for n in names])
    start = best + spread * rng.standard_normal((walkers, len(names)))
    start = np.clip(start, lo + 1e-9 * (hi - lo), hi - 1e-9 * (hi - lo))
    sampler = emcee.EnsembleSampler(walkers, len(names), log_prob)
    sampler.random_state = np.random.RandomState(int(rng.integers(2**31))).get_state()
    sampler.run_mcmc(start, steps)
    return Posterior(fit=names, samples=sampler.get_chain(discard=burn, flat=True),
                     acceptance=float(np.mean(sampler.acceptance_fraction)))
