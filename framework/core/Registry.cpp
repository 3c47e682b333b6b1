#include "framework/core/Registry.hpp"

#include <algorithm>

#include "framework/core/ConfigNode.hpp"
#include "framework/core/Error.hpp"

namespace oobleck {

ModuleRegistry& ModuleRegistry::instance() {
  static ModuleRegistry registry;
  return registry;
}

void ModuleRegistry::add(ModuleEntry entry, bool replace) {
  for (auto& e : entries_) {
    if (e.name != entry.name) continue;
    if (e.make == entry.make && e.schema == entry.schema) return;
    if (!replace)
      throw InputError("module name '" + entry.name + "' from " + entry.origin + " is already registered by " +
                       e.origin + ". Rename the module, or add it to the scenario's replace_modules list.");
    e = std::move(entry);
    return;
  }
  entries_.push_back(std::move(entry));
}

const ModuleEntry* ModuleRegistry::find(const std::string& name) const {
  for (const auto& e : entries_)
    if (e.name == name) return &e;
  return nullptr;
}

std::unique_ptr<Module> ModuleRegistry::create(const std::string& name) const {
  const ModuleEntry* e = find(name);
  if (!e) {
    std::string valid;
    for (const auto& n : names()) valid += (valid.empty() ? "" : ", ") + n;
    throw InputError("unknown module '" + name + "'. " + closest_name(name, names()) + "Registered modules: " + valid +
                     ".");
  }
  std::unique_ptr<Module> module = e->make();
  module->name_ = e->name;
  return module;
}

std::vector<const ModuleEntry*> ModuleRegistry::entries() const {
  std::vector<const ModuleEntry*> out;
  for (const auto& e : entries_) out.push_back(&e);
  std::sort(out.begin(), out.end(), [](auto* a, auto* b) { return a->name < b->name; });
  return out;
}

std::vector<std::string> ModuleRegistry::names() const {
  std::vector<std::string> out;
  for (const auto* e : entries()) out.push_back(e->name);
  return out;
}

}  // namespace oobleck
