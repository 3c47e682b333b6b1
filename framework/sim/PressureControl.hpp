#pragma once
// Pressure-imposed shear (domain.pressure; the scenario's top-level
// `pressure_control` block sets it up), the control of Boyer, Guazzelli &
// Pouliquen (PRL 107, 188301, 2011), whose suspension dilates against a
// porous plate held at a set particle pressure: the volume fraction becomes
// an output. Run adds it to the schedule when the domain imposes a pressure;
// it needs a lattice-free medium (coupling_stokes_drag), since a lattice's
// cells cannot follow a box of varying height. After each fluid step it
// measures the particle pressure P (SuspensionStress.hpp) and sets the
// box's dilation rate (Domain::set_dilation_rate): with the strain dgamma
// since the last step and w = min(1, dgamma / relaxation),
//   s          <- s + w (P - s)                             P low-passed over `relaxation` of strain
//   d ln L_y / d gamma = (gain / relaxation) clamp(s / P* - 1, -1, 1)   dilate while P is above its target
// and after each sub-step the height follows, L_y <- L_y exp(dilation_rate
// dt_sub) (Domain::set_height), before the bodies are mapped back into the
// box. The bodies are not moved by the box: the imposed flow gains the
// dilation u_y = dilation_rate (y - L_y / 2) (Domain::imposed_flow), which
// the medium's drag carries them with, and the image above the y faces
// moves at dilation_rate L_y, so lubrication and contacts resist the
// dilation as they resist the shear, and the sub-steps resolve the gaps it
// closes. Its largest rate, gain / relaxation times the shear rate, is kept
// well below the shear rate so that the dilation adds little stress.
// Stability: in strain units T = relaxation, for a medium whose pressure
// follows the volume at once as P ~ L_y^-n (n = d ln P / d ln phi, about
// 2 phi / (phi_J - phi) near jamming), x = ln(L_y / L*) and y = s / P* - 1
// obey, near the target,
//   T y' = -n x - y,    T x' = gain y,
// the shear control's equations (ShearControl.hpp) with n for the rate's
// exponent: stable for every gain > 0, critically damped at gain n = 1/4,
// oscillating beyond with the damping ratio 1 / (2 sqrt(gain n)). The
// defaults, gain 0.05 and relaxation 0.2, average P over a fifth of a unit
// of strain (the contact network renews itself over a few tenths), let the
// box dilate at most at a quarter of the shear rate, and are critically
// damped at n = 5 (phi about 0.4, settling in about 8 T = 1.6 strain) with
// a damping ratio of 0.45 at n = 25 (phi_J - phi = 0.045 at phi = 0.56).
#include "framework/core/Module.hpp"

namespace oobleck {

class Schema;

class PressureControl final : public Module {
 public:
  static const Schema& schema();

  PressureControl() : Module("pressure_control") {}
  void configure(const ConfigNode& own, Simulation& sim) override;
  std::span<const Phase> phases() const override;
  void run(Phase phase, Simulation& sim) override;
  Access access() const override { return {{"bodies.fluid_load", "bodies.contact_load"}, {"domain.box"}}; }
  std::string describe(Phase phase) const override;
  void archive(StateArchive& archive) override;

 private:
  double target_ = 0.0;          // P*, lattice units
  double gain_ = 0.05;           // dimensionless
  double relaxation_ = 0.2;      // strain
  double filtered_ = 0.0;        // s, lattice units
  bool measured_ = false;        // s holds a measurement
  double last_strain_ = 0.0;     // the strain at the last update
};

}  // namespace oobleck
