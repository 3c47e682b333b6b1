# A dilute suspension in simple shear between Lees-Edwards planes: free,
# neutrally buoyant spheres (a = 4) at phi = 0.05 in the Stokes limit
# (Re_p = shear_rate a^2 / nu = 0.01). Its relative viscosity follows
# Einstein and Batchelor, eta_r = 1 + 2.5 phi + O(phi^2) (Batchelor & Green,
# J. Fluid Mech. 56, 401, 1972, give 5.2 phi^2 for the pair term).
# Keys that matter: modules.shape_clumps.packing.volume_fraction,
# modules.shape_clumps.radius, modules.coupling_nt.weighting (B1 here: at
# a = 4 it resolves the stresslet better than the default B2).
# Test: tests/physics/test_suspension_stress.cpp
name: dilute_suspension_shear
units: {tau: 1.0}
domain:
  cells: [32, 32, 32]
  boundary: {y: lees_edwards}
  shear_rate: 1.0e-4
run: {steps: 1500}
modules:
  fluid_lbm: {initial: {flow: shear}}
  shape_clumps:
    radius: 4
    packing: {volume_fraction: 0.05, gap: 2, seed: 3, motion: affine}
  coupling_nt: {weighting: B1}  # B2 (the default) gives eta_r 1.114, -2.1 %: its spheres are smaller
  observers: {every: 100}
