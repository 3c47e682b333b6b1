#pragma once
// The unit of physics. A module is built by name from the registry,
// validates its own YAML block in configure(), runs in the phases it
// declares, and states what it reads and writes so that the scheduler, not
// the scenario's declaration order, decides the order within a phase.
#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "framework/core/Phase.hpp"

namespace oobleck {

class ConfigNode;
class Schema;
class Simulation;
class StateArchive;

/// Named pieces of state a module reads or writes ("lattice.populations",
/// "bodies.force"). A writer of a resource runs before its readers.
struct Access {
  std::vector<std::string> reads;
  std::vector<std::string> writes;
};

/// Resources some other module of the scenario must write.
struct Requirements {
  std::vector<std::string> resources;
};

class Module {
 public:
  virtual ~Module() = default;
  /// The name the module is known by: the one it was registered under
  /// (ModuleRegistry::create hands it over), so it is written once.
  std::string_view name() const { return name_; }
  /// Reads the validated block and sets up state in the Simulation.
  /// Throws InputError for combinations the schema alone cannot refuse.
  virtual void configure(const ConfigNode& own, Simulation& sim) = 0;
  virtual std::span<const Phase> phases() const = 0;
  virtual void run(Phase phase, Simulation& sim) = 0;
  virtual Access access() const { return {}; }
  virtual Requirements requirements() const { return {}; }
  /// Saves or restores (StateArchive::loading) what this module carries from
  /// one fluid step to the next outside the Simulation; most carry nothing.
  virtual void archive(StateArchive& archive) { (void)archive; }
  /// One line for the printed pipeline: what this module does in `phase`.
  virtual std::string describe(Phase phase) const {
    (void)phase;
    return {};
  }

 protected:
  Module() = default;
  /// A module built by the framework itself rather than by name (the pair pipeline).
  explicit Module(std::string name) : name_(std::move(name)) {}

 private:
  friend class ModuleRegistry;
  std::string name_;
};

}  // namespace oobleck
