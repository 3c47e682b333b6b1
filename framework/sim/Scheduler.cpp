#include "framework/sim/Scheduler.hpp"

#include <algorithm>
#include <chrono>
#include <set>
#include <sstream>

#include "framework/core/Error.hpp"
#include "framework/core/Timeseries.hpp"
#include "framework/sim/Simulation.hpp"

namespace oobleck {
namespace {

bool contains(const std::vector<std::string>& v, const std::string& s) {
  return std::find(v.begin(), v.end(), s) != v.end();
}

}  // namespace

Scheduler::Scheduler(std::vector<std::unique_ptr<Module>> modules) : modules_(std::move(modules)) {
  const std::size_t n = modules_.size();
  std::vector<Access> access(n);
  for (std::size_t i = 0; i < n; ++i) access[i] = modules_[i]->access();

  for (std::size_t i = 0; i < n; ++i)
    for (const auto& needed : modules_[i]->requirements().resources) {
      bool provided = false;
      for (std::size_t j = 0; j < n; ++j) provided = provided || (j != i && contains(access[j].writes, needed));
      if (!provided)
        throw InputError("module '" + std::string(modules_[i]->name()) + "' requires '" + needed +
                         "', which no other module of this scenario provides; add a module that does.");
    }

  for (std::size_t p = 0; p < kPhases; ++p) {
    std::vector<std::size_t> members;
    for (std::size_t i = 0; i < n; ++i) {
      const auto phases = modules_[i]->phases();
      if (std::find(phases.begin(), phases.end(), kAllPhases[p]) != phases.end()) members.push_back(i);
    }
    // Kahn's algorithm: edge a -> b when a writes something b reads.
    auto before = [&](std::size_t a, std::size_t b) {
      if (a == b) return false;
      for (const auto& w : access[a].writes)
        if (contains(access[b].reads, w)) return true;
      return false;
    };
    auto by_name = [&](std::size_t a, std::size_t b) { return modules_[a]->name() < modules_[b]->name(); };
    std::vector<std::size_t> remaining = members;
    while (!remaining.empty()) {
      std::vector<std::size_t> ready;
      for (std::size_t b : remaining) {
        bool blocked = false;
        for (std::size_t a : remaining) blocked = blocked || before(a, b);
        if (!blocked) ready.push_back(b);
      }
      if (ready.empty()) {
        std::string names;
        for (std::size_t i : remaining) names += (names.empty() ? "" : ", ") + std::string(modules_[i]->name());
        throw InputError("modules " + names + " depend on each other's output in phase " +
                         std::string(phase_name(kAllPhases[p])) +
                         " (each writes something another reads), so no order is right; split the state they share.");
      }
      const std::size_t next = *std::min_element(ready.begin(), ready.end(), by_name);
      pipeline_[p].push_back(next);
      remaining.erase(std::find(remaining.begin(), remaining.end(), next));
    }
    if (is_substep(kAllPhases[p]) && !pipeline_[p].empty()) has_substeps_ = true;
  }
  seconds_.assign(n, {});
  calls_.assign(n, {});
}

void Scheduler::run_phase(Phase phase, Simulation& sim) {
  const auto p = static_cast<std::size_t>(phase);
  for (std::size_t i : pipeline_[p]) {
    const auto start = std::chrono::steady_clock::now();
    modules_[i]->run(phase, sim);
    seconds_[i][p] += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    ++calls_[i][p];
  }
}

void Scheduler::step(Simulation& sim) {
  for (Phase p : {Phase::couple_prepare, Phase::fluid_collide, Phase::fluid_stream, Phase::couple_forces})
    run_phase(p, sim);
  if (has_substeps_) {
    Clock& clock = sim.clock();
    clock.substep = 0;
    clock.substep_start = 0.0;
    for (;;) {
      const double remaining = 1.0 - clock.substep_start;
      clock.substep_dt = remaining / std::max(1, clock.planned_substeps - clock.substep);
      run_phase(Phase::neighbours, sim);  // may shorten substep_dt
      if (clock.substep_dt >= remaining * (1.0 - 1e-12)) clock.substep_dt = remaining;
      run_phase(Phase::pair_forces, sim);  // may shorten it further (a rejected implicit step)
      const bool last = clock.substep_dt >= remaining * (1.0 - 1e-12);
      for (Phase p : {Phase::integrate, Phase::constraints}) run_phase(p, sim);
      ++clock.substep;
      if (last) break;
      clock.substep_start += clock.substep_dt;
    }
    clock.substeps = clock.substep;
    clock.substep = 0;
    clock.substep_start = 0.0;
  }
  ++sim.clock().step;
  run_phase(Phase::observe, sim);
  record_timings(sim);
  run_phase(Phase::checkpoint, sim);
}

void Scheduler::declare_timings(Timeseries& series) {
  timing_columns_.clear();
  for (std::size_t p = 0; p < kPhases; ++p)
    for (std::size_t i : pipeline_[p]) {
      const std::string where = std::string(phase_name(kAllPhases[p])) + "." + std::string(modules_[i]->name());
      const int column = series.declare("wall_time." + where, dim::none,
                                        "wall seconds per fluid step in " + where + " since the previous row");
      timing_columns_.push_back({i, p, column, seconds_[i][p]});
    }
  timed_since_ = series.empty() ? 0 : series.steps().back();
}

void Scheduler::record_timings(Simulation& sim) {
  Timeseries& series = sim.timeseries();
  const long step = sim.clock().step;
  if (timing_columns_.empty() || series.empty() || series.steps().back() != step) return;
  const double steps = static_cast<double>(std::max(1L, step - timed_since_));
  for (auto& t : timing_columns_) {
    const double now = seconds_[t.module][t.phase];
    series.record(t.column, step, (now - t.seconds_before) / steps);
    t.seconds_before = now;
  }
  timed_since_ = step;
}

std::string Scheduler::describe() const {
  std::ostringstream s;
  for (std::size_t p = 0; p < kPhases; ++p) {
    if (pipeline_[p].empty()) continue;
    const Phase phase = kAllPhases[p];
    for (std::size_t i : pipeline_[p]) {
      s << "  " << (is_substep(phase) ? "  [sub-step] " : "") << phase_name(phase) << ": " << modules_[i]->name();
      const std::string what = modules_[i]->describe(phase);
      if (!what.empty()) s << " - " << what;
      s << "\n";
    }
  }
  if (!has_substeps_) s << "  (no module runs in the sub-step loop)\n";
  return s.str();
}

std::vector<Scheduler::Timing> Scheduler::timings() const {
  std::vector<Timing> out;
  for (std::size_t p = 0; p < kPhases; ++p)
    for (std::size_t i : pipeline_[p])
      out.push_back({kAllPhases[p], std::string(modules_[i]->name()), seconds_[i][p], calls_[i][p]});
  return out;
}

}  // namespace oobleck
