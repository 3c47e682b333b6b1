# The paper's system (Sivadasan, Lorenz, Hoekstra & Bonn, "Shear thickening
# of dense suspensions: the role of friction", Methods): a 96 x 64 x 96 um
# box sheared between Lees-Edwards planes (y), spheres of mean diameter 8 um
# (standard deviation 0.4 um) at phi = 0.56 (about 1230 of them: the paper's
# "about 650" does not fit its own box) in water, resolved at a = 4 dx. The
# short-range physics: lubrication below one lattice spacing, the contact
# repulsion layer d_c = 0.001 R (eq. 1; the paper gives no c0: here the layer
# holds c0 / (2 d_c) = 125 F_CL at half its thickness), the critical load
# model (F_CL = 1e-10 N, sigma_0 = F_CL / (6 pi R^2) = 0.33 Pa) and Luding
# friction with mu_s = mu_k = mu_m.
#
# Keys a sweep varies (tools/sweep --set KEY=v1,v2,...):
#   modules.shape_clumps.packing.volume_fraction   phi (the paper: 0.50 .. 0.60)
#   modules.friction_luding.mu                     mu_m (the paper: 0.01 .. 10)
#   domain.shear_rate                              the physical shear rate, 1 .. 1000 /s: it sets
#                                                  sigma_tilde = sigma / sigma_0 (about 0.1 .. 100 at phi = 0.56)
# run.max_steps bounds every run to 50 100 fluid steps (strain 5 at 600 /s,
# 1e-4 per step, Re_p = 0.01): a slower physical rate is Stokes-rescaled, run
# at 600 /s with F_CL, c0 and the friction stiffness raised alike, so that
# eta gamma_dot a^2 / F_CL is the physical one (DESIGN.md sec. 2); its
# outputs are converted back and its report gives the scale. At 2 or 4
# times the strain per step eta_r, Z and f agree, but mu falls by 6 % (2.5
# combined errors over two packings; bench/README.md, "How far the Stokes
# rescaling may go"): keep 1e-4 per step. Sweeping
# modules.critical_load.force at a fixed rate reaches the same sigma_tilde.
# Averages leave out the first unit of strain (modules.observers.discard_strain).
# The coupling maps a body's solid fractions anew only once it has moved
# 0.05 dx (remap_distance): on the quick-start suspension this changes eta_r
# by 0.2 % (its error bar is 2.4 %) and saves two thirds of the mapping.
# The contacts are stepped implicitly (contacts.integration: implicit,
# framework/contacts/ImplicitNetwork.hpp), the friction spring in the solve
# where its explicit stable interval would ask for more than 4 sub-steps
# per fluid step (contacts.implicit_friction: auto: below 100 /s here).
# There the spring's period spans fewer than 8 fluid steps, and the
# lattice, coupled once per fluid step, does not follow its undamped
# oscillation: in a 48^3 box at 30 /s (strain 1-3) the spring explicit gives
# eta_r = 106 +- 5, mu = 0.636 +- 0.014, and again explicit but at four
# times the fluid steps per strain 304 +- 32, 0.530 +- 0.017, where the
# solve gives 283 +- 47, 0.523 +- 0.013 at the file's fluid step
# (bench/README.md, "The explicit friction spring and the fluid step").
# At 100 /s the explicit spring (4 sub-steps) agrees with the solve and is
# cheaper (bench/README.md).
# The network's conjugate gradients stop at a relative residual of 1e-4
# (contacts.tolerance; the framework's default is 1e-6), 9.5 and 16
# iterations a solve at 30 and 100 /s instead of 16 and 29: run on from
# the strain-5 state for 500 fluid steps, the stress moves by 1e-4 and 2e-9
# of itself where 8 sub-steps per fluid step instead of 7 and 4 move it by
# 5e-3 and 1e-3 (bench/README.md, "The network solve's tolerance").
# The populations are floats holding f - w (modules.fluid_lbm.precision):
# a fifth off the coupled step on an AMD EPYC, and in the 48^3 box at 30 /s
# to strain 3 eta_r, mu, Z and f within 1.1 combined errors of the double
# lattice over two packings (bench/README.md, "Single precision").
# One point, this file at 30 /s to strain 5, takes 15 minutes on the 2
# vCPUs of an AMD EPYC (Zen 5): eta_r = 242 +- 16, mu = 0.525 +- 0.006,
# Z = 3.52 +- 0.02 at sigma_tilde = 22 (bench/runs/paper_30s_strain5_time_to_point/).
# Variants (oobleck run FILE --variant NAME, tools/sweep --set variant=...):
#   lattice      as written
#   stokes_drag  no lattice: each sphere feels its isolated Stokes drag and
#                torque against the imposed shear flow, besides lubrication
#                and contacts (the cheaper medium of the paper's comparison)
#   coulomb      friction at every loaded contact, no critical load
#   explicit     contacts and lubrication stepped explicitly, the sub-steps
#                short enough for the stiffest law (40 to 80 per fluid step):
#                the reference the implicit default was checked against
#   implicit_friction  the friction spring in the implicit solve at every
#                rate, the sub-steps bounded by 0.6 of its interval over the
#                frictional pairs only: at 100 /s within 1.7 combined errors
#                of the explicit spring, 1.4 times its cost (bench/README.md)
#   explicit_friction  the friction spring explicit at every rate, its
#                stable interval bounding the sub-steps: at 3 /s (f = 0.0004)
#                72 min against 28, the same eta_r, mu, Z within 0.6
#                combined errors; at 30 /s eta_r too low by a factor 2.7 (above)
#   double       the populations in double precision
# and the convergence checks of one state point (campaigns/convergence.yaml):
#   larger_box     a box 1.5 times larger each way, 144 x 96 x 144 um (about 4100 spheres)
#   finer_lattice  a = 6 dx instead of 4 (dx = 2/3 um, 144 x 96 x 144 cells; the
#                  fluid steps and the remap distance scaled so that Re_p, St
#                  and the remap's 0.05 dx stay those of the file as written)
#   longer_strain  to strain 10, averages over strain 1-10 instead of 1-5
# Test: tests/regression/test_scenarios.cpp (a few steps of each variant).
name: paper_base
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
  integration: implicit
  implicit_friction: auto
  tolerance: 1e-4
  max_substeps: 2000
modules:
  fluid_lbm: {initial: {flow: shear}, precision: float}
  shape_clumps:
    radius: 4 um
    radius_std: 0.2 um
    packing: {volume_fraction: 0.56, gap: 0.02 um, seed: 1, motion: affine}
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
  explicit: {contacts: {integration: explicit}, modules: {lubrication: {integration: explicit}}}
  implicit_friction: {contacts: {implicit_friction: true}}
  explicit_friction: {contacts: {implicit_friction: false}}
  double: {modules: {fluid_lbm: {precision: double}}}
  larger_box: {domain: {cells: [144, 96, 144]}}
  finer_lattice:
    units: {dx: 0.666667 um}
    domain: {cells: [144, 96, 144]}
    run: {max_steps: 112725}
    modules: {coupling_nt: {remap_distance: 0.0333333 um}}
  longer_strain: {run: {strain: 10, max_steps: 100200}}
