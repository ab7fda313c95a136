"""An independent check of decel.contact.elastic: CalculiX on the same shell and plane.

A thin spherical shell (R = 50 mm, h = 1 mm, E = 2500 MPa, nu = 0.35; R / h = 50, a
table-tennis ball's proportions) is meshed as a hemisphere of CAX8 axisymmetric solid
elements (two through the thickness, graded along the meridian; the equator on a symmetry
plane) and pushed by a stiff plate of CAX8 elements through node-to-surface penalty contact,
geometrically nonlinear (NLGEOM), the plate's bottom displaced upwards by up to 2 h. The
plate's reaction force against its displacement is the flattened branch of the force curve;
it is written to ``decel/contact/calculix_shell.csv`` (package data,
:data:`decel.contact.elastic.CALCULIX_CURVE`), which ``tests/test_elastic_shell.py`` and the
contact chapter hold the shell model against.

CalculiX reports the forces of an axisymmetric model for a sector; the sector is measured
first on a solid ring pulled in uniaxial tension, whose total force is exactly
``E A strain``, and the plate's force is scaled by it.

Usage (outside the test suite; needs ``ccx``, Debian package ``calculix-ccx``)::

    python tools/calculix_shell.py
"""

from __future__ import annotations

import math
import re
import shutil
import subprocess
import sys
import tempfile
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parent.parent
OUT = ROOT / "decel" / "contact" / "calculix_shell.csv"
R, H, E, NU = 50.0, 1.0, 2500.0, 0.35  # mm, mm, MPa, -
E_MAX = 2.0 * H  # largest plate displacement [mm]
N_FINE, THETA_FINE = 120, 0.6  # meridian elements over the fine zone [-], its angle [rad]
N_COARSE = 30  # elements from there to the equator [-]
PLATE = (25.0, 2.0, 40, 2)  # plate width, thickness [mm], elements across, through [-]
K_CONTACT = 1.0e6  # slope of the penalty contact [MPa/mm]


def _ccx(deck: str, name: str, folder: Path) -> str:
    (folder / f"{name}.inp").write_text(deck)
    subprocess.run(["ccx", "-i", name], cwd=folder, check=True, capture_output=True,
                   text=True)
    return (folder / f"{name}.dat").read_text()


def _totals(dat: str) -> list[tuple[float, float]]:
    """``(time, total fy)`` of every "total force" block of a .dat file."""
    out = []
    for m in re.finditer(r"total force \(fx,fy,fz\) for set \S+ and time\s+(\S+)\s*\n\s*"
                         r"(\S+)\s+(\S+)\s+(\S+)", dat):
        out.append((float(m.group(1)), float(m.group(3))))
    return out


def sector_factor(folder: Path) -> float:
    """Total force over the force CalculiX reports, from a ring in uniaxial tension."""
    r0, r1, length, strain = 1.0, 2.0, 1.0, 1e-4
    deck = f"""*NODE
1, {r0}, 0
2, {r1}, 0
3, {r1}, {length}
4, {r0}, {length}
5, {0.5 * (r0 + r1)}, 0
6, {r1}, {0.5 * length}
7, {0.5 * (r0 + r1)}, {length}
8, {r0}, {0.5 * length}
*ELEMENT, TYPE=CAX8, ELSET=EALL
1, 1, 2, 3, 4, 5, 6, 7, 8
*NSET, NSET=BOTTOM
1, 2, 5
*NSET, NSET=TOP
3, 4, 7
*MATERIAL, NAME=M
*ELASTIC
{E}, {NU}
*SOLID SECTION, ELSET=EALL, MATERIAL=M
*BOUNDARY
BOTTOM, 2, 2
*STEP
*STATIC
*BOUNDARY
TOP, 2, 2, {strain * length}
*NODE PRINT, NSET=TOP, TOTALS=ONLY
RF
*END STEP
"""
    reported = _totals(_ccx(deck, "ring", folder))[-1][1]
    exact = E * math.pi * (r1 * r1 - r0 * r0) * strain
    return exact / reported


def _shell_deck() -> str:
    th = np.concatenate([np.linspace(0.0, THETA_FINE, N_FINE + 1),
                         THETA_FINE + (0.5 * math.pi - THETA_FINE)
                         * (np.linspace(0.0, 1.0, N_COARSE + 1)[1:] ** 1.5)])
    # quadratic elements: a node at every half step along the meridian and through h
    th2 = np.empty(2 * th.size - 1)
    th2[0::2], th2[1::2] = th, 0.5 * (th[1:] + th[:-1])
    rho = R + H * np.array([-0.5, -0.25, 0.0, 0.25, 0.5])  # inner ... outer
    nid = {}
    lines = ["*NODE"]
    n = 0
    for i, t in enumerate(th2):
        for j, p in enumerate(rho):
            n += 1
            nid[i, j] = n
            x = p * math.sin(t)
            y = R - p * math.cos(t)  # the outer pole at y = -h/2, the centre at y = R
            lines.append(f"{n}, {x:.12g}, {y:.12g}")
    # the plate below the pole: its top at y = -h/2
    width, thick, nx, ny = PLATE
    pid = {}
    for i in range(2 * nx + 1):
        for j in range(2 * ny + 1):
            if i % 2 and j % 2:
                continue  # no centre node in a CAX8
            n += 1
            pid[i, j] = n
            lines.append(f"{n}, {width * i / (2 * nx):.12g}, "
                         f"{-0.5 * H - thick + thick * j / (2 * ny):.12g}")
    lines.append("*ELEMENT, TYPE=CAX8, ELSET=SHELL")
    e = 0
    for i in range(th.size - 1):
        for j in range(2):
            a, b = 2 * i, 2 * j
            # counter-clockwise in (x, y): along the meridian, then inwards (rho falls)
            c = (nid[a, b + 2], nid[a + 2, b + 2], nid[a + 2, b], nid[a, b],
                 nid[a + 1, b + 2], nid[a + 2, b + 1], nid[a + 1, b], nid[a, b + 1])
            e += 1
            lines.append(f"{e}, " + ", ".join(map(str, c)))
    lines.append("*ELEMENT, TYPE=CAX8, ELSET=PLATE")
    top_faces = []
    for i in range(nx):
        for j in range(ny):
            a, b = 2 * i, 2 * j
            c = (pid[a, b], pid[a + 2, b], pid[a + 2, b + 2], pid[a, b + 2],
                 pid[a + 1, b], pid[a + 2, b + 1], pid[a + 1, b + 2], pid[a, b + 1])
            e += 1
            lines.append(f"{e}, " + ", ".join(map(str, c)))
            if j == ny - 1:
                top_faces.append(e)
    outer = [nid[i, 4] for i in range(th2.size) if th2[i] <= THETA_FINE + 1e-12]
    axis = [nid[0, j] for j in range(5)]
    equator = [nid[th2.size - 1, j] for j in range(5)]
    bottom = [pid[i, 0] for i in range(2 * nx + 1)]

    def nset(name, ids):
        rows = [f"*NSET, NSET={name}"]
        rows += [", ".join(map(str, ids[k:k + 12])) for k in range(0, len(ids), 12)]
        return rows

    lines += nset("OUTER", outer) + nset("AXIS", axis) + nset("EQUATOR", equator)
    lines += nset("PBOTTOM", bottom)
    lines += ["*SURFACE, NAME=SOUT, TYPE=NODE", "OUTER",
              "*SURFACE, NAME=PTOP, TYPE=ELEMENT"] + [f"{k}, S3" for k in top_faces]
    lines += [
        "*MATERIAL, NAME=SHELLMAT", "*ELASTIC", f"{E}, {NU}",
        "*MATERIAL, NAME=PLATEMAT", "*ELASTIC", f"{1e3 * E}, 0.3",
        "*SOLID SECTION, ELSET=SHELL, MATERIAL=SHELLMAT",
        "*SOLID SECTION, ELSET=PLATE, MATERIAL=PLATEMAT",
        "*CONTACT PAIR, INTERACTION=SI, TYPE=NODE TO SURFACE", "SOUT, PTOP",
        "*SURFACE INTERACTION, NAME=SI",
        "*SURFACE BEHAVIOR, PRESSURE-OVERCLOSURE=LINEAR", f"{K_CONTACT}",
        "*BOUNDARY", "AXIS, 1, 1", "EQUATOR, 2, 2", "PBOTTOM, 1, 1",
        "*STEP, NLGEOM, INC=1000", "*STATIC", "0.02, 1.0, 1e-5, 0.02",
        "*BOUNDARY", f"PBOTTOM, 2, 2, {E_MAX}",
        "*NODE PRINT, NSET=PBOTTOM, TOTALS=ONLY", "RF", "*END STEP"]
    return "\n".join(lines) + "\n"


def main() -> int:
    if shutil.which("ccx") is None:
        print("ccx not found: apt-get install calculix-ccx", file=sys.stderr)
        return 1
    with tempfile.TemporaryDirectory() as tmp:
        folder = Path(tmp)
        factor = sector_factor(folder)
        rows = _totals(_ccx(_shell_deck(), "shell", folder))
    e = np.array([t for t, _ in rows]) * E_MAX  # plate displacement [mm]
    F = np.array([abs(f) for _, f in rows]) * factor  # total force [N]
    f = F * R / (E * H**3)
    OUT.parent.mkdir(parents=True, exist_ok=True)
    head = (f"# CalculiX 2.20 (tools/calculix_shell.py): R = {R} mm, h = {H} mm, E = {E} MPa, "
            f"nu = {NU}; CAX8 hemisphere, 2 through h, {N_FINE} + {N_COARSE} along the "
            f"meridian; node-to-surface penalty {K_CONTACT:g} MPa/mm; NLGEOM; sector factor "
            f"{factor:.6g}\n# e/h [-], F R / (E h^3) [-]\n")
    OUT.write_text(head + "".join(f"{a / H:.6f},{b:.6f}\n" for a, b in zip(e, f)))
    print(f"wrote {OUT.relative_to(ROOT)}: {e.size} increments, sector factor {factor:.6g}")
    for a, b in zip(e[::max(1, e.size // 10)], f[::max(1, e.size // 10)]):
        print(f"  e/h = {a / H:.3f}  f = {b:.4f}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
