"""Linearization of the coupled impact model about its in-contact rest state (numeric).

State order ``x = (Z, Zd, z, zd)`` [m, m/s, m, m/s] as in :mod:`decel.model.equations`; ``x' = J x``
near rest (python-control style ``A`` matrix). Both variants rest in contact phase I where
``C(e_eq) = (M + m) g`` (``e = L0 - Z``, ``C = a sqrt(e) + K e + b e^2``) and
``f(z_eq) = m g`` (derived in :mod:`decel.symbolic.linear`). The linear stiffnesses are
``kc = C'(e_eq)`` and ``ks = -f'(z_eq)`` [N/m] (not ``k``). Damping kept: Stokes ``A`` and
payload ``alpha``. The Coulomb terms ``Delta``, ``delta`` have no linearization and are
dropped (the rest state is a fixed point only with ``Delta = delta = 0``, as in the paper's
eigenvalue figures); the quadratic drags ``B``, ``Ba`` have zero slope at rest.

Closed forms (:func:`linear_matrix`), rows 1 and 3 (rows 0 and 2 are ``Z' = Zd``, ``z' = zd``)::

    paper:       [-kc/M, -A/M, ks/M, 0],   [0, 0, -ks/(M + m), -alpha/(M + m)]
    consistent:  [-kc/M, -A/M, ks/M, alpha/M],
                 [kc/M, A/M, -ks (1/m + 1/M), -alpha (1/m + 1/M)]

:func:`char_poly_printed` is the paper's Eq. "CharactPolynomialEigevaluesLiniarized", whose
dimensions need ``A``, ``alpha`` as rates [1/s] and ``eps`` as a stiffness [N/m];
:func:`printed_arguments` gives the rate reading that matches the consistent model's
undamped polynomial exactly and its damped one up to the damped coupling terms.

The eigenvalue figures (diffgeomfluidA/B/C) print only ``k, M, m, alpha, A``;
:func:`figure_params` fills the rest from the energy-balance example (``l0 = l1 = 0.09`` m,
``a = 6000`` N/m^(1/2), ``L0 = 0.15`` m, ``K = b = 0``), a documented choice.
"""

from __future__ import annotations

import math

import numpy as np
from scipy.optimize import brentq

from decel import _validate as v
from decel.model.equations import VARIANTS, Mode, contact_elastic
from decel.model.laws import suspension_equilibrium, suspension_slope
from decel.model.params import DropParams

__all__ = [
    "FIGURES", "FIGURE_ALPHAS", "FIGURE_A_MAX", "figure_params", "equilibrium_state",
    "linear_stiffnesses", "linear_matrix", "jacobian", "linearize", "eigenvalues",
    "char_poly", "char_poly_printed", "printed_arguments", "eigenvalue_sweep",
    "printed_eigenvalue_sweep",
]

FIGURES = ("A", "B", "C")
FIGURE_ALPHAS = (0.0, 5e-8, 1.0, 5.0)  # payload damping values of Figs. A/B/C [N s/m]
FIGURE_A_MAX = 5.0  # upper end of the Stokes damping range of Figs. A/B/C [N s/m]
_E_XTOL = 1e-18  # absolute tolerance on the rest deflection [m]
_REST_MODE = Mode(contact=True, phase=1, sZ=1, sz=1)  # sign irrelevant at zero velocity


def _params(params) -> DropParams:
    if not isinstance(params, DropParams):
        raise ValueError(f"params = {type(params).__name__} object: must be a DropParams")
    return params


def _loaded(params) -> DropParams:
    p = _params(params)
    if not p.payload:
        raise ValueError("payload = False: the linearization is about the loaded two-mass "
                         "rest state; needs payload=True")
    return p


def figure_params(figure: str) -> DropParams:
    """Parameters of Fig. diffgeomfluid``figure`` (``"A"``, ``"B"``, ``"C"``), undamped.

    Printed: ``k = 1e4`` N/m, ``M = 0.55`` kg (A, C; the two captions are identical) or
    ``k = 5000`` N/m, ``M = 2.0`` kg (B), ``m = 0.5`` kg, ``Delta = delta = 0``. Chosen (not
    printed): ``l0 = l1 = 0.09`` m, ``a = 6000`` N/m^(1/2), ``L0 = 0.15`` m, ``K = b = 0``,
    ``B = Ba = 0``. Sweep ``A``, ``alpha`` with :func:`eigenvalue_sweep`.

    Parameters
    ----------
    figure : str
        ``"A"``, ``"B"`` or ``"C"`` [-].

    Returns
    -------
    DropParams
        The figure's drop with ``A = alpha = 0`` [N s/m] (the other fields as above, SI).

    Examples
    --------
    >>> p = figure_params("B")
    >>> p.k, p.M, p.A, p.alpha
    (5000.0, 2.0, 0.0, 0.0)
    """
    v.choice("figure", figure, FIGURES)
    k, M = (5000.0, 2.0) if figure == "B" else (1.0e4, 0.55)
    return DropParams(M=M, m=0.5, k=k, l0=0.09, l1=0.09, L0=0.15, a=6000.0, b=0.0, K=0.0,
                      A=0.0, B=0.0, Delta=0.0, Ba=0.0, alpha=0.0, delta=0.0)


def equilibrium_state(params: DropParams, *, variant: str) -> tuple[float, float]:
    """Rest state ``(Z_eq, z_eq)`` [m] in contact phase I (the same for both variants).

    ``C(L0 - Z_eq) = (M + m) g`` by :func:`scipy.optimize.brentq`; ``f(z_eq) = m g`` by
    :func:`decel.model.laws.suspension_equilibrium`. ValueError if the load needs ``e >= L0`` or
    ``e >= e_c`` (no phase-I rest state).

    Parameters
    ----------
    params : DropParams
        The drop, with ``payload=True``.
    variant : str
        ``"paper"`` or ``"consistent"`` [-] (checked; the rest state does not depend on it).

    Returns
    -------
    Z_eq : float
        Rest height of the container's centre of mass [m], ``L0 - e_eq``.
    z_eq : float
        Rest position of the payload relative to the container [m], < 0.

    Examples
    --------
    >>> Z, z = equilibrium_state(DropParams(), variant="consistent")
    >>> round((0.15 - Z) * 1e6, 3), round(z * 1e3, 3)    # e_eq [um] = ((M+m) g/a)^2, z_eq [mm]
    (6.015, -26.004)
    """
    p = _loaded(params)
    v.choice("variant", variant, VARIANTS)
    W = (p.M + p.m) * p.g  # [N]
    e_hi = min(p.L0, p.e_c)
    if contact_elastic(e_hi, p, 1) < W:
        raise ValueError(f"(M + m) g [N] = {W!r}: the phase-I contact force stays below it up "
                         f"to e = min(L0, e_c) = {e_hi!r} m; no phase-I rest state")
    e_eq = brentq(lambda e: contact_elastic(e, p, 1) - W, 0.0, e_hi, xtol=_E_XTOL)
    z_eq = suspension_equilibrium(p)
    return p.L0 - e_eq, z_eq


def _contact_slope(e: float, p: DropParams, phase: int) -> float:
    """``dC/de`` [N/m] at deflection ``e`` > 0 [m]."""
    if phase == 1:
        return p.a / (2.0 * math.sqrt(e)) + p.K + 2.0 * p.b * e
    return 2.0 * p.a / math.sqrt(e) + p.K


def linear_stiffnesses(params: DropParams) -> tuple[float, float]:
    """``(kc, ks) = (C'(e_eq), -f'(z_eq))`` [N/m] at the rest state.

    Parameters
    ----------
    params : DropParams
        The drop, with ``payload=True``.

    Returns
    -------
    kc : float
        Linear contact stiffness ``dC/de`` at the rest deflection [N/m].
    ks : float
        Linear suspension stiffness ``-df/dz`` at ``z_eq`` [N/m].

    Examples
    --------
    >>> [round(x, 1) for x in linear_stiffnesses(DropParams())]   # kc = a^2 / (2 (M + m) g)
    [1223241.6, 543.9]
    """
    p = _loaded(params)
    Z, z = equilibrium_state(p, variant=VARIANTS[0])
    ks = -float(suspension_slope(p, z))
    return _contact_slope(p.L0 - Z, p, 1), ks


def linear_matrix(*, M: float, m: float, kc: float, ks: float, A: float, alpha: float,
                  variant: str) -> np.ndarray:
    """4x4 matrix [SI] of the linear model (see the module docstring) from its coefficients.

    ``M``, ``m`` [kg], ``kc``, ``ks`` [N/m], ``A``, ``alpha`` [N s/m].

    Parameters
    ----------
    M : float
        Container mass [kg], > 0.
    m : float
        Payload mass [kg], > 0.
    kc : float
        Linear contact stiffness [N/m], > 0.
    ks : float
        Linear suspension stiffness [N/m], > 0.
    A : float
        Stokes damping of the contact [N s/m], >= 0.
    alpha : float
        Viscous damping of the payload [N s/m], >= 0.
    variant : str
        ``"paper"`` or ``"consistent"`` [-].

    Returns
    -------
    numpy.ndarray
        ``(4, 4)`` matrix ``J`` of ``x' = J x``, ``x = (Z, Zd, z, zd)``; entry ``(i, j)`` in
        [unit of ``x_i`` / (unit of ``x_j`` s)]: [-] for ``J[0, 1]``, ``J[2, 3]``; in rows 1
        and 3, [1/s^2] in the position columns 0, 2 and [1/s] in the velocity columns 1, 3.
    """
    M, m = v.positive("M", M, "kg"), v.positive("m", m, "kg")
    kc, ks = v.positive("kc", kc, "N/m"), v.positive("ks", ks, "N/m")
    A, alpha = v.nonnegative("A", A, "N s/m"), v.nonnegative("alpha", alpha, "N s/m")
    v.choice("variant", variant, VARIANTS)
    J = np.zeros((4, 4))
    J[0, 1] = J[2, 3] = 1.0
    J[1] = [-kc / M, -A / M, ks / M, alpha / M if variant == "consistent" else 0.0]
    if variant == "consistent":
        r = 1.0 / m + 1.0 / M  # [1/kg]
        J[3] = [kc / M, A / M, -ks * r, -alpha * r]
    else:
        J[3] = [0.0, 0.0, -ks / (M + m), -alpha / (M + m)]
    return J


def jacobian(params: DropParams, state, *, variant: str, mode: Mode) -> np.ndarray:
    """Analytic 4x4 Jacobian of ``decel.model.equations.rhs(...)[0:4]`` w.r.t. ``state[0:4]`` [SI].

    Exact for the smooth segment ``mode`` (Coulomb terms constant, quadratic drags with the
    mode's signs, stuck degrees of freedom frozen), at any ``state`` (length >= 4; in a
    contact mode ``0 <= Z < L0``, where ``a sqrt(e)`` has a finite slope).

    Parameters
    ----------
    params : DropParams
        The drop.
    state : array_like
        The state, at least 4 finite entries ``(Z, Zd, z, zd)`` [m, m/s, m, m/s]; further
        entries are ignored.
    variant : str
        ``"paper"`` or ``"consistent"`` [-].
    mode : Mode
        The smooth segment: contact, phase 1 or 2, signs in (-1, 0, 1) [-].

    Returns
    -------
    numpy.ndarray
        ``(4, 4)`` matrix ``J`` of ``x' = J x``, ``x = (Z, Zd, z, zd)``; entry ``(i, j)`` in
        [unit of ``x_i`` / (unit of ``x_j`` s)]: [-] for ``J[0, 1]``, ``J[2, 3]``; in rows 1
        and 3, [1/s^2] in the position columns 0, 2 and [1/s] in the velocity columns 1, 3.

    Examples
    --------
    >>> J = jacobian(DropParams(), [0.14, -1.0, -0.02, 0.5], variant="paper",
    ...              mode=Mode(True, 1, -1, 1))
    >>> J[3, :2].tolist()          # the printed payload equation ignores the container
    [0.0, 0.0]
    """
    p = _params(params)
    v.choice("variant", variant, VARIANTS)
    if not isinstance(mode, Mode) or mode.phase not in (1, 2) or mode.sZ not in (-1, 0, 1) \
            or mode.sz not in (-1, 0, 1):
        raise ValueError(f"mode = {mode!r}: must be a decel.model.equations.Mode with phase 1 or 2 "
                         "and signs in (-1, 0, 1)")
    y = np.asarray(state, dtype=float).ravel()
    if y.size < 4 or not np.all(np.isfinite(y[:4])):
        raise ValueError(f"state = {state!r}: needs 4 finite entries (Z, Zd, z, zd) [m, m/s]")
    Z, Zd, z = float(y[0]), float(y[1]), float(y[2])
    sZ, sz = mode.sZ, mode.sz
    dF = np.array([0.0, -2.0 * p.Ba * sZ * Zd, 0.0, 0.0])  # gradient of the container force
    if mode.contact:
        if not 0.0 <= Z < p.L0:
            raise ValueError(f"Z [m] = {Z!r}: out of contact; a contact mode needs "
                             f"0 <= Z < L0 = {p.L0!r} m")
        dF[0] = -_contact_slope(p.L0 - Z, p, mode.phase)
        dF[1] -= p.A + 2.0 * p.B * sZ * Zd
    J = np.zeros((4, 4))
    J[0, 1] = J[2, 3] = 1.0
    if not p.payload:
        J[1] = dF / p.M if sZ else 0.0
        return J
    df = float(suspension_slope(p, z))
    dP = np.array([0.0, 0.0, df, -p.alpha])  # gradient of P = f(z) - alpha zd
    M, m = p.M, p.m
    if variant == "consistent":
        if sz:
            J[1] = (dF - dP) / M if sZ else 0.0
            J[3] = dP / m - J[1]
        else:
            J[1] = dF / (M + m) if sZ else 0.0
    else:
        J[1] = (dF - np.array([0.0, 0.0, df, 0.0])) / M if sZ else 0.0
        J[3] = dP / (M + m) if sz else 0.0
    return J


def linearize(params: DropParams, *, variant: str) -> tuple[np.ndarray, np.ndarray]:
    """``(A_matrix, x_eq)``: 4x4 Jacobian [SI] at the rest state ``x_eq = (Z_eq, 0, z_eq, 0)``.

    Coulomb ``Delta``, ``delta`` dropped (see the module docstring).

    Parameters
    ----------
    params : DropParams
        The drop, with ``payload=True``.
    variant : str
        ``"paper"`` or ``"consistent"`` [-].

    Returns
    -------
    A_matrix : numpy.ndarray
        ``(4, 4)`` matrix ``J`` of ``x' = J x``, ``x = (Z, Zd, z, zd)``; entry ``(i, j)`` in
        [unit of ``x_i`` / (unit of ``x_j`` s)]: [-] for ``J[0, 1]``, ``J[2, 3]``; in rows 1
        and 3, [1/s^2] in the position columns 0, 2 and [1/s] in the velocity columns 1, 3.
    x_eq : numpy.ndarray
        The rest state ``(Z_eq, 0, z_eq, 0)`` [m, m/s, m, m/s].

    Examples
    --------
    >>> J, x = linearize(DropParams(), variant="paper")
    >>> bool(np.all(J[2:, :2] == 0.0))      # block triangular: decoupled payload
    True
    """
    p = _loaded(params)
    Z, z = equilibrium_state(p, variant=variant)
    x_eq = np.array([Z, 0.0, z, 0.0])
    return jacobian(p, x_eq, variant=variant, mode=_REST_MODE), x_eq


def _sorted(w: np.ndarray) -> np.ndarray:
    """Ascending by imaginary part, ties by real part."""
    w = np.asarray(w, dtype=complex)
    return w[np.lexsort((w.real, w.imag), axis=-1)] if w.ndim == 1 else np.array(
        [_sorted(row) for row in w])


def eigenvalues(params: DropParams, *, variant: str) -> np.ndarray:
    """The 4 eigenvalues [1/s] of :func:`linearize`, ascending by imaginary part (ties: real).

    Parameters
    ----------
    params : DropParams
        The drop, with ``payload=True``.
    variant : str
        ``"paper"`` or ``"consistent"`` [-].

    Returns
    -------
    numpy.ndarray
        4 complex eigenvalues [1/s].

    Examples
    --------
    >>> w = eigenvalues(DropParams(A=0.0, alpha=0.0), variant="consistent")
    >>> bool(np.allclose(w.real, 0.0)), bool(np.allclose(w[:2], -w[:1:-1]))
    (True, True)
    """
    return _sorted(np.linalg.eigvals(linearize(params, variant=variant)[0]))


def _poly_of(J: np.ndarray) -> np.ndarray:
    """``det(lam I - J)`` (highest power first) for the second-order structure of J."""
    a = np.array([1.0, -J[1, 1], -J[1, 0]])
    d = np.array([1.0, -J[3, 3], -J[3, 2]])
    return np.polysub(np.polymul(a, d), np.polymul([J[1, 3], J[1, 2]], [J[3, 1], J[3, 0]]))


def char_poly(params: DropParams, *, variant: str) -> np.ndarray:
    """Coefficients (highest power first, monic, [1/s^n]) of ``det(lam I - J)``.

    Parameters
    ----------
    params : DropParams
        The drop, with ``payload=True``.
    variant : str
        ``"paper"`` or ``"consistent"`` [-].

    Returns
    -------
    numpy.ndarray
        5 real coefficients; ``c[n]`` multiplies ``lam^(4 - n)`` and is in [1/s^n]
        (``c[0] = 1``).

    Examples
    --------
    >>> c = char_poly(DropParams(A=0.0, alpha=0.0), variant="paper")
    >>> c[[1, 3]].tolist()         # undamped: even polynomial
    [0.0, 0.0]
    """
    return _poly_of(linearize(params, variant=variant)[0])


def char_poly_printed(*, k: float, eps: float, M: float, m: float, alpha: float, A: float,
                      corrected: bool = False) -> np.ndarray:
    """The printed characteristic polynomial (highest power first), as printed.

    ``-k eps/M^2 + [lam (alpha + lam) + (m/M)(1 + m/M)(k/m)] (eps/M + A lam + lam^2)``;
    ``k``, ``eps`` [N/m], ``M``, ``m`` [kg], ``alpha``, ``A`` [1/s] (rates, as the dimensions
    require). ``corrected=True`` uses ``(1 + m/M)(k/m)``, the consistent model's term.

    Parameters
    ----------
    k : float
        Suspension stiffness [N/m], > 0.
    eps : float
        Contact stiffness [N/m], > 0.
    M : float
        Container mass [kg], > 0.
    m : float
        Payload mass [kg], > 0.
    alpha : float
        Payload damping read as a rate [1/s], >= 0.
    A : float
        Contact damping read as a rate [1/s], >= 0.
    corrected : bool, optional
        Use the consistent model's stiffness term instead of the printed one [-].

    Returns
    -------
    numpy.ndarray
        5 coefficients, highest power of ``lam`` first; ``c[n]`` is in [1/s^n] (``c[0] =
        1``).

    Examples
    --------
    >>> char_poly_printed(k=1.0, eps=1.0, M=1.0, m=1.0, alpha=0.0, A=0.0).tolist()
    [1.0, 0.0, 3.0, 0.0, 1.0]
    """
    k, eps = v.positive("k", k, "N/m"), v.positive("eps", eps, "N/m")
    M, m = v.positive("M", M, "kg"), v.positive("m", m, "kg")
    alpha, A = v.nonnegative("alpha", alpha, "1/s"), v.nonnegative("A", A, "1/s")
    stiff = (1.0 + m / M) * k / m * (1.0 if corrected else m / M)  # [1/s^2]
    out = np.polymul([1.0, alpha, stiff], [1.0, A, eps / M])
    out[-1] -= k * eps / M**2
    return out


def printed_arguments(params: DropParams) -> dict[str, float]:
    """Keyword arguments of :func:`char_poly_printed` under the rate reading of ``params``.

    ``k = ks``, ``eps = kc``, ``A -> A/M``, ``alpha -> alpha (1/m + 1/M)``. With
    ``corrected=True`` the result equals :func:`char_poly` (consistent) for
    ``A = alpha = 0``; with damping it misses ``-(A alpha lam^2 + (A ks + alpha kc) lam)/M^2``.

    Parameters
    ----------
    params : DropParams
        The drop, with ``payload=True``.

    Returns
    -------
    dict of str to float
        ``"k"``, ``"eps"`` [N/m], ``"M"``, ``"m"`` [kg], ``"A"``, ``"alpha"`` [1/s].
    """
    p = _loaded(params)
    kc, ks = linear_stiffnesses(p)
    return {"k": ks, "eps": kc, "M": p.M, "m": p.m, "A": p.A / p.M,
            "alpha": p.alpha * (1.0 / p.m + 1.0 / p.M)}


def _grid(name: str, values, unit: str) -> np.ndarray:
    arr = np.atleast_1d(np.asarray(values, dtype=float))
    if arr.ndim != 1 or arr.size == 0 or not np.all(np.isfinite(arr)) or np.any(arr < 0):
        raise ValueError(f"{name} [{unit}] = {values!r}: must be a non-empty 1-D array of "
                         "finite values >= 0")
    return arr


def eigenvalue_sweep(params: DropParams, *, variant: str, alphas, As) -> np.ndarray:
    """Eigenvalues [1/s], shape ``(len(alphas), len(As), 4)``, over ``alpha`` x ``A`` [N s/m].

    The other parameters come from ``params``; each row sorted as in :func:`eigenvalues`.

    Parameters
    ----------
    params : DropParams
        The drop, with ``payload=True``; its ``A`` and ``alpha`` are replaced by the grid.
    variant : str
        ``"paper"`` or ``"consistent"`` [-].
    alphas : array_like
        Payload damping values [N s/m], a non-empty 1-D array of finite values >= 0.
    As : array_like
        Stokes damping values [N s/m], a non-empty 1-D array of finite values >= 0.

    Returns
    -------
    numpy.ndarray
        Complex eigenvalues [1/s], shape ``(len(alphas), len(As), 4)``.
    """
    p = _loaded(params)
    v.choice("variant", variant, VARIANTS)
    alphas, As = _grid("alphas", alphas, "N s/m"), _grid("As", As, "N s/m")
    kc, ks = linear_stiffnesses(p)
    out = np.empty((alphas.size, As.size, 4), dtype=complex)
    for i, al in enumerate(alphas):
        for j, a_ in enumerate(As):
            J = linear_matrix(M=p.M, m=p.m, kc=kc, ks=ks, A=a_, alpha=al, variant=variant)
            out[i, j] = _sorted(np.linalg.eigvals(J))
    return out


def printed_eigenvalue_sweep(*, k: float, eps: float, M: float, m: float, alphas, As,
                             corrected: bool = False) -> np.ndarray:
    """Roots [1/s] of :func:`char_poly_printed` over ``alphas`` x ``As`` (both read as given).

    Shape ``(len(alphas), len(As), 4)``, each row sorted as in :func:`eigenvalues`.

    Parameters
    ----------
    k : float
        Suspension stiffness [N/m], > 0.
    eps : float
        Contact stiffness [N/m], > 0.
    M : float
        Container mass [kg], > 0.
    m : float
        Payload mass [kg], > 0.
    alphas : array_like
        Payload damping rates [1/s], a non-empty 1-D array of finite values >= 0.
    As : array_like
        Contact damping rates [1/s], a non-empty 1-D array of finite values >= 0.
    corrected : bool, optional
        As in :func:`char_poly_printed` [-].

    Returns
    -------
    numpy.ndarray
        Complex roots [1/s], shape ``(len(alphas), len(As), 4)``.
    """
    alphas, As = _grid("alphas", alphas, "1/s"), _grid("As", As, "1/s")
    out = np.empty((alphas.size, As.size, 4), dtype=complex)
    for i, al in enumerate(alphas):
        for j, a_ in enumerate(As):
            c = char_poly_printed(k=k, eps=eps, M=M, m=m, alpha=al, A=a_, corrected=corrected)
            out[i, j] = _sorted(np.roots(c))
    return out
