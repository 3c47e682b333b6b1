# Water sheared at 1000 /s between Lees-Edwards planes in a
# 32 um cube (1 um cells). Starting from rest, momentum diffuses in from the
# planes until the fluid carries the linear Couette profile and the mean
# viscous shear stress reaches eta * shear_rate = 1.0 Pa. About two diffusion
# times L^2 / nu; a few seconds on two cores.
# Keys that matter: domain.shear_rate, domain.cells, units.dx, units.tau
# (sets dt), run.time. Test: tests/unit/test_output.cpp (SI output).
name: water_shear
units:
  dx: 1 um
  tau: 1.0
fluid:
  viscosity: 1.002e-3 Pa s
  density: 1000 kg/m^3
domain:
  cells: [32, 32, 32]
  boundary: {x: periodic, y: lees_edwards, z: periodic}
  shear_rate: 1000 /s
run:
  time: 2 ms
modules:
  fluid_lbm:
    stencil: D3Q19
    collision: trt
  observers:
    every: 100
