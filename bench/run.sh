#!/usr/bin/env bash
# ./bench/run.sh [bench.py options, e.g. --reps 3 or --only column-stock,column-isph]
# ./bench/run.sh --profile [profile.py options, e.g. --steps 10 --only column-isph]
# Builds the project (./dsph build), then runs the side-by-side cost benchmark on 1 MPI
# rank with the LAMMPS and the plugin of that build (build/dsph-paths.sh).  Tables go to
# stdout and to out/bench/bench.md (DSPH_OUT_DIR moves them), the logs beside them.
# With --profile: instruction counts per function under valgrind's callgrind instead
# (out/bench/profile/profile.md).
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
root=$(cd "$here/.." && pwd)
build=${DSPH_BUILD_DIR:-$root/build}
out=${DSPH_OUT_DIR:-$root/out/bench}

# The build prints its progress on stderr/stdout; only a failure matters here.
if ! log=$(DSPH_BUILD_DIR="$build" "$root/dsph" build 2>&1); then
  printf '%s\n' "$log" >&2
  echo "bench: ./dsph build failed" >&2
  exit 1
fi
# shellcheck disable=SC1091
. "$build/dsph-paths.sh"
# The water column starts from the stock example's particles, in the LAMMPS tree this build uses.
lammps_src=$(sed -n 's/^DSPH_LAMMPS_SOURCE_DIR:PATH=//p' "$build/CMakeCache.txt")
data="$lammps_src/examples/PACKAGES/sph/water_collapse/data.initial"
[ -f "$data" ] || { echo "bench: $data not found (the LAMMPS source tree of $build)" >&2; exit 1; }

script=bench.py
if [ "${1:-}" = "--profile" ]; then
  shift
  script=profile.py
  out="$out/profile"
fi
mkdir -p "$out"
echo "bench: LAMMPS $DSPH_LMP, plugin $DSPH_PLUGIN_DIR, outputs in $out"
exec /usr/bin/python3 "$here/$script" --lmp "$DSPH_LMP" --plugin-dir "$DSPH_PLUGIN_DIR" --bench "$here" \
  --potentials "$root/potentials" --data "$data" --out "$out" "$@"
