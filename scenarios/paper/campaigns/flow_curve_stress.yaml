# The flow curve at imposed shear stress (issue "imposed shear stress and
# imposed pressure"): the lattice-free medium of the paper's system
# (stress_controlled.yaml, variant stokes_drag) at phi = 0.56 with mu_m = 1,
# where the critical load model thickens most steeply (phi_J(mu_m = 1) =
# 0.571 by the paper's fit), over sigma_tilde = 0.3 .. 50. Where the rate
# falls while the stress rises the flow curve is S-shaped, the branch that
# rate control cannot hold (Mari et al., PNAS 112, 15326, 2015);
# flow_curve_rate.yaml runs the same medium at imposed rates beside it. A
# 48 x 32 x 48 um box (about 150 spheres) to strain 5, every run starting
# at 10 /s (the Stokes rescaling's reference), a few minutes each on one
# core.
# Measured: every sigma_tilde >= 1 jams this medium at phi = 0.56 (the rate
# falls to 1 % of its start and the run stops with its checkpoint, the
# control's jam check): phi lies above its frictional jamming point at
# mu_m = 1. Only sigma_tilde = 0.3 completes; s_curve_stress.yaml runs
# phi = 0.55 (docs/reproduction.md, "Flow curves at imposed stress").
#   tools/sweep --campaign scenarios/paper/campaigns/flow_curve_stress.yaml --commit
#   tools/rheology docs/reproduction/flow_curve_rate/flow_curve_rate.csv \
#       --stress-imposed docs/reproduction/flow_curve_stress/flow_curve_stress.csv
description: flow curve at imposed stress, lattice-free, phi 0.56, mu_m 1, 48 x 32 x 48 box
scenario: ../stress_controlled.yaml
variant: stokes_drag
threads: 1
set:
  domain.sigma_tilde: [0.3, 1, 2, 4, 8, 20, 50]
fixed:
  domain.shear_rate: 10/s
  domain.cells: [48, 32, 48]
  modules.friction_luding.mu: 1
