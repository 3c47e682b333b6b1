#include "framework/sim/SuspensionStress.hpp"

#include "framework/sim/Simulation.hpp"

namespace oobleck {

SuspensionStress suspension_stress(const Simulation& sim, const Eigen::Matrix3d& fluid_sum) {
  SuspensionStress s;
  const double V = sim.domain().volume();
  s.fluid = fluid_sum / V;
  if (!sim.has_lattice()) {  // the solvent in the imposed flow, 2 eta_f E
    s.fluid(0, 1) = s.fluid(1, 0) = sim.units().viscosity_lattice() * sim.domain().shear_rate();
  }
  for (const Eigen::Matrix3d& m : sim.bodies().moment_fluid) s.hydrodynamic += m;
  s.hydrodynamic /= V;
  const contacts::ContactStore& store = sim.contact_store();
  for (std::size_t p = 0; p < store.size(); ++p) {
    s.lubrication += store.branch[p] * store.force_lubrication[p].transpose();
    s.repulsion += store.branch[p] * store.force_normal[p].transpose();
    s.friction += store.branch[p] * store.force_friction[p].transpose();
  }
  s.lubrication /= V;
  s.repulsion /= V;
  s.friction /= V;
  return s;
}

}  // namespace oobleck
