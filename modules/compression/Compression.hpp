#pragma once
// compression: isotropic compression of a packing by growing its bodies
// (the inflation protocol of Lubachevsky & Stillinger 1990, as used for
// jamming by O'Hern et al. 2003 and Silbert 2010), held at a pressure. Each
// sub-step every body is scaled about its centre by
//   1 + rate (1 - P / target_pressure) dt   while P < target_pressure,
// with the normal-contact pressure P = -(1/(3V)) sum_pairs branch . F_normal,
// and never past target_volume_fraction. With a damping drag
// (coupling_stokes_drag) the packing settles where its contacts carry the
// target pressure at rest: jammed, frictionless spheres near Z = 6,
// frictional ones towards 4. Records compression.volume_fraction and
// compression.pressure for summary.json.
#include "framework/core/Module.hpp"

namespace oobleck {

class Compression final : public Module {
 public:
  static const Schema& schema();
  void configure(const ConfigNode& own, Simulation& sim) override;
  std::span<const Phase> phases() const override;
  void run(Phase phase, Simulation& sim) override;
  Access access() const override { return {{"bodies.pose", "bodies.contact_load"}, {"bodies.shape"}}; }
  Requirements requirements() const override { return {{"contacts.normal_law"}}; }
  std::string describe(Phase phase) const override;

 private:
  double rate_ = 0.0, target_pressure_ = 0.0, target_fraction_ = 1.0;
};

}  // namespace oobleck
