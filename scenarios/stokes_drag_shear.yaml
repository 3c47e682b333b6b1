# A dilute suspension sheared between Lees-Edwards planes without a resolved
# fluid: each sphere feels the Stokes drag and torque of an isolated sphere
# against the imposed shear (coupling_stokes_drag), so it is carried along
# and turns at half the shear rate; no hydrodynamic interactions, no lattice.
# The cheap model for scenes where long-range hydrodynamics do not matter;
# contacts come with the short-range modules. Keys that matter:
# domain.shear_rate, modules.shape_clumps.packing, .density (explicit drag
# needs m / (6 pi eta a) above one step), units.tau (the viscosity).
name: stokes_drag_shear
units: {tau: 1.0}
domain:
  cells: [48, 48, 48]
  boundary: {y: lees_edwards}
  shear_rate: 1.0e-3
run: {strain: 1.0}
modules:
  shape_clumps:
    radius: 3
    radius_std: 0.15
    density: 1
    packing: {volume_fraction: 0.2, gap: 0.1, seed: 3}
  coupling_stokes_drag: {}
  observers: {every: 50}
