#include "framework/sim/Simulation.hpp"

#include <stdexcept>

#include "framework/core/Error.hpp"
#include "framework/core/StateArchive.hpp"

namespace oobleck {

void Simulation::archive(StateArchive& a) {
  a.value("clock.step", clock_.step);
  a.value("clock.substeps", clock_.substeps);
  if (domain_.imposed_stress() || domain_.imposed_pressure()) {  // an imposed rate and box have no history
    domain_.archive(a);
    a.value("clock.total_steps", clock_.total_steps);
  }
  if (lattice_) lattice_->archive(a);
  bodies_.archive(a);
  contact_store_.archive(a, bodies_.sphere_count());
  timeseries_.archive(a);
  snapshots_.archive(a);
  fluid_samples_.archive(a);
}

fluid::Lattice& Simulation::lattice() {
  if (!lattice_) throw std::logic_error("no lattice: the scenario has no fluid module");
  return *lattice_;
}

const fluid::Lattice& Simulation::lattice() const {
  if (!lattice_) throw std::logic_error("no lattice: the scenario has no fluid module");
  return *lattice_;
}

void Simulation::set_result(const std::string& name, double value, Dimension dimension) {
  for (auto& r : results_)
    if (r.name == name) {
      r = {name, value, dimension, {}, false};
      return;
    }
  results_.push_back({name, value, dimension, {}, false});
}

void Simulation::set_result(const std::string& name, std::vector<double> values, Dimension dimension) {
  for (auto& r : results_)
    if (r.name == name) {
      r = {name, 0.0, dimension, std::move(values), true};
      return;
    }
  results_.push_back({name, 0.0, dimension, std::move(values), true});
}

fluid::Lattice& Simulation::create_lattice(fluid::StencilTable stencil, fluid::FluidModel model,
                                           fluid::Precision precision) {
  if (lattice_) throw InputError("two modules both create a fluid lattice; a scenario has at most one fluid module.");
  lattice_ = std::make_unique<fluid::Lattice>(std::move(stencil), domain_.cells(), std::move(model), precision);
  return *lattice_;
}

}  // namespace oobleck
