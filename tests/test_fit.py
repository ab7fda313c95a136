"""decel.fit: measured traces (arrays and CSV files), the sensor model, and calibration.

Recovery is tested where the model is smooth in its parameters (viscous damping only); with
Coulomb friction the cost has kinks where a body starts or stops sticking, and the test
there is the identifiability the chapter reports (contact damping and friction cannot be
told apart from a trace)."""

from __future__ import annotations

import hashlib
import math

import numpy as np
import pytest

import decel
from decel.constants import G
from decel.fit import Trace, calibrate, model_channels, posterior, read_trace, synthetic_trace
from decel.model.params import DropParams

CONCRETE = decel.presets["concrete-2m"].replace(payload_height=0.05)
SMOOTH = CONCRETE.replace(Delta=0.0, delta=0.0)  # viscous damping only


def _pulse(n=400, dt=1e-4):
    t = np.arange(n) * dt
    return t, -G + 300.0 * np.exp(-((t - 0.01) / 0.002) ** 2)


# --- Trace -----------------------------------------------------------------------------
def test_trace_checks_name_the_array_and_sample():
    t, a = _pulse()
    tr = Trace(t, container=a)
    assert tr.channels == ("container",) and tr.rate == pytest.approx(1e4)
    # a smooth pulse has no sharp start: the impact is where it departs by 1 % of its peak
    assert 0.004 < tr.impact_time() < 0.008
    with pytest.raises(ValueError, match=r"t \[s\] = .* at sample 5: not after"):
        Trace(np.r_[t[:5], t[4], t[6:]], container=a)
    bad = a.copy()
    bad[7] = np.nan
    with pytest.raises(ValueError, match=r"container \[m/s\^2\] = nan at sample 7"):
        Trace(t, container=bad)
    with pytest.raises(ValueError, match="payload .* 399 samples, t has 400"):
        Trace(t, container=a, payload=a[:-1])
    with pytest.raises(ValueError, match="at least one acceleration channel"):
        Trace(t)
    with pytest.raises(ValueError, match="at least 20"):
        Trace(t[:5], container=a[:5])
    with pytest.raises(ValueError, match="holds no impact"):
        Trace(t, container=np.full_like(t, -G))
    clipped = np.minimum(a, 200.0)
    with pytest.raises(ValueError, match="container: clipped at 200"):
        Trace(t, container=clipped)
    with pytest.raises(ValueError, match="impact_time|channel = 'payload'"):
        tr.impact_time("payload")


def _write(path, header, rows):
    path.write_text("\n".join([",".join(header)] + [",".join(r) for r in rows]) + "\n")
    return path


def test_read_trace_units_and_file_untouched(tmp_path):
    t, a = _pulse()
    rows = [(f"{1e3 * ti:.3f}", f"{ai / G:.6f}", f"{ai:.6f}") for ti, ai in zip(t, a)]
    p = _write(tmp_path / "drop.csv", ["t [ms]", "container [g]", "payload (m/s^2)"], rows)
    before = hashlib.sha256(p.read_bytes()).hexdigest()
    tr = read_trace(p, convention="kinematic")
    assert hashlib.sha256(p.read_bytes()).hexdigest() == before  # only read
    np.testing.assert_allclose(tr.t, t, atol=1e-9)
    np.testing.assert_allclose(tr.container, a, rtol=1e-5, atol=1e-5)
    np.testing.assert_allclose(tr.payload, a, rtol=1e-5, atol=1e-5)
    # no unit in the header: the argument gives it, and a conflict is an error
    q = _write(tmp_path / "bare.csv", ["time", "container"],
               [(f"{ti:.6f}", f"{ai / G:.6f}") for ti, ai in zip(t, a)])
    np.testing.assert_allclose(read_trace(q, convention="kinematic", unit="g").container, a,
                               rtol=1e-5, atol=1e-5)
    with pytest.raises(ValueError, match="no unit; state it in the header"):
        read_trace(q, convention="kinematic")
    with pytest.raises(ValueError, match="the header says 'g', unit = 'm/s\\^2'"):
        read_trace(p, convention="kinematic", unit="m/s^2")
    with pytest.raises(ValueError, match="unit = 'furlong'"):
        read_trace(p, convention="kinematic", unit="furlong")


@pytest.mark.parametrize("edit, message", [
    (lambda h, r: (["x", *h[1:]], r), "no time column"),
    (lambda h, r: (h[:1] + ["velocity [g]"], [x[:2] for x in r]), "no acceleration column"),
    (lambda h, r: (h[:1] + ["container [lb]"], [x[:2] for x in r]), "unit 'lb' unknown"),
    (lambda h, r: (h, r[:10] + [(r[10][0], "abc", r[10][2])] + r[11:]), "row 12, column "
     "'container \\[g\\]': 'abc' is not a number"),
    (lambda h, r: (h, r[:10] + [(r[10][0], "nan", r[10][2])] + r[11:]), "row 12.*not finite"),
    (lambda h, r: (h, r[:10] + [(r[8][0], *r[10][1:])] + r[11:]), "row 12.*does not increase"),
])
def test_read_trace_names_row_and_column(tmp_path, edit, message):
    t, a = _pulse()
    header = ["t [s]", "container [g]", "payload [g]"]
    rows = [(f"{ti:.6f}", f"{ai / G:.6f}", f"{ai / G:.6f}") for ti, ai in zip(t, a)]
    h, r = edit(header, rows)
    with pytest.raises(ValueError, match=message):
        read_trace(_write(tmp_path / "bad.csv", h, r), convention="kinematic")


def test_read_trace_missing_file_and_clipping(tmp_path):
    with pytest.raises(ValueError, match="cannot be read"):
        read_trace(tmp_path / "none.csv", convention="kinematic")
    t, a = _pulse()
    a = np.minimum(a, 150.0)
    rows = [(f"{ti:.6f}", f"{ai:.6f}") for ti, ai in zip(t, a)]
    with pytest.raises(ValueError, match=r"clipped at 150 m/s\^2 \(\d+ equal samples from row "):
        read_trace(_write(tmp_path / "clip.csv", ["t", "container [m/s^2]"], rows),
                   convention="kinematic")


# --- the sensor model ------------------------------------------------------------------
def test_model_is_free_fall_before_the_impact_and_shifts_with_it():
    t = np.linspace(-0.004, 0.03, 341)
    a = model_channels(CONCRETE, t, t0=0.0)
    assert np.all(a["container"][t < 0] == -G) and np.all(a["payload"][t < 0] == -G)
    # a later impact is the same record later (to the fine grid's resolution)
    dt = 2e-3
    later = model_channels(CONCRETE, t + dt, t0=dt)
    away = np.abs(t) > 1e-5  # the impact itself is a step (A V0): rounding decides its side
    np.testing.assert_allclose(later["container"][away], a["container"][away],
                               atol=1e-6 * 1e3 * G)
    # a low-pass at rest on -g stays there, and smooths the peak
    lp = model_channels(CONCRETE, t, cutoff=500.0)
    assert np.allclose(lp["container"][t < 0], -G)
    assert lp["container"].max() < a["container"].max()


def test_synthetic_trace_has_the_stated_noise_and_is_reproducible():
    tr = synthetic_trace(CONCRETE, t_end=0.02, noise=3.0, t_before=0.02, seed=4)
    again = synthetic_trace(CONCRETE, t_end=0.02, noise=3.0, t_before=0.02, seed=4)
    np.testing.assert_array_equal(tr.container, again.container)
    before = tr.t < -1e-3
    assert np.std(tr.container[before] + G) == pytest.approx(3.0, rel=0.2)
    assert tr.rate == pytest.approx(1e4)


# --- calibration -----------------------------------------------------------------------
@pytest.fixture(scope="module")
def smooth_fit():
    tr = synthetic_trace(SMOOTH, t_end=0.1, seed=2)
    start = SMOOTH.replace(K=45000.0, A=7.0, alpha=7.0)
    return tr, calibrate(tr, start, fit=["K", "A", "alpha"], cutoff=2000.0, starts=16,
                         refine=2)


def test_calibration_recovers_known_parameters_within_their_errors(smooth_fit):
    tr, cal = smooth_fit
    for name in cal.fit:
        assert abs(cal.estimates[name] - getattr(SMOOTH, name)) < 3.0 * cal.stderr[name], name
        assert 0.0 < cal.relative_stderr()[name] < 0.1
    assert cal.params.K == cal.estimates["K"] and cal.params.M == SMOOTH.M
    c = cal.correlation
    assert c.shape == (3, 3) and np.allclose(c, c.T) and np.allclose(np.diag(c), 1.0)
    # the residuals are the noise: their spread is the synthetic 0.5 g
    for ch, r in cal.residuals.items():
        assert np.std(r) == pytest.approx(0.5 * G, rel=0.15), ch
    assert abs(cal.t0) < 1.0 / tr.rate


def test_contact_damping_and_friction_cannot_be_told_apart():
    tr = synthetic_trace(CONCRETE, t_end=0.05, seed=1)
    cal = calibrate(tr, CONCRETE.replace(A=7.0, Delta=35.0), fit=["A", "Delta"],
                    cutoff=2000.0, starts=8, refine=1)
    assert cal.correlation[0, 1] < -0.9  # more of one is made up by less of the other


def test_calibrate_rejects_bad_problems():
    tr = synthetic_trace(CONCRETE, t_end=0.02, seed=0)
    with pytest.raises(ValueError, match="'Q' is not a numeric DropParams field"):
        calibrate(tr, CONCRETE, fit=["Q"])
    with pytest.raises(ValueError, match="a field is named twice"):
        calibrate(tr, CONCRETE, fit=["A", "A"])
    with pytest.raises(ValueError, match=r"bounds\['B'\] \[kg/m\]: needed, the start value is 0"):
        calibrate(tr, CONCRETE, fit=["B"])
    with pytest.raises(ValueError, match=r"params.A \[N s/m\] = 4.98: outside its bounds"):
        calibrate(tr, CONCRETE, fit=["A"], bounds={"A": (10.0, 20.0)})
    with pytest.raises(ValueError, match="must satisfy 0 <= lo < hi"):
        calibrate(tr, CONCRETE, fit=["A"], bounds={"A": (5.0, 1.0)})
    with pytest.raises(ValueError, match="not among the fitted fields"):
        calibrate(tr, CONCRETE, fit=["A"], bounds={"K": (1.0, 2.0)})
    with pytest.raises(ValueError, match="traces: must be a Trace or a non-empty sequence"):
        calibrate({}, CONCRETE, fit=["A"])
    with pytest.raises(ValueError, match="fit = 'A'"):
        calibrate(tr, CONCRETE, fit="A")


def test_posterior_samples_stay_in_the_bounds_and_around_the_fit(smooth_fit):
    tr, cal = smooth_fit
    post = posterior(tr, cal, walkers=6, steps=30, burn=10, seed=1, cutoff=2000.0)
    assert post.samples.shape == (6 * 20, 3) and 0.0 < post.acceptance <= 1.0
    lo, hi = post.interval("alpha", 0.9)
    assert lo < hi and SMOOTH.alpha / 10 <= lo and hi <= 10 * SMOOTH.alpha
    assert lo - 5 * cal.stderr["alpha"] < cal.estimates["alpha"] < hi + 5 * cal.stderr["alpha"]
    with pytest.raises(ValueError, match="walkers = 4: need at least 2 x 3"):
        posterior(tr, cal, walkers=4)


# --- conventions, files and honest fits (issue 21, items 3 and 4) ------------------------
def _rows(t, a, scale=1.0, offset=0.0):
    return [(f"{ti:.6f}", f"{(ai + offset) / scale:.6f}") for ti, ai in zip(t, a)]


def test_read_trace_takes_the_convention_and_refuses_to_guess(tmp_path):
    t, a = _pulse()
    kin = _write(tmp_path / "kin.csv", ["t", "container [g]"], _rows(t, a, G))
    acc = _write(tmp_path / "acc.csv", ["t", "container [g]"], _rows(t, a, G, offset=G))
    with pytest.raises(ValueError, match="convention: how do the acceleration columns"):
        read_trace(kin)
    with pytest.raises(ValueError, match="convention = 'proper': unknown"):
        read_trace(kin, convention="proper")
    one = read_trace(kin, convention="kinematic")
    two = read_trace(acc, convention="accelerometer")  # +1 g at rest, 0 in free fall
    np.testing.assert_allclose(two.container, one.container, atol=1e-5 * G)
    # an accelerometer's file read as kinematic: its free fall reads 0 g, and the impact
    # search says so instead of placing the impact anywhere
    wrong = read_trace(acc, convention="kinematic")
    with pytest.raises(ValueError, match=r"read \+0.000 g, not the -1 g.*accelerometer"):
        wrong.impact()


@pytest.mark.parametrize("header, factor", [
    ("container [G]", G), ("container [m/s\u00b2]", 1.0), ("container [ft/s^2]", 0.3048),
    ("container (ft/s2)", 0.3048)])
def test_read_trace_reads_every_stated_unit(tmp_path, header, factor):
    t, a = _pulse()
    p = _write(tmp_path / "u.csv", ["t", header], _rows(t, a, factor))
    np.testing.assert_allclose(read_trace(p, convention="kinematic").container, a,
                               rtol=1e-5, atol=1e-5 * G)


def test_read_trace_heights_encodings_and_bad_files(tmp_path):
    t, a = _pulse()
    rows = [(f"{ti:.6f}", f"{ai / G:.6f}", f"{1000.0 * (0.15 - ti):.3f}") for ti, ai in zip(t, a)]
    text = "\n".join([",".join(["t", "container [g]", "height [mm]"])]
                     + [",".join(r) for r in rows]) + "\n"
    for name, data in (("bom.csv", b"\xef\xbb\xbf" + text.encode()),
                       ("utf16.csv", text.encode("utf-16")),
                       ("latin1.csv", text.replace("height", "height").encode("latin-1"))):
        p = tmp_path / name
        p.write_bytes(data)
        tr = read_trace(p, convention="kinematic")
        np.testing.assert_allclose(tr.height, 0.15 - t, atol=1e-6)  # mm read as mm
    latin = tmp_path / "note.csv"  # a Latin-1 byte in a column decel does not read
    latin.write_bytes(text.replace("height [mm]", "height [mm],note").replace(
        "\n", ",\xe9\n").encode("latin-1"))
    assert read_trace(latin, convention="kinematic").height is not None
    twice = _write(tmp_path / "twice.csv", ["t", "container [g]", "container [g]"],
                   [(r[0], r[1], r[1]) for r in rows])
    with pytest.raises(ValueError, match="twice.csv: column 'container' appears twice"):
        read_trace(twice, convention="kinematic")
    big = tmp_path / "big.csv"
    big.write_text("t,container [g]\n0," + "1" * 200_000 + "\n")
    with pytest.raises(ValueError, match="big.csv"):
        read_trace(big, convention="kinematic")
    import os
    fifo = tmp_path / "pipe.csv"
    os.mkfifo(fifo)
    with pytest.raises(ValueError, match="not a regular file"):
        read_trace(fifo, convention="kinematic")
    with pytest.raises(ValueError, match="not a regular file"):
        read_trace(tmp_path, convention="kinematic")


def test_the_impact_is_found_from_the_free_fall_and_said_how():
    tr = synthetic_trace(CONCRETE, t_end=0.02, noise=0.0015 * G, t_before=0.02, t0=0.003,
                         seed=5)
    imp = tr.impact()
    assert abs(imp.time - 0.003) <= 3.0 / tr.rate
    # the noise comes from the free fall, not from the rising edge
    assert imp.noise == pytest.approx(0.0015 * G, rel=0.3)
    assert imp.level == pytest.approx(-G, abs=0.01 * G) and "free fall" in imp.how
    assert "10000 Hz" in tr.sampling() and "even steps" in tr.sampling()
    late = synthetic_trace(CONCRETE, t_end=0.02, t_before=0.0, seed=5)  # starts at impact
    with pytest.raises(ValueError, match="must start before the impact"):
        late.impact()
    with pytest.raises(ValueError, match="must start before the impact"):
        calibrate(late, CONCRETE, fit=["K"])
    uneven = Trace(np.cumsum(np.r_[0.0, np.full(199, 1e-4)]) * np.r_[1.0, np.ones(199)]
                   + np.r_[np.zeros(100), np.full(100, 3e-5)], container=_pulse(200)[1])
    assert uneven.uneven > 0.2 and "uneven steps" in uneven.sampling()


def test_the_sensor_model_rejects_a_nan_impact_and_a_cutoff_above_nyquist():
    t = np.linspace(-0.004, 0.03, 341)
    with pytest.raises(ValueError, match=r"t0 \[s\] = nan"):
        model_channels(CONCRETE, t, t0=float("nan"))
    tr = synthetic_trace(CONCRETE, t_end=0.02, seed=0)
    with pytest.raises(ValueError, match=r"cutoff \[Hz\] = 6000.0: at or above the Nyquist "
                       "frequency 5000 Hz of the trace"):
        calibrate(tr, CONCRETE, fit=["K"], cutoff=6000.0)


def test_an_estimate_pinned_at_a_bound_is_not_a_success():
    tr = synthetic_trace(SMOOTH, t_end=0.05, seed=2)
    cal = calibrate(tr, SMOOTH.replace(A=20.0), fit=["A"], bounds={"A": (10.0, 40.0)},
                    cutoff=2000.0, starts=4, refine=1)
    assert cal.at_bound == ("A",) and not cal.success
    assert "A = 10 [N s/m] at its lower bound" in cal.message  # the truth is 4.98


def test_a_start_that_fails_to_run_is_infeasible_not_fatal():
    tr = synthetic_trace(SMOOTH, t_end=0.03, seed=3)
    # below K ~ 1e3 N/m the shell bottoms out: those Sobol points fail to run
    cal = calibrate(tr, SMOOTH.replace(K=45000.0), fit=["K"], bounds={"K": (10.0, 2e5)},
                    cutoff=2000.0, starts=16, refine=1)
    assert cal.failed_starts > 0
    assert cal.success and abs(cal.estimates["K"] - SMOOTH.K) < 3.0 * cal.stderr["K"]


def test_correlated_residuals_widen_the_error_bars():
    white = synthetic_trace(SMOOTH, t_end=0.05, t_before=0.02, seed=6)
    cal_w = calibrate(white, SMOOTH.replace(K=50000.0), fit=["K"], cutoff=2000.0, starts=4,
                      refine=1)
    assert max(cal_w.autocorrelation.values()) < 0.2 and cal_w.stderr_inflation < 1.3
    # the same noise passed through a low-pass: neighbouring samples share their error
    from scipy.signal import butter, sosfiltfilt
    sos = butter(2, 500.0, fs=white.rate, output="sos")
    clean = model_channels(SMOOTH, white.t, cutoff=2000.0)
    rng = np.random.default_rng(6)
    red = {}
    for c in clean:
        e = sosfiltfilt(sos, rng.standard_normal(white.t.size))
        red[c] = clean[c] + 0.5 * G * e / np.std(e)  # 0.5 g of red noise
    cal_r = calibrate(Trace(white.t, **red), SMOOTH.replace(K=50000.0), fit=["K"],
                      cutoff=2000.0, starts=4, refine=1)
    assert min(cal_r.autocorrelation.values()) > 0.8 and cal_r.stderr_inflation > 3.0


def test_the_posterior_fits_the_noise_scale(smooth_fit):
    """The posterior marginalises each channel's noise: a calibration that assumed ten
    times the noise gives the same posterior."""
    from dataclasses import replace as dc_replace
    tr, cal = smooth_fit
    loud = dc_replace(cal, noise={c: 10.0 * n for c, n in cal.noise.items()})
    a = posterior(tr, cal, walkers=6, steps=40, burn=15, seed=2, cutoff=2000.0)
    b = posterior(tr, loud, walkers=6, steps=40, burn=15, seed=2, cutoff=2000.0)
    wa = np.subtract(*a.interval("K", 0.9)[::-1])
    wb = np.subtract(*b.interval("K", 0.9)[::-1])
    assert wb == pytest.approx(wa, rel=0.5)


# --- several traces, and prediction (issue 21, items 5 and 6) ----------------------------
def _two_body_trace(*, H, M, m, k, K, A, alpha, L0, seed, rate=10_000.0, t_end=0.06,
                    t_before=0.005, noise=0.5 * G):
    """A drop written apart from decel: container on a linear, damped ground that only
    pushes (max(K e + A e', 0)), payload on one linear spring and damper, integrated by
    scipy; white noise on both accelerometers (kinematic), impact at t = 0."""
    from scipy.integrate import solve_ivp

    V0 = math.sqrt(2.0 * G * H)

    def accel(y):
        X, Xd, x, xd = y  # container height, its speed; payload height, its speed
        e, ed = L0 - X, -Xd
        ground = max(K * e + A * ed, 0.0) if e > 0.0 else 0.0
        spring = -k * (x - X) - alpha * (xd - Xd)  # on the payload
        return (ground - spring) / M - G, spring / m - G

    def rhs(t, y):
        a, b = accel(y)
        return [y[1], a, y[3], b]

    y0 = [L0, -V0, L0 - m * G / k, -V0]
    t = np.arange(int(round(t_end * rate)) + 1) / rate
    sol = solve_ivp(rhs, (0.0, t_end), y0, t_eval=t, rtol=1e-10, atol=1e-12, max_step=1e-5)
    acc = np.array([accel(y) for y in sol.y.T])
    rng = np.random.default_rng(seed)
    tb = -np.arange(int(round(t_before * rate)), 0, -1) / rate
    full_t = np.concatenate([tb, t])
    chans = {}
    for j, name in enumerate(("container", "payload")):
        a = np.concatenate([np.full(tb.size, -G), acc[:, j]])
        chans[name] = a + noise * rng.standard_normal(a.size)
    return Trace(full_t, **chans)


def test_joint_fit_of_two_trials_shares_the_fields_and_fits_each_impact():
    true = dict(M=2.0, m=0.52, k=7800.0, K=60_000.0, A=40.0, alpha=3.0, L0=0.12)
    base = DropParams(M=true["M"], m=true["m"], k=7800.0, suspension="linear", L0=0.12, a=0.0,
                      K=45_000.0, A=30.0, Delta=0.0, delta=0.0, alpha=3.0,
                      payload_height=0.02, h_wall=1e-3)
    traces = [_two_body_trace(H=1.0, seed=s, **true) for s in (1, 2)]
    drops = [base.replace(V0=math.sqrt(2.0 * G * 1.0))] * 2
    j = calibrate(traces, drops, fit=["K", "A"], starts=8)
    assert j.success and len(j.t0) == 2 and j.names == ("K", "A")
    for name in ("K", "A"):
        assert abs(j.estimates[name] - true[name]) < 4.0 * j.stderr[name], name
    # per-trace fields: each trial's own impact speed, shared contact
    jp = calibrate(traces, drops, fit=["K"], per_trace=["V0"], starts=8)
    assert jp.names == ("K", "V0[0]", "V0[1]")
    for est in jp.per_trace_estimates:
        assert est["V0"] == pytest.approx(math.sqrt(2.0 * G), rel=0.02)
    # a tie: the damping follows the stiffness
    jt = calibrate(traces, drops, fit=["K"], tied={"A": ("K", 40.0 / 60_000.0)}, starts=4)
    assert jt.params[0].A == pytest.approx(jt.estimates["K"] * 40.0 / 60_000.0)
    with pytest.raises(ValueError, match="is not a fitted field"):
        calibrate(traces, drops, fit=["K"], tied={"A": ("alpha", 2.0)})
    with pytest.raises(ValueError, match="one per trace"):
        calibrate(traces, drops[:1] * 3, fit=["K"], per_trace=["V0"])


def test_calibrated_at_one_height_the_other_heights_are_predicted():
    """Done when of issue 21: calibrated on traces of one height made by a model written
    apart from decel (fixed seeds), the peaks at other heights fall within their intervals."""
    from decel.fit import holdout

    true = dict(M=2.0, m=0.52, k=7800.0, K=60_000.0, A=40.0, alpha=3.0, L0=0.12)
    base = DropParams(M=true["M"], m=true["m"], k=7800.0, suspension="linear", L0=0.12, a=0.0,
                      K=45_000.0, A=30.0, Delta=0.0, delta=0.0, alpha=2.0,
                      payload_height=0.02, h_wall=1e-3)
    heights = (1.0, 1.0, 0.5, 2.0)
    traces = [_two_body_trace(H=H, seed=10 + i, **true) for i, H in enumerate(heights)]
    drops = [base.replace(V0=math.sqrt(2.0 * G * H)) for H in heights]
    h = holdout(traces, drops, train=[0, 1], fit=["K", "A", "alpha"], level=0.95, starts=8)
    assert h.calibration.success
    assert h.inside.all(), (h.measured_g, h.recorded_interval)
    # and the model's own peaks of those drops are close to what was measured
    np.testing.assert_allclose(h.prediction.peak_g, h.measured_g, rtol=0.05)
