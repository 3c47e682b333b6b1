# The paper's mu(Iv) and phi(Iv) at mu_m = 0.5 with the lattice (Results,
# Fig. 1), and eta_r(sigma_tilde), f(sigma_tilde) from its phi = 0.56
# row: four volume fractions by four physical shear rates, which span
# sigma_tilde from about 0.3 to 100 at phi = 0.56. Each run is the paper's
# box to strain 5 (20 min to 1 h on 2 cores of an AMD EPYC). A run takes
# one thread, so that tools/sweep runs one per core: on the Zen 5's two
# vCPUs a run beside another went at 83 % of its speed alone on both
# (phi = 0.58, 30 /s), 1.66 times the campaign's throughput. The phi = 0.56
# row runs first: it is the eta_r(sigma_tilde) curve and the sub-step check;
# then phi = 0.50, and phi = 0.58 before 0.53, each row from the fastest
# rate down: the densest row's fast rates reach the smallest Iv at
# sigma_tilde >= 1, which decide mu_1.
#   tools/sweep --campaign scenarios/paper/campaigns/mu_of_Iv.yaml --dry-run
#   tools/sweep --campaign scenarios/paper/campaigns/mu_of_Iv.yaml --commit
#   tools/rheology docs/reproduction/mu_of_Iv/mu_of_Iv.csv
description: mu(Iv), phi(Iv) at mu_m = 0.5, lattice
scenario: ../base.yaml
variant: lattice
threads: 1
set:
  modules.shape_clumps.packing.volume_fraction: [0.56, 0.50, 0.58, 0.53]
  domain.shear_rate: [100/s, 30/s, 10/s, 3/s]
fixed:
  modules.friction_luding.mu: 0.5
