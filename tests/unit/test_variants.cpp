// Scenario variants: named overlays chosen by --variant (Scenario.hpp). An
// overlay merges block by block, null removes a key or module, --set comes
// after it, and every mistake in choosing or writing one is refused naming it.
#include <catch2/catch.hpp>

#include "framework/core/Error.hpp"
#include "tests/support/TestSupport.hpp"

using namespace oobleck;

namespace {
const char* kScenario = R"(name: variants_test
domain:
  cells: [8, 8, 4]
  boundary: {y: lees_edwards}
  shear_rate: 1.0e-4
run: {steps: 2}
modules:
  fluid_lbm: {magic: 0.25}
  observers: {every: 5}
variants:
  plain: {}
  slow: {run: {steps: 3}, domain: {shear_rate: 2.0e-4}, modules: {fluid_lbm: {collision: bgk}, observers: null}}
  named: {name: other_name}
  empty:
)";

std::string refusal(const std::string& yaml, const std::string& variant, const std::vector<std::string>& sets = {}) {
  try {
    Run run(Scenario::from_text(yaml, "variants.yaml", sets, ".", variant));
  } catch (const InputError& e) {
    return e.what();
  }
  return "accepted";
}
}  // namespace

TEST_CASE("a variant merges its overlay block by block, removes what it nulls, and --set applies after it",
          "[config][variants]") {
  const Scenario s = Scenario::from_text(kScenario, "variants.yaml", {"run.steps=4"}, ".", "slow");
  CHECK(s.variant() == "slow");
  CHECK(s.variants() == std::vector<std::string>{"plain", "slow", "named", "empty"});
  const YAML::Node& root = s.root();
  CHECK_FALSE(root["variants"].IsDefined());
  CHECK(root["run"]["steps"].as<int>() == 4);  // --set wins over the overlay
  CHECK(root["domain"]["shear_rate"].as<double>() == 2.0e-4);
  CHECK(root["domain"]["cells"].size() == 3);  // keys the overlay leaves alone stay
  CHECK(root["modules"]["fluid_lbm"]["collision"].as<std::string>() == "bgk");
  CHECK(root["modules"]["fluid_lbm"]["magic"].as<double>() == 0.25);
  CHECK_FALSE(root["modules"]["observers"].IsDefined());
  CHECK(s.name() == "variants_test-slow");

  Run run(s);
  CHECK(run.variant() == "slow");
  CHECK(run.simulation().clock().total_steps == 4);
  CHECK(run.scheduler().describe().find("observers") == std::string::npos);
  CHECK_THAT(run.describe(), Catch::Contains("(variant slow)"));

  CHECK(Scenario::from_text(kScenario, "variants.yaml", {}, ".", "named").name() == "other_name");
  CHECK(Scenario::from_text(kScenario, "variants.yaml", {}, ".", "empty").name() == "variants_test-empty");
  const Scenario none = Scenario::from_text(kScenario, "variants.yaml");
  CHECK(none.name() == "variants_test");
  CHECK(none.variant().empty());
  CHECK(none.root()["modules"]["observers"]["every"].as<int>() == 5);
  // An empty overlay models the scenario as written, under the variant's run name.
  Run plain(Scenario::from_text(kScenario, "variants.yaml", {}, ".", "plain"));
  std::string as_written = Run(none).resolved_config();
  as_written.replace(as_written.find("name: variants_test"), 19, "name: variants_test-plain");
  CHECK(plain.resolved_config() == as_written);
}

TEST_CASE("an unknown variant, or an overlay naming what does not exist, is refused naming it",
          "[config][variants][hostile]") {
  CHECK_THAT(refusal(kScenario, "slwo"), Catch::Contains("--variant 'slwo'") &&
                                             Catch::Contains("declares plain, slow, named, empty") &&
                                             Catch::Contains("did you mean 'slow'"));
  CHECK_THAT(refusal("domain: {cells: [4, 4, 4]}\nrun: {steps: 1}\nmodules: {fluid_lbm: {}}\n", "slow"),
             Catch::Contains("--variant 'slow'") && Catch::Contains("declares no variants"));
  const std::string base = std::string(kScenario);
  // Removing a module the scenario does not have.
  CHECK_THAT(refusal(base + "  drop: {modules: {lubrication: null}}\n", "drop"),
             Catch::Contains("variants.yaml:15") && Catch::Contains("variants.drop.modules.lubrication") &&
                 Catch::Contains("does not set"));
  // Adding a module that is not registered.
  CHECK_THAT(refusal(base + "  add: {modules: {no_such_module: {}}}\n", "add"),
             Catch::Contains("variants.yaml:15") && Catch::Contains("no_such_module"));
  // A key the module does not have, with the line of the overlay.
  CHECK_THAT(refusal(base + "  typo: {modules: {fluid_lbm: {magik: 0.2}}}\n", "typo"),
             Catch::Contains("variants.yaml:15") && Catch::Contains("modules.fluid_lbm.magik") &&
                 Catch::Contains("did you mean 'magic'"));
  // An overlay's value is checked like any other.
  CHECK_THAT(refusal(base + "  bad: {modules: {observers: {every: 0}}}\n", "bad"),
             Catch::Contains("modules.observers.every = '0'"));
  // Malformed declarations are refused even when no variant is chosen.
  CHECK_THAT(refusal(base + "  nested: {variants: {a: {}}}\n", "nested"),
             Catch::Contains("cannot declare variants"));
  CHECK_THAT(refusal(base + "  listed: [a, b]\n", ""), Catch::Contains("variants.listed must be a block"));
  CHECK_THAT(refusal(base + "  ../up: {}\n", ""), Catch::Contains("'../up' is not a plain name"));
  CHECK_THAT(refusal(std::string("variants: [a]\n") + "domain: {cells: [4, 4, 4]}\nrun: {steps: 1}\n", ""),
             Catch::Contains("variants must be a block"));
}

TEST_CASE("oobleck check and run take --variant; an unknown one exits 2", "[config][variants][cli]") {
  const auto file = test::source_dir() / "scenarios" / "quickstart.yaml";
  const auto listed = test::run_oobleck("check " + file.string());
  CHECK(listed.status == 0);
  CHECK_THAT(listed.output, Catch::Contains("variants: ") && Catch::Contains("stokes_drag"));
  const auto chosen = test::run_oobleck("check " + file.string() + " --variant stokes_drag");
  INFO(chosen.output);
  CHECK(chosen.status == 0);
  CHECK_THAT(chosen.output, Catch::Contains("(variant stokes_drag)") && Catch::Contains("coupling_stokes_drag"));
  CHECK(chosen.output.find("fluid_lbm") == std::string::npos);
  const auto unknown = test::run_oobleck("run " + file.string() + " --variant no_such_variant");
  CHECK(unknown.status == 2);
  CHECK_THAT(unknown.output, Catch::Contains("--variant 'no_such_variant'"));
  const auto twice = test::run_oobleck("check " + file.string() + " --variant coulomb --variant explicit");
  CHECK(twice.status == 2);
  CHECK_THAT(twice.output, Catch::Contains("--variant is given twice"));
}

TEST_CASE("a variant that swaps modules resolves as the hand-written scenario does", "[config][variants]") {
  const std::string common = R"(units: {tau: 1.0}
domain: {cells: [16, 16, 16]}
run: {steps: 2}
)";
  const std::string lattice = common + R"(name: swap
modules:
  fluid_lbm: {}
  shape_clumps: {radius: 2, packing: {volume_fraction: 0.2, gap: 0.1, seed: 3}}
  coupling_nt: {}
variants:
  dry: {modules: {fluid_lbm: null, coupling_nt: null, coupling_stokes_drag: {}}}
)";
  const std::string by_hand = common + R"(name: swap-dry
modules:
  shape_clumps: {radius: 2, packing: {volume_fraction: 0.2, gap: 0.1, seed: 3}}
  coupling_stokes_drag: {}
)";
  Run variant(Scenario::from_text(lattice, "swap.yaml", {}, ".", "dry"));
  Run written(Scenario::from_text(by_hand, "swap-dry.yaml"));
  CHECK(variant.name() == written.name());
  CHECK(variant.resolved_config() == written.resolved_config());
  CHECK(variant.scheduler().describe() == written.scheduler().describe());
  CHECK_FALSE(variant.simulation().has_lattice());
}
