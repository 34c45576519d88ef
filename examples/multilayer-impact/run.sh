#!/usr/bin/env bash
# ./dsph run multilayer-impact: problem A (tungsten rod at 800 m/s into steel bonded on
# aluminium, 2D, 0.5 mm spacing) with every interface mode and both density modes, at fix
# dsph's stable step (cfl 0.3, adjust_dt yes), to t = 12.5 us; then the table of
# energy conservation, internal energy, rod tip and wall time (table.md), the widths of the
# density jump and strain-rate kink at the bonded interface (widths.md) and the plots.
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
: "${DSPH_ROOT:?set DSPH_ROOT to the project root}"
: "${DSPH_OUT:?set DSPH_OUT to the output folder}"
cd "$DSPH_OUT"
logs=()
prefixes=()
for mode in isph cspm dsph adaptive; do
  for density in continuity summation; do
    echo "problem A: interface $mode, density $density"
    start=$(date +%s%N)
    mkdir -p "impact-$mode-$density"
    "$DSPH_ROOT/dsph" lmp -screen none -in "$here/in.impact-2d" -var mode "$mode" -var density "$density" \
      -var extra "viscosity 1.0 1.0 artificial_stress 0.3" -var out "impact-$mode-$density" \
      -log "impact-$mode-$density.log" > /dev/null 2>&1 ||
      echo "  (stopped with an error, see its log)"
    end=$(date +%s%N)
    logs+=("$mode:$density:$(( (end - start) / 1000000 ))e-3:impact-$mode-$density.log")
    prefixes+=("$mode:$density:$DSPH_OUT/impact-$mode-$density")
  done
done
/usr/bin/python3 "$here/table.py" "${logs[@]}" | tee table.md
/usr/bin/python3 "$here/plots.py" "$DSPH_OUT" "${prefixes[@]}"
