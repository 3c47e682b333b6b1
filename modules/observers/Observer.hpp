#pragma once
// One concern of the observers module: the columns it declares in the time
// series (with their units and, where the paper has one, the short name that
// summary.json's rheology block and tools/ use) and what it records at each
// observation. A new observable is one such part: a file defining it and a
// line in Observers::configure's list. The parts, in the order they declare
// and record:
//   fluid_totals        FluidTotals.cpp        the lattice's mass, energy, momentum, shear stress
//   body_totals         BodyTotals.cpp         the bodies' energy, momentum, phi
//   drag_probe          DragProbe.cpp          validation: K of one body against the mean flow
//   suspension_stress   StressObserver.cpp     sigma_xy by part, N1, N2, P, eta_r, mu, Iv
//   contact_network     ContactNetwork.cpp     sub-steps, solver iterations, Z, f
//   pair_resistance     PairResistance.cpp     validation: gap and force of two driven bodies
//   shear_rate          ShearRate.cpp          the rate and strain under an imposed stress
#include <memory>
#include <string>

#include "framework/fluid/Fields.hpp"

namespace oobleck {

class ConfigNode;
class Simulation;
class StateArchive;

/// What every part sees at one observation.
struct Observation {
  long step = 0;
  const fluid::FluidTotals* fluid = nullptr;  // the lattice's sums, when there is a lattice
};

class Observer {
 public:
  virtual ~Observer() = default;
  /// Whether the scene has what it records (`own`: the observers block).
  virtual bool wanted(const ConfigNode& own, const Simulation& sim) const = 0;
  /// Checks its keys and declares its columns; called only when wanted.
  virtual void configure(const ConfigNode& own, Simulation& sim, std::size_t rows) = 0;
  virtual void observe(Simulation& sim, const Observation& now) = 0;
  /// Its state across a restart (called whether it is wanted or not, so
  /// every checkpoint holds the same records).
  virtual void archive(StateArchive&) {}
  /// What it records, for the pipeline's description ("" for nothing to add).
  virtual std::string describe() const = 0;
};

std::unique_ptr<Observer> fluid_totals();
std::unique_ptr<Observer> body_totals();
std::unique_ptr<Observer> drag_probe();
std::unique_ptr<Observer> suspension_stress_observer();
std::unique_ptr<Observer> contact_network();
std::unique_ptr<Observer> pair_resistance();
std::unique_ptr<Observer> shear_rate();

}  // namespace oobleck
