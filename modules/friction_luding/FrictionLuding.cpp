#include "modules/friction_luding/FrictionLuding.hpp"

#include <cmath>
#include <sstream>

#include "framework/core/ConfigNode.hpp"
#include "framework/core/Registry.hpp"
#include "framework/sim/Simulation.hpp"

namespace oobleck {

OOBLECK_REGISTER_MODULE("friction_luding", FrictionLuding);

const Schema& FrictionLuding::schema() {
  static const Schema s = [] {
    Schema s(
        "Luding's tangential spring: static friction up to mu_s F_n, kinetic friction mu_k F_n beyond, the spring "
        "rescaled on sliding (Luding 2008). Needs a friction gate (critical_load or coulomb).");
    s.real("mu", dim::none, "microscopic friction coefficient mu_m: mu_s = mu_k = mu").at_least(0);
    s.real("mu_s", dim::none, "static friction coefficient (overrides mu)").at_least(0);
    s.real("mu_k", dim::none, "kinetic friction coefficient (overrides mu), at most mu_s").at_least(0);
    s.real("stiffness", dim::stiffness, "tangential spring constant k_t").mandatory().above(0);
    s.real("damping", dim::damping, "tangential dashpot gamma_t").fallback("0").at_least(0);
    return s;
  }();
  return s;
}

void FrictionLuding::configure(const ConfigNode& own, Simulation& sim) {
  if (!own.has("mu") && !(own.has("mu_s") && own.has("mu_k")))
    own.fail("mu", "is needed (or both mu_s and mu_k): the friction coefficients have no default.");
  const double mu_s = own.has("mu_s") ? own.real("mu_s") : own.real("mu");
  const double mu_k = own.has("mu_k") ? own.real("mu_k") : own.real("mu");
  if (mu_k > mu_s)
    own.fail("mu_k", "= " + std::to_string(mu_k) + " exceeds mu_s = " + std::to_string(mu_s) +
                         "; kinetic friction cannot exceed static friction.");
  const LudingSpring spring{own.real("stiffness"), own.real("damping"), mu_s, mu_k};
  sim.pair_slots().tangential.fill(std::make_unique<LudingLaw>(spring), std::string(name()));
}

double LudingLaw::stable_interval(const contacts::PairState& pair) const {
  return std::sqrt(pair.reduced_mass / spring_.stiffness);
}

void LudingLaw::evaluate(std::span<const contacts::PairState> pairs, std::span<const std::uint8_t> frictional,
                         std::span<const double> friction_normal_force, const contacts::PairHistories& history,
                         double dt, std::span<contacts::PairLoad> loads) const {
  for (std::size_t k = 0; k < pairs.size(); ++k)
    if (frictional[k])
      loads[k] = contacts::PairLoad::at_contact(pairs[k], spring_(pairs[k], friction_normal_force[k], history[k], dt));
}

contacts::TangentialResponse LudingLaw::response(const contacts::PairState& pair, double friction_normal_force,
                                                const contacts::PairHistory& history, double dt) const {
  return spring_.response(pair, friction_normal_force, history, dt);
}

std::string LudingLaw::describe() const {
  std::ostringstream s;
  s << "Luding spring k_t = " << spring_.stiffness << ", mu_s = " << spring_.mu_static
    << ", mu_k = " << spring_.mu_kinetic;
  if (spring_.damping > 0) s << ", gamma_t = " << spring_.damping;
  return s.str();
}

}  // namespace oobleck
