// The scheduler (framework/core/Scheduler) and the registry: order within a
// phase from declared data flow, never from declaration order; cycles and
// missing providers refused; the sub-step loop; unknown module names.
#include <catch2/catch.hpp>

#include "framework/core/Error.hpp"
#include "framework/core/Registry.hpp"
#include "framework/sim/Scheduler.hpp"
#include "framework/sim/Simulation.hpp"

using namespace oobleck;

namespace {

/// A module that logs "name@phase" each time it runs.
class Recorder final : public Module {
 public:
  Recorder(std::string name, std::vector<Phase> phases, Access access, std::vector<std::string>& log,
           Requirements needs = {})
      : Module(name),
        name_(std::move(name)),
        phases_(std::move(phases)),
        access_(std::move(access)),
        needs_(std::move(needs)),
        log_(log) {}
  void configure(const ConfigNode&, Simulation&) override {}
  std::span<const Phase> phases() const override { return phases_; }
  void run(Phase p, Simulation&) override { log_.push_back(name_ + "@" + std::string(phase_name(p))); }
  Access access() const override { return access_; }
  Requirements requirements() const override { return needs_; }

 private:
  std::string name_;
  std::vector<Phase> phases_;
  Access access_;
  Requirements needs_;
  std::vector<std::string>& log_;
};

Simulation make_simulation() {
  return Simulation(Units::lattice(1.0),
                    Domain({2, 2, 2}, {"periodic", "periodic", "periodic"}, 0.0));
}

}  // namespace

TEST_CASE("within a phase, writers run before readers whatever the declaration order", "[scheduler]") {
  std::vector<std::string> log;
  for (bool reverse : {false, true}) {
    log.clear();
    std::vector<std::unique_ptr<Module>> m;
    // Names chosen so that name order is the wrong order.
    auto reader = std::make_unique<Recorder>("a_reader", std::vector{Phase::pair_forces},
                                             Access{{"bodies.force"}, {"bodies.torque"}}, log);
    auto writer =
        std::make_unique<Recorder>("z_writer", std::vector{Phase::pair_forces}, Access{{}, {"bodies.force"}}, log);
    if (reverse) {
      m.push_back(std::move(writer));
      m.push_back(std::move(reader));
    } else {
      m.push_back(std::move(reader));
      m.push_back(std::move(writer));
    }
    Scheduler s(std::move(m));
    Simulation sim = make_simulation();
    s.run_phase(Phase::pair_forces, sim);
    CHECK(log == std::vector<std::string>{"z_writer@pair_forces", "a_reader@pair_forces"});
  }
}

TEST_CASE("independent modules run in name order", "[scheduler]") {
  std::vector<std::string> log;
  std::vector<std::unique_ptr<Module>> m;
  m.push_back(std::make_unique<Recorder>("beta", std::vector{Phase::observe}, Access{}, log));
  m.push_back(std::make_unique<Recorder>("alpha", std::vector{Phase::observe}, Access{}, log));
  Scheduler s(std::move(m));
  Simulation sim = make_simulation();
  s.run_phase(Phase::observe, sim);
  CHECK(log == std::vector<std::string>{"alpha@observe", "beta@observe"});
}

TEST_CASE("a cycle of reads and writes within a phase is refused", "[scheduler]") {
  std::vector<std::string> log;
  std::vector<std::unique_ptr<Module>> m;
  m.push_back(std::make_unique<Recorder>("one", std::vector{Phase::integrate}, Access{{"x"}, {"y"}}, log));
  m.push_back(std::make_unique<Recorder>("two", std::vector{Phase::integrate}, Access{{"y"}, {"x"}}, log));
  CHECK_THROWS_WITH(Scheduler(std::move(m)), Catch::Contains("one, two") && Catch::Contains("phase integrate"));
}

TEST_CASE("a requirement nobody provides is refused", "[scheduler]") {
  std::vector<std::string> log;
  std::vector<std::unique_ptr<Module>> m;
  m.push_back(std::make_unique<Recorder>("friction", std::vector{Phase::pair_forces}, Access{}, log,
                                         Requirements{{"pair.normal_force_for_friction"}}));
  CHECK_THROWS_WITH(Scheduler(std::move(m)), Catch::Contains("'friction' requires 'pair.normal_force_for_friction'"));
}

TEST_CASE("a fluid step runs the phases in order and the sub-step loop n_sub times", "[scheduler]") {
  std::vector<std::string> log;
  std::vector<std::unique_ptr<Module>> m;
  m.push_back(
      std::make_unique<Recorder>("fluid", std::vector{Phase::fluid_stream, Phase::fluid_collide}, Access{}, log));
  m.push_back(std::make_unique<Recorder>("bodies", std::vector{Phase::integrate}, Access{}, log));
  m.push_back(std::make_unique<Recorder>("watch", std::vector{Phase::observe}, Access{}, log));
  Scheduler s(std::move(m));
  Simulation sim = make_simulation();
  sim.clock().planned_substeps = 3;
  s.step(sim);
  CHECK(log == std::vector<std::string>{"fluid@fluid_collide", "fluid@fluid_stream", "bodies@integrate",
                                        "bodies@integrate", "bodies@integrate", "watch@observe"});
  CHECK(sim.clock().step == 1);
  for (const auto& t : s.timings()) CHECK(t.calls == (t.module == "bodies" ? 3 : 1));
  const std::string pipeline = s.describe();
  CHECK(pipeline.find("fluid_collide: fluid") < pipeline.find("fluid_stream: fluid"));
  CHECK(pipeline.find("[sub-step] integrate: bodies") != std::string::npos);
}

TEST_CASE("an unknown module name lists every registered one", "[registry]") {
  CHECK_THROWS_WITH(ModuleRegistry::instance().create("fluid_lmb"),
                    Catch::Contains("unknown module 'fluid_lmb'") && Catch::Contains("did you mean 'fluid_lbm'") &&
                        Catch::Contains("fluid_lbm") && Catch::Contains("observers"));
}

TEST_CASE("built-in modules are registered by name with their schemas", "[registry]") {
  for (const char* name : {"fluid_lbm", "observers"}) {
    const ModuleEntry* e = ModuleRegistry::instance().find(name);
    REQUIRE(e);
    CHECK(e->origin == "built-in");
    CHECK(e->schema != nullptr);
    CHECK(ModuleRegistry::instance().create(name)->name() == name);
  }
}
