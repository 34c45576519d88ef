#!/usr/bin/env python3
"""Does pair dsph see the foot's hoop stretching?  From in.taylor-bar's dumps.

Usage: hoop_rate.py OUTDIR taylor-TAG.dump ...   (runs with -var dump_every N)

Around the axis the rate of hoop stretching is v_r / r, from an atom's own position and
velocity alone.  The strain rate that advances the atom's stress is fix dsph's D (columns
7-12, from the neighbours' velocities); its hoop component e_t . D . e_t should be v_r / r.
For the atoms of the three layers next to the wall, binned by their radius over the rod's
largest, this writes the mean of each and their ratio at four times (hoop-rate.md), the
ratio against the radius (hoop-rate.png), and the mean hoop deviatoric stress.
"""
import os
import sys

import numpy as np
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "common"))
from lammps_output import key_values, last_lines, snapshots  # noqa: E402
from markdown_table import write_table  # noqa: E402

TIMES = (24e-6, 36e-6, 48e-6, 60e-6)
BINS = ((0.3, 0.6), (0.6, 0.8), (0.8, 0.9), (0.9, 0.97), (0.97, 1.0001))
NEAR_WALL_LAYERS = 3


def hoop_parts(snap, dx):
    """Per bin of r / r_max: atoms, mean v_r / r, mean D_tt, mean s_tt, for z < 3 dx."""
    x, y, z = snap["x"], snap["y"], snap["z"]
    r = np.hypot(x, y)
    safe = np.maximum(r, 1e-30)
    ex, ey = x / safe, y / safe
    vr = snap["vx"] * ex + snap["vy"] * ey
    # the hoop direction is (-ey, ex): e_t . A . e_t for the xx, yy, xy components
    d_tt = snap["f_int[7]"] * ey * ey + snap["f_int[8]"] * ex * ex - 2 * snap["f_int[10]"] * ex * ey
    s_tt = snap["f_int[1]"] * ey * ey + snap["f_int[2]"] * ex * ex - 2 * snap["f_int[4]"] * ex * ey
    rod = z > 0
    r_max = r[rod].max()
    rows = []
    for lo, hi in BINS:
        m = rod & (r >= lo * r_max) & (r < hi * r_max) & (z < NEAR_WALL_LAYERS * dx)
        if m.sum() == 0:
            rows.append(None)
            continue
        kinematic = float(np.mean(vr[m] / safe[m]))
        rows.append((int(m.sum()), kinematic, float(np.mean(d_tt[m])), float(np.mean(s_tt[m]))))
    return r_max, rows


def spacing_of(path):
    """dx from the run's log beside the dump (its closing line), or None."""
    log = path[:-len(".dump")] + ".log"
    words = key_values(last_lines(log, "taylor-bar:").get("taylor-bar:", [])[1:])
    return float(words["dx"]) if "dx" in words else None


def main():
    if len(sys.argv) < 3:
        sys.exit(__doc__)
    outdir, dumps = sys.argv[1], sys.argv[2:]
    lines = ["| run | time (us) | r_max (mm) | " + " | ".join(f"r/r_max {lo:g}-{min(hi, 1):g}" for lo, hi in BINS) + " |",
             "|---|---|---|" + "---|" * len(BINS)]
    runs = []
    for path in dumps:
        dx, snaps = spacing_of(path), snapshots(path)
        if dx is None or not snaps:
            print(f"hoop_rate.py: {path}: no snapshots or no closing line in its log; left out")
        else:
            runs.append((os.path.basename(path)[len("taylor-"):-len(".dump")], dx, snaps))
    if not runs:
        sys.exit("hoop_rate.py: no run to show")
    fig, axes = plt.subplots(1, len(runs), figsize=(5.5 * len(runs), 4.2), squeeze=False)
    for ax, (tag, dx, snaps) in zip(axes[0], runs):
        for t in TIMES:
            snap = min(snaps, key=lambda s: abs(s["time"] - t))
            r_max, rows = hoop_parts(snap, dx)
            cells = ["–" if row is None else f"{row[2] / row[1]:.2f} ({row[3] / 1e6:.0f} MPa)" for row in rows]
            lines.append(f"| {tag} | {snap['time'] * 1e6:.1f} | {r_max * 1e3:.2f} | " + " | ".join(cells) + " |")
            centres = [0.5 * (lo + min(hi, 1.0)) for (lo, hi), row in zip(BINS, rows) if row]
            ratios = [row[2] / row[1] for row in rows if row]
            ax.plot(centres, ratios, "-o", label=f"{snap['time'] * 1e6:.0f} us")
        ax.axhline(1.0, color="grey", lw=0.8, ls=":")
        ax.axhline(0.0, color="grey", lw=0.8)
        ax.set_xlabel("radius / the rod's largest radius (the three layers next to the wall)")
        ax.set_ylabel("hoop strain rate D_tt / (v_r / r)")
        ax.set_title(f"{tag}, R/dx = {3.2e-3 / dx:.0f}")
        ax.set_ylim(-0.3, 1.2)
        ax.legend(fontsize=8)
        ax.grid(alpha=0.3)
    lines += ["", "Each cell: the mean hoop strain rate of fix dsph's D over the mean v_r / r, and the mean "
              "hoop deviatoric stress."]
    write_table(outdir, "hoop-rate.md", lines)
    fig.tight_layout()
    fig.savefig(os.path.join(outdir, "hoop-rate.png"), dpi=120)


if __name__ == "__main__":
    main()
