"""The batched engine and decel.sweep against decel.simulate, lane by lane."""

import itertools

import numpy as np
import pytest

import decel
from decel.model.equations import N_STATE, Mode, rhs
from decel.solvers.batch.lanes import run_lanes
from decel.solvers.batch.model import LaneParams
from decel.solvers.batch.model import rhs as vrhs
from decel.solvers.sweeps import sweep

PRESETS = ["energy-balance", "concrete-2m", "contour-eps6000-H10-damped", "empty-concrete"]
# Lanes take the same steps as decel.simulate; only the order of the floating-point sums of
# the stages differs (one tensor contraction per stage), so they agree to a small multiple of
# the rounding carried through the run: 1e-8 relative, 100 times below the 1e-6 the sweep
# promises and at the level of rtol itself.
SAME = 1e-8


def _modes():
    for c, ph, sZ, sz in itertools.product([False, True], [1, 2], [-1, 0, 1], [-1, 0, 1]):
        if sZ == 0 and not c:
            continue
        yield c, ph, sZ, sz


@pytest.mark.parametrize("variant", ["consistent", "paper"])
def test_vectorized_rhs_equals_scalar_rhs_in_every_mode(variant):
    rng = np.random.default_rng(7)
    Y, P, M, R = [], [], [], []
    for name in decel.presets:
        for p in (decel.presets[name], decel.presets[name].replace(payload=False)):
            for c, ph, sZ, sz in _modes():
                if not p.payload:
                    sz = 1
                y = [p.L0 - rng.uniform(0, 0.01), rng.normal() * 3,
                     rng.normal() * 0.02 if p.payload else 0.0,
                     rng.normal() if p.payload else 0.0] + [0.0] * (N_STATE - 4)
                R.append(rhs(0.0, y, p, Mode(c, ph, sZ, sz), variant))
                Y.append(y)
                P.append(p)
                M.append((c, ph, sZ, sz))
    M = np.array(M).T
    out = vrhs(np.array(Y).T, LaneParams.stack(P), M[0].astype(bool), M[1], M[2], M[3],
               variant == "paper")
    ref = np.array(R).T
    assert np.allclose(out, ref, rtol=1e-14, atol=1e-12)


@pytest.mark.parametrize("name", PRESETS)
@pytest.mark.parametrize("variant", ["consistent", "paper"])
def test_lanes_reproduce_single_drops(name, variant):
    base = decel.presets[name]
    ps = [base.replace(k=float(k)) for k in (600.0, 1400.0, 2600.0)]
    singles = [decel.simulate(p, t_end=0.3, variant=variant) for p in ps]
    s = sweep(base, over={"k": [600.0, 1400.0, 2600.0]}, t_end=0.3, variant=variant,
              workers=1)
    for i, r in enumerate(singles):
        assert s.status[i] == "success"
        assert s.nsteps[i] == r.nsteps  # the same steps, lane by lane
        assert s.peak_container_acceleration[i] == pytest.approx(
            r.peak_container_acceleration, rel=SAME)
        assert s.peak_payload_acceleration[i] == pytest.approx(
            r.peak_payload_acceleration, rel=SAME)
        if r.synchronism is None:
            assert not s.synchronism_complete[i]
        else:
            assert s.synchronism[i] == pytest.approx(r.synchronism, rel=1e-8, abs=1e-12)
        assert s.energy["final"][i] == pytest.approx(r.energy["total"][-1], rel=1e-9, abs=1e-9)
        assert s.energy["dissipated"][i] == pytest.approx(r.energy["dissipated"][-1],
                                                          rel=1e-9, abs=1e-9)
        # the closure is a small difference of large energies: compare on the energy scale
        assert s.energy["closure"][i] == pytest.approx(
            np.max(np.abs(r.energy["residual"])), abs=1e-9 * r.energy["total"][0])


def test_two_dimensional_grid_order_and_params_at():
    base = decel.presets["energy-balance"]
    s = sweep(base, over={"k": [800.0, 1600.0], "V0": [3.0, 5.0, 7.0]}, t_end=0.05,
              workers=1)
    assert s.shape == (2, 3)
    for i, k in enumerate([800.0, 1600.0]):
        for j, V0 in enumerate([3.0, 5.0, 7.0]):
            p = s.params_at(i, j)
            assert (p.k, p.V0) == (k, V0)
            r = decel.simulate(p, t_end=0.05)
            assert s.peak_payload_acceleration[i, j] == pytest.approx(
                r.peak_payload_acceleration, rel=SAME)
    # a faster drop hits harder
    assert np.all(np.diff(s.peak_container_acceleration, axis=1) > 0)


def test_two_workers_equal_one():
    base = decel.presets["contour-eps6000-H1-damped"]
    ks = np.linspace(400.0, 4000.0, 70)
    one = sweep(base, over={"k": ks}, t_end=0.1, workers=1)
    two = sweep(base, over={"k": ks}, t_end=0.1, workers=2)
    # same lanes, other neighbours: only NumPy's SIMD rounding of powers may differ
    assert np.array_equal(one.nsteps, two.nsteps)
    for key in ("peak_container_acceleration", "peak_payload_acceleration", "synchronism"):
        assert np.allclose(getattr(one, key), getattr(two, key), rtol=1e-9, atol=1e-12,
                           equal_nan=True), key


def test_series_at_t_eval_follow_the_motion():
    base = decel.presets["energy-balance"]
    te = np.linspace(0.0, 0.1, 41)
    s = sweep(base, over={"k": [1200.0]}, t_end=0.1, t_eval=te, workers=1)
    ref = decel.simulate(base, t_end=0.1, rtol=1e-11, max_step=2e-5)
    Z = np.interp(te, ref.t, ref.Z)
    z = np.interp(te, ref.t, ref.z)
    assert np.allclose(s.series["Z"][0], Z, atol=1e-6 * base.L0 + 1e-9)
    assert np.allclose(s.series["z"][0], z, atol=1e-6 * base.l1 + 1e-9)
    # the acceleration series agrees with the reference away from events (jumps)
    acc = np.interp(te, ref.t, ref.payload_acceleration)
    assert np.median(np.abs(s.series["payload_acceleration"][0] - acc)) < 1e-3 * np.max(
        np.abs(acc))


def test_failed_lanes_are_marked_not_raised():
    base = decel.presets["pingpong-4kg-H1"]
    s = sweep(base, over={"K": [0.0, 5e5]}, t_end=0.1, workers=1)
    assert "deflection reached L0" in s.status[0]
    assert np.isnan(s.peak_container_acceleration[0])
    assert s.status[1] == "success" and np.isfinite(s.peak_container_acceleration[1])


def test_sweep_validation_messages():
    base = decel.presets["energy-balance"]
    with pytest.raises(ValueError, match="not a numeric DropParams field; known: M, m, k"):
        sweep(base, over={"kk": [1.0]}, t_end=0.1)
    with pytest.raises(ValueError, match=r"k \[N/m\] = -1.0: must be > 0"):
        sweep(base, over={"k": [100.0, -1.0]}, t_end=0.1)
    with pytest.raises(ValueError, match="non-empty mapping"):
        sweep(base, over={}, t_end=0.1)
    with pytest.raises(ValueError, match=r"over\['k'\] \[N/m\]: no values"):
        sweep(base, over={"k": []}, t_end=0.1)
    with pytest.raises(ValueError, match=r"t_end \[s\] = 0.0: must be > 0"):
        sweep(base, over={"k": [1.0]}, t_end=0.0)
    with pytest.raises(ValueError, match=r"t_eval \[s\]: must be finite values in \[0, t_end"):
        sweep(base, over={"k": [1.0]}, t_end=0.1, t_eval=[0.0, 0.2])
    with pytest.raises(ValueError, match="variant = 'exact': unknown"):
        sweep(base, over={"k": [1.0]}, t_end=0.1, variant="exact")
    with pytest.raises(ValueError, match="must be a decel.DropParams"):
        sweep({"k": 1.0}, over={"k": [1.0]}, t_end=0.1)


def test_run_lanes_counts_match_scalar_for_a_stuck_container():
    # Coulomb stick and release in the batch: the damped contour preset sticks the container
    p = decel.presets["contour-eps6000-H1-damped"]
    r = decel.simulate(p, t_end=0.3)
    assert any(e.kind == "Z-release" for e in r.events)
    out = run_lanes(LaneParams.stack([p]), np.array([r.z[0]]), t_end=0.3,
                    variant="consistent", rtol=1e-8, atol_rel=1e-8)
    assert out["nevents"][0] == len(r.events)
    assert out["nsteps"][0] == r.nsteps
