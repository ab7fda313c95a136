"""A crushable liner (foam or honeycomb) struck by a mass: the closed form of one strike.

The law is the wall law ``"liner"`` of :class:`decel.model.params.DropParams`: the liner
loads elastically with stiffness ``k`` [N/m] until its force reaches the plateau
``F = sigma A`` (crush stress [Pa] times the loaded area [m^2]), then crushes at that force
(permanently: a crushed liner does not spring back), until the crush reaches its
densification ``eps_d t`` (a share of its thickness [m]); beyond it, the densified liner is
elastic with ``k`` again. It unloads elastically with ``k``. Foams and honeycombs crush at a
nearly constant stress over most of their thickness (Gibson and Ashby 1997, *Cellular
Solids*, ch. 5); the elastic part stands for their small recoverable strain and for the wall
behind them.

A mass ``m`` [kg] striking the liner from above at ``v`` [m/s], with gravity ``g`` pressing it
on (a strike on the floor), crushes it by

``P = (m v^2 / 2 + m g x1 - F^2 / (2 k)) / (F - m g)``, ``x1 = F / k``

if that is below ``eps_d t`` (the elastic energy ``F^2 / (2 k)`` is stored, the rest of the
work, ``F P``, is the crush); it rebounds with the stored energy less gravity's work,
``m v_out^2 / 2 = F^2 / (2 k) - m g x1``, and its peak force is ``F``. A liner crushed through
to its densification takes the rest elastically: the peak force is then
``sqrt(F^2 + 2 k E_rest)`` (gravity neglected past the plateau).

Examples
--------
>>> s = strike(0.5, 6.0, stress=2e5, area=0.0169, thickness=0.02, densification=0.8,
...            stiffness=1e6, g=9.81)
>>> round(s.crush * 1e3, 2), round(s.peak_force), s.densified
(0.98, 3380, False)
"""

from __future__ import annotations

import math
from typing import NamedTuple

from decel import _validate as v
from decel.constants import G

__all__ = ["LinerStrike", "strike"]


class LinerStrike(NamedTuple):
    """One strike on a crushable liner (:func:`strike`).

    Attributes
    ----------
    crush : float
        Permanent crush of the liner [m].
    peak_force : float
        Largest force on the mass [N].
    rebound_speed : float
        Speed of the mass leaving the liner [m/s] (0 if gravity holds it on).
    restitution : float
        ``rebound_speed / v`` [-].
    densified : bool
        The crush reached the densification ``eps_d t`` [-].
    """

    crush: float
    peak_force: float
    rebound_speed: float
    restitution: float
    densified: bool


def strike(mass: float, speed: float, *, stress: float, area: float, thickness: float,
           densification: float, stiffness: float, g: float = G) -> LinerStrike:
    """The closed form of one strike on the liner (module docstring).

    Parameters
    ----------
    mass : float
        The striking mass [kg], > 0.
    speed : float
        Its speed at contact [m/s], > 0.
    stress : float
        The plateau crush stress [Pa], > 0.
    area : float
        The loaded area [m^2], > 0.
    thickness : float
        The liner's thickness [m], > 0.
    densification : float
        The share of the thickness that crushes at the plateau [-], in (0, 1).
    stiffness : float
        The elastic (loading, unloading and densified) stiffness [N/m], > 0.
    g : float, optional
        Gravity pressing the mass on [m/s^2], >= 0; default the standard 9.81.

    Returns
    -------
    LinerStrike
        The crush [m], peak force [N], rebound speed [m/s], restitution [-] and whether the
        liner densified.

    Raises
    ------
    ValueError
        For a non-positive input, or a plateau force at or below the weight (the liner
        would crush under the mass at rest).
    """
    m = v.positive("mass", mass, "kg")
    u = v.positive("speed", speed, "m/s")
    F = v.positive("stress", stress, "Pa") * v.positive("area", area, "m^2")
    t = v.positive("thickness", thickness, "m")
    eps = v.in_range("densification", densification, 0.0, 1.0, "-")
    k = v.positive("stiffness", stiffness, "N/m")
    g = v.nonnegative("g", g, "m/s^2")
    if F <= m * g:
        raise ValueError(f"stress [Pa] x area [m^2] = {F!r} N: at or below the weight "
                         f"{m * g:.6g} N; the liner would crush under the mass at rest")
    x1 = F / k
    kinetic = 0.5 * m * u * u
    stored = 0.5 * F * F / k
    if kinetic + m * g * x1 <= stored:  # it never reaches the plateau: elastic
        x = (m * g + math.sqrt((m * g) ** 2 + 2.0 * k * kinetic)) / k
        out = math.sqrt(max(2.0 * (0.5 * k * x * x - m * g * x) / m, 0.0))
        return LinerStrike(0.0, k * x, out, out / u, False)
    P = (kinetic + m * g * x1 - stored) / (F - m * g)
    if P <= eps * t:
        out = math.sqrt(max(2.0 * (stored - m * g * x1) / m, 0.0))
        return LinerStrike(P, F, out, out / u, False)
    rest = kinetic - F * eps * t - stored  # past the plateau, gravity neglected [J]
    peak = math.sqrt(F * F + 2.0 * k * max(rest, 0.0))
    out = math.sqrt(max(2.0 * (0.5 * peak * peak / k) / m, 0.0))
    return LinerStrike(eps * t, peak, out, out / u, True)
