#!/usr/bin/env python3
"""Errors of ISPH, CSPM and DSPH in the approx-2d dump: a table (CSV + Markdown) and a plot.

Usage: analyse.py DUMP OUTDIR
"""
import csv
import sys

import numpy as np
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt

COLUMNS = ["id", "type", "x", "y", "f", "fx", "fy",
           "isph_f", "isph_gx", "isph_gy", "cspm_f", "cspm_gx", "cspm_gy",
           "interface", "dsph_f", "dsph_gx", "dsph_gy", "fallback"]
METHODS = ["isph", "cspm", "dsph"]


def read_dump(path):
    with open(path) as handle:
        lines = handle.readlines()
    start = next(k for k, line in enumerate(lines) if line.startswith("ITEM: ATOMS")) + 1
    data = np.array([[float(v) for v in line.split()] for line in lines[start:] if line.strip()])
    return {name: data[:, k] for k, name in enumerate(COLUMNS)}


def errors(d, method, mask):
    ef = d[f"{method}_f"][mask] - d["f"][mask]
    eg = np.hypot(d[f"{method}_gx"][mask] - d["fx"][mask], d[f"{method}_gy"][mask] - d["fy"][mask])
    scale_f = np.sqrt(np.mean(d["f"][mask] ** 2))
    scale_g = np.sqrt(np.mean(d["fx"][mask] ** 2 + d["fy"][mask] ** 2))
    return (np.sqrt(np.mean(ef ** 2)) / scale_f, np.max(np.abs(ef)) / scale_f,
            np.sqrt(np.mean(eg ** 2)) / scale_g, np.max(eg) / scale_g)


def main(dump, outdir):
    d = read_dump(dump)
    # Particles next to the box edge have truncated supports: the second row of each method
    # takes every particle away from the box edge, the interface ones included.
    inner = (d["x"] > 3) & (d["x"] < 36) & (d["y"] > 3) & (d["y"] < 36)
    interface = (d["interface"] > 0) & inner
    rows = []
    for method in METHODS:
        for label, mask in (("interface", interface), ("away from box edge (interface incl.)", inner)):
            l2f, linff, l2g, linfg = errors(d, method, mask)
            rows.append([method, label, int(mask.sum()), l2f, linff, l2g, linfg])
    header = ["method", "particles", "count", "f_L2_rel", "f_Linf_rel", "grad_L2_rel", "grad_Linf_rel"]
    with open(f"{outdir}/approx-2d-errors.csv", "w", newline="") as handle:
        writer = csv.writer(handle)
        writer.writerow(header)
        writer.writerows(rows)
    md = ["| " + " | ".join(header) + " |", "|" + "---|" * len(header)]
    md += ["| " + " | ".join([r[0], r[1], str(r[2])] + [f"{v:.3e}" for v in r[3:]]) + " |" for r in rows]
    with open(f"{outdir}/approx-2d-errors.md", "w") as handle:
        handle.write("\n".join(md) + "\n")
    print("\n".join(md))
    print(f"fallbacks (dsph): {int(d['fallback'].sum())}")

    # A strip of particles along y = 20 crosses the inclusion at x = 9.5 and x = 30.5.
    strip = np.abs(d["y"] - 20.0) < 0.5
    order = np.argsort(d["x"][strip])
    x = d["x"][strip][order]
    fig, axes = plt.subplots(1, 2, figsize=(12, 4.5))
    styles = {"isph": ("tab:orange", "s"), "cspm": ("tab:green", "^"), "dsph": ("tab:blue", "o")}
    for ax, (quantity, exact, title) in zip(axes, (("f", "f", "(a) function f"),
                                                 ("gx", "fx", "(b) derivative df/dx"))):
        # The exact field, one line per run of same-material particles, so the jump shows.
        types = d["type"][strip][order]
        values = d[exact][strip][order]
        breaks = np.flatnonzero(np.diff(types)) + 1
        for k, (xs, ys) in enumerate(zip(np.split(x, breaks), np.split(values, breaks))):
            ax.plot(xs, ys, "k-", lw=1.5, label="exact" if k == 0 else None)
        for method in METHODS:
            colour, marker = styles[method]
            ax.plot(x, d[f"{method}_{quantity}"][strip][order], marker=marker, ls="none", ms=4,
                    color=colour, label=method.upper())
        for xi in (9.5, 30.5):
            ax.axvline(xi, color="grey", ls=":", lw=1)
        ax.set_xlabel("x (lattice spacings), strip |y - 20| < 0.5")
        ax.set_ylabel(title.split(" ", 1)[1])
        ax.set_title(title + "; dotted: material interface")
        ax.legend()
        ax.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(f"{outdir}/approx-2d-line.png", dpi=110)


if __name__ == "__main__":
    main(sys.argv[1], sys.argv[2])
