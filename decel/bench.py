"""Benchmark: ``python -m decel.bench`` (measures; asserts nothing).

Side by side in one run, for the energy-balance preset (H = 2 m, 0.3 s, rtol 1e-8):

1. :func:`decel.simulate` on the full nonlinear, event-driven model (both variants);
2. the reference: ``scipy.integrate.solve_ivp`` (RK45, same rtol and per-component atol) on a
   smooth, undamped *linear* two-mass chain ground-kc-M-ks-m over the same span, with kc the
   secant contact stiffness of the simulated drop (peak force / peak deflection) and ks the
   suspension's linear stiffness at the payload equilibrium, both masses starting at -V0;
3. accuracy: the energy-budget closure and the peak accelerations against a run at
   rtol 1e-12;
4. the contour figure's grid (the four panels of Fig. "diffgeomfluid342534", ``--k-values``
   stiffnesses each) with :func:`decel.sweep` against a Python loop of :func:`decel.simulate`
   over the same grid, and the largest relative difference of their peaks;
5. optionally (``--naive``) plain ``solve_ivp`` on the same model with ``sign()`` terms and
   no events, over a short span, to show why events are needed;
6. ``--design-fit``: a robust design search (at least 10,000 candidate drops, then the
   refinement and the checks by ``simulate``) and a 5-parameter calibration on a 0.3 s
   synthetic trace.

It prints wall times (best of repeats, the least disturbed by other load), right-hand-side
evaluation counts and the ratio ``simulate / reference`` (target <= 1).
"""

from __future__ import annotations

import argparse
import math
import os
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import nbformat
import numpy as np
import yaml
from nbclient import NotebookClient
from scipy.integrate import solve_ivp

from decel.analysis.ground import Ground
from decel.design import Problem, optimize
from decel.fit import calibrate, synthetic_trace
from decel.paper.presets import PRESETS
from decel.solvers.drop import simulate
from decel.solvers.naive import solve_with_sign
from decel.solvers.sweeps import sweep
from decel.springs import force_derivative
from decel.widgets import drop_explorer

_T_END = 0.3  # simulated span [s]
_RTOL = 1e-8  # relative tolerance of the benchmark [-]
_RTOL_REF = 1e-12  # tolerance of the accuracy reference [-]


def _best_time(fn, repeats: int) -> tuple[float, object]:
    """Smallest wall time [s] of ``repeats`` calls (the least disturbed by other load)."""
    times, out = [], None
    for _ in range(repeats):
        t0 = time.perf_counter()
        out = fn()
        times.append(time.perf_counter() - t0)
    return min(times), out


def linear_reference(p, kc: float, ks: float, t_end: float, rtol: float):
    """solve_ivp (RK45) on the undamped linear chain ground-kc-M-ks-m; returns the solution."""
    M, m = p.M, p.m

    def fun(t, y):
        x1, v1, x2, v2 = y
        return [v1, (-kc * x1 + ks * (x2 - x1)) / M, v2, -ks * (x2 - x1) / m]

    atol = [rtol * s for s in (p.L0, p.V0, p.L0, p.V0)]
    return solve_ivp(fun, (0.0, t_end), [0.0, -p.V0, 0.0, -p.V0], rtol=rtol, atol=atol)


def main(argv: list[str] | None = None) -> None:
    ap = argparse.ArgumentParser(prog="python -m decel.bench", description=__doc__.split("\n")[0])
    ap.add_argument("--preset", default="energy-balance")
    ap.add_argument("--repeats", type=int, default=7)
    ap.add_argument("--k-values", type=int, default=200, help="stiffnesses per contour panel")
    ap.add_argument("--skip-grid", action="store_true", help="skip the contour-grid comparison")
    ap.add_argument("--naive", type=float, default=0.0, metavar="SPAN",
                    help="also run plain solve_ivp with sign() terms over SPAN seconds")
    ap.add_argument("--cold", action="store_true",
                    help="also time the kernel's compilation with an empty cache (~2 min)")
    ap.add_argument("--widgets", action="store_true",
                    help="only time the drop explorer's updates (decel.widgets)")
    ap.add_argument("--design-fit", action="store_true",
                    help="only time a design search and a 5-parameter calibration")
    ap.add_argument("--part2-build", action="store_true",
                    help="also execute the book's part II notebooks afresh and time them")
    args = ap.parse_args(argv)
    if args.widgets:
        _widget_bench()
        return
    if args.design_fit:
        _design_fit_bench()
        return
    p = PRESETS[args.preset]
    print(f"preset {args.preset}: t_end = {_T_END} s, rtol = {_RTOL:g}")
    rows = []
    for variant in ("consistent", "paper"):
        t_sim, r = _best_time(
            lambda v=variant: simulate(p, t_end=_T_END, variant=v, rtol=_RTOL), args.repeats)
        print(f"simulate {variant}: {t_sim * 1e3:.2f} ms")
        ref = simulate(p, t_end=_T_END, variant=variant, rtol=_RTOL_REF)
        closure = float(np.max(np.abs(r.energy["residual"])) / r.energy["total"][0])
        dZ = abs(r.peak_container_acceleration / ref.peak_container_acceleration - 1.0)
        dz = abs(r.peak_payload_acceleration / ref.peak_payload_acceleration - 1.0)
        rows.append((variant, t_sim, r, closure, dZ, dz))
    r0 = rows[0][2]
    e = p.L0 - r0.Z
    contact = e > 0.0
    kc = float(np.max(r0.contact_force[contact]) / np.max(e[contact]))
    ks = float(-force_derivative(r0.z[0], k=p.k, l0=p.l0, l1=p.l1)) if p.payload else 0.0
    t_ref, sol = _best_time(lambda: linear_reference(p, kc, ks, _T_END, _RTOL), args.repeats)
    f_c = math.sqrt(kc / p.M) / (2 * math.pi)
    print(f"reference: linear chain kc = {kc:.4g} N/m ({f_c:.1f} Hz on M), ks = {ks:.4g} N/m")
    print(f"  solve_ivp RK45: {t_ref * 1e3:8.2f} ms  nfev = {sol.nfev:6d}  "
          f"steps = {sol.t.size - 1}")
    for variant, t_sim, r, closure, dZ, dz in rows:
        print(f"simulate {variant:10s}: {t_sim * 1e3:8.2f} ms  nfev = {r.nfev:6d}  "
              f"steps = {r.nsteps:5d}  events = {len(r.events):3d}  "
              f"ratio = {t_sim / t_ref:5.2f}")
        print(f"  energy closure max|residual|/E0 = {closure:.2e}; peak |Z''| and |Z''+z''| vs "
              f"rtol {_RTOL_REF:g}: {dZ:.1e}, {dz:.1e} relative")
    if not args.skip_grid:
        _grid_bench(args.k_values)
    if args.cold:
        _cold_compile()
    if args.part2_build:
        _part2_build_bench()
    if args.naive > 0.0:
        t0 = time.perf_counter()
        s = solve_with_sign(p, t_span=args.naive)
        el = time.perf_counter() - t0
        print(f"naive solve_ivp with sign() over {args.naive} s: {el:.2f} s, nfev = {s.nfev}, "
              f"status = {s.status}")


def _grid_bench(n_k: int) -> None:
    """200 k values on three presets against a loop of single drops; a design grid."""
    ks = np.linspace(300.0, 5000.0, n_k)
    for name in ("concrete-2m", "energy-balance", "contour-eps6000-H1-damped"):
        base = PRESETS[name]
        t_sweep, s = _best_time(lambda b=base: sweep(b, over={"k": ks}, t_end=_T_END), 3)
        t0 = time.perf_counter()
        loop = [simulate(base.replace(k=float(k)), t_end=_T_END) for k in ks]
        t_loop = time.perf_counter() - t0
        worst = max(abs(s.peak_payload_acceleration[i] / r.peak_payload_acceleration - 1.0)
                    for i, r in enumerate(loop))
        print(f"sweep over {n_k} k, {name}, {_T_END} s: {t_sweep:.3f} s against a loop of "
              f"simulate {t_loop:.2f} s: {t_loop / t_sweep:.1f}x, peaks agree to {worst:.1e}")
    base = PRESETS["energy-balance"]
    grid = {"k": np.linspace(300.0, 5000.0, 100), "V0": np.linspace(2.0, 14.0, 50),
            "alpha": np.linspace(0.0, 20.0, 20)}
    t0 = time.perf_counter()
    d = sweep(base, over=grid, t_end=_T_END)
    el = time.perf_counter() - t0
    print(f"design grid: {d.status.size} drops of {_T_END} s in {el:.1f} s "
          f"({int(np.sum(d.status_code == 0))} succeeded)")


def _design_fit_bench() -> None:
    base = PRESETS["concrete-2m"].replace(payload_height=0.05)
    prob = Problem(base=base, variables={"k": (2000.0, 1e5), "pretension": (1.0, 1.3),
                                         "alpha": (1.0, 50.0)}, heights=(1.0, 2.0, 3.0),
                   grounds=(None, Ground(name="grass", stiffness_scale=0.5, damping=100.0)))
    samples = 2048  # x 6 scenarios: 12,288 candidate drops
    t0 = time.perf_counter()
    d = optimize(prob, samples=samples)
    el = time.perf_counter() - t0
    print(f"design: {samples} designs x {prob.n_scenarios} scenarios = "
          f"{samples * prob.n_scenarios} candidate drops, {d.evaluated} designs judged in all, "
          f"optimum and {len(d.pareto)} Pareto points checked by simulate: {el:.1f} s; "
          f"robust peak {d.peak_payload_g:.1f} g ({d.active_constraint})")
    trace = synthetic_trace(base, t_end=0.3, seed=1)
    start = base.replace(K=45000.0, A=7.0, Delta=35.0, alpha=7.0, delta=8.0)
    t0 = time.perf_counter()
    cal = calibrate(trace, start, fit=["K", "A", "Delta", "alpha", "delta"], cutoff=2000.0)
    el = time.perf_counter() - t0
    worst = max(abs(cal.estimates[n] - getattr(base, n)) / cal.stderr[n] for n in cal.fit)
    print(f"calibration: 5 parameters on a 0.3 s trace at {trace.rate:.0f} Hz "
          f"({trace.t.size} samples x 2 channels): {el:.1f} s, {cal.nfev} model drops; "
          f"largest error {worst:.1f} standard errors")


def _cold_compile() -> None:
    """The kernel's compile time in a fresh process with an empty cache, and the warm load."""
    code = ("import time; t = time.perf_counter(); import decel; "
            "decel.simulate(decel.presets['energy-balance'], t_end=0.01); "
            "decel.sweep(decel.presets['energy-balance'], over={'k': [1e3, 2e3]}, t_end=0.01); "
            "print(time.perf_counter() - t)")
    with tempfile.TemporaryDirectory() as cache:
        env = dict(os.environ, NUMBA_CACHE_DIR=cache)
        cold = float(subprocess.run([sys.executable, "-c", code], env=env, check=True,
                                    capture_output=True, text=True).stdout)
        warm = float(subprocess.run([sys.executable, "-c", code], env=env, check=True,
                                    capture_output=True, text=True).stdout)
    print(f"import + first simulate + first sweep: cold (empty numba cache) {cold:.1f} s, "
          f"warm (cache on disk) {warm:.1f} s")


def _widget_bench(n_updates: int = 20) -> None:
    """Median time of one drop-explorer update (simulate + redraw + PNG + readout), driven by
    setting a slider programmatically ``n_updates`` times to new values: k by +-20 % (axis
    limits mostly kept: blitted redraws), then H over 1-4 m (limits change: full redraws)."""


    box = drop_explorer()
    for name, lo, hi in (("k", 0.8 * box.controls["k"].value, 1.2 * box.controls["k"].value),
                         ("H", 1.0, 4.0)):
        control = box.controls[name]
        values = np.linspace(lo, hi, n_updates)
        redraws0 = box.figure.full_redraws
        walls, cpus = [], []
        for value in values:
            t0, c0 = time.perf_counter(), time.process_time()
            control.value = float(value)
            walls.append(time.perf_counter() - t0)
            cpus.append(time.process_time() - c0)
        print(f"drop explorer, {n_updates} updates of {name} = {lo:g} ... {hi:g} "
              f"(simulate + redraw + PNG + readout): median wall {np.median(walls) * 1e3:.1f} ms "
              f"(min {min(walls) * 1e3:.1f}, max {max(walls) * 1e3:.1f}), median CPU "
              f"{np.median(cpus) * 1e3:.1f} ms, full redraws "
              f"{box.figure.full_redraws - redraws0}/{n_updates}")
    print(f"  1-min load average {os.getloadavg()[0]:.1f} on {os.cpu_count()} cores")


def _part2_build_bench() -> None:
    """Execute every notebook of the toc's part II afresh (no cache) and time each one.
    This is the execution a clean build of part II performs (the Sphinx rendering on top of
    it takes a few seconds); run from the repository root.
    """

    toc_path = Path("_toc.yml")
    if not toc_path.exists():
        print("part II build: run from the repository root (no _toc.yml here)")
        return
    toc = yaml.safe_load(toc_path.read_text())
    part = next(p for p in toc["parts"] if p.get("caption", "").startswith("Part II"))
    total = 0.0
    for entry in part["chapters"]:
        path = Path(entry["file"] + ".ipynb")
        nb = nbformat.read(path, as_version=4)
        t0 = time.perf_counter()
        NotebookClient(nb, timeout=600, resources={"metadata": {"path": str(path.parent)}}
                       ).execute()
        dt = time.perf_counter() - t0
        total += dt
        print(f"  {path}: {dt:6.1f} s")
    print(f"part II notebooks executed afresh: {total:.1f} s in all")


if __name__ == "__main__":
    main()
