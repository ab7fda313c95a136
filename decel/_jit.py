"""The compile decorator of the drop's numerics: ``numba.njit`` with an on-disk cache.

Every compiled function of the engine (:mod:`decel.model.equations`, :mod:`decel.model.events`,
:mod:`decel.model.energy`, :mod:`decel.model.synchrony`, :mod:`decel.solvers.stepper`,
:mod:`decel.solvers.peaks`, :mod:`decel.solvers.kernel`) is decorated with :func:`jit`. With
``NUMBA_DISABLE_JIT=1`` in the environment numba leaves them plain Python: the same source
then runs line by line (pdb and coverage work on it), which is the engine's readable path.
"""

from __future__ import annotations

import hashlib
import warnings
from pathlib import Path

from numba import njit

__all__ = ["jit", "ENGINE_STAMP"]

_NO_CACHE_WARNED: list[bool] = []  # one warning per process when no cache can be written
_ROOT = Path(__file__).resolve().parent


def _engine_stamp() -> str:
    """A hash of every source file the compiled engine is made of (this module and the
    ``model`` and ``solvers`` folders)."""
    digest = hashlib.sha256()
    for path in [Path(__file__).resolve(), *sorted((_ROOT / "model").glob("*.py")),
                 *sorted((_ROOT / "solvers").glob("*.py"))]:
        digest.update(path.name.encode())
        digest.update(path.read_bytes())
    return digest.hexdigest()


#: the engine's sources, hashed: part of every cached function's key. numba keys a cached
#: function on its own file only, so a driver compiled with (and inlining) the model of
#: another file would otherwise be loaded stale after that file changed
ENGINE_STAMP = _engine_stamp()


def _salted(dispatcher):
    """``dispatcher`` with :data:`ENGINE_STAMP` added to its cache's source stamp."""
    cache_file = getattr(getattr(dispatcher, "_cache", None), "_cache_file", None)
    if cache_file is not None and hasattr(cache_file, "_source_stamp"):
        cache_file._source_stamp = (cache_file._source_stamp, ENGINE_STAMP)
    return dispatcher


def jit(**options):
    """``numba.njit(cache=True, **options)`` where numba can write its cache, else
    ``numba.njit(**options)`` (compiled in memory on first use), with one warning.

    The cache of each function is keyed on the whole engine's sources
    (:data:`ENGINE_STAMP`), not only on its own file.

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
            return _salted(njit(cache=True, **options)(fn))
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
