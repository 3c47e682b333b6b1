// The shear rate where it is an output (domain.shear_stress imposed;
// framework/sim/ShearControl.hpp):
//   shear_rate (shear_rate)   the rate of the step just run                 [1/s]
//   strain                    the strain accumulated, int |shear_rate| dt
// and the steady state from the strain: rows before observers.discard_strain
// is reached stay out of the averages, whatever the rate did meanwhile.
#include "framework/core/ConfigNode.hpp"
#include "framework/sim/Simulation.hpp"
#include "modules/observers/Observer.hpp"

namespace oobleck {
namespace {

class ShearRateObserver final : public Observer {
 public:
  bool wanted(const ConfigNode&, const Simulation& sim) const override {
    return sim.domain().imposed_stress().has_value();
  }
  void configure(const ConfigNode& own, Simulation& sim, std::size_t) override {
    Timeseries& ts = sim.timeseries();
    rate_ = ts.declare("shear_rate", dim::rate, "shear rate that follows the imposed stress",
                       Timeseries::Values::finite, "shear_rate");
    strain_ = ts.declare("strain", dim::none, "accumulated strain, the integral of |shear_rate| dt");
    ts.set_panel(rate_, "shear rate $\\dot\\gamma$");
    ts.set_panel(strain_, "strain $\\gamma$");
    discard_strain_ = own.real("discard_strain");
    ts.set_steady_start(0);
  }
  void observe(Simulation& sim, const Observation& now) override {
    Timeseries& ts = sim.timeseries();
    const double strain = sim.domain().strain(sim.clock().time());
    ts.record(rate_, now.step, sim.domain().shear_rate());
    ts.record(strain_, now.step, strain);
    if (located_) return;
    if (strain < discard_strain_) {
      ts.set_steady_start(now.step + 1);
      return;
    }
    // the first row past the discarded strain (after a restart, among the restored rows)
    const auto& strains = ts.columns()[static_cast<std::size_t>(strain_)].values;
    std::size_t row = 0;
    while (row + 1 < strains.size() && !(strains[row] >= discard_strain_)) ++row;
    ts.set_steady_start(ts.steps()[row]);
    located_ = true;
  }
  std::string describe() const override { return "shear rate and strain"; }

 private:
  int rate_ = -1, strain_ = -1;
  double discard_strain_ = 0.0;
  bool located_ = false;  // the steady start is found
};

}  // namespace

std::unique_ptr<Observer> shear_rate() { return std::make_unique<ShearRateObserver>(); }

}  // namespace oobleck
