"""Claims of the chapter "Phase locking" (book/phase_locking.ipynb), Fig. "diffgeomfluid342534".

Three statements of the paper, judged on each of the four contour panels
(:data:`decel.paper.presets.CONTOUR_PANELS`) over the k grid of :func:`decel.paper.contours.panel_k`
(200 values over ``CONTOUR_K_RANGE``, 250 ... 5000 N/m, not printed), in both model
variants, each started as printed (``z(0) = z_eq``):

- "the center lines of the contour levels always coincide in the first oscillation": the
  largest ``|t_p - t_c|`` [ms] over the k grid (:mod:`decel.analysis.locking`, the ridge offset),
  printed 0. The tolerance, ``RIDGE_TOL_MS`` = 1.5 ms, is 1 % of the time axis
  (``CONTOUR_T_END`` = 0.15 s): about what a reader can tell apart on the printed contour
  plot; it is also six times the sample spacing of the series (0.25 ms), well above the
  error of the refined ridges.
- "almost always in opposition of phase" (text) / "always in opposition of phase" (the
  conclusions): the largest zero-lag correlation of ``Z''`` and ``Z'' + z''`` over the
  payload's first oscillation, against perfect opposition (-1) with the tolerance
  ``OPPOSITION_TOL`` = 1 - cos(pi/4): a correlation of at most cos(3 pi/4) = -0.71, that is
  a phase shift nearer opposition (pi) than quadrature (pi/2). (A negative correlation alone,
  -0.04 say, is a shift barely past quadrature, not opposition.)
- "guarantees in any situation ... the minimal acceleration of the payload, hence its
  protection": the largest ratio ``max |Z'' + z''| / max |Z''|`` over the run and the k grid,
  at most 1: the weakest reading (the payload is never accelerated more than its container).

Every claim starts the payload as printed, ``z(0) = z_eq``; "over k" is the 200-value grid.
The sweeps are :func:`decel.paper.contours.panel_sweep` (cached), eight batched calls in all.
"""

from __future__ import annotations

import math

import numpy as np

from decel.contact.wall import WALL_ALTERNATIVES
from decel.paper.claims.walls import WALL_LABELS
from decel.paper.contours import panel_locking, panel_sweep
from decel.paper.ledger import Claim, Reading
from decel.paper.presets import CONTOUR_K_RANGE, CONTOUR_PANELS

__all__ = ["claims", "CHAPTER", "RIDGE_TOL_MS", "OPPOSITION_TOL", "PANEL_TAGS", "VARIANT_TAGS",
           "K_READINGS", "payload_still"]

CHAPTER = "phase_locking"
RIDGE_TOL_MS = 1.5  # 1 % of the 0.15 s time axis: what the printed plot resolves [ms]
#: distance from perfect opposition (correlation -1) still read as opposition [-]: up to
#: cos(3 pi / 4), the phase shift nearer pi than pi / 2
OPPOSITION_TOL = 1.0 - math.cos(math.pi / 4.0)
_MS = 1e3  # seconds -> milliseconds [ms/s]
#: short tags of the four panels (clockwise from top left) used in the claim ids
PANEL_TAGS = {"contour-eps3500-H1": "3500-H1", "contour-eps3500-H10": "3500-H10",
              "contour-eps6000-H10-damped": "6000-H10d", "contour-eps6000-H1-damped": "6000-H1d"}
VARIANT_TAGS = {"consistent": "cons", "paper": "paper"}
_WHERE = 'Fig. "diffgeomfluid342534"'


#: the readings of the k axis that the paper leaves open (it prints no range) [N/m]
K_READINGS = (
    ("k axis 100 ... 10,000 N/m (range not printed)", (100.0, 10_000.0)),
    ("k axis 500 ... 2,500 N/m (range not printed)", (500.0, 2_500.0)),
)
_STILL_TOL = 1e-12  # relative travel [-] of z (of L0) below which the payload never moves


def _ridge(name: str, variant: str, k_range=CONTOUR_K_RANGE, wall: str = "") -> float:
    m = panel_locking(name, variant=variant, k_range=k_range, wall=wall)
    return float(np.max(np.abs(m["ridge_offset"])) * _MS)


def _opposition(name: str, variant: str, k_range=CONTOUR_K_RANGE, wall: str = "") -> float:
    m = panel_locking(name, variant=variant, k_range=k_range, wall=wall)
    return float(np.max(m["acceleration_correlation"]))


def _protection(name: str, variant: str, k_range=CONTOUR_K_RANGE, wall: str = "") -> float:
    s = panel_sweep(name, variant=variant, k_range=k_range, wall=wall)
    return float(np.max(s.peak_payload_acceleration / s.peak_container_acceleration))


def payload_still(name: str, variant: str) -> str:
    """Why a claim of one panel is an identity of the model, or "".

    Parameters
    ----------
    name : str
        A contour panel (:data:`decel.paper.presets.CONTOUR_PANELS`).
    variant : str
        ``"consistent"`` or ``"paper"``.

    Returns
    -------
    str
        A reason if the payload never moves relative to its container at any k of the
        panel's sweep (``z`` varies by less than ``1e-12 L0``): then its acceleration *is*
        the container's, ridges coincide and the peak ratio is 1 by construction; else "".
    """
    s = panel_sweep(name, variant=variant)
    travel = float(np.max(np.ptp(s.series["z"], axis=-1)))
    if travel <= _STILL_TOL * s.base.L0:
        return (f"the payload never moves in the container (largest travel {travel:.1e} m "
                "over the k grid): its acceleration is the container's")
    return ""


def _readings(quantity, name: str, variant: str) -> tuple[Reading, ...]:
    """The k-axis readings, then (consistent variant) the wall-law readings of
    :data:`decel.paper.claims.walls.WALL_READINGS`, one sweep of the panel each."""
    out = [Reading(name=label, compute=lambda kr=kr: quantity(name, variant, kr))
           for label, kr in K_READINGS]
    if variant == "consistent":
        out += [Reading(name=WALL_LABELS[key],
                        compute=lambda key=key: quantity(name, variant, CONTOUR_K_RANGE, key))
                for key in WALL_ALTERNATIVES]
    return tuple(out)


def claims() -> list[Claim]:
    """Three claims per panel and variant (24), in the order ridge, opposition, protection.

    Returns
    -------
    list of Claim
        For each variant (consistent, then paper) and each panel of ``CONTOUR_PANELS``: the
        largest ridge offset [ms] (printed 0, absolute tolerance ``RIDGE_TOL_MS``), the
        largest acceleration correlation [-] (opposition, -1, within ``OPPOSITION_TOL``)
        and the largest peak ratio payload / container [-] (at most 1). The panels are the
        cells of three statements (``lock-ridge``, ``lock-anti``, ``lock-protect``); each
        claim is re-evaluated on the k axes of :data:`K_READINGS`, and an agreement where
        the payload never moves (:func:`payload_still`) is degenerate. Nothing is computed
        until a claim is evaluated.

    Examples
    --------
    >>> cs = claims()
    >>> len(cs), cs[0].id, cs[0].printed, cs[0].rtol
    (24, 'lock-ridge-3500-H1-cons', 0.0, 1.5)
    """
    out = []
    for variant, vtag in VARIANT_TAGS.items():
        for name in CONTOUR_PANELS:
            tag = PANEL_TAGS[name]
            case = f"{name}, {variant}"
            common = dict(chapter=CHAPTER, variant=variant, cell=name,
                          vacuous=lambda n=name, v=variant: payload_still(n, v))
            out.append(Claim(
                id=f"lock-ridge-{tag}-{vtag}",
                quantity=f"largest ridge offset |t_p - t_c| over k, {case}",
                printed=0.0, unit="ms", where=_WHERE,
                compute=lambda n=name, v=variant: _ridge(n, v), rtol=RIDGE_TOL_MS,
                statement="lock-ridge", readings=_readings(_ridge, name, variant), **common))
            out.append(Claim(
                id=f"lock-anti-{tag}-{vtag}",
                quantity=f"largest corr(Z'', Z''+z'') over k, first oscillation, {case}",
                printed=-1.0, unit="-", where=_WHERE + "; Conclusions",
                rtol=OPPOSITION_TOL, compute=lambda n=name, v=variant: _opposition(n, v),
                statement="lock-anti",
                criterion="correlation <= cos(3 pi/4) = -0.71 at every k: a phase shift "
                          "nearer opposition than quadrature",
                readings=_readings(_opposition, name, variant), **common))
            out.append(Claim(
                id=f"lock-protect-{tag}-{vtag}",
                quantity=f"largest max|Z''+z''| / max|Z''| over k, {case}",
                printed=1.0, unit="-", where=_WHERE, kind="at most",
                compute=lambda n=name, v=variant: _protection(n, v),
                statement="lock-protect",
                criterion="payload's peak <= container's peak at every k",
                readings=_readings(_protection, name, variant), **common))
    return out
