// Every scenario shipped under scenarios/ passes `oobleck check` and runs a
// few steps, so that no scenario rots (OpenFOAM's Alltest).
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>

#include "framework/fluid/Fields.hpp"
#include "tests/support/TestSupport.hpp"

using namespace oobleck;

namespace {
std::vector<std::filesystem::path> shipped_scenarios() {
  std::vector<std::filesystem::path> out;
  for (const auto& e : std::filesystem::recursive_directory_iterator(test::source_dir() / "scenarios"))
    if (e.is_regular_file() && e.path().extension() == ".yaml" && e.path().parent_path().filename() != "campaigns")
      out.push_back(e.path());  // campaigns are tools/sweep's files, not scenarios
  std::sort(out.begin(), out.end());
  return out;
}
}  // namespace

TEST_CASE("every shipped scenario passes oobleck check", "[regression][cli]") {
  const auto files = shipped_scenarios();
  REQUIRE(files.size() >= 5);
  for (const auto& f : files) {
    INFO(f.string());
    const auto r = test::run_oobleck("check " + f.string());
    INFO(r.output);
    CHECK(r.status == 0);
    CHECK_THAT(r.output, Catch::Contains("pipeline") && Catch::Contains("units:"));
  }
}

TEST_CASE("the paper's scenarios and the quick start ship the model variants a comparison needs", "[regression]") {
  for (const char* file : {"quickstart.yaml", "paper/base.yaml", "paper/cornstarch.yaml"}) {
    INFO(file);
    const auto variants = Scenario::from_file(test::source_dir() / "scenarios" / file).variants();
    for (const char* v : {"lattice", "stokes_drag", "coulomb"})
      CHECK(std::find(variants.begin(), variants.end(), v) != variants.end());
  }
}

TEST_CASE("every shipped scenario and each of its variants runs a few steps and stays finite", "[regression]") {
  // The variants of a scenario whose box is larger than 48^3 (the paper's
  // 96 x 64 x 96) run in a 48^3 box: what they change is the modules, and the
  // scenario as written runs at its own size.
  constexpr double kVariantBox = 48.0 * 48.0 * 48.0;
  for (const auto& f : shipped_scenarios()) {
    std::vector<std::string> variants = Scenario::from_file(f).variants();
    variants.insert(variants.begin(), "");  // the scenario as written first
    bool large = false;
    for (const auto& v : variants) {
      INFO(f.string() << (v.empty() ? "" : " --variant " + v));
      const std::vector<std::string> smaller{"domain.cells=[48, 48, 48]"};
      Run run(Scenario::from_file(f, v.empty() || !large ? std::vector<std::string>{} : smaller, v));
      if (v.empty()) large = run.simulation().domain().volume() > kVariantBox;
      for (int s = 0; s < 3; ++s) run.step();
      CHECK(run.simulation().clock().step == 3);
      if (run.simulation().has_lattice()) {
        const auto totals = fluid::fluid_totals(run.simulation().lattice());
        CHECK(std::isfinite(totals.mass));
        CHECK(std::isfinite(totals.kinetic_energy));
      }
      for (std::size_t i = 0; i < run.simulation().bodies().size(); ++i)
        CHECK(run.simulation().bodies().velocity[i].allFinite());
    }
  }
}
