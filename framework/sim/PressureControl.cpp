#include "framework/sim/PressureControl.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "framework/core/ConfigNode.hpp"
#include "framework/core/Schema.hpp"
#include "framework/core/StateArchive.hpp"
#include "framework/sim/Simulation.hpp"
#include "framework/sim/SuspensionStress.hpp"

namespace oobleck {

const Schema& PressureControl::schema() {
  static const Schema s = [] {
    Schema s(
        "How the box's height follows domain.pressure (framework/sim/PressureControl.hpp); used only with it.");
    s.real("gain", dim::none,
           "change of ln(L_y) per relaxation strain and unit of the relative error measured / target pressure - 1")
        .fallback("0.05")
        .above(0)
        .at_most(1);
    s.real("relaxation", dim::none, "the strain over which the control averages the measured pressure")
        .fallback("0.2")
        .above(0);
    return s;
  }();
  return s;
}

namespace {
constexpr Phase kPhases[] = {Phase::constraints, Phase::observe};
}  // namespace

std::span<const Phase> PressureControl::phases() const { return kPhases; }

void PressureControl::configure(const ConfigNode& own, Simulation& sim) {
  target_ = *sim.domain().imposed_pressure();
  gain_ = own.real("gain");
  relaxation_ = own.real("relaxation");
  last_strain_ = sim.domain().strain(sim.clock().time());
}

void PressureControl::run(Phase phase, Simulation& sim) {
  Domain& d = sim.domain();
  const Clock& clock = sim.clock();
  if (phase == Phase::constraints) {  // the box follows its dilation over the sub-step just run
    d.set_height(d.length().y() * std::exp(d.dilation_rate() * clock.substep_length()), clock.end_of_substep_time());
    return;
  }
  const double strain = d.strain(clock.time());
  const double w = std::min(1.0, (strain - last_strain_) / relaxation_);
  last_strain_ = strain;
  const double P = suspension_stress(sim, Eigen::Matrix3d::Zero()).pressure();
  filtered_ = measured_ ? filtered_ + w * (P - filtered_) : P;
  measured_ = true;
  d.set_dilation_rate(gain_ / relaxation_ * std::abs(d.shear_rate()) *
                      std::clamp(filtered_ / target_ - 1.0, -1.0, 1.0));
}

void PressureControl::archive(StateArchive& a) {
  a.value("filtered_pressure", filtered_);
  a.value("measured", measured_);
  a.value("last_strain", last_strain_);
}

std::string PressureControl::describe(Phase phase) const {
  if (phase == Phase::constraints) return "box height follows its dilation rate";
  std::ostringstream s;
  s << "dilation rate follows P = " << target_ << " (lattice): gain " << gain_ << ", relaxation " << relaxation_
    << " strain; the box dilates with the imposed flow";
  return s.str();
}

}  // namespace oobleck
