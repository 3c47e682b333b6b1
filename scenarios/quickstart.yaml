# Quick start: a small sheared suspension. Spheres of radius 4 um (standard
# deviation 0.2 um) at phi = 0.40 in water, a 32 um cube sheared at 6000 /s
# between Lees-Edwards planes; the paper's short-range physics: lubrication
# below one lattice spacing, the contact layer d_c = 0.001 R, friction
# (mu = 0.5) above the critical load F_CL = 1e-10 N (sigma_0 = 0.34 Pa).
# Runs to strain 2 (about 2000 fluid steps, under a minute on two cores) and
# writes out/quickstart/: summary.json (steady-state means with errors, after
# strain 0.5), quickstart.h5, quickstart.xdmf, and with tools/plot_run the
# plot quickstart.png of eta_r, mu, P and Z against strain.
# The contacts are stepped implicitly, friction included (contacts.
# integration: implicit, implicit_friction: true): 1 sub-step per fluid
# step, eta_r = 6.84 +- 0.22 against 6.47 +- 0.15 from the explicit strategy
# at 64 and 6.90 +- 0.22 with friction explicit at 2, in the same wall time.
# Keys that matter: domain.shear_rate (sigma / sigma_0), modules.shape_clumps.
# packing.volume_fraction, modules.friction_luding.mu, modules.critical_load.force.
# Variants (--variant NAME): lattice (as written); stokes_drag (no lattice:
# each sphere feels its isolated Stokes drag and torque against the imposed
# shear flow, besides lubrication and contacts); coulomb (friction at every
# loaded contact, no critical load); explicit (contacts and lubrication
# stepped explicitly, the sub-steps short enough for the stiffest law);
# explicit_friction (the implicit contacts with friction advanced
# explicitly, its spring's stable interval bounding the sub-steps).
name: quickstart
units:
  dx: 1 um
  tau: 1.0
fluid:
  viscosity: 1.002e-3 Pa s
  density: 1000 kg/m^3
domain:
  cells: [32, 32, 32]
  boundary: {x: periodic, y: lees_edwards, z: periodic}
  shear_rate: 6000 /s
run:
  strain: 2
contacts: {integration: implicit, implicit_friction: true}  # auto would keep the spring explicit, at 2 sub-steps
modules:
  fluid_lbm: {initial: {flow: shear}}
  shape_clumps:
    radius: 4 um
    radius_std: 0.2 um
    packing: {volume_fraction: 0.40, gap: 0.05 um, seed: 1, motion: affine}
  coupling_nt: {}
  lubrication: {}
  repulsion: {c0: 1.0e-16 J, thickness_relative: 0.001}
  critical_load: {force: 1.0e-10 N}
  friction_luding: {mu: 0.5, stiffness: 0.25 N/m}
  observers: {every: 20, discard_strain: 0.5}
variants:  # oobleck run FILE --variant NAME; tools/sweep --set variant=NAME,NAME
  lattice: {}  # the file as written
  stokes_drag: {modules: {fluid_lbm: null, coupling_nt: null, coupling_stokes_drag: {}}}
  coulomb: {modules: {critical_load: null, coulomb: {}}}
  explicit: {contacts: {integration: explicit}, modules: {lubrication: {integration: explicit}}}
  explicit_friction: {contacts: {implicit_friction: false}}
