#!/usr/bin/env bash
# Fig. 1 of the seed paper in 2D and 3D, and the key point after a large deformation:
# writes the tables (CSV + Markdown) and the figures (PNG) into $DSPH_OUT.
# The large deformation includes the particles of a pair dsph run (in.sheared-block).
# Called by ./dsph: run it from the repository root as `./dsph run fig1` (outputs in out/fig1/).
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
: "${DSPH_ROOT:?set DSPH_ROOT to the project root}"
: "${DSPH_OUT:?set DSPH_OUT to the output folder}"
approx=${DSPH_APPROX:-$DSPH_ROOT/build/dsph-approx}
mkdir -p "$DSPH_OUT"
rm -f "$DSPH_OUT/sheared-block.dump"
echo "fig1: pair dsph run of the sheared block (in.sheared-block, log: $DSPH_OUT/log.lammps)"
"$DSPH_ROOT/dsph" lmp -in "$here/in.sheared-block" -var out "$DSPH_OUT" -var potentials "$DSPH_ROOT/potentials" \
  -log "$DSPH_OUT/log.lammps" -screen none
/usr/bin/python3 "$here/fig1.py" --approx "$approx" --out "$DSPH_OUT" --check \
  --lammps-dump "$DSPH_OUT/sheared-block.dump"
