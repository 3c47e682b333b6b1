#pragma once
// What a plugin includes. A plugin is a shared library exporting one C
// function, `oobleck_plugin_init`, that receives the host's registrar and the
// host's ABI version; OOBLECK_PLUGIN defines it. A plugin built for another
// ABI returns its own version and the host refuses it (MuJoCo's mjpPlugin,
// LAMMPS `plugin load`).
//
//   #include "framework/core/PluginApi.hpp"
//   OOBLECK_PLUGIN(registrar) { registrar.add<MyLaw>("my_law"); }
#include <string>
#include <vector>

#include "framework/core/Registry.hpp"

namespace oobleck {

/// Bumped whenever Module, Simulation or the registrar change layout.
inline constexpr int kPluginAbi = 9;

/// Collects what a plugin registers; the host commits it only when the whole
/// plugin loaded, so a failed plugin leaves the registry untouched.
class PluginRegistrar {
 public:
  explicit PluginRegistrar(std::string origin) : origin_(std::move(origin)) {}

  template <class M>
  void add(const char* name) {
    entries_.push_back({name, &make_module<M>, &M::schema(), origin_});
  }
  const std::vector<ModuleEntry>& entries() const { return entries_; }

 private:
  std::string origin_;
  std::vector<ModuleEntry> entries_;
};

/// Signature of the exported entry point: returns 0 on success, or the
/// plugin's own ABI version when it differs from `host_abi`.
using PluginInit = int (*)(PluginRegistrar* registrar, int host_abi);
inline constexpr const char* kPluginInitSymbol = "oobleck_plugin_init";

}  // namespace oobleck

#define OOBLECK_PLUGIN(REGISTRAR)                                                                                  \
  static void oobleck_plugin_register(::oobleck::PluginRegistrar& REGISTRAR);                                      \
  extern "C" __attribute__((visibility("default"))) int oobleck_plugin_init(::oobleck::PluginRegistrar* registrar, \
                                                                            int host_abi) {                        \
    if (host_abi != ::oobleck::kPluginAbi) return ::oobleck::kPluginAbi;                                           \
    oobleck_plugin_register(*registrar);                                                                           \
    return 0;                                                                                                      \
  }                                                                                                                \
  static void oobleck_plugin_register(::oobleck::PluginRegistrar& REGISTRAR)
