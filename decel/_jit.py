"""The compile decorator of the drop's numerics: ``numba.njit`` with an on-disk cache.

Every compiled function of the engine (:mod:`decel.model.equations`, :mod:`decel.model.events`,
:mod:`decel.model.energy`, :mod:`decel.model.synchrony`, :mod:`decel.solvers.stepper`,
:mod:`decel.solvers.peaks`, :mod:`decel.solvers.kernel`) is decorated with :func:`jit`. With
``NUMBA_DISABLE_JIT=1`` in the environment numba leaves them plain Python: the same source
then runs line by line (pdb and coverage work on it), which is the engine's readable path.
"""

from __future__ import annotations

import warnings

from numba import njit

__all__ = ["jit"]

_NO_CACHE_WARNED: list[bool] = []  # one warning per process when no cache can be written


def jit(**options):
    """``numba.njit(cache=True, **options)`` where numba can write its cache, else
    ``numba.njit(**options)`` (compiled in memory on first use), with one warning.

    Parameters
    ----------
    **options
        Options of :func:`numba.njit` (``parallel=True`` for the many-drop driver) [-].

    Returns
    -------
    callable
        The decorator.
    """
    def decorate(fn):
        try:
            return njit(cache=True, **options)(fn)
        except RuntimeError as err:
            if "no locator available" not in str(err):
                raise
            if not _NO_CACHE_WARNED:
                _NO_CACHE_WARNED.append(True)
                warnings.warn(f"decel: numba finds no writable cache folder for "
                              f"{fn.__module__}; the drop engine is compiled in memory on "
                              "first use in each process (set NUMBA_CACHE_DIR to a writable "
                              "folder to keep it)", RuntimeWarning, stacklevel=2)
            return njit(**options)(fn)
    return decorate
