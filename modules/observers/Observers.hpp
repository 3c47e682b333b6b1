#pragma once
// observers: what a run records every `every` fluid steps (and at t = 0),
// one part per concern (Observer.hpp): the fluid's totals, the bodies',
// the suspension's stress and rheology, the contact network, and two
// validation probes (drag_coefficient, pair_resistance). Each part declares
// its columns with their units and the paper's short names; this module
// sets the steady-state window and reports Re_p and St.
#include <memory>
#include <vector>

#include "framework/core/Module.hpp"
#include "modules/observers/Observer.hpp"

namespace oobleck {

class Observers final : public Module {
 public:
  static const Schema& schema();
  Observers();

  void configure(const ConfigNode& own, Simulation& sim) override;
  std::span<const Phase> phases() const override;
  void run(Phase phase, Simulation& sim) override;
  Access access() const override {
    return {{"lattice.populations", "bodies.pose", "bodies.fluid_load", "bodies.contact_load", "contacts.normal_law",
             "contacts.lubrication_law", "contacts.statistics"},
            {"timeseries", "contacts.statistics"}};  // it restarts the per-row counters of the pair pipeline
  }
  Requirements requirements() const override { return fluid_ ? Requirements{{"lattice.populations"}} : Requirements{}; }
  std::string describe(Phase phase) const override;
  void archive(StateArchive& archive) override;

 private:
  long every_ = 10;
  bool fluid_ = false;
  std::vector<std::unique_ptr<Observer>> parts_;  // all of them, in order
  std::vector<Observer*> active_;                 // those the scene has
};

}  // namespace oobleck
