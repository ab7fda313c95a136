"""Phase locking of whole drops, of sweeps and of the cached contour panels.

The measures (ridge offset, zero-lag correlations over the payload's first oscillation) are
defined in :mod:`decel.analysis.locking.measures`. :func:`drop_locking` applies them to a
:class:`~decel.solvers.drop.DropResult` (its accuracy follows the step sampling; pass ``max_step``
to
:func:`decel.simulate` for finer samples), :func:`sweep_locking` to every grid point of a
:class:`~decel.sweep.SweepResult` made with ``t_eval``,. The cached contour
panels of Fig. "diffgeomfluid342534" are the paper's: :mod:`decel.paper.contours`. Re-exported by
:mod:`decel.analysis.locking`.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from decel.analysis.locking.measures import (
    _moved,
    correlation,
    first_contact,
    first_oscillation,
    ridge_time,
)

__all__ = ["Locking", "drop_locking", "sweep_locking"]



@dataclass(frozen=True)
class Locking:
    """The phase measures of one drop (see :mod:`decel.analysis.locking.measures`).

    ridge_container, ridge_payload : ``t_c`` and ``t_p`` [s]; ridge_offset : ``t_p - t_c`` [s];
    acceleration_correlation : of ``Z''`` and ``Z'' + z''`` [-]; position_correlation : of
    ``Z`` and ``Z + z`` [-]; window_end : end of the first oscillation [s]; complete : the
    payload completed its first relative oscillation (else the window is the whole run, or
    the first contact if the payload never moved relative to the container).

    Attributes
    ----------
    ridge_container : float
        ``t_c`` [s]: time of the largest container acceleration ``Z''`` in its first contact.
    ridge_payload : float
        ``t_p`` [s]: time of the largest payload acceleration ``Z'' + z''`` in the window
        ``[t[0], window_end]``.
    ridge_offset : float
        ``t_p - t_c`` [s].
    acceleration_correlation : float
        Zero-lag correlation of ``Z''`` and ``Z'' + z''`` over the window [-], in [-1, 1].
    position_correlation : float
        Zero-lag correlation of ``Z`` and ``Z + z`` over the window [-], in [-1, 1].
    window_end : float
        End of the window [s]: the end of the payload's first oscillation if ``complete``,
        else the last sample time, or the end of the first contact if the payload never
        moved.
    complete : bool
        Whether the payload completed its first relative oscillation in the run.
    """

    ridge_container: float
    ridge_payload: float
    ridge_offset: float
    acceleration_correlation: float
    position_correlation: float
    window_end: float
    complete: bool


def _measure(t, Z, z, Zdd, pa, *, L0: float) -> Locking:
    c0, c1 = first_contact(t, Z, L0=L0)
    z = np.asarray(z, dtype=float)
    end = first_oscillation(t, z)
    complete = end is not None
    if not complete:
        end = float(t[-1]) if _moved(z) else c1
    t_c = ridge_time(t, Zdd, t0=c0, t1=c1)
    t_p = ridge_time(t, pa, t1=end)
    Z = np.asarray(Z, dtype=float)
    return Locking(
        ridge_container=t_c, ridge_payload=t_p, ridge_offset=t_p - t_c,
        acceleration_correlation=correlation(t, Zdd, pa, t1=end),
        position_correlation=correlation(t, Z, Z + z, t1=end),
        window_end=end, complete=complete,
    )


def drop_locking(result) -> Locking:
    """The measures of one :class:`~decel.solvers.drop.DropResult` (with a payload), on its samples.

    Parameters
    ----------
    result : DropResult
        A computed drop with a payload (:func:`decel.simulate`); its ``t`` [s], ``Z``,
        ``z`` [m], ``Zddot``, ``payload_acceleration`` [m/s^2] and ``params.L0`` [m] are
        read.

    Returns
    -------
    Locking
        The measures (times in [s], correlations [-]).

    Raises
    ------
    ValueError
        If the drop has no payload, or the container never touches the ground in the run,
        or a measure is undefined on it (see :mod:`decel.analysis.locking.measures`).

    Examples
    --------
    >>> import decel
    >>> r = decel.simulate(decel.presets["contour-eps3500-H1"], t_end=0.15, variant="paper")
    >>> lk = drop_locking(r)            # paper variant, z(0) = z_eq: the payload never moves
    >>> lk.complete, lk.ridge_offset, round(lk.acceleration_correlation, 12)
    (False, 0.0, 1.0)
    """
    if not result.params.payload:
        raise ValueError("result: the drop has no payload, no phase to compare")
    return _measure(result.t, result.Z, result.z, result.Zddot, result.payload_acceleration,
                    L0=result.params.L0)


def sweep_locking(s) -> dict[str, np.ndarray]:
    """The measures at every point of a :class:`~decel.sweep.SweepResult` made with
    ``t_eval`` (grid-shaped arrays keyed as the fields of :class:`Locking`; times in s).

    Parameters
    ----------
    s : SweepResult
        A sweep (:func:`decel.sweep`) made with ``t_eval`` [s], every drop successful; its
        series ``Z``, ``z`` [m], ``Zddot``, ``payload_acceleration`` [m/s^2] and each grid
        point's ``L0`` [m] are read.

    Returns
    -------
    dict of str to numpy.ndarray
        One read-only array of shape ``s.shape`` per field of :class:`Locking`:
        ``ridge_container``, ``ridge_payload``, ``ridge_offset``, ``window_end`` [s],
        ``acceleration_correlation``, ``position_correlation`` [-] (float) and
        ``complete`` (bool).

    Raises
    ------
    ValueError
        If the sweep has no series (made without ``t_eval``), a grid point's drop failed, or
        a measure is undefined at a grid point (see :mod:`decel.analysis.locking.measures`).

    Examples
    --------
    >>> import decel
    >>> s = decel.sweep(decel.presets["contour-eps3500-H1"], over={"k": [1000.0, 2000.0]},
    ...                 t_end=0.15, t_eval=np.linspace(0.0, 0.15, 601), workers=1)
    >>> out = sweep_locking(s)
    >>> out["ridge_offset"].shape, bool(out["complete"].all())
    ((2,), True)
    """
    if s.series is None:
        raise ValueError("s: the sweep was run without t_eval, it has no series")
    names = [f for f in Locking.__dataclass_fields__]
    out = {n: np.empty(s.shape, dtype=bool if n == "complete" else float) for n in names}
    for idx in np.ndindex(*s.shape):
        if s.status[idx] != "success":
            raise ValueError(f"grid point {idx}: the drop failed ({s.status[idx]})")
        p = s.params_at(*idx)
        lk = _measure(s.t_eval, s.series["Z"][idx], s.series["z"][idx], s.series["Zddot"][idx],
                      s.series["payload_acceleration"][idx], L0=p.L0)
        for n in names:
            out[n][idx] = getattr(lk, n)
    for arr in out.values():
        arr.setflags(write=False)
    return out
