#!/bin/bash
# Every DSPH style in a few short runs under valgrind memcheck: no read of an uninitialised
# value, no invalid access (leaks are not checked).  A pair communication stage once left
# uninitialised sent ghosts the wrong fields in the set-up of a run, depending on what the
# heap held; memcheck reports such a read whatever the heap holds.
# test_memcheck.sh LMP PLUGIN_SO POTENTIALS_DIR WORK_DIR
set -euo pipefail
lmp=$1 plugin=$2 potentials=$3 work=$4
command -v valgrind > /dev/null || { echo "valgrind not found (./dsph installs it)"; exit 1; }
mkdir -p "$work"
cd "$work"
rm -f memcheck.restart memcheck.*.log
cat > in.memcheck <<IN
plugin load $plugin
units si
atom_style sph
atom_modify map array
dimension 2
boundary p s p
lattice sq 1.0e-3
region box block -6 6 -5 5 -0.5 0.5
create_box 3 box
create_atoms 1 box
region right block 0.2 EDGE EDGE EDGE EDGE EDGE
set region right type 2
region low block EDGE EDGE EDGE -2.5 EDGE EDGE
set region low type 3
mass 1 8.93e-3
mass 2 2.703e-3
mass 3 7.83e-3
set type 1 sph/rho 8930.0
set type 2 sph/rho 2703.0
set type 3 sph/rho 7830.0
variable vx atom 150.0*y/1.0e-3
velocity all set v_vx 0 0
timestep 1.0e-9
# metals: Johnson-Cook, elastic-perfectly-plastic; summation with the interface volumes,
# XSPH, artificial stress, the product form
pair_style dsph 2.6e-3 interface dsph density summation stress_form product viscosity 0.5 0.0 &
           artificial_stress 0.2 xsph 0.5
pair_coeff * * $potentials/metals.dsph copper aluminium_6061_t6_epp steel_4340
fix int all dsph
fix 2d all enforce2d
variable f atom x*x+y
compute approx all dsph/approx v_f cutoff 2.6e-3 method adaptive
compute rho all property/atom rho
dump d all custom 2 memcheck.dump id type x y c_rho f_int[*] c_approx[*]
thermo_style custom step f_int[1] f_int[2] f_int[3] f_int[4]
run 3
# adaptive with continuity, squared form
pair_style dsph 2.6e-3 interface adaptive density continuity viscosity 0.5 0.5
pair_coeff * * $potentials/metals.dsph copper_epp aluminium_6061_t6 tungsten
run 3
write_restart memcheck.restart
clear
plugin load $plugin
read_restart memcheck.restart
# fluids (Tait, with viscosity), isph summation
mass 1 1.0e-3
mass 2 0.85e-3
mass 3 1.0e-3
set type 1 sph/rho 1000.0
set type 2 sph/rho 850.0
set type 3 sph/rho 1000.0
pair_style dsph 2.6e-3 interface isph density summation
pair_coeff * * $potentials/fluids.dsph water light_oil water
fix int all dsph
fix 2d all enforce2d
run 3
IN
status=0
valgrind --error-exitcode=9 --track-origins=yes --leak-check=no "$lmp" -nocite -screen none \
  -log memcheck.lmp.log -in in.memcheck > memcheck.valgrind.log 2>&1 || status=$?
grep -q "Total wall time" memcheck.lmp.log || { echo "the run did not finish:"; tail -5 memcheck.lmp.log; exit 1; }
grep "ERROR SUMMARY" memcheck.valgrind.log
if [ "$status" -ne 0 ]; then
  echo "valgrind exit $status: memcheck found errors (the first ones):"
  grep -A12 -m3 "uninitialised\|Invalid" memcheck.valgrind.log
  exit 1
fi
