"""Claims of the chapter "The 2 m drop on concrete" (book/concrete.ipynb), chapter key "concrete".

The paper's text of Figs. "theoryexp3concrete" and "theoryexp3concrete2" makes four numeric
statements besides the "about 600 g" peak (already in :mod:`decel.paper.claims.part1`):

1. "in the first 15 ms after impact the damping is dominated by the visco-plastic impact
   deformation" -> :func:`stages`, stage 1;
2. "in the second stage, the process is longer (60 ms) and the damping is dominated by
   regular friction forces" -> :func:`stages`, stage 2;
3. "the container bounces maximum twice" -> :func:`bounces_until_rest`;
4. "while the payload performs 2.5 full oscillations" -> :func:`oscillations_until_rest`
   (half swings of at least :data:`SWING_MIN` travel, halved).

Each is computed for both model variants from the fitted set (preset ``"concrete-2m"``),
over the **complete motion**: from the impact until the container rests on the ground
(stuck by its Coulomb friction, no event follows), the book's reading of the caption's
"complete time line" (the figure's span is not printed).

Readings (the book's, stated in the chapter):

- the *impact-deformation* channels are those of the ground contact, ``A``, ``B``,
  ``Delta``, and the shell deflection left when the container leaves the ground
  (``release``) (the paper: "constant friction forces responsible of the container
  deformation"); the *regular friction* channels are the payload's ``alpha``, ``delta`` and
  the air drag ``Ba``; the payload's strikes on the wall (``wall_damping``, the consistent
  model's wall stop) are a third group, in neither of the paper's stages;
- stage 1 is the first contact, touch-down to lift-off (the impact channels act only then);
- stage 2 runs from that lift-off until the regular friction has done
  :data:`STAGE2_FRACTION` of the dissipation it does before the next touch-down.

Examples
--------
>>> [c.id for c in claims()][:2]
['concrete-stage1', 'concrete-stage1-paper']
"""

from __future__ import annotations

from collections.abc import Callable
from functools import cache
from typing import NamedTuple

import numpy as np

from decel.analysis.phases import bounces, reversals
from decel.model.params import DropParams
from decel.paper.claims.walls import with_wall_readings
from decel.paper.ledger import Claim, Reading
from decel.paper.presets import PresetMap
from decel.solvers.drop import DropResult, simulate

__all__ = ["PRESET", "T_REST_MAX", "STAGE2_FRACTION", "SWING_MIN", "IMPACT_CHANNELS",
           "FRICTION_CHANNELS", "WALL_CHANNELS", "READINGS", "fitted", "readings",
           "Stages", "complete_run", "rest_time", "dissipation_groups", "stages",
           "bounces_until_rest", "oscillations_until_rest", "swings", "opposition", "claims"]

PRESET = "concrete-2m"
T_REST_MAX = 60.0  # longest simulated span when looking for rest (a reading rests at 44 s) [s]
STAGE2_FRACTION = 0.9  # share of the flight's friction dissipation that ends stage 2 [-]
#: dissipation channels of the ground contact ("visco-plastic impact deformation")
IMPACT_CHANNELS = ("stokes", "rayleigh", "coulomb_ground", "release")
#: dissipation channels of "regular friction": the payload's dampers and the air
FRICTION_CHANNELS = ("payload_viscous", "payload_coulomb", "air")
#: dissipation of the payload's strikes on the container wall (consistent variant)
WALL_CHANNELS = ("wall_damping",)
SWING_MIN = 1e-3  # smallest travel counted as a half oscillation of the payload [m]
_STAGE_RTOL = 0.1  # agreement asked of the printed 15 ms ("first 15 ms") [-]
_STAGE2_RTOL = 0.2  # agreement asked of the printed "(~60 ms)" [-]
_COUNT_RTOL = 0.05  # agreement asked of a printed count: exact to the half oscillation [-]
_MS = 1e3  # s -> ms [ms/s]
_L0_PRETENSION = 0.08  # rest length of the pretension reading (l1 = 0.09 m) [m]
_SMALL_PAYLOAD = 0.05  # payload height of the small-payload reading [m]


class Stages(NamedTuple):
    """Boundaries [s] of the two dissipation stages of one impact cycle.

    Attributes
    ----------
    touch : float
        Start of stage 1, the touch-down [s].
    lift : float
        End of stage 1 and start of stage 2, the lift-off [s].
    end : float
        End of stage 2 [s].
    stage1 : float
        Duration of stage 1, ``lift - touch`` [s] (property).
    stage2 : float
        Duration of stage 2, ``end - lift`` [s] (property).
    """
    touch: float  # start of stage 1 (touch-down)
    lift: float  # end of stage 1, start of stage 2 (lift-off)
    end: float  # end of stage 2

    @property
    def stage1(self) -> float:
        """Duration of stage 1 [s]."""
        return self.lift - self.touch

    @property
    def stage2(self) -> float:
        """Duration of stage 2 [s]."""
        return self.end - self.lift


def rest_time(result: DropResult) -> float | None:
    """Time [s] from which the container rests: the last segment is in contact with both
    bodies stuck (``sZ = sz = 0``) and no event ends it; None if the run ends otherwise.

    Parameters
    ----------
    result : DropResult
        A computed drop (:func:`decel.simulate`); only the mode of its last segment and
        ``params.payload`` are read (without a payload only the container must stick).

    Returns
    -------
    float or None
        Start ``t0`` of the last segment [s] if the container rests there, else None.
    """
    last = result.segments[-1]
    m = last.mode
    if m.contact and m.sZ == 0 and (m.sz == 0 or not result.params.payload):
        return last.t0
    return None


def fitted() -> DropParams:
    """The fitted set of the chapter, preset ``"concrete-2m"``.

    Returns
    -------
    DropParams
        ``decel.presets["concrete-2m"]`` (SI units).
    """
    return PresetMap()[PRESET]


def _with_a_sqrt_law(p: DropParams) -> DropParams:
    return p.replace(a=p.K, K=0.0)


def _with_pretension(p: DropParams) -> DropParams:
    return p.replace(l0=_L0_PRETENSION)


def _with_small_payload(p: DropParams) -> DropParams:
    return p.replace(payload_height=_SMALL_PAYLOAD)


#: the readings of the fitted set that the paper leaves open, each a change of the preset
READINGS = (
    ("K read as the sqrt(e) coefficient a (a = 61,340 N/m^1/2, no K e)", _with_a_sqrt_law),
    ("springs pretensioned: l0 = 0.08 m, l1 = 0.09 m (lengths not printed)", _with_pretension),
    ("a 5 cm payload instead of the 13 cm box (size not printed)", _with_small_payload),
)


@cache
def complete_run(variant: str, max_step: float = np.inf,
                 params: DropParams | None = None) -> DropResult:
    """The fitted drop (preset ``"concrete-2m"``) from impact until the container rests.
    Simulated to :data:`T_REST_MAX` [s] with ``max_step`` [s] (a finite one gives dense
    samples for plots); after :func:`rest_time` it only repeats the rest state. Raises
    ``RuntimeError`` if the container has not come to rest by then.

    Parameters
    ----------
    variant : str
        The model variant, ``"consistent"`` or ``"paper"``.
    max_step : float, optional
        Largest solver step [s], > 0; default ``inf`` (no bound).
    params : DropParams or None, optional
        The drop; None (default) for the fitted set (:func:`fitted`), else a reading of it
        (:data:`READINGS`).

    Returns
    -------
    DropResult
        The drop from t = 0 to ``T_REST_MAX`` = 60 s (cached per process and arguments).

    Raises
    ------
    RuntimeError
        If the container does not rest by ``T_REST_MAX`` (:func:`rest_time` is None).

    Examples
    --------
    >>> r = complete_run("consistent")
    >>> 1.0 < rest_time(r) < T_REST_MAX
    True
    """
    p = fitted() if params is None else params
    r = simulate(p, t_end=T_REST_MAX, variant=variant, max_step=max_step)
    if rest_time(r) is None:
        raise RuntimeError(f"variant {variant!r}: no rest by t = {T_REST_MAX} s")
    return r


def dissipation_groups(result: DropResult) -> dict[str, np.ndarray]:
    """Cumulative dissipated work [J] of the ``"impact deformation"`` channels
    (:data:`IMPACT_CHANNELS`), of the ``"regular friction"`` channels
    (:data:`FRICTION_CHANNELS`) and of the ``"wall strikes"`` (:data:`WALL_CHANNELS`) on the
    run's time axis; the three add up to ``result.energy["dissipated"]``.

    Parameters
    ----------
    result : DropResult
        A computed drop (:func:`decel.simulate`); its ``energy`` arrays [J] are read.

    Returns
    -------
    dict of str to numpy.ndarray
        ``"impact deformation"`` (Stokes + Rayleigh + ground Coulomb + release),
        ``"regular friction"`` (payload viscous + payload Coulomb + air) and ``"wall
        strikes"`` (the wall stop's damping): cumulative work [J] on ``result.t``.
    """
    E = result.energy
    return {
        "impact deformation": sum(np.asarray(E[k]) for k in IMPACT_CHANNELS),
        "regular friction": sum(np.asarray(E[k]) for k in FRICTION_CHANNELS),
        "wall strikes": sum(np.asarray(E[k]) for k in WALL_CHANNELS),
    }


def _first_reach(t: np.ndarray, x: np.ndarray, level: float) -> float:
    """First time [s] at which the non-decreasing ``x`` reaches ``level`` (interpolated)."""
    j = int(np.searchsorted(x, level, side="left"))
    if j == 0:
        return float(t[0])
    if j >= x.size:
        return float(t[-1])
    x0, x1 = x[j - 1], x[j]
    frac = (level - x0) / (x1 - x0) if x1 > x0 else 1.0
    return float(t[j - 1] + (t[j] - t[j - 1]) * frac)


def stages(result: DropResult, *, fraction: float = STAGE2_FRACTION) -> Stages:
    """The two dissipation stages of the first impact (readings: module docstring).
    Stage 1: from the first touch-down (0 for a run starting at impact) to the next
    lift-off. Stage 2: from that lift-off until the regular-friction channels have done
    ``fraction`` (in (0, 1]) of the dissipation they do before the next touch-down (or the
    end of the run); zero length if they dissipate nothing.

    Parameters
    ----------
    result : DropResult
        A computed drop (:func:`decel.simulate`), e.g. :func:`complete_run`.
    fraction : float, optional
        Share [-] of the regular friction's dissipation before the next touch-down that
        ends stage 2, in (0, 1]; default :data:`STAGE2_FRACTION` = 0.9.

    Returns
    -------
    Stages
        The touch-down, lift-off and end of stage 2 [s]; stage 2 ends between samples by
        linear interpolation of the cumulative work.

    Raises
    ------
    ValueError
        If ``fraction`` is not in (0, 1], or the container never touches the ground, or
        does not lift off after its first touch-down.

    Examples
    --------
    >>> s = stages(complete_run("consistent"))
    >>> bool(s.touch < s.lift <= s.end)
    True
    """
    if not 0.0 < fraction <= 1.0:
        raise ValueError(f"fraction [-] = {fraction!r}: must lie in (0, 1]")
    t = result.t
    touches = [0.0] if result.params.gap == 0.0 else []
    touches += [e.t for e in result.events if e.kind == "touch"]
    if not touches:
        raise ValueError("result: the container never touches the ground")
    t0 = touches[0]
    lifts = [e.t for e in result.events if e.kind == "lift" and e.t > t0]
    if not lifts:
        raise ValueError("result: the container does not lift off after its first touch-down")
    t1 = lifts[0]
    later = [x for x in touches if x > t1]
    t_next = later[0] if later else float(t[-1])
    R = dissipation_groups(result)["regular friction"]
    i1 = int(np.searchsorted(t, t1, side="right")) - 1
    i2 = int(np.searchsorted(t, t_next, side="right")) - 1
    r1, r2 = float(R[i1]), float(R[i2])
    if r2 <= r1:
        return Stages(t0, t1, t1)
    window = slice(i1, i2 + 1)
    t2 = _first_reach(t[window], R[window], r1 + fraction * (r2 - r1))
    return Stages(t0, t1, t2)


def bounces_until_rest(variant: str, *, params: DropParams | None = None) -> int:
    """Lift-offs of the container from the impact until it rests (:func:`complete_run`).

    Parameters
    ----------
    variant : str
        The model variant, ``"consistent"`` or ``"paper"``.
    params : DropParams or None, optional
        The drop (None: the fitted set), as in :func:`complete_run`.

    Returns
    -------
    int
        Number of ``lift`` events [-] (:func:`decel.analysis.phases.bounces`).

    Raises
    ------
    RuntimeError
        If the container does not rest by ``T_REST_MAX`` (:func:`complete_run`).
    """
    return bounces(complete_run(variant, params=params))


def oscillations_until_rest(variant: str, *, min_amplitude: float = SWING_MIN,
                            params: DropParams | None = None) -> float:
    """Full payload oscillations until the container rests: half the number of
    :func:`swings` of at least ``min_amplitude`` [m] (default :data:`SWING_MIN`).

    :func:`decel.analysis.phases.payload_oscillations` counts every reversal of ``z'``, including
    the nanometre twitches of a payload that is released and caught again by its Coulomb
    friction at each later touch-down; the travel threshold leaves those out.

    Parameters
    ----------
    variant : str
        The model variant, ``"consistent"`` or ``"paper"``.
    min_amplitude : float, optional
        Smallest travel ``|dz|`` of a counted half oscillation [m], >= 0; default
        :data:`SWING_MIN` = 1 mm.
    params : DropParams or None, optional
        The drop (None: the fitted set), as in :func:`complete_run`.

    Returns
    -------
    float
        Full oscillations [-], a multiple of 0.5.

    Raises
    ------
    RuntimeError
        If the container does not rest by ``T_REST_MAX`` (:func:`complete_run`).
    ValueError
        If ``min_amplitude`` is negative.
    """
    return swings(complete_run(variant, params=params), min_amplitude=min_amplitude) / 2.0


def swings(result: DropResult, *, min_amplitude: float) -> int:
    """Half oscillations of the payload (between consecutive turning points of ``z``, and
    from the start to the first) whose travel ``|dz|`` is at least ``min_amplitude`` [m].

    Parameters
    ----------
    result : DropResult
        A computed drop (:func:`decel.simulate`); its ``t`` [s], ``z`` [m] and ``zdot``
        [m/s] are read. The turning points are the sign changes of ``z'``
        (:func:`decel.analysis.phases.crossings`), ``z`` there is interpolated linearly.
    min_amplitude : float
        Smallest travel counted [m], >= 0.

    Returns
    -------
    int
        Number of half oscillations [-] with a travel of at least ``min_amplitude``; 0 if
        ``z'`` never changes sign.

    Raises
    ------
    ValueError
        If ``min_amplitude`` is negative.
    """
    if not min_amplitude >= 0.0:
        raise ValueError(f"min_amplitude [m] = {min_amplitude!r}: must be >= 0")
    t = result.t
    turns = reversals(t, result.zdot)
    if turns.size == 0:
        return 0
    z_at = np.interp(turns, t, result.z)
    travel = np.abs(np.diff(np.concatenate([[result.z[0]], z_at])))
    return int(np.count_nonzero(travel >= min_amplitude))


def opposition(result: DropResult, *, t0: float, t1: float, n: int = 4001) -> float:
    """Correlation coefficient [-] of ``Z - mean(Z)`` and ``z - mean(z)`` over ``[t0, t1]``
    [s], on ``n`` uniform samples (linear interpolation of the run): -1 is exact opposition
    of phase, +1 exact agreement. Needs dense samples (run with a small ``max_step``).

    Parameters
    ----------
    result : DropResult
        A computed drop (:func:`decel.simulate`); its ``t`` [s], ``Z`` and ``z`` [m] are
        read.
    t0, t1 : float
        Start and end of the window [s], ``t1 > t0``.
    n : int, optional
        Number of uniform samples on ``[t0, t1]`` [-]; default 4001.

    Returns
    -------
    float
        The (unweighted) Pearson correlation coefficient of ``Z`` and ``z`` [-], in
        [-1, 1].

    Raises
    ------
    ValueError
        If ``t1 <= t0``, or ``Z`` or ``z`` is constant over the window.
    """
    if not t1 > t0:
        raise ValueError(f"t1 [s] = {t1!r}: must be > t0 = {t0!r}")
    tt = np.linspace(t0, t1, n)
    Z = np.interp(tt, result.t, result.Z)
    z = np.interp(tt, result.t, result.z)
    if np.ptp(Z) == 0.0 or np.ptp(z) == 0.0:
        raise ValueError("result: Z or z is constant over the window; no correlation")
    Z, z = Z - Z.mean(), z - z.mean()
    return float(np.sum(Z * z) / np.sqrt(np.sum(Z * Z) * np.sum(z * z)))


def _stage1(variant: str, params: DropParams | None = None) -> float:
    return _MS * stages(complete_run(variant, params=params)).stage1


def _stage2(variant: str, params: DropParams | None = None) -> float:
    return _MS * stages(complete_run(variant, params=params)).stage2


def _bounces(variant: str, params: DropParams | None = None) -> float:
    return float(bounces_until_rest(variant, params=params))


def _oscillations(variant: str, params: DropParams | None = None) -> float:
    return oscillations_until_rest(variant, params=params)


def readings(quantity: Callable[[str, DropParams | None], float], variant: str
             ) -> tuple[Reading, ...]:
    """The claim ``quantity(variant, params)`` under each of :data:`READINGS`.

    Parameters
    ----------
    quantity : callable
        ``quantity(variant, params)`` returns the claim's value [its unit] for a drop
        ``params`` (None: the fitted set).
    variant : str
        The model variant, ``"consistent"`` or ``"paper"``.

    Returns
    -------
    tuple of Reading
        One per reading, in the order of :data:`READINGS`, then (consistent variant) the
        wall-law readings :data:`decel.paper.claims.walls.WALL_READINGS` (nothing computed
        yet).
    """
    return tuple(Reading(name=name, compute=lambda f=change: quantity(variant, f(fitted())))
                 for name, change in with_wall_readings(READINGS, variant))


def claims() -> list[Claim]:
    """The four statements of the module docstring, each for both variants (consistent
    first, then ``-paper``).

    Returns
    -------
    list of Claim
        Eight claims (chapter ``"concrete"``): stage 1 and stage 2 durations [ms], bounces
        and full oscillations [-] until rest, each followed by its ``-paper`` twin, each
        with the :data:`READINGS` of the fitted set. The stage durations are cells of the
        statements ``"stage1-15ms"`` and ``"stage2-60ms"``, which the energy-balance
        chapter judges on two more drops. Nothing is computed until a claim is evaluated.
    """
    where = 'text after Fig. "theoryexp3concrete2"'
    cell = "2 m drop on concrete, fitted set"
    out = []
    for variant, suffix in (("consistent", ""), ("paper", "-paper")):
        tag = f"fitted set, {variant} variant"
        common = dict(where=where, chapter="concrete", variant=variant)
        out.append([
            Claim(id=f"concrete-stage1{suffix}", quantity="duration of the first stage, damping "
                  f"'dominated by the visco-plastic impact deformation' (first contact); {tag}",
                  printed=15.0, unit="ms", compute=lambda v=variant: _stage1(v),
                  rtol=_STAGE_RTOL, statement="stage1-15ms", cell=cell,
                  readings=readings(_stage1, variant), **common),
            Claim(id=f"concrete-stage2{suffix}", quantity="duration of the second stage, "
                  "'dominated by regular friction' (to 90 % of the flight's payload and air "
                  f"dissipation); {tag}", printed=60.0, unit="ms",
                  compute=lambda v=variant: _stage2(v), rtol=_STAGE2_RTOL,
                  statement="stage2-60ms", cell=cell, readings=readings(_stage2, variant),
                  **common),
            Claim(id=f"concrete-bounces{suffix}", quantity="container bounces (lift-offs) "
                  f"until it rests ('maximum twice'); {tag}", printed=2.0, unit="-",
                  kind="at most", compute=lambda v=variant: _bounces(v),
                  statement="concrete-bounces", readings=readings(_bounces, variant),
                  **common),
            Claim(id=f"concrete-oscillations{suffix}", quantity="full payload oscillations "
                  f"(half swings of >= 1 mm travel / 2) until the container rests; {tag}",
                  printed=2.5, unit="-", compute=lambda v=variant: _oscillations(v),
                  rtol=_COUNT_RTOL, statement="concrete-oscillations",
                  criterion="2.5 to the half oscillation (within 5 %)",
                  readings=readings(_oscillations, variant), **common),
        ])
    return [c for pair in zip(*out) for c in pair]
