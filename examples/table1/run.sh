#!/usr/bin/env bash
# Table 1 of the seed paper: writes table1.csv and table1.md into $DSPH_OUT.
# Called by ./dsph: run it from the repository root as `./dsph run table1` (outputs in out/table1/).
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
: "${DSPH_ROOT:?set DSPH_ROOT to the project root}"
: "${DSPH_OUT:?set DSPH_OUT to the output folder}"
approx=${DSPH_APPROX:-$DSPH_ROOT/build/dsph-approx}
mkdir -p "$DSPH_OUT"
/usr/bin/python3 "$here/table1.py" --approx "$approx" --out "$DSPH_OUT"
