#!/usr/bin/env bash
# The in-tree route: `./dsph install-package` + `make yes-dsph` + LAMMPS's CMake build
# gives an lmp with the DSPH styles built in, and it computes the same numbers as the
# plugin.  Usage: test_intree.sh LAMMPS_SOURCE_TREE CACHE_DIR PLUGIN_LMP PLUGIN_DIR WORK_DIR
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
lammps=$1 cache=$2 plugin_lmp=$3 plugin_dir=$(readlink -f "$4") work=$5
mkdir -p "$work/intree" "$work/plugin"

intree_lmp=$("$root/scripts/intree-build.sh" "$lammps" "$cache")
echo "in-tree lmp: $intree_lmp"
styles=$("$intree_lmp" -h)  # not piped into grep -q: an early exit would kill lmp with SIGPIPE
grep -q "dsph/approx" <<< "$styles" || { echo "FAIL: dsph/approx is not a built-in compute style"; exit 1; }
for style in "Pair styles" "Fix styles"; do
  # The style list of each kind must name dsph (sed cuts that section out of lmp -h).
  sed -n "/^\* $style/,/^\*/p" <<< "$styles" | grep -qw "dsph" ||
    { echo "FAIL: dsph is not among the built-in $style"; exit 1; }
done

# Same particles, same numbers: every value of two dumps, relative to max(1, |value|).
compare_dumps() {
  awk 'FNR == 1 { file++ } /^ITEM: ATOMS/ { atoms[file] = 1; next }
       atoms[file] { r = ++n[file]; for (k = 1; k <= NF; k++) v[file, r, k] = $k; nf = NF }
       END {
         if (n[1] != n[2] || n[1] < 100) { print "FAIL: row counts differ: " n[1] " vs " n[2]; exit 1 }
         worst = 0
         for (r = 1; r <= n[1]; r++) for (k = 1; k <= nf; k++) {
           a = v[1, r, k]; b = v[2, r, k]; d = a - b; if (d < 0) d = -d
           s = (a < 0 ? -a : a); if (s < 1) s = 1
           if (d / s > worst) worst = d / s
         }
         printf "rows=%d worst relative difference in-tree vs plugin = %.3g\n", n[1], worst
         if (worst > 1e-12) { print "FAIL: above 1e-12"; exit 1 }
         print "PASS"
       }' "$1" "$2"
}

input="$root/examples/approx-2d/in.approx-2d"
(cd "$work/intree" && "$intree_lmp" -in "$input" -var out "$work/intree" -log log.lammps -screen none)
(cd "$work/plugin" && LAMMPS_PLUGIN_PATH="$plugin_dir" "$plugin_lmp" -in "$input" -var out "$work/plugin" \
  -log log.lammps -screen none)
compare_dumps "$work/intree/approx-2d.dump" "$work/plugin/approx-2d.dump"

# pair dsph + fix dsph: 60 steps of an impact, built in and as a plugin.
impact="$root/tests/intree/in.pair-impact"
here="$root/tests/intree"
(cd "$work/intree" && "$intree_lmp" -in "$impact" -var dir "$here" -var out "$work/intree" -log log.impact \
  -screen none)
(cd "$work/plugin" && LAMMPS_PLUGIN_PATH="$plugin_dir" "$plugin_lmp" -in "$impact" -var dir "$here" \
  -var out "$work/plugin" -log log.impact -screen none)
compare_dumps "$work/intree/pair-impact.dump" "$work/plugin/pair-impact.dump"
