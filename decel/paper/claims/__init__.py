"""The paper's numeric claims, one module per chapter, each defining ``claims()``.

:mod:`~decel.paper.claims.part1` (shell, contact, exact solutions, suspension, linearization,
the first drop), then the part II chapters :mod:`~decel.paper.claims.concrete`,
:mod:`~decel.paper.claims.energy_balance`, :mod:`~decel.paper.claims.phase_locking` and
:mod:`~decel.paper.claims.ground_types`. :func:`all_claims` joins them in that order; the
statuses come from :meth:`decel.paper.ledger.Claim.evaluate`.
"""

from __future__ import annotations

from types import ModuleType

from decel import chapters
from decel.paper.claims import concrete, energy_balance, ground_types, part1, phase_locking
from decel.paper.ledger import Claim, Ledger

__all__ = ["all_claims", "chapter_modules", "LEDGER"]

#: every claims module of the package (the registry orders them)
_MODULES = (part1, concrete, energy_balance, phase_locking, ground_types)


def chapter_modules() -> tuple[ModuleType, ...]:
    """The claims modules in the order of the book's registry (each once).

    Returns
    -------
    tuple of module
        The modules named by the ``claims`` fields of ``decel/chapters.toml``, in the
        order of their first mention (:func:`decel.chapters.modules`).
    """
    return chapters.modules("claims", _MODULES)


def all_claims() -> list[Claim]:
    """Every claim of the ledger, in the order of the paper.

    Returns
    -------
    list of Claim
        The ``claims()`` of each module of :func:`chapter_modules`, joined in that order
        (nothing is evaluated). Each claim's chapter is one whose registry entry names the
        module that made it.
    """
    out = []
    for module in chapter_modules():
        for c in module.claims():
            named = chapters.get(c.chapter).claims
            if module.__name__ not in named:
                raise ValueError(f"claim {c.id!r} of {module.__name__}: its chapter "
                                 f"{c.chapter!r} names the claims modules {list(named)} in "
                                 f"decel/chapters.toml")
            out.append(c)
    return out


#: the ledger of every claim (``decel.claims``); evaluated when first asked
LEDGER = Ledger(all_claims)
