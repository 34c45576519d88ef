#!/usr/bin/env python3
"""Density errors of the shock-tube runs against the exact solution at t = 20: a table (CSV +
Markdown) and a plot of density against x.

Usage: analyse.py OUTDIR EXACT RUN [RUN ...]
  RUN = label:dump   the first RUN is the stock one (the reference of the target)

The last frame of each dump (step 400, t = 20) is compared particle by particle with the exact
solution (exact_solution.dat, columns x rho v p), interpolated linearly at the particle's x.
Regions: the contact [5, 18] and the shock [25, 38], both ends included.  Target (issue 3):
contact mean error at most half the stock one, shock mean error not above the stock one.
"""
import csv
import sys

import numpy as np
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt

REGIONS = {"contact": (5.0, 18.0), "shock": (25.0, 38.0)}


def last_frame(path):
    with open(path) as handle:
        lines = handle.readlines()
    starts = [k for k, line in enumerate(lines) if line.startswith("ITEM: TIMESTEP")]
    k = starts[-1]
    step = int(lines[k + 1])
    natoms = int(lines[k + 3])
    names = lines[k + 8].split()[2:]
    data = np.array([[float(v) for v in line.split()] for line in lines[k + 9:k + 9 + natoms]])
    return step, {name: data[:, c] for c, name in enumerate(names)}


def errors(x, rho, exact):
    out = {}
    for name, (lo, hi) in REGIONS.items():
        inside = (x >= lo) & (x <= hi)
        err = np.abs(rho[inside] - np.interp(x[inside], exact[:, 0], exact[:, 1]))
        out[name] = (int(inside.sum()), err.mean(), err.max())
    return out


def main(outdir, exact_path, runs):
    exact = np.loadtxt(exact_path)
    results = []
    for spec in runs:
        label, dump = spec.split(":", 1)
        step, d = last_frame(dump)
        results.append((label, step, d["x"], d["c_rhoatom"], errors(d["x"], d["c_rhoatom"], exact)))

    stock = results[0][4]
    header = ["run", "step", "contact_n", "contact_mean", "contact_max", "shock_n", "shock_mean",
              "shock_max", "contact_vs_stock", "shock_vs_stock", "meets_target"]
    rows = []
    for label, step, _, _, e in results:
        c_ratio = e["contact"][1] / stock["contact"][1]
        s_ratio = e["shock"][1] / stock["shock"][1]
        meets = "-" if label == results[0][0] else ("yes" if c_ratio <= 0.5 and s_ratio <= 1.0 else "no")
        rows.append([label, step, *e["contact"], *e["shock"], c_ratio, s_ratio, meets])
    with open(f"{outdir}/shock-tube-errors.csv", "w", newline="") as handle:
        writer = csv.writer(handle)
        writer.writerow(header)
        writer.writerows(rows)
    md = ["| " + " | ".join(header) + " |", "|" + "---|" * len(header)]
    for r in rows:
        md.append("| " + " | ".join([r[0], str(r[1]), str(r[2]), f"{r[3]:.4f}", f"{r[4]:.4f}", str(r[5]),
                                      f"{r[6]:.4f}", f"{r[7]:.4f}", f"{r[8]:.2f}", f"{r[9]:.2f}", r[10]]) + " |")
    with open(f"{outdir}/shock-tube-errors.md", "w") as handle:
        handle.write("\n".join(md) + "\n")
    print("\n".join(md))

    # One row of panels per run: the whole wave pattern and a zoom on the contact.
    n = len(results)
    fig, axes = plt.subplots(n, 2, figsize=(12, 1.9 * n + 0.8), sharex="col", squeeze=False,
                             gridspec_kw={"width_ratios": [2, 1]})
    x_contact = 11.71  # exact contact position at t = 20 (velocity 0.5856 from x = 0)
    for k, (label, step, x, rho, e) in enumerate(results):
        for c, (xlo, xhi) in enumerate(((-40.0, 50.0), (0.0, 25.0))):
            ax = axes[k, c]
            for name, (lo, hi) in REGIONS.items():
                ax.axvspan(lo, hi, color="C2" if name == "contact" else "C4", alpha=0.08, lw=0)
            ax.axvline(x_contact, color="0.5", ls="--", lw=0.8)
            ax.plot(exact[:, 0], exact[:, 1], "k-", lw=1, label="exact")
            if k > 0:
                ax.plot(results[0][2], results[0][3], ".", ms=2, color="0.65", label=results[0][0])
            ax.plot(x, rho, ".", ms=3, color="C0" if k == 0 else "C3", label=label)
            ax.set_xlim(xlo, xhi)
            ax.set_ylim(0.15, 1.1)
            ax.set_ylabel(r"$\rho$ [lj]")
            if c == 0:
                ax.legend(fontsize=7, loc="upper right", ncol=3)
                ax.text(-39, 0.2, f"contact {e['contact'][1]:.4f}, shock {e['shock'][1]:.4f} (mean |err|)",
                        fontsize=7)
    axes[-1, 0].set_xlabel("x [lj]  (shaded: contact [5,18] and shock [25,38] regions; "
                           "dashed: exact contact)")
    axes[-1, 1].set_xlabel("x [lj] (zoom on the contact)")
    fig.suptitle("shock tube: density at t = 20 (step 400)", fontsize=10)
    fig.tight_layout(rect=(0, 0, 1, 1 - 0.35 / fig.get_figheight()))
    fig.savefig(f"{outdir}/shock-tube-density.png", dpi=90)
    plt.close(fig)


if __name__ == "__main__":
    main(sys.argv[1], sys.argv[2], sys.argv[3:])
