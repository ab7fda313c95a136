"""A thin elastic spherical shell pressed on a rigid plane: its force-deflection curve.

The paper's contact law (:mod:`decel.contact.printed`) stands for a thin spherical shell
(radius ``R``, thickness ``h``, Young's modulus ``E``, Poisson ratio ``nu``) whose pole is
pushed a distance ``e`` by the ground. This module computes what such a shell does, without
the law: an axisymmetric shell of revolution with large rotations and small strains
(Reissner's kinematics), discretized along its meridian, in equilibrium against a rigid plane
held by a penalty, at each ``e`` by Newton's method on its total energy.

Model
-----
The hemisphere ``0 <= theta <= pi / 2`` (the other half mirrors it: a ball between two
plates, each pushed ``e``) is a chain of ``N`` straight segments between nodes at deformed
positions ``(r_i, z_i)``; the pole stays on the axis (``r_0 = 0``) and the equator at its
height (``z_N = R``), free to widen. Per segment, the meridional stretch
``eps_s = l / l0 - 1`` and the hoop strain ``eps_theta = r_mid / r0_mid - 1``; per node, the
meridional curvature from the turn of the segments and the hoop curvature
``(sin phi - sin phi0) / r0``, mirrored at the pole and at the equator. The energy is

``U = sum C/2 (eps_s^2 + 2 nu eps_s eps_theta + eps_theta^2) dA
     + sum D/2 (k_s^2 + 2 nu k_s k_theta + k_theta^2) dA
     + sum k_p/2 max(0, e - z_i)^2``

with ``C = E h / (1 - nu^2)``, ``D = E h^3 / (12 (1 - nu^2))`` and the plane at height ``e``
above the undeformed pole, held by a penalty spring ``k_p`` = :data:`PENALTY` ``E h^2 / R``
at each node (10^4 times Reissner's stiffness: the penetration is about 1e-4 of ``e``). The
plane's force ``F = sum k_p max(0, e - z_i)`` is ``dU/de`` at equilibrium. Its gradient
is written out (chain rule); its Hessian is the central difference of the shell's gradient
over five interleaved node groups (each node couples only with two neighbours on each
side) plus the penalty's, exactly; Newton's method with a backtracking line search solves
each ``e``, continued from the last.

Two branches: *flattened*, continued from ``e = 0`` (the pole region pressed flat); and
*inverted*, started from Pogorelov's mirror image of the cap below the plane (a dimple
touching the plane on a ring) and continued downwards in ``e`` until it snaps back. The
inversion deflection ``e_c`` is where their energies are equal. For thin shells
``F R / (E h^3)`` depends on ``e / h`` and ``nu`` alone (:func:`universal_curve`).

Validation (``tests/test_elastic_shell.py``): the small-deflection stiffness against
Reissner's ``4 E h^2 / (R sqrt(3 (1 - nu^2)))`` (:func:`reissner_stiffness`), convergence
under mesh refinement, ``int F de`` against the energy, and a stored independent result.

Limits: axisymmetric (no polygonal ridges), elastic, frictionless, quasi-static; the
container's oblate bottom is treated as a sphere of one radius.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from functools import lru_cache
from pathlib import Path

import numpy as np
import scipy.sparse as sp
import scipy.sparse.linalg as spla

from decel import _validate as v

__all__ = ["ShellCurve", "shell_curve", "inversion_deflection", "reissner_stiffness",
           "universal_curve", "universal_force", "compute_universal_curve", "elastic_ground_table",
           "shell_force",
           "shell_energy", "shell_period", "PENALTY",
           "UNIVERSAL_R_OVER_H", "STORED_CURVE", "STORED_NU", "STORED_NODES",
           "CALCULIX_CURVE"]

PENALTY = 1.0e4  # the plane's penalty spring at each node, in units of E h^2 / R [-]
UNIVERSAL_R_OVER_H = 500.0  # R / h of the shell behind the universal curve [-]
_NEWTON_TOL = 1e-7  # Newton's tolerance on the largest nodal force over F's scale [-]
_NEWTON_ACCEPT = 1e2  # a stalled Newton is accepted within this many tolerances [-]
_NEWTON_ITERS = 60  # Newton iterations allowed per deflection [-]
_FD_STEP = 1e-7  # step of the Hessian's central differences, in units of h [-]
_INNER_SPAN = 9.0  # the fine zone: this many sqrt(R h) plus the contact radius [-]
_GROWTH = 1.06  # largest ratio of neighbouring segments in the coarse zone [-]
_BAND = 5  # node groups of the Hessian's differences (a node couples with +-2) [-]


@dataclass(frozen=True, kw_only=True)
class ShellCurve:
    """Force-deflection curve of one shell on one branch (SI units; read-only arrays).

    Attributes
    ----------
    e : numpy.ndarray
        Deflections of the plane towards the shell's centre [m].
    force : numpy.ndarray
        The plane's force on the shell at each ``e`` [N].
    energy : numpy.ndarray
        The shell's elastic energy at each ``e`` [J] (membrane, bending and the penalty's).
    branch : str
        ``"flattened"`` or ``"inverted"`` [-].
    E, h, R, nu : float
        Young's modulus [Pa], thickness [m], radius [m], Poisson ratio [-].
    nodes : int
        Segments along the meridian [-].
    """

    e: np.ndarray
    force: np.ndarray
    energy: np.ndarray
    branch: str
    E: float
    h: float
    R: float
    nu: float
    nodes: int


def reissner_stiffness(*, E: float, h: float, R: float, nu: float) -> float:
    """Reissner's small-deflection stiffness of a thin spherical shell under a point load:
    ``4 E h^2 / (R sqrt(3 (1 - nu^2)))`` [N/m].

    Parameters
    ----------
    E : float
        Young's modulus [Pa], > 0.
    h : float
        Thickness [m], > 0.
    R : float
        Radius [m], > h.
    nu : float
        Poisson ratio [-], in (-1, 0.5).

    Returns
    -------
    float
        ``F / e`` for ``e << h`` [N/m].

    Examples
    --------
    >>> round(reissner_stiffness(E=1.0, h=1.0, R=100.0, nu=0.0), 6)   # 4 / (100 sqrt(3))
    0.023094
    """
    E, h, R, nu = _check(E, h, R, nu)
    return 4.0 * E * h * h / (R * math.sqrt(3.0 * (1.0 - nu * nu)))


def _check(E, h, R, nu):
    E = v.positive("E", E, "Pa")
    h = v.positive("h", h, "m")
    R = v.positive("R", R, "m")
    nu = v.in_range("nu", nu, -1.0, 0.5, "-")
    if R <= 10.0 * h:
        raise ValueError(f"R [m] = {R!r}, h [m] = {h!r}: the model is a thin shell; need "
                         "R > 10 h")
    return E, h, R, nu


# ----------------------------------------------------------------------------- the mesh
class _Shell:
    """The discretized hemisphere in units of R (R = 1) and E (E = 1)."""

    def __init__(self, h: float, nu: float, e_max: float, nodes: int):
        self.h, self.nu = h, nu
        # a fine zone over the deformed region, a geometric one out to the equator
        reach = _INNER_SPAN * math.sqrt(h) + 2.0 * math.sqrt(2.0 * e_max)
        theta_in = min(reach, 0.5 * math.pi)
        n_in = max(nodes, 8)
        d = theta_in / n_in
        theta = list(np.linspace(0.0, theta_in, n_in + 1))
        while theta[-1] < 0.5 * math.pi - 1e-12:
            d *= _GROWTH
            theta.append(min(theta[-1] + d, 0.5 * math.pi))
        if len(theta) > n_in + 2 and theta[-1] - theta[-2] < 0.5 * (theta[-2] - theta[-3]):
            theta.pop(-2)  # no sliver at the equator
        th = np.array(theta)
        self.theta = th
        self.n = th.size - 1  # segments
        self.r0, self.z0 = np.sin(th), 1.0 - np.cos(th)
        self.l0 = 2.0 * np.sin(0.5 * np.diff(th))  # chords
        self.phi0 = 0.5 * (th[1:] + th[:-1])  # chord angles
        self.rm0 = 0.5 * (self.r0[1:] + self.r0[:-1])
        self.A_seg = 2.0 * math.pi * self.rm0 * self.l0
        edges = np.concatenate([[0.0], 0.5 * (th[1:] + th[:-1]), [0.5 * math.pi]])
        self.A_node = 2.0 * math.pi * (np.cos(edges[:-1]) - np.cos(edges[1:]))
        self.lam = np.empty(self.n + 1)
        self.lam[0] = self.l0[0]
        self.lam[1:-1] = 0.5 * (self.l0[1:] + self.l0[:-1])
        self.lam[-1] = self.l0[-1]
        self.C = h / (1.0 - nu * nu)
        self.D = h**3 / (12.0 * (1.0 - nu * nu))
        self.kp = PENALTY * h * h  # per node: 1e4 times Reissner's stiffness, about
        X0 = np.column_stack([self.r0, self.z0])
        self.ks0, self.kt_ref = self._curvatures(X0)[:2]
        free = np.ones((self.n + 1, 2), dtype=bool)
        free[0, 0] = False  # the pole on the axis
        free[-1, 1] = False  # the equator at its height
        self.free = free.ravel()
        self.X0 = X0

    def _curvatures(self, X):
        r, z = X[:, 0], X[:, 1]
        dr, dz = np.diff(r), np.diff(z)
        phi = np.arctan2(dz, dr)
        n = self.n
        ks = np.empty(n + 1)
        ks[0] = 2.0 * phi[0] / self.l0[0]
        ks[1:n] = np.diff(phi) / self.lam[1:n]
        ks[n] = (math.pi - 2.0 * phi[n - 1]) / self.l0[n - 1]
        sbar = np.sin(0.5 * (phi[1:] + phi[:-1]))
        return ks, sbar, phi, dr, dz

    def energy(self, X, e, contact=True):
        """``(U, gradient (n+1, 2), F)`` at positions ``X`` and plane height ``e`` (without
        the plane's penalty for ``contact=False``)."""
        n, nu = self.n, self.nu
        r, z = X[:, 0], X[:, 1]
        ks, sbar, phi, dr, dz = self._curvatures(X)
        l2 = dr * dr + dz * dz
        ln = np.sqrt(l2)
        es = ln / self.l0 - 1.0
        rm = 0.5 * (r[1:] + r[:-1])
        et = rm / self.rm0 - 1.0
        Um = 0.5 * self.C * np.sum(self.A_seg * (es * es + 2.0 * nu * es * et + et * et))
        G_es = self.C * self.A_seg * (es + nu * et)
        G_et = self.C * self.A_seg * (et + nu * es)
        dks = ks - self.ks0
        kt = np.zeros(n + 1)
        kt[1:n] = (sbar - self.kt_ref) / self.r0[1:n]
        kt[0] = dks[0]  # the pole: both curvatures equal
        A = self.A_node
        dens = dks * dks + 2.0 * nu * dks * kt + kt * kt
        Ub = 0.5 * self.D * np.sum(A * dens)
        G_ks = self.D * A * (dks + nu * kt)
        G_kt = self.D * A * (kt + nu * dks)
        G_ks[0] = 2.0 * self.D * A[0] * (1.0 + nu) * dks[0]  # kt[0] = dks[0] folded in
        G_kt[0] = 0.0
        pen = np.maximum(e - z, 0.0) if contact else np.zeros(n + 1)
        P = 0.5 * self.kp * np.sum(pen * pen)
        F = self.kp * np.sum(pen)
        # chain rule: curvatures -> segment angles
        g_phi = np.zeros(n)
        g_phi[0] += G_ks[0] * 2.0 / self.l0[0]
        g_phi[1:n] += G_ks[1:n] / self.lam[1:n]
        g_phi[0:n - 1] -= G_ks[1:n] / self.lam[1:n]
        g_phi[n - 1] += G_ks[n] * (-2.0 / self.l0[n - 1])
        c = 0.5 * np.cos(0.5 * (phi[1:] + phi[:-1])) * G_kt[1:n] / self.r0[1:n]
        g_phi[0:n - 1] += c
        g_phi[1:n] += c
        # segment lengths and angles -> node positions
        G_l = G_es / self.l0
        G_dr = G_l * dr / ln - g_phi * dz / l2
        G_dz = G_l * dz / ln + g_phi * dr / l2
        G_rm = G_et / self.rm0
        g = np.zeros((n + 1, 2))
        g[:-1, 0] -= G_dr
        g[1:, 0] += G_dr
        g[:-1, 1] -= G_dz
        g[1:, 1] += G_dz
        g[:-1, 0] += 0.5 * G_rm
        g[1:, 0] += 0.5 * G_rm
        g[:, 1] -= self.kp * pen
        return Um + Ub + P, g, F

    def hessian(self, X, e):
        """The Hessian over the free dofs (sparse): the shell's by central differences of
        its gradient over interleaved node groups, the plane's penalty exactly (``k_p`` on
        each node in contact)."""
        n1 = self.n + 1
        step = _FD_STEP * self.h
        rows, cols, vals = [], [], []
        node = np.arange(n1)
        for group in range(_BAND):
            for comp in range(2):
                mask = (node % _BAND) == group
                Xp, Xm = X.copy(), X.copy()
                Xp[mask, comp] += step
                Xm[mask, comp] -= step
                dg = (self.energy(Xp, e, False)[1] - self.energy(Xm, e, False)[1]) / (2.0 * step)
                # row node i takes the perturbed node of this group within +-2 of it
                owner = node + ((group - node) % _BAND)
                owner = np.where(owner - node > 2, owner - _BAND, owner)
                ok = (owner >= 0) & (owner < n1)
                for rc in range(2):
                    rows.append(2 * node[ok] + rc)
                    cols.append(2 * owner[ok] + comp)
                    vals.append(dg[ok, rc])
        H = sp.csr_matrix((np.concatenate(vals), (np.concatenate(rows), np.concatenate(cols))),
                          shape=(2 * n1, 2 * n1))
        H = 0.5 * (H + H.T)
        touching = (X[:, 1] < e).astype(float) * self.kp
        H = H + sp.diags(np.column_stack([np.zeros(n1), touching]).ravel())
        f = self.free
        return H[f][:, f]

    def solve(self, X, e):
        """Equilibrium at plane height ``e`` from the guess ``X``; ``(X, U, F, ok)``."""
        f = self.free
        scale = max(self.h**3, 1e-300)  # force scale E h^3 / R in these units
        U, g, F = self.energy(X, e)
        for _ in range(_NEWTON_ITERS):
            gf = g.ravel()[f]
            if np.max(np.abs(gf)) <= _NEWTON_TOL * scale:
                return X, U, F, True
            H = self.hessian(X, e)
            shift = 0.0
            for _ in range(24):  # Levenberg's shift until the step descends
                try:
                    p = -spla.spsolve((H + shift * sp.identity(H.shape[0])).tocsc(), gf)
                except RuntimeError:
                    p = None
                if p is not None and np.all(np.isfinite(p)) and p @ gf < 0.0:
                    break
                shift = max(4.0 * shift, 1e-6 * abs(H.diagonal()).max())
            else:
                return X, U, F, False
            t = 1.0
            while t > 1e-8:
                Xn = X.copy().ravel()
                Xn[f] += t * p
                Xn = Xn.reshape(X.shape)
                Un, gn, Fn = self.energy(Xn, e)
                if Un <= U + 1e-4 * t * (p @ gf):
                    break
                t *= 0.5
            else:  # the line search stalls on round-off: accept a near solution
                return X, U, F, bool(np.max(np.abs(gf)) <= _NEWTON_ACCEPT * _NEWTON_TOL * scale)
            X, U, g, F = Xn, Un, gn, Fn
        gf = g.ravel()[f]
        return X, U, F, bool(np.max(np.abs(gf)) <= _NEWTON_ACCEPT * _NEWTON_TOL * scale)

    def inverted_guess(self, e):
        """Pogorelov's mirror image of the cap below the plane at height ``e``."""
        X = self.X0.copy()
        below = X[:, 1] < e
        X[below, 1] = 2.0 * e - X[below, 1]
        return X


def _trace(shell, e_list):
    """Continue the equilibrium along the deflections ``e_list`` (units of R) from the
    undeformed shell (flattened branch)."""
    X, e_done = shell.X0.copy(), 0.0
    out = []
    for e in e_list:
        X, ok = _reach(shell, X, e_done, e)
        if not ok:
            break
        U, _, F = shell.energy(X, e)
        out.append((e, U, F))
        e_done = e
    return out


def _reach(shell, X, e_from, e_to):
    """The equilibrium at ``e_to`` continued from the one ``X`` at ``e_from``, halving the
    step where Newton fails (up to 2^-8 of it); ``(X, ok)``."""
    e, step = e_from, e_to - e_from
    while (e_to - e) * np.sign(step) > 1e-15:
        target = e_to if abs(e_to - e) <= abs(step) else e + step
        Xn, _, _, ok = shell.solve(X, target)
        if ok:
            X, e = Xn, target
            continue
        step *= 0.5
        if abs(step) < abs(e_to - e_from) / 256.0:
            return X, False
    return X, True


def _trace_inverted(shell, e_list):
    """The inverted branch from ``e_list[0]`` downwards; stops where it snaps back (the
    dimple's centre falls onto the plane) or Newton fails."""
    X = shell.inverted_guess(e_list[0])
    X, _, _, ok = shell.solve(X, e_list[0])
    out = []
    e_done = e_list[0]
    for e in e_list:
        if ok and e != e_done:
            X, ok = _reach(shell, X, e_done, e)
        if not ok or X[0, 1] <= e + 0.05 * shell.h:  # the centre back on the plane
            break
        U, _, F = shell.energy(X, e)
        out.append((e, U, F))
        e_done = e
    return out


def shell_curve(*, E: float, h: float, R: float, nu: float, e, branch: str = "flattened",
                nodes: int = 200) -> ShellCurve:
    """The force-deflection curve of a thin spherical shell on a rigid plane.

    Parameters
    ----------
    E : float
        Young's modulus [Pa], > 0.
    h : float
        Thickness [m], > 0.
    R : float
        Radius [m], > 10 h.
    nu : float
        Poisson ratio [-], in (-1, 0.5).
    e : array_like
        Deflections [m], >= 0, increasing for ``"flattened"`` (continued from 0), decreasing
        for ``"inverted"`` (started at ``e[0]`` from the mirrored cap).
    branch : str
        ``"flattened"`` or ``"inverted"`` [-].
    nodes : int
        Segments over the deformed zone [-] (the mesh grows geometrically beyond it).

    Returns
    -------
    ShellCurve
        The equilibria found; the inverted branch ends where it snaps back (so may hold
        fewer points than ``e``).

    Examples
    --------
    >>> c = shell_curve(E=1e9, h=1e-3, R=0.2, nu=0.35, e=[1e-5, 2e-5], nodes=80)
    >>> k = reissner_stiffness(E=1e9, h=1e-3, R=0.2, nu=0.35)
    >>> bool(0.9 < c.force[0] / (k * 1e-5) < 1.0)
    True
    """
    E, h, R, nu = _check(E, h, R, nu)
    v.choice("branch", branch, ("flattened", "inverted"))
    ee = np.asarray(e, dtype=float).ravel()
    if ee.size == 0 or not np.all(np.isfinite(ee)) or ee.min() < 0.0:
        raise ValueError("e [m]: must be finite deflections >= 0")
    step = np.diff(ee)
    if branch == "flattened" and np.any(step <= 0.0):
        raise ValueError("e [m]: must increase for the flattened branch")
    if branch == "inverted" and (np.any(step >= 0.0) or ee.min() <= 0.0):
        raise ValueError("e [m]: must be > 0 and decrease for the inverted branch")
    if isinstance(nodes, bool) or int(nodes) != nodes or nodes < 20:
        raise ValueError(f"nodes = {nodes!r}: must be a whole number >= 20")
    shell = _Shell(h / R, nu, float(ee.max()) / R, int(nodes))
    pts = (_trace if branch == "flattened" else _trace_inverted)(shell, ee / R)
    arr = np.array(pts, dtype=float).reshape(-1, 3)
    out = dict(e=arr[:, 0] * R, energy=arr[:, 1] * E * R**3, force=arr[:, 2] * E * R**2)
    for a in out.values():
        a.setflags(write=False)
    return ShellCurve(branch=branch, E=E, h=h, R=R, nu=nu, nodes=int(nodes), **out)


def inversion_deflection(*, h: float, R: float, nu: float, nodes: int = 200) -> float:
    """The inversion deflection ``e_c`` [m]: where the flattened and the inverted branch
    hold equal energy (independent of ``E``).

    Parameters
    ----------
    h : float
        Thickness [m], > 0.
    R : float
        Radius [m], > 10 h.
    nu : float
        Poisson ratio [-].
    nodes : int
        Segments over the deformed zone [-].

    Returns
    -------
    float
        ``e_c`` [m].

    Raises
    ------
    ValueError
        When the branches do not cross between 1.2 h and 3.6 h.
    """
    fine = np.arange(1.2, 3.6001, 0.02) * h  # where the branches meet
    flat = shell_curve(E=1.0, h=h, R=R, nu=nu, e=np.concatenate([np.linspace(0.02, 1.1, 12) * h,
                                                                fine]), nodes=nodes)
    inv = shell_curve(E=1.0, h=h, R=R, nu=nu, e=fine[::-1], branch="inverted", nodes=nodes)
    if flat.e.size < 2 or inv.e.size < 2:  # pragma: no cover - a branch that never formed
        raise ValueError(f"h [m] = {h!r}, R [m] = {R!r}: a branch holds fewer than two points")
    # each branch's energy, continued linearly (its last slope) one step of the grid beyond
    # its end: the inverted branch ends about where its energy meets the flattened one's
    reach = 0.03 * h
    lo, hi = inv.e.min() - reach, flat.e.max() + reach
    grid_c = np.linspace(max(lo, flat.e.min()), min(hi, inv.e.max()), 801)
    d = _extend(inv.e[::-1], inv.energy[::-1], grid_c) - _extend(flat.e, flat.energy, grid_c)
    ok = (grid_c >= inv.e.min() - reach) & (grid_c <= flat.e.max() + reach)
    k = np.flatnonzero(ok[:-1] & ok[1:] & (np.sign(d[:-1]) != np.sign(d[1:])))
    if k.size == 0:
        raise ValueError(f"h [m] = {h!r}, R [m] = {R!r}: the branches' energies do not "
                         "cross between 1.2 h and 3.6 h")
    i = int(k[0])
    return float(grid_c[i] - d[i] * (grid_c[i + 1] - grid_c[i]) / (d[i + 1] - d[i]))


def _extend(x, y, at):
    """``y(x)`` at ``at``: linear between the points, and beyond each end along the slope of
    the last two points."""
    out = np.interp(at, x, y)
    left, right = at < x[0], at > x[-1]
    out[left] = y[0] + (at[left] - x[0]) * (y[1] - y[0]) / (x[1] - x[0])
    out[right] = y[-1] + (at[right] - x[-1]) * (y[-1] - y[-2]) / (x[-1] - x[-2])
    return out


#: the stored universal curve (``tools/shell_table.py`` writes it; a test recomputes it)
STORED_CURVE = Path(__file__).with_name("shell_curve.csv")
STORED_NU = 0.35  # the Poisson ratio of the stored curve (the paper's) [-]
#: an independent result: CalculiX on the same shell and plane (``tools/calculix_shell.py``;
#: R / h = 50, nu = 0.35, flattened branch), columns ``e / h`` and ``F R / (E h^3)`` [-]
CALCULIX_CURVE = Path(__file__).with_name("calculix_shell.csv")
STORED_NODES = 400  # the mesh of the stored curve [-]


def compute_universal_curve(nu: float, nodes: int = STORED_NODES
                            ) -> tuple[np.ndarray, np.ndarray, float]:
    """The thin-shell limit ``f(e / h) = F R / (E h^3)`` on the branch of least energy,
    computed (about a minute).

    At ``R / h`` = :data:`UNIVERSAL_R_OVER_H` for ``e / h`` from 0 to 5: the flattened
    branch up to the inversion ``e_c``, the inverted one beyond (the force jumps there; a
    shell loaded slowly takes the branch of least energy).

    Parameters
    ----------
    nu : float
        Poisson ratio [-].
    nodes : int
        Segments over the deformed zone [-].

    Returns
    -------
    tuple
        ``(e_over_h, f, e_c_over_h)``: arrays of ``e / h`` [-] and ``F R / (E h^3)`` [-],
        and the inversion ``e_c / h`` [-]; between ``e_c`` and ``e_c + 0.03`` (where the
        inverted branch ends) the inverted force is held at its last value.
    """
    h, R = 1.0, UNIVERSAL_R_OVER_H
    e_c = inversion_deflection(h=h, R=R, nu=nu, nodes=nodes)
    lo = np.concatenate([np.linspace(0.0, 0.2, 9)[1:], np.linspace(0.25, e_c, 24)])
    hi = np.linspace(5.0, e_c + 0.03, 28)  # the inverted branch ends about at e_c
    flat = shell_curve(E=1.0, h=h, R=R, nu=nu, e=lo, nodes=nodes)
    inv = shell_curve(E=1.0, h=h, R=R, nu=nu, e=hi, branch="inverted", nodes=nodes)
    if flat.e.size < lo.size or inv.e.size < hi.size:  # pragma: no cover
        raise ValueError(f"nu = {nu!r}: a branch ended before e_c = {e_c:.3f} h")
    e_over_h = np.concatenate([[0.0], flat.e, inv.e[::-1]])
    f = np.concatenate([[0.0], flat.force, inv.force[::-1]]) * R  # F R / (E h^3), E = h = 1
    return e_over_h, f, float(e_c)


@lru_cache(maxsize=8)
def universal_curve(nu: float) -> tuple[np.ndarray, np.ndarray, float]:
    """:func:`compute_universal_curve`, read from the stored table for the paper's
    ``nu = 0.35`` (:data:`STORED_CURVE`) and computed once per process for any other.

    Parameters
    ----------
    nu : float
        Poisson ratio [-].

    Returns
    -------
    tuple
        ``(e_over_h, f, e_c_over_h)`` [-] (read-only arrays).

    Examples
    --------
    >>> x, f, e_c = universal_curve(0.35)
    >>> bool(2.2 < e_c < 2.6), bool(2.2 < float(np.interp(1.0, x, f)) < 2.6)
    (True, True)
    """
    nu = v.in_range("nu", nu, -1.0, 0.5, "-")
    if nu == STORED_NU and STORED_CURVE.exists():
        rows = np.loadtxt(STORED_CURVE, delimiter=",", comments="#", ndmin=2)
        header = STORED_CURVE.read_text().splitlines()[0]
        e_c = float(header.split("e_c/h =")[1].split()[0])
        x, f = rows[:, 0].copy(), rows[:, 1].copy()
    else:
        x, f, e_c = compute_universal_curve(nu)
    for a in (x, f):
        a.setflags(write=False)
    return x, f, e_c


def elastic_ground_table(*, E: float, h: float, R: float, nu: float, e_max: float,
                         points: int = 64) -> tuple[tuple[float, float], ...]:
    """The elastic shell's force curve as a ``ground_table`` for ``ground_law="table"``.

    ``F(e) = f(e / h) E h^3 / R`` from :func:`universal_curve`, at ``points`` deflections up
    to ``e_max``; the jump at the inversion ``e_c`` becomes a step over ``1e-3 h``.

    Parameters
    ----------
    E : float
        Young's modulus [Pa].
    h : float
        Thickness [m].
    R : float
        Radius [m].
    nu : float
        Poisson ratio [-].
    e_max : float
        Largest deflection tabulated [m], <= 5 h (beyond, the table's last slope goes on).
    points : int
        Points of the table [-], 8 to 64.

    Returns
    -------
    tuple of (float, float)
        ``(e [m], F [N])`` pairs, ``e`` from 0, strictly increasing.
    """
    E, h, R, nu = _check(E, h, R, nu)
    e_max = v.positive("e_max", e_max, "m")
    if e_max > 5.0 * h:
        raise ValueError(f"e_max [m] = {e_max!r}: the curve is computed up to 5 h = "
                         f"{5.0 * h:.6g} m")
    if isinstance(points, bool) or int(points) != points or not 8 <= points <= 64:
        raise ValueError(f"points = {points!r}: must be a whole number in 8..64")
    x, f, e_c = universal_curve(nu)
    xm = e_max / h
    jump = 1e-3
    if xm > e_c:
        n_lo = max(4, int(round((points - 2) * e_c / xm)))
        n_hi = points - n_lo - 1
        grid = np.concatenate([np.linspace(0.0, e_c - jump, n_lo + 1)[:-1],
                               [e_c - jump], np.linspace(e_c + jump, xm, n_hi)])
    else:
        grid = np.linspace(0.0, xm, points)
    vals = _least_energy(grid, nu)[0]
    scale = E * h**3 / R
    return tuple((float(g * h), float(max(val, 0.0) * scale)) for g, val in zip(grid, vals))


def _least_energy(x, nu: float):
    """``f(e / h) = F R / (E h^3)`` of :func:`universal_curve` at ``x`` [-], each point on
    its branch of least energy (the flattened one up to ``e_c``, the inverted beyond), and
    the curve's arrays ``(x, f, e_c)``."""
    xs, fs, e_c = universal_curve(nu)
    flat = xs <= e_c
    f = np.where(x <= e_c, np.interp(x, xs[flat], fs[flat]), np.interp(x, xs[~flat], fs[~flat]))
    return f, (xs, fs, e_c)


def universal_force(e_over_h, nu: float) -> np.ndarray:
    """``f = F R / (E h^3)`` [-] of the thin elastic shell at ``e / h`` [-] in [0, 5], on
    the branch of least energy (:func:`universal_curve`).

    Parameters
    ----------
    e_over_h : float or array_like
        Deflection over thickness [-], in [0, 5].
    nu : float
        Poisson ratio [-].

    Returns
    -------
    numpy.ndarray
        ``f`` [-], of the shape of ``e_over_h``.

    Examples
    --------
    >>> bool(2.2 < float(universal_force(1.0, 0.35)) < 2.6)
    True
    """
    return _least_energy(_ratio(e_over_h, 1.0), nu)[0]


def _ratio(e, h: float) -> np.ndarray:
    """``e / h`` [-] for deflections ``e`` [m] in [0, 5 h]; ValueError otherwise."""
    x = np.asarray(e, dtype=float) / h
    if np.any(~np.isfinite(x)) or np.any(x < 0.0) or np.any(x > 5.0 + 1e-9):
        raise ValueError(f"e [m]: must be in [0, 5 h = {5.0 * h:.6g} m]")
    return x


def shell_force(e, *, E: float, h: float, R: float, nu: float):
    """The elastic shell's force [N] at deflection ``e`` [m] on its branch of least energy
    (:func:`universal_curve`, scaled by ``E h^3 / R``; linear between its points).

    Parameters
    ----------
    e : float or array_like
        Deflection [m], in [0, 5 h].
    E : float
        Young's modulus [Pa].
    h : float
        Thickness [m].
    R : float
        Radius [m].
    nu : float
        Poisson ratio [-].

    Returns
    -------
    numpy.ndarray
        The force [N], of the shape of ``e``.

    Examples
    --------
    >>> F = shell_force(8e-3, E=4.75e7, h=4.78e-3, R=0.12, nu=0.35)   # the paper's shell
    >>> bool(170.0 < float(F) < 215.0)
    True
    """
    E, h, R, nu = _check(E, h, R, nu)
    return _least_energy(_ratio(e, h), nu)[0] * E * h**3 / R


def shell_energy(e, *, E: float, h: float, R: float, nu: float):
    """The work [J] of :func:`shell_force` from 0 to ``e`` (exact for its piecewise-linear
    force; the energy jumps by nothing at ``e_c`` only where the branches' energies are
    equal, which the jump of the force approximates).

    Parameters
    ----------
    e : float or array_like
        Deflection [m], in [0, 5 h].
    E, h, R, nu : float
        As :func:`shell_force` [Pa, m, m, -].

    Returns
    -------
    numpy.ndarray
        The energy [J], of the shape of ``e``.
    """
    E, h, R, nu = _check(E, h, R, nu)
    x = _ratio(e, h)
    F, (xs, fs, e_c) = _least_energy(x, nu)
    flat = xs <= e_c
    xf, ff, xi, fi = xs[flat], fs[flat], xs[~flat], fs[~flat]
    nodes = np.concatenate([xf, [e_c], xi])
    vals = np.concatenate([ff, [np.interp(e_c, xf, ff)], fi])
    order = np.argsort(nodes, kind="mergesort")
    nodes, vals = nodes[order], vals[order]
    # the force's work on each interval, then the part of the last interval
    work = np.concatenate([[0.0], np.cumsum(0.5 * (vals[1:] + vals[:-1]) * np.diff(nodes))])
    i = np.clip(np.searchsorted(nodes, x, side="right") - 1, 0, nodes.size - 2)
    start = np.where(x <= e_c, np.interp(nodes[i], xf, ff), vals[i])
    out = work[i] + 0.5 * (start + F) * (x - nodes[i])
    return out * E * h**3 * h / R


def shell_period(amplitude: float, *, m: float, E: float, h: float, R: float,
                 nu: float) -> float:
    """Period [s] of a mass ``m`` oscillating on the elastic shell's force, released from
    rest at deflection ``amplitude`` (the symmetric oscillator ``m x'' = -sign(x) F(|x|)``
    of :func:`decel.exact.period`, with the shell's force instead of the printed law).

    ``T = 4 int_0^A dx / sqrt(2 (U(A) - U(x)) / m)``, by Gauss-Legendre quadrature after
    ``x = A (1 - s^2)`` (which removes the turning point's inverse square root).

    Parameters
    ----------
    amplitude : float
        Release deflection ``A`` [m], in (0, 5 h].
    m : float
        Mass [kg], > 0.
    E, h, R, nu : float
        As :func:`shell_force` [Pa, m, m, -].

    Returns
    -------
    float
        The period [s].

    Examples
    --------
    >>> import math
    >>> k = reissner_stiffness(E=1e9, h=1e-3, R=0.2, nu=0.35)
    >>> T = shell_period(2e-5, m=1.0, E=1e9, h=1e-3, R=0.2, nu=0.35)
    >>> bool(1.0 < T / (2 * math.pi * math.sqrt(1.0 / k)) < 1.03)   # linear, a bit softer
    True
    """
    m = v.positive("m", m, "kg")
    A = v.positive("amplitude", amplitude, "m")
    s, w = np.polynomial.legendre.leggauss(200)
    s = 0.5 * (s + 1.0)
    w = 0.5 * w
    x = A * (1.0 - s * s)
    gap = (shell_energy(A, E=E, h=h, R=R, nu=nu)
           - shell_energy(x, E=E, h=h, R=R, nu=nu))
    integrand = 2.0 * A * s / np.sqrt(2.0 * np.maximum(gap, 1e-300) / m)
    return float(4.0 * np.sum(w * integrand))
