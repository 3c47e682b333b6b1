#pragma once
// observers: what a run records every `every` fluid steps.
//
// Fluid (from the pre-collision populations, framework/fluid/Fields):
//   mass                        sum of rho over cells                        [kg]
//   kinetic_energy              sum of rho u^2 / 2 over cells                [J]
//   momentum_x, _y, _z          sum of rho u over cells                      [kg m/s]
//   fluid_shear_stress          volume mean of the viscous stress sigma'_xy  [Pa]
// Bodies, when the scenario has them:
//   bodies_kinetic_energy       sum of (m v^2 + omega . L) / 2               [J]
//   bodies_momentum_x, _y, _z   sum of m v                                   [kg m/s]
//   volume_fraction             solid volume of the bodies over the box volume
// With drag_coefficient (one body in a periodic box, validation):
//   drag_coefficient_K          F . e / (6 pi eta a U), U = |mean velocity over all cells|,
//                               e its direction, a the equivalent radius, F the hydrodynamic
//                               force plus the driving body force density times the body volume:
//                               with the flow driven by a body force on the fluid, that is the
//                               mean-pressure-gradient drag of Zick & Homsy (J. Fluid Mech. 115, 13, 1982)
// Suspension stress (SuspensionStress.hpp;
// tension positive, sigma_xy > 0 resisting shear):
//   stress_xy                   sigma_xy of the whole: fluid + hydrodynamic + pair parts  [Pa]
//   stress_xy_hydrodynamic, _lubrication, _repulsion, _friction   its parts, each
//                               where a module makes it (coupling, lubrication, ...)   [Pa]
//   normal_stress_difference_1, _2   N1 = sigma_xx - sigma_yy, N2 = sigma_yy - sigma_zz [Pa]
//   relative_viscosity          eta_r = sigma_xy / (eta_f shear_rate), with a shear rate
// With bodies:
//   pressure                    P = -tr(sigma_particle) / 3 (the paper's P)             [Pa]
//   macroscopic_friction        mu = sigma_xy / P (with the sign of the shear)  } with a
//   viscous_number              Iv = eta_f |shear_rate| / P                     } shear rate
// Pair pipeline, when a module fills a pair-law slot:
//   substeps_mean, substeps_max sub-steps per fluid step since the last observation
//   solver_iterations           CG iterations per sub-step of the implicit contacts
//   overlaps                    pair evaluations at a gap <= 0 so far
//   contacts                    pairs the normal law pushes (gap < d_c)
//   frictional_contacts         pairs the friction gate holds frictional
//   frictional_fraction         f = frictional_contacts / contacts
//   coordination_number_frictional  Z_f = 2 frictional_contacts / bodies
//   coordination_number         Z = 2 contacts / bodies (contacts: pairs the normal law pushes)
//   coordination_number_backbone  Z without rattlers (framework/contacts/Coordination.hpp)
// With pair_resistance (two bodies driven against each other, validation):
//   pair_gap_over_radius        surface gap over the equivalent radius a of body 0
//   pair_force_over_stokes      -(F . e) / (6 pi eta a U): F the fluid force plus the pair
//                               loads on body 0, e the unit vector to body 1, U the speed of
//                               body 0; both also go to summary.json as arrays (validation.*)
// A non-finite state stops the run with the step at which it was seen.
#include <Eigen/Core>
#include <vector>

#include "framework/core/Module.hpp"

namespace oobleck {

class Observers final : public Module {
 public:
  static const Schema& schema();

  void configure(const ConfigNode& own, Simulation& sim) override;
  std::span<const Phase> phases() const override;
  void run(Phase phase, Simulation& sim) override;
  Access access() const override {
    return {{"lattice.populations", "bodies.pose", "bodies.fluid_load", "bodies.contact_load", "contacts.normal_law",
             "contacts.lubrication_law", "contacts.statistics"},
            {"timeseries", "contacts.statistics"}};  // it restarts the per-row counters of the pair pipeline
  }
  Requirements requirements() const override { return fluid_ ? Requirements{{"lattice.populations"}} : Requirements{}; }
  std::string describe(Phase phase) const override;
  void archive(StateArchive& archive) override;

 private:
  long every_ = 10;
  void observe_stress(Simulation& sim, long step, const Eigen::Matrix3d& fluid_sum);
  void observe_contacts(Simulation& sim, long step);
  void observe_pair_resistance(Simulation& sim, long step);

  bool fluid_ = false, bodies_ = false, drag_ = false, contacts_ = false, pair_resistance_ = false;
  int stress_xy_ = -1, stress_part_[4] = {-1, -1, -1, -1}, pressure_ = -1, normal_difference_[2] = {-1, -1};
  int mu_ = -1, viscous_number_ = -1, relative_viscosity_ = -1;
  int mass_ = -1, kinetic_energy_ = -1, momentum_[3] = {-1, -1, -1}, shear_stress_ = -1;
  int volume_fraction_ = -1;
  int bodies_energy_ = -1, bodies_momentum_[3] = {-1, -1, -1}, drag_coefficient_ = -1;
  int substeps_mean_ = -1, substeps_max_ = -1, solver_iterations_ = -1, overlaps_ = -1, contact_count_ = -1, frictional_count_ = -1,
      frictional_fraction_ = -1, coordination_ = -1, coordination_frictional_ = -1, backbone_ = -1;
  int rattler_count_ = 4;
  std::vector<int> counts_;
  int pair_gap_ = -1, pair_force_ = -1;
  std::vector<double> pair_gaps_, pair_forces_;
};

}  // namespace oobleck
