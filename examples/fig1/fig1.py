#!/usr/bin/python3
"""Fig. 1 of the seed paper in 2D and 3D, and the key point after a large deformation.

Every approximation comes from the standalone tool (dsph-approx); this script only builds
the particle sets and the exact fields, runs the tool, and turns its output into tables
and figures.  details.md explains every choice.

Part 1, Fig. 1: discontinuous fields (piecewise linear, piecewise quadratic, each with a
jump) across a planar and a curved (circle / sphere) interface, on regular and on
jittered particles, in 2D and 3D; ISPH, CSPM, DSPH (x_k = x_j) and, when the tool has it,
adaptive.  Writes fig1-errors.{csv,md}, fig1-summary.md and fig1-<dim>-<shape>.png.

Part 2, large deformation: a sheared bimaterial block (simple shear plus a random
displacement) and a sheared three-material block; DSPH with x_k = x_j (self), x_k1
(nearest) and x_k2 (second) on the same particles, plus measurements of why x_k1 is hard
to find; with --lammps-dump also the particles of a pair dsph run (in.sheared-block).
Writes fig1-deformed{,-summary}.md, fig1-deformed.csv, fig1-keypoints.{csv,md},
fig1-deformed-sweep.csv and fig1-deformed.png.

usage: fig1.py --approx PATH/dsph-approx --out DIR [--quick] [--check] [--lammps-dump FILE]
  --quick        the same numbers, no figures (what the CTest runs)
  --check        assert the numbers the tests lock (exit 1 and name the failed check otherwise)
  --lammps-dump  the dump of in.sheared-block (frames: first and last step)
"""
import argparse
import csv
import os
import subprocess
import sys
import tempfile

import numpy as np

# Lengths are in units of the lattice spacing dx (dimensionless); fields are dimensionless.
DX = 1.0
H = 1.3 * DX  # smoothing length; the support is 2H = 2.6 dx
JITTER = 0.2  # jittered sets: each coordinate moved by U(-0.2, 0.2) dx
EDGE_MARGIN = 3.0  # "all" particles: at least this far (dx) from the box edge (full support)
X_PLANE = 0.2  # planar interface x = 0.2 (between lattice columns, off centre)
RADIUS = {2: 10.2, 3: 6.7}  # circle / sphere centred at the origin
BOX = {2: 40, 3: 24}  # particles per side
SEED = 4

# Large deformation: simple shear x += GAMMA*y, then a random displacement U(-d, d) per
# coordinate, d = delta*dx.  The sweep is one family: the same random directions, scaled.
GAMMA = 1.5
DELTAS = (0.0, 0.1, 0.2, 0.3, 0.4, 0.5)
DELTA_HEADLINE = 0.5
BLOCK = {2: (48, 32, 1), 3: (28, 16, 16)}  # reference lattice of the block, particles per side
PERTURBATION = 0.01  # a further displacement U(-0.01, 0.01) dx: far less than one step's motion
TIE = 1e-9  # distances equal within 1e-9 dx count as a tie

FIG1_METHODS = [("ISPH", "isph", None), ("CSPM", "cspm", None), ("DSPH", "dsph", "self")]
DEFORMED_METHODS = [("ISPH", "isph", None), ("CSPM", "cspm", None), ("self", "dsph", "self"),
                    ("nearest", "dsph", "nearest"), ("second", "dsph", "second")]
ADAPTIVE = ("adaptive", "adaptive", None)


class Tool:
    """dsph-approx on numpy arrays."""

    def __init__(self, exe, workdir):
        self.exe = exe
        self.workdir = workdir
        self.runs = 0

    def run(self, pos, material, f, dim, method, xk=None):
        n = len(f)
        tag = f"run{self.runs}"
        self.runs += 1
        inp = os.path.join(self.workdir, tag + ".in.csv")
        outp = os.path.join(self.workdir, tag + ".out.csv")
        data = np.column_stack([np.arange(1, n + 1), pos[:, 0], pos[:, 1], pos[:, 2],
                                np.full(n, DX ** dim), material, f])
        np.savetxt(inp, data, fmt=["%d", "%.17g", "%.17g", "%.17g", "%.17g", "%d", "%.17g"],
                   delimiter=",", header="id,x,y,z,volume,material,f", comments="")
        cmd = [self.exe, "--particles", inp, "--dim", str(dim), "--h", repr(H), "--method", method, "--out", outp]
        if xk:
            cmd += ["--xk", xk]
        proc = subprocess.run(cmd, capture_output=True, text=True)
        if proc.returncode != 0:
            raise RuntimeError(f"{' '.join(cmd)} failed ({proc.returncode}): {proc.stderr.strip()}")
        out = np.loadtxt(outp, delimiter=",", skiprows=1, ndmin=2)
        if not np.array_equal(out[:, 0], np.arange(1, n + 1)):
            raise RuntimeError(f"{outp}: ids are not the input's")
        os.remove(inp)
        os.remove(outp)
        return {"interface": out[:, 1] > 0, "fallback": out[:, 2] > 0, "f": out[:, 3], "grad": out[:, 4:7]}


def probe_adaptive(tool):
    """True when the tool accepts --method adaptive (checked once, on 2x8 particles)."""
    pos = np.zeros((16, 3))
    pos[:, 0] = np.arange(16) % 8
    pos[:, 1] = np.arange(16) // 8
    material = np.where(pos[:, 0] < 4, 1, 2)
    try:
        tool.run(pos, material, pos[:, 0].copy(), 2, "adaptive")
        return True
    except RuntimeError as err:
        print(f"note: the tool does not accept --method adaptive, so there is no adaptive column ({err})")
        return False


# ---------------------------------------------------------------------------------------
# Fields: material 1 and material 2 each carry their own smooth function; the jump across
# the interface is about 3 (f) and the gradients differ in direction and size.

def field(kind, pos, material):
    """Exact f and grad f (N x 3) at the particles, by material."""
    x, y, z = pos[:, 0], pos[:, 1], pos[:, 2]
    one = np.ones_like(x)
    f1 = 1.0 + 0.10 * x - 0.05 * y + 0.03 * z
    g1 = np.column_stack([0.10 * one, -0.05 * one, 0.03 * one])
    f2 = 4.0 - 0.15 * x + 0.10 * y - 0.05 * z
    g2 = np.column_stack([-0.15 * one, 0.10 * one, -0.05 * one])
    if kind == "quadratic":
        f1 = f1 + 0.005 * (x * x + y * y + z * z)
        g1 = g1 + 0.010 * np.column_stack([x, y, z])
        f2 = f2 - 0.008 * x * x + 0.004 * x * y + 0.003 * y * z
        g2 = g2 + np.column_stack([-0.016 * x + 0.004 * y, 0.004 * x + 0.003 * z, 0.003 * y])
    if np.any(material > 2):  # the three-material block: material 3 = material 2 + 2
        f3, g3 = f2 + 2.0, g2
        f2 = np.where(material == 3, f3, f2)
        g2 = np.where((material == 3)[:, None], g3, g2)
    f = np.where(material == 1, f1, f2)
    g = np.where((material == 1)[:, None], g1, g2)
    return f, g


# ---------------------------------------------------------------------------------------
# Part 1: Fig. 1

def lattice(dim, n):
    axis = (np.arange(n) - (n - 1) / 2.0) * DX
    grids = np.meshgrid(*([axis] * dim), indexing="ij")
    pos = np.zeros((n ** dim, 3))
    for a in range(dim):
        pos[:, a] = grids[a].ravel()
    return pos


def material_of(shape, pos, dim):
    if shape == "planar":
        return np.where(pos[:, 0] > X_PLANE, 2, 1)
    return np.where(np.linalg.norm(pos, axis=1) < RADIUS[dim], 2, 1)


def line_of(dim):
    """The lattice row the plots follow: y = 0.5 (and z = 0.5 in 3D), along x."""
    return 0.5, (0.5 if dim == 3 else 0.0)


def crossings(shape, dim):
    """Where the plotted line crosses the interface."""
    if shape == "planar":
        return [X_PLANE]
    y, z = line_of(dim)
    c = np.sqrt(RADIUS[dim] ** 2 - y * y - z * z)
    return [-c, c]


def error_norms(result, f, g, mask, dim, scale_f, scale_g):
    ef = result["f"][mask] - f[mask]
    eg = np.linalg.norm(result["grad"][mask, :dim] - g[mask, :dim], axis=1)
    if not mask.any():
        return (float("nan"),) * 4
    return (np.sqrt(np.mean(ef ** 2)) / scale_f, np.max(np.abs(ef)) / scale_f,
            np.sqrt(np.mean(eg ** 2)) / scale_g, np.max(eg) / scale_g)


def fig1_cases(tool, methods, rng):
    rows, lines = [], {}
    for dim in (2, 3):
        n = BOX[dim]
        regular = lattice(dim, n)
        jitter = np.zeros_like(regular)
        jitter[:, :dim] = rng.uniform(-JITTER, JITTER, (len(regular), dim)) * DX
        half = n / 2.0 * DX
        for shape in ("planar", "curved"):
            for particles, pos in (("regular", regular), ("jittered", regular + jitter)):
                material = material_of(shape, pos, dim)
                inner = np.all(np.abs(pos[:, :dim]) <= half - EDGE_MARGIN, axis=1)
                for kind in ("linear", "quadratic"):
                    f, g = field(kind, pos, material)
                    scale_f = np.sqrt(np.mean(f[inner] ** 2))
                    scale_g = np.sqrt(np.mean(np.sum(g[inner, :dim] ** 2, axis=1)))
                    results = {label: tool.run(pos, material, f, dim, m, xk) for label, m, xk in methods}
                    interface = results["DSPH"]["interface"] & inner
                    for label, _, _ in methods:
                        r = results[label]
                        for subset, mask in (("interface", interface), ("all", inner)):
                            rows.append({
                                "dim": dim, "interface_shape": shape, "particles": particles, "field": kind,
                                "method": label, "subset": subset, "count": int(mask.sum()),
                                "fallbacks": int((r["fallback"] & mask).sum()),
                                **dict(zip(("f_L2", "f_Linf", "grad_L2", "grad_Linf"),
                                           error_norms(r, f, g, mask, dim, scale_f, scale_g)))})
                    ly, lz = line_of(dim)
                    strip = (np.abs(pos[:, 1] - ly) < 0.5) & (np.abs(pos[:, 2] - lz) < 0.5) & inner
                    lines[(dim, shape, particles, kind)] = {
                        "x": pos[strip, 0], "material": material[strip],
                        "values": {label: (results[label]["f"][strip], results[label]["grad"][strip, 0])
                                   for label, _, _ in methods},
                        "xmax": half - EDGE_MARGIN, "count": len(pos)}
    return rows, lines


def exact_along_line(dim, shape, kind, xmin, xmax):
    """The exact f and df/dx on the line itself, split where the material changes."""
    ly, lz = line_of(dim)
    x = np.linspace(xmin, xmax, 2001)
    pos = np.column_stack([x, np.full_like(x, ly), np.full_like(x, lz)])
    material = material_of(shape, pos, dim)
    f, g = field(kind, pos, material)
    breaks = np.flatnonzero(np.diff(material)) + 1
    return [(xs, fs, gs) for xs, fs, gs in zip(np.split(x, breaks), np.split(f, breaks), np.split(g[:, 0], breaks))]


STYLE = {"ISPH": ("tab:orange", "s"), "CSPM": ("tab:green", "^"), "DSPH": ("tab:blue", "o"),
         "self": ("tab:blue", "o"), "nearest": ("tab:red", "v"), "second": ("tab:purple", "D"),
         "adaptive": ("tab:brown", "x")}


def plot_fig1(lines, methods, outdir):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    written = []
    for dim in (2, 3):
        for shape in ("planar", "curved"):
            fig, axes = plt.subplots(4, 2, figsize=(13, 15))
            for row, (particles, kind) in enumerate([(p, k) for k in ("linear", "quadratic")
                                                     for p in ("regular", "jittered")]):
                data = lines[(dim, shape, particles, kind)]
                order = np.argsort(data["x"])
                x = data["x"][order]
                segments = exact_along_line(dim, shape, kind, -data["xmax"], data["xmax"])
                for col, (quantity, letter) in enumerate((("f", "a"), ("df/dx", "b"))):
                    ax = axes[row, col]
                    for k, (xs, fs, gs) in enumerate(segments):
                        ax.plot(xs, fs if col == 0 else gs, "k-", lw=1.6, label="exact" if k == 0 else None)
                    for label, _, _ in methods:
                        colour, marker = STYLE[label]
                        values = data["values"][label][col][order]
                        ax.plot(x, values, marker=marker, ls="none", ms=4.5, mfc="none" if label != "DSPH" else colour,
                                color=colour, label=label if label != "DSPH" else "DSPH (x_k = x_j)")
                    for k, xc in enumerate(crossings(shape, dim)):
                        ax.axvline(xc, color="grey", ls=":", lw=1.3, label="interface" if k == 0 else None)
                    ax.set_xlabel("x (units of the particle spacing dx)")
                    ax.set_ylabel(f"{quantity} (dimensionless)")
                    ax.set_title(f"({letter}) {quantity}: piecewise-{kind} field, {particles} particles", fontsize=10)
                    ax.grid(alpha=0.3)
                    ax.legend(fontsize=8, loc="best")
            what = "plane x = 0.2" if shape == "planar" else ("circle" if dim == 2 else "sphere") + f" r = {RADIUS[dim]}"
            ly, lz = line_of(dim)
            where = f"|y - {ly}| < 0.5" + (f", |z - {lz}| < 0.5" if dim == 3 else "")
            fig.suptitle(f"Fig. 1 in {dim}D, {what}: particles in the strip {where} "
                         f"({lines[(dim, shape, 'regular', 'linear')]['count']} particles, h = {H / DX:g} dx); "
                         "black line: exact on the line y = " + (f"{ly}, z = {lz}" if dim == 3 else f"{ly}"),
                         fontsize=11)
            fig.tight_layout(rect=(0, 0, 1, 0.98))
            name = f"fig1-{dim}d-{shape}.png"
            fig.savefig(os.path.join(outdir, name), dpi=100)
            plt.close(fig)
            written.append(name)
    return written


# ---------------------------------------------------------------------------------------
# Part 2: large deformation

def sheared_block(dim, shape, delta, noise):
    """Reference lattice -> simple shear x += GAMMA*y -> random displacement delta*noise.

    Material by reference position: 1 for X < X_PLANE, 2 beyond; the three-material block
    splits the X > X_PLANE half into 2 (Y > 0) and 3 (Y < 0), a triple junction at (X_PLANE, 0).
    Returns positions, material, and the mask of particles whose support lies inside the
    (sheared) block."""
    nx, ny, nz = BLOCK[dim]
    axes = [(np.arange(m) - (m - 1) / 2.0) * DX for m in (nx, ny, nz)[:dim]]
    grids = np.meshgrid(*axes, indexing="ij")
    ref = np.zeros((grids[0].size, 3))
    for a in range(dim):
        ref[:, a] = grids[a].ravel()
    material = np.where(ref[:, 0] > X_PLANE, 2, 1)
    if shape == "three":
        material = np.where((material == 2) & (ref[:, 1] < 0), 3, material)
    pos = ref.copy()
    pos[:, 0] += GAMMA * ref[:, 1]
    pos[:, :dim] += delta * DX * noise[: len(ref), :dim]
    margin = 2 * H + delta * DX + 0.5 * DX
    # Distance from the sheared side faces X = const is |dX| / sqrt(1 + GAMMA^2).
    inner = (nx / 2.0 * DX - np.abs(ref[:, 0])) / np.sqrt(1 + GAMMA ** 2) >= margin
    inner &= ny / 2.0 * DX - np.abs(ref[:, 1]) >= margin
    if dim == 3:
        inner &= nz / 2.0 * DX - np.abs(ref[:, 2]) >= margin
    return pos, material, inner


def foreign_ranking(pos, material, dim, rows):
    """For the particles `rows`: distances to all particles, and the three nearest foreign
    particles (distances, indices) over the whole set, ranked by distance and then by the
    smaller id, as the contract ranks key points.  Plain numpy, in chunks of rows."""
    n = len(pos)
    dist3 = np.full((len(rows), 3), np.inf)
    index3 = np.full((len(rows), 3), -1)
    all_dist = np.empty((len(rows), n))
    for start in range(0, len(rows), 256):
        chunk = rows[start:start + 256]
        d = np.linalg.norm(pos[chunk, None, :dim] - pos[None, :, :dim], axis=2)
        all_dist[start:start + len(chunk)] = d
        foreign = material[None, :] != material[chunk, None]
        # Distance rounded to TIE first, then id: ties go to the smaller id.
        key = np.where(foreign, np.round(d / TIE) * n + np.arange(n)[None, :], np.inf)
        order = np.argsort(key, axis=1)[:, :3]
        index3[start:start + len(chunk)] = order
        dist3[start:start + len(chunk)] = np.take_along_axis(np.where(foreign, d, np.inf), order, axis=1)
    return all_dist, dist3, index3


def key_point_flags(pos, material, dim, moved, rows):
    """Per particle of `rows` (arrays of len(pos), False/0 elsewhere), what makes x_k1 (and
    x_k2) hard to find; details.md defines each flag."""
    n = len(pos)
    dist_all, dist, index = foreign_ranking(pos, material, dim, rows)
    _, _, index_moved = foreign_ranking(moved, material, dim, rows)
    flags = {key: np.zeros(n, bool) for key in ("tie_nearest", "tie_second", "gap_below_0.05", "switch_nearest",
                                                 "switch_second", "wrong_side", "two_foreign_materials")}
    flags["spread"] = np.zeros(n)
    flags["tie_nearest"][rows] = dist[:, 1] - dist[:, 0] <= TIE
    flags["tie_second"][rows] = dist[:, 2] - dist[:, 1] <= TIE
    flags["gap_below_0.05"][rows] = dist[:, 1] - dist[:, 0] < 0.05 * DX
    flags["switch_nearest"][rows] = index_moved[:, 0] != index[:, 0]
    flags["switch_second"][rows] = index_moved[:, 1] != index[:, 1]
    for r, i in enumerate(rows):
        foreign = np.flatnonzero((dist_all[r] < 2 * H) & (material != material[i]))
        if foreign.size == 0:
            continue
        k = index[r, 0]
        centroid = pos[foreign, :dim].mean(axis=0) - pos[i, :dim]
        flags["wrong_side"][i] = np.dot(centroid, pos[k, :dim] - pos[i, :dim]) < 0
        flags["two_foreign_materials"][i] = len(np.unique(material[foreign])) > 1
        flags["spread"][i] = np.mean(np.linalg.norm(pos[foreign, :dim] - pos[k, :dim], axis=1))
    return flags


def synthetic_blocks():
    """The sheared blocks built here: the sweep over delta (two materials), and at the
    headline delta the three-material block and the 3D block."""
    rng = np.random.default_rng(SEED + 1)
    noise = {d: rng.uniform(-1, 1, (int(np.prod(BLOCK[d][:d])), 3)) for d in (2, 3)}
    bump = {d: rng.uniform(-1, 1, (len(noise[d]), 3)) for d in (2, 3)}
    cases = [(2, "two", d) for d in DELTAS] + [(2, "three", DELTA_HEADLINE), (3, "two", DELTA_HEADLINE)]
    for dim, shape, delta in cases:
        pos, material, inner = sheared_block(dim, shape, delta, noise[dim])
        yield {"dim": dim, "block": f"{shape} materials", "delta": delta, "pos": pos, "material": material,
               "inner": inner, "bump": bump[dim], "both_fields": delta in (0.0, DELTA_HEADLINE)}


def read_dump_frames(path):
    """Frames of a LAMMPS `dump custom ... id type xu yu` (sorted by id): list of arrays."""
    frames, lines = [], open(path).read().splitlines()
    k = 0
    while k < len(lines):
        if lines[k].startswith("ITEM: NUMBER OF ATOMS"):
            n = int(lines[k + 1])
        if lines[k].startswith("ITEM: ATOMS"):
            columns = lines[k].split()[2:]
            if columns[:4] != ["id", "type", "xu", "yu"]:
                raise SystemExit(f"{path}: expected the columns id type xu yu, got {' '.join(columns)}")
            frames.append(np.array([[float(v) for v in row.split()] for row in lines[k + 1:k + 1 + n]]))
            k += n
        k += 1
    if len(frames) < 2:
        raise SystemExit(f"{path}: needs the first and the last frame, found {len(frames)} frame(s)")
    return frames


def lammps_block(path):
    """The particles of a pair dsph run (in.sheared-block): the last frame, in units of the
    initial spacing, with the material = atom type and the initial frame as reference."""
    first, last = read_dump_frames(path)[0], read_dump_frames(path)[-1]
    if not np.array_equal(first[:, 0], last[:, 0]):
        raise SystemExit(f"{path}: the frames do not hold the same atoms in the same order")
    xs = np.unique(np.round(first[:, 2], 12))
    dx = float(np.min(np.diff(xs)))
    ref = np.zeros((len(first), 3))
    ref[:, :2] = first[:, 2:4] / dx
    pos = np.zeros_like(ref)
    pos[:, :2] = last[:, 2:4] / dx
    centre = 0.5 * (ref.min(axis=0) + ref.max(axis=0))
    ref -= centre
    pos -= centre
    # The shear the run produced: least-squares slope of the x displacement against y.
    gamma = float(np.polyfit(ref[:, 1], pos[:, 0] - ref[:, 0], 1)[0])
    residual = pos[:, :2] - ref[:, :2] - np.column_stack([gamma * ref[:, 1], np.zeros(len(ref))])
    residual -= residual.mean(axis=0)
    half = 0.5 * (ref.max(axis=0) - ref.min(axis=0)) + 0.5
    margin = 2 * H + 1.0
    inner = ((half[0] - np.abs(ref[:, 0])) / np.sqrt(1 + gamma ** 2) >= margin) & (half[1] - np.abs(ref[:, 1]) >= margin)
    rng = np.random.default_rng(SEED + 2)
    info = {"dx_m": dx, "shear": gamma, "nonaffine_rms": float(np.sqrt(np.mean(np.sum(residual ** 2, axis=1)))),
            "nonaffine_max": float(np.max(np.linalg.norm(residual, axis=1))), "particles": len(pos)}
    return {"dim": 2, "block": LAMMPS_BLOCK, "delta": None, "pos": pos,
            "material": last[:, 1].astype(int), "inner": inner, "bump": rng.uniform(-1, 1, (len(pos), 3)),
            "both_fields": True, "info": info}


def deformed_runs(tool, methods, blocks):
    rows, key_rows, sets = [], [], {}
    for block in blocks:
        dim, delta, pos, material, inner = (block[k] for k in ("dim", "delta", "pos", "material", "inner"))
        name = block["block"]
        # A small further displacement, to see how each result moves when the particles do.
        moved = pos.copy()
        moved[:, :dim] += PERTURBATION * DX * block["bump"][:, :dim]
        flags = key_point_flags(pos, material, dim, moved, np.flatnonzero(inner))
        kinds = ("linear", "quadratic") if block["both_fields"] else ("linear",)
        results = {}
        for kind in kinds:
            f, g = field(kind, pos, material)
            scale_f = np.sqrt(np.mean(f[inner] ** 2))
            scale_g = np.sqrt(np.mean(np.sum(g[inner, :dim] ** 2, axis=1)))
            res = {label: tool.run(pos, material, f, dim, m, xk) for label, m, xk in methods}
            results[kind] = res
            interface = res["self"]["interface"] & inner
            subsets = [("interface", interface), ("all", inner)]
            if len(np.unique(material)) > 2:
                subsets.append(("two foreign materials", interface & flags["two_foreign_materials"]))
            for label, _, _ in methods:
                r = res[label]
                for subset, mask in subsets:
                    rows.append({"dim": dim, "block": name, "delta": delta, "field": kind,
                                 "method": label, "subset": subset, "count": int(mask.sum()),
                                 "fallbacks": int((r["fallback"] & mask).sum()),
                                 **dict(zip(("f_L2", "f_Linf", "grad_L2", "grad_Linf"),
                                            error_norms(r, f, g, mask, dim, scale_f, scale_g)))})
        f0, g0 = field("linear", pos, material)
        fm, gm = field("linear", moved, material)
        scale_g = np.sqrt(np.mean(np.sum(g0[inner, :dim] ** 2, axis=1)))
        before = results["linear"]
        interface = before["self"]["interface"] & inner
        row = {"dim": dim, "block": name, "delta": delta, "interface": int(interface.sum())}
        for key in ("tie_nearest", "tie_second", "gap_below_0.05", "switch_nearest", "switch_second",
                    "wrong_side", "two_foreign_materials"):
            row[key] = int((flags[key] & interface).sum())
        row["spread_mean"] = float(flags["spread"][interface].mean())
        row["spread_max"] = float(flags["spread"][interface].max())
        for label, m, xk in methods:
            if label not in ("self", "nearest", "second"):
                continue
            after = tool.run(moved, material, fm, dim, m, xk)
            both = interface & after["interface"]
            change = np.linalg.norm((after["grad"] - gm)[:, :dim] - (before[label]["grad"] - g0)[:, :dim], axis=1)
            change /= scale_g
            if label == "self":
                row["grad_change_self"] = float(change[both].max())
            else:
                switched = flags[f"switch_{label}"]
                row[f"grad_change_{label}_switched"] = float(change[both & switched].max(initial=0.0))
                row[f"grad_change_{label}_others"] = float(change[both & ~switched].max(initial=0.0))
        key_rows.append(row)
        sets[(dim, name, delta)] = (pos, material, interface, inner, flags)
    return rows, key_rows, sets


LAMMPS_BLOCK = "pair dsph run (water, light oil)"


def plot_particles(ax, pos, material, interface, flags, gamma, title):
    for m, colour in ((1, "tab:cyan"), (2, "tab:olive")):
        sel = material == m
        ax.plot(pos[sel, 0], pos[sel, 1], ".", ms=4, color=colour, label=f"material {m}")
    ax.plot(pos[interface, 0], pos[interface, 1], "o", ms=6, mfc="none", color="k", mew=0.7,
            label="interface particle with a full support (the ones counted)")
    ambiguous = interface & flags["gap_below_0.05"]
    ax.plot(pos[ambiguous, 0], pos[ambiguous, 1], "x", ms=8, color="tab:red", mew=1.5,
            label="x_k1 ambiguous: 2nd nearest foreign particle within 0.05 dx of the 1st")
    wrong = interface & flags["wrong_side"]
    ax.plot(pos[wrong, 0], pos[wrong, 1], "s", ms=10, mfc="none", color="tab:purple", mew=1.5,
            label="x_k1 on the other side of i than the foreign particles of its support")
    ys = np.array([pos[:, 1].min(), pos[:, 1].max()])
    ax.plot(X_PLANE + gamma * ys, ys, "--", color="grey", lw=1.2,
            label=f"initial interface x = 0.2, carried by the mean shear: x = 0.2 + {gamma:.3g} y")
    ax.set_xlabel("x (units of the initial particle spacing dx)")
    ax.set_ylabel("y (units of dx)")
    ax.set_aspect("equal")
    ax.set_title(title, fontsize=10)
    ax.legend(fontsize=7.5, loc="lower right", framealpha=0.9)


def plot_deformed(rows, key_rows, sets, methods, outdir, lammps_shear=None):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    tops = [((2, "two materials", DELTA_HEADLINE), GAMMA,
             f"(a) synthetic sheared bimaterial block: lattice, shear x += {GAMMA} y, then random displacement "
             f"U(-{DELTA_HEADLINE}, {DELTA_HEADLINE}) dx per coordinate")]
    if (2, LAMMPS_BLOCK, None) in sets:
        tops.append(((2, LAMMPS_BLOCK, None), lammps_shear,
                     f"(b) pair dsph run (in.sheared-block): water | light oil, Couette shear to strain "
                     f"{lammps_shear:.3f}; particles after the run"))
    fig = plt.figure(figsize=(16, 6.5 + 5.2 * len(tops)))
    grid = fig.add_gridspec(1 + len(tops), 3, height_ratios=[1.15] * len(tops) + [1.6])
    for row, (key, gamma, title) in enumerate(tops):
        pos, material, interface, inner, flags = sets[key]
        plot_particles(fig.add_subplot(grid[row, :]), pos, material, interface, flags, gamma,
                       title + f" ({len(pos)} particles)")
    letters = "bcd" if len(tops) == 1 else "cde"
    # (b), (c) interface errors against the distortion
    sweep = [r for r in rows if r["dim"] == 2 and r["block"] == "two materials" and r["field"] == "linear"
             and r["subset"] == "interface"]
    names = {"self": "DSPH x_k = x_j (self)", "nearest": "DSPH x_k1 (nearest)", "second": "DSPH x_k2 (second)"}
    for col, (quantity, letter, what) in enumerate((("f_L2", letters[0], "f"), ("grad_L2", letters[1], "grad f"))):
        ax = fig.add_subplot(grid[len(tops), col])
        for label, _, _ in methods:
            pts = sorted((r["delta"], r[quantity]) for r in sweep if r["method"] == label)
            colour, marker = STYLE[label]
            ax.semilogy([p[0] for p in pts], [max(p[1], 1e-17) for p in pts], marker=marker, color=colour,
                        label=names.get(label, label))
        ax.set_xlabel("random displacement amplitude delta (units of dx)")
        ax.set_ylabel(f"interface L2 error of {what} / RMS (dimensionless)")
        ax.set_title(f"({letter}) piecewise-linear field: {what} at interface particles", fontsize=10)
        ax.grid(alpha=0.3, which="both")
        ax.legend(fontsize=8)
    # (d) the measures of "hard to find"
    ax = fig.add_subplot(grid[len(tops), 2])
    krows = sorted((r for r in key_rows if r["dim"] == 2 and r["block"] == "two materials"), key=lambda r: r["delta"])
    d = [r["delta"] for r in krows]
    for key, label, colour in (("tie_second", "exact tie for x_k2", "tab:pink"),
                               ("gap_below_0.05", "x_k1 ambiguous within 0.05 dx", "tab:red"),
                               ("switch_nearest", f"x_k1 switches under a {PERTURBATION} dx move", "tab:orange"),
                               ("switch_second", f"x_k2 switches under a {PERTURBATION} dx move", "tab:olive"),
                               ("wrong_side", "x_k1 on the wrong side of i", "tab:purple")):
        ax.plot(d, [100.0 * r[key] / r["interface"] for r in krows], "o-", color=colour, label=label)
    ax.set_xlabel("random displacement amplitude delta (units of dx)")
    ax.set_ylabel("share of interface particles (%)")
    ax.set_title(f"({letters[2]}) where x_k1 / x_k2 are hard to find (x_k = x_j needs no search)", fontsize=10)
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    fig.tight_layout()
    name = "fig1-deformed.png"
    fig.savefig(os.path.join(outdir, name), dpi=100)
    plt.close(fig)
    return [name]


# ---------------------------------------------------------------------------------------
# Output

def fmt(value):
    if value is None:
        return "-"
    if isinstance(value, float):
        return f"{value:g}" if value == round(value, 3) else f"{value:.3e}"
    return str(value)


def write_table(outdir, stem, rows, title, notes=()):
    with open(os.path.join(outdir, stem + ".csv"), "w", newline="") as handle:
        writer = csv.DictWriter(handle, fieldnames=list(rows[0].keys()))
        writer.writeheader()
        for r in rows:
            writer.writerow({k: (repr(v) if isinstance(v, float) else v) for k, v in r.items()})
    keys = list(rows[0].keys())
    md = [f"# {title}", "", *notes, "" if notes else None, "| " + " | ".join(keys) + " |", "|" + "---|" * len(keys)]
    md = [line for line in md if line is not None]
    md += ["| " + " | ".join(fmt(r[k]) for k in keys) + " |" for r in rows]
    with open(os.path.join(outdir, stem + ".md"), "w") as handle:
        handle.write("\n".join(md) + "\n")
    return "\n".join(md)


def summary_table(rows, labels):
    """Interface L2 errors, one row per case, one column per method and quantity."""
    out = ["| dim | interface | particles | field | " + " | ".join(f"f L2 {m}" for m in labels) + " | "
           + " | ".join(f"grad L2 {m}" for m in labels) + " | interface particles | DSPH fallbacks |",
           "|" + "---|" * (6 + 2 * len(labels))]
    cases = sorted({(r["dim"], r["interface_shape"], r["particles"], r["field"]) for r in rows},
                   key=lambda c: (c[0], c[1] != "planar", c[3], c[2] != "regular"))
    for case in cases:
        sel = {r["method"]: r for r in rows if (r["dim"], r["interface_shape"], r["particles"], r["field"]) == case
               and r["subset"] == "interface"}
        out.append(f"| {case[0]}D | {case[1]} | {case[2]} | {case[3]} | "
                   + " | ".join(f"{sel[m]['f_L2']:.2e}" for m in labels) + " | "
                   + " | ".join(f"{sel[m]['grad_L2']:.2e}" for m in labels)
                   + f" | {sel[labels[0]]['count']} | {sel['DSPH']['fallbacks']} |")
    return "\n".join(out)


def deformed_summary(rows, labels):
    """Interface errors on the deformed sets, one row per set and field."""
    out = ["| dim | block | delta (dx) | field | subset | particles | " + " | ".join(f"f L2 {m}" for m in labels)
           + " | " + " | ".join(f"grad L2 {m}" for m in labels) + " | self fallbacks |",
           "|" + "---|" * (7 + 2 * len(labels))]
    keys = []
    for r in rows:
        key = (r["dim"], r["block"], r["delta"], r["field"], r["subset"])
        if r["subset"] != "all" and key not in keys:
            keys.append(key)
    for key in keys:
        sel = {r["method"]: r for r in rows if (r["dim"], r["block"], r["delta"], r["field"], r["subset"]) == key}
        out.append(f"| {key[0]}D | {key[1]} | {fmt(key[2])} | {key[3]} | {key[4]} | {sel['self']['count']} | "
                   + " | ".join(f"{sel[m]['f_L2']:.2e}" for m in labels) + " | "
                   + " | ".join(f"{sel[m]['grad_L2']:.2e}" for m in labels) + f" | {sel['self']['fallbacks']} |")
    return "\n".join(out)


# ---------------------------------------------------------------------------------------
# Checks locked by the test (tests/CMakeLists.txt, label examples)

def checks(fig_rows, def_rows, key_rows):
    failures, passed = [], 0

    def check(ok, what):
        nonlocal passed
        if ok:
            passed += 1
        else:
            failures.append(what)

    def pick(rows, **kw):
        sel = [r for r in rows if all(r[k] == v for k, v in kw.items())]
        assert len(sel) == 1, (kw, len(sel))
        return sel[0]

    for dim in (2, 3):
        for shape in ("planar", "curved"):
            for particles in ("regular", "jittered"):
                case = dict(dim=dim, interface_shape=shape, particles=particles, field="linear", subset="interface")
                dsph = pick(fig_rows, method="DSPH", **case)
                name = f"{dim}D {shape} {particles} linear"
                check(dsph["count"] > 0, f"{name}: no interface particles")
                check(dsph["grad_L2"] < 1e-10, f"{name}: DSPH grad L2 {dsph['grad_L2']:.3e} >= 1e-10")
                check(dsph["grad_Linf"] < 1e-10, f"{name}: DSPH grad Linf {dsph['grad_Linf']:.3e} >= 1e-10")
                check(dsph["fallbacks"] == 0, f"{name}: DSPH fallbacks {dsph['fallbacks']}")
                for other in ("ISPH", "CSPM"):
                    r = pick(fig_rows, method=other, **case)
                    check(r["f_L2"] > 1e-2, f"{name}: {other} f L2 {r['f_L2']:.3e} <= 1e-2")
                    check(r["grad_L2"] > 1e-2, f"{name}: {other} grad L2 {r['grad_L2']:.3e} <= 1e-2")
                    check(dsph["f_L2"] < r["f_L2"] / 10,
                          f"{name}: DSPH f L2 {dsph['f_L2']:.3e} not 10x below {other} {r['f_L2']:.3e}")
    for r in def_rows:
        if r["method"] == "self" and r["field"] == "linear" and r["subset"] != "all":
            name = f"deformed {r['dim']}D {r['block']} delta {r['delta']} {r['subset']}"
            check(r["fallbacks"] == 0, f"{name}: self fallbacks {r['fallbacks']}")
            check(r["grad_Linf"] < 1e-10, f"{name}: self grad Linf {r['grad_Linf']:.3e} >= 1e-10")
            for other in ("nearest", "second"):
                o = pick(def_rows, **{k: r[k] for k in ("dim", "block", "delta", "field", "subset")}, method=other)
                check(o["grad_L2"] > 1e-2, f"{name}: {other} grad L2 {o['grad_L2']:.3e} <= 1e-2")
    junction = pick(def_rows, dim=2, block="three materials", delta=DELTA_HEADLINE, field="linear",
                    subset="two foreign materials", method="nearest")
    check(junction["count"] > 0 and junction["grad_L2"] > 1.0,
          f"three materials: nearest grad L2 at two-foreign-material particles {junction['grad_L2']:.3e} <= 1")
    for k in key_rows:
        name = f"deformed {k['dim']}D {k['block']} delta {k['delta']}"
        check(k["grad_change_self"] < 1e-10, f"{name}: self grad error moved by {k['grad_change_self']:.3e}")
        if k["delta"] == DELTA_HEADLINE and k["block"] == "two materials":
            check(k["switch_nearest"] > 0, f"{name}: no x_k1 switch under the small move")
            check(k["grad_change_nearest_switched"] > 0.1,
                  f"{name}: nearest grad error jump at switches {k['grad_change_nearest_switched']:.3e} <= 0.1")
    return passed, failures


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--approx", required=True, help="path to dsph-approx")
    ap.add_argument("--out", required=True, help="output folder")
    ap.add_argument("--quick", action="store_true", help="the same numbers, no figures")
    ap.add_argument("--check", action="store_true", help="assert the locked numbers")
    ap.add_argument("--lammps-dump", help="dump of in.sheared-block (a pair dsph run): adds its particles "
                    "to the large-deformation comparison")
    args = ap.parse_args()
    os.makedirs(args.out, exist_ok=True)

    with tempfile.TemporaryDirectory() as work:
        tool = Tool(args.approx, work)
        adaptive = probe_adaptive(tool)
        fig_methods = FIG1_METHODS + ([ADAPTIVE] if adaptive else [])
        def_methods = DEFORMED_METHODS + ([ADAPTIVE] if adaptive else [])
        fig_rows, lines = fig1_cases(tool, fig_methods, np.random.default_rng(SEED))
        blocks = list(synthetic_blocks())
        lammps_shear = None
        if args.lammps_dump:
            blocks.append(lammps_block(args.lammps_dump))
            info = blocks[-1]["info"]
            lammps_shear = info["shear"]
            print(f"pair dsph run ({args.lammps_dump}): {info['particles']} particles, spacing {info['dx_m']:g} m, "
                  f"measured shear {info['shear']:.4f}, non-affine displacement RMS {info['nonaffine_rms']:.3f} dx, "
                  f"max {info['nonaffine_max']:.3f} dx")
        def_rows, key_rows, sets = deformed_runs(tool, def_methods, blocks)
        runs = tool.runs

    labels = [m[0] for m in fig_methods]
    unit_note = ("Lengths in units of the particle spacing dx; fields dimensionless. Errors are relative: "
                 "RMS (L2) or maximum (Linf) of |approx - exact| over the subset, divided by the RMS of the "
                 "exact f (or |grad f|) over all particles at least 3 dx from the box edge. "
                 "`interface` = interface particles (the tool's flag) among those; `all` = all of those.")
    write_table(args.out, "fig1-errors", fig_rows, "Fig. 1 in 2D and 3D: errors of f and grad f", [unit_note])
    summary = summary_table(fig_rows, labels)
    with open(os.path.join(args.out, "fig1-summary.md"), "w") as handle:
        handle.write("# Fig. 1: interface L2 errors (relative), one row per case\n\n" + unit_note + "\n\n" + summary + "\n")
    print("Fig. 1, interface particles, relative L2 errors:")
    print(summary)

    headline = [r for r in def_rows if r["delta"] in (None, 0.0, DELTA_HEADLINE)]
    def_note = (f"Sheared block: simple shear x += {GAMMA} y of a lattice (spacing dx, h = {H / DX:g} dx), then a random "
                "displacement U(-delta, delta) dx per coordinate. Material by reference position; errors as in "
                "fig1-errors.md, over particles whose support lies inside the block. `pair dsph run`: the particles "
                "of in.sheared-block after its run (delta '-'), same fields and norms.")
    write_table(args.out, "fig1-deformed", headline, "Large deformation: DSPH key points on the same particles",
                [def_note])
    dsummary = deformed_summary(def_rows, [m[0] for m in def_methods])
    with open(os.path.join(args.out, "fig1-deformed-summary.md"), "w") as handle:
        handle.write("# Large deformation: relative L2 errors at interface particles, one row per set\n\n"
                     + def_note + "\n\n" + dsummary + "\n")
    print()
    print("Large deformation, relative L2 errors:")
    print(dsummary)
    with open(os.path.join(args.out, "fig1-deformed-sweep.csv"), "w", newline="") as handle:
        writer = csv.DictWriter(handle, fieldnames=list(def_rows[0].keys()))
        writer.writeheader()
        writer.writerows(def_rows)
    key_note = ("Per interface particle (inner): tie = the 2nd (3rd) nearest foreign particle is as near as the 1st "
                f"(2nd) within {TIE:g} dx; gap_below_0.05 = the 2nd nearest foreign particle is within 0.05 dx of the "
                f"1st; switch = x_k1 (x_k2) is another particle after a further displacement U(-{PERTURBATION}, "
                f"{PERTURBATION}) dx; wrong_side = x_k1 lies on the other side of i than the centroid of the foreign "
                "particles in i's support; two_foreign_materials = the support holds two foreign materials; spread = "
                "mean distance (dx) from x_k1 to the foreign particles in the support; grad_change_M = largest "
                "change of the grad f error (relative, as in fig1-deformed.md) under that small displacement, over the "
                "particles that are interface particles before and after it, split for x_k1 / x_k2 into the "
                "particles whose key point switched and the others.")
    text = write_table(args.out, "fig1-keypoints", key_rows, "Large deformation: why x_k1 is hard to find", [key_note])
    print()
    print(text)

    figures = []
    if not args.quick:
        figures = plot_fig1(lines, fig_methods, args.out) + plot_deformed(def_rows, key_rows, sets, def_methods, args.out,
                                                                     lammps_shear)
    print()
    print(f"dsph-approx runs: {runs}; adaptive column: {'yes' if adaptive else 'no (tool lacks it)'}; "
          f"figures: {', '.join(figures) if figures else 'none (--quick)'}")

    if args.check:
        passed, failures = checks(fig_rows, def_rows, key_rows)
        for f in failures:
            print(f"CHECK FAILED: {f}")
        print(f"checks: {passed} passed, {len(failures)} failed")
        return 1 if failures else 0
    return 0


if __name__ == "__main__":
    sys.exit(main())
