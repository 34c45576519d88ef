#!/usr/bin/python3
"""Table 1 of the seed paper (1D, three choices of the key point x_k), reproduced with the
project's own operators by driving build/dsph-approx.

Set-up (details.md explains each choice):
  particles  ids 1..20 at x_i = i*dx, dx = 1, volume V_j = dx, material 1 for ids 1..10,
             material 2 for ids 11..20 (interface between particles 10 and 11)
  kernel     cubic spline, h = 1.5 dx (support 3 dx)
  field      f = x^2 on material 1 (the evaluated side), f = C - x^2 on material 2
             (C = 0 here; the table does not depend on C, checked below with C = 500)
  error      100 (approx - exact) / exact at the particle, exact = x_i^2 and 2 x_i

Two tables are computed:
  paper form  the explicit Taylor-expansion DSPH of Liu et al. (src/dsph_liu1d.h), the
              tool's `dsph-approx --method liu1d --xk nearest|second|self`, with the sampled
              derivative in the input's dfdx column.  This reproduces every printed entry.
  contract    `dsph-approx --method dsph --xk nearest|second|self` (docs/method.md),
              shown for comparison.

usage: table1.py --approx PATH/dsph-approx --out DIR
"""
import argparse
import csv
import os
import subprocess
import sys
import tempfile

DX = 1.0
H = 1.5 * DX
N = 20
LAST_SIDE_1 = 10  # ids 1..10 are material 1
EVALUATED = (8, 9, 10)
CHOICES = (("x_k1", "nearest"), ("x_k2", "second"), ("x_j", "self"))

# Table 1 as printed in the paper, kept as strings: the printed digits decide
# what "matches" means.
PAPER = {
    ("x_k1", "f"): ("1.1783", "-0.688", "-6.607"),
    ("x_k1", "dfdx"): ("0", "-2.222", "-4"),
    ("x_k2", "f"): ("1.1783", "0.2429", "-0.197"),
    ("x_k2", "dfdx"): ("0", "-2.778", "-5"),
    ("x_j", "f"): ("1.1783", "-0.688", "-5.852"),
    ("x_j", "dfdx"): ("0", "-2.222", "-3.5"),
}


def make_particles(c):
    """id -> (x, material, f, dfdx)."""
    parts = {}
    for i in range(1, N + 1):
        x = i * DX
        if i <= LAST_SIDE_1:
            parts[i] = (x, 1, x * x, 2.0 * x)
        else:
            parts[i] = (x, 2, c - x * x, -2.0 * x)
    return parts


def write_csv(path, parts):
    """The particles with their sampled derivative (dfdx, read by --method liu1d only)."""
    with open(path, "w") as out:
        out.write("id,x,y,z,volume,material,f,dfdx\n")
        for i, (x, m, f, dfdx) in sorted(parts.items()):
            out.write(f"{i},{x!r},0,0,{DX!r},{m},{f!r},{dfdx!r}\n")


def run_approx(exe, parts, workdir, tag, method, xk=None):
    """Run dsph-approx; return id -> (interface, fallback, f, gx)."""
    inp = os.path.join(workdir, f"{tag}.in.csv")
    outp = os.path.join(workdir, f"{tag}.out.csv")
    write_csv(inp, parts)
    cmd = [exe, "--particles", inp, "--dim", "1", "--h", repr(H), "--method", method, "--out", outp]
    if xk:
        cmd += ["--xk", xk]
    subprocess.run(cmd, check=True, stdout=subprocess.DEVNULL)
    res = {}
    with open(outp) as f:
        for row in csv.DictReader(f):
            res[int(row["id"])] = (int(row["interface"]), int(row["fallback"]), float(row["f"]), float(row["gx"]))
    return res


def rel(approx, exact):
    return 100.0 * (approx - exact) / exact


def paper_form(exe, parts, workdir, tag):
    table = {}
    for label, choice in CHOICES:
        r = run_approx(exe, parts, workdir, f"{tag}-liu1d-{choice}", "liu1d", xk=choice)
        table[(label, "f")] = [rel(r[i][2], parts[i][2]) for i in EVALUATED]
        table[(label, "dfdx")] = [rel(r[i][3], parts[i][3]) for i in EVALUATED]
    return table


def contract_form(exe, parts, workdir, tag):
    table, interface = {}, {}
    for label, choice in CHOICES:
        r = run_approx(exe, parts, workdir, f"{tag}-dsph-{choice}", "dsph", xk=choice)
        table[(label, "f")] = [rel(r[i][2], parts[i][2]) for i in EVALUATED]
        table[(label, "dfdx")] = [rel(r[i][3], parts[i][3]) for i in EVALUATED]
        interface[label] = [r[i][0] for i in EVALUATED]
    return table, interface


def decimals(printed):
    return len(printed.split(".")[1]) if "." in printed else 0


def to_printed(value, printed):
    """The value rounded to as many decimals as the printed entry; no "-0"."""
    s = f"{value:.{decimals(printed)}f}"
    return s.lstrip("-") if float(s) == 0.0 else s


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--approx", required=True)
    ap.add_argument("--out", required=True)
    args = ap.parse_args()
    os.makedirs(args.out, exist_ok=True)

    with tempfile.TemporaryDirectory() as work:
        parts = make_particles(0.0)
        ours = paper_form(args.approx, parts, work, "c0")
        contract, interface = contract_form(args.approx, parts, work, "c0")
        # The foreign constant C drops out (only f_j - f_k and f'_k enter): check it.
        ours_c = paper_form(args.approx, make_particles(500.0), work, "c500")
        for key in ours:
            for a, b in zip(ours[key], ours_c[key]):
                if abs(a - b) > 1e-9 * max(1.0, abs(a)):
                    sys.exit(f"table depends on the foreign constant C: {key} {a} vs {b}")

    rows, matched, total = [], 0, 0
    for (label, quantity), printed in PAPER.items():
        for n, i in enumerate(EVALUATED):
            value = ours[(label, quantity)][n]
            shown = to_printed(value, printed[n])
            ok = float(shown) == float(printed[n])
            matched += ok
            total += 1
            rows.append({
                "xk": label, "quantity": quantity, "particle": i,
                "paper": printed[n], "ours": f"{value:.6f}", "ours_rounded": shown,
                "match": "match" if ok else "no-match",
                "contract": f"{contract[(label, quantity)][n]:.6f}",
                "contract_match": "match" if float(to_printed(contract[(label, quantity)][n], printed[n]))
                == float(printed[n]) else "no-match",
            })

    with open(os.path.join(args.out, "table1.csv"), "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(rows[0].keys()))
        w.writeheader()
        w.writerows(rows)

    cmatched = sum(r["contract_match"] == "match" for r in rows)
    md = []
    md.append("# Table 1: relative error (%) at particles 8, 9, 10, three choices of x_k\n")
    md.append(f"Set-up: ids 1..{N} at x_i = i*dx, dx = {DX:g}, V_j = dx, interface between 10 and 11, "
              f"cubic spline, h = {H / DX:g} dx; f = x^2 (evaluated side), C - x^2 (other side); "
              "error = 100 (approx - exact)/exact.\n")
    md.append("Ours = explicit Taylor-expansion DSPH of Liu et al. (src/dsph_liu1d.h), "
              "`dsph-approx --method liu1d --xk nearest|second|self`. Contract = `dsph-approx --method dsph` "
              "(docs/method.md). A match means equal when rounded to the printed digits.\n")
    md.append("| x_k | quantity | particle | paper | ours | ours (printed digits) | match | contract | contract match |")
    md.append("|---|---|---|---|---|---|---|---|---|")
    for r in rows:
        md.append(f"| {r['xk']} | {r['quantity']} | {r['particle']} | {r['paper']} | {r['ours']} | "
                  f"{r['ours_rounded']} | {r['match']} | {r['contract']} | {r['contract_match']} |")
    md.append("")
    md.append(f"Ours: {matched}/{total} printed entries match. "
              f"Contract: {cmatched}/{total}.\n")
    md.append("Interface flag from dsph-approx at particles 8, 9, 10: "
              + ", ".join(f"{k}: {v}" for k, v in interface.items()) + ".\n")
    with open(os.path.join(args.out, "table1.md"), "w") as f:
        f.write("\n".join(md))
    print("\n".join(md))
    return 0 if matched == total else 1


if __name__ == "__main__":
    sys.exit(main())
