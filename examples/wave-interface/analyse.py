#!/usr/bin/env python3
"""Tables and plots of examples/wave-interface: transmitted and reflected stress of a pulse
at a bonded interface against acoustic impedance theory.

Usage: analyse.py OUTDIR RUN [RUN ...]
  RUN = case:mode:density:dx:PREFIX   PREFIX-run/ and PREFIX-ref/ hold wave.dump,
        wave-final.dump and log.lammps of the two-material run and of the same pulse in the
        first material alone (the reference).

The stress is the compression -sigma_xx = p - s_xx of each particle, averaged over the
particles of each column (the strip is periodic in y): p from the EOS (Tait; for the
metals' Mie-Grueneisen its linear part rho0 c0^2 (1 - rho0/rho), exact to 1e-4 at these
strains), s_xx from fix dsph.  T and R are the peak compressions right of the interface and
left of it, each divided by the reference's right-running peak at the same time (the pulses
have travelled the same distance at the same resolution: the numerical attenuation
cancels); the pulse's left-running half is left out by its position.  The arrival error is
the transmitted peak's position against x_I + c2 (t - (x_I - x0) / c1), over c2, in
units of the time the wave needs for one particle spacing.
"""
import math
import os
import sys

import numpy as np
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "common"))
from lammps_output import snapshots  # noqa: E402
from markdown_table import write_table  # noqa: E402

# name: rho0, c0, G (0 for fluids), eos
MATERIALS = {
    "light": (1.0, 10.0, 0.0, "tait"), "heavy": (4.0, 10.0, 0.0, "tait"),
    "heavy_x1": (1.0, 10.0, 0.0, "tait"), "heavy_x1.5": (1.5, 10.0, 0.0, "tait"),
    "heavy_x2": (2.0, 10.0, 0.0, "tait"), "heavy_x10": (10.0, 10.0, 0.0, "tait"),
    "copper_epp": (8930.0, 3940.0, 47.7e9, "mg"), "steel_4340_epp": (7830.0, 4569.0, 81.8e9, "mg"),
    "aluminium_6061_t6_epp": (2703.0, 5240.0, 27.6e9, "mg"),
}
# The fluid pulse at the amplitude problem B was posed with (u0/c = 1e-3 per pulse): the Tait
# fluid's own nonlinearity, beside the linear theory.  Its rows go in the table; its profiles
# would repeat the linear fluid's figure.
NONLINEAR_FLUID = "fluid, u0/c 1e-3"
# case: (material 1, material 2, interface x, pulse centre x0, length unit label, scale)
CASES = {
    "fluid": ("light", "heavy", 200.0, 150.0, "x (length units)", 1.0),
    NONLINEAR_FLUID: ("light", "heavy", 200.0, 150.0, "x (length units)", 1.0),
    **{f"fluid-x{f}": ("light", f"heavy_x{f}", 200.0, 150.0, "x (length units)", 1.0) for f in ("1", "1.5", "2", "10")},
    "copper-steel": ("copper_epp", "steel_4340_epp", 0.1, 0.075, "x (mm)", 1e3),
    "steel-aluminium": ("steel_4340_epp", "aluminium_6061_t6_epp", 0.1, 0.075, "x (mm)", 1e3),
}


def longitudinal(name):
    rho0, c0, g, _ = MATERIALS[name]
    return math.sqrt(c0 * c0 + 4.0 * g / (3.0 * rho0))


def impedance(name):
    return MATERIALS[name][0] * longitudinal(name)


def spacing_label(case, dx):
    """The spacing as the tables and figures print it: in length units, or in mm."""
    scale = CASES[case][5]
    return f"{dx:g}" if scale == 1.0 else f"{dx * scale:g} mm"


def theory(case):
    z1, z2 = impedance(CASES[case][0]), impedance(CASES[case][1])
    return 2.0 * z2 / (z1 + z2), (z2 - z1) / (z1 + z2)


def compression(atoms, case, single):
    m1, m2 = CASES[case][0], CASES[case][1]
    names = np.where((atoms["type"] == 2) & (not single), m2, m1)
    rho0 = np.array([MATERIALS[n][0] for n in names])
    c0 = np.array([MATERIALS[n][1] for n in names])
    rho = atoms["c_rho"]
    if MATERIALS[m1][3] == "tait":
        p = rho0 * c0 * c0 / 7.0 * ((rho / rho0) ** 7 - 1.0)
    else:
        p = rho0 * c0 * c0 * (1.0 - rho0 / rho)
    return column_average(atoms, p - atoms.get("f_int[1]", np.zeros_like(p)))


def column_average(atoms, values):
    """(x, mean) per particle column of the strip: `values` (an array per atom, or a dump
    column's name) averaged over the atoms of each column."""
    if isinstance(values, str):
        values = atoms[values]
    columns = np.round(atoms["x"] / atoms["x"].max(), 9)
    _, inverse = np.unique(columns, return_inverse=True)
    counts = np.bincount(inverse)
    return np.bincount(inverse, atoms["x"]) / counts, np.bincount(inverse, values) / counts


def one_sided_strain_rates(case, x, reference):
    """The strain rate D_xx = dv/dx that linear acoustics gives each side of the interface,
    each continued across it, built from the reference pulse (the first material alone, at
    the same resolution and time, columns (xr, Dr)): the left side is the incident plus the
    reflected pulse, the right side the transmitted one, with the velocity coefficients
    (Z1 - Z2) / (Z1 + Z2) and 2 Z1 / (Z1 + Z2) and the transmitted pulse's length c2 / c1."""
    m1, m2, x_i, _, _, _ = CASES[case]
    xr, dr = reference
    c1, c2 = longitudinal(m1), longitudinal(m2)
    z1, z2 = impedance(m1), impedance(m2)
    left = np.interp(x, xr, dr) - (z1 - z2) / (z1 + z2) * np.interp(2.0 * x_i - x, xr, dr)
    right = 2.0 * z1 / (z1 + z2) * (c1 / c2) * np.interp(x_i + (c1 / c2) * (x - x_i), xr, dr)
    return left, right


def kink_width(case, prefix, dx):
    """10-90 % width (in spacings) of the strain-rate jump D_xx at the interface when the
    steepest point of the pulse's front reaches it (wave-kink.dump): the column-averaged
    strain rate, as a fraction of the way from the left side's acoustic profile to the right
    side's (one_sided_strain_rates), crosses 0.1 and 0.9 within four spacings of the
    interface."""
    x_i = CASES[case][2]
    xs, rate = column_average(snapshots(prefix + "-run/wave-kink.dump")[0], "f_int[7]")
    reference = column_average(snapshots(prefix + "-ref/wave-kink.dump")[0], "f_int[7]")
    near = np.abs(xs - x_i) < 4.0 * dx
    x = xs[near]
    low, high = one_sided_strain_rates(case, x, reference)
    fraction = (rate[near] - low) / (high - low)
    top = int(np.argmax(fraction > 0.9))    # the first column beyond 90 %
    below = np.nonzero(fraction[:top] < 0.1)[0]
    if fraction[top] <= 0.9 or len(below) == 0:
        return float("nan")
    k = below[-1]    # the last column below 10 % before it: 10 % is crossed after it

    def crossing(level, a):    # between columns a and a + 1, linearly
        return x[a] + (level - fraction[a]) / (fraction[a + 1] - fraction[a]) * (x[a + 1] - x[a])

    return (crossing(0.9, top - 1) - crossing(0.1, k)) / dx


def log_values(path):
    """(energy change, lowest esph, error line) of a log, from the thermo columns v_de and
    c_emin (in.wave-fluid and in.wave-metal)."""
    de, emin, error, columns = float("nan"), float("nan"), "", None
    if not os.path.exists(path):
        return de, emin, "no log"
    with open(path) as handle:
        for line in handle:
            if line.startswith("ERROR"):
                error = line.strip()[:70]
            words = line.split()
            if words[:1] == ["Step"]:
                columns = words if "v_de" in words else None
                continue
            if columns and len(words) == len(columns):
                try:
                    row = dict(zip(columns, map(float, words)))
                except ValueError:
                    continue
                de, emin = row["v_de"], min(row["c_emin"], emin if emin == emin else 0.0)
    return de, emin, error


def peak(x, values, window):
    """(position, value) of the largest of `values` inside `window`, from the parabola
    through the largest column and its two neighbours.  The largest column alone misses the
    peak of a pulse of half-width w by up to (dx / 2w)^2 (0.17 % at 0.25 mm in these
    pulses), as much as the modes differ by."""
    k = int(np.argmax(np.where(window, values, -np.inf)))
    if k == 0 or k == len(values) - 1:
        return x[k], values[k]
    left, mid, right = values[k - 1], values[k], values[k + 1]
    curvature = left - 2.0 * mid + right
    if curvature >= 0.0:
        return x[k], mid
    shift = 0.5 * (left - right) / curvature    # in columns, within +-1/2
    return x[k] + shift * 0.5 * (x[k + 1] - x[k - 1]), mid - 0.25 * (left - right) * shift


def measure(case, prefix, dx):
    m1, m2, x_i, x0, _, _ = CASES[case]
    run_final = snapshots(prefix + "-run/wave-final.dump")[0]
    ref_final = snapshots(prefix + "-ref/wave-final.dump")[0]
    xs, ps = compression(run_final, case, False)
    xr, pr = compression(ref_final, case, True)
    x_incident, incident = peak(xr, pr, xr > x_i + 5 * dx)
    x_t, transmitted = peak(xs, ps, xs > x_i + 5 * dx)
    t_th, r_th = theory(case)
    # The reflected pulse: beyond the pulse's left-running half (which is at x0 - c1 t).
    c1, c2 = longitudinal(m1), longitudinal(m2)
    t_arrival = (x_i - x0) / c1
    time = (x_i + 0.0 - x0) / c1 + (x_incident - x_i) / c1
    left_half = x0 - c1 * time
    window_r = (xs < x_i - 5 * dx) & (xs > left_half + 0.4 * (x_i - left_half))
    sign = 1.0 if r_th >= 0 else -1.0
    reflected = sign * peak(xs, sign * ps, window_r)[1]
    T, R = transmitted / incident, reflected / incident
    expected_x = x_i + c2 * (time - t_arrival)
    arrival = (x_t - expected_x) / dx    # in spacings = in spacing-crossing times
    return T, R, t_th, r_th, arrival, (xs, ps), (xr, pr)


def main():
    outdir = sys.argv[1]
    rows = []
    profiles = {}
    for spec in sys.argv[2:]:
        case, mode, density, dx, prefix = spec.split(":", 4)
        dx = float(dx)
        de, emin, error = log_values(prefix + "-run/log.lammps")
        try:
            T, R, t_th, r_th, arrival, _, _ = measure(case, prefix, dx)
        except (OSError, IndexError, ValueError) as failure:
            rows.append((case, mode, density, dx, None, None, None, None, None, None, de,
                         error or str(failure)[:60]))
            continue
        try:
            kink = kink_width(case, prefix, dx)
        except (OSError, IndexError, ValueError, TypeError):
            kink = float("nan")
        rows.append((case, mode, density, dx, T, R, t_th, r_th, arrival, kink, de, error))
        if density == "continuity" and case != NONLINEAR_FLUID:
            profiles.setdefault((case, dx), []).append((mode, prefix))
    lines = ["| case | interface | density | spacing | T | T error | R | R error | arrival (spacings) | "
             "strain-rate kink, 10-90 % (spacings) | energy change | note |",
             "|---|---|---|---|---|---|---|---|---|---|---|---|"]
    for case, mode, density, dx, T, R, t_th, r_th, arrival, kink, de, error in rows:
        spacing = spacing_label(case, dx)
        if T is None:
            lines.append(f"| {case} | {mode} | {density} | {spacing} | failed | | | | | | {de:.1e} | {error} |")
            continue
        lines.append(f"| {case} | {mode} | {density} | {spacing} | {T:.4f} | {100 * (T / t_th - 1):+.2f} % | "
                     f"{R:.4f} | {100 * (R / r_th - 1):+.2f} % | {arrival:+.2f} | {kink:.2f} | {de:.1e} | {error} |")
    lines.append("")
    for case in dict.fromkeys(row[0] for row in rows):
        t_th, r_th = theory(case)
        lines.append(f"theory {case}: T = {t_th:.4f}, R = {r_th:.4f}")
    write_table(outdir, "wave-interface.md", lines)

    # One figure per case and resolution: compression against x at three times, per mode.
    for (case, dx), runs in profiles.items():
        m1, m2, x_i, x0, label, scale = CASES[case]
        fig, axes = plt.subplots(len(runs), 1, figsize=(9, 2.2 * len(runs)), sharex=True)
        axes = np.atleast_1d(axes)
        for ax, (mode, prefix) in zip(axes, runs):
            snaps = snapshots(prefix + "-run/wave.dump")
            picks = [1, len(snaps) // 2, len(snaps) - 1] if len(snaps) > 3 else range(len(snaps))
            for k in picks:
                xs, ps = compression(snaps[k], case, False)
                ax.plot(xs * scale, ps, lw=1.0, label=f"{k}/{len(snaps) - 1} of the run")
            ax.axvline(x_i * scale, color="k", lw=0.6, ls=":")
            ax.set_ylabel(f"{mode}\n-sigma_xx")
        axes[0].legend(fontsize=7, loc="upper left")
        axes[0].set_title(f"{m1} | {m2}, spacing {spacing_label(case, dx)} (dotted: the interface)", fontsize=10)
        axes[-1].set_xlabel(label)
        fig.tight_layout()
        fig.savefig(os.path.join(outdir, f"wave-{case}-dx{dx:g}.png"), dpi=110)
        plt.close(fig)


if __name__ == "__main__":
    main()
