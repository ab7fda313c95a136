"""The paper's grounds read with physics, and their open calibration to Table "tab:title2".

Reading (:func:`decel.analysis.ground.physical_ground`)
    Concrete is the base's own contact law on a rigid plane. Water is the ``"water"`` law
    (the rigid hull's added mass, slam, buoyancy and drag): nothing of it is fitted, so its
    column of the table is a prediction. Grass and sand are the ``"soil"`` law with the
    density and Poncelet inertial coefficient of :data:`decel.analysis.ground.SOILS` and two
    fitted parameters each, the static strength ``sigma`` [Pa] and the floor's stiffness
    ``k_s`` [N/m].

Calibration (:func:`calibrate_physical`)
    As :func:`decel.paper.grounds.calibration.calibrate` does for the scaled reading: least
    squares in ``log(g)`` of the three first-impact peaks relative to concrete,
    ``log(peak / peak_concrete) - log(printed / printed_concrete)``, from the best point of
    a coarse grid in ``(log sigma, log k_s)``, by :func:`scipy.optimize.least_squares`, then
    a compass search. A drop that fails (the crater reaches the container's centre) counts
    as a log residual of ``PENALTY``. The result is committed in
    :data:`decel.analysis.ground.PHYSICAL_CALIBRATED`; tests/test_ground.py re-runs it.

Re-exported by :mod:`decel.paper.grounds`.
"""

from __future__ import annotations

import math
import os
import time
from collections.abc import Mapping
from concurrent.futures import ProcessPoolExecutor
from dataclasses import dataclass
from functools import cache
from multiprocessing import get_context
from types import MappingProxyType

import numpy as np
from scipy.optimize import least_squares

from decel import _validate as v
from decel.analysis.ground import (
    GROUNDS,
    SOILS,
    AnyGround,
    Ground,
    SoilGround,
    physical_ground,
)
from decel.model.equations import VARIANTS
from decel.model.params import DropParams
from decel.paper.grounds.calibration import _residuals as _relative  # one log residual
from decel.paper.grounds.calibration import compass_polish
from decel.paper.grounds.tables import TABLE_PEAK_G, default_base, peaks

__all__ = ["PhysicalCalibration", "calibrate_physical", "SIGMA_BOUNDS", "STIFFNESS_BOUNDS"]

SIGMA_BOUNDS = (3.0e3, 3.0e6)  # range of the fitted soil strength [Pa]
STIFFNESS_BOUNDS = (3.0e4, 3.0e7)  # range of the fitted floor stiffness [N/m]
_SIGMA_GRID = np.geomspace(1.0e4, 1.0e6, 7)  # coarse grid of the strength [Pa]
_K_GRID = np.geomspace(1.0e5, 1.0e7, 5)  # coarse grid of the floor stiffness [N/m]
_MAX_NFEV = 40  # evaluations of one soil's local refinement [-]
_DIFF_STEP = 1e-2  # relative finite-difference step in the log parameters [-]
_COMPASS_STEPS = (0.1, 0.03)  # compass moves in log sigma and log k_s, coarse then fine [-]


@dataclass(frozen=True)
class PhysicalCalibration:
    """Result of :func:`calibrate_physical` (arrays: rows ``TABLE_V0``, columns ``GROUNDS``).

    Attributes
    ----------
    base : DropParams
        The base drop (its ground is concrete).
    variant : str
        The model variant, ``"consistent"`` or ``"paper"``.
    grounds : Mapping of str to ground
        Ground name -> its physical reading (the soils fitted, water and concrete not).
    peaks_g : numpy.ndarray
        First-impact peak payload accelerations [g] (NaN where the drop failed).
    log_residuals : numpy.ndarray
        ``log(peaks_g / TABLE_PEAK_G)`` [-] (absolute).
    relative_residuals : numpy.ndarray
        The residuals relative to concrete [-] (zero for concrete): fitted for the soils,
        predicted for water; ``PENALTY`` where a drop failed.
    rms : Mapping of str to float
        Ground -> root mean square of its relative residuals [-] (grass, sand, water).
    fitted : tuple of str
        The grounds whose parameters were fitted [-].
    grid : Mapping of str to SoilGround
        Fitted ground -> the best point of the coarse grid.
    nfev : Mapping of str to int
        Fitted ground -> evaluations of its refinement [-].
    at_bound : Mapping of str to tuple of str
        Fitted ground -> its parameters (``"strength"``, ``"stiffness"``) that ended within
        0.1 % of a bound of the search (:data:`SIGMA_BOUNDS`, :data:`STIFFNESS_BOUNDS`):
        the data asked for more than the range allows [-].
    runtime : float
        Wall time [s].
    """

    base: DropParams
    variant: str
    grounds: Mapping[str, AnyGround]
    peaks_g: np.ndarray
    log_residuals: np.ndarray
    relative_residuals: np.ndarray
    rms: Mapping[str, float]
    fitted: tuple[str, ...]
    grid: Mapping[str, SoilGround]
    nfev: Mapping[str, int]
    at_bound: Mapping[str, tuple[str, ...]]
    runtime: float

    def constants(self, digits: int = 6) -> dict[str, dict[str, float]]:
        """The fitted soils' strength [Pa] and stiffness [N/m], rounded to ``digits``
        significant digits: the layout of :data:`decel.analysis.ground.PHYSICAL_CALIBRATED`.

        Parameters
        ----------
        digits : int, optional
            Significant digits [-]; default 6.

        Returns
        -------
        dict of str to dict of str to float
            Soil name -> ``{"strength": [Pa], "stiffness": [N/m]}``.
        """
        return {n: {"strength": float(f"{self.grounds[n].strength:.{digits}g}"),
                    "stiffness": float(f"{self.grounds[n].stiffness:.{digits}g}")}
                for n in self.fitted}


def _soil(name: str, x) -> SoilGround:
    s = SOILS[name]
    return SoilGround(name=name, strength=float(math.exp(x[0])),
                      stiffness=float(math.exp(x[1])), density=s.density, drag=s.drag)


def _grid_task(args) -> np.ndarray:
    base, name, sigma, variant = args
    return np.array([peaks(base, _soil(name, (math.log(sigma), math.log(k))), variant=variant)
                     for k in _K_GRID])  # (len(k), len(TABLE_V0)) [g]


def _refine_task(args):
    base, name, x0, target, variant = args

    def fun(x):
        return _relative(peaks(base, _soil(name, x), variant=variant), target)

    lo = (math.log(SIGMA_BOUNDS[0]), math.log(STIFFNESS_BOUNDS[0]))
    hi = (math.log(SIGMA_BOUNDS[1]), math.log(STIFFNESS_BOUNDS[1]))
    sol = least_squares(fun, x0, bounds=(lo, hi), method="trf", diff_step=_DIFF_STEP,
                        max_nfev=_MAX_NFEV)
    # the payload's wall strikes make the cost rugged: polish by compass search (Kolda,
    # Lewis and Torczon 2003) until no move of the final size lowers it
    return compass_polish(fun, sol, lo, hi, [
        (lambda x, d=d: ((d, 0.0), (-d, 0.0), (0.0, d), (0.0, -d))) for d in _COMPASS_STEPS])


@cache
def calibrate_physical(base: DropParams | None = None, *, variant: str = "consistent",
                       workers: int | None = None) -> PhysicalCalibration:
    """Fit the soils' strength and floor stiffness to Table "tab:title2", and predict water.

    Parameters
    ----------
    base : DropParams or None, optional
        The base drop on concrete; None (default) for :func:`default_base`.
    variant : str, optional
        The model variant, ``"consistent"`` (default) or ``"paper"``.
    workers : int, optional
        Worker processes [-], > 0; default all cores.

    Returns
    -------
    PhysicalCalibration
        The grounds, their peaks [g] and residuals [-] (cached per process and arguments).

    Raises
    ------
    ValueError
        For an unknown ``variant`` or ``workers`` not > 0.
    """
    v.choice("variant", variant, VARIANTS)
    workers = os.cpu_count() or 1 if workers is None else int(v.positive("workers", workers, "-"))
    base = default_base() if base is None else base
    t0 = time.perf_counter()
    names = list(GROUNDS)
    fitted = tuple(n for n in names if n in SOILS)
    concrete = peaks(base, Ground(name="concrete"), variant=variant)
    target = {n: TABLE_PEAK_G[:, j] * concrete / TABLE_PEAK_G[:, 0]
              for j, n in enumerate(names)}
    tasks = [(base, n, s, variant) for n in fitted for s in _SIGMA_GRID]
    with ProcessPoolExecutor(workers, mp_context=get_context("spawn")) as ex:
        grids = list(ex.map(_grid_task, tasks))
        starts, grid = {}, {}
        for i, name in enumerate(fitted):
            cube = np.stack(grids[i * len(_SIGMA_GRID):(i + 1) * len(_SIGMA_GRID)])
            r = _relative(cube, target[name])
            cost = np.sum(r * r, axis=-1)
            i_s, i_k = np.unravel_index(np.argmin(cost), cost.shape)
            starts[name] = np.array([math.log(_SIGMA_GRID[i_s]), math.log(_K_GRID[i_k])])
            grid[name] = _soil(name, starts[name])
        fits = dict(zip(fitted, ex.map(_refine_task, [
            (base, n, starts[n], target[n], variant) for n in fitted])))
        water = physical_ground("water")
        water_peaks = peaks(base, water, variant=variant)
    grounds = {n: (_soil(n, fits[n][0]) if n in fits else
                   water if n == "water" else physical_ground(n)) for n in names}
    cols = []
    for n in names:
        if n in fits:
            cols.append(target[n] * np.exp(fits[n][1]))
        elif n == "water":
            cols.append(water_peaks)
        else:
            cols.append(concrete)
    peaks_g = np.column_stack(cols)
    rel = np.column_stack([_relative(peaks_g[:, j], target[n]) for j, n in enumerate(names)])
    rel[:, names.index("concrete")] = 0.0
    res = np.log(peaks_g / TABLE_PEAK_G)
    for arr in (rel, peaks_g, res):
        arr.setflags(write=False)
    return PhysicalCalibration(
        base=base, variant=variant, grounds=MappingProxyType(grounds), peaks_g=peaks_g,
        log_residuals=res, relative_residuals=rel,
        rms=MappingProxyType({n: float(np.sqrt(np.mean(rel[:, j] ** 2)))
                              for j, n in enumerate(names) if n != "concrete"}),
        fitted=fitted, grid=MappingProxyType(grid),
        nfev=MappingProxyType({n: int(fits[n][2]) for n in fits}),
        at_bound=MappingProxyType({n: _at_bound(grounds[n]) for n in fitted}),
        runtime=time.perf_counter() - t0)


_BOUND_TOL = 1e-3  # a parameter this close (relatively) to a bound is at it [-]


def _at_bound(g: SoilGround) -> tuple[str, ...]:
    out = []
    for name, value, (lo, hi) in (("strength", g.strength, SIGMA_BOUNDS),
                                  ("stiffness", g.stiffness, STIFFNESS_BOUNDS)):
        if value <= lo * (1.0 + _BOUND_TOL) or value >= hi * (1.0 - _BOUND_TOL):
            out.append(name)
    return tuple(out)
