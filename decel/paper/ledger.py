"""The ledger of the paper's numeric claims: printed value, where, how it is recomputed.

Each :class:`Claim` names the function that recomputes the printed number from the
paper's own inputs. Its status is *computed* by :meth:`Claim.evaluate`, never typed in:

- ``"reproduced"``: the recomputed value agrees with the printed one within ``rtol``
  (for ``kind="at least"`` / ``"at most"``: the bound holds);
- ``"reproduced with a named change"``: it does not, but the claim's ``change`` -- one
  explicit, named alteration of an input (e.g. another thickness) -- makes it agree;
- ``"contradicted"``: neither agrees;
- ``"cannot check"``: the paper does not give what the computation needs (``missing``).

``decel.claims`` is the :class:`Ledger` of all claims; ``decel.claims.evaluate()`` returns
one :class:`ClaimResult` per claim (the book's reproduction report is rendered from it).
Claims are evaluated when asked, never at import.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Iterator, Sequence
from dataclasses import dataclass

__all__ = ["Claim", "ClaimResult", "Ledger", "STATUSES"]

STATUSES = ("reproduced", "reproduced with a named change", "contradicted", "cannot check")
_KINDS = ("value", "at least", "at most")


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
        The book chapter that discusses the claim ("" if none).

    Raises
    ------
    ValueError
        For an unknown ``kind``, ``compute`` None without ``missing``, ``change`` without
        ``compute_changed`` or the other way round, or ``rtol`` not > 0.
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

    def __post_init__(self) -> None:
        if self.kind not in _KINDS:
            raise ValueError(f"kind = {self.kind!r}: unknown; expected one of {_KINDS}")
        if self.compute is None and not self.missing:
            raise ValueError(f"claim {self.id!r}: compute is None but missing is not stated")
        if (self.compute_changed is None) != (not self.change):
            raise ValueError(f"claim {self.id!r}: change and compute_changed go together")
        if not self.rtol > 0.0:
            raise ValueError(f"rtol [-] = {self.rtol!r}: must be > 0")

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
        if self.compute is None:
            status = "cannot check"
        else:
            computed = float(self.compute())
            if self.agrees(computed):
                status = "reproduced"
            else:
                status = "contradicted"
                if self.compute_changed is not None:
                    changed = float(self.compute_changed())
                    if self.agrees(changed):
                        status = "reproduced with a named change"
        return ClaimResult(
            id=self.id, printed=self.printed, computed=computed, changed=changed,
            status=status, unit=self.unit, where=self.where, quantity=self.quantity,
            change=self.change, missing=self.missing, chapter=self.chapter,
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
            Keep only the claims of this book chapter; None (default) for all.

        Returns
        -------
        list of ClaimResult
            One result per claim kept, in the ledger's order (:meth:`Claim.evaluate`).
        """
        return [c.evaluate() for c in self._all() if chapter is None or c.chapter == chapter]

    def __repr__(self) -> str:
        return f"Ledger({len(self)} claims)"
