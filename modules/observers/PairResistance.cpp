// With pair_resistance (two bodies driven against each other, validation):
//   pair_gap_over_radius        surface gap over the equivalent radius a of body 0
//   pair_force_over_stokes      -(F . e) / (6 pi eta a U): F the fluid force plus the pair
//                               loads on body 0, e the unit vector to body 1, U the speed of
//                               body 0; both also go to summary.json as arrays
//                               (validation.gap_over_radius, validation.force_over_stokes)
#include <numbers>

#include "framework/core/ConfigNode.hpp"
#include "framework/core/StateArchive.hpp"
#include "framework/sim/Simulation.hpp"
#include "modules/observers/Observer.hpp"

namespace oobleck {
namespace {

class PairResistance final : public Observer {
 public:
  bool wanted(const ConfigNode& own, const Simulation&) const override { return own.boolean("pair_resistance"); }
  void configure(const ConfigNode& own, Simulation& sim, std::size_t rows) override {
    if (sim.bodies().size() != 2)
      own.fail("pair_resistance",
               "needs exactly two bodies (the scenario has " + std::to_string(sim.bodies().size()) + ").");
    Timeseries& ts = sim.timeseries();
    gap_ = ts.declare("pair_gap_over_radius", dim::none, "surface gap over the equivalent radius of body 0");
    force_ = ts.declare("pair_force_over_stokes", dim::none,
                        "normal force on body 0 (fluid and pair loads) over 6 pi eta a U");
    gaps_.reserve(rows);
    forces_.reserve(rows);
  }
  void observe(Simulation& sim, const Observation& now) override {
    const bodies::Bodies& b = sim.bodies();
    const Eigen::Vector3d r = sim.domain().separation(b.position[0], b.position[1], sim.clock().time());
    const Eigen::Vector3d e = r.normalized();
    const double a = b.equivalent_radius(0), U = b.velocity[0].norm();
    Eigen::Vector3d force = b.force_fluid[0];
    const contacts::ContactStore& store = sim.contact_store();
    for (std::size_t p = 0; p < store.size(); ++p) force += store.load[p].force;  // body 0 holds sphere i of each pair
    double gap = r.norm();
    for (int s = 0; s < 2; ++s) gap -= b.radius[static_cast<std::size_t>(b.first_sphere[static_cast<std::size_t>(s)])];
    const double eta = sim.units().viscosity_lattice();
    const double ratio = U > 0 ? -force.dot(e) / (6.0 * std::numbers::pi * eta * a * U) : 0.0;
    sim.timeseries().record(gap_, now.step, gap / a);
    sim.timeseries().record(force_, now.step, ratio);
    gaps_.push_back(gap / a);
    forces_.push_back(ratio);
    if (now.step == sim.clock().total_steps) {
      sim.set_result("validation.gap_over_radius", gaps_);
      sim.set_result("validation.force_over_stokes", forces_);
    }
  }
  void archive(StateArchive& a) override {
    a.vector("pair_gaps", gaps_);
    a.vector("pair_forces", forces_);
  }
  std::string describe() const override { return "pair gap and force"; }

 private:
  int gap_ = -1, force_ = -1;
  std::vector<double> gaps_, forces_;
};

}  // namespace

std::unique_ptr<Observer> pair_resistance() { return std::make_unique<PairResistance>(); }

}  // namespace oobleck
