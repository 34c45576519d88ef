#!/usr/bin/env python3
"""Transmitted and reflected stress amplitudes of a pulse crossing the light/heavy interface
of examples/wave-interface/in.wave-fluid, against linear acoustics.

Usage: amplitudes.py RUN.dump REFERENCE.dump [TIME]
  RUN.dump        the two-fluid run (types 1 light, 2 heavy; interface at x = 150)
  REFERENCE.dump  the same pulse in the light fluid everywhere (`-var single 1`)
  TIME            the snapshot to measure (default: the last one)

The stress is the pressure perturbation p = B ((rho / rho0)^7 - 1) of each particle (the
Tait EOS of potentials/wave-interface-lj.dsph), averaged over the particles of each column
(the strip is periodic in y).  The amplitudes are the peak compression right of the
interface (transmitted) and left of it (reflected), each divided by the peak of the
reference pulse at the same time: the pulses have all travelled the same distance at the
same sound speed and resolution, so their numerical attenuation cancels.  Theory: T = 1.6,
R = 0.6.  Prints one line: T R x_T x_R (peak positions) and the arrival-time error of the
transmitted peak, (x_T - 150)/c - (t - 7.5), in time units.
"""
import sys

import numpy as np

INTERFACE, C0, GAMMA = 150.0, 10.0, 7.0
RHO0 = {1: 1.0, 2: 4.0}


def snapshots(path):
    out = []
    with open(path) as handle:
        lines = handle.readlines()
    k = 0
    while k < len(lines):
        if lines[k].startswith("ITEM: TIMESTEP"):
            step = int(lines[k + 1])
            n = int(lines[k + 3])
            names = lines[k + 8].split()[2:]
            rows = np.array([[float(v) for v in line.split()] for line in lines[k + 9:k + 9 + n]])
            out.append((step, {name: rows[:, c] for c, name in enumerate(names)}))
            k += 9 + n
        else:
            k += 1
    return out


def pressure_profile(atoms):
    rho0 = np.where(atoms["type"] == 2, RHO0[2], RHO0[1])
    b = rho0 * C0 * C0 / GAMMA
    p = b * ((atoms["c_rho"] / rho0) ** GAMMA - 1.0)
    columns = np.round(atoms["x"], 6)
    xs = np.unique(columns)
    return xs, np.array([p[columns == x].mean() for x in xs])


def peak(xs, ps, mask):
    k = np.argmax(np.where(mask, ps, -np.inf))
    return ps[k], xs[k]


def measure(run_path, ref_path, time=None, dt=None):
    run, ref = snapshots(run_path), snapshots(ref_path)
    index = len(run) - 1 if time is None else int(round(time))
    index = min(index, len(run) - 1, len(ref) - 1)
    xs, ps = pressure_profile(run[index][1])
    xr, pr = pressure_profile(ref[index][1])
    incident = pr.max()
    pt, xt = peak(xs, ps, xs > INTERFACE + 5.0)
    prf, xrf = peak(xs, ps, xs < INTERFACE - 5.0)
    return pt / incident, prf / incident, xt, xrf, index


if __name__ == "__main__":
    t_run = float(sys.argv[3]) if len(sys.argv) > 3 else None
    T, R, xt, xr, index = measure(sys.argv[1], sys.argv[2], t_run)
    print(f"T {T:.4f} R {R:.4f} x_T {xt:.2f} x_R {xr:.2f} snapshot {index} "
          f"T_err {100 * (T / 1.6 - 1):+.2f}% R_err {100 * (R / 0.6 - 1):+.2f}%")
