#!/usr/bin/env python3
"""The table of examples/multilayer-impact: one row per run (MODE:DENSITY:LOG) from
the thermo output of in.impact-2d (step time dt ke c_esum v_etot c_emin c_tipy c_rodv ...):
whether the run reached t_end, the largest relative change of the total energy (kinetic +
internal), the lowest per-atom and the final summed internal energy, the rod tip and the
rod's mean velocity at the end, and LAMMPS's loop time (one core)."""
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "common"))
from lammps_output import thermo_rows  # noqa: E402


def rows_of(path):
    """Thermo rows, error line, whether the halt condition ended the run, and the LAMMPS
    loop time (s) of the log."""
    error, halted, loop = "", False, 0.0
    if os.path.exists(path):
        with open(path) as handle:
            for line in handle:
                if line.startswith("ERROR"):
                    error = line.strip()
                if line.startswith("Fix halt condition"):
                    halted = True
                if line.startswith("Loop time of"):
                    loop += float(line.split()[3])
    return thermo_rows(path, 12), error, halted, loop


print("| run | density | reached t = 12.5 us | steps | max \\|dE\\|/E0 | min esph (J) | sum esph end (J) | tip y end (mm) | rod v end (m/s) | loop time (s) |")
print("|---|---|---|---|---|---|---|---|---|---|")
for spec in sys.argv[1:]:
    mode, density, path = spec.split(":", 2)
    rows, error, halted, wall = rows_of(path)
    if len(rows) == 0:
        print(f"| {mode} | {density} | no output | | | | | | | |")
        continue
    e0 = rows[0][5]
    worst = max(abs(r[5] - e0) for r in rows) / e0
    emin = min(r[6] for r in rows)
    last = rows[-1]
    reached = "yes" if halted and not error else f"no: {error[:80]}"
    print(f"| {mode} | {density} | {reached} | {int(last[0])} | {worst:.1e} | {emin:.3g} | {last[4]:.4g} | "
          f"{1e3 * last[7]:.2f} | {last[8]:.0f} | {wall:.1f} |")
