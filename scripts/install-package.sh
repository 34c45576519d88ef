#!/usr/bin/env bash
# Assemble the DSPH package (styles + core) into a LAMMPS source tree as src/DSPH, and
# its doc pages into doc/src.  Usage: scripts/install-package.sh /path/to/lammps
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
lammps=${1:?usage: ./dsph install-package /path/to/lammps (the tree that holds src/ and cmake/)}
[ -f "$lammps/src/lammps.h" ] || { echo "dsph: $lammps is not a LAMMPS source tree (no src/lammps.h)" >&2; exit 2; }
dest="$lammps/src/DSPH"
mkdir -p "$dest"
# The core files the styles need; the tool's CSV and particle-set code stay out.
cp "$root"/lammps-package/DSPH/*.cpp "$root"/lammps-package/DSPH/*.h "$root"/lammps-package/DSPH/Install.sh "$dest/"
cp "$root"/src/dsph_kernel.{h,cpp} "$root"/src/dsph_operators.{h,cpp} "$root"/src/dsph_operator_sums.h "$root"/src/dsph_interface_velocity.h "$root"/src/dsph_materials.{h,cpp} \
  "$root"/src/dsph_sph.{h,cpp} "$root"/src/dsph_work_split.h "$dest/"
if [ -d "$lammps/doc/src" ]; then
  cp "$root"/lammps-package/doc/*.rst "$lammps/doc/src/"
fi
echo "dsph: package assembled in $dest"
echo "  make:  cd $lammps/src && make yes-machdyn yes-sph yes-dsph && make mpi"
echo "  CMake: cd $lammps/src && make yes-dsph   (copies the files into src/, which CMake compiles)"
echo "         then configure with -D PKG_MACHDYN=on -D PKG_SPH=on as usual"
