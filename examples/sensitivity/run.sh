#!/usr/bin/env bash
# ./dsph run sensitivity: the fading-jump sweep (ISPH, CSPM, DSPH, adaptive) and the adaptive
# bound, written into $DSPH_OUT (tables as CSV and Markdown, three PNGs).
# usage: DSPH_ROOT=/work/main DSPH_OUT=<dir> [DSPH_APPROX=<dsph-approx>] examples/sensitivity/run.sh
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
: "${DSPH_ROOT:?set DSPH_ROOT to the project root}"
: "${DSPH_OUT:?set DSPH_OUT to the output folder}"
approx=${DSPH_APPROX:-$DSPH_ROOT/build/dsph-approx}
mkdir -p "$DSPH_OUT"
/usr/bin/python3 "$here/sensitivity.py" --approx "$approx" --out "$DSPH_OUT"
