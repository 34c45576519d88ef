#!/usr/bin/env bash
# ./dsph run shock-tube: the stock LAMMPS 2D shock tube and the same particles with pair dsph
# (interface isph, cspm, dsph; density summation and continuity; viscosity alpha 0.75 as the
# stock input and 0.75/sqrt(1.4)), then the error table and the density plot.
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
: "${DSPH_ROOT:?set DSPH_ROOT to the project root}"
: "${DSPH_OUT:?set DSPH_OUT to the output folder}"
cd "$DSPH_OUT"
lmp() { "$DSPH_ROOT/dsph" lmp -screen none "$@"; }

lmp -in "$here/in.shock-tube.stock" -var out "$DSPH_OUT" -var tag stock -log "$DSPH_OUT/log.stock"
runs=("stock:$DSPH_OUT/shock-tube-stock.dump")
for density in summation continuity; do
  # 0.6339 = 0.75 / sqrt(1.4): our viscosity uses the physical sound speed sqrt(gamma (gamma-1) e),
  # the stock sph/idealgas sqrt((gamma-1) e).
  for alpha in 0.75 0.6339; do
    for mode in isph cspm dsph; do
      tag=$mode-$density-a$alpha
      lmp -in "$here/in.shock-tube.dsph" -var out "$DSPH_OUT" -var tag "$tag" -var mode "$mode" \
        -var density "$density" -var alpha "$alpha" -var potentials "$DSPH_ROOT/potentials" \
        -log "$DSPH_OUT/log.$tag"
      runs+=("$mode $density a=$alpha:$DSPH_OUT/shock-tube-$tag.dump")
    done
  done
done
/usr/bin/python3 "$here/analyse.py" "$DSPH_OUT" "$here/exact_solution.dat" "${runs[@]}"
