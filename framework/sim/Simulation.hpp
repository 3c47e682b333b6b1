#pragma once
// The state of a run and nothing else (DESIGN.md sec. 2): units, box, clock,
// the fluid lattice when a module creates one, the rigid bodies, and the
// recorded observables.
// Modules keep their parameters and private caches; everything that must be
// written out, checkpointed or shared lives here.
#include <memory>

#include "framework/bodies/Bodies.hpp"
#include "framework/bodies/Snapshots.hpp"
#include "framework/contacts/ContactStore.hpp"
#include "framework/contacts/PairSlots.hpp"
#include "framework/core/Clock.hpp"
#include "framework/core/Domain.hpp"
#include "framework/core/Timeseries.hpp"
#include "framework/core/Units.hpp"
#include "framework/fluid/Lattice.hpp"
#include "framework/fluid/VelocitySamples.hpp"

namespace oobleck {

class Simulation {
 public:
  Simulation(Units units, Domain domain) : units_(std::move(units)), domain_(std::move(domain)) {}

  Units& units() { return units_; }
  const Units& units() const { return units_; }
  const Domain& domain() const { return domain_; }
  /// The box, for the shear control's changes of the rate (Domain::set_shear_rate).
  Domain& domain() { return domain_; }
  Clock& clock() { return clock_; }
  const Clock& clock() const { return clock_; }
  Timeseries& timeseries() { return timeseries_; }
  const Timeseries& timeseries() const { return timeseries_; }

  /// Rigid bodies and their spheres (empty unless a module adds bodies).
  bodies::Bodies& bodies() { return bodies_; }
  const bodies::Bodies& bodies() const { return bodies_; }
  /// The bodies at the steps output.snapshot_every picks (/snapshots in the output).
  bodies::Snapshots& snapshots() { return snapshots_; }
  const bodies::Snapshots& snapshots() const { return snapshots_; }
  /// The fluid velocity subsampled at the same steps (output.snapshot_fluid_stride).
  fluid::VelocitySamples& fluid_samples() { return fluid_samples_; }
  const fluid::VelocitySamples& fluid_samples() const { return fluid_samples_; }

  /// Named results for summary.json ("validation.drag_coefficient_K"), lattice units.
  void set_result(const std::string& name, double value, Dimension dimension = dim::none);
  /// An array result ("validation.gap_over_radius"), written as a JSON list.
  void set_result(const std::string& name, std::vector<double> values, Dimension dimension = dim::none);
  struct Result {
    std::string name;
    double value;
    Dimension dimension;
    std::vector<double> values;  // for array results
    bool array = false;
  };
  const std::vector<Result>& results() const { return results_; }

  /// The pair pipeline's slots, filled by the contact modules at configure time.
  contacts::PairSlots& pair_slots() { return pair_slots_; }
  const contacts::PairSlots& pair_slots() const { return pair_slots_; }
  /// Per-pair history and loads (DESIGN.md sec. 2, ContactStore).
  contacts::ContactStore& contact_store() { return contact_store_; }
  const contacts::ContactStore& contact_store() const { return contact_store_; }

  /// Saves or restores the state of the run: clock, lattice, bodies, contact
  /// store and time series (Run adds the modules' own state).
  void archive(StateArchive& archive);

  bool has_lattice() const { return lattice_ != nullptr; }
  fluid::Lattice& lattice();
  const fluid::Lattice& lattice() const;
  /// Allocates the lattice over the whole box; only one module may do so.
  fluid::Lattice& create_lattice(fluid::StencilTable stencil, fluid::FluidModel model, fluid::Precision precision);

 private:
  Units units_;
  Domain domain_;
  Clock clock_;
  Timeseries timeseries_;
  bodies::Bodies bodies_;
  bodies::Snapshots snapshots_;
  fluid::VelocitySamples fluid_samples_;
  contacts::PairSlots pair_slots_;
  contacts::ContactStore contact_store_;
  std::vector<Result> results_;
  std::unique_ptr<fluid::Lattice> lattice_;
};

}  // namespace oobleck
