"""Many drops at once: the event-driven integration of :mod:`decel.solvers.drop`, vectorized.

Each lane (one drop) keeps its own time, step size, mode and guards, exactly as
:func:`decel.solvers.drop.simulate` does for one drop: the same Dormand-Prince 5(4) steps and
step-size control (:mod:`decel.solvers.stepper`), the same guard table, the same switches. All
lanes advance together, one NumPy call per Runge-Kutta stage, so a grid of drops costs
about as many Python operations as its slowest member. Lanes whose integration fails are
marked with the reason; the others go on.

:func:`run_lanes` is the engine behind :func:`decel.sweep`; ``tests/test_batch.py`` checks
it lane by lane against :func:`decel.simulate`.

The vectorized step is in :mod:`decel.solvers.batch.stepper`, the guards and switches in
:mod:`decel.solvers.batch.events`, the peak refinement in :mod:`decel.solvers.batch.peaks`; this
module
holds the engine and re-exports them.
"""

from __future__ import annotations

import math

import numpy as np

from decel.model.energy import budget
from decel.model.equations import N_STATE
from decel.model.synchrony import Z_RESOLUTION
from decel.solvers import stepper as _rk
from decel.solvers.batch.events import GUARDS, _guards, _root_vec, _sign, _switch
from decel.solvers.batch.model import LaneParams, forces, rhs
from decel.solvers.batch.peaks import _refined_peaks, candidate_steps, refine_window
from decel.solvers.batch.stepper import _advance, _dense, _step

__all__ = ["run_lanes", "refine_window", "candidate_steps", "GUARDS"]

_S_TIME = 0.01  # time scale of the synchronism integral's absolute tolerance [s]
_EVENT_BATCH = 8  # handle pending crossings once more than n / this lanes wait [-]
_EVENT_WAIT = 4  # ... or once the oldest has waited this many iterations [-]
_TOUCH_TIME = 0.1  # first contact step from e = 0 is rtol * this [s] (as decel.solvers.drop)


def _closure(store, count, p: LaneParams, variant: str, e0) -> np.ndarray:
    """Largest ``|residual|`` [J] of the energy budget over each lane's samples."""
    cols = {f: getattr(p, f)[:, None] for f in p.__dataclass_fields__}
    res = budget(store["y"], LaneParams(**cols), variant, e0=e0[:, None])["residual"]
    valid = np.arange(res.shape[1])[None, :] < count[:, None]
    return np.max(np.where(valid, np.abs(res), 0.0), axis=1)


def _initial(p: LaneParams, z0, paper):
    n = p.M.size
    y = np.zeros((N_STATE, n))
    y[0] = p.L0 + p.gap
    y[1] = -p.V0
    y[2] = z0
    contact = p.gap == 0.0
    phase = np.ones(n, dtype=int)
    sZ = -np.ones(n, dtype=int)
    sz = np.ones(n, dtype=int)
    # the payload's first decision, as decel.solvers.drop.simulate makes it at t = 0
    held = forces(y, p, contact, phase, sZ, np.zeros(n, dtype=int), paper)[3]
    acc = forces(y, p, contact, phase, sZ, sz, paper)[1]
    turn = np.where(np.abs(held) <= p.delta, 0, -_sign(held))
    free = np.where(acc != 0.0, _sign(acc), -sz)
    sz = np.where(~p.payload, 1, np.where(p.delta > 0.0, turn, free))
    return y, (contact, phase, sZ, sz)


def run_lanes(p: LaneParams, z0: np.ndarray, *, t_end: float, variant: str, rtol: float,
              atol_rel: float, max_step: float = math.inf, t_eval=None) -> dict:
    """Integrate every lane of ``p`` from t = 0 to ``t_end``; see the module docstring.
    Returns a dict of per-lane arrays: ``peak_container_acceleration``,
    ``peak_payload_acceleration`` [m/s^2], ``state_end`` (N_STATE, n), ``e0``, ``closure``
    (max |energy residual|, J), ``nsteps``, ``nfev``, ``nevents``, ``status`` (``"success"``
    or the reason the lane stopped), and, with ``t_eval`` [s], the series ``Z``, ``z``,
    ``Zddot``, ``payload_acceleration`` of shape (n, len(t_eval)) (NaN past a failure).
    """
    paper = variant == "paper"
    n = p.M.size
    Y, mode = _initial(p, z0, paper)
    mode = tuple(np.array(m) for m in mode)
    scale = np.vstack([p.L0, p.V0, p.l1, p.V0] + [0.5 * (p.M + p.m) * p.V0**2] * 7
                      + [p.V0 * p.V0 * _S_TIME])
    atol = atol_rel * scale
    t = np.zeros(n)
    F = rhs(Y, p, *mode, paper)
    nfev = np.ones(n, dtype=int)
    sc = atol + rtol * np.abs(Y)
    d0 = np.sqrt(np.mean((Y / sc) ** 2, axis=0))
    d1 = np.sqrt(np.mean((F / sc) ** 2, axis=0))
    with np.errstate(divide="ignore", invalid="ignore"):
        h = np.where((d0 < 1e-5) | (d1 < 1e-5), 1e-6, 0.01 * d0 / d1)
    h = np.minimum(h, t_end)
    h_touch = rtol * _TOUCH_TIME
    h = np.where(mode[0], h_touch, h)
    rejected = np.zeros(n, dtype=bool)
    G = _guards(Y, p, mode, paper)
    armed = G > 0.0
    nsteps = np.zeros(n, dtype=int)
    nevents = np.zeros(n, dtype=int)
    seg = np.zeros(n, dtype=int)
    t_seg = np.zeros(n)
    zero_run = np.zeros(n, dtype=int)
    status = np.array(["success"] * n, dtype=object)
    active = np.ones(n, dtype=bool)
    e0 = budget(Y, p, variant, e0=0.0)["total"]
    cap = 256
    store = {"t": np.zeros((n, cap)), "seg": np.zeros((n, cap), dtype=int),
             "aZ": np.zeros((n, cap)), "ap": np.zeros((n, cap)), "y": np.zeros((N_STATE, n, cap)),
             "mode": [np.zeros((n, cap), dtype=m.dtype) for m in mode]}
    count = np.zeros(n, dtype=int)
    series = None
    if t_eval is not None:
        t_eval = np.asarray(t_eval, dtype=float)
        series = {k: np.full((n, t_eval.size), np.nan) for k in
                  ("Z", "z", "Zddot", "payload_acceleration")}
        ptr = np.zeros(n, dtype=int)
        at0 = t_eval <= 0.0
        for k, v in (("Z", Y[0]), ("z", Y[2]), ("Zddot", F[1]),
                     ("payload_acceleration", F[1] + F[3])):
            series[k][:, at0] = v[:, None]
        ptr[:] = int(np.sum(at0))

    sync = {"prev": np.zeros(n), "t_a": np.zeros(n), "S_a": np.zeros(n), "z_ref": Y[2].copy(),
            "turns": np.zeros(n, dtype=int), "T": np.full(n, np.nan),
            "value": np.full(n, np.nan)}

    def track_sync(idx, tt, yy):
        """Vectorized decel.model.synchrony.SyncTracker.feed."""
        zd, S, z = yy[3], yy[11], yy[2]
        live = np.isnan(sync["T"][idx])
        if not np.any(live):
            return
        i, zd, S, tt, z = idx[live], zd[live], S[live], tt[live], z[live]
        prev = sync["prev"][i]
        turn = ((prev != 0.0) & ((zd == 0.0) | ((zd > 0.0) != (prev > 0.0)))
                & (np.abs(z - sync["z_ref"][i]) >= Z_RESOLUTION))
        sync["turns"][i] += turn
        sync["z_ref"][i[turn]] = z[turn]
        done = turn & (sync["turns"][i] == 2)
        if np.any(done):
            j = i[done]
            zdd = zd[done]
            with np.errstate(divide="ignore", invalid="ignore"):
                frac = np.where(zdd == 0.0, 1.0, prev[done] / (prev[done] - zdd))
            sync["T"][j] = sync["t_a"][j] + (tt[done] - sync["t_a"][j]) * frac
            sync["value"][j] = sync["S_a"][j] + (S[done] - sync["S_a"][j]) * frac
        sync["prev"][i], sync["t_a"][i], sync["S_a"][i] = zd, tt, S

    def sample(idx, tt, yy, ff, md):
        nonlocal cap
        track_sync(idx, tt, yy)
        if count[idx].max() >= cap:  # grow the sample store
            grow = cap
            for key in ("t", "seg", "aZ", "ap"):
                store[key] = np.concatenate([store[key], np.zeros((n, grow), store[key].dtype)],
                                            axis=1)
            store["y"] = np.concatenate([store["y"], np.zeros((N_STATE, n, grow))], axis=2)
            store["mode"] = [np.concatenate([m, np.zeros((n, grow), m.dtype)], axis=1)
                             for m in store["mode"]]
            cap += grow
        c = count[idx]
        store["t"][idx, c] = tt
        store["seg"][idx, c] = seg[idx]
        store["aZ"][idx, c] = ff[1]
        store["ap"][idx, c] = ff[1] + ff[3]
        store["y"][:, idx, c] = yy
        for full, part in zip(store["mode"], md):
            full[idx, c] = part
        count[idx] += 1

    def fill_series(idx, y0, K, hh, t0, t1, md):
        if series is None:
            return
        while True:
            has = ptr[idx] < t_eval.size
            te = np.where(has, t_eval[np.minimum(ptr[idx], t_eval.size - 1)], np.inf)
            due = has & (te <= t1)
            if not np.any(due):
                return
            j = np.flatnonzero(due)
            s = (te[j] - t0[j]) / hh[j]
            yd = _dense(y0[:, j], K[:, :, j], hh[j], s)
            mdj = tuple(m[j] for m in md)
            fd = rhs(yd, p.take(idx[j]), *mdj, paper)
            lanes, cols = idx[j], ptr[idx[j]]
            series["Z"][lanes, cols] = yd[0]
            series["z"][lanes, cols] = yd[2]
            series["Zddot"][lanes, cols] = fd[1]
            series["payload_acceleration"][lanes, cols] = fd[1] + fd[3]
            ptr[lanes] += 1

    def fail(idx, why):
        status[idx] = [f"t = {tt:.9g} s: {why}" for tt in t[idx]]
        active[idx] = False

    def process_events(V):
        """The pending guard crossings of lanes V: locate, step to, switch (as simulate)."""
        # steps with a guard crossing: locate it on the dense output, then step to it
        y0, h0, Kv = pend_y0[:, V], pend_h[V], pend_K[:, :, V]
        pV = p.take(V)
        mV = tuple(m[V] for m in mode)
        cr = pend_cr[:, V]
        s_hit = np.full(cr.shape, np.inf)
        gi_new = pend_g[:, V]
        for gi in range(len(GUARDS)):
            lanes = np.flatnonzero(cr[gi])
            if lanes.size == 0:
                continue
            s = _root_vec(gi, y0[:, lanes], Kv[:, :, lanes], h0[lanes],
                          pV.take(lanes), tuple(m[lanes] for m in mV), paper, gi_new[gi, lanes])
            s_hit[gi, lanes] = s
        t_cand = t[V][None, :] + s_hit * h0[None, :]
        kind = np.argmin(t_cand, axis=0)
        t_hit = t_cand[kind, np.arange(V.size)]
        dt = t_hit - t[V]
        y_hit = y0.copy()
        pos = dt > 0.0
        if np.any(pos):
            ip = np.flatnonzero(pos)
            y_hit[:, pos], used = _advance(y0[:, pos], F[:, V][:, pos], t[V][pos], t_hit[pos],
                                           dt[pos], pV.take(ip), tuple(m[pos] for m in mV),
                                           paper, rtol, atol[:, V][:, pos], max_step)
            nfev[V[pos]] += used
        fill_series(V, y0, Kv, h0, t[V], t_hit, mV)
        f_old = rhs(y_hit, pV, *mV, paper)
        sample(V, t_hit.copy(), y_hit.copy(), f_old, mV)
        y_sw, m_sw, failed = _switch(kind, y_hit, pV, mV, paper)
        t[V] = t_hit
        if np.any(failed):
            Fv = V[failed]
            fail(Fv, "the deflection reached L0 (container centre at the ground); the contact "
                 "model does not apply")
        nsteps[V] += 1
        nevents[V] += 1
        keep = ~failed
        W = V[keep]
        if W.size == 0:
            return
        for full, part in zip(mode, m_sw):
            full[W] = part[keep]
        Y[:, W] = y_sw[:, keep]
        zero_run[W] = np.where(t_hit[keep] == t_seg[W], zero_run[W] + 1, 0)
        t_seg[W] = t_hit[keep]
        seg[W] += 1
        pW = p.take(W)
        mW = tuple(m[W] for m in mode)
        F[:, W] = rhs(Y[:, W], pW, *mW, paper)
        nfev[W] += 1
        h[W] = np.where(kind[keep] == 0, np.minimum(h0[keep], h_touch), h0[keep])
        rejected[W] = False
        Gw = _guards(Y[:, W], pW, mW, paper)
        armed[:, W] = Gw > 0.0
        sample(W, t[W].copy(), Y[:, W].copy(), F[:, W], mW)
        zeno = zero_run[W] > 50
        if np.any(zeno):
            fail(W[zeno], "events accumulate without time advancing (Zeno)")

    sample(np.arange(n), t.copy(), Y.copy(), F, mode)
    pending = np.zeros(n, dtype=bool)  # lanes whose step crossed a guard, not yet handled
    pend_y0, pend_K = np.zeros((N_STATE, n)), np.zeros((7, N_STATE, n))
    pend_h = np.zeros(n)
    pend_g, pend_cr = np.zeros((len(GUARDS), n)), np.zeros((len(GUARDS), n), dtype=bool)
    oldest = 0  # iteration at which the oldest pending crossing was found
    iteration = 0
    while True:
        iteration += 1
        A = np.flatnonzero(active & (t < t_end) & ~pending)
        if pending.any() and (A.size == 0 or pending.sum() > n // _EVENT_BATCH
                              or iteration - oldest >= _EVENT_WAIT):
            # crossings are handled in batches: one call for many lanes' events
            V = np.flatnonzero(pending)
            pending[V] = False
            process_events(V)
            continue
        if A.size == 0:
            break
        full = A.size == n
        pA = p if full else p.take(A)
        mA = mode if full else tuple(m[A] for m in mode)
        hA = np.minimum(h[A], max_step)
        remaining = t_end - t[A]
        done = remaining <= 16.0 * np.spacing(np.maximum(np.abs(t[A]), 1.0))
        if np.any(done):  # an event fell on t_end to rounding (as integrate_segment)
            t[A[done]] = t_end
            continue
        is_last = hA >= remaining * (1.0 - _rk.LAST_STEP_SLACK)
        hA = np.where(is_last, remaining, hA)
        tiny = hA <= 16.0 * np.spacing(np.maximum(np.abs(t[A]), 1.0))
        if np.any(tiny):
            fail(A[tiny], "step size underflows the time")
            continue
        yA, fA = Y[:, A], F[:, A]
        y_new, f_new, err, K = _step(yA, fA, hA, pA, mA, paper)
        nfev[A] += 6
        en = np.sqrt(np.mean((err / (atol[:, A] + rtol * np.maximum(np.abs(yA), np.abs(y_new))))
                             ** 2, axis=0))
        bad = ~np.isfinite(en)
        if np.any(bad):
            fail(A[bad], "non-finite state or derivative")
        rej = (en > 1.0) & ~bad
        with np.errstate(divide="ignore"):
            grow = np.where(en > 0.0, _rk.SAFETY * en**_rk.ORDER_EXP, _rk.MAX_FACTOR)
        h[A[rej]] = hA[rej] * np.maximum(_rk.MIN_FACTOR, grow[rej])
        rejected[A[rej]] = True
        grow = np.where(rejected[A], np.minimum(grow, 1.0), grow)  # none right after a reject
        ok = ~rej & ~bad
        if not np.any(ok):
            continue
        Ai = A[ok]
        mO = tuple(m[ok] for m in mA)
        pO = pA.take(np.flatnonzero(ok))
        g_new = _guards(y_new[:, ok], pO, mO, paper)
        cross = armed[:, Ai] & (g_new <= 0.0)
        ev = np.any(cross, axis=0)
        # plain accepted steps
        pl = ~ev
        if np.any(pl):
            L = Ai[pl]
            sel = np.flatnonzero(ok)[pl]
            armed[:, L] |= g_new[:, pl] > 0.0
            t_new = np.where(is_last[sel], t_end, t[L] + hA[sel])
            fill_series(L, yA[:, sel], K[:, :, sel], hA[sel], t[L], t_new,
                        tuple(m[sel] for m in mA))
            t[L] = t_new
            Y[:, L] = y_new[:, sel]
            F[:, L] = f_new[:, sel]
            nsteps[L] += 1
            h[L] = hA[sel] * np.minimum(_rk.MAX_FACTOR, grow[sel])
            rejected[L] = False
            sample(L, t[L].copy(), Y[:, L].copy(), F[:, L], tuple(m[L] for m in mode))
        if not np.any(ev):
            continue
        V = Ai[ev]
        sel = np.flatnonzero(ok)[ev]
        if not pending.any():
            oldest = iteration
        pending[V] = True
        pend_y0[:, V], pend_K[:, :, V], pend_h[V] = yA[:, sel], K[:, :, sel], hA[sel]
        pend_g[:, V], pend_cr[:, V] = g_new[:, ev], cross[:, ev]
    ok_l = np.array([s == "success" for s in status])
    closure = _closure(store, count, p, variant, e0)
    pkZ = _refined_peaks(store, count, p, paper, payload=False)
    pkz = _refined_peaks(store, count, p, paper, payload=True)
    out = {
        "peak_container_acceleration": np.where(ok_l, pkZ, np.nan),
        "peak_payload_acceleration": np.where(ok_l, pkz, np.nan),
        "synchronism": np.where(ok_l, sync["value"], np.nan),
        "synchronism_time": np.where(ok_l, sync["T"], np.nan),
        "state_end": Y, "e0": e0, "closure": closure, "nsteps": nsteps, "nfev": nfev,
        "nevents": nevents, "status": status,
    }
    if series is not None:
        out.update(series)
    return out
