"""The result every cushion model returns, and the stroke efficiency."""

from __future__ import annotations

from dataclasses import dataclass

from decel import _validate as v
from decel.constants import G

__all__ = ["CushionResult", "stroke_efficiency"]


@dataclass(frozen=True)
class CushionResult:
    """One payload stopped by one cushion.

    Attributes
    ----------
    name : str
        The cushion [-].
    peak_force_over_weight : float
        The largest force on the payload over its weight, ``F / (m g)`` [-] (at rest: 1);
        ``inf`` when the cushion bottoms out: it then has no peak of its own (what stops the
        payload is whatever lies behind it), and is reported as bottomed, not as a peak.
    stroke_used : float
        How far the payload travelled while the cushion stopped it [m].
    bottomed : bool
        The cushion ran out of stroke (or a pad densified): the peak is then set by what is
        behind it [-].
    """

    name: str
    peak_force_over_weight: float
    stroke_used: float
    bottomed: bool

    @property
    def peak_kinematic_g(self) -> float:
        """The peak in the book's kinematic convention, ``F / (m g) - 1`` [g]."""
        return self.peak_force_over_weight - 1.0


def stroke_efficiency(result: CushionResult, speed: float, stroke: float, g: float = G
                      ) -> float:
    """``(G_min - 1) / (G - 1)`` [-]: how close a cushion comes to the constant-force bound
    ``G_min = 1 + v^2 / (2 g S)`` for the same speed and stroke (force over weight).

    Parameters
    ----------
    result : CushionResult
        The cushion's result.
    speed : float
        Touchdown speed [m/s], > 0.
    stroke : float
        The stroke available [m], > 0.
    g : float, optional
        Gravity [m/s^2]; default 9.81.

    Returns
    -------
    float
        1 for the ideal cushion, less for any other [-].

    Examples
    --------
    >>> from decel.cushions import ideal, linear_spring
    >>> round(stroke_efficiency(linear_spring(100.0, 8.0, 0.3), 8.0, 0.3), 3)
    0.478
    """
    u = v.positive("speed", speed, "m/s")
    s = v.positive("stroke", stroke, "m")
    g = v.positive("g", g, "m/s^2")
    g_min = 1.0 + u * u / (2.0 * g * s)
    return (g_min - 1.0) / (result.peak_force_over_weight - 1.0)
