"""Write the stored universal curve of the elastic shell (decel/contact/shell_curve.csv).

``f(e / h) = F R / (E h^3)`` at the paper's Poisson ratio, from
:func:`decel.contact.elastic.compute_universal_curve` (about a minute); the test suite
recomputes it and compares (``tests/test_elastic_shell.py``).

Usage::

    python tools/shell_table.py
"""

from __future__ import annotations

import sys

from decel.contact.elastic import (
    STORED_CURVE,
    STORED_NODES,
    STORED_NU,
    UNIVERSAL_R_OVER_H,
    compute_universal_curve,
)


def main() -> int:
    x, f, e_c = compute_universal_curve(STORED_NU, STORED_NODES)
    lines = [f"# e_c/h = {e_c:.6f} (inversion, equal energies); nu = {STORED_NU}, "
             f"R/h = {UNIVERSAL_R_OVER_H:g}, nodes = {STORED_NODES}; "
             "written by tools/shell_table.py",
             "# e/h [-], F R / (E h^3) [-]"]
    lines += [f"{a:.6f},{b:.8f}" for a, b in zip(x, f)]
    STORED_CURVE.write_text("\n".join(lines) + "\n")
    print(f"wrote {STORED_CURVE.name}: {x.size} points, e_c = {e_c:.4f} h")
    return 0


if __name__ == "__main__":
    sys.exit(main())
