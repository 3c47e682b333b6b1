// A well-formed plugin: adds one module type under two names, "plugin_probe" and "plugin_probe_alias".
#include "framework/core/PluginApi.hpp"
#include "tests/plugin/ProbeModule.hpp"

OOBLECK_PLUGIN(registrar) {
  registrar.add<oobleck::test::ProbeModule>("plugin_probe");
  registrar.add<oobleck::test::ProbeModule>("plugin_probe_alias");
}
