#pragma once
// The volume-averaged stress of a suspension by part, tension positive
// (Batchelor, J. Fluid Mech. 41, 545, 1970; the pair parts as in Mari et al.,
// J. Rheol. 58, 1693, 2014):
//   fluid          (1/V) sum_cells sigma'          the lattice's viscous stress,
//                  solid-covered cells included (framework/fluid/Fields.hpp);
//                  without a lattice, the solvent's 2 eta_f E of the imposed
//                  shear (sigma_xy = eta_f shear_rate)
//   hydrodynamic   (1/V) sum_b sum_cells (x - X_b) (x) F_cell,b   coupling moments
//   lubrication, repulsion, friction
//                  (1/V) sum_pairs (X_j - X_i) (x) F_i   F_i the part's force on body i
// so that repulsive contacts give negative normal stresses and a sheared
// suspension a positive sigma_xy. The particle pressure is
//   P = -tr(hydrodynamic + lubrication + repulsion + friction) / 3,
// the paper's P = sum_i sigma_ii / 3 with compression counted positive (the
// fluid's viscous stress is traceless). Lattice units.
// The pair parts are exact (tests/physics/test_contacts.cpp), pure fluid
// gives eta_f shear_rate (test_couette.cpp), and fluid plus hydrodynamic
// parts equal the momentum flux through a plane of pure fluid to 1e-4, which
// puts a dilute suspension on Einstein and Batchelor
// (test_suspension_stress.cpp).
#include <Eigen/Core>

namespace oobleck {

class Simulation;

struct SuspensionStress {
  Eigen::Matrix3d fluid = Eigen::Matrix3d::Zero();
  Eigen::Matrix3d hydrodynamic = Eigen::Matrix3d::Zero();
  Eigen::Matrix3d lubrication = Eigen::Matrix3d::Zero();
  Eigen::Matrix3d repulsion = Eigen::Matrix3d::Zero();
  Eigen::Matrix3d friction = Eigen::Matrix3d::Zero();

  Eigen::Matrix3d particle() const { return hydrodynamic + lubrication + repulsion + friction; }
  Eigen::Matrix3d total() const { return fluid + particle(); }
  double pressure() const { return -particle().trace() / 3.0; }
};

/// The parts from the bodies' fluid moments and the contact store;
/// `fluid_sum` is the lattice's summed viscous stress (zero without a fluid).
SuspensionStress suspension_stress(const Simulation& sim, const Eigen::Matrix3d& fluid_sum);

}  // namespace oobleck
