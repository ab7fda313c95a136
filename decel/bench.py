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
   no events, over a short span, to show why events are needed.

It prints wall times (best of repeats, the least disturbed by other load), right-hand-side
evaluation counts and the ratio ``simulate / reference`` (target <= 1).
"""

from __future__ import annotations

import argparse
import math
import os
import time
from pathlib import Path

import nbformat
import numpy as np
import yaml
from nbclient import NotebookClient
from scipy.integrate import solve_ivp

from decel.paper.presets import CONTOUR_K_RANGE, CONTOUR_PANELS, CONTOUR_T_END, PresetMap
from decel.solvers.drop import simulate
from decel.solvers.naive import solve_with_sign
from decel.solvers.sweeps import sweep_points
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
    ap.add_argument("--widgets", action="store_true",
                    help="only time the drop explorer's updates (decel.widgets)")
    ap.add_argument("--part2-build", action="store_true",
                    help="also execute the book's part II notebooks afresh and time them")
    args = ap.parse_args(argv)
    if args.widgets:
        _widget_bench()
        return
    p = PresetMap()[args.preset]
    print(f"preset {args.preset}: t_end = {_T_END} s, rtol = {_RTOL:g}")
    rows = []
    for variant in ("consistent", "paper"):
        t_sim, r = _best_time(
            lambda v=variant: simulate(p, t_end=_T_END, variant=v, rtol=_RTOL), args.repeats)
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
    if args.part2_build:
        _part2_build_bench()
    if args.naive > 0.0:
        t0 = time.perf_counter()
        s = solve_with_sign(p, t_span=args.naive)
        el = time.perf_counter() - t0
        print(f"naive solve_ivp with sign() over {args.naive} s: {el:.2f} s, nfev = {s.nfev}, "
              f"status = {s.status}")


def _grid_bench(n_k: int) -> None:
    """The contour figure's grid: one batched call on both cores against a loop of drops."""
    presets = PresetMap()
    ks = np.linspace(*CONTOUR_K_RANGE, n_k)
    points = [presets[name].replace(k=float(k)) for name in CONTOUR_PANELS for k in ks]
    t_sweep, batched = _best_time(lambda: sweep_points(points, t_end=CONTOUR_T_END), 3)
    grids = [batched.peak_container_acceleration.reshape(len(CONTOUR_PANELS), n_k),
             batched.peak_payload_acceleration.reshape(len(CONTOUR_PANELS), n_k)]
    t0 = time.perf_counter()
    loops = [[simulate(presets[name].replace(k=float(k)), t_end=CONTOUR_T_END) for k in ks]
             for name in CONTOUR_PANELS]
    t_loop = time.perf_counter() - t0
    worst = 0.0
    for key, grid in zip(("peak_container_acceleration", "peak_payload_acceleration"), grids):
        for row, rs in zip(grid, loops):
            b = np.array([getattr(r, key) for r in rs])
            worst = max(worst, float(np.max(np.abs(row / b - 1.0))))
    n = len(CONTOUR_PANELS) * n_k
    print(f"contour grid: {len(CONTOUR_PANELS)} panels x {n_k} k = {n} drops, "
          f"{CONTOUR_T_END} s each")
    print(f"  sweep_points (one batched call, both cores, best of 3): {t_sweep:6.2f} s   "
          f"loop of simulate: {t_loop:6.2f} s")
    print(f"  speed-up = {t_loop / t_sweep:5.1f}x   largest peak difference = {worst:.1e} relative")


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
