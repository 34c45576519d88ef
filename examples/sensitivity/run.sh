#!/usr/bin/env bash
# ./dsph run sensitivity: the fading-jump sweep (ISPH, CSPM, DSPH, adaptive) and the adaptive
# bound, written into $DSPH_OUT (tables as CSV and Markdown, three PNGs).
# Called by ./dsph: run it from the repository root as `./dsph run sensitivity` (outputs in out/sensitivity/).
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
: "${DSPH_ROOT:?set DSPH_ROOT to the project root}"
: "${DSPH_OUT:?set DSPH_OUT to the output folder}"
approx=${DSPH_APPROX:-$DSPH_ROOT/build/dsph-approx}
mkdir -p "$DSPH_OUT"
/usr/bin/python3 "$here/sensitivity.py" --approx "$approx" --out "$DSPH_OUT"
