#pragma once
// A module that only counts its calls, for the plugin tests: it records the
// number of observe calls so far into the time series named as the module.
#include "framework/core/ConfigNode.hpp"
#include "framework/core/Module.hpp"
#include "framework/core/Schema.hpp"
#include "framework/sim/Simulation.hpp"

namespace oobleck::test {

class ProbeModule final : public Module {
 public:
  static const Schema& schema() {
    static const Schema s = [] {
      Schema s("Test plugin module: counts its observe calls.");
      s.text("label", "free text").fallback("probe");
      return s;
    }();
    return s;
  }
  void configure(const ConfigNode&, Simulation& sim) override {
    column_ = sim.timeseries().declare(std::string(name()), dim::none, "observe calls so far");
  }
  std::span<const Phase> phases() const override {
    static constexpr Phase p[] = {Phase::observe};
    return p;
  }
  void run(Phase, Simulation& sim) override { sim.timeseries().record(column_, sim.clock().step, ++calls_); }

 private:
  int column_ = -1;
  double calls_ = 0;
};

}  // namespace oobleck::test
