#!/usr/bin/env python3
"""Plots and interface widths of examples/multilayer-impact from its runs' logs and axis
profiles.

Usage: plots.py OUTDIR RUN [RUN ...]   RUN = mode:density:PREFIX (PREFIX.log, PREFIX/profile.dump)

- energy.png: the total energy's (kinetic + internal) relative change, on a log scale
  (1e-17 added: exact zeros), and the lowest per-atom esph against time, every run;
- rod.png: the rod's tip position and mean velocity against time;
- profiles-<density>.png: density and strain rate D_yy along the axis (the two particle
  columns next to x = 0) at three times, one row per interface mode;
- widths.md: the 10-90 % width of the density jump across the bonded steel/aluminium
  interface on the axis, in particle spacings, at t = 4 us (the wave has crossed the
  interface at about 2.4 us; the rod has not reached it):
  the distance over which the row-averaged profile goes from 10 % to 90 % of the way
  between the values one support (2.6 spacings) on either side of the interface (linear
  interpolation between rows; a jump between two neighbouring rows alone is 0.8).
"""
import os
import sys

import numpy as np
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "common"))
from lammps_output import snapshots, thermo_rows  # noqa: E402
from markdown_table import write_table  # noqa: E402

DX = 0.5e-3


def rows_along(atoms, key, plate_only=True):
    """Row-averaged values along y of the plates (types 1 steel, 2 aluminium): the k-th
    atom from the bottom of one column with the k-th of the other.  Rows are taken in
    order, not binned by y / DX: the impact compresses the rows below the spacing, and
    a bin then holds a steel atom and an aluminium atom (a false intermediate density)."""
    keep = atoms["type"] < 3 if plate_only else np.ones_like(atoms["type"], bool)
    y, v, x = atoms["y"][keep], atoms[key][keep], atoms["x"][keep]
    columns = []
    for side in (x < 0.0, x >= 0.0):
        order = np.argsort(y[side])
        columns.append((y[side][order], v[side][order]))
    (y0, v0), (y1, v1) = columns
    if len(y0) != len(y1):
        return (y0, v0) if len(y0) >= len(y1) else (y1, v1)
    return 0.5 * (y0 + y1), 0.5 * (v0 + v1)


def width(y, v, centre=0.0):
    """10-90 % width (spacings) of the step of v across y = centre, from the values one
    support away on both sides."""
    support = 2.6 * DX
    below, above = y < centre - support, y > centre + support
    if not below.any() or not above.any():
        return float("nan")
    lo = v[below][np.argmax(y[below])]
    hi = v[above][np.argmin(y[above])]
    if hi == lo:
        return 0.0
    s = (v - lo) / (hi - lo)
    window = (y >= y[below].max()) & (y <= y[above].min())
    ys, ss = y[window], s[window]
    order = np.argsort(ys)
    ys, ss = ys[order], ss[order]

    def crossing(level):
        for k in range(len(ys) - 1):
            a, b = ss[k], ss[k + 1]
            if (a - level) * (b - level) <= 0 and a != b:
                return ys[k] + (level - a) / (b - a) * (ys[k + 1] - ys[k])
        return float("nan")

    return abs(crossing(0.9) - crossing(0.1)) / DX


def main():
    outdir = sys.argv[1]
    runs = [spec.split(":", 2) for spec in sys.argv[2:]]
    fig, (ax_e, ax_m) = plt.subplots(2, 1, figsize=(8, 6), sharex=True)
    fig_r, (ax_y, ax_v) = plt.subplots(2, 1, figsize=(8, 6), sharex=True)
    for mode, density, prefix in runs:
        t = thermo_rows(prefix + ".log", 12)
        if len(t) == 0:
            continue
        style = "-" if density == "continuity" else "--"
        label = f"{mode} {density}"
        ax_e.plot(t[:, 1] * 1e6, np.abs(t[:, 5] - t[0, 5]) / t[0, 5] + 1e-17, style, label=label)
        ax_m.plot(t[:, 1] * 1e6, t[:, 6], style, label=label)
        ax_y.plot(t[:, 1] * 1e6, t[:, 7] * 1e3, style, label=label)
        ax_v.plot(t[:, 1] * 1e6, t[:, 8], style, label=label)
    ax_e.set_ylabel("|E - E0| / E0 (+1e-17)")
    ax_e.set_yscale("log")
    ax_e.set_ylim(1e-18, 1e-2)
    ax_m.set_ylabel("lowest esph (J)")
    # Decades down to 1e-3 J on both sides of zero: a single atom a little below zero shows.
    ax_m.set_yscale("symlog", linthresh=1e-3)
    ax_m.axhline(0.0, color="k", lw=0.5)
    ax_m.set_xlabel("t (us)")
    ax_e.legend(fontsize=7, ncol=2)
    ax_e.set_title("Problem A: energy (kinetic + internal) and the lowest per-atom internal energy")
    fig.tight_layout()
    fig.savefig(os.path.join(outdir, "energy.png"), dpi=110)
    ax_y.set_ylabel("rod tip y (mm)")
    ax_y.axhline(5.0, color="k", lw=0.5, ls=":")
    ax_y.axhline(0.0, color="k", lw=0.5, ls=":")
    ax_y.axhline(-5.0, color="k", lw=0.5, ls=":")
    ax_v.set_ylabel("rod mean v_y (m/s)")
    ax_v.set_xlabel("t (us)")
    ax_y.legend(fontsize=7, ncol=2)
    ax_y.set_title("Problem A: rod tip and velocity (dotted: steel top, steel/aluminium, aluminium bottom)")
    fig_r.tight_layout()
    fig_r.savefig(os.path.join(outdir, "rod.png"), dpi=110)

    lines = ["| interface | density | density jump 10-90 % (spacings) |", "|---|---|---|"]
    for density in ("continuity", "summation"):
        chosen = [r for r in runs if r[1] == density]
        if not chosen:
            continue
        fig, axes = plt.subplots(len(chosen), 2, figsize=(10, 2.3 * len(chosen)), sharex=True, squeeze=False)
        for row, (mode, _, prefix) in enumerate(chosen):
            snaps = snapshots(os.path.join(prefix, "profile.dump"))
            for k, atoms in enumerate(snaps[1:4]):
                y, rho = rows_along(atoms, "c_rho")
                _, dyy = rows_along(atoms, "f_int[8]")
                axes[row][0].plot(y * 1e3, rho, ".-", ms=3, lw=0.8, label=f"t = {4 * (k + 1)} us")
                axes[row][1].plot(y * 1e3, dyy, ".-", ms=3, lw=0.8)
            if len(snaps) > 1:
                atoms = snaps[1]
                steel, alu = atoms["type"] == 1, atoms["type"] == 2
                centre = 0.5 * (atoms["y"][steel].min() + atoms["y"][alu].max())
                y, rho = rows_along(atoms, "c_rho")
                lines.append(f"| {mode} | {density} | {width(y, rho, centre):.2f} |")
            else:
                lines.append(f"| {mode} | {density} | no profile |")
            axes[row][0].set_ylabel(f"{mode}\nrho (kg/m^3)")
            axes[row][1].set_ylabel("D_yy (1/s)")
            for ax in axes[row]:
                ax.axvline(0.0, color="k", lw=0.5, ls=":")
        axes[0][0].legend(fontsize=7)
        axes[0][0].set_title(f"density along the axis ({density})")
        axes[0][1].set_title("strain rate D_yy along the axis")
        axes[-1][0].set_xlabel("y (mm); steel above 0, aluminium below")
        axes[-1][1].set_xlabel("y (mm)")
        fig.tight_layout()
        fig.savefig(os.path.join(outdir, f"profiles-{density}.png"), dpi=110)
        plt.close(fig)
    write_table(outdir, "widths.md", lines)


if __name__ == "__main__":
    main()
