#include "framework/core/BoundaryType.hpp"

#include <algorithm>
#include <stdexcept>

namespace oobleck {

BoundaryRegistry& BoundaryRegistry::instance() {
  static BoundaryRegistry registry;
  return registry;
}

void BoundaryRegistry::add(const std::string& name, std::unique_ptr<BoundaryType> type) {
  if (find(name)) throw std::logic_error("boundary type '" + name + "' is registered twice");
  type->name_ = name;
  types_.push_back(std::move(type));
}

const BoundaryType* BoundaryRegistry::find(const std::string& name) const {
  for (const auto& t : types_)
    if (t->name() == name) return t.get();
  return nullptr;
}

std::vector<std::string> BoundaryRegistry::names() const {
  std::vector<std::string> n;
  for (const auto& t : types_) n.push_back(t->name());
  std::sort(n.begin(), n.end());
  return n;
}

}  // namespace oobleck
