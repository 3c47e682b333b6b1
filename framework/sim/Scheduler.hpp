#pragma once
// Runs the scenario's modules phase by phase (DESIGN.md sec. 2). Within a
// phase the order follows declared data flow: a module writing a resource
// runs before the modules reading it, ties broken by name; a cycle is an
// error. Every (phase, module) call is timed. The sub-step loop lives here,
// not in scenarios (STYLE.md, "The sub-cycling loop belongs to the scheduler").
#include <array>
#include <memory>
#include <string>
#include <vector>

#include "framework/core/Module.hpp"

namespace oobleck {

class Simulation;
class Timeseries;

class Scheduler {
 public:
  /// Orders the modules and checks each one's requirements against what the
  /// others write. Throws InputError naming a cycle or a missing provider.
  explicit Scheduler(std::vector<std::unique_ptr<Module>> modules);

  /// One fluid step: couple_prepare .. couple_forces, then sub-steps of
  /// neighbours .. constraints until the step is covered (clock.planned_substeps
  /// equal ones unless a neighbours-phase module shortens them); then the
  /// clock advances and observe and checkpoint run at the new time.
  void step(Simulation& sim);
  void run_phase(Phase phase, Simulation& sim);

  /// The resolved pipeline, one line per (phase, module).
  std::string describe() const;

  struct Timing {
    Phase phase;
    std::string module;
    double seconds;
    long calls;
  };
  std::vector<Timing> timings() const;
  /// Adds to `series` one column per (phase, module), "wall_time.<phase>.<module>":
  /// the wall seconds per fluid step spent there since the previous observation,
  /// recorded at every step the observers record (a row at the current step).
  void declare_timings(Timeseries& series);
  const std::vector<std::unique_ptr<Module>>& modules() const { return modules_; }

 private:
  static constexpr std::size_t kPhases = kAllPhases.size();

  std::vector<std::unique_ptr<Module>> modules_;
  std::array<std::vector<std::size_t>, kPhases> pipeline_;  // module indices per phase, in run order
  std::vector<std::array<double, kPhases>> seconds_;
  std::vector<std::array<long, kPhases>> calls_;
  struct TimingColumn {
    std::size_t module, phase;
    int column;
    double seconds_before;  // at the previous observation
  };
  std::vector<TimingColumn> timing_columns_;
  long timed_since_ = 0;  // step of the previous observation
  void record_timings(Simulation& sim);
  bool has_substeps_ = false;
};

}  // namespace oobleck
