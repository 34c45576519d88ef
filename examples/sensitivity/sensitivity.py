#!/usr/bin/python3
"""Sensitivity of DSPH to a fading jump, and the adaptive method's bound.

Every approximation is computed by the standalone tool (dsph-approx); this script only
builds the particle sets, runs the tool, and turns its outputs into errors, tables and
plots.

The field is f = g(x) + J*H, where H = 1 on material 2 and 0 on material 1, and J runs
from 1 through 0 to -1 (fine, logarithmic steps near 0).  The fields g of the required
cases are polynomials on each side:
  linear        x + 0.5 y - 0.3 z on both sides (continuous: at J = 0 the jump has faded)
  quadratic     x^2 + 0.5 xy + 0.5 y^2 - 0.3 z^2 on both sides (continuous)
  pw-linear     the linear g on material 1, 0.5 - 0.5 x + y + 0.2 z on material 2 (a jump
                that varies along the interface, plus J)
  pw-quadratic  the quadratic g on material 1 and g + psi + 2 psi^2 (planar, psi = x - 1/2)
                or g + 3 psi (curved, psi = R^2 - r^2) on material 2: continuous at J = 0
                with a change of slope
The extra (robustness) cases use fields no quadratic reproduces:
  smooth        sin(3x) cos(2y) + x + 0.2 z on both sides
  pw-cone       the quadratic g on material 1 and g + phi + 2 phi^2 on material 2, phi = R - r
                (distance to the sphere/circle), continuous with a change of slope

Cases (all lengths in units of the box, L = 1):
  1d        the Table 1 set-up: x_i = i dx, i = 1..20, dx = 1/20, interface between
            particles 10 and 11, h = 1.5 dx
  2d, 3d    a lattice of spacing dx = 1/40 (2D) or 1/16 (3D) in the unit box, regular or
            jittered (+-0.15 dx per axis, seeded); interface planar (x = 1/2) or curved
            (circle / sphere of radius R = 0.3 at the centre, material 2 inside);
            h = 1.3 dx.  Extra cases also at other resolutions (n particles per side).
Errors: the RMS over the interface particles (the tool's interface flag) whose support
lies inside the box, of f_approx - f_exact and of |grad_approx - grad_exact|.

Outputs in --out: sensitivity.csv (every case, J and method), crossover.csv/.md (where
DSPH becomes worse than CSPM and ISPH), adaptive-bound.csv/.md (the worst ratio of
adaptive's error to min(CSPM, DSPH) over J, per case, required and extra cases),
refinement.csv/.md (J = 0 errors against h), sensitivity.md (all tables),
sensitivity-f.png, sensitivity-grad.png, sensitivity-profiles.png.

usage: sensitivity.py --approx PATH/dsph-approx --out DIR [--check]
  --check  exit with status 1 if adaptive's error exceeds 1.10 min(CSPM, DSPH) in a
           required case
"""
import argparse
import csv
import os
import subprocess
import sys
import tempfile
from dataclasses import dataclass

import numpy as np
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt

BOUND = 1.10  # adaptive must stay within 10 % of the better of CSPM and DSPH
# Errors below this (fields and gradients are of order one) are round-off: a ratio of two
# round-off errors says nothing, so both sides of a ratio are floored here.
ROUND_OFF = 1e-12
STEPS = (1.0, 0.5, 0.2, 0.1, 0.05, 0.02, 0.01, 0.005, 0.002, 0.001, 0.0005, 0.0002, 0.0001)
JUMPS = tuple(sorted([-s for s in STEPS] + [0.0] + list(STEPS)))
METHODS = ("isph", "cspm", "dsph", "adaptive")
LABEL = {"isph": "ISPH", "cspm": "CSPM", "dsph": "DSPH", "adaptive": "adaptive"}
STYLE = {"isph": ("tab:orange", "s", "-"), "cspm": ("tab:green", "^", "-"), "dsph": ("tab:blue", "o", "-"),
         "adaptive": ("k", "", "--")}
JITTER = 0.15
RADIUS = 0.3


@dataclass(frozen=True)
class Case:
    dim: int
    interface: str  # planar or curved
    jitter: bool
    field: str  # linear, quadratic, pw-linear, pw-quadratic; extra: smooth, pw-cone
    n: int = 0  # particles per side; 0: the default (20 in 1D, 40 in 2D, 16 in 3D)

    @property
    def name(self):
        size = f"-n{self.n}" if self.n else ""
        if self.dim == 1:
            return f"1d-table1-{self.field}{size}"
        return f"{self.dim}d-{self.interface}-{'jittered' if self.jitter else 'regular'}-{self.field}{size}"


FIELDS = ("linear", "quadratic", "pw-linear", "pw-quadratic")
REQUIRED = [Case(1, "planar", False, f) for f in FIELDS] + [
    Case(d, s, j, f) for d in (2, 3) for s in ("planar", "curved") for j in (False, True) for f in FIELDS]
# Beyond the brief: fields that no quadratic reproduces, and other resolutions.
EXTRA = [Case(1, "planar", False, "smooth")] + [
    Case(d, "curved", j, f) for d in (2, 3) for j in (False, True) for f in ("smooth", "pw-cone")] + [
    Case(2, "curved", False, "pw-cone", 20), Case(2, "curved", True, "pw-cone", 80), Case(2, "curved", False, "smooth", 20),
    Case(3, "curved", False, "pw-cone", 12), Case(3, "curved", False, "pw-cone", 20), Case(3, "curved", True, "smooth", 12)]
CASES = REQUIRED + EXTRA
# The sensitivity study: the jump fades into a smooth field (1D and 2D; ISPH run too).
STUDY = [Case(1, "planar", False, f) for f in ("linear", "quadratic")] + [
    Case(2, s, j, f) for s in ("planar", "curved") for j in (False, True) for f in ("linear", "quadratic")]
# The cases of the sensitivity plots (regular particles, as in the paper's tests).
SWEEP = [c for c in STUDY if not c.jitter]


class Geometry:
    """Particles of one case: positions (N x 3), volume, material, signed distance phi into
    material 2 and its gradient, the smoothing length, and the mask of particles whose
    support lies inside the box."""

    def __init__(self, case, n=None, seed=20250204):
        dim = case.dim
        n = n or case.n or None
        if dim == 1:
            n = n or 20
            dx = 1.0 / n
            x = np.zeros((n, 3))
            x[:, 0] = np.arange(1, n + 1) * dx  # Table 1: x_i = i dx
            lo, hi = 0.5 * dx, (n + 0.5) * dx
            self.h = 1.5 * dx
            x_interface = (n // 2 + 0.5) * dx  # between particles 10 and 11
        else:
            n = n or (40 if dim == 2 else 16)
            dx = 1.0 / n
            axes = [(np.arange(n) + 0.5) * dx] * dim
            grid = np.stack(np.meshgrid(*axes, indexing="ij"), -1).reshape(-1, dim)
            x = np.zeros((len(grid), 3))
            x[:, :dim] = grid
            if case.jitter:
                rng = np.random.default_rng(seed)
                x[:, :dim] += rng.uniform(-JITTER * dx, JITTER * dx, (len(grid), dim))
            lo, hi = 0.0, 1.0
            self.h = 1.3 * dx
            x_interface = 0.5
        self.dim, self.dx, self.x = dim, dx, x
        self.volume = np.full(len(x), dx ** dim)
        self.grad_phi = np.zeros((len(x), 3))
        if case.interface == "planar":
            self.phi = x[:, 0] - x_interface
            self.grad_phi[:, 0] = 1.0
        else:
            offset = x[:, :dim] - 0.5
            r = np.linalg.norm(offset, axis=1)
            self.phi = RADIUS - r
            self.grad_phi[:, :dim] = -offset / r[:, None]
        self.material = np.where(self.phi > 0, 2, 1)
        support = 2.0 * self.h
        self.inner = np.all((x[:, :dim] - lo >= support) & (hi - x[:, :dim] >= support), axis=1)
        self.interface_x = x_interface


def smooth_part(kind, x):
    """g and grad g of the smooth part (linear or quadratic)."""
    X, Y, Z = x[:, 0], x[:, 1], x[:, 2]
    if kind == "linear":
        g = X + 0.5 * Y - 0.3 * Z
        grad = np.stack([np.ones_like(X), np.full_like(X, 0.5), np.full_like(X, -0.3)], 1)
    elif kind == "quadratic":
        g = X * X + 0.5 * X * Y + 0.5 * Y * Y - 0.3 * Z * Z
        grad = np.stack([2 * X + 0.5 * Y, 0.5 * X + Y, -0.6 * Z], 1)
    else:
        g = np.sin(3 * X) * np.cos(2 * Y) + X + 0.2 * Z
        grad = np.stack([3 * np.cos(3 * X) * np.cos(2 * Y) + 1, -2 * np.sin(3 * X) * np.sin(2 * Y),
                         np.full_like(X, 0.2)], 1)
    return g, grad


def sample(case, geo, jump):
    """f and its exact gradient at the particles for jump J."""
    base = {"pw-linear": "linear", "pw-quadratic": "quadratic", "pw-cone": "quadratic"}.get(case.field, case.field)
    f, grad = smooth_part(base, geo.x)
    on2 = geo.material == 2
    X, Y, Z = geo.x[:, 0], geo.x[:, 1], geo.x[:, 2]
    if case.field == "pw-linear":
        # Another plane on material 2.
        f = np.where(on2, 0.5 - 0.5 * X + Y + 0.2 * Z, f)
        grad = np.where(on2[:, None], np.array([-0.5, 1.0, 0.2]), grad)
    elif case.field == "pw-quadratic":
        # A quadratic polynomial on material 2, equal to g on the interface.
        if case.interface == "planar":
            psi, dpsi = geo.phi, geo.grad_phi
            extra, dextra = psi + 2.0 * psi ** 2, dpsi * (1.0 + 4.0 * psi)[:, None]
        else:
            offset = np.zeros_like(geo.x)
            offset[:, :geo.dim] = geo.x[:, :geo.dim] - 0.5
            extra, dextra = 3.0 * (RADIUS ** 2 - np.sum(offset ** 2, axis=1)), -6.0 * offset
        f = f + np.where(on2, extra, 0.0)
        grad = grad + np.where(on2[:, None], dextra, 0.0)
    elif case.field == "pw-cone":
        # The distance to the interface, which no quadratic reproduces near a curved one.
        extra = geo.phi + 2.0 * geo.phi ** 2
        dextra = geo.grad_phi * (1.0 + 4.0 * geo.phi)[:, None]
        f = f + np.where(on2, extra, 0.0)
        grad = grad + np.where(on2[:, None], dextra, 0.0)
    f = f + jump * on2
    grad[:, geo.dim:] = 0.0
    return f, grad


def write_particles(path, geo, f):
    ids = np.arange(1, len(f) + 1)
    data = np.column_stack([ids, geo.x, geo.volume, geo.material, f])
    np.savetxt(path, data, delimiter=",", header="id,x,y,z,volume,material,f", comments="",
               fmt=["%d", "%.17g", "%.17g", "%.17g", "%.17g", "%d", "%.17g"])


def run_tool(exe, particles, dim, h, method, out):
    cmd = [exe, "--particles", particles, "--dim", str(dim), "--h", repr(h), "--method", method, "--out", out]
    subprocess.run(cmd, check=True, stdout=subprocess.DEVNULL)
    # id,interface,fallback,f,gx,gy,gz in input order
    return np.loadtxt(out, delimiter=",", skiprows=1, ndmin=2)


def interface_errors(result, geo, f, grad):
    mask = (result[:, 1] > 0) & geo.inner
    ef = result[mask, 3] - f[mask]
    eg = np.linalg.norm(result[mask][:, 4:7] - grad[mask], axis=1)
    return int(mask.sum()), float(np.sqrt(np.mean(ef ** 2))), float(np.sqrt(np.mean(eg ** 2))), int(result[:, 2].sum())


def measure(exe, work, case, methods, jumps=JUMPS, geo=None):
    """Rows {case, J, method, n_interface, f_L2, grad_L2, fallback} for every J and method."""
    geo = geo or Geometry(case)
    rows = []
    particles = os.path.join(work, "in.csv")
    for jump in jumps:
        f, grad = sample(case, geo, jump)
        write_particles(particles, geo, f)
        for method in methods:
            result = run_tool(exe, particles, geo.dim, geo.h, method, os.path.join(work, "out.csv"))
            n, ef, eg, fallback = interface_errors(result, geo, f, grad)
            rows.append({"case": case.name, "dim": case.dim, "interface": case.interface,
                         "particles": "jittered" if case.jitter else "regular", "field": case.field,
                         "J": jump, "method": method, "n_interface": n, "f_L2": ef, "grad_L2": eg,
                         "fallback": fallback})
    return rows


def table(rows, case, method, quantity):
    sel = sorted((r["J"], r[quantity]) for r in rows if r["case"] == case and r["method"] == method)
    return np.array([j for j, _ in sel]), np.array([v for _, v in sel])


def crossing(jumps, dsph, other, side):
    """Smallest |J| on one side (+1 or -1) from which DSPH is at least as good as `other`
    at every larger |J| of the sweep, interpolated in log|J| between sweep points.
    Returns (J, note)."""
    keep = (np.sign(jumps) == side)
    js, d, o = np.abs(jumps[keep]), dsph[keep], other[keep]
    order = np.argsort(js)
    js, d, o = js[order], np.maximum(d[order], ROUND_OFF), np.maximum(o[order], ROUND_OFF)
    at_zero_d = np.maximum(dsph[jumps == 0.0], ROUND_OFF)[0]
    at_zero_o = np.maximum(other[jumps == 0.0], ROUND_OFF)[0]
    if at_zero_d <= at_zero_o * (1 + 1e-9):
        return 0.0, "DSPH never worse"
    better = d <= o
    if not better[-1]:
        return np.nan, "DSPH worse at every J"
    k = len(js) - 1
    while k > 0 and better[k - 1]:
        k -= 1
    if k == 0:
        return side * js[0], f"DSPH better from the smallest |J| = {js[0]:g}"
    # log-linear interpolation of log(d/o) between js[k-1] (worse) and js[k] (better)
    a, b = np.log(d[k - 1] / o[k - 1]), np.log(d[k] / o[k])
    t = a / (a - b)
    return side * float(np.exp(np.log(js[k - 1]) + t * (np.log(js[k]) - np.log(js[k - 1])))), ""


def bound_rows(rows):
    out = []
    for case in CASES:
        rec = {"case": case.name}
        for quantity in ("f_L2", "grad_L2"):
            worst, worst_j, values = 0.0, None, None
            js, c = table(rows, case.name, "cspm", quantity)
            _, d = table(rows, case.name, "dsph", quantity)
            _, a = table(rows, case.name, "adaptive", quantity)
            best = np.maximum(np.minimum(c, d), ROUND_OFF)
            ratio = np.maximum(a, ROUND_OFF) / best
            k = int(np.argmax(ratio))
            worst, worst_j = float(ratio[k]), float(js[k])
            values = (float(c[k]), float(d[k]), float(a[k]))
            q = quantity.split("_")[0]
            rec[f"{q}_worst_ratio"] = worst
            rec[f"{q}_at_J"] = worst_j
            rec[f"{q}_cspm"], rec[f"{q}_dsph"], rec[f"{q}_adaptive"] = values
            rec[f"{q}_mean_ratio"] = float(np.mean(ratio))
        out.append(rec)
    return out


def write_csv(path, rows):
    with open(path, "w", newline="") as handle:
        writer = csv.DictWriter(handle, fieldnames=list(rows[0].keys()))
        writer.writeheader()
        writer.writerows(rows)


def fmt_j(j):
    return "—" if j is None or (isinstance(j, float) and np.isnan(j)) else f"{j:+.3g}"


def crossover_tables(rows):
    out, md = [], []
    md.append("| case | quantity | error at J = 0: ISPH / CSPM / DSPH | DSPH better than CSPM for J ≥ | "
              "for J ≤ | DSPH better than ISPH for J ≥ | for J ≤ |")
    md.append("|---|---|---|---|---|---|---|")
    for case in STUDY:
        for quantity, label in (("f_L2", "f"), ("grad_L2", "grad f")):
            js, d = table(rows, case.name, "dsph", quantity)
            _, c = table(rows, case.name, "cspm", quantity)
            _, i = table(rows, case.name, "isph", quantity)
            zero = js == 0.0
            rec = {"case": case.name, "quantity": label,
                   "isph_J0": float(i[zero][0]), "cspm_J0": float(c[zero][0]), "dsph_J0": float(d[zero][0])}
            cells = []
            for other_name, other in (("cspm", c), ("isph", i)):
                for side in (1, -1):
                    j, note = crossing(js, d, other, side)
                    key = f"vs_{other_name}_{'pos' if side > 0 else 'neg'}"
                    rec[key] = j
                    rec[key + "_note"] = note
                    cells.append(note if note and not note.startswith("DSPH better from") else fmt_j(j))
            out.append(rec)
            md.append(f"| {case.name} | {label} | {rec['isph_J0']:.2e} / {rec['cspm_J0']:.2e} / "
                      f"{rec['dsph_J0']:.2e} | " + " | ".join(cells) + " |")
    return out, md


def bound_markdown(bounds, cases, title):
    names = {c.name for c in cases}
    bounds = [b for b in bounds if b["case"] in names]
    md = [title, "", "| case | f: worst adaptive / min(CSPM, DSPH) | at J | grad: worst ratio | at J |",
          "|---|---|---|---|---|"]
    def at(b, q):  # the J of the worst ratio, shown only where adaptive is worse than the better one
        return f"{b[q + '_at_J']:+g}" if b[q + "_worst_ratio"] > 1.0005 else "—"

    for b in bounds:
        md.append(f"| {b['case']} | {b['f_worst_ratio']:.3f} | {at(b, 'f')} | {b['grad_worst_ratio']:.3f} | "
                  f"{at(b, 'grad')} |")
    wf = max(b["f_worst_ratio"] for b in bounds)
    wg = max(b["grad_worst_ratio"] for b in bounds)
    md.append("")
    md.append(f"Worst over these {len(bounds)} cases and {len(JUMPS)} values of J: f {wf:.3f}, grad {wg:.3f} "
              f"(bound {BOUND:.2f}; errors below {ROUND_OFF:g} count as {ROUND_OFF:g}).")
    over = [b["case"] for b in bounds if max(b["f_worst_ratio"], b["grad_worst_ratio"]) > BOUND]
    md.append(f"Cases above the bound: {', '.join(over) if over else 'none'}.")
    return md, max(wf, wg)


def plot_sweep(rows, quantity, path, ylabel):
    fig, axes = plt.subplots(3, 2, figsize=(12, 12), sharex=True)
    for ax, case in zip(axes.flat, SWEEP):
        for method in METHODS:
            js, v = table(rows, case.name, method, quantity)
            colour, marker, line = STYLE[method]
            ax.plot(js, np.maximum(v, ROUND_OFF), ls=line, marker=marker, ms=3.5, color=colour,
                    lw=1.8 if method == "adaptive" else 1.2, label=LABEL[method], zorder=3 if method == "adaptive" else 2)
        ax.set_xscale("symlog", linthresh=1e-4, linscale=0.5)
        ax.set_yscale("log")
        ax.axvline(0.0, color="grey", ls=":", lw=1)
        ax.grid(True, which="major", alpha=0.3)
        where = ("1D, Table 1 set-up" if case.dim == 1 else
                 f"2D {case.interface} interface, {'jittered' if case.jitter else 'regular'} particles")
        ax.set_title(f"{where}; g {case.field}", fontsize=10)
        ax.set_ylabel(ylabel)
    for ax in axes[-1]:
        ax.set_xlabel("jump J across the interface (units of f; symlog axis, linear within ±1e-4)")
    axes[0, 0].legend(loc="lower right", fontsize=9)
    fig.suptitle("Interface RMS error against the jump J, f = g + J·H (J = 0: continuous field)", fontsize=12)
    fig.tight_layout(rect=(0, 0, 1, 0.97))
    fig.savefig(path, dpi=110)
    plt.close(fig)


def plot_profiles(exe, work, path):
    """f and df/dx along the 1D Table 1 set-up for three jumps, the interface marked."""
    case = Case(1, "planar", False, "quadratic")
    geo = Geometry(case)
    particles = os.path.join(work, "profile.csv")
    fig, axes = plt.subplots(2, 3, figsize=(14, 7.5), sharex=True)
    x = geo.x[:, 0]
    for col, jump in enumerate((1.0, 0.05, 0.0)):
        f, grad = sample(case, geo, jump)
        write_particles(particles, geo, f)
        results = {m: run_tool(exe, particles, 1, geo.h, m, os.path.join(work, "profile-out.csv"))
                   for m in ("cspm", "dsph", "adaptive")}
        for row, (k, exact, name) in enumerate(((3, f, "f"), (4, grad[:, 0], "df/dx"))):
            ax = axes[row, col]
            for side in (1, 2):
                m = geo.material == side
                ax.plot(x[m], exact[m], "k-", lw=1.5, label="exact" if side == 1 else None)
            shown = (x > 0.3) & (x < 0.75)
            values = [exact[shown]]
            for method, res in results.items():
                colour, marker, _ = STYLE[method]
                ax.plot(x, res[:, k], ls="none", marker=marker or "x", ms=5 if method != "adaptive" else 8,
                        mew=1.5, color=colour, label=LABEL[method])
                values.append(res[shown, k])
            ax.axvline(geo.interface_x, color="grey", ls=":", lw=1.2, label="interface")
            ax.set_xlim(0.3, 0.75)
            lo, hi = min(v.min() for v in values), max(v.max() for v in values)
            ax.set_ylim(lo - 0.08 * (hi - lo), hi + 0.08 * (hi - lo))
            ax.set_ylabel(f"{name} (units of f{'' if name == 'f' else ' / L'})")
            if row == 0:
                ax.set_title(f"J = {jump:g}")
            ax.grid(True, alpha=0.3)
    for ax in axes[-1]:
        ax.set_xlabel("x (units of the box length L; particles 6..15 of 20)")
    axes[0, 0].legend(fontsize=8, loc="upper left")
    fig.suptitle("1D Table 1 set-up, g = x², f = g + J·H: exact field and the operators' values", fontsize=12)
    fig.tight_layout(rect=(0, 0, 1, 0.96))
    fig.savefig(path, dpi=110)
    plt.close(fig)


def refinement(exe, work):
    """J = 0 (continuous quadratic field), 2D planar regular interface, n = 20, 40, 80."""
    rows = []
    for n in (20, 40, 80):
        case = Case(2, "planar", False, "quadratic")
        geo = Geometry(case, n=n)
        for r in measure(exe, work, case, ("cspm", "dsph", "adaptive"), jumps=(0.0,), geo=geo):
            r["n"] = n
            r["h"] = geo.h
            rows.append(r)
    md = ["| n (particles per side) | h | method | interface particles | f RMS error | grad RMS error |",
          "|---|---|---|---|---|---|"]
    for r in rows:
        md.append(f"| {r['n']} | {r['h']:.5f} | {r['method']} | {r['n_interface']} | {r['f_L2']:.3e} | "
                  f"{r['grad_L2']:.3e} |")
    md.append("")
    for method in ("cspm", "dsph"):
        sel = [r for r in rows if r["method"] == method]
        for q in ("f_L2", "grad_L2"):
            e = np.array([r[q] for r in sel])
            h = np.array([r["h"] for r in sel])
            if np.all(e < ROUND_OFF):
                md.append(f"- {method} {q.split('_')[0]}: exact to round-off at every h")
                continue
            order = np.polyfit(np.log(h), np.log(e), 1)[0]
            md.append(f"- {method} {q.split('_')[0]}: observed order {order:.2f} in h")
    return rows, md


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--approx", required=True)
    ap.add_argument("--out", required=True)
    ap.add_argument("--check", action="store_true")
    args = ap.parse_args()
    os.makedirs(args.out, exist_ok=True)

    rows = []
    with tempfile.TemporaryDirectory() as work:
        for case in CASES:
            methods = METHODS if case in STUDY else ("cspm", "dsph", "adaptive")
            rows += measure(args.approx, work, case, methods)
        refine_rows, refine_md = refinement(args.approx, work)
        plot_profiles(args.approx, work, os.path.join(args.out, "sensitivity-profiles.png"))

    write_csv(os.path.join(args.out, "sensitivity.csv"), rows)
    cross, cross_md = crossover_tables(rows)
    write_csv(os.path.join(args.out, "crossover.csv"), cross)
    bounds = bound_rows(rows)
    write_csv(os.path.join(args.out, "adaptive-bound.csv"), bounds)
    bound_md, worst = bound_markdown(bounds, REQUIRED, "### Required cases (polynomial fields)")
    extra_md, worst_extra = bound_markdown(bounds, EXTRA, "### Extra cases (non-polynomial fields, other resolutions)")
    bound_md += [""] + extra_md
    write_csv(os.path.join(args.out, "refinement.csv"), refine_rows)
    fallbacks = sum(r["fallback"] for r in rows)

    plot_sweep(rows, "f_L2", os.path.join(args.out, "sensitivity-f.png"), "interface RMS error of f (units of f)")
    plot_sweep(rows, "grad_L2", os.path.join(args.out, "sensitivity-grad.png"),
               "interface RMS error of grad f (units of f / L)")

    text = ["# Sensitivity: DSPH when the jump fades, and the adaptive bound", "",
            f"f = g + J·H, J in {len(JUMPS)} steps from -1 to 1; interface RMS errors from dsph-approx. "
            f"Fallbacks over all runs: {fallbacks}.", "",
            "## Where DSPH becomes worse (crossover)", "",
            "J ≥ / J ≤ columns: the jump beyond which DSPH is at least as good as the other method at every "
            "larger |J| of the sweep (log-interpolated between sweep points).", ""] + cross_md + [
            "", "## Adaptive against min(CSPM, DSPH)", ""] + bound_md + [
            "", "## J = 0: errors against h (2D planar interface, regular particles, quadratic g)", ""] + refine_md
    with open(os.path.join(args.out, "crossover.md"), "w") as handle:
        handle.write("\n".join(["| case | quantity | error at J = 0: ISPH / CSPM / DSPH | DSPH better than CSPM "
                                "for J ≥ | for J ≤ | DSPH better than ISPH for J ≥ | for J ≤ |"] + cross_md[1:]) + "\n")
    with open(os.path.join(args.out, "adaptive-bound.md"), "w") as handle:
        handle.write("\n".join(bound_md) + "\n")
    with open(os.path.join(args.out, "refinement.md"), "w") as handle:
        handle.write("\n".join(refine_md) + "\n")
    with open(os.path.join(args.out, "sensitivity.md"), "w") as handle:
        handle.write("\n".join(text) + "\n")
    print("\n".join(text))
    holds = worst <= BOUND
    print(f"\nadaptive bound on the required cases {'holds' if holds else 'VIOLATED'}: worst ratio {worst:.3f} "
          f"(bound {BOUND:.2f}); extra cases: worst {worst_extra:.3f}")
    return 0 if holds or not args.check else 1


if __name__ == "__main__":
    sys.exit(main())
