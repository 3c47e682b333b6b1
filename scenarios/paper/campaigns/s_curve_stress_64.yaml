# The flow curve at imposed shear stress in a box twice as tall as
# s_curve_stress.yaml's: the lattice-free medium of the paper's system
# (stress_controlled.yaml, variant stokes_drag) at phi = 0.56 with mu_m = 1
# in a 64 x 64 x 64 um box (542 spheres, eight diameters along the
# gradient), where the 48 x 32 x 48 box (four diameters) jams at every
# sigma_tilde >= 1 (flow_curve_stress.yaml). Six stresses over the onset
# of friction, sigma_tilde = 1 .. 32, each run starting at 10 /s, to
# strain 5; s_curve_rate_64.yaml runs the same box at imposed rates. Where
# the rate falls while the stress rises the flow curve is S-shaped, the
# branch that rate control cannot hold (Mari, Seto, Morris & Denn, PRE 91,
# 052302, 2015). 10-17 min a run on one core of an AMD EPYC.
# Measured: the rate falls from 11.3 to 8.4 /s over sigma_tilde = 1 .. 4 and
# rises again to 13.2 /s at 16 (from a second packing,
# s_curve_stress_64_seed2.yaml, it holds at 11.1 .. 10.6 /s over 1 .. 4); sigma_tilde = 32 jams the box (the rate
# falls below 1 % of its start at strain 2.5 and the run stops with its
# checkpoint), the others complete (docs/reproduction.md, "Flow curves at
# imposed stress").
#   tools/sweep --campaign scenarios/paper/campaigns/s_curve_stress_64.yaml --commit --jobs 2
#   tools/rheology docs/reproduction/s_curve_rate_64/s_curve_rate_64.csv \
#       --stress-imposed docs/reproduction/s_curve_stress_64/s_curve_stress_64.csv \
#       --out docs/reproduction/s_curve_stress_64
description: flow curve at imposed stress, lattice-free, phi 0.56, mu_m 1, 64 x 64 x 64 box
scenario: ../stress_controlled.yaml
variant: stokes_drag
threads: 1
set:
  domain.sigma_tilde: [1, 2, 4, 8, 16, 32]
fixed:
  domain.shear_rate: 10/s
  domain.cells: [64, 64, 64]
  modules.friction_luding.mu: 1
  modules.shape_clumps.packing.volume_fraction: 0.56
