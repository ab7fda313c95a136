"""Global sensitivity of a design's peak payload acceleration to uncertain inputs.

Sobol' indices (first order and total) by Saltelli's sampling scheme and the estimators of
Saltelli et al. (2010) and Jansen (1999), the ones :func:`scipy.stats.sobol_indices` uses,
with percentile bootstrap intervals from a seeded generator (scipy's own bootstrap of them
draws from the global one, so its intervals change from run to run); every evaluation is
one drop, all ``n (d + 2)`` of them in one batched :func:`decel.sweep_points` call. The
inputs are independent and uniform on the ranges given.

Uncertain inputs (a subset, with ranges):

- ``"H"``: drop height [m] (sets ``V0 = sqrt(2 g H)``);
- ``"ground_scale"``: stiffness scale of the ground on the contact law [-]
  (:class:`decel.analysis.ground.Ground`);
- ``"ground_damping"``: the ground's damping added to the contact's Stokes term [N s/m]
  (``Ground.damping``): a soft ground's damping is as uncertain as its stiffness, and a
  ground made softer without it is a different, livelier ground;
- any numeric :class:`~decel.model.params.DropParams` field: ``"M"``, ``"m"`` [kg],
  ``"Delta"``, ``"delta"`` [N] (friction), ``"A"``, ``"alpha"`` [N s/m], and the wall law's
  uncertain parameters ``"wall_restitution"`` [-] and ``"k_wall"`` [N/m] (a strike's peak
  is set by them, :mod:`decel.analysis.strikes`), ...
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass, fields
from types import MappingProxyType

import numpy as np
from scipy.stats import bootstrap, qmc, uniform

from decel.analysis.ground import Ground, on_ground
from decel.constants import G
from decel.model.params import UNITS, DropParams, impact_speed
from decel.solvers.drop import SolverError
from decel.solvers.sweeps import sweep_points

__all__ = ["sensitivity", "Sensitivity", "SPECIAL_INPUTS"]

_RESAMPLES = 999  # bootstrap resamples of the intervals [-]

#: inputs that are not DropParams fields -> unit
SPECIAL_INPUTS = MappingProxyType({"H": "m", "ground_scale": "-", "ground_damping": "N s/m"})
_NUMERIC = tuple(f.name for f in fields(DropParams) if f.name in UNITS)


@dataclass(frozen=True)
class Sensitivity:
    """Sobol' indices of the peak payload acceleration.

    Attributes
    ----------
    inputs : tuple of str
        The uncertain inputs, in the order of the arrays.
    first, total : numpy.ndarray
        First-order and total indices [-].
    first_ci, total_ci : numpy.ndarray
        Shape ``(len(inputs), 2)``: their bootstrap confidence intervals [-].
    level : float
        Confidence level of the intervals [-].
    mean_g, std_g : float
        Mean and standard deviation of the peak payload acceleration over all the drops run
        (each a draw of the inputs' joint law) [g].
    drops : int
        Drops run [-].
    strike_share : float
        Share of those drops in which the payload strikes the wall [-]: the design is robust
        to the inputs' ranges only if it is 0.
    """

    inputs: tuple[str, ...]
    first: np.ndarray
    total: np.ndarray
    first_ci: np.ndarray
    total_ci: np.ndarray
    level: float
    mean_g: float
    std_g: float
    drops: int
    strike_share: float


def _drop(params: DropParams, names, row) -> DropParams:
    changes, height, scale, damping = {}, None, None, None
    for name, x in zip(names, row):
        if name == "H":
            height = float(x)
        elif name == "ground_scale":
            scale = float(x)
        elif name == "ground_damping":
            damping = float(x)
        else:
            changes[name] = float(x)
    p = params.replace(**changes)
    if scale is not None or damping is not None:
        p = on_ground(p, Ground(name="concrete", stiffness_scale=1.0 if scale is None
                                else scale, damping=0.0 if damping is None else damping))
    if height is not None:
        p = p.replace(V0=impact_speed(height, p.g))
    return p


def sensitivity(params: DropParams, inputs: Mapping[str, tuple[float, float]], *,
                t_end: float = 0.3, n: int = 256, level: float = 0.95,
                seed: int = 0) -> Sensitivity:
    """Sobol' indices of the peak payload acceleration of ``params`` over uncertain inputs.

    Parameters
    ----------
    params : DropParams
        The design to judge (e.g. :attr:`decel.design.Design.params`).
    inputs : mapping of str to (float, float)
        Uncertain input -> (lo, hi) range [its unit] (module docstring), lo < hi.
    t_end : float, optional
        Simulated time of each drop [s]; default 0.3.
    n : int, optional
        Base sample size, a power of 2 >= 16 [-]; ``n (d + 2)`` drops are run.
    level : float, optional
        Confidence level of the bootstrap intervals, in (0, 1); default 0.95.
    seed : int, optional
        Seed of the sampling and the bootstrap [-].

    Returns
    -------
    Sensitivity
        Indices with their confidence intervals.

    Raises
    ------
    ValueError
        For an unknown input, an empty range, ``n`` not a power of 2.
    SolverError
        If a drop fails (the message gives the inputs).

    Examples
    --------
    >>> import decel
    >>> p = decel.presets["concrete-2m"].replace(payload_height=0.05, k=20000.0)
    >>> s = sensitivity(p, {"H": (1.0, 3.0), "m": (0.4, 0.6)}, n=16)
    >>> s.inputs, bool(s.total[0] > s.total[1])
    (('H', 'm'), True)
    """
    if not isinstance(params, DropParams):
        raise ValueError(f"params = {type(params).__name__} object: must be a DropParams")
    if not isinstance(inputs, Mapping) or not inputs:
        raise ValueError(f"inputs = {inputs!r}: must be a non-empty mapping name -> (lo, hi)")
    names = tuple(inputs)
    dists = []
    for name in names:
        if name not in SPECIAL_INPUTS and name not in _NUMERIC:
            raise ValueError(f"inputs: {name!r} unknown; known: {', '.join(SPECIAL_INPUTS)}, "
                             f"or a numeric DropParams field")
        unit = SPECIAL_INPUTS.get(name) or UNITS[name]
        lo, hi = (float(x) for x in inputs[name])
        if not lo < hi:
            raise ValueError(f"inputs[{name!r}] [{unit}] = ({lo!r}, {hi!r}): empty range")
        dists.append(uniform(loc=lo, scale=hi - lo))
    n = int(n)
    if n < 16 or n & (n - 1):
        raise ValueError(f"n = {n}: must be a power of 2, at least 16")
    level = float(level)
    if not 0.0 < level < 1.0:
        raise ValueError(f"level [-] = {level!r}: must lie in (0, 1)")
    d = len(names)
    # Saltelli's design: A and B from one scrambled Sobol' sequence of 2 d dimensions, and
    # AB_i = A with its column i from B; all n (d + 2) drops in one batched call
    unit = qmc.Sobol(d=2 * d, scramble=True, seed=seed).random(n)
    A = np.column_stack([dists[i].ppf(unit[:, i]) for i in range(d)])
    B = np.column_stack([dists[i].ppf(unit[:, d + i]) for i in range(d)])
    rows = [A, B] + [np.where(np.arange(d) == i, B, A) for i in range(d)]
    X = np.vstack(rows)
    drops = [_drop(params, names, row) for row in X]
    s = sweep_points(drops, t_end=t_end)
    bad = [i for i, st in enumerate(s.status) if st != "success"]
    if bad:
        raise SolverError(f"a drop of the sensitivity failed ({s.status[bad[0]]}) at "
                          f"{dict(zip(names, X[bad[0]].tolist()))}")
    values = np.asarray(s.peak_payload_acceleration, dtype=float) / G
    f_A, f_B = values[:n], values[n:2 * n]
    f_AB = values[2 * n:].reshape(d, n)

    def indices(idx):
        # the estimators of Saltelli et al. (2010), first order, and Jansen (1999), total
        fa, fb, fab = f_A[idx], f_B[idx], f_AB[:, idx]
        var = np.var(np.concatenate([fa, fb]))
        if var == 0.0:
            return np.zeros(d), np.zeros(d)
        return (np.mean(fb * (fab - fa), axis=-1) / var,
                0.5 * np.mean((fa - fab) ** 2, axis=-1) / var)

    first, total = indices(np.arange(n))
    boot = bootstrap((np.arange(n),), lambda idx: np.concatenate(indices(idx)),
                     confidence_level=level, n_resamples=_RESAMPLES, method="percentile",
                     rng=np.random.default_rng(seed))
    lo, hi = boot.confidence_interval.low, boot.confidence_interval.high
    struck = np.asarray(s.wall_strikes) > 0
    return Sensitivity(
        inputs=names, first=first, total=total,
        first_ci=np.column_stack([lo[:d], hi[:d]]), total_ci=np.column_stack([lo[d:], hi[d:]]),
        level=level, mean_g=float(np.mean(values)), std_g=float(np.std(values)),
        drops=int(values.size), strike_share=float(np.mean(struck)))
