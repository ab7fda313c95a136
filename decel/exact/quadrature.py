"""Reference time of a one-dimensional oscillator by tanh-sinh quadrature (mpmath).

``t = int_Z0^Z dz / sqrt(V0^2 - 2 (U(z) - U(Z0))/m)`` for any potential ``U`` [J] on mpmath
numbers; with a turning point the substitution ``z = Z_turn - s^2`` keeps the integrand
bounded. The tests check the exact forms of :mod:`decel.exact.phase1`,
:mod:`decel.exact.phase2` and :mod:`decel.exact.oscillator`. Precision is set per call
with ``mpmath.workdps``. Re-exported by :mod:`decel.exact`.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence

import mpmath

from decel import _validate as v
from decel.exact.phase1 import _dps, _snap

__all__ = ["time_quad"]


# ----------------------------------------------------------------------------- quadrature
def _time_quad_mp(Z, potential, m, Z0, V0, Z_turn, breaks):
    u0 = potential(Z0)

    def kin(z):   # V^2 [m^2/s^2]
        return V0 * V0 - 2 * (potential(z) - u0) / m

    pts = sorted(x for x in breaks if Z0 < x < Z)
    if Z_turn is None:
        def f(z):
            k = kin(z)
            return 1 / mpmath.sqrt(k) if k > 0 else mpmath.mpf(0)
        return mpmath.quad(f, [Z0, *pts, Z])

    def g(s):   # z = Z_turn - s^2 removes the 1/sqrt singularity at the turning point
        k = kin(max(Z_turn - s * s, Z0))
        return 2 * s / mpmath.sqrt(k) if k > 0 else mpmath.mpf(0)
    spts = sorted(mpmath.sqrt(Z_turn - x) for x in [Z, *pts, Z0])
    return mpmath.quad(g, spts)


def time_quad(Z: float, *, potential: Callable, m: float, Z0: float, V0: float,
              Z_turn: float | None = None, breaks: Sequence[float] = (), dps: int = 30) -> float:
    """Reference time [s] from ``Z0`` to ``Z >= Z0`` [m] by tanh-sinh quadrature (mpmath.quad).

    ``t = int_Z0^Z dz / sqrt(V0^2 - 2 (U(z) - U(Z0))/m)``. With ``Z_turn`` (the turning point
    [m], ``Z <= Z_turn``) the substitution ``z = Z_turn - s^2`` makes the integrand bounded, so
    ``Z`` may equal or approach ``Z_turn`` (within SNAP float ulps it is taken as ``Z_turn``).
    Nodes where round-off makes the kinetic term <= 0 (only the outermost nodes at a turning
    point) contribute 0.

    Parameters
    ----------
    Z : float
        End deflection [m], finite, ``Z0 <= Z`` (and ``Z <= Z_turn`` if given).
    potential : callable
        ``U(z)`` [J] of a deflection [m], evaluated on mpmath numbers.
    m : float
        Mass [kg], > 0.
    Z0 : float
        Start deflection [m], finite.
    V0 : float
        Speed at ``Z0`` [m/s], finite (sign ignored).
    Z_turn : float or None, optional
        Turning point [m] (where the kinetic term vanishes), or None for none.
    breaks : sequence of float, optional
        Kinks of ``U`` [m] (e.g. ``e_c``), split points of the quadrature; those outside
        ``(Z0, Z)`` are ignored.
    dps : int, optional
        mpmath working precision [decimal digits], an integer >= 15.

    Returns
    -------
    float
        Time ``t`` [s] from ``Z0`` to ``Z``.

    Examples
    --------
    >>> U = lambda z: 50 * z * z            # k = 100 N/m, m = 1 kg: quarter period pi/20 s
    >>> round(time_quad(0.5, potential=U, m=1.0, Z0=0.0, V0=5.0, Z_turn=0.5) * 20, 12)
    3.14159265359
    """
    m = v.positive("m", m, "kg")
    Z0 = v.finite("Z0", Z0, "m")
    Z = v.finite("Z", Z, "m")
    V0 = abs(v.finite("V0", V0, "m/s"))
    if Z < Z0:
        raise ValueError(f"Z [m] = {Z!r}: must be >= Z0 = {Z0!r} m")
    if Z_turn is not None and not Z <= v.finite("Z_turn", Z_turn, "m"):
        raise ValueError(f"Z [m] = {Z!r}: must be <= Z_turn = {Z_turn!r} m")
    br = [v.finite("breaks", x, "m") for x in breaks]
    with mpmath.workdps(_dps(dps)):
        zt = None if Z_turn is None else mpmath.mpf(Z_turn)
        z = mpmath.mpf(Z) if zt is None else _snap(Z, zt)
        return float(_time_quad_mp(z, potential, mpmath.mpf(m), mpmath.mpf(Z0),
                                   mpmath.mpf(V0), zt, [mpmath.mpf(x) for x in br]))
