// Plugins (framework/core/Plugins, PluginApi): a good plugin adds its module;
// a missing file, a file that is not a library, a missing entry point, an ABI
// mismatch and a name clash are each refused with a message naming the file,
// leaving the registry as it was.
#include <catch2/catch.hpp>

#include "framework/core/Error.hpp"
#include "framework/core/Plugins.hpp"
#include "framework/core/Registry.hpp"
#include "tests/support/TestSupport.hpp"

using namespace oobleck;

namespace {
std::vector<std::string> names() { return ModuleRegistry::instance().names(); }
}  // namespace

TEST_CASE("a plugin adds its modules, and loading it twice is a no-op", "[plugins]") {
  const auto log = load_plugins({OOBLECK_PROBE_PLUGIN});
  REQUIRE(log.size() == 1);
  CHECK_THAT(log.front(), Catch::Contains("plugin_probe"));
  const ModuleEntry* e = ModuleRegistry::instance().find("plugin_probe");
  REQUIRE(e);
  CHECK(e->origin == OOBLECK_PROBE_PLUGIN);
  const auto before = names();
  CHECK_NOTHROW(load_plugins({OOBLECK_PROBE_PLUGIN}));
  CHECK(names() == before);
}

TEST_CASE("a scenario loads a plugin and runs its module", "[plugins]") {
  const std::string yaml = std::string("plugins: [") + OOBLECK_PROBE_PLUGIN +
                           "]\ndomain: {cells: [4, 4, 4]}\nrun: {steps: 3}\n"
                           "modules:\n  fluid_lbm: {}\n  plugin_probe: {label: hello}\n";
  Run run = test::make_run_text(yaml);
  run.execute();
  const auto* column = run.simulation().timeseries().find("plugin_probe");
  REQUIRE(column);
  CHECK(column->values == std::vector<double>{1, 2, 3, 4});  // t = 0 and three steps
  CHECK_THAT(run.describe(), Catch::Contains("plugin_probe"));
}

TEST_CASE("a module is known by the name it was registered under", "[plugins]") {
  // The probe plugin registers one type as plugin_probe and plugin_probe_alias;
  // the registry hands each instance its name, which names its column.
  const std::string yaml = std::string("plugins: [") + OOBLECK_PROBE_PLUGIN +
                           "]\ndomain: {cells: [4, 4, 4]}\nrun: {steps: 2}\n"
                           "modules:\n  fluid_lbm: {}\n  plugin_probe_alias: {}\n";
  Run run = test::make_run_text(yaml);
  run.execute();
  CHECK_FALSE(run.simulation().timeseries().find("plugin_probe"));
  const auto* column = run.simulation().timeseries().find("plugin_probe_alias");
  REQUIRE(column);
  CHECK(column->values == std::vector<double>{1, 2, 3});
  CHECK(ModuleRegistry::instance().create("plugin_probe_alias")->name() == "plugin_probe_alias");
  CHECK(ModuleRegistry::instance().create("fluid_lbm")->name() == "fluid_lbm");
}

TEST_CASE("broken plugins are refused with a message naming the file", "[plugins]") {
  const auto before = names();
  const auto not_a_library = test::write_file("plugins/not_a_library.so", "this is text\n");
  struct Case {
    std::string file;
    std::string message;
  };
  const std::vector<Case> cases{
      {"/no/such/plugin.so", "no such file"},
      {not_a_library.string(), "cannot be loaded as a shared library"},
      {OOBLECK_NO_ENTRY_PLUGIN, "does not export 'oobleck_plugin_init'"},
      {OOBLECK_ABI_MISMATCH_PLUGIN, "was built for plugin ABI 999"},
      {OOBLECK_CLASH_PLUGIN, "registers module 'fluid_lbm', a name already taken by built-in"},
  };
  for (const auto& c : cases) {
    INFO(c.file);
    try {
      load_plugins({c.file});
      FAIL("loaded");
    } catch (const InputError& e) {
      CHECK_THAT(e.what(), Catch::Contains(c.file) && Catch::Contains(c.message));
    }
  }
  CHECK(names() == before);
  CHECK(ModuleRegistry::instance().find("fluid_lbm")->origin == "built-in");
}

TEST_CASE("a scenario may let a plugin replace a module by name", "[plugins]") {
  const ModuleEntry original = *ModuleRegistry::instance().find("fluid_lbm");
  load_plugins({OOBLECK_CLASH_PLUGIN}, {"fluid_lbm"});
  CHECK(ModuleRegistry::instance().find("fluid_lbm")->origin == OOBLECK_CLASH_PLUGIN);
  ModuleRegistry::instance().add(original, true);  // restore for the other tests
  CHECK(ModuleRegistry::instance().find("fluid_lbm")->origin == "built-in");
}

TEST_CASE("the command line reports a bad plugin with exit status 2", "[plugins][cli]") {
  const auto file = test::write_file("plugins/abi.yaml",
                                     std::string("plugins: [") + OOBLECK_ABI_MISMATCH_PLUGIN +
                                         "]\ndomain: {cells: [4, 4, 4]}\nrun: {steps: 1}\nmodules: {fluid_lbm: {}}\n");
  const auto r = test::run_oobleck("check " + file.string());
  CHECK(r.status == 2);
  CHECK_THAT(r.output, Catch::Contains(OOBLECK_ABI_MISMATCH_PLUGIN) && Catch::Contains("ABI"));
}
