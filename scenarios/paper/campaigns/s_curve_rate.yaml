# The rate-imposed counterpart of s_curve_stress.yaml: the lattice-free
# medium of the paper's system (base.yaml, variant stokes_drag) at phi =
# 0.55 with mu_m = 1 in the same 48 x 32 x 48 um box to strain 5.
#   tools/sweep --campaign scenarios/paper/campaigns/s_curve_rate.yaml --commit
description: flow curve at imposed rate, lattice-free, phi 0.55, mu_m 1, 48 x 32 x 48 box
scenario: ../base.yaml
variant: stokes_drag
threads: 1
set:
  domain.shear_rate: [1/s, 3/s, 10/s, 30/s, 100/s]
fixed:
  domain.cells: [48, 32, 48]
  modules.friction_luding.mu: 1
  modules.shape_clumps.packing.volume_fraction: 0.55
