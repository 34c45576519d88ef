#!/usr/bin/env bash
# ./dsph run wave-interface: stress pulses at normal incidence through bonded interfaces,
# against impedance theory.  (a) the 4:1 Tait fluids of equal sound speed (problem B),
# spacing 1, 0.5 and 0.25, every interface mode with density continuity and, at spacing 1, with
# summation, and at 0.25 also at the amplitude problem B was posed with (nonlinear); (b)
# copper into steel and steel into aluminium (metals.dsph, elastic), spacing 0.5, 0.25 and
# 0.125 mm, and 0.0625 mm with WAVE_INTERFACE_FINEST=1 in the environment (20 minutes
# more).  Each run against the same pulse in its first material alone.  Writes
# wave-interface.md (the table) and one plot per case and spacing.  (c) the criterion
# sweep: (a) at spacing 1 with impedance ratios 1 to 10 (criterion.md, criterion.png).
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
: "${DSPH_ROOT:?set DSPH_ROOT to the project root}"
: "${DSPH_OUT:?set DSPH_OUT to the output folder}"
cd "$DSPH_OUT"
runs=()
lmp_pair() {    # prefix input vars...
  local prefix=$1 input=$2
  shift 2
  for single in 0 1; do
    local dir=$prefix-$([ $single = 0 ] && echo run || echo ref)
    mkdir -p "$dir"
    rm -f "$dir/wave.dump" "$dir/wave-final.dump"
    "$DSPH_ROOT/dsph" lmp -screen none -in "$here/$input" -var single $single -var out "$DSPH_OUT/$dir" \
      -log "$dir/log.lammps" "$@" > /dev/null 2>&1 || echo "  (stopped with an error, see $dir/log.lammps)"
  done
}
for dx in 1.0 0.5 0.25; do
  for mode in isph cspm dsph adaptive; do
    densities=continuity
    [ "$dx" = 1.0 ] && densities="continuity summation"
    for density in $densities; do
      echo "fluid, dx $dx: interface $mode, density $density"
      prefix=fluid-$mode-$density-dx$dx
      lmp_pair "$prefix" in.wave-fluid -var mode $mode -var density $density -var dx $dx
      runs+=("fluid:$mode:$density:$dx:$DSPH_OUT/$prefix")
    done
  done
done
# The same fluid pulse at u0/c = 1e-3 per pulse (the amplitude problem B was posed with),
# spacing 0.25: the Tait fluid's own nonlinearity against the linear theory.
for mode in isph cspm dsph adaptive; do
  echo "fluid at u0/c 1e-3, dx 0.25: interface $mode"
  prefix=fluid-amplitude1e-3-$mode-continuity-dx0.25
  lmp_pair "$prefix" in.wave-fluid -var mode $mode -var density continuity -var dx 0.25 -var amplitude 2e-3
  runs+=("fluid, u0/c 1e-3:$mode:continuity:0.25:$DSPH_OUT/$prefix")
done
# t_kink = (25 mm - 3 mm / sqrt 2) / c_L of the first metal (copper 4758.7 m/s, steel
# 5899.6 m/s): the steepest point of the pulse's front at the interface.
for pair in "copper-steel copper_epp steel_4340_epp 8930.0 7830.0 12.0e-6 4.8077e-6" \
  "steel-aluminium steel_4340_epp aluminium_6061_t6_epp 7830.0 2703.0 10.5e-6 3.8780e-6"; do
  read -r case m1 m2 rho1 rho2 t_end t_kink <<< "$pair"
  for dx in 0.5e-3 0.25e-3 0.125e-3 ${WAVE_INTERFACE_FINEST:+0.0625e-3}; do
    for mode in isph cspm dsph adaptive; do
      echo "$case, dx $dx: interface $mode"
      prefix=$case-$mode-continuity-dx$dx
      lmp_pair "$prefix" in.wave-metal -var mode $mode -var dx $dx -var m1 $m1 -var m2 $m2 \
        -var rho1 $rho1 -var rho2 $rho2 -var t_end $t_end -var t_kink $t_kink
      runs+=("$case:$mode:continuity:$dx:$DSPH_OUT/$prefix")
    done
  done
done
/usr/bin/python3 "$here/analyse.py" "$DSPH_OUT" "${runs[@]}"
# The criterion sweep: problem B with the second fluid 1, 1.5, 2, 4 (problem B itself) and
# 10 times denser (impedance ratio the same), every mode, continuity, spacing 1.
sweep=()
for factor in 1 1.5 2 4 10; do
  heavy=heavy_x$factor case=fluid-x$factor
  [ "$factor" = 4 ] && heavy=heavy case=fluid
  for mode in isph cspm dsph adaptive; do
    prefix=fluid-$mode-continuity-dx1.0
    if [ "$factor" != 4 ]; then
      echo "criterion sweep, impedance ratio $factor: interface $mode"
      prefix=sweep-x$factor-$mode
      lmp_pair "$prefix" in.wave-fluid -var mode $mode -var heavy $heavy -var ratio $factor
    fi
    sweep+=("$case:$mode:$DSPH_OUT/$prefix")
  done
done
/usr/bin/python3 "$here/criterion.py" "$DSPH_OUT" "${sweep[@]}"
