"""The paper's parameter sets, each with a note of how its ambiguous symbols were read.

``decel.presets`` is a read-only mapping ``name -> DropParams`` built from the factories
below on first access (nothing is computed at import). ``decel.presets.note(name)`` gives the
reading, ``decel.presets.source(name)`` the figure or passage it comes from.

Readings shared by all sets (the paper's symbols -> :class:`~decel.model.params.DropParams`):

- "epsilon" [N/m^(1/2)] of the figures is the thin-shell coefficient ``a`` of ``F_I`` (the
  ``sqrt(e)`` law); when a figure gives only epsilon, ``b = c = 0`` and there is no phase II
  (``e_c = inf``).
- Air drag ``B_a`` needs a drag coefficient the paper never gives: ``Ba = 0`` everywhere
 .
- The Rayleigh contact term ``B`` is never given a value: ``B = 0``.
- ``H`` is turned into the impact speed of a drag-free fall, ``V0 = sqrt(2 g H)``.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Iterator, Mapping
from dataclasses import dataclass
from functools import cache

from decel.contact import critical_deflection, force_coefficients
from decel.model.params import DropParams, impact_speed

__all__ = ["PRESETS", "Preset", "PresetMap", "UnknownPresetError", "PRINTED_SHELL",
           "CONTOUR_PANELS", "CONTOUR_K_RANGE", "CONTOUR_T_END"]

#: the container material and geometry as printed (Sec. "Container model")
PRINTED_SHELL = {
    "E": 4.75e7,  # Young's modulus [Pa] (70x below data-sheet acrylic)
    "rho": 1.19e3,  # density [kg/m^3]
    "nu": 0.35,  # Poisson ratio [-]
    "R": 0.12,  # polar radius R_par = 0.24 m / 2 [m]
    "h": 4.78e-3,  # wall thickness [m]
}


#: the four panels of Fig. "diffgeomfluid342534", clockwise from top left, as preset names
CONTOUR_PANELS = ("contour-eps3500-H1", "contour-eps3500-H10", "contour-eps6000-H10-damped",
                  "contour-eps6000-H1-damped")
CONTOUR_K_RANGE = (250.0, 5000.0)  # spring stiffness axis of the contour figure [N/m] (not printed)
CONTOUR_T_END = 0.15  # time axis of the contour figure [s] (not printed: the first oscillations)


class UnknownPresetError(KeyError, ValueError):
    """An unknown preset name (a ``KeyError`` for mappings, a ``ValueError`` for users).

    Parameters
    ----------
    message : str
        The error text (``args[0]``), naming the unknown preset and the known ones;
        ``str()`` of the error gives it unquoted.
    """

    def __str__(self) -> str:  # KeyError would quote the whole message
        return str(self.args[0])


@dataclass(frozen=True)
class Preset:
    """One parameter set: the parameters, the drop height H [m], its source and reading.

    Attributes
    ----------
    params : DropParams
        The drop (SI units, see :class:`~decel.model.params.DropParams`); its ``V0`` [m/s]
        is the impact speed of a drag-free fall from ``H``.
    H : float
        Drop height [m] behind ``params.V0`` (the paper does not print it for every set).
    source : str
        The figure or passage of the paper the set comes from.
    note : str
        How the paper's symbols were read for this set.
    """

    params: DropParams
    H: float
    source: str
    note: str


def _shell_contact() -> dict[str, float]:
    s = PRINTED_SHELL
    a, b, c = force_coefficients(E=s["E"], h=s["h"], R=s["R"], nu=s["nu"])
    return {"a": a, "b": b, "c": c, "e_c": critical_deflection(h=s["h"], nu=s["nu"])}


def _concrete_2m() -> Preset:
    H = 2.0  # drop height [m]
    p = DropParams(
        M=2.516 - 0.507, m=0.507, k=740.0, l0=0.09, l1=0.09, L0=PRINTED_SHELL["R"],
        K=61_340.0, alpha=5.02, A=4.98, delta=11.21, Delta=51.18, B=0.0, Ba=0.0,
        V0=impact_speed(H), **_shell_contact(),
    )
    note = (
        "Fitted set of the 2 m drop on concrete. 'M = 2.516 kg out of which the payload was "
        "m = 0.507 kg' is read as a container of M = 2.009 kg. The fitted 'K = 61,340 N/m' "
        "appears in no printed equation; it is read as a linear contact stiffness K e added "
        "to the shell force (whose a, b, c, e_c come from the printed E, h, R, nu). l0, l1 "
        "are not given for this drop: l0 = l1 = 0.09 m of the other examples. L0 = R = 0.12 m."
    )
    return Preset(p, H, "Figs. theoryexp3concrete, theoryexp3concrete2", note)


def _energy_balance() -> Preset:
    H = 2.0  # drop height [m] (not printed for this figure; the benchmark case)
    p = DropParams(
        M=1.0, m=0.5, k=1200.0, l0=0.09, l1=0.09, L0=0.15, a=6000.0, b=0.0, c=0.0,
        e_c=math.inf, alpha=0.5, delta=8.0, A=80.2, Delta=1.13, V0=impact_speed(H),
    )
    note = (
        "Energy-balance example (R = 0.127 m, M = 1 kg, m = 0.5 kg, l0 = l1 = 0.09 m, "
        "k = 1200 N/m, epsilon = 6000 N/m^(1/2) read as a, L0 = 0.15 m, alpha = 0.5 N s/m, "
        "delta = 8 N, A = 80.2 N s/m, Delta = 1.13 N). No drop height is printed: H = 2 m."
    )
    return Preset(p, H, "Figs. diffgeomfluid1q, diffgeomfluid12", note)


def _contour(eps: float, H: float, damped: bool) -> Callable[[], Preset]:
    def make() -> Preset:
        damping = dict(alpha=0.5, A=80.0, delta=8.0, Delta=400.0) if damped else dict(
            alpha=0.0, A=0.0, delta=0.0, Delta=0.0)
        p = DropParams(
            M=1.0, m=0.5, k=1200.0, l0=0.09, l1=0.09, L0=0.17, a=eps, b=0.0, c=0.0,
            e_c=math.inf, V0=impact_speed(H), **damping,
        )
        note = (
            f"Contour panel epsilon = {eps:g} N/m^(1/2), H = {H:g} m, "
            + ("alpha = 0.5 N s/m, A = 80 N s/m, delta = 8 N, Delta = 400 N." if damped
               else "no dissipation or drag.")
            + " M = 1 kg, m = 0.5 kg, l0 = l1 = 0.09 m, R = 1.4 l0, L0 = 0.17 m. The k axis "
            "range is not printed; k here is the energy-balance value 1200 N/m."
        )
        return Preset(p, H, "Fig. diffgeomfluid342534", note)

    return make


def _pingpong(H: float) -> Callable[[], Preset]:
    def make() -> Preset:
        p = DropParams(
            M=4.0, m=0.5, payload=False, L0=PRINTED_SHELL["R"], A=0.0, Delta=0.0,
            alpha=0.0, delta=0.0, V0=impact_speed(H), **_shell_contact(),
        )
        note = (
            "Fig. pingpongmodel: a 4 kg container of the printed material (E, h, R, nu), "
            f"no payload, no damping; H = {H:g} m (the text's {4.0 * 9.81 * H:.2f} J "
            "is M g H with M = 4 kg)."
        )
        return Preset(p, H, "Fig. pingpongmodel and its text", note)

    return make


def _eigen(k: float, M: float, label: str) -> Callable[[], Preset]:
    def make() -> Preset:
        p = DropParams(
            M=M, m=0.5, k=k, l0=0.09, l1=0.09, L0=0.15, a=6000.0, alpha=0.0, A=0.0,
            delta=0.0, Delta=0.0, V0=impact_speed(2.0),
        )
        note = (
            f"Eigenvalue figure {label}: k = {k:g} N/m, M = {M:g} kg, m = 0.5 kg, "
            "Delta = delta = 0; alpha and A are swept (0 ... 5 N s/m). epsilon, l0, l1 are "
            "not printed: a = 6000 N/m^(1/2) and l0 = l1 = 0.09 m of the energy-balance example."
            + (" The printed captions of A and C are identical." if label != "B" else "")
        )
        return Preset(p, 2.0, f"Fig. diffgeomfluid{label}", note)

    return make


def _empty_concrete() -> Preset:
    base = _concrete_2m()
    p = base.params.replace(payload=False, gap=0.005)
    note = (
        "Fig. justsphere prints no parameters: the concrete-2m container without payload, "
        "started 5 mm above the ground (the figure shows the last milliseconds before impact)."
    )
    return Preset(p, base.H, "Fig. justsphere", note)


_FACTORIES: dict[str, Callable[[], Preset]] = {
    "concrete-2m": _concrete_2m,
    "energy-balance": _energy_balance,
    "contour-eps3500-H1": _contour(3500.0, 1.0, False),
    "contour-eps3500-H10": _contour(3500.0, 10.0, False),
    "contour-eps6000-H1-damped": _contour(6000.0, 1.0, True),
    "contour-eps6000-H10-damped": _contour(6000.0, 10.0, True),
    "pingpong-4kg-H1": _pingpong(1.0),
    "pingpong-4kg-H1.5": _pingpong(1.5),
    "eigen-A": _eigen(1e4, 0.55, "A"),
    "eigen-B": _eigen(5e3, 2.0, "B"),
    "eigen-C": _eigen(1e4, 0.55, "C"),
    "empty-concrete": _empty_concrete,
}


class PresetMap(Mapping):
    """Read-only mapping ``name -> DropParams`` of the paper's parameter sets.

    Parameters
    ----------
    None
        ``PresetMap()`` takes no arguments: every instance maps the same names, in the order
        of the module's factories, and builds a set (once per process) when first asked.

    Raises
    ------
    UnknownPresetError
        On lookup (``presets[name]`` or a method below) of a name that is not a preset.
    """

    def _get(self, name: str) -> Preset:
        if name not in _FACTORIES:
            known = ", ".join(sorted(_FACTORIES))
            raise UnknownPresetError(f"preset {name!r}: unknown; known presets: {known}")
        return _build(name)

    def __getitem__(self, name: str) -> DropParams:
        return self._get(name).params

    def __iter__(self) -> Iterator[str]:
        return iter(_FACTORIES)

    def __len__(self) -> int:
        return len(_FACTORIES)

    def preset(self, name: str) -> Preset:
        """The whole :class:`Preset` (params, H, source, note).

        Parameters
        ----------
        name : str
            A preset name (a key of the mapping).

        Returns
        -------
        Preset
            The parameter set with its drop height [m], source and note.
        """
        return self._get(name)

    def note(self, name: str) -> str:
        """How the paper's symbols were read for this set.

        Parameters
        ----------
        name : str
            A preset name (a key of the mapping).

        Returns
        -------
        str
            The note of the set (:attr:`Preset.note`).
        """
        return self._get(name).note

    def source(self, name: str) -> str:
        """The figure or passage of the paper the set comes from.

        Parameters
        ----------
        name : str
            A preset name (a key of the mapping).

        Returns
        -------
        str
            The source of the set (:attr:`Preset.source`).
        """
        return self._get(name).source

    def __repr__(self) -> str:
        return f"PresetMap({', '.join(_FACTORIES)})"


@cache
def _build(name: str) -> Preset:
    return _FACTORIES[name]()


#: the paper's parameter sets (``decel.presets``); stateless, each set built when first asked
PRESETS = PresetMap()
