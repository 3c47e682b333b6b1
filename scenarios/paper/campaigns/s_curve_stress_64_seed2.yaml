# s_curve_stress_64.yaml's falling branch and its ends from a second
# packing (seed 2): the same lattice-free medium at phi = 0.56 with mu_m = 1
# in the 64 x 64 x 64 um box (542 spheres), sigma_tilde = 1, 2, 4, 8, each
# run starting at 10 /s, to strain 5. Between runs that differ only in
# their packing the spread is larger than one run's block-average error
# says, so the rate's fall over sigma_tilde = 1 .. 4 counts as measured
# where both packings show it. 10-17 min a run on one core of an AMD EPYC.
#   tools/sweep --campaign scenarios/paper/campaigns/s_curve_stress_64_seed2.yaml --commit --jobs 2
description: flow curve at imposed stress, second packing, lattice-free, phi 0.56, mu_m 1, 64 x 64 x 64 box
scenario: ../stress_controlled.yaml
variant: stokes_drag
threads: 1
set:
  domain.sigma_tilde: [1, 2, 4, 8]
fixed:
  domain.shear_rate: 10/s
  domain.cells: [64, 64, 64]
  modules.friction_luding.mu: 1
  modules.shape_clumps.packing.volume_fraction: 0.56
  modules.shape_clumps.packing.seed: 2
