#!/usr/bin/env bash
# ./dsph run wave-interface: problem B, a linear acoustic pulse from the light into the heavy
# Tait fluid (4:1 density, equal sound speed), every interface mode and both density modes,
# stress_form product and viscosity 0.1 0, spacing 1; each against the same pulse in one
# fluid (the reference).  Prints T and R against theory (1.6, 0.6) and the energy change.
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
: "${DSPH_ROOT:?set DSPH_ROOT to the project root}"
: "${DSPH_OUT:?set DSPH_OUT to the output folder}"
cd "$DSPH_OUT"
extra="stress_form product viscosity 0.1 0"
echo "| interface | density | T (1.6) | R (0.6) | energy change | note |" > table.md
echo "|---|---|---|---|---|---|" >> table.md
for mode in isph cspm dsph adaptive; do
  for density in continuity summation; do
    for single in 0 1; do
      tag=$mode-$density-$single
      echo "problem B: interface $mode, density $density$([ $single = 1 ] && echo ', reference')"
      "$DSPH_ROOT/dsph" lmp -screen none -in "$here/in.wave-fluid" -var mode "$mode" -var density "$density" \
        -var single $single -var extra "$extra" -var out "$DSPH_OUT" -log "wave-$tag.log" > /dev/null 2>&1 ||
        echo "  (stopped with an error, see its log)"
      [ -f wave.dump ] && mv wave.dump "wave-$tag.dump"
    done
    de=$(awk '$1 ~ /^[0-9]+$/ && NF==8 {v=$6} END {print v}' "wave-$mode-$density-0.log")
    note=$(grep -m1 ERROR "wave-$mode-$density-0.log" | cut -c1-60 || true)
    tr=$(/usr/bin/python3 "$here/amplitudes.py" "wave-$mode-$density-0.dump" "wave-$mode-$density-1.dump" 2>/dev/null |
      awk '{print $2 " | " $4}' || echo "- | -")
    echo "| $mode | $density | $tr | $de | $note |" >> table.md
  done
done
cat table.md
