// The stress of a resolved suspension (framework/sim/SuspensionStress.hpp).
//  - Exactness of the split: in steady simple shear the mean shear stress is
//    the same through every plane y = const (momentum balance), and through a
//    plane that cuts no body it is the fluid's viscous stress alone. The
//    volume average, fluid plus the bodies' first moments of the coupling
//    force, must equal it; with the plain fluid factor (1 - omega/2) inside
//    solid cells it falls short by the stress carried through the bodies.
//  - Einstein (1906, 1911) and Batchelor & Green (J. Fluid Mech. 56, 401,
//    1972): eta_r = 1 + 2.5 phi + 5.2 phi^2 for a dilute suspension; the
//    issue's tolerance of 2 % on eta_r at phi = 0.05.
#include <catch2/catch.hpp>

#include <string>

#include "framework/fluid/Fields.hpp"
#include "framework/sim/SuspensionStress.hpp"
#include "tests/support/TestSupport.hpp"

using namespace oobleck;

namespace {

/// Mean sigma'_xy over the plane y = 0 (lattice units).
double plane_stress(const test::Fields& f) {
  double sum = 0.0;
  for (int z = 0; z < f.cells[2]; ++z)
    for (int x = 0; x < f.cells[0]; ++x)
      sum += f.viscous_stress[6 * static_cast<std::size_t>(x + f.cells[0] * f.cells[1] * z) + 1];
  return sum / (f.cells[0] * f.cells[2]);
}

/// Mean of the last `count` recorded values of a time series.
double tail_mean(const Run& run, const std::string& name, std::size_t count) {
  const std::vector<double>& v = run.simulation().timeseries().find(name)->values;
  double sum = 0.0;
  for (std::size_t i = v.size() - count; i < v.size(); ++i) sum += v[i];
  return sum / static_cast<double>(count);
}

}  // namespace

TEST_CASE("fluid and hydrodynamic stress add up to the flux through a plane of pure fluid",
          "[physics][coupling][stress]") {
  // One sphere (a = 4) in an 18^3 box: phi = 0.046, the plane y = 0 is 5 cells clear of it.
  const std::string weighting = GENERATE("B1", "B2");
  // SC3 is left out: a free, neutrally buoyant body coupled by SC3 goes unstable within 25 steps here.
  const std::string op = GENERATE("SC1", "SC2");
  Run run = test::make_run("validation/sphere_in_shear.yaml",
                           {"domain.cells=[18, 18, 18]", "modules.shape_clumps.bodies=[{position: [9, 9, 9]}]",
                            "modules.coupling_nt.weighting=" + weighting, "modules.coupling_nt.operator=" + op});
  for (int s = 0; s < 1000; ++s) run.step();
  const Simulation& sim = run.simulation();
  const SuspensionStress s = suspension_stress(sim, fluid::fluid_totals(sim.lattice()).viscous_stress);
  const double plane = plane_stress(test::fields(run)), eta_rate = sim.units().viscosity_lattice() * 1e-4;
  INFO(weighting << " " << op << ": volume average " << s.total()(0, 1) / eta_rate << " (hydrodynamic "
                 << s.hydrodynamic(0, 1) / eta_rate << "), plane " << plane / eta_rate << " eta gamma_dot");
  CHECK(s.total()(0, 1) == Approx(plane).epsilon(2e-4));
  CHECK(plane / eta_rate > 1.07);  // the sphere's stresslet is there at all (1 + 2.5 phi = 1.115)
}

TEST_CASE("a dilute suspension has Einstein's viscosity", "[physics][coupling][stress]") {
  // Six free spheres, a = 4, phi = 0.05: eta_r = 1 + 2.5 phi + 5.2 phi^2 = 1.138 within 2 %.
  Run run = test::make_run("validation/dilute_suspension_shear.yaml");
  for (int s = 0; s < 1500; ++s) run.step();
  const double phi = tail_mean(run, "volume_fraction", 1);
  const double eta_r = tail_mean(run, "relative_viscosity", 10), reference = 1.0 + 2.5 * phi + 5.2 * phi * phi;
  INFO("phi = " << phi << ": eta_r = " << eta_r << " against " << reference << "; intrinsic viscosity "
                << (eta_r - 1.0) / phi);
  CHECK(phi == Approx(0.05).epsilon(1e-3));
  CHECK(eta_r == Approx(reference).epsilon(0.02));
}
