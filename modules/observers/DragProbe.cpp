// With drag_coefficient (one body in a periodic box, validation):
//   drag_coefficient_K          F . e / (6 pi eta a U), U = |mean velocity over all cells|,
//                               e its direction, a the equivalent radius, F the hydrodynamic
//                               force plus the driving body force density times the body volume:
//                               with the flow driven by a body force on the fluid, that is the
//                               mean-pressure-gradient drag of Zick & Homsy (J. Fluid Mech. 115, 13, 1982)
// K also goes to summary.json (validation.drag_coefficient_K).
#include <numbers>

#include "framework/core/ConfigNode.hpp"
#include "framework/sim/Simulation.hpp"
#include "modules/observers/Observer.hpp"

namespace oobleck {
namespace {

class DragProbe final : public Observer {
 public:
  bool wanted(const ConfigNode& own, const Simulation&) const override { return own.boolean("drag_coefficient"); }
  void configure(const ConfigNode& own, Simulation& sim, std::size_t) override {
    if (!sim.has_lattice()) own.fail("drag_coefficient", "needs a lattice fluid (fluid_lbm).");
    if (sim.bodies().size() != 1)
      own.fail("drag_coefficient",
               "needs exactly one body (the scenario has " + std::to_string(sim.bodies().size()) + ").");
    column_ = sim.timeseries().declare("drag_coefficient_K", dim::none,
                                       "hydrodynamic drag over Stokes drag at the mean flow");
    sim.set_result("validation.volume_fraction", sim.bodies().volume[0] / sim.domain().volume());
    sim.set_result("validation.radius_lattice", sim.bodies().equivalent_radius(0));
  }
  void observe(Simulation& sim, const Observation& now) override {
    const fluid::FluidTotals& t = *now.fluid;
    const Eigen::Vector3d U = t.momentum / t.mass;  // mean velocity over all cells, solid ones included
    const double eta = sim.units().viscosity_lattice() * t.mass / static_cast<double>(sim.lattice().interior_cells());
    const bodies::Bodies& b = sim.bodies();
    // The drag of Zick & Homsy is the whole force the fluid exerts on the sphere, including the
    // mean pressure gradient's share, which a body force on the fluid alone leaves out: + F V_s.
    const Eigen::Vector3d drag = b.force_fluid[0] + sim.lattice().model().body_force * b.volume[0];
    const double K = U.norm() > 0
                         ? drag.dot(U.normalized()) / (6.0 * std::numbers::pi * eta * b.equivalent_radius(0) * U.norm())
                         : 0.0;
    sim.timeseries().record(column_, now.step, K);
    sim.set_result("validation.drag_coefficient_K", K);
  }
  std::string describe() const override { return "drag coefficient K"; }

 private:
  int column_ = -1;
};

}  // namespace

std::unique_ptr<Observer> drag_probe() { return std::make_unique<DragProbe>(); }

}  // namespace oobleck
