#pragma once
// shape_clumps: the rigid bodies of a scenario (DESIGN.md sec. 3).
//
// Every body is a clump of one or more spheres: spheres, "cornstarch-like"
// clumps of overlapping spheres, or rods (ClumpGenerator.hpp), with mass,
// centre and inertia of the union (MassProperties.hpp). Bodies are placed by
// a dense random packing (framework/bodies/Packing.hpp), from an explicit
// list, or from a CSV file; radii are equivalent-volume radii, optionally
// Gaussian-polydisperse. Each sub-step the module advances the free bodies
// with their held hydrodynamic load plus their other loads
// (framework/bodies/RigidMotion.hpp), then maps them back into the box
// through periodic and Lees-Edwards faces (Domain::wrap).
#include <Eigen/Core>
#include <string>

#include "framework/core/Module.hpp"

namespace oobleck {

class ShapeClumps final : public Module {
 public:
  static const Schema& schema();

  void configure(const ConfigNode& own, Simulation& sim) override;
  std::span<const Phase> phases() const override;
  void run(Phase phase, Simulation& sim) override;
  /// domain.box: the box a pressure control sets, before the bodies are mapped back into it.
  Access access() const override { return {{"bodies.force", "bodies.fluid_load", "domain.box"}, {"bodies.pose"}}; }
  std::string describe(Phase phase) const override;

 private:
  std::string summary_;
};

}  // namespace oobleck
