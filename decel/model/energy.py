"""Energy budget of a simulated drop.

For the ``"consistent"`` variant the mechanical energy is

``E = M Zd^2/2 + m (Zd + zd)^2/2 + M g Z + m g (Z + z) + V(z) + U(e)``,

with ``V`` the spring potential and ``U`` the shell energy (zero out of contact); it falls
only by the dissipated work, so ``E(t) + D(t) = E(0)``.

For the ``"paper"`` variant the printed equations conserve ``M Zd^2/2 + (M+m) zd^2/2 + M g Z
+ m g z + V(z) + U(e)`` except for the work ``W = -int f(z) Zd dt`` of the one-way reaction
on the container (the payload never feels the container's motion), so there
``E(t) + D(t) - W(t) = E(0)``. The mapping reports ``W`` as ``"coupling_work"``.

The shell energy is the potential of the force the model uses: ``(2/3) a e^(3/2) + K e^2/2
+ (b/3) e^3`` below ``e_c`` and ``(8/3) a e^(3/2) + K e^2/2 + c e`` above, shifted to be
continuous at ``e_c`` (the shift is zero when a, b, c, e_c come from the same shell).
"""

from __future__ import annotations

import numpy as np

from decel.model.params import DropParams

__all__ = ["DISSIPATION_KEYS", "shell_energy", "budget"]

#: names of the dissipation channels, in the order of the state vector's entries 4..9
DISSIPATION_KEYS = (
    "stokes",  # A Zd^2 during contact
    "rayleigh",  # B |Zd|^3 during contact
    "coulomb_ground",  # Delta |Zd| during contact
    "air",  # Ba |Zd|^3
    "payload_viscous",  # alpha zd^2
    "payload_coulomb",  # delta |zd|
)


def _u1(e, p):
    return 2.0 / 3.0 * p.a * e**1.5 + 0.5 * p.K * e * e + p.b / 3.0 * e**3


def _u2(e, p):
    return 8.0 / 3.0 * p.a * e**1.5 + 0.5 * p.K * e * e + p.c * e


def shell_energy(Z, p: DropParams):
    """Shell elastic energy [J] at container height ``Z`` [m] (zero out of contact).

    ``p`` may also hold arrays (one entry per drop,
    as :func:`decel.solvers.sweep` passes them)
    that broadcast against ``Z``.

    Parameters
    ----------
    Z : float or array_like
        Height of the container's centre of mass above ground [m].
    p : DropParams
        The drop (or a namespace of arrays with its fields); ``L0`` [m], ``a`` [N/m^(1/2)],
        ``K`` [N/m], ``b`` [N/m^2], ``c`` [N] and ``e_c`` [m] are read.

    Returns
    -------
    numpy.ndarray
        Shell energy ``U(L0 - Z)`` [J], of the broadcast shape of ``Z`` and ``p`` (0-d for
        scalars).
    """
    Z = np.asarray(Z, dtype=float)
    e = np.clip(p.L0 - Z, 0.0, None)
    e_c = np.asarray(p.e_c, dtype=float)
    finite = np.isfinite(e_c)
    e_cf = np.where(finite, e_c, 1.0)
    shift = _u1(e_cf, p) - _u2(e_cf, p)
    return np.where(finite & (e > e_cf), _u2(e, p) + shift, _u1(e, p))


def budget(y: np.ndarray, p: DropParams, variant: str, e0=None) -> dict[str, np.ndarray]:
    """Energy terms [J] along a trajectory ``y`` of shape (N_STATE, n).

    ``residual = total + dissipated - coupling_work - e0`` with ``e0`` the first total (or
    the given initial energies, one per column, when ``p`` holds one drop per column).

    Parameters
    ----------
    y : numpy.ndarray
        States, shape ``(N_STATE, n)``, one column per sample (or per drop)
        [m, m/s, m, m/s, J (seven entries), m^2/s].
    p : DropParams
        The drop, or a namespace of arrays of its fields with one entry per column (and a
        boolean ``payload``).
    variant : str
        ``"paper"`` or ``"consistent"`` (:mod:`decel.model.equations`) [-].
    e0 : float or array_like, optional
        Initial total energy [J] (one per column); default the total of the first column.

    Returns
    -------
    dict of str to numpy.ndarray
        Arrays of length ``n`` [J]: ``"kinetic"``, ``"gravity"``, ``"springs"``,
        ``"shell"``, ``"total"``, one entry per :data:`DISSIPATION_KEYS` channel,
        ``"dissipated"``, ``"coupling_work"`` and ``"residual"``.
    """
    Z, Zd, z, zd = y[0], y[1], y[2], y[3]
    M, g = p.M, p.g
    m = np.where(p.payload, p.m, 0.0)  # an empty container carries no payload energy
    out: dict[str, np.ndarray] = {}
    if variant == "consistent":
        kin = 0.5 * M * Zd**2 + 0.5 * m * (Zd + zd) ** 2
        grav = M * g * Z + m * g * (Z + z)
    else:
        kin = 0.5 * M * Zd**2 + 0.5 * (M + m) * zd**2
        grav = M * g * Z + m * g * z
    s = np.sqrt(z * z + p.l1 * p.l1)
    springs = np.where(p.payload, 2.0 * p.k * ((s - p.l0) ** 2 - (p.l1 - p.l0) ** 2), 0.0)
    out["kinetic"] = kin
    out["gravity"] = grav
    out["springs"] = springs
    out["shell"] = shell_energy(Z, p)
    out["total"] = kin + grav + springs + out["shell"]
    for i, key in enumerate(DISSIPATION_KEYS):
        out[key] = y[4 + i].copy()
    out["dissipated"] = np.sum(y[4:10], axis=0)
    out["coupling_work"] = y[10].copy()
    start = out["total"][0] if e0 is None else e0
    out["residual"] = out["total"] + out["dissipated"] - out["coupling_work"] - start
    return out
