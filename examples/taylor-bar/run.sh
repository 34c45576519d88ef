#!/usr/bin/env bash
# ./dsph run taylor-bar: the Abaqus Taylor-bar benchmark (copper rod, 32.4 mm x 3.2 mm, at
# 227 m/s onto a rigid frictionless wall, 80 us), 3D on 2 MPI ranks: interface isph and dsph
# (one material: dsph is CSPM) at three spacings (R/dx = 4, 6, 8) with this example's
# viscosity (0.2 0, artificial stress 0.3), and at R/dx = 6 with the settings of the
# pair_style doc page (viscosity 1 1), and with that viscosity and Balsara's switch
# (viscosity_switch balsara) and the shear switch (viscosity_switch shear) at the three
# spacings; then the table (taylor.md, taylor.csv), the
# convergence plot (taylor-convergence.png) and the final shapes (taylor-shape.png).  Then
# the bonded steel/copper rod with isph, cspm, dsph and adaptive at R/dx = 6 (bimetal.md,
# bimetal-profiles.png, bimetal-shape.png).  Last, the axisymmetric finite-element model
# (taylor-fe-reference) on the benchmark's mesh and on two finer ones, beside the shear
# switch's isph runs (fe-reference.md, fe-foot-history.png); and from the shear switch's
# R/dx = 6 snapshots, the hoop strain rate next to the wall (hoop-rate.md, hoop-rate.png).
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
: "${DSPH_ROOT:?set DSPH_ROOT to the project root}"
: "${DSPH_OUT:?set DSPH_OUT to the output folder}"
cd "$DSPH_OUT"
run() {    # input tag mode dx extra [more lmp arguments]
  echo "$1: interface $3, spacing $4 m, $5"
  local start=$SECONDS
  "$DSPH_ROOT/dsph" lmp --np 2 -screen none -in "$here/in.$1" -var mode "$3" -var dx "$4" -var extra "$5" \
    -var tag "$2" -log "taylor-$2.log" "${@:6}" > /dev/null 2>&1 || echo "  (stopped with an error, see taylor-$2.log)"
  echo "wall_time $((SECONDS - start))" >> "taylor-$2.log"
}
example="viscosity 0.2 0.0 artificial_stress 0.3"
doc="viscosity 1.0 1.0 artificial_stress 0.3"
logs=()
for mode in isph dsph; do
  for dx in 0.8e-3 0.5333333e-3 0.4e-3; do
    run taylor-bar "$mode-$dx" "$mode" "$dx" "$example"
    logs+=("taylor-$mode-$dx.log")
  done
  run taylor-bar "$mode-0.5333333e-3-doc" "$mode" 0.5333333e-3 "$doc"
  logs+=("taylor-$mode-0.5333333e-3-doc.log")
  for dx in 0.8e-3 0.5333333e-3 0.4e-3; do
    run taylor-bar "$mode-$dx-switch" "$mode" "$dx" "$doc viscosity_switch balsara"
    logs+=("taylor-$mode-$dx-switch.log")
  done
  for dx in 0.8e-3 0.5333333e-3 0.4e-3; do
    # R/dx = 6 keeps snapshots every 200 steps for hoop_rate.py
    dump=0
    [ "$dx" = 0.5333333e-3 ] && dump=200
    run taylor-bar "$mode-$dx-shear" "$mode" "$dx" "$doc viscosity_switch shear" -var dump_every "$dump"
    logs+=("taylor-$mode-$dx-shear.log")
  done
done
/usr/bin/python3 "$here/taylor.py" "$DSPH_OUT" "${logs[@]}"
/usr/bin/python3 "$here/hoop_rate.py" "$DSPH_OUT" taylor-isph-0.5333333e-3-shear.dump taylor-dsph-0.5333333e-3-shear.dump
logs=()
for mode in isph cspm dsph adaptive; do
  run taylor-bimetal "bimetal-$mode" "$mode" 0.5333333e-3 "$example"
  logs+=("taylor-bimetal-$mode.log")
done
/usr/bin/python3 "$here/bimetal.py" "$DSPH_OUT" "${logs[@]}"
fe=${DSPH_TAYLOR_FE:-$DSPH_ROOT/build/taylor-fe-reference}
fe_outputs=()
for mesh in "10 36" "20 72" "40 144"; do
  set -- $mesh
  echo "finite elements: $1 x $2"
  # a mesh whose corner element turns inside out ends there (exit status 1): its reports
  # up to that time are kept; any other failure stops the example
  "$fe" --nr "$1" --nz "$2" --every 4 > "fe-$1x$2.txt" 2> "fe-$1x$2.err" || [ $? -eq 1 ]
  fe_outputs+=("fe-$1x$2.txt")
done
/usr/bin/python3 "$here/fe_compare.py" "$DSPH_OUT" --fe "${fe_outputs[@]}" \
  --sph taylor-isph-0.8e-3-shear.log taylor-isph-0.5333333e-3-shear.log taylor-isph-0.4e-3-shear.log
