#include "modules/coupling_stokes_drag/CouplingStokesDrag.hpp"

#include <cmath>
#include <numbers>
#include <sstream>

#include "framework/core/ConfigNode.hpp"
#include "framework/core/Registry.hpp"
#include "framework/sim/Simulation.hpp"

namespace oobleck {

OOBLECK_REGISTER_MODULE("coupling_stokes_drag", CouplingStokesDrag);

const Schema& CouplingStokesDrag::schema() {
  static const Schema s = [] {
    Schema s(
        "Stokes drag and torque of isolated spheres against the imposed flow (the shear, and the box's dilation at "
        "an imposed pressure), for scenes without a lattice "
        "fluid. The viscosity is the fluid's (units.tau in lattice units, fluid.viscosity in SI).");
    return s;
  }();
  return s;
}

namespace {
constexpr Phase kPhases[] = {Phase::couple_forces};
}

std::span<const Phase> CouplingStokesDrag::phases() const { return kPhases; }

void CouplingStokesDrag::configure(const ConfigNode& own, Simulation& sim) {
  if (sim.bodies().empty()) own.fail("", "drags bodies, but the scenario has none (add shape_clumps).");
  eta_ = sim.units().viscosity_lattice();  // rho_f = 1 in lattice units
  const bodies::Bodies& b = sim.bodies();
  for (std::size_t i = 0; i < b.size(); ++i) {
    const double relaxation = b.mass[i] / (6.0 * std::numbers::pi * eta_ * b.equivalent_radius(static_cast<int>(i)));
    if (!b.prescribed[i] && relaxation < 1.0) {
      std::ostringstream m;
      m << "cannot be stepped explicitly: body " << i << " (radius " << b.equivalent_radius(static_cast<int>(i))
        << " dx) loses its velocity to drag in " << relaxation
        << " fluid steps (m / 6 pi eta a), less than one; use larger bodies or a larger modules.shape_clumps.density, "
           "or a lower units.tau.";
      own.fail("", m.str());
    }
  }
}

void CouplingStokesDrag::run(Phase, Simulation& sim) {
  bodies::Bodies& b = sim.bodies();
  const Domain& domain = sim.domain();
  const Eigen::Vector3d fluid_rotation(0.0, 0.0, -0.5 * domain.shear_rate());
  for (std::size_t i = 0; i < b.size(); ++i) {
    const double a = b.equivalent_radius(static_cast<int>(i));
    const Eigen::Vector3d flow = domain.imposed_flow(b.position[i]);
    b.force_fluid[i] = -6.0 * std::numbers::pi * eta_ * a * (b.velocity[i] - flow);
    b.torque_fluid[i] = -8.0 * std::numbers::pi * eta_ * a * a * a * (b.angular_velocity[i] - fluid_rotation);
  }
}

std::string CouplingStokesDrag::describe(Phase) const {
  std::ostringstream s;
  s << "Stokes drag and torque against the imposed flow, eta = " << eta_ << " (lattice)";
  return s.str();
}

}  // namespace oobleck
