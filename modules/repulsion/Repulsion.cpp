#include "modules/repulsion/Repulsion.hpp"

#include <cmath>
#include <limits>
#include <sstream>

#include "framework/core/ConfigNode.hpp"
#include "framework/core/Registry.hpp"
#include "framework/sim/Simulation.hpp"

namespace oobleck {

OOBLECK_REGISTER_MODULE("repulsion", Repulsion);

const Schema& Repulsion::schema() {
  static const Schema s = [] {
    Schema s(
        "Contact repulsion layer F = -c0 (d - d_c)^2 / (d d_c^2) e_h for gap d <= d_c (the paper's eq. 1): the normal "
        "contact force, and the normal load the friction gate reads.");
    s.real("c0", dim::energy, "repulsion coefficient c0, a force times a length (F_rep ~ c0 / d)").mandatory().above(0);
    s.real("thickness_relative", dim::none, "layer thickness d_c over the mean equivalent radius R")
        .fallback("0.001")
        .above(0);
    s.real("thickness", dim::length, "layer thickness d_c as a length (overrides thickness_relative)").above(0);
    s.real("smallest_gap_relative", dim::none,
           "gap, over d_c, at which an overlapping pair (gap <= 0) is evaluated, keeping its force finite")
        .fallback("0.01")
        .above(0)
        .at_most(1);
    return s;
  }();
  return s;
}

void Repulsion::configure(const ConfigNode& own, Simulation& sim) {
  if (sim.bodies().empty()) own.fail("", "acts between bodies, but the scenario has none (add shape_clumps).");
  const double R = sim.bodies().mean_equivalent_radius();
  const double thickness = own.has("thickness") ? own.real("thickness") : own.real("thickness_relative") * R;
  const ContactRepulsion law{own.real("c0"), thickness, own.real("smallest_gap_relative") * thickness};
  sim.units().report("repulsion_thickness_lattice", thickness, std::nullopt, "contact layer d_c in lattice spacings");
  sim.pair_slots().normal.fill(std::make_unique<RepulsionLaw>(law), std::string(name()));
}

double RepulsionLaw::stable_interval(const contacts::PairState& pair) const {
  const double k = law_.stiffness(pair.gap);
  return k > 0.0 ? std::sqrt(pair.reduced_mass / k) : std::numeric_limits<double>::infinity();
}

void RepulsionLaw::evaluate(std::span<const contacts::PairState> pairs, std::span<double> normal_force,
                            std::span<contacts::PairLoad> loads) const {
  for (std::size_t k = 0; k < pairs.size(); ++k) {
    const double f = law_.magnitude(pairs[k].gap);
    normal_force[k] = f;
    loads[k].force = -f * pairs[k].normal;  // central: no torque about the centres
  }
}

std::string RepulsionLaw::describe() const {
  std::ostringstream s;
  s << "repulsion layer d_c = " << law_.thickness << " dx, c0 = " << law_.c0;
  return s.str();
}

}  // namespace oobleck
