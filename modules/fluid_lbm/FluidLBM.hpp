#pragma once
// fluid_lbm: the lattice Boltzmann fluid (DESIGN.md sec. 3).
//
// D3Q19 or D3Q27, TRT (or BGK) collision with Guo forcing for a uniform body
// force, one fused pull stream-collide sweep per step on a structure of
// arrays (framework/fluid). Boundaries follow the domain: periodic,
// Lees-Edwards planes on y, half-way bounce-back walls moving with the
// imposed shear. Lattice units throughout; nu = (tau - 1/2)/3 with tau from
// the units block.
#include <optional>

#include "framework/core/Module.hpp"
#include "framework/fluid/HaloFill.hpp"
#include "framework/fluid/Collision.hpp"

namespace oobleck {

class FluidLBM final : public Module {
 public:
  static const Schema& schema();

  void configure(const ConfigNode& own, Simulation& sim) override;
  std::span<const Phase> phases() const override;
  void run(Phase phase, Simulation& sim) override;
  Access access() const override {
    return {{"lattice.populations", "lattice.solid"}, {"lattice.populations", "lattice.solid_force"}};
  }
  std::string describe(Phase phase) const override;

 private:
  fluid::Relaxation relaxation_;
  std::optional<fluid::HaloFill> halo_fill_;
  std::string collide_text_, stream_text_;
};

}  // namespace oobleck
