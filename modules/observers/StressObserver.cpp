// The suspension's stress (SuspensionStress.hpp; tension positive,
// sigma_xy > 0 resisting shear):
//   stress_xy (sigma_shear)     sigma_xy of the whole: fluid + hydrodynamic + pair parts  [Pa]
//   stress_xy_hydrodynamic, _lubrication, _repulsion, _friction   its parts, each
//                               where a module makes it (coupling, lubrication, ...)   [Pa]
//   normal_stress_difference_1, _2 (N1, N2)   sigma_xx - sigma_yy, sigma_yy - sigma_zz [Pa]
//   relative_viscosity (eta_r)  sigma_xy / (eta_f shear_rate), with a shear rate
// With bodies:
//   pressure (P)                -tr(sigma_particle) / 3 (the paper's P)             [Pa]
//   macroscopic_friction (mu)   sigma_xy / P (with the sign of the shear)  } with a
//   viscous_number (Iv)         eta_f |shear_rate| / P                     } shear rate
#include <cmath>

#include "framework/sim/Simulation.hpp"
#include "modules/observers/Observer.hpp"
#include "framework/sim/SuspensionStress.hpp"

namespace oobleck {
namespace {

class StressObserver final : public Observer {
 public:
  bool wanted(const ConfigNode&, const Simulation&) const override { return true; }
  void configure(const ConfigNode&, Simulation& sim, std::size_t) override {
    Timeseries& ts = sim.timeseries();
    const bool fluid = sim.has_lattice(), bodies = !sim.bodies().empty();
    // Always the total; each particle part only where a module makes it.
    stress_xy_ = ts.declare("stress_xy", dim::stress, "sigma_xy of the suspension: fluid, hydrodynamic and pair parts",
                            Timeseries::Values::finite, "sigma_shear");
    normal_difference_[0] = ts.declare("normal_stress_difference_1", dim::stress, "N1 = sigma_xx - sigma_yy",
                                       Timeseries::Values::finite, "N1");
    normal_difference_[1] = ts.declare("normal_stress_difference_2", dim::stress, "N2 = sigma_yy - sigma_zz",
                                       Timeseries::Values::finite, "N2");
    const contacts::PairSlots& slots = sim.pair_slots();
    const bool made[] = {fluid && bodies, static_cast<bool>(slots.lubrication), static_cast<bool>(slots.normal),
                         static_cast<bool>(slots.tangential)};
    const char* parts[] = {"hydrodynamic", "lubrication", "repulsion", "friction"};
    for (int k = 0; k < 4; ++k)
      if (made[k])
        part_[k] = ts.declare(std::string("stress_xy_") + parts[k], dim::stress,
                              std::string("sigma_xy, ") + parts[k] + " part (framework/sim/SuspensionStress.hpp)");
    for (const int c : {stress_xy_, part_[0], part_[1], part_[2], part_[3]})
      if (c >= 0) ts.set_panel(c, "shear stress by part");
    if (bodies)
      pressure_ = ts.declare("pressure", dim::stress, "particle pressure P = -tr(sigma_particle) / 3",
                             Timeseries::Values::finite, "P");
    if (bodies) ts.set_panel(pressure_, "particle pressure $P$");
    if (sim.domain().sheared()) {
      relative_viscosity_ = ts.declare("relative_viscosity", dim::none, "eta_r = sigma_xy / (eta_f shear_rate)",
                                       Timeseries::Values::finite, "eta_r");
      ts.set_panel(relative_viscosity_, "relative viscosity $\\eta_r$");
      if (bodies) {
        mu_ = ts.declare("macroscopic_friction", dim::none, "mu = sigma_shear / P (NaN at P = 0)",
                         Timeseries::Values::may_be_undefined, "mu");
        viscous_number_ = ts.declare("viscous_number", dim::none, "Iv = eta_f |shear_rate| / P (NaN at P = 0)",
                                     Timeseries::Values::may_be_undefined, "Iv");
        ts.set_panel(mu_, "macroscopic friction $\\mu = \\sigma_{xy} / P$");
        ts.set_panel(viscous_number_, "viscous number $I_v = \\eta_f \\dot\\gamma / P$");
      }
    }
  }
  void observe(Simulation& sim, const Observation& now) override {
    Timeseries& ts = sim.timeseries();
    const long step = now.step;
    const SuspensionStress s = suspension_stress(sim, now.fluid ? now.fluid->viscous_stress : Eigen::Matrix3d::Zero());
    const Eigen::Matrix3d total = s.total();
    const Eigen::Matrix3d* parts[] = {&s.hydrodynamic, &s.lubrication, &s.repulsion, &s.friction};
    ts.record(stress_xy_, step, total(0, 1));
    for (int k = 0; k < 4; ++k)
      if (part_[k] >= 0) ts.record(part_[k], step, (*parts[k])(0, 1));
    ts.record(normal_difference_[0], step, total(0, 0) - total(1, 1));
    ts.record(normal_difference_[1], step, total(1, 1) - total(2, 2));
    const double P = s.pressure(), rate = sim.domain().shear_rate(), eta = sim.units().viscosity_lattice();
    if (pressure_ >= 0) ts.record(pressure_, step, P);
    if (relative_viscosity_ >= 0) ts.record(relative_viscosity_, step, total(0, 1) / (eta * rate));
    if (mu_ >= 0) {
      ts.record(mu_, step, P != 0.0 ? (rate > 0 ? total(0, 1) : -total(0, 1)) / P : NAN);
      ts.record(viscous_number_, step, P != 0.0 ? eta * std::abs(rate) / P : NAN);
    }
  }
  std::string describe() const override { return ""; }

 private:
  int stress_xy_ = -1, part_[4] = {-1, -1, -1, -1}, pressure_ = -1, normal_difference_[2] = {-1, -1};
  int mu_ = -1, viscous_number_ = -1, relative_viscosity_ = -1;
};

}  // namespace

std::unique_ptr<Observer> suspension_stress_observer() { return std::make_unique<StressObserver>(); }

}  // namespace oobleck
