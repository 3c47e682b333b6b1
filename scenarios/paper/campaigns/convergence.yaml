# The convergence checks of the reproduction (docs/reproduction.md, "Fitted
# parameters"), each one run at one state point of mu_of_Iv, phi = 0.56 at
# 30 /s (sigma_tilde about 8, where mu_of_Iv's run is the reference): a box
# 1.5 times larger each way, a = 6 dx instead of 4, and the averaging window
# (strain 10 against 5). The variants are base.yaml's.
#   tools/sweep --campaign scenarios/paper/campaigns/convergence.yaml --dry-run
#   tools/sweep --campaign scenarios/paper/campaigns/convergence.yaml --commit
#   tools/compare --tables docs/reproduction/mu_of_Iv/mu_of_Iv.csv \
#       docs/reproduction/convergence/convergence.csv
description: box, resolution and averaging window at phi = 0.56, 30 /s
scenario: ../base.yaml
threads: 1
set:
  variant: [longer_strain, larger_box, finer_lattice]
fixed:
  modules.shape_clumps.packing.volume_fraction: 0.56
  domain.shear_rate: 30/s
  modules.friction_luding.mu: 0.5
