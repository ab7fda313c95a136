"""Validation helpers for the public boundary.

Every public function checks its inputs here, so each error names the argument, its unit
and the offending value in the same words.
"""

from __future__ import annotations

import math
from collections.abc import Iterable

__all__ = ["positive", "positive_or_inf", "nonnegative", "finite", "choice", "in_range"]


def _describe(name: str, unit: str, value: object) -> str:
    unit_txt = f" [{unit}]" if unit else ""
    return f"{name}{unit_txt} = {value!r}"


def _real(name: str, value: object, unit: str, need: str = "") -> float:
    """``float(value)``, or a ValueError saying it must be a real number (``need``: what
    else it must be, appended)."""
    try:
        return float(value)
    except (TypeError, ValueError):
        raise ValueError(f"{_describe(name, unit, value)}: must be a real number{need}"
                         ) from None


def finite(name: str, value: float, unit: str = "") -> float:
    """Return ``value`` as float, or raise ValueError if it is not a finite real number.

    Parameters
    ----------
    name : str
        Argument name used in the error message.
    value : float
        The value to check, in the unit ``unit``; anything ``float()`` accepts.
    unit : str, optional
        Unit of ``value``, printed in brackets in the error message (``""``: none).

    Returns
    -------
    float
        ``float(value)``, in the unit ``unit``.

    Raises
    ------
    ValueError
        If ``value`` is not a real number or is not finite.
    """
    x = _real(name, value, unit)
    if not math.isfinite(x):
        raise ValueError(f"{_describe(name, unit, value)}: must be finite")
    return x


def positive(name: str, value: float, unit: str = "") -> float:
    """Return ``value`` as float, or raise ValueError unless it is finite and > 0.

    Parameters
    ----------
    name : str
        Argument name used in the error message.
    value : float
        The value to check, in the unit ``unit``; anything ``float()`` accepts.
    unit : str, optional
        Unit of ``value``, printed in brackets in the error message (``""``: none).

    Returns
    -------
    float
        ``float(value)``, in the unit ``unit``.

    Raises
    ------
    ValueError
        If ``value`` is not a finite real number > 0.
    """
    x = finite(name, value, unit)
    if x <= 0.0:
        raise ValueError(f"{_describe(name, unit, value)}: must be > 0")
    return x


def positive_or_inf(name: str, value: float, unit: str = "", none: str = "none") -> float:
    """Return ``value`` as float, or raise ValueError unless it is > 0 or ``inf`` (a limit
    that may be absent).

    Parameters
    ----------
    name : str
        Argument name used in the error message.
    value : float
        The value to check, in the unit ``unit``; anything ``float()`` accepts.
    unit : str, optional
        Unit of ``value``, printed in brackets in the error message (``""``: none).
    none : str, optional
        What ``inf`` means, said in the error message.

    Returns
    -------
    float
        ``float(value)``, in the unit ``unit`` (``inf`` allowed).

    Raises
    ------
    ValueError
        If ``value`` is not a real number, is NaN, or is <= 0.

    Examples
    --------
    >>> positive_or_inf("e_c", float("inf"), "m")
    inf
    """
    x = _real(name, value, unit, f" > 0 (or inf for {none})")
    if math.isnan(x) or x <= 0.0:
        raise ValueError(f"{_describe(name, unit, value)}: must be > 0 (or inf for {none})")
    return x


def nonnegative(name: str, value: float, unit: str = "") -> float:
    """Return ``value`` as float, or raise ValueError unless it is finite and >= 0.

    Parameters
    ----------
    name : str
        Argument name used in the error message.
    value : float
        The value to check, in the unit ``unit``; anything ``float()`` accepts.
    unit : str, optional
        Unit of ``value``, printed in brackets in the error message (``""``: none).

    Returns
    -------
    float
        ``float(value)``, in the unit ``unit``.

    Raises
    ------
    ValueError
        If ``value`` is not a finite real number >= 0.
    """
    x = finite(name, value, unit)
    if x < 0.0:
        raise ValueError(f"{_describe(name, unit, value)}: must be >= 0")
    return x


def in_range(name: str, value: float, lo: float, hi: float, unit: str = "") -> float:
    """Return ``value`` as float, or raise ValueError unless lo < value < hi (open interval).

    Parameters
    ----------
    name : str
        Argument name used in the error message.
    value : float
        The value to check, in the unit ``unit``; anything ``float()`` accepts.
    lo, hi : float
        Open bounds of the admitted interval, in the unit ``unit``.
    unit : str, optional
        Unit of ``value``, printed in brackets in the error message (``""``: none).

    Returns
    -------
    float
        ``float(value)``, in the unit ``unit``.

    Raises
    ------
    ValueError
        If ``value`` is not a finite real number with ``lo < value < hi``.
    """
    x = finite(name, value, unit)
    if not lo < x < hi:
        raise ValueError(f"{_describe(name, unit, value)}: must lie in ({lo}, {hi})")
    return x


def choice(name: str, value: str, allowed: Iterable[str]) -> str:
    """Return ``value`` if it is one of ``allowed``, else raise ValueError listing them.

    Parameters
    ----------
    name : str
        Argument name used in the error message.
    value : str
        The option to check.
    allowed : iterable of str
        The admitted options.

    Returns
    -------
    str
        ``value``, unchanged.

    Raises
    ------
    ValueError
        If ``value`` is not in ``allowed``.
    """
    allowed = tuple(allowed)
    if value not in allowed:
        known = ", ".join(repr(a) for a in allowed)
        raise ValueError(f"{name} = {value!r}: unknown; expected one of {known}")
    return value
