# The rate-imposed counterpart of s_curve_stress_64.yaml: the lattice-free
# medium of the paper's system (base.yaml, variant stokes_drag) at phi =
# 0.56 with mu_m = 1 in the same 64 x 64 x 64 um box to strain 5, at rates
# across the one where the stress-imposed runs gather (13 /s at sigma_tilde 8).
# Measured: sigma_tilde = 0.32, 2.1, 19.3, 138 at 5, 10, 15, 30 /s, on the
# stress-imposed runs' curve in the eta_r(sigma_tilde) plane (docs/reproduction.md).
#   tools/sweep --campaign scenarios/paper/campaigns/s_curve_rate_64.yaml --commit --jobs 2
description: flow curve at imposed rate, lattice-free, phi 0.56, mu_m 1, 64 x 64 x 64 box
scenario: ../base.yaml
variant: stokes_drag
threads: 1
set:
  domain.shear_rate: [5/s, 10/s, 15/s, 30/s]
fixed:
  domain.cells: [64, 64, 64]
  modules.friction_luding.mu: 1
  modules.shape_clumps.packing.volume_fraction: 0.56
