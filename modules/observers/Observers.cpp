#include "modules/observers/Observers.hpp"

#include <cmath>
#include <numeric>

#include "framework/core/ConfigNode.hpp"
#include "framework/core/Memory.hpp"
#include "framework/core/Registry.hpp"
#include "framework/sim/Simulation.hpp"

namespace oobleck {

OOBLECK_REGISTER_MODULE("observers", Observers);

const Schema& Observers::schema() {
  static const Schema s = [] {
    Schema s("Records the run's observables into /timeseries every `every` fluid steps (and at t = 0).");
    s.integer("every", "fluid steps between observations").fallback("10").at_least(1);
    s.real("discard_strain", dim::none,
           "start-up strain left out of the steady-state averages in summary.json (sheared scenes)")
        .fallback("1")
        .at_least(0);
    s.real("discard_fraction", dim::none,
           "share of the run left out of the steady-state averages (scenes without shear)")
        .fallback("0.5")
        .at_least(0)
        .below(1);
    s.boolean("drag_coefficient",
              "record K = F / (6 pi eta a U) of the one body against the mean flow, and put it in summary.json "
              "(validation of drag in periodic arrays)")
        .fallback("false");
    s.boolean("pair_resistance",
              "record the gap and the normal force over Stokes drag of two bodies driven against each other, and put "
              "them in summary.json (validation of lubrication)")
        .fallback("false");
    return s;
  }();
  return s;
}

namespace {
constexpr Phase kPhases[] = {Phase::observe};
}  // namespace

std::span<const Phase> Observers::phases() const { return kPhases; }

Observers::Observers() {
  for (auto make : {fluid_totals, body_totals, drag_probe, suspension_stress_observer, contact_network,
                    pair_resistance, shear_rate})
    parts_.push_back(make());
}

void Observers::configure(const ConfigNode& own, Simulation& sim) {
  every_ = own.integer("every");
  const Clock& clock = sim.clock();
  const double rate = std::abs(sim.domain().shear_rate());
  const long start =
      sim.domain().sheared()
          ? static_cast<long>(std::ceil(own.real("discard_strain") / rate))
          : static_cast<long>(std::ceil(own.real("discard_fraction") * static_cast<double>(clock.total_steps)));
  sim.timeseries().set_steady_start(start);
  if (sim.domain().sheared() && !sim.bodies().empty()) {  // the simulated ones (Units.hpp: Stokes rescaling)
    const bodies::Bodies& b = sim.bodies();
    const double a = b.mean_equivalent_radius(), nu = sim.units().viscosity_lattice();  // rho_f = 1
    const double density =
        std::accumulate(b.mass.begin(), b.mass.end(), 0.0) / std::accumulate(b.volume.begin(), b.volume.end(), 0.0);
    if (sim.has_lattice())
      sim.units().report("Re_p", rate * a * a / nu, 0.1, "particle Reynolds number rho_f shear_rate a^2 / eta_f");
    sim.units().report("St", density * rate * a * a / nu, 0.1, "Stokes number rho_p shear_rate a^2 / eta_f");
  }
  fluid_ = sim.has_lattice();
  if (!fluid_ && sim.bodies().empty())
    own.fail("", "has nothing to observe: the scenario has neither a fluid nor bodies.");
  active_.clear();
  const std::size_t rows = static_cast<std::size_t>(sim.clock().total_steps / every_ + 2);
  for (const auto& part : parts_)
    if (part->wanted(own, sim)) {
      part->configure(own, sim, rows);
      active_.push_back(part.get());
    }
  Timeseries& ts = sim.timeseries();
  refuse_beyond_memory(
      // the step column, and a few for the per-phase timings declared after the modules
      static_cast<double>(rows) * sizeof(double) * static_cast<double>(ts.columns().size() + 3),
      "the time series of " + std::to_string(rows) + " rows (modules.observers.every = " + std::to_string(every_) + ")",
      "raise modules.observers.every.");
  ts.reserve(rows);
}

void Observers::run(Phase, Simulation& sim) {
  const long step = sim.clock().step;
  if (step % every_ != 0 && step != sim.clock().total_steps) return;
  fluid::FluidTotals totals;
  if (fluid_) totals = fluid::fluid_totals(sim.lattice());
  const Observation now{step, fluid_ ? &totals : nullptr};
  for (Observer* part : active_) part->observe(sim, now);
}

void Observers::archive(StateArchive& a) {
  for (const auto& part : parts_) part->archive(a);
}

std::string Observers::describe(Phase) const {
  std::string s;
  for (const Observer* part : active_) {
    const std::string d = part->describe();
    if (!d.empty()) s += (s.empty() ? "" : "; ") + d;
  }
  return s + " every " + std::to_string(every_) + " steps";
}

}  // namespace oobleck
