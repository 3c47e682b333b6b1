#!/bin/bash
# tools/sweep and tools/rheology end to end on tiny grids of the quick-start
# suspension: two critical loads, then two of its variants, short runs.
# Checks that the sweep writes one CSV row per run with the rheology columns,
# that a second call skips the finished runs, that tools/rheology writes its
# figures and fits, and that a variant axis runs each variant.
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
# The rheology block holds each observable that declares the paper's short name, under that name.
/usr/bin/python3 - "$out/force=1e-10N/summary.json" <<'PY'
import json, sys
s = json.load(open(sys.argv[1]))
named = {o["symbol"]: o for o in s["observables"].values() if "symbol" in o}
assert set(named) == set(s["rheology"]) - {"sigma_tilde"}, (sorted(named), sorted(s["rheology"]))
for symbol, o in named.items():
    assert s["rheology"][symbol] == {"mean": o["mean"], "err": o["err"]}, symbol
for symbol in ("mu", "Iv", "P", "eta_r", "phi", "Z", "frictional_fraction", "N1", "N2"):
    assert symbol in named, symbol
PY
"$src/tools/rheology" "$out/sweep.csv" > "$out/rheology.log"
for f in mu_of_Iv phi_of_Iv mu_minus_mu1 Z_over_ZJ phi_J_of_mu thickening; do test -s "$out/$f.png"; done
test -s "$out/fits.json"
# The scenario's variants are an axis like any key.
variants=("$src/tools/sweep" "$src/scenarios/quickstart.yaml" --oobleck "$bin/oobleck" --out "$out/variants" --jobs 2
          --set variant=lattice,stokes_drag --fixed "run={steps: 40}" --fixed modules.observers.discard_strain=0)
"${variants[@]}"
head -1 "$out/variants/sweep.csv" | grep -q "^variant,run,complete"
grep -q "^stokes_drag,variant=stokesdrag,True" "$out/variants/sweep.csv"
grep -q '"variant": "lattice"' "$out/variants/variant=lattice/summary.json"
test -s "$out/variants/variant=stokesdrag/quickstart-stokes_drag.h5"
echo "sweep and rheology: ok"
