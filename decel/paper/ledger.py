"""The ledger of the paper's numeric claims: printed value, where, how it is recomputed.

Each :class:`Claim` names the function that recomputes the printed number from the
paper's own inputs. Its status is *computed* by :meth:`Claim.evaluate`, never typed in:

- ``"reproduced"``: the recomputed value agrees with the printed one within ``rtol``
  (for ``kind="at least"`` / ``"at most"``: the bound holds);
- ``"reproduced with a named change"``: it does not, but the claim's ``change`` -- one
  explicit, named alteration of an input (e.g. another thickness) -- makes it agree;
- ``"degenerate"``: it agrees, but only because the model makes it an identity (its
  ``vacuous`` check, computed from the same run, says why: e.g. a payload that never moves
  relative to its container "coincides" with it); never counted as reproduced;
- ``"contradicted"``: neither agrees;
- ``"cannot check"``: the paper does not give what the computation needs (``missing``).

Beside the status each claim carries what it stands on: its ``basis`` (:data:`BASES`: the
paper's printed inputs, the book's own fitted models, or a fitted free scale), its
``criterion`` (what agreement means, stated next to the claim), and its robustness to the
readings the paper leaves open (:data:`ROBUSTNESS`: every alternative :class:`Reading` is
evaluated and a reading that flips the verdict is named).

A row of the ledger is one computed number; a **statement** of the paper can have several
(the two model variants, the cells of a table, the drops it is judged on).
:func:`statements` groups the rows by ``statement`` and gives each statement one status per
model variant: the book's headline counts statements, not rows.

``decel.claims`` is the :class:`Ledger` of all claims; ``decel.claims.evaluate()`` returns
one :class:`ClaimResult` per claim (the book's reproduction report is rendered from it).
Claims are evaluated when asked, never at import.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Iterator, Mapping, Sequence
from dataclasses import dataclass
from types import MappingProxyType

from decel import chapters

__all__ = ["Claim", "ClaimResult", "Ledger", "Reading", "StatementResult", "statements",
           "STATUSES", "BASES", "ROBUSTNESS", "VARIANT_COLUMNS"]

STATUSES = ("reproduced", "reproduced with a named change", "degenerate", "contradicted",
            "cannot check")
#: what a claim's verdict stands on -> what that means
BASES = MappingProxyType({
    "printed inputs": "computed from the paper's printed inputs (and the readings stated)",
    "fitted model": "judged through the book's own fitted models (the paper gives none)",
    "fitted scale": "agrees only with a free scale fitted to the printed numbers",
})
#: how the verdict fares under the alternative readings of the paper's open inputs
ROBUSTNESS = ("robust", "reading-dependent", "not assessed")
#: the model variants a statement is judged in ("" for a statement without one)
VARIANT_COLUMNS = ("consistent", "paper")
_KINDS = ("value", "at least", "at most")
_VARIANTS = ("", *VARIANT_COLUMNS)
#: order in which a statement's rows decide its status: the first status found wins
_STATEMENT_ORDER = ("contradicted", "cannot check", "degenerate",
                    "reproduced with a named change", "reproduced")


@dataclass(frozen=True, kw_only=True)
class Reading:
    """An alternative reading of an input the paper leaves open, and the claim's value under it.

    Attributes
    ----------
    name : str
        What is read differently (e.g. ``"K read as the sqrt(e) coefficient a"``).
    compute : callable
        Function of no arguments returning the claim's value under this reading [the
        claim's ``unit``].
    """

    name: str
    compute: Callable[[], float]


@dataclass(frozen=True)
class ClaimResult:
    """The evaluation of one claim (values in the claim's ``unit``).

    Attributes
    ----------
    id : str
        The claim's short unique name.
    printed : float
        The printed value [``unit``].
    computed : float or None
        The recomputed value [``unit``]; None when the claim cannot be checked.
    changed : float or None
        The value under the claim's named change [``unit``]; None unless the computed
        value disagrees and the claim has a change.
    status : str
        One of :data:`STATUSES`, derived by :meth:`Claim.evaluate`.
    unit : str
        The unit of ``printed``, ``computed`` and ``changed`` (e.g. ``"ms"``, ``"g"``,
        ``"-"``).
    where : str
        The place the value is printed (section, equation, figure or table label).
    quantity : str
        What the number is.
    change : str
        The named change of an input ("" if none).
    missing : str
        What the paper does not give ("" unless the claim cannot be checked).
    chapter : str
        The book chapter that discusses the claim.
    statement : str
        The printed statement this row belongs to (:func:`statements`).
    cell : str
        Which part of the statement the row is (a table cell, a drop; "" if the only one).
    variant : str
        ``"consistent"``, ``"paper"`` or "" (no model variant).
    basis : str
        One of :data:`BASES`.
    criterion : str
        What agreement means for this claim, in words.
    vacuity : str
        Why the agreement is an identity of the model ("" unless ``status`` is
        ``"degenerate"``).
    robustness : str
        One of :data:`ROBUSTNESS`.
    flipped_by : tuple of str
        The readings under which the verdict (agrees or not) turns over.
    readings : tuple of (str, float)
        Each alternative reading's name and value [``unit``].
    """

    id: str
    printed: float
    computed: float | None
    changed: float | None
    status: str
    unit: str
    where: str
    quantity: str
    change: str
    missing: str
    chapter: str
    statement: str = ""
    cell: str = ""
    variant: str = ""
    basis: str = "printed inputs"
    criterion: str = ""
    vacuity: str = ""
    robustness: str = "not assessed"
    flipped_by: tuple[str, ...] = ()
    readings: tuple[tuple[str, float], ...] = ()


@dataclass(frozen=True, kw_only=True)
class Claim:
    """One numeric claim of the paper.

    id : short unique name; quantity : what the number is; printed : the printed value (in
    ``unit``); where : the place it is printed (section, equation, figure or table label);
    compute : function of no arguments returning the recomputed value in ``unit`` (None when
    the paper does not give what it needs, then ``missing`` says what); rtol : relative
    tolerance of agreement [-] (the printed precision, e.g. 0.05 for "about"); kind :
    ``"value"``, ``"at least"`` or ``"at most"`` (the printed number is a bound the computed
    one must satisfy); change / compute_changed : a named change of an input and the value
    under it; chapter : the book chapter that discusses it.

    Attributes
    ----------
    id : str
        Short unique name of the claim.
    quantity : str
        What the number is.
    printed : float
        The printed value [``unit``].
    unit : str
        Unit of ``printed`` and of the computed values (e.g. ``"ms"``, ``"g"``, ``"-"``).
    where : str
        The place the value is printed (section, equation, figure or table label).
    compute : callable or None
        Function of no arguments returning the recomputed value [``unit``]; None when the
        paper does not give what it needs (then ``missing`` must say what).
    rtol : float
        Relative tolerance of agreement [-], > 0; default 0.01. For a printed value of 0
        it is an absolute tolerance [``unit``]; unused for the bounds ``"at least"`` and
        ``"at most"``.
    kind : str
        ``"value"`` (default), ``"at least"`` or ``"at most"``.
    change : str
        A named change of an input ("" for none); set together with ``compute_changed``.
    compute_changed : callable or None
        Function of no arguments returning the value under ``change`` [``unit``].
    missing : str
        What the paper does not give ("" if the claim can be computed).
    chapter : str
        Key of the book chapter that discusses the claim (a key of
        :mod:`decel.chapters`, e.g. ``"energy_balance"``; "" if none).
    statement : str
        The id of the printed statement this claim is one number of ("" for its own id):
        the two variants of one sentence, the cells of one table share it.
    cell : str
        Which part of the statement this claim is ("" if the only one).
    variant : str
        ``"consistent"``, ``"paper"`` or "" (default: no model variant).
    basis : str
        One of :data:`BASES`; default ``"printed inputs"``.
    criterion : str
        What agreement means, in words; "" (default) derives it from ``kind``, ``printed``,
        ``rtol`` and ``unit`` (:attr:`criterion_text`).
    vacuous : callable or None
        Function of no arguments returning why an agreement would be an identity of the
        model ("" if it is not); an agreeing claim whose check returns a reason is
        ``"degenerate"``.
    readings : tuple of Reading
        Alternative readings of the inputs the paper leaves open (default none: robustness
        ``"not assessed"``).

    Raises
    ------
    ValueError
        For an unknown ``kind``, ``variant`` or ``basis``, ``compute`` None without
        ``missing``, ``change`` without ``compute_changed`` or the other way round, or
        ``rtol`` not > 0.
    """

    id: str
    quantity: str
    printed: float
    unit: str
    where: str
    compute: Callable[[], float] | None
    rtol: float = 0.01
    kind: str = "value"
    change: str = ""
    compute_changed: Callable[[], float] | None = None
    missing: str = ""
    chapter: str = ""
    statement: str = ""
    cell: str = ""
    variant: str = ""
    basis: str = "printed inputs"
    criterion: str = ""
    vacuous: Callable[[], str] | None = None
    readings: tuple[Reading, ...] = ()

    def __post_init__(self) -> None:
        if self.kind not in _KINDS:
            raise ValueError(f"kind = {self.kind!r}: unknown; expected one of {_KINDS}")
        if self.variant not in _VARIANTS:
            raise ValueError(f"variant = {self.variant!r}: unknown; expected one of "
                             f"{_VARIANTS}")
        if self.basis not in BASES:
            raise ValueError(f"basis = {self.basis!r}: unknown; expected one of "
                             f"{tuple(BASES)}")
        if not all(isinstance(r, Reading) for r in self.readings):
            raise ValueError(f"claim {self.id!r}: readings must be Reading objects")
        if self.compute is None and not self.missing:
            raise ValueError(f"claim {self.id!r}: compute is None but missing is not stated")
        if (self.compute_changed is None) != (not self.change):
            raise ValueError(f"claim {self.id!r}: change and compute_changed go together")
        if not self.rtol > 0.0:
            raise ValueError(f"rtol [-] = {self.rtol!r}: must be > 0")
        if self.chapter:
            chapters.get(self.chapter)  # a key of the book's registry, or a ValueError

    def agrees(self, value: float) -> bool:
        """Whether ``value`` (in ``unit``) satisfies the claim.

        Parameters
        ----------
        value : float
            A computed value [``unit``].

        Returns
        -------
        bool
            False for a non-finite ``value``; for ``kind="at least"`` / ``"at most"``,
            whether ``value >= printed`` / ``value <= printed``; else whether
            ``|value - printed| <= rtol |printed|`` (``|value| <= rtol`` if ``printed`` is
            0).
        """
        if not math.isfinite(value):
            return False
        if self.kind == "at least":
            return value >= self.printed
        if self.kind == "at most":
            return value <= self.printed
        if self.printed == 0.0:
            return abs(value) <= self.rtol
        return abs(value - self.printed) <= self.rtol * abs(self.printed)

    @property
    def criterion_text(self) -> str:
        """What agreement means: ``criterion`` if given, else derived from ``kind``,
        ``printed``, ``rtol`` and ``unit``."""
        if self.criterion:
            return self.criterion
        unit = "" if self.unit == "-" else f" {self.unit}"
        if self.kind == "at least":
            return f">= {self.printed:g}{unit}"
        if self.kind == "at most":
            return f"<= {self.printed:g}{unit}"
        if self.printed == 0.0:
            return f"|x| <= {self.rtol:g}{unit}"
        return f"within {100.0 * self.rtol:g} % of {self.printed:g}{unit}"

    def evaluate(self) -> ClaimResult:
        """Recompute the claim and derive its status.

        Calls ``compute`` (and, if its value disagrees, ``compute_changed``); whatever they
        raise propagates.

        Returns
        -------
        ClaimResult
            The printed and computed values [``unit``] and the status: ``"cannot check"``
            without ``compute``, ``"reproduced"`` if the computed value agrees,
            ``"reproduced with a named change"`` if only the changed one does, else
            ``"contradicted"``.
        """
        computed = changed = None
        vacuity, robustness, flipped, values = "", "not assessed", (), ()
        if self.compute is None:
            status = "cannot check"
        else:
            computed = float(self.compute())
            agrees = self.agrees(computed)
            if agrees:
                status = "reproduced"
                vacuity = self.vacuous() if self.vacuous is not None else ""
                if vacuity:
                    status = "degenerate"
            else:
                status = "contradicted"
                if self.compute_changed is not None:
                    changed = float(self.compute_changed())
                    if self.agrees(changed):
                        status = "reproduced with a named change"
            if self.readings:
                values = tuple((r.name, float(r.compute())) for r in self.readings)
                flipped = tuple(name for name, x in values if self.agrees(x) != agrees)
                robustness = "reading-dependent" if flipped else "robust"
        return ClaimResult(
            id=self.id, printed=self.printed, computed=computed, changed=changed,
            status=status, unit=self.unit, where=self.where, quantity=self.quantity,
            change=self.change, missing=self.missing, chapter=self.chapter,
            statement=self.statement or self.id, cell=self.cell, variant=self.variant,
            basis=self.basis, criterion=self.criterion_text, vacuity=vacuity,
            robustness=robustness, flipped_by=flipped, readings=values,
        )


class Ledger(Sequence):
    """An ordered, read-only collection of claims, looked up by index or by ``id``.

    Parameters
    ----------
    factory : callable
        Function of no arguments returning the claims (a sequence of :class:`Claim`); it is
        called once, on first access, so nothing is computed when the ledger is made.

    Raises
    ------
    ValueError
        On first access, if two claims share an ``id``.
    KeyError
        On lookup of an unknown ``id``.
    """

    def __init__(self, factory: Callable[[], Sequence[Claim]]):
        self._factory = factory
        self._claims: tuple[Claim, ...] | None = None

    def _all(self) -> tuple[Claim, ...]:
        if self._claims is None:
            claims = tuple(self._factory())
            ids = [c.id for c in claims]
            dupes = sorted({i for i in ids if ids.count(i) > 1})
            if dupes:
                raise ValueError(f"duplicate claim ids: {dupes}")
            self._claims = claims
        return self._claims

    def __len__(self) -> int:
        return len(self._all())

    def __getitem__(self, key):
        if isinstance(key, str):
            for c in self._all():
                if c.id == key:
                    return c
            raise KeyError(f"claim {key!r}: unknown; known: {[c.id for c in self._all()]}")
        return self._all()[key]

    def __iter__(self) -> Iterator[Claim]:
        return iter(self._all())

    def evaluate(self, chapter: str | None = None) -> list[ClaimResult]:
        """Evaluate every claim (or those of one ``chapter``).

        Parameters
        ----------
        chapter : str or None, optional
            Keep only the claims of this book chapter (a key of :mod:`decel.chapters`; an
            unknown key is a ``ValueError``); None (default) for all.

        Returns
        -------
        list of ClaimResult
            One result per claim kept, in the ledger's order (:meth:`Claim.evaluate`).
        """
        if chapter is not None:
            chapters.get(chapter)  # a key of the book's registry, or a ValueError naming it
        return [c.evaluate() for c in self._all() if chapter is None or c.chapter == chapter]

    def __repr__(self) -> str:
        return f"Ledger({len(self)} claims)"


@dataclass(frozen=True)
class StatementResult:
    """One printed statement of the paper, judged: its rows and one status per variant.

    Attributes
    ----------
    id : str
        The statement's id (the ``statement`` of its rows).
    where : str
        Where it is printed (its first row's ``where``).
    rows : tuple of ClaimResult
        Its evaluated rows, in ledger order.
    status : mapping of str to str
        Status per model variant (:data:`VARIANT_COLUMNS`): the rows of that variant and the
        variant-free rows decide it, the first of ``contradicted``, ``cannot check``,
        ``degenerate``, ``reproduced with a named change``, ``reproduced`` found among them.
        A variant none of its rows is judged in is absent.
    basis : str
        The least direct basis among its rows (:data:`BASES`).
    robustness : str
        ``"reading-dependent"`` if a reading flips any row, ``"robust"`` if every row was
        assessed and none flipped, else ``"not assessed"``.
    flipped_by : tuple of str
        The readings that flip a row, each once.
    """

    id: str
    where: str
    rows: tuple[ClaimResult, ...]
    status: Mapping[str, str]
    basis: str
    robustness: str
    flipped_by: tuple[str, ...]


def _decide(statuses: Sequence[str]) -> str:
    return next(s for s in _STATEMENT_ORDER if s in statuses)


def statements(results: Sequence[ClaimResult]) -> list[StatementResult]:
    """Group evaluated rows into the paper's statements (see :class:`StatementResult`).

    Parameters
    ----------
    results : sequence of ClaimResult
        Evaluated claims (:meth:`Ledger.evaluate`).

    Returns
    -------
    list of StatementResult
        One per distinct ``statement``, in the order of its first row.

    Examples
    --------
    >>> a = Claim(id="x", quantity="q", printed=1.0, unit="-", where="w",
    ...           compute=lambda: 1.0, variant="consistent")
    >>> b = Claim(id="x-paper", statement="x", quantity="q", printed=1.0, unit="-",
    ...           where="w", compute=lambda: 2.0, variant="paper")
    >>> [dict(s.status) for s in statements([a.evaluate(), b.evaluate()])]
    [{'consistent': 'reproduced', 'paper': 'contradicted'}]
    """
    groups: dict[str, list[ClaimResult]] = {}
    for r in results:
        groups.setdefault(r.statement or r.id, []).append(r)
    out = []
    order = tuple(BASES)
    for sid, rows in groups.items():
        status = {}
        for v in VARIANT_COLUMNS:
            mine = [r.status for r in rows if r.variant in ("", v)]
            if mine and (any(r.variant == v for r in rows)
                         or not any(r.variant for r in rows)):
                status[v] = _decide(mine)
        basis = max((r.basis for r in rows), key=order.index)
        flipped = tuple(dict.fromkeys(n for r in rows for n in r.flipped_by))
        if flipped:
            robust = "reading-dependent"
        elif all(r.robustness == "robust" for r in rows):
            robust = "robust"
        else:
            robust = "not assessed"
        out.append(StatementResult(id=sid, where=rows[0].where, rows=tuple(rows),
                                   status=MappingProxyType(status), basis=basis,
                                   robustness=robust, flipped_by=flipped))
    return out
