#!/bin/bash
# tools/bench_ab end to end: two builds (here the same one twice) alternated,
# one run each; every phase of the coupling bench reported per build with
# its median and range, and a build without oobleck refused (status 2).
# Usage: test_bench_ab.sh SOURCE_DIR BINARY_DIR
set -euo pipefail
src=$1 bin=$2
out=$("$src/tools/bench_ab" --runs 1 --rounds 1 "$bin" "$bin")
for row in "couple_prepare: coupling_nt" "fluid_collide: fluid_lbm" "step" "step: coupling adds, %"; do
  test "$(grep -c "^  $row  " <<< "$out")" -eq 2 || { echo "missing row '$row' in:"; echo "$out"; exit 1; }
done
grep -q "^\[1\] $bin" <<< "$out"
grep -q "^\[2\] $bin" <<< "$out"
# The fluid column of the collision holds a time (a number, then its range).
grep "^  fluid_collide: fluid_lbm" <<< "$out" | head -1 | grep -Eq "fluid_lbm +[0-9]+\.[0-9]+ \([0-9.]+-[0-9.]+\)"
status=0
"$src/tools/bench_ab" --runs 1 --rounds 1 "$bin/no-such-build" 2> /dev/null || status=$?
test "$status" -eq 2 || { echo "a missing build gave exit status $status, not 2"; exit 1; }
echo "bench_ab: ok"
