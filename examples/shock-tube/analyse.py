#!/usr/bin/env python3
"""Density errors of the shock-tube runs against the exact solution at t = 20: a table (CSV +
Markdown) and a plot of density against x.

Usage: analyse.py OUTDIR EXACT RUN [RUN ...]
  RUN = label:dump[:matched]   the first RUN is the stock one (the reference of the target);
                               matched names the label of another RUN (a stock run at the same
                               effective viscosity) that this run is also compared with

The last frame of each dump (step 400, t = 20) is compared particle by particle with the exact
solution (exact_solution.dat, columns x rho v p), interpolated linearly at the particle's x.
Regions: the contact [5, 18] and the shock [25, 38], both ends included.  Target:
contact mean error at most half the stock one, shock mean error not above the stock one.
Also written: shock-tube-contact-columns.md, the mean density of the two particle columns on
each side of the contact (last dense-gas, first light-gas columns) against the exact value.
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
    matched_of = {}
    types = {}
    for spec in runs:
        label, dump, *matched = spec.split(":")
        step, d = last_frame(dump)
        results.append((label, step, d["x"], d["c_rhoatom"], errors(d["x"], d["c_rhoatom"], exact)))
        types[label] = d["type"]
        if matched:
            matched_of[label] = matched[0]
    by_label = {r[0]: r for r in results}
    for label, ref in matched_of.items():
        if ref not in by_label:
            sys.exit(f"analyse.py: run '{label}' names matched run '{ref}', which is not among the runs")

    stock = results[0][4]
    header = ["run", "step", "contact_n", "contact_mean", "contact_max", "shock_n", "shock_mean",
              "shock_max", "contact_vs_stock", "shock_vs_stock", "meets_target", "contact_vs_matched",
              "shock_vs_matched"]
    rows = []
    for label, step, _, _, e in results:
        c_ratio = e["contact"][1] / stock["contact"][1]
        s_ratio = e["shock"][1] / stock["shock"][1]
        meets = "-" if label == results[0][0] else ("yes" if c_ratio <= 0.5 and s_ratio <= 1.0 else "no")
        if label in matched_of:
            m = by_label[matched_of[label]][4]
            matched = [f"{e['contact'][1] / m['contact'][1]:.2f}", f"{e['shock'][1] / m['shock'][1]:.2f}"]
        else:
            matched = ["-", "-"]
        rows.append([label, step, *e["contact"], *e["shock"], c_ratio, s_ratio, meets, *matched])
    with open(f"{outdir}/shock-tube-errors.csv", "w", newline="") as handle:
        writer = csv.writer(handle)
        writer.writerow(header)
        writer.writerows(rows)
    md = ["| " + " | ".join(header) + " |", "|" + "---|" * len(header)]
    for r in rows:
        md.append("| " + " | ".join([r[0], str(r[1]), str(r[2]), f"{r[3]:.4f}", f"{r[4]:.4f}", str(r[5]),
                                      f"{r[6]:.4f}", f"{r[7]:.4f}", f"{r[8]:.2f}", f"{r[9]:.2f}", r[10], r[11], r[12]]) + " |")
    with open(f"{outdir}/shock-tube-errors.md", "w") as handle:
        handle.write("\n".join(md) + "\n")
    print("\n".join(md))
    if matched_of:
        print("contact_vs_matched / shock_vs_matched: the run against the stock run it names as matched "
              "(same effective viscosity); the target columns compare with the first run.")

    # The particle columns next to the contact: a column is the particles of one type whose x
    # lie within 0.05 of each other (the 8 lattice rows move together in this quasi-1D problem).
    cols = ["| run | dense x-2 | dense x-1 (last) | light x+1 (first) | light x+2 |", "|---|---|---|---|---|"]
    for label, _, x, rho, _ in results:
        cells = []
        for kind, pick in ((1, slice(-2, None)), (2, slice(0, 2))):
            mine = types[label] == kind
            order = np.argsort(x[mine])
            xs, rs = x[mine][order], rho[mine][order]
            breaks = np.flatnonzero(np.diff(xs) > 0.05) + 1
            groups = [(g.mean(), r.mean()) for g, r in zip(np.split(xs, breaks), np.split(rs, breaks))]
            near = [g for g in groups if 0.0 <= g[0] <= 25.0]
            for gx, gr in near[pick]:
                ex = np.interp(gx, exact[:, 0], exact[:, 1])
                cells.append(f"x {gx:.2f}: {gr:.3f} vs {ex:.3f} ({100 * (gr - ex) / ex:+.0f} %)")
        cols.append("| " + " | ".join([label, *cells]) + " |")
    with open(f"{outdir}/shock-tube-contact-columns.md", "w") as handle:
        handle.write("\n".join(cols) + "\n")

    # One panel: the stock input as shipped against the best dsph row and the best cspm row, by
    # the target's measure max(contact_vs_stock / 0.5, shock_vs_stock) (at most 1: the target
    # is met).  The other rows are in the table.
    def score(e):
        return max(e["contact"][1] / stock["contact"][1] / 0.5, e["shock"][1] / stock["shock"][1])

    shown = [results[0]]
    for mode in ("dsph", "cspm"):
        rows_of_mode = [r for r in results if r[0].split()[0] == mode]
        if rows_of_mode:
            shown.append(min(rows_of_mode, key=lambda r: score(r[4])))
    fig, ax = plt.subplots(figsize=(10, 5.2))
    x_contact = 11.71  # exact contact position at t = 20 (velocity 0.5856 from x = 0)
    for name, (lo, hi) in REGIONS.items():
        ax.axvspan(lo, hi, color="C2" if name == "contact" else "C4", alpha=0.1, lw=0)
        ax.text(0.5 * (lo + hi), 1.07, f"{name} region", ha="center", va="top", fontsize=9)
    ax.axvline(x_contact, color="0.5", ls="--", lw=0.8)
    ax.plot(exact[:, 0], exact[:, 1], "k-", lw=1.2, label="exact")
    styles = (("o", 4, "0.55", 2), ("o", 3, "C3", 4), ("^", 3, "C0", 3))
    for (label, step, x, rho, e), (marker, ms, colour, z) in zip(shown, styles):
        name = "stock (sph/rhosum + sph/idealgas)" if label == results[0][0] else f"pair dsph: {label}"
        ax.plot(x, rho, marker, ls="none", ms=ms, color=colour, zorder=z,
                label=f"{name}: mean |err| contact {e['contact'][1]:.4f}, shock {e['shock'][1]:.4f}")
    ax.set_xlim(-30.0, 45.0)
    ax.set_ylim(0.15, 1.1)
    ax.set_xlabel("x [lj]  (dashed: exact contact position)")
    ax.set_ylabel(r"density $\rho$ [lj]")
    ax.set_title("shock tube, density at t = 20: the stock input against the best dsph and cspm "
                 "rows", fontsize=10)
    ax.legend(fontsize=8, loc="lower left")
    fig.tight_layout()
    fig.savefig(f"{outdir}/shock-tube-density.png", dpi=100)
    plt.close(fig)


if __name__ == "__main__":
    main(sys.argv[1], sys.argv[2], sys.argv[3:])
