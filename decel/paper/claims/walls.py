"""Wall-law readings: how a claim whose number involves a payload-wall strike moves with the
wall law the paper does not give.

The default wall (:class:`decel.model.params.DropParams`: the ``"restitution"`` law, e =
0.5, ``k_wall`` = 1e6 N/m) is the claim's computed value. Each reading changes one thing at a
time: the restitution to 0.2 or 0.8, the contact stiffness to x0.1 or x10, or the book's
earlier Hunt-Crossley wall (:data:`decel.contact.wall.BOOK_WALL`), so a verdict that turns
over under a plausible wall says so in the ledger's robustness column. The readings apply to
the consistent variant only (the paper's variant has no wall).
"""

from __future__ import annotations

from collections.abc import Callable

from decel.contact.wall import WALL_ALTERNATIVES
from decel.model.params import DropParams

__all__ = ["WALL_READINGS", "WALL_LABELS", "with_wall_readings"]

#: the readings' names in the ledger, per key of :data:`~decel.contact.wall.WALL_ALTERNATIVES`
WALL_LABELS = {
    "restitution 0.2": "wall restitution 0.2 (default 0.5)",
    "restitution 0.8": "wall restitution 0.8 (default 0.5)",
    "stiffness x0.1": "wall stiffness x0.1 (1e5 N/m; default 1e6)",
    "stiffness x10": "wall stiffness x10 (1e7 N/m; default 1e6)",
    "book's Hunt-Crossley": "the book's earlier wall (Hunt-Crossley, c_wall = 1e5 N s/m^2)",
}


def _change(key: str) -> Callable[[DropParams], DropParams]:
    def change(p: DropParams) -> DropParams:
        return p.replace(**WALL_ALTERNATIVES[key])
    return change


#: ``(name, change)`` pairs, one per entry of :data:`decel.contact.wall.WALL_ALTERNATIVES`
WALL_READINGS: tuple[tuple[str, Callable[[DropParams], DropParams]], ...] = tuple(
    (WALL_LABELS[key], _change(key)) for key in WALL_ALTERNATIVES)


def with_wall_readings(readings, variant: str) -> tuple:
    """``readings`` followed by :data:`WALL_READINGS` for the consistent variant.

    Parameters
    ----------
    readings : sequence of (str, callable)
        A chapter's own readings, ``(name, change)`` pairs.
    variant : str
        ``"consistent"`` (the wall readings are added) or ``"paper"`` (no wall: unchanged).

    Returns
    -------
    tuple of (str, callable)
        The readings to evaluate.

    Examples
    --------
    >>> len(with_wall_readings((), "consistent")), len(with_wall_readings((), "paper"))
    (5, 0)
    """
    return tuple(readings) + (WALL_READINGS if variant == "consistent" else ())
