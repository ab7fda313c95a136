"""Root pytest configuration: close matplotlib figures after every test and doctest.

It also makes ``linecache.checkcache`` safe against entries that vanish while it runs
(CPython issue 126775, fixed after Python 3.11): SymPy's ``lambdify`` registers its generated
source in ``linecache`` and removes it from a weakref finalizer, which the garbage collector
may run in the middle of ``checkcache`` (called by doctest), raising ``KeyError``.
"""

import linecache
import os
import sys

import pytest


def _safe_checkcache(filename=None):
    """``linecache.checkcache`` that skips entries removed while it iterates."""
    if filename is None:
        filenames = list(linecache.cache.keys())
    elif filename in linecache.cache:
        filenames = [filename]
    else:
        return
    for name in filenames:
        entry = linecache.cache.get(name)
        if entry is None or len(entry) == 1:
            continue
        size, mtime, _, fullname = entry
        if mtime is None:
            continue
        try:
            stat = os.stat(fullname)
        except OSError:
            linecache.cache.pop(name, None)
            continue
        if size != stat.st_size or mtime != stat.st_mtime:
            linecache.cache.pop(name, None)


if sys.version_info < (3, 12):
    linecache.checkcache = _safe_checkcache


@pytest.fixture(autouse=True)
def _close_figures():
    yield
    if "matplotlib.pyplot" in sys.modules:
        sys.modules["matplotlib.pyplot"].close("all")
