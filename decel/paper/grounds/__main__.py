"""``python -m decel.paper.grounds``: run the calibration afresh and print it."""

from __future__ import annotations

from decel.paper.grounds import GROUNDS, TABLE_PEAK_G, calibrate

cal = calibrate()
print(f"calibration: {cal.runtime:.1f} s, nfev {dict(cal.nfev)}")
for j, name in enumerate(GROUNDS):
    print(f"{name:9s} {cal.grounds[name]}  rms fit {cal.rms.get(name, 0.0):.4f} "
          f"(grid {cal.grid_rms.get(name, 0.0):.4f})  peaks [g] "
          + " ".join(f"{x:.4g}/{y:.4g}" for x, y in zip(cal.peaks_g[:, j],
                                                       TABLE_PEAK_G[:, j])))
print("CALIBRATED = MappingProxyType(" + repr(cal.constants()) + ")")
