#!/usr/bin/env python3
"""Side-by-side cost of pair dsph against the stock LAMMPS styles, on the same particles.

Runs every case of CASES `--reps` times, alternating the cases (the order is rotated each
repetition), one MPI rank, one `lmp` process per run.  From each LAMMPS log it reads
"Loop time of T on 1 procs for N steps with M atoms" and the "% CPU use" line below it, and
reports per case the median over the repetitions of

  wall cost = T / (M N)               (what the brief asks for: the log's loop time)
  CPU cost  = T * CPU use / (M N)     (the process's own CPU time in the loop: on a machine
                                       shared with other jobs this is the steadier number)

and the ratios between the cases.  Also printed per case: neighbours per atom from the log,
the loop-time breakdown (Pair | Neigh | Comm | Modify | Other) and, for pair dsph, the
interface particle count at the first and the last step (f_integrate[1]).

Usage: bench.py --lmp LMP --plugin-dir DIR --bench DIR --potentials DIR --data FILE --out DIR
                [--reps 5] [--column-steps 400] [--block-steps 200] [--only NAME,...]
"""
import argparse
import datetime
import os
import platform
import re
import statistics
import subprocess
import sys

# name, problem, LAMMPS input (in bench/), extra -var pairs, needs the plugin, role
CASES = [
    ("column-stock", "column", "in.column.stock", {}, False, "stock sph/rhosum + sph/taitwater, fix sph"),
    ("column-isph", "column", "in.column.dsph", {"mode": "isph"}, True, "pair dsph interface isph, fix dsph"),
    ("column-dsph", "column", "in.column.dsph", {"mode": "dsph"}, True, "pair dsph interface dsph, fix dsph"),
    ("column-cspm", "column", "in.column.dsph", {"mode": "cspm"}, True,
     "pair dsph interface cspm, fix dsph (extra: CSPM everywhere)"),
    ("block-ulsph", "block", "in.block.ulsph", {}, False, "MACHDYN smd/ulsph *GRADIENT_CORRECTION"),
    ("block-dsph", "block", "in.block.dsph", {"mode": "dsph"}, True, "pair dsph interface dsph, fix dsph"),
    ("block-isph", "block", "in.block.dsph", {"mode": "isph"}, True,
     "pair dsph interface isph, fix dsph (extra: no gradient correction)"),
]

# numerator, denominator, target (None: for information)
RATIOS = [
    ("column-isph", "column-stock", 1.0),
    ("column-dsph", "column-isph", 1.3),
    ("column-dsph", "column-stock", None),
    ("column-dsph", "column-cspm", None),
    ("block-dsph", "block-ulsph", 1.0),
    ("block-isph", "block-ulsph", None),
]

SECTIONS = ["Pair", "Neigh", "Comm", "Output", "Modify", "Other"]


class LogError(RuntimeError):
    pass


def parse_log(path):
    """The numbers of one LAMMPS log that the table needs (the last run in the log)."""
    text = open(path).read()
    loops = re.findall(r"Loop time of (\S+) on (\d+) procs for (\d+) steps with (\d+) atoms", text)
    if not loops:
        raise LogError(f"{path}: no 'Loop time' line (did the run fail? see the log)")
    loop, procs, steps, atoms = loops[-1]
    cpu = re.findall(r"^(\S+)% CPU use with", text, re.M)
    out = {"loop": float(loop), "procs": int(procs), "steps": int(steps), "atoms": int(atoms),
           "cpu_fraction": float(cpu[-1]) / 100.0 if cpu else float("nan")}
    for section in SECTIONS:
        rows = re.findall(rf"^{section}\s*\|\s*(\S+)\s*\|\s*(\S+)\s*\|", text, re.M)
        if section == "Other":  # "Other   |            | 0.003377   |"
            rows = [(None, v) for v in re.findall(r"^Other\s*\|\s*\|\s*(\S+)\s*\|", text, re.M)]
        out[section] = float(rows[-1][1]) if rows else 0.0
    half = re.findall(r"^Neighs:\s+(\S+) ave", text, re.M)
    full = re.findall(r"^FullNghs:\s+(\S+) ave", text, re.M)
    ave = re.findall(r"Ave neighs/atom = (\S+)", text)
    builds = re.findall(r"Neighbor list builds = (\d+)", text)
    out["half_neighs"] = float(half[-1]) / out["atoms"] if half else 0.0
    out["full_neighs"] = float(full[-1]) / out["atoms"] if full else 0.0
    out["ave_neighs"] = float(ave[-1]) if ave else float("nan")
    out["builds"] = int(builds[-1]) if builds else -1
    # thermo rows of the last run: the last "Step ..." header up to its "Loop time" line
    lines = text.splitlines()
    heads = [k for k, line in enumerate(lines) if line.split()[:1] == ["Step"]]
    if heads:
        names = lines[heads[-1]].split()
        rows = []
        for line in lines[heads[-1] + 1:]:
            if line.startswith("Loop time"):
                break
            if len(line.split()) == len(names):
                rows.append(line.split())
        if rows:
            out["thermo_first"] = dict(zip(names, rows[0]))
            out["thermo_last"] = dict(zip(names, rows[-1]))
    return out


def lmp_command(case, args, steps, log):
    """The lmp command line of a case and its environment (the plugin only for our styles)."""
    _, _, infile, extra, plugin, _ = case
    cmd = [args.lmp, "-in", os.path.join(args.bench, infile), "-log", log, "-screen", "none",
           "-var", "bench", args.bench, "-var", "steps", str(steps),
           "-var", "data", args.data, "-var", "potentials", args.potentials]
    for key, value in extra.items():
        cmd += ["-var", key, value]
    env = dict(os.environ)
    env.pop("LAMMPS_PLUGIN_PATH", None)
    if plugin:
        env["LAMMPS_PLUGIN_PATH"] = args.plugin_dir
    # One rank: lmp started directly is an MPI singleton.  OMP_NUM_THREADS=1 for both sides.
    env["OMP_NUM_THREADS"] = "1"
    return cmd, env


def run_case(case, rep, args):
    name, problem = case[0], case[1]
    steps = args.column_steps if problem == "column" else args.block_steps
    log = os.path.join(args.out, f"{name}.rep{rep}.log")
    cmd, env = lmp_command(case, args, steps, log)
    result = subprocess.run(cmd, cwd=args.out, env=env, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    if result.returncode != 0:
        tail = open(log).read().splitlines()[-5:] if os.path.exists(log) else result.stdout.splitlines()[-5:]
        raise LogError(f"{name} (repetition {rep}) failed with exit {result.returncode}:\n  " + "\n  ".join(tail))
    parsed = parse_log(log)
    if parsed["procs"] != 1:
        raise LogError(f"{log}: ran on {parsed['procs']} ranks, expected 1")
    return parsed


def machine_description():
    model = "unknown CPU"
    try:
        for line in open("/proc/cpuinfo"):
            if line.startswith("model name"):
                model = line.split(":", 1)[1].strip()
                break
    except OSError:
        pass
    load = os.getloadavg() if hasattr(os, "getloadavg") else (float("nan"),) * 3
    return model, os.cpu_count(), load


def git_description(root):
    try:
        return subprocess.run(["git", "-C", root, "describe", "--always", "--dirty"], stdout=subprocess.PIPE,
                              stderr=subprocess.DEVNULL, text=True).stdout.strip() or "unknown"
    except OSError:
        return "unknown"


def fmt_us(seconds):
    return f"{seconds * 1e6:.3f}"


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--lmp", required=True)
    parser.add_argument("--plugin-dir", required=True)
    parser.add_argument("--bench", required=True)
    parser.add_argument("--potentials", required=True)
    parser.add_argument("--data", required=True, help="water_collapse/data.initial of the LAMMPS source tree")
    parser.add_argument("--out", required=True)
    parser.add_argument("--reps", type=int, default=5)
    parser.add_argument("--column-steps", type=int, default=400)
    parser.add_argument("--block-steps", type=int, default=200)
    parser.add_argument("--only", default="", help="comma-separated case names (default: all)")
    args = parser.parse_args()
    for path, what in ((args.lmp, "--lmp"), (args.data, "--data")):
        if not os.path.isfile(path):
            sys.exit(f"bench.py: {what} {path} does not exist")
    if args.reps < 1 or args.column_steps < 1 or args.block_steps < 1:
        sys.exit("bench.py: --reps, --column-steps and --block-steps must be >= 1")
    args.out = os.path.abspath(args.out)
    os.makedirs(args.out, exist_ok=True)

    cases = CASES
    if args.only:
        wanted = args.only.split(",")
        unknown = [w for w in wanted if w not in [c[0] for c in CASES]]
        if unknown:
            sys.exit(f"bench.py: unknown case(s) {unknown}; have {[c[0] for c in CASES]}")
        cases = [c for c in CASES if c[0] in wanted]

    started = datetime.datetime.now().astimezone()
    model, ncpu, load_before = machine_description()
    runs = {c[0]: [] for c in cases}
    for rep in range(1, args.reps + 1):
        shift = (rep - 1) % len(cases)
        order = cases[shift:] + cases[:shift]  # rotated: no case always runs first or last
        for case in order:
            parsed = run_case(case, rep, args)
            runs[case[0]].append(parsed)
            cost = parsed["loop"] / (parsed["atoms"] * parsed["steps"])
            print(f"bench: rep {rep} {case[0]:13s} {parsed['steps']} steps x {parsed['atoms']} atoms: "
                  f"loop {parsed['loop']:.3f} s, CPU use {100 * parsed['cpu_fraction']:.1f}%, "
                  f"{fmt_us(cost)} us/particle-step (wall)", flush=True)
    _, _, load_after = machine_description()

    summary = {}
    for case in cases:
        name = case[0]
        rs = runs[name]
        wall = [r["loop"] / (r["atoms"] * r["steps"]) for r in rs]
        cpu = [r["loop"] * r["cpu_fraction"] / (r["atoms"] * r["steps"]) for r in rs]
        sections = {s: statistics.median(r[s] / (r["atoms"] * r["steps"]) for r in rs) for s in SECTIONS}
        last = rs[-1]
        summary[name] = {"wall": statistics.median(wall), "cpu": statistics.median(cpu), "wall_all": wall,
                         "cpu_all": cpu, "sections": sections, "atoms": last["atoms"], "steps": last["steps"],
                         "ave_neighs": last["ave_neighs"], "half": last["half_neighs"], "full": last["full_neighs"],
                         "builds": last["builds"], "first": last.get("thermo_first", {}),
                         "last": last.get("thermo_last", {}), "role": case[5],
                         "cpu_use": statistics.median(r["cpu_fraction"] for r in rs)}

    lines = []
    lines.append(f"Measured {started:%Y-%m-%d %H:%M %Z} on {platform.node() or 'this machine'}: "
                 f"nproc {ncpu}, CPU \"{model}\", load average {load_before[0]:.2f} before and "
                 f"{load_after[0]:.2f} after; 1 MPI rank; project {git_description(os.path.dirname(args.bench))}; "
                 f"{args.reps} alternating repetitions, medians.")
    lines.append("")
    lines.append("| case | what runs | atoms | steps | wall us/particle-step | CPU us/particle-step "
                 "| CPU use | neighbours/atom (list) | interface particles first / last step |")
    lines.append("|---|---|---|---|---|---|---|---|---|")
    for case in cases:
        name = case[0]
        s = summary[name]
        if s["full"] > 0 and s["half"] > 0:
            neigh = f"full {s['full']:.2f}, half {s['half']:.2f}"
        elif s["full"] > 0:
            neigh = f"full {s['full']:.2f}"
        elif s["half"] > 0:
            neigh = f"half {s['half']:.2f}"
        else:
            neigh = f"full {s['ave_neighs']:.2f}"  # pair dsph: LAMMPS prints only the total
        inter = "-"
        key = "f_integrate[1]"
        if key in s["first"]:
            inter = f"{float(s['first'][key]):.0f} / {float(s['last'][key]):.0f}"
        spread = "-".join(fmt_us(v) for v in (min(s["wall_all"]), max(s["wall_all"])))
        lines.append(f"| {name} | {s['role']} | {s['atoms']} | {s['steps']} | {fmt_us(s['wall'])} ({spread}) | "
                     f"{fmt_us(s['cpu'])} | {100 * s['cpu_use']:.0f}% | {neigh} | {inter} |")
    lines.append("")
    lines.append("Wall = LAMMPS loop time / (atoms x steps), median (min-max over the repetitions). "
                 "CPU = loop time x the log's \"% CPU use\" / (atoms x steps).")
    lines.append("")
    lines.append("| ratio | wall | CPU | target |")
    lines.append("|---|---|---|---|")
    for num, den, target in RATIOS:
        if num not in summary or den not in summary:
            continue
        rw = summary[num]["wall"] / summary[den]["wall"]
        rc = summary[num]["cpu"] / summary[den]["cpu"]
        verdict = "-"
        if target is not None:
            verdict = f"<= {target:.1f}: " + ("met" if max(rw, rc) <= target else
                                             "met on CPU only" if rc <= target else "not met")
        lines.append(f"| {num} / {den} | {rw:.2f} | {rc:.2f} | {verdict} |")
    lines.append("")
    lines.append("Where the loop time goes (wall us/particle-step, medians; pair dsph's density summation "
                 "runs in fix dsph's pre_force, so it is under Modify, the stock sph/rhosum's under Pair):")
    lines.append("")
    lines.append("| case | " + " | ".join(SECTIONS) + " |")
    lines.append("|---|" + "---|" * len(SECTIONS))
    for case in cases:
        sec = summary[case[0]]["sections"]
        lines.append(f"| {case[0]} | " + " | ".join(fmt_us(sec[s]) for s in SECTIONS) + " |")
    report = "\n".join(lines) + "\n"
    print()
    print(report, end="")
    with open(os.path.join(args.out, "bench.md"), "w") as handle:
        handle.write(report)
    with open(os.path.join(args.out, "bench.csv"), "w") as handle:
        handle.write("case,rep,atoms,steps,loop_s,cpu_fraction," + ",".join(s.lower() + "_s" for s in SECTIONS) +
                     ",ave_neighs\n")
        for case in cases:
            for rep, r in enumerate(runs[case[0]], start=1):
                handle.write(f"{case[0]},{rep},{r['atoms']},{r['steps']},{r['loop']!r},{r['cpu_fraction']!r}," +
                             ",".join(repr(r[s]) for s in SECTIONS) + f",{r['ave_neighs']!r}\n")
    print(f"bench: tables in {args.out}/bench.md, every run in {args.out}/bench.csv, logs in {args.out}/")


if __name__ == "__main__":
    try:
        main()
    except LogError as error:
        sys.exit(f"bench.py: {error}")
