"""The book's decelerator on the cushions' footing: its admissible model (consistent
variant), the payload's peak and the stroke it used."""

from __future__ import annotations

import math

import numpy as np

from decel import _validate as v
from decel.constants import G
from decel.cushions.base import CushionResult
from decel.model.params import DropParams
from decel.solvers.drop import simulate

__all__ = ["decelerator", "T_DECELERATOR"]

T_DECELERATOR = 0.3  # simulated time of one drop [s]


def decelerator(params: DropParams, speed: float, *, t_end: float = T_DECELERATOR
                ) -> CushionResult:
    """The decelerator ``params`` touching down at ``speed``: the payload's peak as force over
    weight (its kinematic peak plus 1; ``inf`` if the payload strikes the container's wall,
    the decelerator's bottoming out, whose peak the wall's law sets), the stroke its payload
    used (its fall from the touchdown to its lowest point: the shell's crush plus the
    springs' travel), and whether it struck.

    Parameters
    ----------
    params : DropParams
        The decelerator and its payload (its ``V0`` is replaced by ``speed``).
    speed : float
        Touchdown speed [m/s], > 0.
    t_end : float, optional
        Simulated time [s]; default 0.3.

    Returns
    -------
    CushionResult
        As for the other cushions.

    Examples
    --------
    >>> import decel
    >>> p = decel.presets["concrete-2m"].replace(payload_height=0.05, k=15000.0)
    >>> r = decelerator(p, 6.26)   # stiff springs keep the 5 cm box off the floor
    >>> r.bottomed, round(r.peak_force_over_weight)
    (False, 199)
    """
    if not isinstance(params, DropParams) or not params.payload:
        raise ValueError("params: must be a DropParams with a payload")
    u = v.positive("speed", speed, "m/s")
    r = simulate(params.replace(V0=u), t_end=t_end)
    height = np.asarray(r.Z) + np.asarray(r.z)  # the payload's height above the ground
    lowest = int(np.argmin(height))
    used = float(height[0] - height[lowest])
    struck = any(e.kind == "wall" for e in r.events)
    peak = math.inf if struck else r.peak_payload_acceleration / G + 1.0
    return CushionResult("nonlinear decelerator", peak, used, struck)
