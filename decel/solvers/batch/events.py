"""Vectorized guards, event location and mode switches of
:func:`decel.solvers.batch.lanes.run_lanes`.

The guard table :data:`GUARDS` of :mod:`decel.solvers.drop` evaluated for all lanes at once, the
location of a guard's zero on the dense output, and the switch each guard triggers (the
twin of :meth:`decel.solvers.drop._Switcher.switch`). Forces in [N], states in the SI units of
:mod:`decel.model.equations`.
"""

from __future__ import annotations

import numpy as np

from decel.solvers.batch.model import LaneParams, forces
from decel.solvers.batch.stepper import _dense

__all__ = ["GUARDS"]

GUARDS = ("touch", "lift", "bottom", "phase", "Z-turn", "Z-release", "z-turn", "z-release")
_ROOT_ITERS = 100  # iteration limit locating an event on the dense output [-]
_ROOT_XTOL = 1e-15  # bracket width at which the event fraction is accepted [-]


def _guard(gi, y, p: LaneParams, mode, paper):
    """Guard ``gi`` of :data:`GUARDS` (n,); +inf where it does not apply to the lane's mode."""
    contact, phase, sZ, sz = mode
    Z = y[0]
    inf = np.inf
    if gi == 0:
        return np.where(contact, inf, Z - p.L0)
    if gi == 1:
        return np.where(contact, p.L0 - Z, inf)
    if gi == 2:
        return np.where(contact, Z, inf)
    if gi == 3:
        s = np.where(phase == 1, 1.0, -1.0)
        return np.where(contact & np.isfinite(p.e_c), s * (p.e_c - (p.L0 - Z)), inf)
    if gi == 4:
        need = (contact & ((p.Delta > 0.0) | (p.B > 0.0))) | (p.Ba > 0.0)
        return np.where((sZ != 0) & need, sZ * y[1], inf)
    need_z = p.payload & (p.delta > 0.0)
    if gi == 6:
        return np.where(need_z & (sz != 0), sz * y[3], inf)
    # release guards need the holding force: computed on the lanes that stick only
    stuck = (sZ == 0) if gi == 5 else (need_z & (sz == 0))
    out = np.full(y.shape[1], inf)
    if np.any(stuck):
        i = np.flatnonzero(stuck)
        fr = forces(y[:, i], p.take(i), contact[i], phase[i], sZ[i], sz[i], paper)
        out[i] = p.Delta[i] - np.abs(fr[2]) if gi == 5 else p.delta[i] - np.abs(fr[3])
    return out


def _guards(y, p: LaneParams, mode, paper):
    """All guards (len(GUARDS), n)."""
    return np.vstack([_guard(gi, y, p, mode, paper) for gi in range(len(GUARDS))])


def _sign(x):
    return np.where(x > 0.0, 1, -1)


def _turn(held, acc, limit, coulomb, s_old):
    """New sign of a velocity that reached zero (``decel.solvers.drop._Switcher`` container_turn /
    payload_turn): with Coulomb friction, stick (0) if the holding force ``held`` [N] is
    within ``limit`` [N], else slide against it; without, follow the acceleration ``acc``."""
    turn = np.where(np.abs(held) <= limit, 0, -_sign(held))
    free = np.where(acc != 0.0, _sign(acc), -s_old)
    return np.where(coulomb, turn, free)


def _switch(kind, y, p, mode, paper):
    """Vectorized :meth:`decel.solvers.drop._Switcher.switch` for lanes whose guard ``kind``
    fired."""
    contact, phase, sZ, sz = (m.copy() for m in mode)
    y = y.copy()
    failed = np.zeros(y.shape[1], dtype=bool)
    k = kind
    touch, lift = k == 0, k == 1
    contact = np.where(touch, True, np.where(lift, False, contact))
    phase = np.where(touch | lift, 1, np.where(k == 3, 3 - phase, phase))
    sZ = np.where(touch | lift, _sign(y[1]), sZ)
    failed |= k == 2
    zt, zr = k == 4, k == 5
    if np.any(zt):
        y[1] = np.where(zt, 0.0, y[1])
        held = forces(y, p, contact, phase, np.zeros_like(sZ), sz, paper)[2]
        acc = forces(y, p, contact, phase, np.ones_like(sZ), sz, paper)[0]
        sZ = np.where(zt, _turn(held, acc, p.Delta, contact & (p.Delta > 0.0), sZ), sZ)
    if np.any(zr):
        phi_Z = forces(y, p, contact, phase, sZ, sz, paper)[2]
        sZ = np.where(zr, -_sign(phi_Z), sZ)
    pt, pr = k == 6, k == 7
    if np.any(pt):
        y[3] = np.where(pt, 0.0, y[3])
        held = forces(y, p, contact, phase, sZ, np.zeros_like(sz), paper)[3]
        acc = forces(y, p, contact, phase, sZ, np.ones_like(sz), paper)[1]
        sz = np.where(pt, _turn(held, acc, p.delta, p.payload & (p.delta > 0.0), sz), sz)
    if np.any(pr):
        phi_z = forces(y, p, contact, phase, sZ, sz, paper)[3]
        sz = np.where(pr, -_sign(phi_z), sz)
    return y, (contact, phase, sZ, sz), failed



def _root_vec(gi, y0, K, h, p, mode, paper, g1):
    """Fractions s (n,) where guard ``gi`` vanishes on the dense output (as integrate._root).

    Illinois regula falsi on the bracket [0, 1] (``g(0) > 0 >= g(1)``), to the same
    tolerance as the scalar path's ``brentq``.
    """
    def g(s, idx):
        return _guard(gi, _dense(y0[:, idx], K[:, :, idx], h[idx], s),
                      p.take(idx), tuple(m[idx] for m in mode), paper)

    n = y0.shape[1]
    every = np.arange(n)
    lo_v = g(np.zeros(n), every)
    hi_v = g(np.ones(n), every)
    s = np.ones(n)
    at_start = lo_v <= 0.0
    s = np.where(at_start & (g1 != 0.0), 0.0, s)
    search = np.flatnonzero((g1 != 0.0) & ~at_start & (hi_v <= 0.0))
    if search.size:
        # the searched lanes' data, taken once; every iteration evaluates all of them
        ys, Ks, hs = y0[:, search], K[:, :, search], h[search]
        ps, ms = p.take(search), tuple(m[search] for m in mode)
        a, b = np.zeros(search.size), np.ones(search.size)
        fa, fb = lo_v[search], hi_v[search]
        side = np.zeros(search.size, dtype=int)
        live = np.ones(search.size, dtype=bool)
        for _ in range(_ROOT_ITERS):
            if not np.any(live):
                break
            c = (a * fb - b * fa) / (fb - fa)
            c = np.where((c > a) & (c < b), c, 0.5 * (a + b))
            fc = _guard(gi, _dense(ys, Ks, hs, c), ps, ms, paper)
            pos = live & (fc > 0.0)
            neg = live & ~(fc > 0.0)
            # keep the bracket [a (g > 0), b (g <= 0)]; halve the stale end (Illinois)
            a, fa = np.where(pos, c, a), np.where(pos, fc, fa)
            fb = np.where(pos & (side == 1), 0.5 * fb, fb)
            b, fb = np.where(neg, c, b), np.where(neg, fc, fb)
            fa = np.where(neg & (side == -1), 0.5 * fa, fa)
            side = np.where(pos, 1, np.where(neg, -1, side))
            live &= ~((b - a <= _ROOT_XTOL) | (fc == 0.0))
        s[search] = b
    return s
