#pragma once
// Reading the macroscopic state back from the populations. All functions
// use the pre-collision populations of the current state, f_q(x) =
// current()[q][x - c_q], so the halo must be filled. With Guo forcing
// (Collision.hpp) the velocity is u = (sum_q f_q c_q + F/2) / rho and the
// viscous (deviatoric) stress is
//   sigma'_ab = -(1 - omega+/2) [sum_q f_q^neq c_qa c_qb + (F_a u_b + u_a F_b)/2]
// with f^neq = f - f^eq(rho, u) (Kruger et al. 2017, sec. 6.3); the force term
// makes sigma' vanish in uniform flow under a uniform force, as it must.
// The factor is the mean of the pre- and post-collision non-equilibrium
// moments, the momentum the cell actually streams. In a partially saturated
// cell of weight B the solid operators SC1 and SC3 leave that moment alone
// (sum_q c c Omega^s_q = 0), so the cell relaxes it at omega (1 - B) and
//   sigma'_ab = -(1 - omega+ (1 - B)/2) [...];
// SC2 relaxes it at omega+ like the fluid. With this the lattice's stress plus
// the solids' first moments (x - X) (x) F add up to the momentum flux through
// a plane of pure fluid (tests/physics/test_suspension_stress.cpp); the
// plain fluid factor misses the stress carried through the solids' interior.
#include <Eigen/Core>
#include <functional>
#include <vector>

#include "framework/fluid/Lattice.hpp"

namespace oobleck::fluid {

/// Sums over the interior cells, lattice units.
struct FluidTotals {
  double mass = 0.0;
  Eigen::Vector3d momentum = Eigen::Vector3d::Zero();
  double kinetic_energy = 0.0;                               // sum of rho u^2 / 2
  Eigen::Matrix3d viscous_stress = Eigen::Matrix3d::Zero();  // sum of sigma' over cells
};

FluidTotals fluid_totals(const Lattice& lattice);

/// Per-cell fields of the interior, x fastest: cell (x, y, z) is entry
/// n = x + n_x (y + n_y z) of density, 3 n + a of velocity, and 6 n + k of
/// the viscous stress with k over (xx, xy, xz, yy, yz, zz).
struct FluidFieldArrays {
  std::vector<double> density, velocity, viscous_stress;
};
void fluid_fields(const Lattice& lattice, FluidFieldArrays& out);

/// Density and velocity of one cell (array index of Lattice::index), as above.
void cell_state(const Lattice& lattice, std::ptrdiff_t cell, double& rho, Eigen::Vector3d& u);
/// Sets the pre-collision populations of one cell to the equilibrium of
/// (rho, u), velocity meant with the forcing shift as everywhere here.
void set_cell_equilibrium(Lattice& lattice, std::ptrdiff_t cell, double rho, const Eigen::Vector3d& u);

/// Initial state: each population is the equilibrium of the flow at the cell
/// it streams into, so the first sweep sees f_q(x) = f_q^eq(rho(x), u(x) - F/(2 rho)),
/// whose velocity with the forcing shift is u(x).
/// `flow(position, rho, u)` gets cell centres in lattice units (they may lie
/// one cell outside the box and should then follow the box's periodicity).
using InitialFlow = std::function<void(const Eigen::Vector3d& position, double& rho, Eigen::Vector3d& u)>;
void initialize_equilibrium(Lattice& lattice, const InitialFlow& flow);

}  // namespace oobleck::fluid
