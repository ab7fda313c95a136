"""decel.cushions.grounded (issue 23): every cushion in the container on a ground.

On the rigid ground each cushion is its closed form (or an integration written here); in
water and soil a stiff cushion makes payload and container one body, which the engine
drops on the same ground law; the energy budget closes over random drops; bad input is
refused by name."""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st
from scipy.integrate import solve_ivp

import decel
from decel.analysis.ground import SoilGround, WaterGround, ground, on_ground, physical_ground
from decel.constants import G
from decel.contact.liner import strike
from decel.cushions import Airbag, Pad, airbag, linear_spring, pad
from decel.cushions.grounded import ConstantForce, Spring, drop
from decel.solvers.drop import simulate

BOX = decel.presets["concrete-2m"]
M, V = 0.5, 6.0


def test_on_the_rigid_ground_every_cushion_is_its_closed_form():
    F0 = 100.0
    ideal = drop(ConstantForce(force=F0, stroke=0.2), M, V).result
    assert ideal.peak_force_over_weight == pytest.approx(F0 / (M * G), rel=1e-10)  # event
    k_e, w = 1e7, M * G  # the elastic onset stores F0^2 / (2 k_e), then the plateau works
    crush = (0.5 * M * V * V + w * F0 / k_e - 0.5 * F0 * F0 / k_e) / (F0 - w)
    assert ideal.stroke_used == pytest.approx(crush + F0 / k_e, rel=1e-9)
    k = 4000.0
    spring = drop(Spring(stiffness=k, stroke=0.2), M, V).result
    closed = linear_spring(M, V, 0.2, stiffness=k)
    assert spring.peak_force_over_weight == pytest.approx(closed.peak_force_over_weight,
                                                          rel=1e-9)
    assert spring.stroke_used == pytest.approx(closed.stroke_used, rel=1e-9)
    p = Pad(stress=1e5, area=1e-3, thickness=0.2)
    s = strike(M, V, stress=p.stress, area=p.area, thickness=p.thickness,
               densification=p.densification, stiffness=p.stiffness)
    r = drop(p, M, V).result
    assert r.peak_force_over_weight == pytest.approx(s.peak_force / (M * G), rel=1e-10)
    assert r.stroke_used == pytest.approx(pad(M, V, p).stroke_used, rel=1e-7)
    thin = drop(Pad(stress=1e5, area=1e-3, thickness=0.05), M, V).result
    assert thin.bottomed and math.isinf(thin.peak_force_over_weight)
    short = drop(Spring(stiffness=k, stroke=0.03), M, V).result
    assert short.bottomed and short.stroke_used == pytest.approx(0.03, rel=1e-9)


@pytest.mark.parametrize("opens", [0.0, 2.5e4])
def test_the_vented_bag_against_an_integration_written_here(opens):
    """Vents open from the start, or once the gauge pressure reaches ``opens`` [Pa]."""
    A, h, fill, vent, cd = 0.01, 0.1, 2e3, 2e-4, 0.6
    gamma, R, pa, T = 1.4, 287.05, 101_325.0, 288.15
    p0 = pa + fill
    rho0 = p0 / (R * T)

    def pressure(x, mg):
        return p0 * (mg / (A * (h - x)) / rho0) ** gamma

    def rhs(t, y, is_open):
        x, xd, mg = y
        p, rho = pressure(x, mg), mg / (A * (h - x))
        r = pa / p
        if not is_open:
            q = 0.0
        elif r <= (2 / (gamma + 1)) ** (gamma / (gamma - 1)):
            q = cd * vent * math.sqrt(gamma * p * rho) * (2 / (gamma + 1)) ** (
                (gamma + 1) / (2 * (gamma - 1)))
        else:
            q = cd * vent * math.sqrt(2 * gamma / (gamma - 1) * p * rho
                                      * (r ** (2 / gamma) - r ** ((gamma + 1) / gamma)))
        return [xd, G - (p - pa) * A / M, -q]

    def stop(t, y, is_open):
        return y[1]

    def burst(t, y, is_open):
        return pressure(y[0], y[2]) - pa - opens

    stop.terminal, stop.direction = True, -1.0
    burst.terminal, burst.direction = True, 1.0
    y0, t0, is_open, xs, forces = [0.0, V, rho0 * A * h], 0.0, opens <= fill, [], []
    while True:
        sol = solve_ivp(rhs, (t0, 1.0), y0, method="DOP853", args=(is_open,),
                        events=(stop,) if is_open else (stop, burst), rtol=1e-12,
                        atol=1e-14, max_step=2e-6)
        xs.extend(sol.y[0])
        forces.extend((pressure(x, mg) - pa) * A for x, mg in zip(sol.y[0], sol.y[2]))
        if sol.t_events[0].size:
            break
        t0, y0, is_open = sol.t_events[1][0], sol.y_events[1][0], True
    r = airbag(M, V, Airbag(area=A, height=h, fill=fill, vent_area=vent, discharge=cd,
                            vent_pressure=opens))
    assert r.peak_force_over_weight == pytest.approx(max(forces) / (M * G), rel=1e-6)
    assert r.stroke_used == pytest.approx(max(xs), rel=1e-6)
    sealed = airbag(M, V, Airbag(area=A, height=h, fill=fill))
    assert r.peak_force_over_weight < sealed.peak_force_over_weight


@pytest.mark.parametrize("name", ["water", "grass", "sand"])
def test_a_stiff_cushion_drops_as_one_body_on_the_engines_ground(name):
    """Payload and container joined by a stiff spring sink as the engine's one body of
    mass M + m on the same ground law (the kernels are shared; the integration is not)."""
    g = physical_ground(name)
    r = drop(Spring(stiffness=1e8, stroke=0.05), M, V, container=BOX, ground=g)
    one = on_ground(BOX, g).replace(V0=V, M=BOX.M + M, payload=False)
    e = simulate(one, t_end=0.5, rtol=1e-10, max_step=2e-4)
    sink = float(np.max(one.L0 - np.asarray(e.Z)))
    assert r.sink == pytest.approx(sink, rel=1e-4 if name == "water" else 1e-5)
    if name != "water":
        assert r.crater == pytest.approx(float(np.max(e.crater)), rel=1e-5)
    assert r.result.stroke_used < 1e-5  # the stiff spring hardly compresses


CUSHIONS = {
    "ideal": ConstantForce(force=120.0, stroke=0.1),
    "spring": Spring(stiffness=5000.0, stroke=0.1),
    "pad": Pad(stress=1e5, area=1.2e-3, thickness=0.12),
    "sealed": Airbag(area=0.01, height=0.1, fill=2e3),
    "vented": Airbag(area=0.01, height=0.1, fill=2e3, vent_area=2e-4),
}


@pytest.mark.parametrize("ground_name", ["water", "grass", "sand"])
@pytest.mark.parametrize("cushion", list(CUSHIONS))
def test_the_energy_budget_closes_on_every_ground(cushion, ground_name):
    r = drop(CUSHIONS[cushion], M, V, container=BOX, ground=physical_ground(ground_name))
    e = r.energy
    assert e["initial"] == pytest.approx(0.5 * (M + BOX.M) * V * V)
    assert abs(e["residual"]) < 1e-7 * e["initial"]
    losses = e["cushion"] + e["soil"] + e["spray"] + e["drag"]
    assert losses > 0.0  # every ground with physics takes energy
    if ground_name == "water":
        assert e["soil"] == 0.0 and e["spray"] > 0.0 and r.crater == 0.0
    else:
        assert e["spray"] == 0.0 and e["soil"] > 0.0 and 0.0 < r.crater <= r.sink


@pytest.mark.slow
@settings(max_examples=25, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(kind=st.sampled_from(sorted(CUSHIONS)), speed=st.floats(2.0, 9.0),
       mass=st.floats(0.2, 2.0), strength=st.floats(5e3, 2e5),
       stiffness=st.floats(1e4, 1e6), density=st.floats(900.0, 1100.0),
       soil=st.booleans())
def test_random_drops_close_their_budget_and_never_pass_the_stroke(kind, speed, mass,
                                                                   strength, stiffness,
                                                                   density, soil):
    g = (SoilGround(name="soil", strength=strength, stiffness=stiffness, density=1500.0,
                    drag=1.0) if soil else WaterGround(name="water", density=density))
    try:
        r = drop(CUSHIONS[kind], mass, speed, container=BOX, ground=g)
    except RuntimeError as err:  # a soft soil may bury the container: said, not hidden
        assert "buried" in str(err) or "floor" in str(err)
        return
    e = r.energy
    assert abs(e["residual"]) < 1e-6 * e["initial"]
    res = r.result
    if res.bottomed:
        assert math.isinf(res.peak_force_over_weight)
    else:
        assert math.isfinite(res.peak_force_over_weight) and res.peak_force_over_weight > 0
    assert r.sink >= 0.0 and r.crater >= 0.0


def test_a_stronger_soil_brings_the_rigid_ground_back():
    """Strength and floor stiffness up (the floor's rebound energy (sigma A)^2 / (2 k_s)
    down): the container stops at the touchdown and the spring's peak is the rigid one."""
    spring = Spring(stiffness=5000.0, stroke=0.1)
    rigid = drop(spring, M, V).result.peak_force_over_weight
    errors, sinks = [], []
    for strength, stiffness in ((5e5, 1e8), (5e7, 1e12)):
        hard = SoilGround(name="rock", strength=strength, stiffness=stiffness,
                          density=2600.0, drag=1.0)
        r = drop(spring, M, V, container=BOX, ground=hard)
        errors.append(abs(r.result.peak_force_over_weight / rigid - 1.0))
        sinks.append(r.sink)
    assert errors[1] < 1e-3 < errors[0]
    assert sinks[1] < 2e-3 < sinks[0]


def test_bad_input_is_refused_by_name():
    with pytest.raises(ValueError, match="ground"):
        drop(Spring(stiffness=1e3, stroke=0.1), M, V, container=BOX, ground=ground("sand"))
    with pytest.raises(ValueError, match="container"):
        drop(Spring(stiffness=1e3, stroke=0.1), M, V, ground=physical_ground("water"))
    with pytest.raises(ValueError, match="cushion"):
        drop("a pillow", M, V)
    with pytest.raises(ValueError, match=r"speed \[m/s\]"):
        drop(Spring(stiffness=1e3, stroke=0.1), M, -1.0)
    with pytest.raises(ValueError, match=r"stiffness \[N/m\]"):
        Spring(stiffness=0.0, stroke=0.1)
    with pytest.raises(ValueError, match=r"force \[N\]"):
        ConstantForce(force=-1.0, stroke=0.1)


def test_the_stroke_needed_inverts_the_closed_forms():
    from decel.cushions import ideal, power_spring
    from decel.cushions.cases import stroke_needed

    for n, peak in ((0.0, ideal), (1.0, None), (1.5, None)):
        S = stroke_needed(7.62, 11.0, exponent=n)
        r = peak(M, 7.62, S) if peak else power_spring(M, 7.62, S, exponent=n)
        assert r.peak_force_over_weight == pytest.approx(11.0, rel=1e-12)
    assert stroke_needed(7.62, 2.0, exponent=1.0) == math.inf
    with pytest.raises(ValueError, match=r"g_limit \[-\]"):
        stroke_needed(7.62, 0.0)


def test_the_operating_cases_carry_their_sources_and_units():
    from decel.cushions.cases import FOOT, OPERATING_CASES, OperatingCase

    for case in OPERATING_CASES.values():
        assert case.source and case.checked  # where from, and what was read
        assert case.convention in ("force over weight", "kinematic", "not stated")
        assert 1.0 < case.speed < 10.0
    assert OPERATING_CASES["capsule on land"].speed == pytest.approx(7.62, abs=5e-3)
    assert OPERATING_CASES["heavy-drop vehicle"].speed == pytest.approx(28.5 * FOOT)
    with pytest.raises(ValueError, match=r"speeds \[m/s\]"):
        OperatingCase(name="x", speeds=(5.0, 4.0), mass=None, g_limit=None, stroke=None,
                      convention="not stated", source="s", checked="c")


def test_ground_sensitivity_and_the_design_tool_drop_every_cushion_on_the_grounds():
    from decel.cushions import compare, ground_sensitivity
    from decel.design import choose_cushion

    dev = BOX.replace(payload_height=0.05, k=15000.0)
    c = compare(dev.m, [6.0], design_speed=6.0, device=dev)
    grounds = {"concrete": None, "sand": physical_ground("sand"),
               "water": physical_ground("water")}
    s = ground_sensitivity(c, grounds)
    assert s.grounds == ("concrete", "sand", "water")
    for name in c.results:
        if name != "nonlinear decelerator":  # on concrete: the one-body model
            assert s.peaks(name)[0] == pytest.approx(c.peaks(name)[0], rel=1e-9)
            assert s.sinks[name][0] == 0.0 and min(s.sinks[name][1:]) > 0.0
    pad_peaks = s.peaks("crushable pad")  # the plateau does not depend on the ground
    assert np.all(np.abs(pad_peaks / pad_peaks[0] - 1.0) < 1e-9)
    sand = drop(c.hardware["linear spring"], dev.m, 6.0, container=dev,
                ground=grounds["sand"]).result
    assert s.peaks("linear spring")[1] == sand.peak_force_over_weight
    picks = choose_cushion(dev.m, [1.8], stroke=c.stroke, g_limit=500.0, device=dev,
                           grounds=(None, grounds["sand"]))
    spring = next(p for p in picks if p.name == "linear spring")
    assert spring.peak == pytest.approx(max(c.peaks("linear spring")[0],
                                            sand.peak_force_over_weight))
