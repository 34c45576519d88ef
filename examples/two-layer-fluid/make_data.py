#!/usr/bin/env python3
"""Writes the LAMMPS data files (atom_style sph) of the two-layer column, one per density
ratio: two-layer-ratio2.data and two-layer-ratio10.data.  Usage: make_data.py OUTDIR"""
import sys

from hydrostatic import COLUMNS, DX, WALL_ROWS, Column


def write(ratio, path):
    col = Column(ratio)
    rows = col.rows()
    masses = {1: col.heavy.rho0 * DX * DX, 2: col.light.rho0 * DX * DX}
    masses[3], masses[4] = masses[1], masses[2]
    ylo = rows[0][1] - DX
    yhi = rows[-1][1] + DX
    lines = [f"two-layer hydrostatic column, density ratio {ratio} (examples/two-layer-fluid/make_data.py)",
             "", f"{len(rows) * COLUMNS} atoms", "4 atom types", "",
             f"0 {COLUMNS * DX:.10g} xlo xhi", f"{ylo:.10g} {yhi:.10g} ylo yhi",
             f"{-0.5 * DX:.10g} {0.5 * DX:.10g} zlo zhi", "", "Masses", ""]
    lines += [f"{t} {m:.12g}" for t, m in masses.items()]
    lines += ["", "Atoms # sph", ""]
    # id type rho esph cv x y z
    n = 0
    for atype, y, rho in rows:
        for i in range(COLUMNS):
            n += 1
            lines.append(f"{n} {atype} {rho:.14g} 0 1 {(i + 0.5) * DX:.14g} {y:.14g} 0")
    with open(path, "w") as handle:
        handle.write("\n".join(lines) + "\n")
    print(f"{path}: {n} atoms, interface at y = {col.y_interface:.6f} m, top at {col.y_top:.6f} m, "
          f"p_bottom = {col.p_bottom:.2f} Pa, p_interface = {col.p_interface:.2f} Pa")


if __name__ == "__main__":
    outdir = sys.argv[1] if len(sys.argv) > 1 else "."
    for ratio in (2, 10):
        write(ratio, f"{outdir}/two-layer-ratio{ratio}.data")
