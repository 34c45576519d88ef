#!/usr/bin/env python3
"""The table of examples/multilayer-impact: one row per run (MODE:DENSITY:WALL_S:LOG) from
the thermo output of in.impact-2d (step time dt ke c_esum v_etot c_emin c_tipy c_rodv ...):
whether the run reached t_end, the largest relative change of the total energy (kinetic +
internal), the lowest per-atom and the final summed internal energy, the rod tip and the
rod's mean velocity at the end, and the wall time."""
import sys


def rows_of(path):
    rows, error, halted = [], "", False
    with open(path) as handle:
        for line in handle:
            words = line.split()
            if len(words) == 12 and words[0].isdigit():
                try:
                    rows.append([float(w) for w in words])
                except ValueError:
                    pass
            if line.startswith("ERROR"):
                error = line.strip()
            if line.startswith("Fix halt condition"):
                halted = True
    return rows, error, halted


print("| interface | density | reached t = 12.5 us | steps | max \\|dE\\|/E0 | min esph (J) | sum esph end (J) | tip y end (mm) | rod v end (m/s) | wall (s) |")
print("|---|---|---|---|---|---|---|---|---|---|")
for spec in sys.argv[1:]:
    mode, density, wall, path = spec.split(":", 3)
    rows, error, halted = rows_of(path)
    if not rows:
        print(f"| {mode} | {density} | no output | | | | | | | {float(wall):.1f} |")
        continue
    e0 = rows[0][5]
    worst = max(abs(r[5] - e0) for r in rows) / e0
    emin = min(r[6] for r in rows)
    last = rows[-1]
    reached = "yes" if halted and not error else f"no: {error[:80]}"
    print(f"| {mode} | {density} | {reached} | {int(last[0])} | {worst:.1e} | {emin:.3g} | {last[4]:.4g} | "
          f"{1e3 * last[7]:.2f} | {last[8]:.0f} | {float(wall):.1f} |")
