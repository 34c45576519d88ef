#!/usr/bin/env bash
# One fuzz target as a CTest test: replay every committed corpus input once, then fuzz for
# SECONDS.  Fails on any crash, hang (-timeout), excess memory (-rss_limit_mb), leak or
# sanitizer report.  New inputs and crash artifacts go to WORK_DIR (in the build), which is
# emptied first so that each run starts from the committed corpus alone.
# usage: run_fuzz.sh FUZZER CORPUS_DIR DICT WORK_DIR SECONDS
set -euo pipefail
fuzzer=$1 corpus=$2 dict=$3 work=$4 seconds=$5
name=$(basename "$work")

rm -rf "$work"
mkdir -p "$work/new" "$work/artifacts"
limits=(-timeout=10 -rss_limit_mb=2048 -detect_leaks=1 -artifact_prefix="$work/artifacts/")

shopt -s nullglob
seeds=("$corpus"/*)
[ ${#seeds[@]} -gt 0 ] || { echo "fuzz $name: no seeds in $corpus" >&2; exit 1; }
# Given files rather than a directory, libFuzzer runs each once and stops at the first failure.
if ! "$fuzzer" "${limits[@]}" "${seeds[@]}" > "$work/replay.log" 2>&1; then
  cat "$work/replay.log" >&2
  echo "fuzz $name: FAILED replaying the committed corpus" >&2
  exit 1
fi

# The first directory receives the new inputs; the committed corpus is only read.
if ! "$fuzzer" "${limits[@]}" -dict="$dict" -max_total_time="$seconds" -print_final_stats=1 \
  "$work/new" "$corpus" > "$work/fuzz.log" 2>&1; then
  tail -n 80 "$work/fuzz.log" >&2
  echo "fuzz $name: FAILED; the input is in $work/artifacts/" >&2
  exit 1
fi
runs=$(sed -n 's/^Done \([0-9]*\) runs.*/\1/p' "$work/fuzz.log")
[ -n "$runs" ] || { tail -n 20 "$work/fuzz.log" >&2; echo "fuzz $name: no 'Done N runs' line" >&2; exit 1; }
new_inputs=$(find "$work/new" -type f | wc -l)
echo "fuzz $name: ${#seeds[@]} seeds replayed, then $runs runs in $seconds s, no finding; $new_inputs new inputs in $work/new" |
  tee "$work/summary.txt"
