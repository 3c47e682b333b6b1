// The bodies, when the scenario has them:
//   bodies_kinetic_energy       sum of (m v^2 + omega . L) / 2               [J]
//   bodies_momentum_x, _y, _z   sum of m v                                   [kg m/s]
//   volume_fraction (phi)       solid volume of the bodies over the box volume
// A motion that is no longer finite stops the run with its step.
#include <cmath>

#include "framework/core/Error.hpp"
#include "framework/sim/Simulation.hpp"
#include "modules/observers/Observer.hpp"

namespace oobleck {
namespace {

class BodyTotalsObserver final : public Observer {
 public:
  bool wanted(const ConfigNode&, const Simulation& sim) const override { return !sim.bodies().empty(); }
  void configure(const ConfigNode&, Simulation& sim, std::size_t) override {
    Timeseries& ts = sim.timeseries();
    const char* axes[] = {"x", "y", "z"};
    energy_ = ts.declare("bodies_kinetic_energy", dim::energy, "kinetic energy of the bodies");
    volume_fraction_ = ts.declare("volume_fraction", dim::none, "solid volume of the bodies over the box volume",
                                  Timeseries::Values::finite, "phi");
    for (int a = 0; a < 3; ++a)
      momentum_[a] = ts.declare(std::string("bodies_momentum_") + axes[a], dim::momentum,
                                std::string("total momentum of the bodies along ") + axes[a]);
  }
  void observe(Simulation& sim, const Observation& now) override {
    const bodies::Bodies& b = sim.bodies();
    const double energy = b.kinetic_energy();
    if (!std::isfinite(energy))
      throw RunError("step " + std::to_string(now.step) + ": a body's motion is no longer finite.");
    Timeseries& ts = sim.timeseries();
    ts.record(energy_, now.step, energy);
    double solid = 0.0;
    for (double v : b.volume) solid += v;
    ts.record(volume_fraction_, now.step, solid / sim.domain().volume());
    const Eigen::Vector3d p = b.momentum();
    for (int a = 0; a < 3; ++a) ts.record(momentum_[a], now.step, p[a]);
  }
  std::string describe() const override { return "bodies' energy and momentum"; }

 private:
  int energy_ = -1, volume_fraction_ = -1, momentum_[3] = {-1, -1, -1};
};

}  // namespace

std::unique_ptr<Observer> body_totals() { return std::make_unique<BodyTotalsObserver>(); }

}  // namespace oobleck
