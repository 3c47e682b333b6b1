#include "framework/fluid/HaloRule.hpp"

#include <stdexcept>

namespace oobleck::fluid {

Plane plane_of(const Lattice& lat, int axis, const std::array<bool, 3>& filled) {
  Plane p{};
  p.a = axis == 0 ? 1 : 0;
  p.b = axis == 2 ? 1 : 2;
  const int h = lat.halo();
  auto range = [&](int ax, int& lo, int& hi) {
    lo = filled[static_cast<std::size_t>(ax)] ? -h : 0;
    hi = lat.cells()[static_cast<std::size_t>(ax)] + (filled[static_cast<std::size_t>(ax)] ? h : 0);
  };
  range(p.a, p.a0, p.a1);
  range(p.b, p.b0, p.b1);
  return p;
}

std::ptrdiff_t index_at(const Lattice& lat, int axis, int coord, const Plane& p, int i, int j) {
  std::array<int, 3> x{};
  x[static_cast<std::size_t>(axis)] = coord;
  x[static_cast<std::size_t>(p.a)] = i;
  x[static_cast<std::size_t>(p.b)] = j;
  return lat.index(x[0], x[1], x[2]);
}

HaloRules& HaloRules::instance() {
  static HaloRules rules;
  return rules;
}

void HaloRules::add(const std::string& name, std::unique_ptr<HaloRule> rule) {
  if (find(name)) throw std::logic_error("halo rule '" + name + "' is registered twice");
  rules_.emplace_back(name, std::move(rule));
}

const HaloRule* HaloRules::find(const std::string& name) const {
  for (const auto& [n, r] : rules_)
    if (n == name) return r.get();
  return nullptr;
}

}  // namespace oobleck::fluid
