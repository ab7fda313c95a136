"""The paper's numeric claims, one module per chapter, each defining ``claims()``.

:mod:`~decel.paper.claims.part1` (shell, contact, exact solutions, suspension, linearization,
the first drop), then the part II chapters :mod:`~decel.paper.claims.concrete`,
:mod:`~decel.paper.claims.energy_balance`, :mod:`~decel.paper.claims.phase_locking` and
:mod:`~decel.paper.claims.ground_types`. :func:`all_claims` joins them in that order; the
statuses come from :meth:`decel.paper.ledger.Claim.evaluate`.
"""

from __future__ import annotations

from decel.paper.claims import concrete, energy_balance, ground_types, part1, phase_locking
from decel.paper.ledger import Claim, Ledger

__all__ = ["all_claims", "LEDGER"]

#: the chapter modules, in the order of the ledger
CHAPTERS = (part1, concrete, energy_balance, phase_locking, ground_types)


def all_claims() -> list[Claim]:
    """Every claim of the ledger, in the order of the paper.

    Returns
    -------
    list of Claim
        The ``claims()`` of each module of ``CHAPTERS``, joined in that order (nothing is
        evaluated).
    """
    return [c for chapter in CHAPTERS for c in chapter.claims()]


#: the ledger of every claim (``decel.claims``); evaluated when first asked
LEDGER = Ledger(all_claims)
