"""Which cushion for this payload? Every type sized to the worst drop of an envelope, judged
against a g limit with its margin and its distance to the bound.

For a payload of mass ``m``, drop heights, a stroke ``S`` and a g limit (force over weight),
each cushion of :mod:`decel.cushions` is sized to the highest drop with the stroke
(:func:`decel.cushions.compare`'s sizing) and dropped from every height of the envelope; the
decelerator is the given design, dropped on each of its grounds, and the other cushions
also in its container on those of its grounds that have physics (water, soil; through
:func:`decel.cushions.drop`). A cushion **meets** the limit
when it never bottoms out and its largest peak stays under the limit; its **margin** is
``1 - peak / limit``; its **efficiency** ``(G_min - 1) / (G - 1)`` at the highest drop.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from decel import _validate as v
from decel.analysis.ground import Ground, SoilGround, WaterGround, on_ground
from decel.cushions import compare, decelerator, drop
from decel.model.params import DropParams, impact_speed

__all__ = ["CushionChoice", "choose_cushion"]


@dataclass(frozen=True)
class CushionChoice:
    """One cushion judged on the envelope (:func:`choose_cushion`).

    Attributes
    ----------
    name : str
        The cushion.
    sizing : str
        Its sized parameters, in words.
    peak : float
        Its largest peak over the envelope, force over weight [-].
    bottomed : bool
        It bottoms out somewhere in the envelope.
    meets : bool
        It never bottoms out and its peak stays under the limit.
    margin : float
        ``1 - peak / g_limit`` [-] (negative: over the limit).
    efficiency : float
        ``(G_min - 1) / (G - 1)`` at the highest drop [-].
    why : str
        Why it meets the limit or not, in words (where it bottoms out, by how much it
        misses the limit, or its margin and efficiency).
    """

    name: str
    sizing: str
    peak: float
    bottomed: bool
    meets: bool
    margin: float
    efficiency: float
    why: str = ""


def choose_cushion(mass: float, heights: Sequence[float], *, stroke: float, g_limit: float,
                   device: DropParams,
                   grounds: Sequence[Ground | WaterGround | SoilGround | None] = (None,)
                   ) -> tuple[CushionChoice, ...]:
    """Every cushion type sized to the envelope's highest drop, best margin first.

    Parameters
    ----------
    mass : float
        The payload [kg], > 0.
    heights : sequence of float
        Drop heights [m], > 0.
    stroke : float
        The room every cushion has [m], > 0.
    g_limit : float
        Largest allowed peak, force over weight [-], > 1.
    device : DropParams
        The decelerator to compare (a design, e.g. ``decel.design.optimize(...).params``).
    grounds : sequence of Ground, WaterGround, SoilGround or None, optional
        The grounds (None: the decelerator's own contact, a rigid ground for the others).
        The decelerator is dropped on every one; the other cushions on the rigid ground
        and, in the decelerator's container (:func:`decel.cushions.drop`), on the grounds
        with physics (water, soil); a scaled or tabulated ground acts on the decelerator's
        shell only.

    Returns
    -------
    tuple of CushionChoice
        The cushions that meet the limit first, by decreasing margin, then the others (the
        ideal constant force is the bound each efficiency is measured against, not listed).

    Examples
    --------
    >>> import decel
    >>> dev = decel.presets["concrete-2m"].replace(payload_height=0.05, k=15000.0)
    >>> best = choose_cushion(dev.m, [1.0, 2.0], stroke=0.07, g_limit=200.0, device=dev)[0]
    >>> best.meets
    True
    """
    m = v.positive("mass", mass, "kg")
    hs = [v.positive("heights", h, "m") for h in heights]
    if not hs:
        raise ValueError("heights: no drop height [m]")
    S = v.positive("stroke", stroke, "m")
    limit = v.positive("g_limit", g_limit, "-")
    if limit <= 1.0:
        raise ValueError(f"g_limit [-] = {limit!r}: force over weight; must exceed 1 (the "
                         "payload's own weight)")
    speeds = [impact_speed(h) for h in hs]
    top = max(speeds)
    c = compare(m, speeds, design_speed=top, device=device, stroke=S)
    out = []
    physical = [g for g in grounds if isinstance(g, (WaterGround, SoilGround))]
    for name, results in c.results.items():
        if name == "ideal constant force":  # the bound, not a cushion one can build
            continue
        hw = c.hardware[name]
        if name == "nonlinear decelerator":
            runs = [(h, decelerator(device if g is None else on_ground(device, g), u))
                    for h, u in zip(hs, speeds) for g in grounds]
        else:  # on the rigid ground (its one-body model), then in the container on the
            # grounds with physics
            runs = [(h, results[list(c.speeds).index(u)]) for h, u in zip(hs, speeds)]
            runs += [(h, drop(hw, m, u, container=device, ground=g).result)
                     for h, u in zip(hs, speeds) for g in physical]
        peaks = np.array([r.peak_force_over_weight for _, r in runs])
        where = [h for h, r in runs if r.bottomed]
        bottomed = bool(where)
        peak = float(np.max(peaks))
        eff = c.efficiency(name)
        if bottomed:
            why = ("bottoms out (strikes its wall)" if name == "nonlinear decelerator" else
                   "bottoms out") + " at H = " + ", ".join(f"{h:g}" for h in
                                                            sorted(set(where))) + " m"
        elif peak > limit:
            why = f"its peak {peak:.4g} exceeds the limit {limit:g} by {peak / limit - 1:.0%}"
        else:
            why = (f"meets {limit:g} with {1 - peak / limit:.0%} margin; {eff:.0%} of the way "
                   "to the bound")
        out.append(CushionChoice(name=name, sizing=c.sizing[name], peak=peak,
                                 bottomed=bottomed, meets=(not bottomed) and peak <= limit,
                                 margin=1.0 - peak / limit, efficiency=eff, why=why))
    return tuple(sorted(out, key=lambda x: (not x.meets, -x.margin)))
