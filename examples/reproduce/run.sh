#!/usr/bin/env bash
# ./dsph run reproduce: every result of the paper reproduction (Table 1, Fig. 1 in 2D/3D
# with the large deformation, the sensitivity sweep) into one folder, one subfolder per
# example, then an index of every file: $DSPH_OUT/README.md.
# Called by ./dsph: run it from the repository root as `./dsph run reproduce` (outputs in out/reproduce/).
set -uo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
examples=$(dirname "$here")
: "${DSPH_ROOT:?set DSPH_ROOT to the project root}"
: "${DSPH_OUT:?set DSPH_OUT to the output folder}"
approx=${DSPH_APPROX:-$DSPH_ROOT/build/dsph-approx}
PARTS=(table1 fig1 sensitivity)
mkdir -p "$DSPH_OUT"
status_file="$DSPH_OUT/.status"
: > "$status_file"
failed=0

for name in "${PARTS[@]}"; do
  script="$examples/$name/run.sh"
  out="$DSPH_OUT/$name"
  # Only this example's own subfolder is cleared, so the index never lists a stale file.
  rm -rf -- "$out"
  if [ ! -x "$script" ]; then
    echo "reproduce: note: examples/$name/run.sh is missing or not executable, so $name is skipped"
    printf '%s\tskipped: examples/%s/run.sh is missing or not executable\n' "$name" "$name" >> "$status_file"
    continue
  fi
  mkdir -p "$out"
  echo "reproduce: running $name into $out (log: $out/run.log)"
  t0=$SECONDS
  DSPH_ROOT="$DSPH_ROOT" DSPH_OUT="$out" DSPH_APPROX="$approx" "$script" > "$out/run.log" 2>&1
  rc=$?
  if [ $rc -eq 0 ]; then
    echo "reproduce: $name done in $((SECONDS - t0)) s"
    printf '%s\tok (%d s)\n' "$name" $((SECONDS - t0)) >> "$status_file"
  else
    tail -20 "$out/run.log" >&2
    echo "reproduce: $name FAILED with exit status $rc (full log: $out/run.log)" >&2
    printf '%s\tFAILED, exit status %d (see %s/run.log)\n' "$name" $rc "$name" >> "$status_file"
    failed=1
  fi
done

/usr/bin/python3 "$here/index.py" --out "$DSPH_OUT" --status "$status_file" --root "$DSPH_ROOT" || failed=1
rm -f "$status_file"
echo "reproduce: index written to $DSPH_OUT/README.md"
exit $failed
