"""Readers of LAMMPS output shared by the examples' scripts: the numeric thermo rows of a
log and the snapshots of a custom dump."""
import os

import numpy as np


def thermo_rows(path, columns):
    """The thermo rows of a LAMMPS log with this many columns, as an array (no rows: an
    empty array of that width; no file: the same)."""
    rows = []
    if os.path.exists(path):
        with open(path) as handle:
            for line in handle:
                words = line.split()
                if len(words) == columns and words[0].isdigit():
                    try:
                        rows.append([float(w) for w in words])
                    except ValueError:
                        pass
    return np.array(rows) if rows else np.zeros((0, columns))


def snapshots(path):
    """Every snapshot of a LAMMPS custom dump as a dict column name -> array."""
    out = []
    if not os.path.exists(path):
        return out
    with open(path) as handle:
        lines = handle.readlines()
    k = 0
    while k < len(lines):
        if lines[k].startswith("ITEM: TIMESTEP"):
            n = int(lines[k + 3])
            names = lines[k + 8].split()[2:]
            rows = np.array([[float(v) for v in line.split()] for line in lines[k + 9:k + 9 + n]])
            rows = rows.reshape(n, len(names))
            out.append({name: rows[:, c] for c, name in enumerate(names)})
            k += 9 + n
        else:
            k += 1
    return out
