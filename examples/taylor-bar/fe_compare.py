#!/usr/bin/env python3
"""The Taylor bar's finite-element mesh study (taylor-fe-reference) beside pair dsph's foot.

Usage: fe_compare.py OUTDIR --fe fe-NRxNZ.txt ... --sph taylor-TAG.log ...

Each fe-*.txt is the output of `taylor-fe-reference --nr NR --nz NZ --every 4` (a report
line every 4 us, then the closing line); each taylor-TAG.log a log of in.taylor-bar, whose
thermo rows hold the length and the foot radius.  Writes fe-reference.md (the mesh study,
then the foot against time beside the SPH runs) and fe-foot-history.png.
"""
import os
import sys

import numpy as np
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "common"))
from lammps_output import key_values, last_lines, thermo_rows  # noqa: E402
from markdown_table import write_table  # noqa: E402

FOOT_AXI = 9.206    # Abaqus CAX4R, 10 x 36 elements (mm)
TIMES = (0.0, 24.0, 40.0, 48.0, 56.0, 80.0)    # us; at 0 the measures read the radius 3.2 mm
RADIUS = 3.2    # mm
THERMO_COLUMNS = 10    # in.taylor-bar: step time dt ke esum etot length foot epsmax int[1]


def read_fe(path):
    """The reports as arrays (time in us, foot and length in mm) and the closing line."""
    times, feet, lengths, closing = [0.0], [RADIUS], [32.4], {}
    with open(path) as handle:
        for line in handle:
            values = dict(word.split("=", 1) for word in line.split() if "=" in word)
            if "status" in values:
                closing = values
            elif "time_us" in values:
                times.append(float(values["time_us"]))
                feet.append(float(values["foot_mm"]))
                lengths.append(float(values["length_mm"]))
    if closing:    # the end, or where an element turned inside out
        times.append(float(closing["time_us"]))
        feet.append(float(closing["foot_mm"]))
        lengths.append(float(closing["length_mm"]))
    return np.array(times), np.array(feet), np.array(lengths), closing


def read_sph(path):
    """Time (us) and foot radius (mm) from the thermo rows; the spacing from the closing line."""
    rows = thermo_rows(path, THERMO_COLUMNS)
    words = key_values(last_lines(path, "taylor-bar:").get("taylor-bar:", [])[1:])
    if "dx" not in words:
        return rows[:, 1] * 1e6, rows[:, 7] * 1e3, None
    # the thermo rows come every 100 steps; the closing line is the end itself
    times = np.append(rows[:, 1], float(words["time"])) * 1e6
    feet = np.append(rows[:, 7], float(words["foot_radius"])) * 1e3
    return times, feet, float(words["dx"])


def at(times, values, t):
    """Linear interpolation; None outside the series."""
    if len(times) == 0 or t < times[0] - 1e-9 or t > times[-1] + 1e-6:
        return None
    return float(np.interp(t, times, values))


def fmt(value, digits=3):
    return "–" if value is None else f"{value:.{digits}f}"


def main():
    args = sys.argv[1:]
    if len(args) < 3 or "--fe" not in args:
        sys.exit(__doc__)
    outdir = args[0]
    split = args.index("--sph") if "--sph" in args else len(args)
    fe_paths, sph_paths = args[args.index("--fe") + 1:split], args[split + 1:]
    fe = [(os.path.basename(p), *read_fe(p)) for p in fe_paths]
    for name, _, _, _, closing in fe:
        if not closing:
            print(f"fe_compare.py: {name} has no closing line (the run did not end); left out")
    fe = [run for run in fe if run[4]]
    sph = [read_sph(p) for p in sph_paths]
    for path, (_, _, dx) in zip(sph_paths, sph):
        if dx is None:
            print(f"fe_compare.py: {path} has no closing line (the run did not end); left out")
    sph = [run for run in sph if run[2] is not None]

    lines = ["| mesh (elements across x along) | elements | ran to (us) | foot at 40 us (mm) | at 48 us | "
             "at the end (mm) | length at the end (mm) | largest plastic strain | energy change |",
             "|---|---|---|---|---|---|---|---|---|"]
    for name, times, feet, lengths, closing in fe:
        lines.append(f"| {closing['nr']} x {closing['nz']} | {closing['elements']} | "
                     f"{float(closing['time_us']):.1f}{'' if closing['status'] == 'ok' else ' (inverted)'} | "
                     f"{fmt(at(times, feet, 40.0))} | {fmt(at(times, feet, 48.0))} | {feet[-1]:.3f} | "
                     f"{lengths[-1]:.3f} | {float(closing['max_plastic']):.2f} | "
                     f"{float(closing['energy_change']):.1e} |")
    lines += ["", "Foot radius (mm) against time: the finest mesh that reaches the time, and pair dsph "
              "(the SPH runs given), with their difference from that mesh:", ""]
    header = "| time (us) | finite elements (mesh) |" + "".join(
        f" SPH R/dx = {RADIUS / (dx * 1e3):.0f} |" for _, _, dx in sph)
    lines += [header, "|---|---|" + "---|" * len(sph)]
    for t in TIMES:
        finest = None
        for name, times, feet, lengths, closing in fe:
            value = at(times, feet, t)
            if value is not None and (finest is None or int(closing["elements"]) > finest[2]):
                finest = (value, f"{closing['nr']} x {closing['nz']}", int(closing["elements"]))
        row = f"| {t:.0f} | {fmt(finest[0]) + ' (' + finest[1] + ')' if finest else '–'} |"
        for times, feet, dx in sph:
            value = at(times, feet, t)
            if value is None or finest is None:
                row += f" {fmt(value)} |"
            else:
                row += f" {value:.3f} ({100 * (value / finest[0] - 1):+.1f} %) |"
        lines.append(row)
    write_table(outdir, "fe-reference.md", lines)

    fig, ax = plt.subplots(figsize=(7, 4.5))
    for name, times, feet, lengths, closing in fe:
        ax.plot(times, feet, "-", lw=1.5, label=f"finite elements {closing['nr']} x {closing['nz']}"
                + ("" if closing["status"] == "ok" else " (to inversion)"))
    for times, feet, dx in sph:
        ax.plot(times, feet, "--o", ms=3, lw=1, label=f"pair dsph isph, R/dx = {RADIUS / (dx * 1e3):.0f}")
    ax.axhline(FOOT_AXI, color="grey", lw=0.8, ls=":")
    ax.annotate("benchmark (CAX4R 10 x 36) at 80 us", (2, FOOT_AXI + 0.08), color="grey", fontsize=8)
    ax.set_xlabel("time (us)")
    ax.set_ylabel("foot radius (mm)")
    ax.set_title("Taylor bar: the foot radius, axisymmetric finite elements and SPH")
    ax.legend(fontsize=8, loc="lower right")
    ax.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(os.path.join(outdir, "fe-foot-history.png"), dpi=120)


if __name__ == "__main__":
    main()
