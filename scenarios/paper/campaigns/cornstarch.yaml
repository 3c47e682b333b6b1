# Cornstarch-like clumps at mu_m = 1 (Results, Fig. 6): mu_1 and phi_J of
# clumps against spheres (friction.yaml's mu_m = 1 runs) and the paper's.
description: clumps at mu_m = 1, lattice
scenario: ../cornstarch.yaml
variant: lattice
threads: 1
set:
  modules.shape_clumps.packing.volume_fraction: [0.44, 0.47, 0.50]
  domain.shear_rate: [10/s, 100/s]
fixed:
  modules.friction_luding.mu: 1
