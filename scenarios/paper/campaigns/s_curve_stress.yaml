# The flow curve at imposed shear stress (issue "imposed shear stress and
# imposed pressure"): the lattice-free medium of the paper's system
# (stress_controlled.yaml, variant stokes_drag) at phi = 0.55 with mu_m = 1,
# just below where this medium jams with friction (at phi = 0.56, in
# flow_curve_stress.yaml, every imposed sigma_tilde >= 1 jams it: the rate
# falls to 1 % of its start), over sigma_tilde = 0.3 .. 50. Where the rate
# falls while the stress rises the flow curve is S-shaped, the branch that
# rate control cannot hold (Mari et al., PNAS 112, 15326, 2015);
# s_curve_rate.yaml runs the same medium at imposed rates beside it. A
# 48 x 32 x 48 um box (about 150 spheres) to strain 5, every run starting
# at 10 /s (the Stokes rescaling's reference), a few minutes each on one
# core.
# Measured: sigma_tilde = 20 jams the box (the rate falls to 1 % of its
# start by strain 2.8 and the run stops with its checkpoint); the others
# complete (docs/reproduction.md, "Flow curves at imposed stress").
#   tools/sweep --campaign scenarios/paper/campaigns/s_curve_stress.yaml --commit
#   tools/rheology docs/reproduction/s_curve_rate/s_curve_rate.csv \
#       --stress-imposed docs/reproduction/s_curve_stress/s_curve_stress.csv
description: flow curve at imposed stress, lattice-free, phi 0.55, mu_m 1, 48 x 32 x 48 box
scenario: ../stress_controlled.yaml
variant: stokes_drag
threads: 1
set:
  domain.sigma_tilde: [0.3, 1, 2, 4, 8, 20, 50]
fixed:
  domain.shear_rate: 10/s
  domain.cells: [48, 32, 48]
  modules.friction_luding.mu: 1
  modules.shape_clumps.packing.volume_fraction: 0.55
