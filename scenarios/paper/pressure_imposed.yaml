# The paper's system (scenarios/paper/base.yaml: the same box, spheres,
# water, lubrication, contact layer, critical load and Luding friction) at
# an imposed particle pressure, as Boyer, Guazzelli & Pouliquen (PRL 107,
# 188301, 2011) measured mu(Iv) and phi(Iv): the box's height along the
# gradient follows the measured P (framework/sim/PressureControl.hpp; its
# gain and relaxation in the pressure_control block), so that phi is an
# output (summary.json's rheology block: phi with its error, beside eta_r,
# mu, Iv, Z, f). A constant-phi run samples one narrow band of Iv (the
# paper's Results); at imposed P each shear rate gives Iv = eta_f rate / P
# directly. The medium is lattice-free (each sphere's isolated Stokes drag
# and torque against the imposed flow, besides lubrication and contacts),
# since a lattice of fixed cells cannot follow the box: base.yaml's
# stokes_drag variant. The pressure here, 5 Pa, with the rate 30 /s gives
# Iv = 0.006 (base.yaml at 30 /s and phi = 0.56: P = 4.3 Pa with the
# lattice).
#
# Keys a sweep varies (tools/sweep --set KEY=v1,v2,...):
#   domain.pressure                                the imposed P; Iv = eta_f shear_rate / P
#   domain.shear_rate                              the rate (or domain.shear_stress, a stress
#                                                  imposed alongside)
#   modules.shape_clumps.packing.volume_fraction   where phi starts: near the phi expected at
#                                                  that P shortens the transient
#   modules.friction_luding.mu                     mu_m
# Averages leave out the first unit of strain (modules.observers.discard_strain).
# Variants: coulomb (no critical load), as in base.yaml.
# Test: tests/regression/test_scenarios.cpp (a few steps of each variant);
# the control itself: tests/physics/test_pressure_control.cpp.
name: paper_pressure_imposed
units:
  dx: 1 um
  tau: 1.0
fluid:
  viscosity: 1.002e-3 Pa s
  density: 1000 kg/m^3
domain:
  cells: [96, 64, 96]
  boundary: {x: periodic, y: lees_edwards, z: periodic}
  shear_rate: 30 /s
  pressure: 5 Pa
pressure_control: {gain: 0.05, relaxation: 0.2}
run:
  strain: 5
  max_steps: 50100
output:
  checkpoint_every: 5000
contacts:
  integration: implicit
  max_substeps: 2000
modules:
  shape_clumps:
    radius: 4 um
    radius_std: 0.2 um
    packing: {volume_fraction: 0.56, gap: 0.02 um, seed: 1, motion: affine}
  coupling_stokes_drag: {}
  lubrication: {}
  repulsion: {c0: 1.0e-16 J, thickness_relative: 0.001}
  critical_load: {force: 1.0e-10 N}
  friction_luding: {mu: 0.5, stiffness: 0.25 N/m}
  observers: {every: 100, discard_strain: 1}
variants:  # oobleck run FILE --variant NAME; tools/sweep --set variant=NAME,NAME
  stokes_drag: {}  # the file as written
  coulomb: {modules: {critical_load: null, coulomb: {}}}
