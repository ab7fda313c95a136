"""The compiled engine's layouts, its readable path, and decel.sweep on it, drop by drop.

The drop's numerics exist once (decel.model.equations, .events, .energy, .synchrony,
decel.solvers.stepper, .peaks, .kernel). Run with NUMBA_DISABLE_JIT=1 the same source is plain
Python: it must take the same steps and agree on every preset to 1e-9 (events, peaks,
budget). A sweep must reproduce each of its drops run alone.
"""

import json
import math
import os
import subprocess
import sys
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

import numpy as np
import pytest

import decel
from decel.model.layout import (
    GROUND_LAWS,
    N_OUT,
    N_STATE,
    NUMERIC_FIELDS,
    PARAM_DTYPE,
    Out,
    State,
    param_record,
)
from decel.solvers.settings import EventKind, Status
from decel.solvers.sweeps import sweep

PRESETS = ["energy-balance", "concrete-2m", "contour-eps6000-H10-damped", "empty-concrete"]
SAME = 1e-9  # agreement asked of JIT off and on, and of sweep against simulate [-]


def test_parameter_record_is_derived_from_dropparams():
    from dataclasses import fields

    from decel.model.params import UNITS
    names = [f.name for f in fields(decel.DropParams) if f.name in UNITS]
    assert list(NUMERIC_FIELDS) == names
    assert list(PARAM_DTYPE.names[:len(names)]) == names
    p = decel.presets["concrete-2m"].replace(payload_height=0.11)
    rec = param_record(p)
    for name in names:
        assert rec[name] == getattr(p, name), name
    assert rec.clearance == p.clearance and bool(rec.payload) is True
    assert GROUND_LAWS[rec.ground_law] == "shell" and rec.table_n == 0
    with pytest.raises(ValueError, match="ground_table"):
        p.replace(ground_table=((0.0, 0.0), (0.01, 5.0)))  # a table needs ground_law="table"


def test_event_codes_follow_the_event_table():
    from decel.model.events import EVENT_KINDS
    assert [k.label for k in EventKind] == list(EVENT_KINDS)
    assert all(Status(c).message for c in range(len(Status)))


def test_state_layout_names_every_entry():
    from decel.model.energy import DISSIPATION_INDEX
    assert [s.value for s in State] == list(range(N_STATE))
    assert DISSIPATION_INDEX["wall_damping"] == State.D_wall
    assert DISSIPATION_INDEX["release"] == State.D_release
    assert len(Out) == N_OUT and [o.value for o in Out] == list(range(N_OUT))


ALL_PRESETS = sorted(decel.presets)

_JIT_OFF = """
import json, math, sys
import decel
out = {}
for name in sys.argv[1:]:
    for variant in ("consistent", "paper"):
        try:
            r = decel.simulate(decel.presets[name], t_end=0.3, variant=variant)
        except decel.SolverError as exc:
            out[name + "/" + variant] = str(exc)
            continue
        out[name + "/" + variant] = dict(
            nfev=r.nfev, nsteps=r.nsteps, n=int(r.t.size), events=[e.kind for e in r.events],
            times=[e.t for e in r.events], peaks=[r.peak_container_acceleration,
                                                  r.peak_payload_acceleration],
            final=[float(r.energy["total"][-1]), float(r.energy["dissipated"][-1])],
            closure=float(abs(r.energy["residual"]).max()), e0=float(r.energy["total"][0]),
            sync=r.synchronism)
print(json.dumps(out))
"""


@pytest.mark.slow
def test_jit_off_runs_the_same_engine():
    """The readable path is the compiled engine's own source run as plain Python
    (``NUMBA_DISABLE_JIT=1``): on every preset and both variants it takes the same steps and
    reports the same events, peaks and budget (to 1e-9; where a drop is that sensitive, the
    last bits of libm's and LLVM's ``pow`` may differ)."""
    env = dict(os.environ, NUMBA_DISABLE_JIT="1")
    proc = subprocess.run([sys.executable, "-c", _JIT_OFF, *ALL_PRESETS], env=env,
                          capture_output=True, text=True, timeout=900, check=True)
    plain = json.loads(proc.stdout)
    assert len(plain) == 2 * len(ALL_PRESETS)
    for key, b in plain.items():
        name, variant = key.split("/")
        try:
            a = decel.simulate(decel.presets[name], t_end=0.3, variant=variant)
        except decel.SolverError as exc:
            assert isinstance(b, str) and str(exc).split(":")[1] == b.split(":")[1], key
            assert float(str(exc).split()[2]) == pytest.approx(float(b.split()[2]), rel=SAME)
            continue
        assert not isinstance(b, str), (key, b)
        assert (a.nfev, a.nsteps, a.t.size) == (b["nfev"], b["nsteps"], b["n"]), key
        assert [e.kind for e in a.events] == b["events"], key
        np.testing.assert_allclose([e.t for e in a.events], b["times"], rtol=SAME, atol=0)
        np.testing.assert_allclose([a.peak_container_acceleration,
                                    a.peak_payload_acceleration], b["peaks"], rtol=SAME)
        np.testing.assert_allclose([a.energy["total"][-1], a.energy["dissipated"][-1]],
                                   b["final"], rtol=0, atol=SAME * b["e0"])
        assert abs(np.abs(a.energy["residual"]).max() - b["closure"]) <= SAME * b["e0"]
        assert (a.synchronism is None) == (b["sync"] is None)
        if b["sync"] is not None:
            assert a.synchronism == pytest.approx(b["sync"], rel=SAME, abs=1e-15)


@pytest.mark.parametrize("name", PRESETS)
@pytest.mark.parametrize("variant", ["consistent", "paper"])
def test_sweep_reproduces_single_drops(name, variant):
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
    # a faster drop hits harder (paper variant: no wall strike sets the peak)
    paper = sweep(base, over={"k": [800.0, 1600.0], "V0": [3.0, 5.0, 7.0]}, t_end=0.05,
                  variant="paper", workers=1)
    assert np.all(np.diff(paper.peak_container_acceleration, axis=1) > 0)


def _same_sweeps(one, two):
    assert np.array_equal(one.nsteps, two.nsteps)
    assert np.array_equal(one.status, two.status)
    for key in ("peak_container_acceleration", "peak_payload_acceleration", "synchronism"):
        assert np.array_equal(getattr(one, key), getattr(two, key), equal_nan=True), key
    assert np.array_equal(one.energy["closure"], two.energy["closure"], equal_nan=True)


def test_threads_and_executors_give_the_same_drops():
    base = decel.presets["contour-eps6000-H1-damped"]
    ks = np.linspace(400.0, 4000.0, 70)
    one = sweep(base, over={"k": ks}, t_end=0.1, workers=1)
    _same_sweeps(one, sweep(base, over={"k": ks}, t_end=0.1, workers=2))
    with ThreadPoolExecutor(2) as ex:
        _same_sweeps(one, sweep(base, over={"k": ks}, t_end=0.1, workers=4, executor=ex))


def test_a_dask_cluster_runs_the_same_sweep():
    distributed = pytest.importorskip("distributed")
    base = decel.presets["energy-balance"]
    points = [base.replace(k=k) for k in (700.0, 1500.0, 2900.0)]
    local = decel.sweep_points(points, t_end=0.05)
    with distributed.Client(processes=False, n_workers=1, threads_per_worker=2,
                            dashboard_address=None) as client:  # in-process, no sockets
        remote = decel.sweep_points(points, t_end=0.05, executor=client.get_executor())
    _same_sweeps(local, remote)


def test_executor_must_be_an_executor():
    with pytest.raises(ValueError, match="executor = 3: must be a concurrent.futures.Executor"):
        sweep(decel.presets["energy-balance"], over={"k": [1.0]}, t_end=0.1, executor=3)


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


def test_stuck_container_counts_match_a_single_drop():
    # Coulomb stick and release: the damped contour preset sticks the container
    p = decel.presets["contour-eps6000-H1-damped"]
    r = decel.simulate(p, t_end=0.3)
    assert any(e.kind == "Z-release" for e in r.events)
    s = decel.sweep_points([p], t_end=0.3)
    assert s.nsteps[0] == r.nsteps
    assert s.lowest_z[0] == pytest.approx(r.z.min(), rel=SAME)


def test_kernel_grows_its_buffers():
    p = decel.presets["energy-balance"]
    r = decel.simulate(p, t_end=0.3, max_step=1e-5)  # > 4096 samples
    assert r.t.size > 4 * 4096 and math.isfinite(r.peak_payload_acceleration)


_PEAK = """
import decel
p = decel.presets["energy-balance"]
print(repr(decel.simulate(p, t_end=0.3).peak_payload_acceleration))
"""


@pytest.mark.slow
def test_an_edit_of_the_model_reaches_the_cached_engine(tmp_path):
    """numba keys a cached function on its own source file; the drivers in kernel.py
    inline the model of equations.py and laws.py. The engine's cache is keyed on all its sources
    (decel._jit.ENGINE_STAMP), so an edit of the model alone is compiled in, not served stale
    from the cache: after the spring force is doubled in a copy of the package, its compiled
    run gives the drop its plain-Python run gives (``NUMBA_DISABLE_JIT=1``), not the old
    one."""
    import shutil

    pkg = Path(decel.__file__).resolve().parent
    shutil.copytree(pkg, tmp_path / "decel", ignore=shutil.ignore_patterns("__pycache__"))
    env = dict(os.environ, PYTHONPATH=str(tmp_path))
    env.pop("NUMBA_CACHE_DIR", None)

    def peak(**extra):
        proc = subprocess.run([sys.executable, "-c", _PEAK], env={**env, **extra}, cwd=tmp_path,
                              capture_output=True, text=True, timeout=600, check=True)
        return float(proc.stdout.strip().splitlines()[-1])

    p = decel.presets["energy-balance"]
    before = peak()
    assert before == pytest.approx(decel.simulate(p, t_end=0.3).peak_payload_acceleration,
                                   rel=1e-12)
    source = tmp_path / "decel" / "model" / "laws.py"  # the spring force's one source
    text = source.read_text()
    assert text.count("return -4.0 * par.k * z") == 1
    source.write_text(text.replace("return -4.0 * par.k * z", "return -8.0 * par.k * z"))
    after = peak()
    assert abs(after / before - 1.0) > 1e-4  # the edit shows
    assert after == pytest.approx(peak(NUMBA_DISABLE_JIT="1"), rel=1e-9)
