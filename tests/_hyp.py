"""The number of hypothesis examples of a test, scaled by the profile in force.

The root ``conftest.py`` loads the deterministic profile ``default`` unless
``HYPOTHESIS_PROFILE=long`` asks for the long search, which draws random examples and ten
times as many of them: a test states its count with ``@settings(max_examples=examples(60))``.
"""

from __future__ import annotations

import os

#: examples per stated example under each profile [-]
FACTORS = {"default": 1, "long": 10}


def examples(n: int) -> int:
    """``n`` examples under the default profile, ``10 n`` under ``long``."""
    profile = os.environ.get("HYPOTHESIS_PROFILE", "default")
    if profile not in FACTORS:
        raise ValueError(f"HYPOTHESIS_PROFILE = {profile!r}: must be one of {sorted(FACTORS)}")
    return n * FACTORS[profile]
