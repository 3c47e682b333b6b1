# Shear thickening from the critical load (Mari, Seto, Morris & Denn, J.
# Rheol. 58, 1693, 2014; the paper, Results): spheres of radius 4 um
# (standard deviation 0.2 um) at phi = 0.56 in water, sheared between
# Lees-Edwards planes with the paper's short-range physics (lubrication below
# one lattice spacing, the repulsion layer, the critical load F_CL = 1e-10 N,
# Luding friction mu = 0.5) and the Stokes-drag medium in place of the
# lattice (coupling_stokes_drag: no long-range hydrodynamics, which the
# thickening does not need). Below sigma_0 = F_CL / (6 pi R^2) = 0.33 Pa the
# contacts stay lubricated and eta_r is that of frictionless spheres; above
# it they turn frictional (f -> 1) and eta_r jumps by an order of magnitude.
#
# The physical shear rate sets sigma_tilde = sigma / sigma_0: about 7 /s gives
# sigma_tilde = 0.3, 60 /s gives sigma_tilde ~ 80. run.max_steps bounds
# every rate to the same 3000 fluid steps (Stokes rescaling: the report gives
# the scale s and the simulated St = 0.1). The layer is d_c = 0.01 R, ten
# times the paper's 0.001 R (scenarios/paper/base.yaml), which costs ten
# times fewer sub-steps and keeps the thickening; the frictional fraction
# lags the paper's f = exp(-1.45 / sigma_tilde) with it (0.70 at
# sigma_tilde = 11 against 0.88), while the paper's layer follows it (the
# README's sweep of base.yaml).
# Keys that matter: domain.shear_rate, modules.shape_clumps.packing.
# volume_fraction, modules.friction_luding.mu, modules.critical_load.force.
# Test: tests/physics/test_shear_thickening.cpp ([slow]).
name: shear_thickening
units:
  dx: 1 um
  tau: 1.0
fluid:
  viscosity: 1.002e-3 Pa s
  density: 1000 kg/m^3
domain:
  cells: [48, 48, 48]
  boundary: {x: periodic, y: lees_edwards, z: periodic}
  shear_rate: 7 /s
run: {strain: 3, max_steps: 3000}
contacts: {max_substeps: 2000}
modules:
  shape_clumps:
    radius: 4 um
    radius_std: 0.2 um
    packing: {volume_fraction: 0.56, gap: 0.02 um, seed: 1}
  coupling_stokes_drag: {}
  lubrication: {}
  repulsion: {c0: 1.0e-16 J, thickness_relative: 0.01}
  critical_load: {force: 1.0e-10 N}
  friction_luding: {mu: 0.5, stiffness: 0.25 N/m}
  observers: {every: 100, discard_strain: 1}
