#include "framework/sim/ShearControl.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "framework/core/ConfigNode.hpp"
#include "framework/core/Error.hpp"
#include "framework/core/Schema.hpp"
#include "framework/core/StateArchive.hpp"
#include "framework/fluid/Fields.hpp"
#include "framework/sim/Simulation.hpp"
#include "framework/sim/SuspensionStress.hpp"

namespace oobleck {

const Schema& ShearControl::schema() {
  static const Schema s = [] {
    Schema s("How the shear rate follows domain.shear_stress (framework/sim/ShearControl.hpp); used only with it.");
    s.real("gain", dim::none,
           "change of ln(rate) per relaxation time and unit of the relative error 1 - measured / target stress")
        .fallback("0.25")
        .above(0)
        .at_most(4);
    s.real("relaxation", dim::none,
           "the control's time scale, over which it averages the measured stress, as a strain at the starting rate")
        .fallback("0.02")
        .above(0);
    s.integer("every",
              "fluid steps between updates of the rate, each of which measures the stress (a pass over the lattice). "
              "Default: ten updates per relaxation strain at the starting rate")
        .at_least(1);
    return s;
  }();
  return s;
}

namespace {
constexpr Phase kPhases[] = {Phase::observe};
/// The particle Reynolds number the control keeps below: past it the flow
/// round a sphere is no longer Stokes flow.
constexpr double kLargestReynolds = 1.0;
/// Bound of the control's error 1 - s / sigma* below: a stress spike past
/// eleven times the target moves the rate no further than one at eleven.
constexpr double kLargestExcess = 10.0;
/// A run whose rate falls below this share of the starting rate is taken as jammed.
constexpr double kJammedShare = 0.01;

long steps_to_go(double strain_left, double rate) {
  return strain_left <= 0.0 ? 0 : static_cast<long>(std::ceil(strain_left / std::abs(rate) - 1e-9));
}
}  // namespace

std::span<const Phase> ShearControl::phases() const { return kPhases; }

double ShearControl::largest_rate(const Simulation& sim) {
  if (!sim.has_lattice()) return std::numeric_limits<double>::infinity();
  const Domain& d = sim.domain();
  // Mach_shear = (rate L_y / 2) / c_s, refused past kMachRefusal mach_limit as an imposed rate is; Re_p = rate a^2 / nu
  double rate = Units::kMachRefusal * sim.units().mach_limit() * std::sqrt(fluid::kCs2) / (0.5 * d.cells()[1]);
  if (!sim.bodies().empty()) {
    const double a = sim.bodies().mean_equivalent_radius();
    rate = std::min(rate, kLargestReynolds * sim.units().viscosity_lattice() / (a * a));
  }
  return rate;
}

void ShearControl::configure(const ConfigNode& own, Simulation& sim, std::optional<double> strain) {
  const Domain& d = sim.domain();
  target_ = *d.imposed_stress();
  gain_ = own.real("gain");
  relaxation_ = own.real("relaxation");
  const double start = d.shear_rate();
  starting_rate_ = std::abs(start);
  every_ = own.has("every") ? own.integer("every")
                            : std::max(1L, static_cast<long>(0.1 * relaxation_ / starting_rate_));
  strain_ = strain;
  largest_rate_ = largest_rate(sim);
  if (start > largest_rate_) {
    const Units& u = sim.units();
    std::ostringstream m;
    m << "domain.shear_stress = " << u.to_si(target_, dim::stress) << " " << u.label(dim::stress)
      << " starts at a shear rate of " << u.to_si(start, dim::rate) << " " << u.label(dim::rate)
      << " (domain.shear_rate, or the stress over the fluid's viscosity), past the " << u.to_si(largest_rate_, dim::rate)
      << " " << u.label(dim::rate)
      << " that the lattice carries (Mach_shear within " << Units::kMachRefusal
      << " units.mach_limit, Re_p <= " << kLargestReynolds << "). The largest admissible stress at that "
         "start is "
      << u.to_si(target_ * largest_rate_ / start, dim::stress) << " " << u.label(dim::stress)
      << "; or give domain.shear_rate, the rate expected at this stress, if it is lower.";
    throw InputError(m.str());
  }
  longest_run_ = static_cast<long>(std::ceil(static_cast<double>(sim.clock().total_steps) / kJammedShare));
}

void ShearControl::run(Phase, Simulation& sim) {
  Clock& clock = sim.clock();
  Domain& d = sim.domain();
  const double t = clock.time();
  if (clock.step % every_ == 0 || clock.step == clock.total_steps) {
    const fluid::FluidTotals totals = sim.has_lattice() ? fluid::fluid_totals(sim.lattice()) : fluid::FluidTotals{};
    const double sigma = suspension_stress(sim, totals.viscous_stress).total()(0, 1);
    const double w = std::min(1.0, starting_rate_ * (t - last_update_time_) / relaxation_);
    filtered_ = measured_ ? filtered_ + w * (sigma - filtered_) : sigma;
    measured_ = true;
    const double error = std::clamp(1.0 - filtered_ / target_, -kLargestExcess, 1.0);
    d.set_shear_rate(std::min(largest_rate_, d.shear_rate() * std::exp(gain_ * w * error)), t);
    last_update_time_ = t;
  }
  if (!strain_) return;
  clock.total_steps = clock.step + steps_to_go(*strain_ - d.strain(t), d.shear_rate());
  if (clock.total_steps > longest_run_) {
    std::ostringstream m;
    m << "step " << clock.step << ": at the imposed shear stress the rate has fallen to " << d.shear_rate()
      << " /dt (lattice) at strain " << d.strain(t) << ", so that run.strain = " << *strain_ << " needs "
      << clock.total_steps << " fluid steps, " << 1.0 / kJammedShare
      << " times the estimate from the starting rate: the suspension has jammed at this stress. Lower "
         "domain.shear_stress or the volume fraction, or give the run in steps or time.";
    throw RunError(m.str());
  }
}

void ShearControl::archive(StateArchive& a) {
  a.value("filtered_stress", filtered_);
  a.value("measured", measured_);
  a.value("last_update_time", last_update_time_);
}

std::string ShearControl::describe(Phase) const {
  std::ostringstream s;
  s << "shear rate follows sigma_xy = " << target_ << " (lattice): gain " << gain_ << ", relaxation " << relaxation_
    << " strain, every " << every_ << " steps, rate <= " << largest_rate_ << " /dt";
  return s.str();
}

}  // namespace oobleck
