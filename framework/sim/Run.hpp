#pragma once
// A scenario assembled and ready to step: plugins loaded, every block
// validated, units and box built, the named modules created and configured,
// the pipeline resolved. All input errors are raised by the constructor,
// before any step runs.
#include <yaml-cpp/yaml.h>

#include <chrono>
#include <csignal>
#include <filesystem>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "framework/core/Scenario.hpp"
#include "framework/sim/Scheduler.hpp"
#include "framework/sim/Simulation.hpp"

namespace oobleck {

class Run {
 public:
  /// Top-level keys of a scenario (the `modules` map is checked against the registry).
  static const Schema& schema();

  /// Throws InputError for anything wrong with the scenario.
  explicit Run(const Scenario& scenario);

  /// Checks every block of a scenario against its schema (keys, types, units,
  /// ranges, module names) without building the run: how `oobleck check` and
  /// `oobleck run` check the variants they do not model. Throws InputError.
  static void check_blocks(const Scenario& scenario);

  Simulation& simulation() { return *sim_; }
  const Simulation& simulation() const { return *sim_; }
  Scheduler& scheduler() { return *scheduler_; }
  const Scheduler& scheduler() const { return *scheduler_; }

  const std::string& name() const { return name_; }
  /// The scenario's variant this run models, "" for none (Scenario.hpp).
  const std::string& variant() const { return variant_; }
  /// The scenario with every default filled in, as YAML text.
  std::string resolved_config() const;
  const std::vector<std::string>& plugin_log() const { return plugin_log_; }
  /// `output.directory`, resolved against the working directory.
  const std::filesystem::path& output_directory() const { return output_directory_; }
  void set_output_directory(std::filesystem::path dir) { output_directory_ = std::move(dir); }
  bool write_fields() const { return write_fields_; }

  /// Units, box and pipeline, as printed by `oobleck check` and at the start of a run.
  std::string describe() const;

  /// Writes a checkpoint of the whole state, atomically (StateArchive.hpp).
  void save_checkpoint(const std::filesystem::path& path);
  /// Continues from a checkpoint of this scenario: the state after its step.
  /// Throws InputError if it was written by another scenario or box.
  void restore_checkpoint(const std::filesystem::path& path);

  /// Advances one fluid step.
  void step() { scheduler_->step(*sim_); }
  bool finished() const { return sim_->clock().step >= sim_->clock().total_steps; }
  /// Steps to the end, calling `progress` at most every `progress_interval_s`
  /// seconds of wall time and, once enable_checkpoints() was called, writing
  /// checkpoint() every checkpoint_every() steps. Stops early, after a whole step, once `*stop` is set (a signal).
  /// Returns the wall time spent stepping.
  double execute(const std::function<void(const Run&, double elapsed_s)>& progress = {},
                 const volatile std::sig_atomic_t* stop = nullptr);
  /// `<output directory>/<name>.checkpoint`, and the steps between its writes (0: none on the way).
  std::filesystem::path checkpoint() const { return output_directory_ / (name_ + ".checkpoint"); }
  long checkpoint_every() const { return checkpoint_every_; }
  /// For runs with an output directory (the command line), not for tests.
  void enable_checkpoints() { checkpoints_ = true; }
  /// Wall time spent stepping, over every execute() and, through the
  /// checkpoints, over the runs this one continues.
  double wall_seconds() const;
  double progress_interval_s() const { return progress_interval_s_; }

 private:
  /// Bodies and, where asked, the fluid subsample at the current step.
  void record_snapshot();
  /// execute()'s loop: steps, snapshots, checkpoints and progress lines.
  void steps(const std::function<void(const Run&, double)>& progress, const volatile std::sig_atomic_t* stop,
             std::chrono::steady_clock::time_point start);

  std::unique_ptr<Simulation> sim_;
  std::unique_ptr<Scheduler> scheduler_;
  YAML::Node resolved_;
  std::string name_;
  std::string variant_;
  std::vector<std::string> plugin_log_;
  std::filesystem::path output_directory_;
  bool write_fields_ = true;
  double progress_interval_s_ = 5.0;
  long checkpoint_every_ = 0, snapshot_every_ = 0;
  bool checkpoints_ = false;
  double wall_seconds_ = 0.0;  // of the finished execute() calls and the restored checkpoint
  bool stepping_ = false;      // in execute(), since stepping_since_
  std::chrono::steady_clock::time_point stepping_since_;
};

}  // namespace oobleck
