#!/bin/bash
# tools/rheology recovers known parameters from a synthetic sweep table made
# from the paper's equations with noise: mu(Iv) of its eq. 2 (Boyer, Guazzelli
# & Pouliquen 2011) with mu_1 = 0.34, mu_2 = 0.7, I_0 = 0.009, phi_m = 0.6,
# and phi(Iv) = phi_m / (1 + Iv^1/2), at 24 viscous numbers from 1e-4 to 0.3,
# 1 % Gaussian noise on mu and 0.001 on phi. The fit must return each
# parameter within three of its standard errors, and phi_m within 0.003.
# The same table as --pressure-imposed and an S-shaped synthetic flow curve
# as --stress-imposed must be drawn (flow_curve.png) without changing the fits.
# Usage: test_rheology_fit.sh SOURCE_DIR BINARY_DIR
set -euo pipefail
src=$1 bin=$2
out=$bin/test-scratch/rheology_fit
rm -rf "$out" && mkdir -p "$out"
/usr/bin/python3 - "$out/synthetic.csv" <<'PY'
import csv, sys
import numpy as np
rng = np.random.default_rng(1)
mu1, mu2, i0, phi_m = 0.34, 0.7, 0.009, 0.6
with open(sys.argv[1], "w", newline="") as f:
    w = csv.writer(f)
    w.writerow(["point", "run", "complete", "mu", "mu_err", "Iv", "Iv_err", "phi", "phi_err", "Z", "Z_err",
                "eta_r", "eta_r_err", "frictional_fraction", "frictional_fraction_err", "sigma_tilde"])
    for k, iv in enumerate(np.logspace(-4, np.log10(0.3), 24)):
        mu = mu1 + (mu2 - mu1) / (1 + i0 / iv) + iv + 2.5 * phi_m * np.sqrt(iv)
        phi = phi_m / (1 + np.sqrt(iv))
        w.writerow([k, f"point={k}", True, mu * (1 + 0.01 * rng.standard_normal()), 0.01 * mu, iv, 0.0,
                    phi + 0.001 * rng.standard_normal(), 0.001, 3.5, 0.05, mu / iv, 0.0, 0.8, 0.01, 10.0])
PY
/usr/bin/python3 - "$out/stress.csv" <<'PY'
import csv, sys
import numpy as np
with open(sys.argv[1], "w", newline="") as f:
    w = csv.writer(f)
    w.writerow(["domain.sigma_tilde", "run", "complete", "sigma_tilde", "sigma_tilde_err", "eta_r", "eta_r_err",
                "shear_rate", "shear_rate_err"])
    for k, s in enumerate(np.logspace(-1, 2, 8)):
        rate = s / (10 + 90 * s / (1 + s))  # thickens by a factor ten
        w.writerow([s, f"stress={k}", True, s, 0.05 * s, s / rate, 0.05 * s / rate, rate, 0.05 * rate])
PY
rm -f "$out/flow_curve.png"
"$src/tools/rheology" "$out/synthetic.csv" --phi-m 0.6 --pressure-imposed "$out/synthetic.csv" \
    --stress-imposed "$out/stress.csv" > "$out/rheology.log"
for figure in mu_of_Iv phi_of_Iv flow_curve; do
  test -s "$out/$figure.png" || { echo "rheology: no $figure.png"; exit 1; }
done
/usr/bin/python3 - "$out/fits.json" <<'PY'
import json, sys
fits = json.load(open(sys.argv[1]))
fit = fits["mu_of_Iv"]
assert "error" not in fit, fit
assert fit["note"] == "mu_1, mu_2, I_0 fitted", fit["note"]
for name, truth, err in zip(("mu_1", "mu_2", "I_0"), (0.34, 0.7, 0.009), fit["errors"]):
    assert abs(fit[name] - truth) <= 3 * err, f"{name} = {fit[name]} +- {err}, against {truth}"
    print(f"{name} = {fit[name]:.4g} +- {err:.2g} (true {truth})")
phi_m = fits["phi_m"]["0.5"]
assert abs(phi_m - 0.6) <= 0.003, f"phi_m = {phi_m}"
print(f"phi_m = {phi_m:.4f} (true 0.6)")
PY
echo "rheology fit: ok"
