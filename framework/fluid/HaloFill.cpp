#include "framework/fluid/HaloFill.hpp"

#include "framework/core/Error.hpp"

namespace oobleck::fluid {

HaloFill::HaloFill(const StencilTable& stencil, const Domain& domain) {
  for (int axis = 0; axis < 3; ++axis) {
    for (int q = 0; q < stencil.q; ++q) {
      const int c = stencil.c[static_cast<std::size_t>(q)][static_cast<std::size_t>(axis)];
      if (c == 1) inward_[static_cast<std::size_t>(axis)][0].push_back(q);
      if (c == -1) inward_[static_cast<std::size_t>(axis)][1].push_back(q);
    }
    const std::string& name = domain.face(axis).name();
    rules_[static_cast<std::size_t>(axis)] = HaloRules::instance().find(name);
    if (!rules_[static_cast<std::size_t>(axis)])
      throw InputError(std::string("domain.boundary.") + "xyz"[axis] + " = '" + name +
                       "' has no halo rule for the lattice fluid (boundaries/" + name + "/).");
  }
}

bool HaloFill::sweep_wraps_x() const { return rules_[0]->sweep_may_wrap(); }

void HaloFill::operator()(Lattice& lattice, const Domain& domain, double time, bool x_wrapped) const {
  std::array<bool, 3> filled{false, false, false};
  for (int axis = 0; axis < 3; ++axis) {
    const HaloRule& rule = *rules_[static_cast<std::size_t>(axis)];
    if (!rule.fills_ghosts()) continue;
    if (!(axis == 0 && x_wrapped && rule.sweep_may_wrap())) rule.fill(lattice, domain, axis, time, filled, inward_);
    filled[static_cast<std::size_t>(axis)] = true;
  }
  for (int axis = 0; axis < 3; ++axis) {
    const HaloRule& rule = *rules_[static_cast<std::size_t>(axis)];
    if (!rule.fills_ghosts()) rule.fill(lattice, domain, axis, time, filled, inward_);
  }
}

}  // namespace oobleck::fluid
