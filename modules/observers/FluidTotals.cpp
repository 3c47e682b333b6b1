// The fluid, from the pre-collision populations (framework/fluid/Fields):
//   mass                        sum of rho over cells                        [kg]
//   kinetic_energy              sum of rho u^2 / 2 over cells                [J]
//   momentum_x, _y, _z          sum of rho u over cells                      [kg m/s]
//   fluid_shear_stress          volume mean of the viscous stress sigma'_xy  [Pa]
// A fluid state that is no longer finite stops the run with its step.
#include <cmath>

#include "framework/core/Error.hpp"
#include "framework/sim/Simulation.hpp"
#include "modules/observers/Observer.hpp"

namespace oobleck {
namespace {

class FluidTotalsObserver final : public Observer {
 public:
  bool wanted(const ConfigNode&, const Simulation& sim) const override { return sim.has_lattice(); }
  void configure(const ConfigNode&, Simulation& sim, std::size_t) override {
    Timeseries& ts = sim.timeseries();
    const char* axes[] = {"x", "y", "z"};
    mass_ = ts.declare("mass", dim::mass, "total fluid mass");
    kinetic_energy_ = ts.declare("kinetic_energy", dim::energy, "fluid kinetic energy, sum of rho u^2/2");
    for (int a = 0; a < 3; ++a)
      momentum_[a] = ts.declare(std::string("momentum_") + axes[a], dim::momentum,
                                std::string("total fluid momentum along ") + axes[a]);
    shear_stress_ = ts.declare("fluid_shear_stress", dim::stress, "volume mean of the fluid viscous stress sigma'_xy");
  }
  void observe(Simulation& sim, const Observation& now) override {
    const fluid::FluidTotals& t = *now.fluid;
    if (!std::isfinite(t.mass) || !std::isfinite(t.kinetic_energy))
      throw RunError("step " + std::to_string(now.step) + ": the fluid state is no longer finite (mass " +
                     std::to_string(t.mass) +
                     "); the lattice Boltzmann scheme went unstable. Lower the Mach number (speeds below 0.1 c_s) "
                     "or raise units.tau.");
    Timeseries& ts = sim.timeseries();
    ts.record(mass_, now.step, t.mass);
    ts.record(kinetic_energy_, now.step, t.kinetic_energy);
    for (int a = 0; a < 3; ++a) ts.record(momentum_[a], now.step, t.momentum[a]);
    ts.record(shear_stress_, now.step,
              t.viscous_stress(0, 1) / static_cast<double>(sim.lattice().interior_cells()));
  }
  std::string describe() const override { return "fluid mass, energy, momentum, shear stress"; }

 private:
  int mass_ = -1, kinetic_energy_ = -1, momentum_[3] = {-1, -1, -1}, shear_stress_ = -1;
};

}  // namespace

std::unique_ptr<Observer> fluid_totals() { return std::make_unique<FluidTotalsObserver>(); }

}  // namespace oobleck
