"""The elastic shell on a rigid plane (decel.contact.elastic) against what it must satisfy.

- Reissner's small-deflection stiffness ``4 E h^2 / (R sqrt(3 (1 - nu^2)))`` (within 4 % at
  R/h = 50, 1.5 % at R/h = 500);
- convergence under mesh refinement on both branches;
- energy consistency: ``int_0^e F de`` is the stored energy;
- thin-shell scaling: ``F R / (E h^3)`` depends on ``e / h`` alone (E, h and R scaled);
- the inversion ``e_c`` between 2.2 h and 2.6 h at nu = 0.35 (Pauchard and Rica's experiments:
  "close to twice the thickness"), against the printed law's 3.53 h;
- the stored universal curve against a fresh computation;
- the tabulated ground law built from it runs in the drop engine and closes its budget.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

import decel
from decel.contact import critical_ratio, force_coefficients
from decel.contact.elastic import (
    compute_universal_curve,
    elastic_ground_table,
    inversion_deflection,
    reissner_stiffness,
    shell_curve,
    universal_curve,
)

NU = 0.35  # the paper's Poisson ratio [-]


@pytest.mark.parametrize("R_over_h, within", [(50.0, 0.04), (500.0, 0.015)])
def test_small_deflections_follow_reissner(R_over_h, within):
    h = 1e-3
    R = R_over_h * h
    c = shell_curve(E=2e9, h=h, R=R, nu=NU, e=[0.005 * h, 0.01 * h], nodes=400)
    k = reissner_stiffness(E=2e9, h=h, R=R, nu=NU)
    ratio = c.force / (k * c.e)
    assert np.all(np.abs(ratio - 1.0) < within), ratio
    assert np.all(ratio < 1.0)  # the discrete shell is a little softer, as FE shells are


def test_force_scales_as_E_h3_over_R():
    """Thin-shell scaling: the same e / h at twice E, half h and R / h kept gives the force
    in proportion to E h^3 / R."""
    e_h = np.array([0.2, 1.0, 1.8])
    a = shell_curve(E=1e9, h=2e-3, R=0.2, nu=NU, e=e_h * 2e-3, nodes=200)
    b = shell_curve(E=2e9, h=1e-3, R=0.1, nu=NU, e=e_h * 1e-3, nodes=200)
    fa = a.force * 0.2 / (1e9 * 2e-3**3)
    fb = b.force * 0.1 / (2e9 * 1e-3**3)
    np.testing.assert_allclose(fa, fb, rtol=1e-6)


def test_the_plane_force_is_the_energy_derivative():
    """int_0^e F de (trapezoid on a fine grid) against the stored energy, flattened branch."""
    h, R = 1e-3, 0.1
    e = np.linspace(0.0, 2.0, 81)[1:] * h
    c = shell_curve(E=1e9, h=h, R=R, nu=NU, e=e, nodes=200)
    assert c.e.size == e.size
    work = np.concatenate([[0.0], np.cumsum(0.5 * (c.force[1:] + c.force[:-1]) * np.diff(c.e))])
    work += 0.5 * c.force[0] * c.e[0]  # the first interval, from e = 0 (F linear there)
    np.testing.assert_allclose(work[10:], c.energy[10:], rtol=2e-3)


@pytest.mark.slow
def test_mesh_refinement_converges_on_both_branches():
    h, R = 1.0, 200.0
    flat = [shell_curve(E=1.0, h=h, R=R, nu=NU, e=[0.5, 1.0, 1.5, 2.0], nodes=n).force
            for n in (200, 400)]
    np.testing.assert_allclose(flat[0], flat[1], rtol=5e-3)
    inv = [shell_curve(E=1.0, h=h, R=R, nu=NU, e=np.linspace(5.0, 3.0, 9), nodes=n,
                       branch="inverted").force for n in (400, 800)]
    np.testing.assert_allclose(inv[0], inv[1], rtol=2.5e-2)


@pytest.mark.slow
def test_the_inversion_is_near_twice_the_thickness():
    """Equal energies of the two branches: about 2.35 h for a ping-pong ball (R / h = 50),
    2.41 h for the paper's container (R / h = 25); the printed law puts it at 3.53 h."""
    ping_pong = inversion_deflection(h=1.0, R=50.0, nu=NU, nodes=400)
    container = inversion_deflection(h=4.78e-3, R=0.12, nu=NU, nodes=400) / 4.78e-3
    for e_c in (ping_pong, container):
        assert 2.2 < e_c < 2.6, e_c
    assert critical_ratio(NU) == pytest.approx(3.53, abs=0.01)


@pytest.mark.slow
def test_the_stored_universal_curve_is_the_model_s():
    x, f, e_c = universal_curve(NU)
    x2, f2, e_c2 = compute_universal_curve(NU)
    assert e_c == pytest.approx(e_c2, abs=1e-5)
    np.testing.assert_allclose(x, x2, atol=1e-6)
    np.testing.assert_allclose(f, f2, rtol=1e-6, atol=1e-7)


def test_the_universal_curve_against_the_printed_law():
    """At the paper's container (E = 4.75e7 Pa, h = 4.78 mm, R = 0.12 m) and 8 mm: the shell
    carries about 190 N where the printed law gives 11.6 N; the shell is 8-18 times stiffer
    from 0.05 h to 5 h."""
    x, f, e_c = universal_curve(NU)
    E, h, R = 4.75e7, 4.78e-3, 0.12
    F_shell = np.interp(8e-3 / h, x, f) * E * h**3 / R
    a, b, c = force_coefficients(E=E, h=h, R=R, nu=NU)
    F_law = a * math.sqrt(8e-3) + b * 8e-3**2
    assert 170.0 < F_shell < 215.0, F_shell
    assert F_law == pytest.approx(11.6, abs=0.1)
    e = np.linspace(0.05, 5.0, 50) * h
    law = np.where(e <= critical_ratio(NU) * h, a * np.sqrt(e) + b * e * e,
                   4.0 * a * np.sqrt(e) + c)
    ratio = np.interp(e / h, x, f) * E * h**3 / R / law
    assert 7.0 < ratio.min() and ratio.max() < 20.0, (ratio.min(), ratio.max())
    assert 2.2 < e_c < 2.6


def test_the_elastic_ground_law_runs_in_the_engine():
    """The shell's curve as a tabulated ground (with its jump at e_c): a drop of the
    energy-balance preset on it closes its budget and reports the stiffer ground."""
    E, h, R = 3e9, 3e-3, 0.15
    table = elastic_ground_table(E=E, h=h, R=R, nu=NU, e_max=5.0 * h)
    e = np.array([pt[0] for pt in table])
    F = np.array([pt[1] for pt in table])
    assert e[0] == 0.0 and np.all(np.diff(e) > 0.0) and len(table) == 64
    assert F[0] == 0.0 and np.all(F >= 0.0)
    x, f, e_c = universal_curve(NU)
    jump = np.flatnonzero(np.diff(e) < 1e-5 * h + 2.1e-3 * h)
    assert jump.size == 1 and abs(e[jump[0]] / h - e_c) < 2e-3  # the step at e_c
    p = decel.presets["energy-balance"].replace(ground_law="table", ground_table=table,
                                                L0=R)
    r = decel.simulate(p, t_end=0.1)
    assert np.max(np.abs(r.energy["residual"])) <= 1e-6 * r.energy["total"][0]
    assert r.peak_container_acceleration > decel.simulate(
        decel.presets["energy-balance"].replace(L0=R), t_end=0.1).peak_container_acceleration


@pytest.mark.parametrize("kwargs, match", [
    (dict(E=-1.0), "E \\[Pa\\]"),
    (dict(h=0.05), "thin shell"),
    (dict(nu=0.6), "nu"),
    (dict(e=[-1e-4]), "e \\[m\\]"),
    (dict(e=[2e-3, 1e-3]), "increase"),
    (dict(branch="buckled"), "branch"),
    (dict(nodes=5), "nodes"),
])
def test_bad_inputs_are_refused_by_name(kwargs, match):
    args = dict(E=1e9, h=1e-3, R=0.1, nu=NU, e=[1e-4])
    args.update(kwargs)
    with pytest.raises(ValueError, match=match):
        shell_curve(**args)
    with pytest.raises(ValueError, match="e_max"):
        elastic_ground_table(E=1e9, h=1e-3, R=0.1, nu=NU, e_max=6e-3)


def test_the_shell_s_energy_and_period_follow_its_force():
    """shell_energy is the exact work of shell_force (against a fine trapezoid); at a small
    amplitude shell_period is the harmonic period of the shell's own (Reissner-like) slope."""
    from decel.contact.elastic import shell_energy, shell_force, shell_period

    E, h, R = 2e9, 1e-3, 0.1
    e = np.linspace(0.0, 5.0 * h, 4001)
    F = shell_force(e, E=E, h=h, R=R, nu=NU)
    U = shell_energy(e, E=E, h=h, R=R, nu=NU)
    W = np.concatenate([[0.0], np.cumsum(0.5 * (F[1:] + F[:-1]) * np.diff(e))])
    assert np.max(np.abs(W - U)) <= 2e-4 * U[-1]  # the trapezoid misses only the jump's bit
    A = 0.02 * h
    k = float(shell_force(A, E=E, h=h, R=R, nu=NU)) / A  # the secant slope there [N/m]
    T = shell_period(A, m=2.0, E=E, h=h, R=R, nu=NU)
    assert T == pytest.approx(2.0 * math.pi * math.sqrt(2.0 / k), rel=0.02)
    with pytest.raises(ValueError, match="e \\[m\\]"):
        shell_force(6.0 * h, E=E, h=h, R=R, nu=NU)


def test_the_shell_model_agrees_with_calculix():
    """The stored CalculiX result (tools/calculix_shell.py: CAX8 axisymmetric solid elements,
    two through the thickness, node-to-surface penalty contact, NLGEOM; R / h = 50) against
    the shell model on the flattened branch: within 2 % from 0.25 h to 2 h (1 % measured),
    5 % at 0.1 h, where the solid's own compliance under the contact point shows."""
    from decel.contact.elastic import CALCULIX_CURVE

    data = np.loadtxt(CALCULIX_CURVE, delimiter=",", comments="#")
    e_h, f_ccx = data[:, 0], data[:, 1]
    probe = np.array([0.1, 0.25, 0.5, 1.0, 1.5, 2.0])
    c = shell_curve(E=1.0, h=1.0, R=50.0, nu=NU, e=probe, nodes=400)
    f_model = c.force * 50.0  # F R / (E h^3) with E = h = 1
    f_ref = np.interp(probe, e_h, f_ccx)
    np.testing.assert_allclose(f_model[1:], f_ref[1:], rtol=0.02)
    assert f_model[0] == pytest.approx(f_ref[0], rel=0.05)
