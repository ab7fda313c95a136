"""Claims of the chapter "Energy balance" (book/energy_balance.ipynb).

The paper's energy-balance statements (Sec. "Impact modeling", text after Fig.
"theoryexp3concrete2" and around Figs. "diffgeomfluid1q", "diffgeomfluid12") turned into
numbers computed from simulated drops. The paper prints no parameters for Fig.
"diffgeomfluid1q" ("one typical impact"); the claims use the preset ``"energy-balance"``
(Fig. "diffgeomfluid12", H = 2 m, not printed) in both variants, and, for the two-stage
passage, also the empty container of Fig. "justsphere" (preset ``"empty-concrete"``), which
the passage describes. Times are measured from the impact (the first contact).

Definitions (each claim's ``quantity`` repeats them):

- *ground channels*: Stokes + Rayleigh + ground Coulomb (act only in contact); *payload
  channels*: payload viscous + payload Coulomb (the "regular friction" of the springs).
- *first bounce*: from the impact to the container's second touchdown (or the horizon).
- *end of stage 1* (:func:`stage1_end`): the last time in the first bounce at which the
  ground channels dissipate faster than the payload channels.
- *stage-2 duration* (:func:`stage2_duration`): from the end of stage 1 until 90 % of the
  energy dissipated between the end of stage 1 and the horizon has been dissipated (a
  settling time); the named change reads the duration as the e-folding (63 %) time.

Tolerances: ``STAGE_RTOL`` = 10 % for the two-digit "15 ms" and "~60 ms" (as the ledger's
"about 600 g"); ``LAG_TOL`` = 1 ms for "at minimum total kinetic energy" (printed: no lag):
6 % of the 15.8 ms first contact, about what can be read off a printed figure whose axis
spans some 100 ms, and 20 times the sampling step ``MAX_STEP``.
"""

from __future__ import annotations

import math
from functools import cache

import numpy as np

from decel.analysis.dissipation import dissipation_rates
from decel.model.params import DropParams, impact_speed
from decel.paper.claims.walls import with_wall_readings
from decel.paper.ledger import Claim, Reading
from decel.paper.presets import PRESETS as presets
from decel.solvers.drop import simulate

__all__ = ["claims", "CHAPTER", "HORIZON", "MAX_STEP", "STAGE_RTOL", "LAG_TOL",
           "STAGE2_FRACTION", "EFOLD_FRACTION", "run", "first_bounce", "stage1_end",
           "ground_share", "stage2_duration", "stage2_payload_share", "peak_time",
           "kinetic_min_time", "potential_max_time", "GROUND_KEYS", "PAYLOAD_KEYS",
           "READINGS", "payload_still"]

CHAPTER = "energy_balance"
HORIZON = 0.5  # simulated time: both variants airborne, before the next landing [s]
MAX_STEP = 5e-5  # largest solver step, the time resolution of the event times [s]
STAGE_RTOL = 0.10  # tolerance of the two-digit "15 ms" and "~60 ms" [-]
LAG_TOL = 1.0  # tolerance of a printed zero lag [ms]
STAGE1_WINDOW = 0.015  # the printed "first 15 ms" [s]
STAGE2_FRACTION = 0.9  # share of the stage-2 dissipation that ends stage 2 [-]
EFOLD_FRACTION = 1.0 - math.exp(-1.0)  # e-folding reading of a duration [-]
DOMINANT = 50.0  # "dominated by": more than half of the dissipated energy [%]
GROUND_KEYS = ("stokes", "rayleigh", "coulomb_ground", "release")
PAYLOAD_KEYS = ("payload_viscous", "payload_coulomb")
_MS = 1e3  # s -> ms [ms/s]
_SMALL_PAYLOAD = 0.05  # payload height of the small-payload reading [m]
_STILL_TOL = 1e-12  # relative travel [-] of z (of L0) below which the payload never moves
_PCT = 100.0  # fraction -> per cent [%]


@cache
def run(preset: str = "energy-balance", variant: str = "consistent",
        params: DropParams | None = None):
    """The drop behind the claims: ``preset`` up to ``HORIZON`` with steps <= ``MAX_STEP``.

    Parameters
    ----------
    preset : str, optional
        A preset name of ``decel.presets``; default ``"energy-balance"``.
    variant : str, optional
        The model variant, ``"consistent"`` (default) or ``"paper"``.
    params : DropParams or None, optional
        A reading of the preset (:data:`READINGS`) to run instead; None (default) for the
        preset itself.

    Returns
    -------
    DropResult
        The drop from t = 0 to ``HORIZON`` = 0.5 s, steps of at most ``MAX_STEP`` = 0.05 ms
        (cached per process and arguments).
    """
    p = presets[preset] if params is None else params
    return simulate(p, t_end=HORIZON, variant=variant, max_step=MAX_STEP)


def _dropped_from(height: float):
    def change(p: DropParams) -> DropParams:
        return p.replace(V0=impact_speed(height, p.g))
    return change


def _eps_as_K(p: DropParams) -> DropParams:
    return p.replace(K=p.a, a=0.0)


def _small_payload(p: DropParams) -> DropParams:
    return p.replace(payload_height=_SMALL_PAYLOAD)


#: readings of the energy-balance example that the paper leaves open, each a change of the
#: preset; the empty container takes the drop heights only
READINGS = (
    ("dropped from H = 1 m (no height printed; 2 m used)", _dropped_from(1.0)),
    ("dropped from H = 3 m", _dropped_from(3.0)),
    ("epsilon = 6000 read as a linear stiffness K [N/m] instead of a", _eps_as_K),
    ("a 5 cm payload instead of the 13 cm box (size not printed)", _small_payload),
)
_EMPTY_READINGS = READINGS[:2]


def payload_still(r) -> str:
    """Why a claim on the run ``r`` is an identity of the model, or "".

    Parameters
    ----------
    r : DropResult
        A computed drop with a payload.

    Returns
    -------
    str
        A reason if the payload never moves relative to the container (``z`` varies by
        less than ``1e-12 L0``): its dampers then cannot dissipate, and the ground channels
        "dominate" by construction; else "".
    """
    travel = float(np.ptp(r.z))
    if travel <= _STILL_TOL * r.params.L0:
        return (f"the payload never moves in the container (travel {travel:.1e} m): its "
                "dampers cannot dissipate")
    return ""


def first_bounce(r) -> tuple[float, float, float]:
    """``(t_impact, t_lift, t_touch2)`` [s]: first contact, first lift-off, the next
    touchdown (or the end of ``r``).

    Parameters
    ----------
    r : DropResult
        A computed drop, e.g. :func:`run`.

    Returns
    -------
    tuple of float
        ``t_impact`` [s] (0 for a run that starts in contact, else the first touchdown),
        ``t_lift`` [s] (the first lift-off after it, or the end of ``r``) and ``t_touch2``
        [s] (the next touchdown after ``t_lift``, or the end of ``r``).
    """
    touches = [e.t for e in r.events if e.kind == "touch"]
    t_imp = 0.0 if r.params.gap == 0.0 else touches[0]
    lifts = [e.t for e in r.events if e.kind == "lift" and e.t > t_imp]
    t_lift = lifts[0] if lifts else float(r.t[-1])
    later = [t for t in touches if t > t_lift]
    return t_imp, t_lift, (later[0] if later else float(r.t[-1]))


def _rates(r):

    w = dissipation_rates(r)
    return sum(w[k] for k in GROUND_KEYS), sum(w[k] for k in PAYLOAD_KEYS)


def stage1_end(r) -> float:
    """End of stage 1 [s after impact]: the last time of the first bounce at which the
    ground channels' dissipation rate exceeds the payload channels'.

    Parameters
    ----------
    r : DropResult
        A computed drop, e.g. :func:`run`.

    Returns
    -------
    float
        The time in ``[t_impact, t_touch2)`` (:func:`first_bounce`) after which the ground
        channels' power [W] no longer exceeds the payload channels'
        (:func:`decel.analysis.dissipation.dissipation_rates`): the last sample where it
        does, moved to the linear root of their difference before the next sample, and no
        later than the lift-off; minus ``t_impact`` [s].
    """
    t_imp, t_lift, t2 = first_bounce(r)
    ground, payload = _rates(r)
    d = ground - payload
    j = int(np.flatnonzero((r.t >= t_imp) & (r.t < t2) & (d > 0.0)).max())
    end = float(r.t[j])
    if j + 1 < r.t.size and r.t[j + 1] < t2 and r.t[j + 1] > r.t[j]:
        # the ground's power falls to the payload's between samples j and j + 1 (a release
        # loss, for one, vanishes as the shell relaxes to Z = L0 at the lift-off)
        root = end + d[j] / (d[j] - d[j + 1]) * float(r.t[j + 1] - r.t[j])
        end = max(end, min(root, t_lift))
    return end - t_imp


def _sum(r, keys):
    return sum(r.energy[k] for k in keys)


def ground_share(r, window: float = STAGE1_WINDOW) -> float:
    """Share [-] of the ground channels in the energy dissipated in the first ``window``
    [s] after impact.

    Parameters
    ----------
    r : DropResult
        A computed drop, e.g. :func:`run`.
    window : float, optional
        Length of the span after the impact [s]; default ``STAGE1_WINDOW`` = 0.015 s.

    Returns
    -------
    float
        Ground channels' dissipated work over all dissipated work [-] at
        ``t_impact + window`` (linear interpolation); 0 if nothing is dissipated by then.
    """
    t_imp = first_bounce(r)[0]
    t = t_imp + window
    d = float(np.interp(t, r.t, r.energy["dissipated"]))
    return float(np.interp(t, r.t, _sum(r, GROUND_KEYS))) / d if d > 0.0 else 0.0


def stage2_duration(r, fraction: float = STAGE2_FRACTION) -> float:
    """Stage-2 duration [s]: from the end of stage 1 until ``fraction`` of the energy
    dissipated between then and the end of ``r`` has been dissipated (0 if none is).

    Parameters
    ----------
    r : DropResult
        A computed drop, e.g. :func:`run`.
    fraction : float, optional
        Share [-] of that energy that ends stage 2; default ``STAGE2_FRACTION`` = 0.9
        (``EFOLD_FRACTION`` = 1 - 1/e for the e-folding reading).

    Returns
    -------
    float
        Duration [s], the end placed by linear interpolation of the dissipated work; 0 if
        less than 1e-9 of the initial total energy is dissipated after stage 1.
    """
    t_imp = first_bounce(r)[0]
    t1 = t_imp + stage1_end(r)
    D = r.energy["dissipated"]
    d1 = float(np.interp(t1, r.t, D))
    span = float(D[-1]) - d1
    if span <= 1e-9 * r.energy["total"][0]:
        return 0.0
    target = d1 + fraction * span
    i = int(np.argmax((r.t > t1) & (D >= target)))
    t_hit = float(np.interp(target, [D[i - 1], D[i]], [r.t[i - 1], r.t[i]]))
    return t_hit - t1


def stage2_payload_share(r) -> float:
    """Share [-] of the payload channels in the energy dissipated from the end of stage 1
    to the end of ``r`` (0 if nothing is dissipated).

    Parameters
    ----------
    r : DropResult
        A computed drop, e.g. :func:`run`.

    Returns
    -------
    float
        Payload channels' dissipated work over all dissipated work [-] from the end of
        stage 1 (:func:`stage1_end`) to the end of ``r``; 0 if less than 1e-9 of the
        initial total energy is dissipated there.
    """
    t1 = first_bounce(r)[0] + stage1_end(r)
    D, P = r.energy["dissipated"], _sum(r, PAYLOAD_KEYS)
    dD = float(D[-1] - np.interp(t1, r.t, D))
    if dD <= 1e-9 * r.energy["total"][0]:
        return 0.0
    return float(P[-1] - np.interp(t1, r.t, P)) / dD


def _in_bounce(r):
    t_imp, _, t2 = first_bounce(r)
    return (r.t >= t_imp) & (r.t < t2), t_imp


def _in_contact(r):
    t_imp, t_lift, _ = first_bounce(r)
    return (r.t >= t_imp) & (r.t <= t_lift), t_imp


def peak_time(r, body: str = "container", *, whole: bool = False) -> float:
    """Time [s after impact] of the largest ``|Z''|`` (``body="container"``) or
    ``|Z'' + z''|`` (``"payload"``) in the first bounce (``whole``: in all of ``r``).

    Parameters
    ----------
    r : DropResult
        A computed drop, e.g. :func:`run`.
    body : str, optional
        ``"container"`` (default) for ``|Z''|``; any other value (``"payload"``) takes the
        payload's ``|Z'' + z''|``.
    whole : bool, optional
        If True, search from the impact to the end of ``r`` instead of the first bounce
        (:func:`first_bounce`); default False.

    Returns
    -------
    float
        Time [s] of the sample with the largest absolute acceleration [m/s^2], minus
        ``t_impact``.
    """
    sel, t_imp = _in_bounce(r)
    if whole:
        sel = r.t >= t_imp
    acc = r.Zddot if body == "container" else r.payload_acceleration
    return float(r.t[np.argmax(np.where(sel, np.abs(acc), -np.inf))]) - t_imp


def kinetic_min_time(r) -> float:
    """Time [s after impact] of the lowest total kinetic energy during the first contact.

    The window is the impact itself, touchdown to the first lift-off (the paper: "the first
    acceleration stage right after impact"): over the whole first bounce the lowest kinetic
    energy is the container's apex in flight, which says nothing about the impact.

    Parameters
    ----------
    r : DropResult
        A computed drop, e.g. :func:`run`.

    Returns
    -------
    float
        Time [s] of the sample with the lowest ``energy["kinetic"]`` [J] in
        ``[t_impact, t_lift]`` (:func:`first_bounce`), minus ``t_impact``.
    """
    sel, t_imp = _in_contact(r)
    return float(r.t[np.argmin(np.where(sel, r.energy["kinetic"], np.inf))]) - t_imp


def potential_max_time(r) -> float:
    """Time [s after impact] of the highest potential energy (gravity + springs + shell +
    wall) during the first contact (the window of :func:`kinetic_min_time`).

    Parameters
    ----------
    r : DropResult
        A computed drop, e.g. :func:`run`.

    Returns
    -------
    float
        Time [s] of the sample with the highest ``energy["gravity"] + energy["springs"] +
        energy["shell"] + energy["wall"]`` [J] in ``[t_impact, t_lift]``
        (:func:`first_bounce`), minus ``t_impact``.
    """
    sel, t_imp = _in_contact(r)
    E = r.energy
    pot = E["gravity"] + E["springs"] + E["shell"] + E["wall"]
    return float(r.t[np.argmax(np.where(sel, pot, -np.inf))]) - t_imp


def _claim(measure, preset: str, variant: str, readings, **kw) -> Claim:
    """A claim whose value is ``measure(run)`` [its unit] on the preset and its readings
    (with a payload, the consistent variant's also under the wall-law readings,
    :data:`decel.paper.claims.walls.WALL_READINGS`)."""
    if presets[preset].payload:
        readings = with_wall_readings(readings, variant)
    return Claim(
        compute=lambda: measure(run(preset, variant)),
        readings=tuple(Reading(name=name, compute=lambda ch=change: measure(
            run(preset, variant, ch(presets[preset])))) for name, change in readings),
        variant=variant, chapter=CHAPTER, **kw)


def _lag(body: str, ref):
    return lambda r: _MS * (peak_time(r, body) - ref(r))


def _variant_claims(variant: str) -> list[Claim]:
    eb = "energy-balance"
    sfx = "" if variant == "consistent" else "-paper"
    tag = f"preset energy-balance, {variant} variant"
    contact = "in the first contact (impact to first lift-off)"
    lag = (f"[ms], {tag}; printed: no lag (tolerance {LAG_TOL:g} ms)")
    where1q = 'text of Fig. "diffgeomfluid1q"'
    cell = "energy-balance example"
    return [
        _claim(lambda r: _MS * stage1_end(r), eb, variant, READINGS,
               id=f"eb-stage1-end{sfx}", quantity="end of stage 1: last time after impact, in "
               "the first bounce, at which the ground channels (Stokes + Rayleigh + ground "
               f"Coulomb + release) dissipate faster than the payload channels; {tag}",
               printed=15.0, unit="ms", where="text after Fig. theoryexp3concrete2 "
               "('in the first 15 ms ... visco-plastic')", rtol=STAGE_RTOL,
               statement="stage1-15ms", cell=cell),
        _claim(lambda r: _PCT * ground_share(r), eb, variant, READINGS,
               id=f"eb-stage1-share{sfx}", quantity="share of the ground channels in the "
               f"energy dissipated in the first 15 ms after impact; {tag}", printed=DOMINANT,
               unit="%", kind="at least", where="text after Fig. theoryexp3concrete2",
               statement="stage1-dominated", cell=cell,
               criterion="'dominated' read as more than half: share >= 50 %",
               vacuous=lambda: payload_still(run(eb, variant))),
        _claim(lambda r: _MS * stage2_duration(r), eb, variant, READINGS,
               id=f"eb-stage2-duration{sfx}", quantity="stage-2 duration: from the end of "
               "stage 1 until 90 % of the energy dissipated from then to 0.5 s is dissipated "
               f"(0 if nothing is); {tag}", printed=60.0, unit="ms",
               where="text after Fig. theoryexp3concrete2 ('longer (~60 ms)')",
               rtol=STAGE_RTOL,
               change="duration read as the e-folding (63 %) time instead of the 90 % time",
               compute_changed=lambda: _MS * stage2_duration(run(eb, variant), EFOLD_FRACTION),
               statement="stage2-60ms", cell=cell),
        _claim(lambda r: _PCT * stage2_payload_share(r), eb, variant, READINGS,
               id=f"eb-stage2-share{sfx}", quantity="share of the payload channels ('regular "
               "friction') in the energy dissipated from the end of stage 1 to 0.5 s; "
               f"{tag}", printed=DOMINANT, unit="%", kind="at least",
               where="text after Fig. theoryexp3concrete2", statement="stage2-dominated",
               cell=cell, criterion="'dominated' read as more than half: share >= 50 %"),
        _claim(lambda r: _MS * peak_time(r, whole=True), eb, variant, READINGS,
               id=f"eb-peak-in-stage1{sfx}", quantity="time after impact of the largest "
               f"container |Z''| of the whole drop (to 0.5 s); {tag}", printed=15.0,
               unit="ms", kind="at most", where="text after Fig. theoryexp3concrete2 ('the "
               "acceleration picks to its maximum value')", statement="peak-in-stage1",
               cell=cell, criterion="the peak falls in the first 15 ms"),
        _claim(_lag("container", kinetic_min_time), eb, variant, READINGS,
               id=f"eb-Z-peak-at-KE-min{sfx}", quantity="lag t(largest container |Z''|) - "
               f"t(lowest total kinetic energy {contact}) {lag}", printed=0.0,
               unit="ms", where=where1q, rtol=LAG_TOL, statement="peaks-at-KE-min",
               cell="container"),
        _claim(_lag("payload", kinetic_min_time), eb, variant, READINGS,
               id=f"eb-z-peak-at-KE-min{sfx}", quantity="lag t(largest payload |Z''+z''|) - "
               f"t(lowest total kinetic energy {contact}) {lag}", printed=0.0,
               unit="ms", where=where1q, rtol=LAG_TOL, statement="peaks-at-KE-min",
               cell="payload"),
        _claim(_lag("container", potential_max_time), eb, variant, READINGS,
               id=f"eb-Z-peak-at-U-max{sfx}", quantity="lag t(largest container |Z''|) - "
               f"t(highest potential energy gravity + springs + shell + wall {contact}) {lag}",
               printed=0.0, unit="ms", where=where1q, rtol=LAG_TOL,
               statement="peaks-at-U-max", cell="container"),
        _claim(_lag("payload", potential_max_time), eb, variant, READINGS,
               id=f"eb-z-peak-at-U-max{sfx}", quantity="lag t(largest payload |Z''+z''|) - "
               f"t(highest potential energy gravity + springs + shell + wall {contact}) {lag}",
               printed=0.0, unit="ms", where=where1q, rtol=LAG_TOL,
               statement="peaks-at-U-max", cell="payload"),
    ]


def _empty_claims() -> list[Claim]:
    tag = "empty container of Fig. justsphere (preset empty-concrete; variants agree)"
    empty = "empty-concrete"
    cell = "empty container (Fig. justsphere)"
    return [
        _claim(lambda r: _MS * stage1_end(r), empty, "consistent", _EMPTY_READINGS,
               id="eb-empty-stage1-end", quantity=f"end of stage 1 as in eb-stage1-end; {tag}",
               printed=15.0, unit="ms", where="text after Fig. theoryexp3concrete2",
               rtol=STAGE_RTOL, statement="stage1-15ms", cell=cell),
        _claim(lambda r: _MS * stage2_duration(r), empty, "consistent", _EMPTY_READINGS,
               id="eb-empty-stage2-duration", quantity="stage-2 duration as in "
               f"eb-stage2-duration; {tag}", printed=60.0, unit="ms",
               where="text after Fig. theoryexp3concrete2", rtol=STAGE_RTOL,
               change="duration read as the e-folding (63 %) time instead of the 90 % time",
               compute_changed=lambda: _MS * stage2_duration(run(empty, "consistent"),
                                                             EFOLD_FRACTION),
               statement="stage2-60ms", cell=cell),
    ]


def claims() -> list[Claim]:
    """The chapter's claims: the energy-balance example in both variants, then the empty
    container of Fig. "justsphere".

    Returns
    -------
    list of Claim
        Twenty claims (chapter ``CHAPTER``): nine for the preset ``"energy-balance"`` in the
        consistent variant, the same nine for the paper variant (ids ending ``-paper``),
        then two for ``"empty-concrete"``; times in [ms], shares in [%]. Nothing is computed
        until a claim is evaluated.

    Examples
    --------
    >>> cs = claims()
    >>> cs[0].id, cs[0].printed, cs[0].unit, len(cs)
    ('eb-stage1-end', 15.0, 'ms', 20)
    """
    return _variant_claims("consistent") + _variant_claims("paper") + _empty_claims()
