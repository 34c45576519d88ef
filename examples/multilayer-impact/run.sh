#!/usr/bin/env bash
# ./dsph run multilayer-impact: problem A (tungsten rod at 800 m/s into steel bonded on
# aluminium, 2D at 0.5 mm spacing, and a smaller 3D version at 1 mm) with every interface
# mode and both density modes, at fix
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
for dim in 2d 3d; do
for mode in isph cspm dsph adaptive; do
  for density in continuity summation; do
    echo "problem A ($dim): interface $mode, density $density"
    tag=$dim-$mode-$density
    mkdir -p "impact-$tag"
    "$DSPH_ROOT/dsph" lmp -screen none -in "$here/in.impact-$dim" -var mode "$mode" -var density "$density" \
      -var extra "viscosity 1.0 1.0 artificial_stress 0.3" -var out "impact-$tag" -var thermo_every 10 \
      -log "impact-$tag.log" > /dev/null 2>&1 ||
      echo "  (stopped with an error, see its log)"
    logs+=("$dim $mode:$density:impact-$tag.log")
    [ "$dim" = 2d ] && prefixes+=("$mode:$density:$DSPH_OUT/impact-$tag")
  done
done
done
/usr/bin/python3 "$here/table.py" "${logs[@]}" | tee table.md
/usr/bin/python3 "$here/plots.py" "$DSPH_OUT" "${prefixes[@]}"
