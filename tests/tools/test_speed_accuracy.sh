#!/bin/bash
# tools/speed_accuracy end to end, --quick: every case writes one CSV row per
# run with its error and wall time, and the chart (the sub-step case with
# implicit-contacts rows, friction in the solve and explicit, the lattice case with a float-lattice row). The drag case's error
# against Zick & Homsy must shrink from a = 3 to a = 4 (the run is short, so
# only the trend is checked; the full case is in bench/README.md).
# Usage: test_speed_accuracy.sh SOURCE_DIR BINARY_DIR
set -euo pipefail
src=$1 bin=$2
# quick: a = 3, 4; two explicit scales and the implicit default with friction in the solve and explicit;
# the reference, double and float
declare -A rows=([resolution]=2 [substeps]=4 [lattice]=3)
for case in resolution substeps lattice; do
  out=$bin/test-scratch/speed_accuracy_$case
  rm -rf "$out"
  "$src/tools/speed_accuracy" --case "$case" --quick --oobleck "$bin/oobleck" --out "$out" --jobs 2
  test "$(wc -l < "$out/speed_accuracy.csv")" -eq $((rows[$case] + 1))
  head -1 "$out/speed_accuracy.csv" | grep -q "wall_time_s"
  head -1 "$out/speed_accuracy.csv" | grep -q "error"
  test -s "$out/speed_accuracy.png"
done
/usr/bin/python3 - "$bin/test-scratch/speed_accuracy_resolution/speed_accuracy.csv" <<'PY'
import csv, sys
rows = {int(r["value"]): float(r["error"]) for r in csv.DictReader(open(sys.argv[1]))}
assert rows[4] < rows[3], rows
PY
grep -q "^substeps,implicit," "$bin/test-scratch/speed_accuracy_substeps/speed_accuracy.csv"
grep -q "^substeps,implicit (friction explicit)," "$bin/test-scratch/speed_accuracy_substeps/speed_accuracy.csv"
grep -q "^lattice,float," "$bin/test-scratch/speed_accuracy_lattice/speed_accuracy.csv"
echo "speed_accuracy: ok"
