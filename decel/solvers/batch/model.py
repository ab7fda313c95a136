"""The coupled model of :mod:`decel.model.equations`, vectorized over many drops ("lanes").

Same equations, same modes, same state layout as the scalar reference
:func:`decel.model.equations.forces` / :func:`decel.model.equations.rhs`; every argument is an
array with one
entry per lane (parameters included), so a grid of drops advances in one NumPy call.
``tests/test_batch.py`` checks lane by lane that the two agree to rounding.
"""

from __future__ import annotations

from dataclasses import dataclass, fields
from functools import cached_property

import numpy as np

from decel.model.params import DropParams

__all__ = ["LaneParams", "forces", "rhs"]

_NUMERIC = ("M", "m", "k", "l0", "l1", "L0", "a", "b", "c", "e_c", "K", "A", "B", "Delta",
            "Ba", "alpha", "delta", "V0", "gap", "g")


@dataclass(frozen=True)
class LaneParams:
    """Parameters of many drops as arrays of shape (n,), one field per DropParams field."""

    M: np.ndarray
    m: np.ndarray
    k: np.ndarray
    l0: np.ndarray
    l1: np.ndarray
    L0: np.ndarray
    a: np.ndarray
    b: np.ndarray
    c: np.ndarray
    e_c: np.ndarray
    K: np.ndarray
    A: np.ndarray
    B: np.ndarray
    Delta: np.ndarray
    Ba: np.ndarray
    alpha: np.ndarray
    delta: np.ndarray
    V0: np.ndarray
    gap: np.ndarray
    g: np.ndarray
    payload: np.ndarray  # bool

    @classmethod
    def stack(cls, params: list[DropParams]) -> LaneParams:
        """Arrays from a list of DropParams (one lane each)."""
        cols = {f: np.array([getattr(p, f) for p in params], dtype=float) for f in _NUMERIC}
        cols["payload"] = np.array([p.payload for p in params], dtype=bool)
        return cls(**cols)

    # derived per-lane constants, computed once per LaneParams (forces runs 7 times a step)
    @cached_property
    def _neg_Mg(self) -> np.ndarray:
        return -self.M * self.g

    @cached_property
    def _mg(self) -> np.ndarray:
        return self.m * self.g

    @cached_property
    def _neg_mg(self) -> np.ndarray:
        return -self.m * self.g

    @cached_property
    def _l1sq(self) -> np.ndarray:
        return self.l1 * self.l1

    @cached_property
    def _neg_4k(self) -> np.ndarray:
        return -4.0 * self.k

    @cached_property
    def _M_m(self) -> np.ndarray:
        return self.M + self.m

    def take(self, idx) -> LaneParams:
        """The lanes ``idx`` only."""
        return LaneParams(*[getattr(self, name)[idx] for name in _FIELDS])


def forces(y, p: LaneParams, contact, phase, sZ, sz, paper: bool):
    """Vectorized :func:`decel.model.equations.forces`: returns (Zdd, zdd, phi_Z, phi_z, elastic,
    f).

    ``y`` has shape (>= 4, n); ``contact`` (bool), ``phase`` (1/2), ``sZ``, ``sz`` (-1/0/+1)
    have shape (n,); ``paper`` selects the printed variant for all lanes. Branches no lane
    needs (stuck lanes, empty containers, phase II) are skipped.
    """
    Z, Zd, z, zd = y[0], y[1], y[2], y[3]
    M, m = p.M, p.m
    mg, M_m = p._mg, p._M_m
    e = np.maximum(p.L0 - Z, 0.0)
    r = np.sqrt(e)
    el = p.a * r + p.K * e + p.b * e * e
    two = phase == 2
    if two.any():
        el = np.where(two, 4.0 * p.a * r + p.K * e + p.c, el)
    elastic = np.where(contact, el, 0.0)
    sZZ = sZ * Zd * Zd
    F_Z = p._neg_Mg - p.Ba * sZZ + np.where(contact, elastic - p.A * Zd - p.B * sZZ, 0.0)
    phi_Z = np.where(contact, -p.Delta * sZ, 0.0)
    s = np.sqrt(z * z + p._l1sq)
    f = p._neg_4k * z * (s - p.l0) / s
    P0 = f - p.alpha * zd
    Z_stuck = sZ == 0
    z_stuck = sz == 0
    any_Z, any_z = bool(Z_stuck.any()), bool(z_stuck.any())
    slip_phi_z = -p.delta * sz
    if paper:
        Zdd = (F_Z + phi_Z - f) / M
        zdd = (p._neg_mg + P0 + slip_phi_z) / M_m
        phi_z = slip_phi_z
        if any_Z:
            Zdd = np.where(Z_stuck, 0.0, Zdd)
            phi_Z = np.where(Z_stuck, -(F_Z - f), phi_Z)
        if any_z:
            zdd = np.where(z_stuck, 0.0, zdd)
            phi_z = np.where(z_stuck, mg - P0, phi_z)
    else:
        Zdd = (F_Z + phi_Z - P0 - slip_phi_z) / M
        if any_Z:
            Zdd = np.where(Z_stuck, 0.0, Zdd)
            phi_Z_a = np.where(Z_stuck, -(F_Z - P0 - slip_phi_z), phi_Z)
        else:
            phi_Z_a = phi_Z
        zdd = (p._neg_mg + P0 + slip_phi_z) / m - Zdd
        phi_z = slip_phi_z
        if any_z:  # payload stuck to the container
            Zdd_b = (F_Z + phi_Z - mg) / M_m
            if any_Z:
                Zdd_b = np.where(Z_stuck, 0.0, Zdd_b)
            phiZ_b = np.where(Z_stuck, -(F_Z - mg), phi_Z)
            Zdd = np.where(z_stuck, Zdd_b, Zdd)
            zdd = np.where(z_stuck, 0.0, zdd)
            phi_Z = np.where(z_stuck, phiZ_b, phi_Z_a)
            phi_z = np.where(z_stuck, m * Zdd_b + mg - P0, slip_phi_z)
        else:
            phi_Z = phi_Z_a
    empty = ~p.payload
    if empty.any():  # empty containers: no payload force, payload frozen
        coul = np.where(contact, -p.Delta * sZ, 0.0)
        Zdd = np.where(empty, np.where(Z_stuck, 0.0, (F_Z + coul) / M), Zdd)
        phi_Z = np.where(empty, np.where(Z_stuck, -F_Z, coul), phi_Z)
        zdd = np.where(empty, 0.0, zdd)
        phi_z = np.where(empty, 0.0, phi_z)
        f = np.where(empty, 0.0, f)
    return Zdd, zdd, phi_Z, phi_z, elastic, f


def rhs(y, p: LaneParams, contact, phase, sZ, sz, paper: bool) -> np.ndarray:
    """Vectorized :func:`decel.model.equations.rhs` (time-independent): array of shape
    ``y.shape``."""
    Zd, zd = y[1], y[3]
    Zdd, zdd, phi_Z, phi_z, _, f = forces(y, p, contact, phase, sZ, sz, paper)
    Zd2 = Zd * Zd
    aZ3 = np.abs(Zd) * Zd2
    out = np.empty_like(y)
    out[0] = Zd
    out[1] = Zdd
    out[2] = zd
    out[3] = zdd
    out[4] = np.where(contact, p.A * Zd2, 0.0)
    out[5] = np.where(contact, p.B * aZ3, 0.0)
    out[6] = -phi_Z * Zd
    out[7] = p.Ba * aZ3
    out[8] = np.where(p.payload, p.alpha * zd * zd, 0.0)
    out[9] = -phi_z * zd
    out[10] = -f * Zd if paper else 0.0
    out[11] = Zd * zd
    return out


_FIELDS = tuple(f.name for f in fields(LaneParams))  # in declaration order
