#pragma once
// coupling_stokes_drag: the cheap coupling for scenes without a resolved
// fluid (DESIGN.md sec. 3). Each body feels the Stokes drag and torque of an
// isolated sphere of its equivalent radius a against the imposed flow
// u(x) = shear_rate (y - L_y/2) e_x (+ dilation_rate (y - L_y/2) e_y in a box
// whose height follows an imposed pressure, Domain::imposed_flow), whose
// vorticity gives the fluid rotation Omega = -shear_rate / 2 e_z (Happel &
// Brenner, Low Reynolds Number Hydrodynamics, 1965, ch. 2):
//   F = -6 pi eta a (V - u(X)),   T = -8 pi eta a^3 (omega - Omega).
// Through Lees-Edwards planes V and u(X) jump together, so F is continuous.
// Explicit in time: the bodies' drag relaxation time m / (6 pi eta a) must
// exceed a fluid step, which configure() checks.
#include "framework/core/Module.hpp"

namespace oobleck {

class CouplingStokesDrag final : public Module {
 public:
  static const Schema& schema();

  void configure(const ConfigNode& own, Simulation& sim) override;
  std::span<const Phase> phases() const override;
  void run(Phase phase, Simulation& sim) override;
  Access access() const override { return {{"bodies.pose"}, {"bodies.fluid_load"}}; }
  Requirements requirements() const override { return {{"bodies.pose"}}; }
  std::string describe(Phase phase) const override;

 private:
  double eta_ = 0.0;  // dynamic viscosity, lattice units
};

}  // namespace oobleck
