#pragma once
// The table of module types by name (OpenFOAM's run-time selection). It lives
// in the shared framework library so that the host and every plugin see one
// table. Built-in modules register from an object library, so the linker
// cannot drop their registrars (STYLE.md, "Registration must survive the linker").
#include <memory>
#include <string>
#include <vector>

#include "framework/core/Module.hpp"

namespace oobleck {

using ModuleFactory = std::unique_ptr<Module> (*)();

struct ModuleEntry {
  std::string name;
  ModuleFactory make = nullptr;
  const Schema* schema = nullptr;
  std::string origin;  // "built-in" or the plugin file
};

class ModuleRegistry {
 public:
  static ModuleRegistry& instance();

  /// Adds an entry. The same entry twice is a no-op; a different entry under a
  /// taken name throws InputError naming both origins, unless `replace`.
  void add(ModuleEntry entry, bool replace = false);
  /// A new module of the type registered as `name`, which becomes its
  /// name(). Throws InputError listing every valid name when `name` is unknown.
  std::unique_ptr<Module> create(const std::string& name) const;
  const ModuleEntry* find(const std::string& name) const;
  /// All entries, sorted by name.
  std::vector<const ModuleEntry*> entries() const;
  std::vector<std::string> names() const;

 private:
  std::vector<ModuleEntry> entries_;
};

template <class M>
std::unique_ptr<Module> make_module() {
  return std::make_unique<M>();
}

/// Registers module type M under NAME at static-initialisation time.
template <class M>
struct RegisterModule {
  explicit RegisterModule(const char* name) {
    ModuleRegistry::instance().add({name, &make_module<M>, &M::schema(), "built-in"});
  }
};

}  // namespace oobleck

#define OOBLECK_REGISTER_MODULE(NAME, TYPE) \
  static const ::oobleck::RegisterModule<TYPE> oobleck_registered_module_##TYPE { NAME }
