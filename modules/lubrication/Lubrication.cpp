#include "modules/lubrication/Lubrication.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "framework/core/ConfigNode.hpp"
#include "framework/core/Registry.hpp"
#include "framework/sim/Simulation.hpp"

namespace oobleck {

OOBLECK_REGISTER_MODULE("lubrication", Lubrication);

const Schema& Lubrication::schema() {
  static const Schema s = [] {
    Schema s(
        "Lubrication below the lattice's reach: the squeeze, shear and rotation terms of Jeffrey & Onishi (1984) "
        "for unequal spheres, less their values at the cutoff so the force is continuous there.");
    s.boolean("squeeze", "normal (squeeze) term, 1/h and ln h").fallback("true");
    s.boolean("shear", "tangential translation term and its coupling to rotation, ln h").fallback("true");
    s.boolean("rotation", "rotation (pump) torque term, ln h").fallback("true");
    s.real("cutoff", dim::length, "gap below which the terms act (default one lattice spacing)").above(0);
    s.real("squeeze_cutoff", dim::length, "cutoff of the squeeze term (default: cutoff)").above(0);
    s.real("shear_cutoff", dim::length, "cutoff of the shear term (default: cutoff)").above(0);
    s.real("rotation_cutoff", dim::length, "cutoff of the rotation term (default: cutoff)").above(0);
    s.choice("subtraction", {"linear", "constant"},
             "what is taken off the singular terms as resolved by the lattice: their value at the cutoff "
             "(constant, Nguyen & Ladd 2002) or value and slope (linear)")
        .fallback("linear");
    s.choice("integration", {"explicit", "implicit"},
             "explicit: resistance on the sub-step's starting velocities (sub-steps resolve m / R); implicit: each "
             "pair's relative velocity damped by backward Euler, R / (1 + R dt / m)")
        .fallback("implicit");
    s.real("smallest_gap_relative", dim::none, "gap regularisation h_min over the mean equivalent radius")
        .fallback("1e-4")
        .above(0);
    return s;
  }();
  return s;
}

void Lubrication::configure(const ConfigNode& own, Simulation& sim) {
  if (sim.bodies().empty()) own.fail("", "acts between bodies, but the scenario has none (add shape_clumps).");
  const double cutoff = own.has("cutoff") ? own.real("cutoff") : 1.0;
  auto term = [&](const char* on, const char* key) {
    if (!own.boolean(on)) return 0.0;
    return own.has(key) ? own.real(key) : cutoff;
  };
  const double eta = sim.units().viscosity_lattice();  // fluid density 1 in lattice units
  const JeffreyOnishi law{eta,
                          term("squeeze", "squeeze_cutoff"),
                          term("shear", "shear_cutoff"),
                          term("rotation", "rotation_cutoff"),
                          own.real("smallest_gap_relative") * sim.bodies().mean_equivalent_radius(),
                          own.text("subtraction") == "linear"};
  if (law.squeeze_cutoff == 0 && law.shear_cutoff == 0 && law.rotation_cutoff == 0)
    own.fail("squeeze", "and shear and rotation are all off: remove the lubrication module instead.");
  sim.pair_slots().lubrication.fill(std::make_unique<LubricationLaw>(law, own.text("integration") == "implicit"),
                                    std::string(name()));
}

double LubricationLaw::range() const {
  return std::max({law_.squeeze_cutoff, law_.shear_cutoff, law_.rotation_cutoff});
}

double LubricationLaw::stable_interval(const contacts::PairState& p) const {
  if (implicit_) return std::numeric_limits<double>::infinity();
  const auto [squeeze, shear] = law_.resistance(p);
  return 2.0 * p.reduced_mass / std::max(squeeze, shear);
}

contacts::PairResponse LubricationLaw::response(const contacts::PairState& p) const {
  const auto [squeeze, shear] = law_.resistance(p);
  // The shear resistance acting at the contact point already resists the
  // angular velocities through the arms l_i, l_j (the rank-one block
  // shear [l_i^2, l_i l_j; l_i l_j, l_j^2]); the rotation block is what the
  // rotation term adds to it, kept positive semi-definite. For equal spheres
  // the response is then the law's own Jacobian to O(h / a).
  auto [ii, ij, jj] = law_.rotation_resistance(p);
  const double li = p.arm_i(), lj = p.arm_j();
  ii -= shear * li * li, ij -= shear * li * lj, jj -= shear * lj * lj;
  const double mean = 0.5 * (ii + jj), half = std::hypot(0.5 * (ii - jj), ij);
  if (mean - half < 0.0) {  // drop the negative eigenvalue
    const double top = std::max(0.0, mean + half);
    if (half == 0.0) return {squeeze, shear, top, 0.0, top};
    const double c = (0.5 * (ii - jj)) / half, s = ij / half;  // cos, sin of twice the eigenvector's angle
    ii = top * 0.5 * (1.0 + c), jj = top * 0.5 * (1.0 - c), ij = top * 0.5 * s;
  }
  return {squeeze, shear, ii, ij, jj};
}

void LubricationLaw::evaluate(std::span<const contacts::PairState> pairs, double dt,
                              std::span<contacts::PairLoad> loads) const {
  for (std::size_t k = 0; k < pairs.size(); ++k) loads[k] = law_(pairs[k], implicit_ ? dt : 0.0);
}

std::string LubricationLaw::describe() const {
  std::ostringstream s;
  s << "Jeffrey-Onishi, cutoffs squeeze " << law_.squeeze_cutoff << ", shear " << law_.shear_cutoff << ", rotation "
    << law_.rotation_cutoff << " dx, " << (law_.linear_subtraction ? "linear" : "constant") << " subtraction, h_min "
    << law_.smallest_gap << " dx, " << (implicit_ ? "implicit" : "explicit");
  return s.str();
}

}  // namespace oobleck
