#include "modules/critical_load/CriticalLoad.hpp"

#include <numbers>
#include <sstream>

#include "framework/core/ConfigNode.hpp"
#include "framework/core/Registry.hpp"
#include "framework/sim/Simulation.hpp"

namespace oobleck {

OOBLECK_REGISTER_MODULE("critical_load", CriticalLoad);
OOBLECK_REGISTER_MODULE("coulomb", Coulomb);

const Schema& CriticalLoad::schema() {
  static const Schema s = [] {
    Schema s(
        "Critical load friction gate (Mari et al. 2014): a pair is frictional while |F_rep| >= F_CL, with normal "
        "force for friction |F_rep| - F_CL. Reports sigma_0 = F_CL / (6 pi R^2).");
    s.real("force", dim::force, "critical load F_CL").mandatory().at_least(0);
    return s;
  }();
  return s;
}

const Schema& Coulomb::schema() {
  static const Schema s = [] {
    Schema s("Coulomb friction gate: every pair with a normal load is frictional, with normal force |F_rep|.");
    return s;
  }();
  return s;
}

void CriticalLoadGate::evaluate(std::span<const double> normal_force, std::span<std::uint8_t> frictional,
                                std::span<double> friction_normal_force) const {
  for (std::size_t k = 0; k < normal_force.size(); ++k) {
    const bool on = normal_force[k] > 0.0 && normal_force[k] >= critical_load;
    frictional[k] = on;
    friction_normal_force[k] = on ? normal_force[k] - critical_load : 0.0;
  }
}

std::string CriticalLoadGate::describe() const {
  std::ostringstream s;
  s << (critical_load > 0 ? "critical load F_CL = " : "Coulomb (no threshold)");
  if (critical_load > 0) s << critical_load;
  return s.str();
}

void CriticalLoad::configure(const ConfigNode& own, Simulation& sim) {
  const double f_cl = own.real("force");
  const double R = sim.bodies().mean_equivalent_radius();
  const double sigma_0 = f_cl / (6.0 * std::numbers::pi * R * R);
  const Units& u = sim.units();
  sim.units().report("sigma_0", u.to_si(sigma_0, dim::stress), std::nullopt,
                     "onset stress F_CL / (6 pi R^2), in " + u.label(dim::stress));
  sim.pair_slots().gate.fill(std::make_unique<CriticalLoadGate>(f_cl), std::string(name()));
}

void Coulomb::configure(const ConfigNode&, Simulation& sim) {
  sim.pair_slots().gate.fill(std::make_unique<CriticalLoadGate>(0.0), std::string(name()));
}

}  // namespace oobleck
