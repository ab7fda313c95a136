"""An independent oracle for one drop of the coupled container-payload model.

Written from the model's description (decel's model and solver docstrings); it shares no
code with decel's engine and reads nothing from ``decel`` but a ``DropParams``'s attributes.
Segments are integrated by scipy's ``solve_ivp`` (DOP853, dense output); every guard of the
event table is a terminal event with ``direction=-1`` and the mode is switched here. A guard
already violated when a segment starts (other than the family of the event that started it)
fires there at once; grazes shorter than the step cap are not looked for. A container stuck
on the ground and released moves off freely (decel 50d4c93 keeps it stuck in the air).

In generalized coordinates ``q = (Z, z)`` [m] the motion is ``Mq q'' = G + phi``: mass matrix
``Mq`` [kg], known forces ``G`` [N] and Coulomb forces ``phi = (phi_Z, phi_z)`` [N], either
sliding (``-Delta sZ``, ``-delta sz``) or the unknown holding force of a stuck coordinate,
whose acceleration is then 0. ``"consistent"``: ``Mq = [[M+m, m], [m, m]]``, ``G = (F_Z + Q,
Q + P)`` with ``F_Z`` the ground and air forces on the container, ``P = f(z) - alpha z' +
W_int`` the internal force on the payload, ``Q = -m g + W_gnd`` its external one (walls:
penalty ``k_wall d + c d d'``, with ``c = c_wall`` for the law ``"hunt-crossley"`` and
``c = chi k_wall / v_in`` for ``"restitution"``, ``v_in`` the strike's impact speed and
``chi`` from the closed form of :func:`restitution_chi`); the ground only pushes
(``release``/``regrip``).
``"paper"``: ``Mq = diag(M, M+m)``, ``G = (F_Z - f(z), -m g + f(z) - alpha z')``.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace

import numpy as np
from scipy.integrate import solve_ivp
from scipy.optimize import brentq, minimize_scalar

__all__ = ["OracleDrop", "drop", "restitution_chi"]

_LIFT_FRACTION = 1e-12  # a release this close (x L0) to zero deflection is a lift [-]
_AT_REST = 1e-6  # a regrip slower than this (x V0) is at rest: a turn as well [-]
_VIOLATED = 1e-8  # a guard below -this x its scale at a segment's start fires there [-]
#: events watching one quantity from its two sides: after one, its family sits on zero
_FAMILY = {"touch": 0, "lift": 0, "bottom": 1, "phase": 2, "Z_turn": 3, "Z_release": 3,
           "z_turn": 4, "z_release": 4, "release": 5, "regrip": 5, "wall": 6, "wall_off": 6,
           "crush": 7}
_MAX_EVENTS = 5000  # Zeno guard [-]


@dataclass(frozen=True, eq=False)
class OracleDrop:
    """Result of :func:`drop` (SI units).

    Attributes
    ----------
    kinds : tuple of str
        Event names in order: touch, lift, bottom, phase, Z_turn, Z_release, z_turn,
        z_release, release, regrip, wall, wall_off, crush [-].
    times : numpy.ndarray
        Event times [s].
    t : numpy.ndarray
        The requested sample times [s] (those up to the end of the drop).
    Z, Zdot, z, zdot : numpy.ndarray
        Container height [m] and velocity [m/s], relative payload position [m] and velocity
        [m/s] at ``t``.
    peak_container : float
        Largest ``|Z''|`` [m/s^2].
    peak_payload : float
        Largest ``|Z'' + z''|`` [m/s^2] (what decel reports as the payload's acceleration).
    residual : float
        ``max |E(t) + D(t) - W(t) - E0|`` [J]: mechanical energy, dissipated work, coupling
        work of the paper variant.
    E0 : float
        Initial mechanical energy [J] (gravity from the ground, springs from ``z = 0``).
    t_final : float
        End of the drop [s]: ``t_end``, or a terminal ``bottom`` or ``crush`` event.
    """

    kinds: tuple
    times: np.ndarray
    t: np.ndarray
    Z: np.ndarray
    Zdot: np.ndarray
    z: np.ndarray
    zdot: np.ndarray
    peak_container: float
    peak_payload: float
    residual: float
    E0: float
    t_final: float


@dataclass(frozen=True)
class _Mode:
    contact: bool  # inside the geometric contact range Z <= L0
    phase: int  # shell phase 1 or 2
    sZ: int  # sliding sign of Z' (+1/-1), 0 stuck
    sz: int  # sliding sign of z' (+1/-1), 0 stuck
    grip: bool = True  # the ground pushes (consistent variant)
    wall: int = 0  # payload-wall contact: 0, -1 bottom, +1 top
    strike: float = 0.0  # impact speed of the current wall strike [m/s]


def restitution_chi(e):
    """Damping factor ``chi`` [-] of ``F = k d (1 + chi d' / v_in)`` whose free strike
    rebounds with restitution ``e`` [-], from the strike's first integral.

    With ``u = d' / v_in`` and ``x`` the scaled penetration, ``u du / (1 + chi u) = -x dx``;
    integrated from entry (``x = 0``, ``u = 1``) to exit (``x = 0``, ``u = -e``) it gives
    ``chi (1 + e) = ln((1 + chi) / (1 - chi e))``, one root in ``0 < chi < 1 / e``.
    """
    e = float(e)
    if e >= 1.0:
        return 0.0

    def f(chi):
        return math.log1p(chi) - math.log1p(-chi * e) - chi * (1.0 + e)

    return brentq(f, 1e-6, (1.0 - 1e-14) / e, xtol=1e-15)


def _sgn(x):
    return 1 if x > 0.0 else -1


def _dir(v, current):
    """Sliding direction of velocity ``v`` [m/s]; ``current`` when exactly 0 (after a turn)."""
    return 1 if v > 0.0 else -1 if v < 0.0 else current


class _Drop:
    """The model of one drop: forces, energy, guards and switches (floats, SI)."""

    def __init__(self, p, variant):
        for name in ("M", "m", "k", "l0", "l1", "L0", "a", "b", "c", "e_c", "K", "A", "B",
                     "Delta", "Ba", "alpha", "delta", "V0", "gap", "g", "k_wall", "c_wall"):
            setattr(self, name, float(getattr(p, name)))
        self.linear = getattr(p, "suspension", "cross") == "linear"
        self.restitution = p.wall_law == "restitution"
        self.chi = restitution_chi(p.wall_restitution) if self.restitution else 0.0
        self.has_payload = bool(p.payload)
        self.clear = float(p.clearance)
        self.paper = variant == "paper"
        self.walls = self.has_payload and not self.paper
        if not self.has_payload:
            self.m = 0.0

    # -- constitutive laws -------------------------------------------------------------------
    def shell(self, e, phase):
        """Elastic ground force [N] at deflection ``e`` [m] in ``phase``."""
        r = math.sqrt(e)
        if phase == 1:
            return self.a * r + self.K * e + self.b * e * e
        return 4.0 * self.a * r + self.K * e + self.c

    def shell_energy(self, e):
        """Its potential [J], continuous at ``e_c`` (phase by deflection)."""
        def u1(x):
            return 2.0 / 3.0 * self.a * x**1.5 + 0.5 * self.K * x * x + self.b * x**3 / 3.0

        def u2(x):
            return 8.0 / 3.0 * self.a * x**1.5 + 0.5 * self.K * x * x + self.c * x
        if e <= self.e_c:
            return u1(e)
        return u2(e) - u2(self.e_c) + u1(self.e_c)

    def spring(self, z):
        """Force of the suspension on the payload [N], upward positive: the four springs, or
        one linear spring."""
        if self.linear:
            return -self.k * z
        s = math.hypot(z, self.l1)
        return -4.0 * self.k * z * (1.0 - self.l0 / s)

    def spring_energy(self, z):
        """Their potential [J], zero at ``z = 0``."""
        if self.linear:
            return 0.5 * self.k * z * z
        s = math.hypot(z, self.l1)
        return 2.0 * self.k * ((s - self.l0) ** 2 - (self.l1 - self.l0) ** 2)

    def penetration(self, Z, Zd, z, zd, contact):
        """``(d_bottom, d_bottom', d_top, d_top')`` [m, m/s] of the payload into the walls."""
        e, ed = (self.L0 - Z, -Zd) if contact else (0.0, 0.0)
        return e - self.clear - z, ed - zd, z - self.clear, zd

    # -- dynamics ------------------------------------------------------------------------------
    def solve(self, y, mode):
        """``(Z'', z'', phi_Z, phi_z, N, P_loss, P_coupling)`` at state ``y`` in ``mode``."""
        Z, Zd, z, zd = y[0], y[1], y[2], y[3]
        M, m, g = self.M, self.m, self.g
        pushes = mode.contact and (mode.grip or self.paper)
        vabs = Zd * abs(Zd)
        FZ = -M * g - self.Ba * vabs
        dampZ = 0.0
        if pushes:
            dampZ = -self.A * Zd - self.B * vabs
            FZ += self.shell(max(self.L0 - Z, 0.0), mode.phase) + dampZ
        W_int = W_gnd = P_wall = 0.0
        if self.walls and mode.wall:
            db, dbd, dt, dtd = self.penetration(Z, Zd, z, zd, mode.contact)
            d, dd = (db, dbd) if mode.wall < 0 else (dt, dtd)
            c = self.c_wall
            if self.restitution:
                c = self.chi * self.k_wall / mode.strike if mode.strike > 0.0 else 0.0
            push = -mode.wall * (self.k_wall * d + c * d * dd)  # Hunt-Crossley
            P_wall = c * d * dd * dd
            if mode.wall < 0 and mode.contact:  # bottom, flattened on the ground
                W_gnd = push
            else:
                W_int = push
        f = self.spring(z) if self.has_payload else 0.0
        if self.paper:
            m11, m12, m22 = M, 0.0, M + m
            G1, G2 = FZ - f, -m * g + f - self.alpha * zd
        else:
            Q = -m * g + W_gnd
            m11, m12, m22 = M + m, m, m
            G1, G2 = FZ + Q, Q + f - self.alpha * zd + W_int
        free_Z = mode.sZ != 0
        free_z = mode.sz != 0 and self.has_payload
        mu_Z = self.Delta if pushes else 0.0
        fZ = -mu_Z * mode.sZ
        fz = -self.delta * mode.sz if self.has_payload else 0.0
        if free_Z and free_z:  # Mq a = G + phi
            det = m11 * m22 - m12 * m12
            r1, r2 = G1 + fZ, G2 + fz
            aZ, az = (m22 * r1 - m12 * r2) / det, (m11 * r2 - m12 * r1) / det
        elif free_Z:  # a_z = 0: row 1 gives a_Z, row 2 the holding force
            aZ, az = (G1 + fZ) / m11, 0.0
            fz = m12 * aZ - G2
        elif free_z:
            aZ, az = 0.0, (G2 + fz) / m22
            fZ = m12 * az - G1
        else:
            aZ = az = 0.0
            fZ, fz = -G1, -G2
        N = (FZ + M * g + self.Ba * vabs + fZ) if pushes else 0.0
        loss = (-dampZ * Zd + self.Ba * abs(vabs * Zd) - fZ * Zd
                + (self.alpha * zd * zd - fz * zd if self.has_payload else 0.0) + P_wall)
        return aZ, az, fZ, fz, N, loss, (-f * Zd if self.paper else 0.0)

    def rhs(self, t, y, mode):
        """``d/dt (Z, Z', z, z', D, W)`` [m/s, m/s^2, m/s, m/s^2, W, W]."""
        aZ, az, _, _, _, loss, coup = self.solve(y.tolist(), mode)
        return [y[1], aZ, y[3], az, loss, coup]

    def energy(self, y, mode):
        """Mechanical energy [J]; the shell counts only while the ground pushes."""
        Z, Zd, z, zd = y[0], y[1], y[2], y[3]
        M, m, g = self.M, self.m, self.g
        if self.paper:
            E = 0.5 * M * Zd**2 + 0.5 * (M + m) * zd**2 + M * g * Z + m * g * z
        else:
            E = 0.5 * M * Zd**2 + 0.5 * m * (Zd + zd) ** 2 + M * g * Z + m * g * (Z + z)
        if self.has_payload:
            E += self.spring_energy(z)
        if mode.contact and (mode.grip or self.paper):
            E += self.shell_energy(max(self.L0 - Z, 0.0))
        if self.walls:
            db, _, dt, _ = self.penetration(Z, Zd, z, zd, Z <= self.L0)
            d = max(db, dt, 0.0)
            E += 0.5 * self.k_wall * d * d
        return E

    # -- events --------------------------------------------------------------------------------
    def guards(self, mode):
        """``[(kind, g(y))]``: guards positive while ``mode`` holds."""
        out = []
        if mode.contact:
            out += [("lift", lambda y: self.L0 - y[0]), ("bottom", lambda y: y[0])]
            if math.isfinite(self.e_c):
                s = 1.0 if mode.phase == 1 else -1.0
                out.append(("phase", lambda y: s * (self.e_c - self.L0 + y[0])))
            if self.walls:  # the floor reached the payload held at the top wall (terminal)
                out.append(("crush", lambda y: 2.0 * self.clear - self.L0 + y[0]))
            if not self.paper and mode.grip:
                out.append(("release", lambda y: self.solve(y, mode)[4]))
            elif not self.paper:
                out.append(("regrip", lambda y: -self.solve(
                    y, replace(mode, grip=True, sZ=_dir(y[1], mode.sZ)))[4]))
        else:
            out.append(("touch", lambda y: y[0] - self.L0))
        if mode.sZ == 0:
            out.append(("Z_release", lambda y: self.Delta - abs(self.solve(y, mode)[2])))
        elif (mode.contact and mode.grip and (self.Delta > 0 or self.B > 0)) or self.Ba > 0:
            out.append(("Z_turn", lambda y: mode.sZ * y[1]))
        if self.has_payload and self.delta > 0:
            if mode.sz == 0:
                out.append(("z_release", lambda y: self.delta - abs(self.solve(y, mode)[3])))
            else:
                out.append(("z_turn", lambda y: mode.sz * y[3]))
        if self.walls:
            if mode.wall == 0:
                out.append(("wall", lambda y: -max(self.penetration(*y[:4], mode.contact)[0::2])))
            else:
                k = 0 if mode.wall < 0 else 2
                out.append(("wall_off", lambda y: self.penetration(*y[:4], mode.contact)[k]))
        return out

    def turn(self, y, mode, dof):
        """New sliding sign of ``Z`` (``dof`` 0) or ``z`` (1) when its velocity reaches zero:
        0 (stuck) if its friction limit [N] holds it, else the way the net force drives it."""
        if dof == 1 and not self.has_payload:
            return 1
        key = ("sZ", "sz")[dof]
        limit = (self.Delta if mode.contact and mode.grip else 0.0) if dof == 0 else self.delta
        if limit > 0:
            held = self.solve(y, replace(mode, **{key: 0}))[2 + dof]
            return 0 if abs(held) <= limit else -_sgn(held)
        acc = self.solve(y, replace(mode, **{key: 1}))[dof]
        return _sgn(acc) if acc != 0.0 else -getattr(mode, key)

    def switch(self, kind, y, mode):
        """``(kind, new mode)`` after ``kind`` at ``y`` (``y`` zeroed in place at a turn)."""
        if kind == "release" and self.L0 - y[0] <= _LIFT_FRACTION * self.L0:
            kind = "lift"  # at zero deflection a release is the lift it coincides with
        if kind == "touch":
            return kind, _Mode(True, 1, _sgn(y[1]), mode.sz, True, mode.wall, mode.strike)
        if kind == "lift":
            return kind, _Mode(False, 1, _sgn(y[1]), mode.sz, True, mode.wall, mode.strike)
        if kind == "release":  # a stuck container (Z' = 0) moves off freely, and upwards:
            # N = -(its other forces) fell through 0, so they rise through 0 [N]
            return kind, replace(mode, grip=False, sZ=_dir(y[1], mode.sZ) if mode.sZ else 1)
        if kind == "regrip":
            gripping = replace(mode, grip=True)
            if abs(y[1]) <= _AT_REST * self.V0:  # at rest: the friction decides, as at a turn
                y[1] = 0.0
                return kind, replace(gripping, sZ=self.turn(y, gripping, 0))
            return kind, replace(gripping, sZ=_dir(y[1], mode.sZ))
        if kind == "phase":
            return kind, replace(mode, phase=3 - mode.phase)
        if kind == "wall":
            db, dbd, dt, dtd = self.penetration(*y[:4], mode.contact)
            if abs(db) <= abs(dt):
                return kind, replace(mode, wall=-1, strike=dbd)
            return kind, replace(mode, wall=1, strike=dtd)
        if kind == "wall_off":
            return kind, replace(mode, wall=0, strike=0.0)
        if kind in ("Z_turn", "z_turn"):
            dof = 0 if kind == "Z_turn" else 1
            y[1 + 2 * dof] = 0.0
            return kind, replace(mode, **{("sZ", "sz")[dof]: self.turn(y, mode, dof)})
        if kind in ("Z_release", "z_release"):  # slide along the force that held it
            dof = 0 if kind == "Z_release" else 1
            held = self.solve(y, mode)[2 + dof]
            return kind, replace(mode, **{("sZ", "sz")[dof]: -_sgn(held)})
        return kind, None  # bottom or crush: the contact model ends

    def violated(self, named, y, after):
        """Index of the guard most violated at a segment's start, or None: one below
        ``-_VIOLATED`` times its scale (L0 [m], V0 [m/s] or the weight [N]) and not of the
        family of the event ``after`` that started the segment (that one sits on zero)."""
        weight = (self.M + self.m) * self.g
        worst, which = -_VIOLATED, None
        for i, (kind, g) in enumerate(named):
            if after is not None and _FAMILY[kind] == _FAMILY[after]:
                continue
            scale = (self.V0 if kind.endswith("turn") else
                     weight if kind in ("Z_release", "z_release", "release", "regrip") else
                     self.L0)
            if (v := g(y) / scale) < worst:
                worst, which = v, i
        return which

    def z_equilibrium(self):
        """Static payload position [m]: the root of ``f(z) = m g`` below the centre."""
        target = self.m * self.g
        if self.linear:
            return -target / self.k
        lo = -self.l1
        while self.spring(lo) < target:
            lo *= 2.0
        return brentq(lambda z: self.spring(z) - target, lo, 0.0, xtol=1e-16, rtol=1e-15)


def drop(p, t_end, variant="consistent", t_eval=(), rtol=1e-12, max_step=2e-5):
    """Integrate one drop from t = 0 to ``t_end`` [s] (or to a ``bottom`` event).

    Parameters
    ----------
    p : DropParams
        The drop (only its attributes are read).
    t_end : float
        End time [s], > 0.
    variant : str
        ``"consistent"`` or ``"paper"`` [-].
    t_eval : array_like of float
        Sample times for the states [s], in [0, t_end].
    rtol : float
        Relative tolerance of DOP853 [-]; the absolute one is ``1e-2 rtol`` times the scale
        of each state (L0, V0, L0, V0, E0, E0). The default 1e-12 costs no more than 1e-10
        (``max_step`` sets the steps) and tames the ``sqrt(e)`` kinks at touch and lift.
    max_step : float
        Largest step [s]: well below the shortest contact (a wall strike, ~1.5 ms), so no
        guard changes sign twice between two step ends.

    Returns
    -------
    OracleDrop
        Events, states at ``t_eval``, peaks and energy residual.
    """
    sys_ = _Drop(p, variant)
    z0 = sys_.z_equilibrium() if sys_.has_payload and p.payload_start == "equilibrium" else 0.0
    y = [sys_.L0 + sys_.gap, -sys_.V0, z0, 0.0, 0.0, 0.0]
    mode = _Mode(sys_.gap == 0.0, 1, -1, 1)
    mode = replace(mode, sz=sys_.turn(y, mode, 1))
    E0 = sys_.energy(y, mode)
    V = max(sys_.V0, 1.0)
    atol = 1e-2 * rtol * np.array([sys_.L0, V, sys_.L0, V, E0, E0])
    t, kinds, times, segs = 0.0, [], [], []
    booked = 0.0  # shell energy dropped at releases, less that regained at regrips [J]
    first = 1e-9 if mode.contact else None
    while t < t_end:
        if len(kinds) > _MAX_EVENTS:
            raise RuntimeError(f"t = {t:.9g} s: more than {_MAX_EVENTS} events")
        named = sys_.guards(mode)
        i = sys_.violated(named, y, kinds[-1] if kinds else None)
        if i is None:  # integrate the segment to its first event (or to t_end)
            events = [lambda tt, yy, mode, g=g: g(yy.tolist()) for _, g in named]
            for ev in events:
                ev.terminal, ev.direction = True, -1
            sol = solve_ivp(sys_.rhs, (t, t_end), np.array(y), args=(mode,), method="DOP853",
                            rtol=rtol, atol=atol, max_step=max_step, events=events,
                            dense_output=True, first_step=first)
            if sol.status < 0:
                raise RuntimeError(f"t = {t:.9g} s: {sol.message}")
            segs.append((sol, mode, booked))
            first = None
            if sol.status == 0:
                break
            i = next(j for j, te in enumerate(sol.t_events) if te.size)
            t = float(sol.t_events[i][0])
            y = sol.y_events[i][0].tolist()
        # else: the new mode is violated from its first instant, a segment of zero length
        kind, new = sys_.switch(named[i][0], y, mode)
        kinds.append(kind)
        times.append(t)
        if new is None:
            break
        if kind == "release":
            booked += sys_.shell_energy(max(sys_.L0 - y[0], 0.0))
        elif kind == "regrip":
            booked -= sys_.shell_energy(max(sys_.L0 - y[0], 0.0))
        elif kind == "touch":
            first = 1e-9  # the sqrt(e) force: start the contact with a small step
        mode = new
    return _collect(sys_, segs, kinds, times, np.asarray(t_eval, dtype=float), E0)


def _collect(sys_, segs, kinds, times, t_eval, E0):
    """States at ``t_eval``, refined peaks and the energy residual of the segments."""
    t_final = float(segs[-1][0].t[-1])
    t_eval = t_eval[t_eval <= t_final]
    starts = np.array([s[0].t[0] for s in segs])
    which = np.clip(np.searchsorted(starts, t_eval, side="right") - 1, 0, len(segs) - 1)
    Y = np.empty((4, t_eval.size))
    residual = 0.0
    acc = []  # per segment: |Z''| and |Z'' + z''| at the step ends, shape (2, steps)
    for k, (sol, mode, booked) in enumerate(segs):
        if (sel := which == k).any():
            Y[:, sel] = sol.sol(t_eval[sel])[:4]
        a = np.empty((2, sol.t.size))
        for j, yj in enumerate(sol.y.T.tolist()):
            aZ, az = sys_.solve(yj, mode)[:2]
            a[:, j] = abs(aZ), abs(aZ + az)
            res = sys_.energy(yj, mode) + yj[4] - yj[5] + booked - E0
            residual = max(residual, abs(res))
        acc.append(a)
    return OracleDrop(tuple(kinds), np.array(times), t_eval, Y[0], Y[1], Y[2], Y[3],
                      _peak(sys_, segs, acc, 0), _peak(sys_, segs, acc, 1), residual, E0,
                      t_final)


def _peak(sys_, segs, acc, row):
    """Largest ``|Z''|`` (row 0) or ``|Z'' + z''|`` (row 1) [m/s^2] over all segments (each
    closed at its ends): the sampled local maxima within 1 % of the largest sample, refined
    between their neighbouring steps by a bounded scalar search on the dense output."""
    best = max(a[row].max() for a in acc)
    cands = []
    for k, a in enumerate(acc):
        v = np.concatenate(([-np.inf], a[row], [-np.inf]))
        local = np.flatnonzero((v[1:-1] >= v[:-2]) & (v[1:-1] >= v[2:]) & (v[1:-1] >= 0.99 * best))
        cands += [(a[row, j], k, j) for j in local]
    for _, k, j in sorted(cands, reverse=True)[:8]:
        sol, mode, _ = segs[k]
        lo, hi = sol.t[max(j - 1, 0)], sol.t[min(j + 1, sol.t.size - 1)]
        if hi <= lo:
            continue

        def neg(tt, sol=sol, mode=mode):
            aZ, az = sys_.solve(sol.sol(tt)[:4].tolist(), mode)[:2]
            return -abs(aZ + az * row)
        opt = minimize_scalar(neg, bounds=(lo, hi), method="bounded", options={"xatol": 1e-13})
        best = max(best, -opt.fun)
    return float(best)
