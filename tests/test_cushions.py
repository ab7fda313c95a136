"""decel.cushions (issue 23, item 1): every law against its closed form or an integration
written here, apart from the package."""

from __future__ import annotations

import math

import numpy as np
import pytest
from scipy.integrate import solve_ivp
from scipy.optimize import brentq

from decel.constants import G
from decel.cushions import (
    Airbag,
    Pad,
    airbag,
    ideal,
    linear_spring,
    pad,
    power_spring,
    stroke_efficiency,
)
from decel.cushions.airbag import AIR, orifice_flow

M, V, S = 100.0, 8.0, 0.3


def test_the_bound_and_the_sized_springs_are_their_closed_forms():
    q = V * V / (2.0 * G * S)
    assert ideal(M, V, S).peak_force_over_weight == pytest.approx(1.0 + q, rel=1e-15)
    assert linear_spring(M, V, S).peak_force_over_weight == pytest.approx(2.0 + 2.0 * q)
    hertz = power_spring(M, V, S, exponent=1.5).peak_force_over_weight
    assert hertz == pytest.approx(2.5 + 1.25 * V * V / (G * S))
    assert stroke_efficiency(ideal(M, V, S), V, S) == pytest.approx(1.0)
    for r in (linear_spring(M, V, S), power_spring(M, V, S, exponent=1.5)):
        assert 0.0 < stroke_efficiency(r, V, S) < 1.0
    assert ideal(M, V, S).peak_kinematic_g == pytest.approx(q)  # the book's convention


@pytest.mark.parametrize("n, c", [(1.0, 5e4), (1.5, 2e5), (2.0, 1e6)])
def test_a_given_spring_against_an_integration(n, c):
    def rhs(t, y):
        return [y[1], G - c * max(y[0], 0.0) ** n / M]

    def stop(t, y):
        return y[1]

    stop.terminal, stop.direction = True, -1.0
    sol = solve_ivp(rhs, (0.0, 10.0), [0.0, V], events=stop, rtol=1e-11, atol=1e-13)
    x_max = float(sol.y_events[0][0][0])
    r = power_spring(M, V, 10.0, exponent=n, coefficient=c)
    assert r.stroke_used == pytest.approx(x_max, rel=1e-7)
    assert r.peak_force_over_weight == pytest.approx(c * x_max**n / (M * G), rel=1e-6)
    short = power_spring(M, V, 0.5 * x_max, exponent=n, coefficient=c)
    assert short.bottomed and short.stroke_used == pytest.approx(0.5 * x_max)


def test_the_pad_against_an_elastic_plastic_integration():
    """A mass on the pad, integrated here with the crush as a state."""
    p = Pad(thickness=0.3, stress=1e5, area=0.1, stiffness=1e7)
    F = p.stress * p.area

    def rhs(t, y):
        x, xd, crush = y
        elastic = p.stiffness * (x - crush)
        force = min(max(elastic, 0.0), F)
        crushing = elastic >= F and xd > 0.0 and crush < p.densification * p.thickness
        return [xd, G - force / M, xd if crushing else 0.0]

    def stop(t, y):
        return y[1]

    stop.terminal, stop.direction = True, -1.0
    sol = solve_ivp(rhs, (0.0, 5.0), [0.0, 6.0, 0.0], events=stop, rtol=1e-10, atol=1e-12,
                    max_step=1e-5)
    crush = float(sol.y[2][-1])
    r = pad(M, 6.0, p)
    assert r.peak_force_over_weight == pytest.approx(F / (M * G))
    assert r.stroke_used == pytest.approx(crush + F / p.stiffness, rel=2e-3)
    thin = pad(M, 6.0, Pad(thickness=0.05, stress=1e5, area=0.1, stiffness=1e7))
    assert thin.bottomed and thin.peak_force_over_weight > r.peak_force_over_weight


def test_the_sealed_bag_against_its_adiabatic_work():
    bag = Airbag(area=0.5, height=0.5, fill=3e3)
    gamma, pa = AIR["gamma"], AIR["p_atm"]
    p0, A, h = pa + bag.fill, bag.area, bag.height

    def work(x):  # int_0^x (p0 (h / (h - s))^gamma - pa) A ds
        return (p0 * A * h**gamma * ((h - x) ** (1.0 - gamma) - h ** (1.0 - gamma))
                / (gamma - 1.0) - pa * A * x)

    x_max = brentq(lambda x: work(x) - 0.5 * M * 6.0**2 - M * G * x, 1e-9, 0.99 * h)
    peak = (p0 * (h / (h - x_max)) ** gamma - pa) * A / (M * G)
    r = airbag(M, 6.0, bag)
    assert not r.bottomed
    assert r.stroke_used == pytest.approx(x_max, rel=1e-6)
    assert r.peak_force_over_weight == pytest.approx(peak, rel=1e-5)


def test_vents_soften_the_bag_and_the_flow_is_continuous_at_choking():
    sealed = airbag(M, 6.0, Airbag())
    vented = airbag(M, 6.0, Airbag(vent_area=0.01))
    assert vented.peak_force_over_weight < sealed.peak_force_over_weight
    assert vented.stroke_used > sealed.stroke_used
    tiny = airbag(M, 6.0, Airbag(vent_area=1e-9))
    assert tiny.peak_force_over_weight == pytest.approx(sealed.peak_force_over_weight,
                                                        rel=1e-4)
    gamma, pa = AIR["gamma"], AIR["p_atm"]
    crit = (2.0 / (gamma + 1.0)) ** (gamma / (gamma - 1.0))
    ps = np.linspace(pa * 1.01, pa / crit * 1.5, 400)
    q = np.array([orifice_flow(p, 1.2, area=1e-3, discharge=0.6) for p in ps])
    assert np.all(np.diff(q) > 0.0)  # more pressure, more flow, no jump at the choke
    assert orifice_flow(pa, 1.2, area=1e-3, discharge=0.6) == 0.0
    with pytest.raises(ValueError, match="vent_area"):
        Airbag(vent_area=-1.0)


def test_cushions_refuse_bad_input():
    with pytest.raises(ValueError, match=r"stroke \[m\]"):
        ideal(M, V, 0.0)
    with pytest.raises(ValueError, match=r"speed \[m/s\]"):
        pad(M, -1.0)
    with pytest.raises(ValueError, match="densification"):
        Pad(densification=1.0)
    assert math.isfinite(linear_spring(M, V, S).stroke_used)


def test_the_decelerator_on_the_cushions_footing():
    import decel
    from decel.cushions import decelerator

    p = decel.presets["concrete-2m"].replace(payload_height=0.05, k=15000.0)
    r = decelerator(p, 6.26)
    run = decel.simulate(p.replace(V0=6.26), t_end=0.3)
    assert r.peak_force_over_weight == pytest.approx(run.peak_payload_acceleration / G + 1.0)
    assert not r.bottomed
    # the payload's stroke: at least the shell's crush, less than the crush plus the rattle
    crush = p.L0 - float(np.min(run.Z))
    assert crush < r.stroke_used < crush + 2.0 * p.clearance
    # no cushion of the same stroke beats the bound
    assert r.peak_force_over_weight > ideal(p.m, 6.26, r.stroke_used).peak_force_over_weight
    soft = decelerator(decel.presets["concrete-2m"], 6.26)  # the 13 cm box strikes the floor
    assert soft.bottomed


def test_the_design_tool_compares_cushion_types():
    import decel
    from decel.design import choose_cushion

    dev = decel.presets["concrete-2m"].replace(payload_height=0.05, k=15000.0)
    picks = choose_cushion(dev.m, [1.0, 2.0], stroke=0.07, g_limit=200.0, device=dev)
    names = [p.name for p in picks]
    assert "ideal constant force" not in names and "nonlinear decelerator" in names
    meets = [p for p in picks if p.meets]
    assert meets and all(p.peak <= 200.0 and not p.bottomed for p in meets)
    assert [p.margin for p in meets] == sorted((p.margin for p in meets), reverse=True)
    assert all(0.0 <= p.efficiency <= 1.0 + 1e-12 for p in picks)
    assert all(p.efficiency > 0.0 for p in meets)  # a bottomed one has no peak: efficiency 0
    assert all(p.peak == math.inf for p in picks if p.bottomed)  # reported as bottomed
    # the pad at the top drop is the bound: its efficiency is 1
    assert next(p for p in picks if p.name == "crushable pad").efficiency == pytest.approx(1.0)
    assert all("meets 200" in p.why for p in meets)
    assert all("bottoms out at H = " in p.why for p in picks if p.bottomed)
    with pytest.raises(ValueError, match=r"g_limit \[-\]"):
        choose_cushion(dev.m, [1.0], stroke=0.07, g_limit=1.0, device=dev)


def test_footprints_follow_the_sized_hardware():
    """The mass and volume estimates are the sized hardware's geometry times the stated
    densities, exactly: the pad's volume is its area times its thickness, the bag's fabric a
    closed cylinder, the spring's steel the stroke's energy over the wire's energy density."""
    import math

    import decel
    from decel.cushions import compare, footprints
    from decel.cushions import footprint as fpm

    dev = decel.presets["concrete-2m"].replace(payload_height=0.05, k=15000.0)
    c = compare(dev.m, [4.0, 6.0], design_speed=6.0, device=dev)
    fp = footprints(c)
    assert list(fp) == list(c.results)
    pad = c.hardware["crushable pad"]
    assert fp["crushable pad"].volume == pytest.approx(pad.area * pad.thickness, rel=1e-12)
    assert fp["crushable pad"].mass == pytest.approx(fpm.PAD_DENSITY * pad.area * pad.thickness)
    bag = c.hardware["sealed airbag"]
    r = math.sqrt(bag.area / math.pi)
    assert fp["sealed airbag"].mass == pytest.approx(
        fpm.FABRIC_AREAL_DENSITY * (2 * bag.area + 2 * math.pi * r * bag.height))
    k, S = c.hardware["linear spring"].stiffness, c.stroke
    u = fpm.SPRING_SHEAR_STRESS**2 / (4 * fpm.STEEL_SHEAR_MODULUS)
    assert fp["linear spring"].mass == pytest.approx(fpm.STEEL_DENSITY * 0.5 * k * S * S / u)
    shell = fp["nonlinear decelerator"]
    assert shell.mass == pytest.approx(4 * math.pi * 0.12**2 * dev.h_wall * 1190.0)
    assert fp["ideal constant force"].mass is None
    with pytest.raises(ValueError, match="Comparison"):
        footprints("not a comparison")
