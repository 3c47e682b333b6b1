#pragma once
// Registers a boundary type (framework/core/BoundaryType.hpp) and the
// fluid's halo rule for it (framework/fluid/HaloRule.hpp) under one name.
// The boundaries are an OBJECT library, so these statics survive the linker.
#include <memory>

#include "framework/core/BoundaryType.hpp"
#include "framework/fluid/HaloRule.hpp"

namespace oobleck {

template <class Type, class Halo>
struct RegisterBoundary {
  explicit RegisterBoundary(const char* name) {
    BoundaryRegistry::instance().add(name, std::make_unique<Type>());
    fluid::HaloRules::instance().add(name, std::make_unique<Halo>());
  }
};

}  // namespace oobleck

#define OOBLECK_REGISTER_BOUNDARY(NAME, TYPE, HALO) \
  static const ::oobleck::RegisterBoundary<TYPE, HALO> oobleck_registered_boundary_##TYPE { NAME }
