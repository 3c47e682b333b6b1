#!/bin/bash
# tools/sweep and tools/rheology end to end on a tiny grid of the quick-start
# suspension: two critical loads, short runs. Checks that the sweep writes one
# CSV row per run with the rheology columns, that a second call skips the
# finished runs, and that tools/rheology writes its figures and fits.
# Usage: test_sweep.sh SOURCE_DIR BINARY_DIR
set -euo pipefail
src=$1 bin=$2
out=$bin/test-scratch/sweep
rm -rf "$out"
sweep=("$src/tools/sweep" "$src/scenarios/quickstart.yaml" --oobleck "$bin/oobleck" --out "$out" --jobs 2
       --set modules.critical_load.force=1e-9N,1e-10N --fixed "run={strain: 0.3}" --fixed modules.observers.discard_strain=0.1)
"${sweep[@]}"
test "$(wc -l < "$out/sweep.csv")" -eq 3
head -1 "$out/sweep.csv" | grep -q "mu,mu_err,Iv,Iv_err"
"${sweep[@]}" | grep -c "skipped (complete)" | grep -qx 2
"$src/tools/rheology" "$out/sweep.csv" > "$out/rheology.log"
for f in mu_of_Iv phi_of_Iv mu_minus_mu1 Z_over_ZJ phi_J_of_mu thickening; do test -s "$out/$f.png"; done
test -s "$out/fits.json"
echo "sweep and rheology: ok"
