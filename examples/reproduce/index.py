#!/usr/bin/python3
"""Writes OUT/README.md: the index of every file `./dsph run reproduce` produced.

usage: index.py --out DIR --status STATUS_FILE --root PROJECT_ROOT
STATUS_FILE holds one line per example: NAME<TAB>STATUS (written by run.sh).
"""
import argparse
import csv
import os
import struct
import subprocess
import sys

WHAT = {
    "table1": "Table 1 of the paper (1D, three key-point choices); examples/table1/README.md",
    "fig1": "Fig. 1 in 2D and 3D, and the key point after a large deformation; examples/fig1/README.md",
    "sensitivity": "the fading jump (sensitivity) and the adaptive method; examples/sensitivity/",
}


def describe(path):
    name = os.path.basename(path)
    if name.endswith(".md"):
        with open(path) as handle:
            lines = [line.strip() for line in handle if line.strip()]
        titles = [line.lstrip("#").strip() for line in lines if line.startswith("#")]
        if titles:
            return "table (Markdown)", titles[0]
        # No heading: the table's own header row says what it holds.
        return "table (Markdown)", ("columns: " + lines[0].strip("| ")) if lines else "empty"
    if name.endswith(".csv"):
        with open(path, newline="") as handle:
            rows = list(csv.reader(handle))
        header = ", ".join(rows[0]) if rows else ""
        return "table (CSV)", f"{max(len(rows) - 1, 0)} rows; columns: {header}"
    if name.endswith(".png"):
        with open(path, "rb") as handle:
            head = handle.read(24)
        width, height = struct.unpack(">II", head[16:24])
        return "figure (PNG)", f"{width} x {height} px"
    if name == "run.log":
        return "log", "everything the example's run.sh printed"
    if name.startswith("log.lammps"):
        return "LAMMPS log", f"{os.path.getsize(path)} bytes"
    if name.endswith(".dump"):
        return "LAMMPS dump", f"{os.path.getsize(path)} bytes"
    return "other", f"{os.path.getsize(path)} bytes"


def git_revision(root):
    try:
        rev = subprocess.run(["git", "-C", root, "rev-parse", "--short", "HEAD"], capture_output=True,
                             text=True, check=True).stdout.strip()
        dirty = subprocess.run(["git", "-C", root, "status", "--porcelain", "--untracked-files=no"],
                               capture_output=True, text=True, check=True).stdout.strip()
        return rev + (" with uncommitted changes" if dirty else "")
    except (OSError, subprocess.CalledProcessError):
        return "unknown (not a git checkout)"


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--out", required=True)
    ap.add_argument("--status", required=True)
    ap.add_argument("--root", required=True)
    args = ap.parse_args()

    status = []
    with open(args.status) as handle:
        for line in handle:
            name, _, text = line.rstrip("\n").partition("\t")
            status.append((name, text))

    md = ["# Reproduction of the seed paper: every table and figure", "",
          "Written by `./dsph run reproduce` (examples/reproduce/run.sh); each example ran into its own "
          "subfolder, as `./dsph run <example>` runs it into out/<example>/. "
          f"Project revision: {git_revision(args.root)}. The numbers are discussed in docs/results.md.", "",
          "| example | status | what |", "|---|---|---|"]
    md += [f"| {name} | {text} | {WHAT.get(name, '')} |" for name, text in status]
    counts = {"table (CSV)": 0, "table (Markdown)": 0, "figure (PNG)": 0}
    for name, _ in status:
        folder = os.path.join(args.out, name)
        if not os.path.isdir(folder):
            continue
        files = sorted(os.path.relpath(os.path.join(d, f), args.out)
                       for d, _, fs in os.walk(folder) for f in fs)
        md += ["", f"## {name}", "", "| file | kind | content |", "|---|---|---|"]
        for rel in files:
            kind, content = describe(os.path.join(args.out, rel))
            counts[kind] = counts.get(kind, 0) + 1
            md.append(f"| [{rel}]({rel}) | {kind} | {content.replace('|', '/')} |")
    md += ["", f"In all: {counts['table (CSV)']} CSV tables, {counts['table (Markdown)']} Markdown tables, "
           f"{counts['figure (PNG)']} figures."]
    with open(os.path.join(args.out, "README.md"), "w") as handle:
        handle.write("\n".join(md) + "\n")
    print(f"index: {counts['table (CSV)']} CSV, {counts['table (Markdown)']} Markdown, "
          f"{counts['figure (PNG)']} PNG files listed in {os.path.join(args.out, 'README.md')}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
