#!/bin/bash
# tools/compare: the verdict rule on two hand-made sweep tables whose
# differences are known (2.1 and 0.7 combined errors) and on a table against
# itself, then end to end on three variants of a small lattice-free
# suspension: one identical to the reference, one that differs by
# construction.
# Usage: test_compare.sh SOURCE_DIR BINARY_DIR
set -euo pipefail
src=$1 bin=$2
out=$bin/test-scratch/compare
rm -rf "$out" && mkdir -p "$out/tables"
cat > "$out/tables/a.csv" <<'CSV'
modules.shape_clumps.packing.volume_fraction,run,complete,eta_r,eta_r_err,mu,mu_err,wall_time_s
0.5,volume_fraction=0.5,True,10,1,0.5,0.01,100
0.56,volume_fraction=0.56,True,20,1,0.6,0.01,200
CSV
cat > "$out/tables/b.csv" <<'CSV'
modules.shape_clumps.packing.volume_fraction,run,complete,eta_r,eta_r_err,mu,mu_err,wall_time_s
0.56,volume_fraction=0.56,True,21,1,0.6,0.01,100
0.5,volume_fraction=0.5,True,13,1,0.51,0.01,50
CSV
"$src/tools/compare" --tables "$out/tables/a.csv" "$out/tables/b.csv" --labels lattice,cheap
md=$out/tables/compare.md
# eta_r at phi = 0.5: 13 - 10 = +30 % of the reference, 3 / sqrt(2) = 2.1 combined errors.
grep -q "| η_r | 10.0 ± 1.0 | 13.0 ± 1.0 | differs: +30.0 % (2.1σ) |" "$md"
grep -q "| μ | 0.500 ± 0.010 | 0.510 ± 0.010 | agrees (0.7σ) |" "$md"
grep -q "| wall time | 100 s | 50 s | × 0.50 |" "$md"
grep -q "η_r: cheap agrees with lattice at 1 of 2 points" "$md"
grep -q "μ: cheap agrees with lattice at 2 of 2 points" "$md"
test "$(wc -l < "$out/tables/compare.csv")" -eq 9
test -s "$out/tables/compare.png"
# A table compared with itself agrees everywhere.
"$src/tools/compare" --tables "$out/tables/a.csv" "$out/tables/a.csv" --labels one,same --out "$out/self"
test "$(grep -c "agrees (0.0σ)" "$out/self/compare.md")" -eq 4
# Real runs of a lattice-free suspension near sigma_tilde = 1: a variant
# identical to the reference agrees on every observable; Coulomb friction,
# which makes every loaded contact frictional, differs from the critical
# load model in the frictional fraction f (about exp(-1.45 / sigma_tilde)
# of the contacts under the critical load; Mari et al. 2014).
cat > "$out/suspension.yaml" <<'YAML'
name: critical_load_or_coulomb
units: {dx: 1 um, tau: 1.0}
fluid: {viscosity: 1.002e-3 Pa s, density: 1000 kg/m^3}
domain: {cells: [32, 32, 32], boundary: {x: periodic, y: lees_edwards, z: periodic}, shear_rate: 60 /s}
run: {strain: 1, max_steps: 1000}
contacts: {integration: implicit}
modules:
  shape_clumps:
    radius: 4 um
    radius_std: 0.2 um
    packing: {volume_fraction: 0.5, gap: 0.05 um, seed: 1, motion: affine}
  coupling_stokes_drag: {}
  lubrication: {}
  repulsion: {c0: 1.0e-16 J, thickness_relative: 0.001}
  critical_load: {force: 1.0e-10 N}
  friction_luding: {mu: 0.5, stiffness: 0.25 N/m}
  observers: {every: 20, discard_strain: 0.3}
variants:
  critical_load: {}
  same: {}
  coulomb: {modules: {critical_load: null, coulomb: {}}}
YAML
"$src/tools/compare" "$out/suspension.yaml" --variants critical_load,same,coulomb --oobleck "$bin/oobleck" \
    --out "$out/runs" --jobs 2
md=$out/runs/compare.md
grep -q "^# critical_load vs same vs coulomb" "$md"
for o in η_r μ I_v Z f; do grep -q "^- $o: same agrees with critical_load at 1 of 1 points" "$md"; done
grep -q "^- f: coulomb agrees with critical_load at 0 of 1 points" "$md"
test -s "$out/runs/variant=coulomb/summary.json"
test -s "$out/runs/compare.png"
echo "compare: ok"
