#!/usr/bin/env python3
"""Errors of the two-layer hydrostatic runs against the analytic column: a table (CSV +
Markdown) and one plot per density ratio.

Usage: analyse.py OUTDIR RUN [RUN ...]
  RUN = ratio:label:PREFIX   PREFIX.dump is the final state, PREFIX.log the LAMMPS log; a run
  without PREFIX.dump stopped early and is listed as failed with the error line of its log.

Per run, over the fluid particles (types 1, 2) at the end of the run:
  - interface particles: those with a particle of the other fluid within the kernel support
    (periodic in x), found here from the positions, the same rule for every run;
  - rho error at interface particles: |rho - rho_hyd| / rho_hyd, rho_hyd the hydrostatic
    density of the particle's own fluid at its height (Tait EOS, hydrostatic.py);
  - p error: p = B((rho/rho0)^7 - 1) of each particle (the EOS every pair style uses) minus
    the analytic p(y); RMS over all fluid particles and over the interface particles, relative
    to the analytic bottom pressure, and its signed mean over the fluid (a uniform offset: the
    box is closed, so a volume error shifts the whole profile);
  - particles more than one support outside the column (a blown-up run) are counted as
    "escaped" and left out of the other columns;
  - spurious velocity: max |v| over the fluid at the end, and the largest thermo value of
    max |v| over the second half of the run; relative to sqrt(g H).
"""
import csv
import math
import os
import re
import sys

import numpy as np
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt

from hydrostatic import COLUMNS, CUTOFF, DX, G, Column

WIDTH = COLUMNS * DX


def read_dump(path):
    with open(path) as handle:
        lines = handle.readlines()
    start = next(k for k, line in enumerate(lines) if line.startswith("ITEM: ATOMS"))
    names = lines[start].split()[2:]
    data = np.array([[float(v) for v in line.split()] for line in lines[start + 1:] if line.strip()])
    return {name: data[:, k] for k, name in enumerate(names)}


def read_thermo(path):
    """(time, max |v|) rows of the thermo output of a LAMMPS log."""
    rows, columns = [], None
    with open(path) as handle:
        for line in handle:
            words = line.split()
            if words[:2] == ["Step", "Time"]:
                columns = words
                continue
            if columns and words and words[0] == "Loop":
                columns = None
            elif columns and len(words) == len(columns):
                try:
                    values = [float(w) for w in words]
                except ValueError:
                    continue
                rows.append((values[columns.index("Time")], values[columns.index("c_vmax")]))
    return np.array(rows)


def failure(log):
    """Where a run that stopped early stopped, and its error line (without the source path)."""
    if not os.path.exists(log):
        return "no log"
    with open(log) as handle:
        text = handle.read()
    errors = [line.strip() for line in text.splitlines() if line.startswith("ERROR")]
    if not errors:
        return "no ERROR line in the log"
    why = re.sub(r"\s*\([^()]*\.cpp:\d+\)\s*$", "", errors[0])
    step = re.search(r"at step (\d+)", why)
    dt = re.findall(r"^\s*timestep\s+([0-9.eE+-]+)\s*$", text, re.M)  # the echo with ${dt} expanded
    if step and dt:
        return f"stopped at t = {int(step.group(1)) * float(dt[-1]):.4g} s: {why}"
    return why


def interface_mask(x, y, heavy):
    """Fluid particles with a particle of the other fluid inside the support."""
    dx = x[:, None] - x[None, :]
    dx -= WIDTH * np.round(dx / WIDTH)
    dy = y[:, None] - y[None, :]
    near = dx * dx + dy * dy < CUTOFF * CUTOFF
    other = heavy[:, None] != heavy[None, :]
    return np.any(near & other, axis=1)


def analyse(ratio, label, dump, log):
    col = Column(ratio)
    d = read_dump(dump)
    fluid = d["type"] <= 2
    x, y, rho = d["x"][fluid], d["y"][fluid], d["c_rho"][fluid]
    heavy = d["type"][fluid] == 1
    speed = np.hypot(d["vx"][fluid], d["vy"][fluid])
    finite = bool(np.all(np.isfinite(rho)) and np.all(np.isfinite(y)))
    inside = (y > -CUTOFF) & (y < col.y_top + CUTOFF)  # still in the column
    # Particles thrown out of the column (a blown-up run) are counted, not measured.
    x, y, rho, heavy, speed = x[inside], y[inside], rho[inside], heavy[inside], speed[inside]
    p = np.where(heavy, col.heavy.pressure(rho), col.light.pressure(rho))
    p_exact = col.pressure(y)
    rho_exact = col.density(y, heavy)
    iface = interface_mask(x, y, heavy)
    rel_rho = np.abs(rho - rho_exact) / rho_exact
    perr = (p - p_exact) / col.p_bottom

    def stat(values, how):
        return how(values) if values.size else math.nan
    thermo = read_thermo(log)
    t_end = thermo[-1, 0]
    late = thermo[thermo[:, 0] >= 0.5 * t_end]
    u_ref = math.sqrt(G * col.y_top)
    res = {
        "ratio": ratio, "run": label, "t_end_s": t_end, "fluid": int(fluid.sum()),
        "escaped": int((~inside).sum()), "interface": int(iface.sum()),
        "rho_err_iface_mean": stat(rel_rho[iface], np.mean), "rho_err_iface_max": stat(rel_rho[iface], np.max),
        "p_err_L2_fluid": stat(perr, lambda e: math.sqrt(np.mean(e ** 2))),
        "p_err_mean_fluid": stat(perr, np.mean),
        "p_err_L2_iface": stat(perr[iface], lambda e: math.sqrt(np.mean(e ** 2))),
        "vmax_end": stat(speed, np.max) / u_ref, "vmax_late": late[:, 1].max() / u_ref,
    }
    plot = {"t_end": t_end, "y": y, "p": p, "rho_rel": (rho - rho_exact) / rho_exact, "heavy": heavy, "iface": iface,
            "finite": finite}
    return res, plot, col


HEADER = ["ratio", "run", "t_end_s", "fluid", "escaped", "interface", "rho_err_iface_mean",
          "rho_err_iface_max", "p_err_L2_fluid", "p_err_mean_fluid", "p_err_L2_iface", "vmax_end", "vmax_late"]


def main(outdir, runs):
    results, plots = [], {}
    failed = []
    for spec in runs:
        ratio, label, prefix = spec.split(":", 2)
        if not os.path.exists(prefix + ".dump"):
            why = failure(prefix + ".log")
            failed.append((int(ratio), label, why))
            plots.setdefault(int(ratio), []).append((label, None, Column(int(ratio)), why))
            continue
        res, plot, col = analyse(int(ratio), label, prefix + ".dump", prefix + ".log")
        results.append(res)
        plots.setdefault(int(ratio), []).append((label, plot, col, ""))
    with open(f"{outdir}/two-layer-errors.csv", "w", newline="") as handle:
        writer = csv.writer(handle)
        writer.writerow(HEADER)
        for r in results:
            writer.writerow([r[k] for k in HEADER])
    md = ["| " + " | ".join(HEADER) + " |", "|" + "---|" * len(HEADER)]
    for r in results:
        cells = [str(r["ratio"]), r["run"], f"{r['t_end_s']:g}", str(r["fluid"]), str(r["escaped"]),
                 str(r["interface"])] + [f"{r[k]:.2e}" for k in HEADER[6:]]
        md.append("| " + " | ".join(cells) + " |")
    if failed:
        md += ["", "Runs that stopped before the end:", ""]
        md += [f"- ratio {ratio}, {label}: {why}" for ratio, label, why in failed]
        md.append("")
    with open(f"{outdir}/two-layer-errors.md", "w") as handle:
        handle.write("\n".join(md) + "\n")
    print("\n".join(md))

    for ratio, items in plots.items():
        n = len(items)
        fig, axes = plt.subplots(2, n, figsize=(2.6 * n, 7.5), sharey=True, squeeze=False)
        col = items[0][2]
        yy = np.linspace(0.0, col.y_top, 400)
        p_range = (-0.1 * col.p_bottom / 1e3, 1.3 * col.p_bottom / 1e3)
        r_range = (-2.0, 2.0)
        t_end = next((item[1]["t_end"] for item in items if item[1] is not None), 0.0)
        for k, (label, plot, _, why) in enumerate(items):
            ax_p, ax_r = axes[0, k], axes[1, k]
            for ax in (ax_p, ax_r):
                ax.axhline(col.y_interface, color="0.5", ls="--", lw=0.8)
            ax_p.plot(col.pressure(yy) / 1e3, yy, "k-", lw=1, label="analytic")
            ax_p.set_title(label, fontsize=9)
            ax_p.set_xlim(*p_range)
            ax_p.set_xlabel("pressure p [kPa]")
            ax_r.axvline(0.0, color="k", lw=1)
            ax_r.set_xlim(*r_range)
            ax_r.set_xlabel(r"$\rho/\rho_{hyd} - 1$ [%]")
            if plot is None:
                short = why.split(":")[0] if why.startswith("stopped") else "stopped early"
                for ax in (ax_p, ax_r):
                    ax.text(0.5, 0.3, short.replace(" s", " s\n", 1) + "\n(see the table)",
                            transform=ax.transAxes, ha="center", fontsize=8, color="C3")
                continue
            y, heavy, iface = plot["y"], plot["heavy"], plot["iface"]
            p_kpa, r_pct = plot["p"] / 1e3, 100 * plot["rho_rel"]
            for ax, values, (lo, hi) in ((ax_p, p_kpa, p_range), (ax_r, r_pct, r_range)):
                outside = int(np.sum((values < lo) | (values > hi)))
                if outside:
                    ax.text(0.03, 0.02, f"{outside} of {values.size} outside", transform=ax.transAxes,
                            fontsize=7, color="C3")
            ax_p.plot(plot["p"][heavy] / 1e3, y[heavy], ".", ms=2, color="C0", label="heavy")
            ax_p.plot(plot["p"][~heavy] / 1e3, y[~heavy], ".", ms=2, color="C1", label="light")
            ax_p.plot(plot["p"][iface] / 1e3, y[iface], "o", ms=3, mfc="none", color="C3", lw=0.5,
                      label="interface particle")
            ax_r.plot(100 * plot["rho_rel"][heavy], y[heavy], ".", ms=2, color="C0")
            ax_r.plot(100 * plot["rho_rel"][~heavy], y[~heavy], ".", ms=2, color="C1")
            ax_r.plot(100 * plot["rho_rel"][iface], y[iface], "o", ms=3, mfc="none", color="C3")
        for ax in axes[:, 0]:
            ax.set_ylabel("height y [m]")
            ax.set_ylim(-0.05, col.y_top + 0.05)
        axes[0, 0].legend(fontsize=7, loc="upper right")
        axes[1, 0].text(-1.9, col.y_interface + 0.01, "interface", fontsize=7, color="0.4")
        fig.suptitle(f"two-layer column, density ratio {ratio}, fluid particles at t = {t_end:g} s "
                     "(dashed: analytic interface height)", fontsize=10)
        fig.tight_layout(rect=(0, 0, 1, 0.96))
        fig.savefig(f"{outdir}/two-layer-ratio{ratio}.png", dpi=110)
        plt.close(fig)


if __name__ == "__main__":
    main(sys.argv[1], sys.argv[2:])
