# The paper's system (scenarios/paper/base.yaml: the same box, spheres,
# water, lubrication, contact layer, critical load and Luding friction) at
# an imposed shear stress instead of an imposed rate, as a stress-controlled
# rheometer runs it: the Lees-Edwards rate follows the measured sigma_xy of
# the suspension (framework/sim/ShearControl.hpp; its gain and relaxation in
# the shear_control block). Under rate control the S-shaped flow curve of
# discontinuous shear thickening cannot be followed, since sigma(rate) is
# multivalued there; at an imposed stress the rate is an output
# (summary.json's rheology block: shear_rate, with eta_r, mu, Iv, Z, f).
# The stress is given in units of the onset stress sigma_0 = F_CL / (6 pi
# R^2) = 0.33 Pa (domain.sigma_tilde; domain.shear_stress in its place gives
# it in Pa): sigma_tilde = 8.4 (2.77 Pa) is the mean of base.yaml at 30 /s,
# where this file starts its rate.
#
# Keys a sweep varies (tools/sweep --set KEY=v1,v2,...):
#   domain.sigma_tilde                             the imposed stress over sigma_0
#   domain.shear_rate                              where the rate starts: the rate expected at that
#                                                  stress (a start near it shortens the transient)
#   modules.shape_clumps.packing.volume_fraction   phi
#   modules.friction_luding.mu                     mu_m
# run.strain counts the strain the varying rate accumulates; run.max_steps
# Stokes-rescales from the starting rate, as base.yaml does from its rate.
# Variants: lattice (as written), stokes_drag (no lattice), coulomb (no
# critical load, hence no sigma_0: the same stress in Pa), as in base.yaml.
# Test: tests/regression/test_scenarios.cpp (a few steps of each variant);
# the control itself: tests/physics/test_shear_control.cpp.
name: paper_stress_controlled
units:
  dx: 1 um
  tau: 1.0
fluid:
  viscosity: 1.002e-3 Pa s
  density: 1000 kg/m^3
domain:
  cells: [96, 64, 96]
  boundary: {x: periodic, y: lees_edwards, z: periodic}
  sigma_tilde: 8.4
  shear_rate: 30 /s
shear_control: {gain: 0.25, relaxation: 0.02}
run:
  strain: 5
  max_steps: 50100
output:
  checkpoint_every: 5000
contacts:
  integration: implicit
  max_substeps: 2000
modules:
  fluid_lbm: {initial: {flow: shear}, precision: float}
  shape_clumps:
    radius: 4 um
    radius_std: 0.2 um
    packing: {volume_fraction: 0.56, gap: 0.02 um, seed: 1, motion: affine}
  coupling_nt: {remap_distance: 0.05 um}
  lubrication: {}
  repulsion: {c0: 1.0e-16 J, thickness_relative: 0.001}
  critical_load: {force: 1.0e-10 N}
  friction_luding: {mu: 0.5, stiffness: 0.25 N/m}
  observers: {every: 100, discard_strain: 1}
variants:  # oobleck run FILE --variant NAME; tools/sweep --set variant=NAME,NAME
  lattice: {}  # the file as written
  stokes_drag: {modules: {fluid_lbm: null, coupling_nt: null, coupling_stokes_drag: {}}}
  coulomb: {modules: {critical_load: null, coulomb: {}}, domain: {sigma_tilde: null, shear_stress: 2.77 Pa}}  # no sigma_0: the stress in Pa
