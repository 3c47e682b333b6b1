#include "modules/compression/Compression.hpp"

#include <cmath>
#include <sstream>

#include "framework/core/ConfigNode.hpp"
#include "framework/core/Registry.hpp"
#include "framework/sim/Simulation.hpp"

namespace oobleck {

OOBLECK_REGISTER_MODULE("compression", Compression);

const Schema& Compression::schema() {
  static const Schema s = [] {
    Schema s(
        "Isotropic compression at a set pressure: every body grows at rate (1 - P / target_pressure) while the "
        "contact pressure P is below its target, so the packing settles jammed at that pressure. For jamming studies "
        "of dry packings.");
    s.real("rate", dim::rate, "relative growth rate of the bodies' size at zero pressure, d ln a / dt")
        .mandatory()
        .above(0);
    s.real("target_pressure", dim::stress, "normal-contact pressure the packing is compressed to").mandatory().above(0);
    s.real("target_volume_fraction", dim::none, "stop growing at this volume fraction at the latest")
        .fallback("0.74")
        .above(0)
        .at_most(0.74);
    return s;
  }();
  return s;
}

namespace {
constexpr Phase kPhases[] = {Phase::constraints, Phase::observe};

double volume_fraction(const Simulation& sim) {
  double v = 0.0;
  for (double x : sim.bodies().volume) v += x;
  return v / sim.domain().volume();
}

/// -(1/(3V)) sum branch . F_normal over the pairs (positive when repulsive).
double contact_pressure(const Simulation& sim) {
  const contacts::ContactStore& store = sim.contact_store();
  double virial = 0.0;
  for (std::size_t p = 0; p < store.size(); ++p) virial += store.branch[p].dot(store.force_normal[p]);
  return -virial / (3.0 * sim.domain().volume());
}
}  // namespace

std::span<const Phase> Compression::phases() const { return kPhases; }

void Compression::configure(const ConfigNode& own, Simulation& sim) {
  if (sim.bodies().empty()) own.fail("", "grows bodies, but the scenario has none (add shape_clumps).");
  if (sim.has_lattice())
    own.fail("", "grows the bodies of a dry packing; with a lattice fluid the solid coverage would not follow.");
  rate_ = own.real("rate");
  target_pressure_ = own.real("target_pressure");
  target_fraction_ = own.real("target_volume_fraction");
  if (volume_fraction(sim) >= target_fraction_)
    own.fail("target_volume_fraction",
             "= " + std::to_string(target_fraction_) +
                 " is already reached by the packing (phi = " + std::to_string(volume_fraction(sim)) + ").");
}

void Compression::run(Phase phase, Simulation& sim) {
  const double P = contact_pressure(sim), phi = volume_fraction(sim);
  if (phase == Phase::observe) {  // the state the run ends in, for summary.json
    if (sim.clock().step == sim.clock().total_steps) {
      sim.set_result("compression.volume_fraction", phi);
      sim.set_result("compression.pressure", P, dim::stress);
    }
    return;
  }
  const double drive = std::max(0.0, 1.0 - P / target_pressure_);
  if (drive == 0.0 || phi >= target_fraction_) return;
  const double factor = std::min(1.0 + rate_ * drive * sim.clock().substep_length(), std::cbrt(target_fraction_ / phi));
  bodies::Bodies& b = sim.bodies();
  for (std::size_t i = 0; i < b.size(); ++i) b.scale(static_cast<int>(i), factor);
}

std::string Compression::describe(Phase phase) const {
  if (phase == Phase::observe) return "final volume fraction and contact pressure";
  std::ostringstream s;
  s << "grow bodies at " << rate_ << " (1 - P / " << target_pressure_ << ") /dt, up to phi = " << target_fraction_;
  return s.str();
}

}  // namespace oobleck
