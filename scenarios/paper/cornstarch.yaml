# The paper's non-spherical variant: the base system (base.yaml) with
# 'cornstarch-like' bodies, rigid clumps of five overlapping spheres of
# varying size around a central one, of the same equivalent-volume radius
# (4 um, standard deviation 0.2 um). Such suspensions jam at a lower volume
# fraction than spheres and so reach a higher mu_1 (the paper's Fig. 6c).
# Contacts and lubrication act between the spheres of different clumps; Z
# counts them summed over each clump's spheres.
#
# Keys a sweep varies: as in base.yaml (phi, mu_m, the physical shear rate
# 1 .. 1000 /s, Stokes-rescaled to at most run.max_steps, or F_CL), and
# the shape: modules.shape_clumps.clump.spheres, .size_spread, .compactness.
# Variants (oobleck run FILE --variant NAME, tools/sweep --set variant=...):
# lattice (as written), stokes_drag (no lattice: each clump feels the Stokes
# drag and torque of its equivalent sphere against the imposed shear flow),
# coulomb (no critical load), implicit (the contacts stepped as in base.yaml;
# not yet compared with the explicit strategy on clumps).
# Test: tests/regression/test_scenarios.cpp (a few steps of each variant).
name: paper_cornstarch
units:
  dx: 1 um
  tau: 1.0
fluid:
  viscosity: 1.002e-3 Pa s
  density: 1000 kg/m^3
domain:
  cells: [96, 64, 96]
  boundary: {x: periodic, y: lees_edwards, z: periodic}
  shear_rate: 600 /s
run:
  strain: 5
  max_steps: 50100
output:
  checkpoint_every: 5000
contacts:
  max_substeps: 2000
modules:
  fluid_lbm: {initial: {flow: shear}, precision: float}  # as paper/base.yaml
  shape_clumps:
    shape: clump
    radius: 4 um
    radius_std: 0.2 um
    clump: {spheres: 5, size_spread: 0.25, compactness: 0.6}
    packing: {volume_fraction: 0.50, gap: 0.02 um, seed: 1, motion: affine}
  coupling_nt: {remap_distance: 0.05 um}  # map a body anew once it has moved 0.05 dx (CouplingNT.hpp)
  lubrication: {}
  repulsion: {c0: 1.0e-16 J, thickness_relative: 0.001}
  critical_load: {force: 1.0e-10 N}
  friction_luding: {mu: 0.5, stiffness: 0.25 N/m}
  observers: {every: 100, discard_strain: 1}
variants:  # oobleck run FILE --variant NAME; tools/sweep --set variant=NAME,NAME
  lattice: {}  # the file as written
  stokes_drag: {modules: {fluid_lbm: null, coupling_nt: null, coupling_stokes_drag: {}}}
  coulomb: {modules: {critical_load: null, coulomb: {}}}
  implicit: {contacts: {integration: implicit}}
