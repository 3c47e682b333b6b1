#!/bin/bash
# tools/rheology recovers known parameters from a synthetic sweep table made
# from the paper's equations with noise: mu(Iv) of its eq. 2 (Boyer, Guazzelli
# & Pouliquen 2011) with mu_1 = 0.34, mu_2 = 0.7, I_0 = 0.009, phi_m = 0.6,
# and phi(Iv) = phi_m / (1 + Iv^1/2), at 24 viscous numbers from 1e-4 to 0.3,
# 1 % Gaussian noise on mu and 0.001 on phi, and the frictional fraction of
# the paper's eq. 4, f = exp(-1.45 / sigma_tilde), at sigma_tilde from 1 to
# 100 with 0.01 noise, and a particles' fraction exp(-2 / sigma_tilde). The
# fit must return each parameter (mu_1, mu_2, I_0, both sigma_f) within
# three of its standard errors, and phi_m within 0.003.
# The same table as --pressure-imposed and an S-shaped synthetic flow curve
# as --stress-imposed must be drawn (flow_curve.png) without changing the fits,
# and the same table as --clumps must get the same fit as the spheres'.
# A second table sweeps mu_m over the paper's 0.01, 0.1, 0.5, 1, 10, each with
# its own mu_1, phi_m = phi_J(mu_m) of the paper's eq. 7 (0.643, 0.55, 0.25)
# and Z = Z_J(mu_m) (1 - (1 + Iv^-0.77)^-0.3) of its eqs. 5-6 with 0.02
# noise: the per-mu_m fits must return each mu_1 and Z_J within three
# standard errors, the three parameters of phi_J(mu_m) within three, and
# the Iv at which the fitted mu reaches 2 mu_1 within 15 % of the true one.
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
                "eta_r", "eta_r_err", "frictional_fraction", "frictional_fraction_err", "sigma_tilde",
                "frictional_particle_fraction", "frictional_particle_fraction_err"])
    for k, (iv, s) in enumerate(zip(np.logspace(-4, np.log10(0.3), 24), np.logspace(2, 0, 24))):
        mu = mu1 + (mu2 - mu1) / (1 + i0 / iv) + iv + 2.5 * phi_m * np.sqrt(iv)
        phi = phi_m / (1 + np.sqrt(iv))
        mu_noisy, phi_noisy = mu * (1 + 0.01 * rng.standard_normal()), phi + 0.001 * rng.standard_normal()
        f = np.exp(-1.45 / s) + 0.01 * rng.standard_normal()
        f_p = np.exp(-2.0 / s) + 0.01 * rng.standard_normal()
        w.writerow([k, f"point={k}", True, mu_noisy, 0.01 * mu, iv, 0.0, phi_noisy, 0.001, 3.5, 0.05, mu / iv, 0.0,
                    f, 0.01, s, f_p, 0.01])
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
/usr/bin/python3 - "$out/friction.csv" <<'PY'
import csv, sys
import numpy as np
rng = np.random.default_rng(2)
mu2, i0 = 0.7, 0.009
with open(sys.argv[1], "w", newline="") as f:
    w = csv.writer(f)
    w.writerow(["modules.friction_luding.mu", "run", "complete", "mu", "mu_err", "Iv", "Iv_err", "phi", "phi_err", "Z",
                "Z_err", "eta_r", "eta_r_err", "frictional_fraction", "frictional_fraction_err", "sigma_tilde"])
    for mu_m, mu1 in ((0.01, 0.1), (0.1, 0.2), (0.5, 0.34), (1.0, 0.4), (10.0, 0.45)):
        phi_m = 0.643 - (0.643 - 0.55) * np.exp(-0.25 / mu_m)
        z_j = 6 - 2 * (1 + mu_m ** -1.72) ** -0.27
        for iv in np.logspace(-4, np.log10(0.3), 12):
            mu = mu1 + (mu2 - mu1) / (1 + i0 / iv) + iv + 2.5 * 0.6 * np.sqrt(iv)
            phi = phi_m / (1 + np.sqrt(iv)) + 0.001 * rng.standard_normal()
            z = z_j * (1 - (1 + iv ** -0.77) ** -0.3) + 0.02 * rng.standard_normal()
            w.writerow([mu_m, f"mu={mu_m}_Iv={iv:.3g}", True, mu * (1 + 0.01 * rng.standard_normal()), 0.01 * mu,
                        iv, 0.0, phi, 0.001, z, 0.02, mu / iv, 0.0, 0.9, 0.01, 10.0])
PY
"$src/tools/rheology" "$out/friction.csv" --out "$out/friction" > "$out/friction.log"
for figure in mu_of_Iv Z_of_Iv mu_of_Z phi_J_of_mu distance_to_jamming common_curve; do
  test -s "$out/friction/$figure.png" || { echo "rheology: no friction/$figure.png"; exit 1; }
done
/usr/bin/python3 - "$out/friction/fits.json" <<'PY'
import json, sys
from scipy.optimize import brentq
import numpy as np
fits = json.load(open(sys.argv[1]))
for mu_m, mu1 in ((0.01, 0.1), (0.1, 0.2), (0.5, 0.34), (1.0, 0.4), (10.0, 0.45)):
    fit = fits["mu_of_Iv_by_mu_m"][f"{mu_m:g}"]
    assert abs(fit["mu_1"] - mu1) <= 3 * fit["errors"][0], (mu_m, fit)
    truth = brentq(lambda x: mu1 + (0.7 - mu1) / (1 + 0.009 / x) + x + 1.5 * np.sqrt(x) - 2 * mu1, 1e-9, 1e3)
    assert abs(fit["Iv_2mu1"] / truth - 1) <= 0.15, (mu_m, fit["Iv_2mu1"], truth)
    z_j, z_fit = 6 - 2 * (1 + mu_m ** -1.72) ** -0.27, fits["Z_J"][f"{mu_m:g}"]
    assert abs(z_fit["Z_J"] - z_j) <= 3 * z_fit["error"], (mu_m, z_fit, z_j)
    print(f"mu_m = {mu_m:g}: mu_1 = {fit['mu_1']:.4f} +- {fit['errors'][0]:.2g} (true {mu1}), "
          f"Iv_2mu1 = {fit['Iv_2mu1']:.4g} (true {truth:.4g}), Z_J = {z_fit['Z_J']:.3f} +- {z_fit['error']:.2g} "
          f"(true {z_j:.3f})")
fit = fits["phi_J_of_mu_m"]
for name, truth, err in zip(("phi_J0", "phi_Jinf", "mu_phi"), (0.643, 0.55, 0.25), fit["errors"]):
    assert abs(fit[name] - truth) <= 3 * err, (name, fit)
    print(f"{name} = {fit[name]:.4g} +- {err:.2g} (true {truth})")
PY
rm -f "$out/flow_curve.png"
"$src/tools/rheology" "$out/synthetic.csv" --phi-m 0.6 --pressure-imposed "$out/synthetic.csv" \
    --stress-imposed "$out/stress.csv" --clumps "$out/synthetic.csv" > "$out/rheology.log"
for figure in mu_of_Iv phi_of_Iv flow_curve common_curve; do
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
assert fits["clumps"]["mu_1"] == fit["mu_1"], fits["clumps"]  # the same table as --clumps: the same fit
phi_m = fits["phi_m"]["0.5"]
assert abs(phi_m - 0.6) <= 0.003, f"phi_m = {phi_m}"
print(f"phi_m = {phi_m:.4f} (true 0.6)")
for name, truth in (("frictional_fraction", 1.45), ("frictional_particle_fraction", 2.0)):
    friction = fits[name]
    assert abs(friction["sigma_f"] - truth) <= 3 * friction["error"], friction
    print(f"sigma_f of {name} = {friction['sigma_f']:.4g} +- {friction['error']:.2g} (true {truth})")
PY
echo "rheology fit: ok"
