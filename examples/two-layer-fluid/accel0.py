#!/usr/bin/env python3
"""Net vertical acceleration (pair + gravity, fy/m) of the hydrostatic initial state, per row.

Usage: accel0.py OUTDIR RUN [RUN ...]
  RUN = ratio:label:PREFIX   PREFIX.dump is a `run 0` dump (in.two-layer-fluid.dsph with t_end 0)
  holding fy and mass.  The state is exactly hydrostatic (density continuity keeps rho at the
  data file's rho_hyd), so any net acceleration is the discretisation's error.
Prints, and writes OUTDIR/two-layer-accel0.md: the row-mean acceleration of the first light row
above the interface, of the last heavy row below it, and the largest |row mean| over the bulk
rows (fluid rows more than one support from the interface and from the walls)."""
import sys

import numpy as np

from analyse import read_dump
from hydrostatic import CUTOFF, G, Column


def rows_of(dump):
    d = read_dump(dump)
    fluid = d["type"] <= 2
    y, a, heavy = d["y"][fluid], d["fy"][fluid] / d["mass"][fluid], d["type"][fluid] == 1
    levels = np.unique(np.round(y, 9))
    return [(lev, a[np.abs(y - lev) < 1e-8].mean(), bool(heavy[np.abs(y - lev) < 1e-8][0])) for lev in levels]


def main(outdir, runs):
    md = ["| ratio | run | first light row | last heavy row | bulk, max abs row mean |", "|---|---|---|---|---|"]
    for spec in runs:
        ratio, label, prefix = spec.split(":", 2)
        col = Column(int(ratio))
        rows = rows_of(prefix + ".dump")
        first_light = min((r for r in rows if not r[2]), key=lambda r: r[0])
        last_heavy = max((r for r in rows if r[2]), key=lambda r: r[0])
        y_lo, y_hi = min(r[0] for r in rows), max(r[0] for r in rows)
        bulk = [abs(r[1]) for r in rows
                if abs(r[0] - col.y_interface) > CUTOFF and r[0] - y_lo > CUTOFF and y_hi - r[0] > CUTOFF]
        md.append(f"| {ratio} | {label} | {first_light[1]:+.3g} m/s² ({first_light[1] / G:+.3g} g) | "
                  f"{last_heavy[1]:+.3g} m/s² ({last_heavy[1] / G:+.3g} g) | {max(bulk):.2g} m/s² |")
    with open(f"{outdir}/two-layer-accel0.md", "w") as handle:
        handle.write("\n".join(md) + "\n")
    print("\n".join(md))


if __name__ == "__main__":
    main(sys.argv[1], sys.argv[2:])
