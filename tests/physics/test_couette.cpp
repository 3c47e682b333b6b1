// Plane Couette flow between moving walls and through Lees-Edwards planes
// (scenarios/validation/couette_walls.yaml, lees_edwards_couette.yaml).
// Reference: the steady linear profile u_x = shear_rate (y - y0) with the
// imposed shear rate as slope; bounce-back and the Lees-Edwards boundary
// conserve mass. The Lees-Edwards shift is checked exactly: at an integer
// offset k and no plane velocity, the box is one period of a periodic stack
// whose copies are rolled by k (Lees & Edwards 1972), so the two runs must
// agree to the last bit. In single precision (float populations f - w) the
// profile, the stress and the mass hold to float's rounding; each float
// tolerance below is about twice the largest error measured.
#include <catch2/catch.hpp>

#include <cmath>

#include "framework/fluid/HaloFill.hpp"
#include "tests/support/TestSupport.hpp"

using namespace oobleck;

namespace {

/// Least-squares slope of u over the cell centres y + 1/2 in [first, last).
double slope(const std::vector<double>& u, int first, int last) {
  double sy = 0, su = 0, syy = 0, syu = 0;
  const int n = last - first;
  for (int y = first; y < last; ++y) {
    const double yc = y + 0.5;
    sy += yc, su += u[static_cast<std::size_t>(y)], syy += yc * yc, syu += yc * u[static_cast<std::size_t>(y)];
  }
  return (n * syu - sy * su) / (n * syy - sy * sy);
}

double mass(const Run& run) { return run.simulation().timeseries().find("mass")->values.back(); }

}  // namespace

TEST_CASE("Couette flow between moving walls has the imposed slope and conserves mass", "[physics][lbm]") {
  const std::string precision = GENERATE("double", "float");
  const bool single = precision == "float";
  for (const std::string collision : {"trt", "bgk"}) {
    INFO(precision << ", " << collision);
    Run run = test::make_run("validation/couette_walls.yaml", {"modules.fluid_lbm.collision=" + collision,
                                                               "modules.observers.every=1",
                                                               "modules.fluid_lbm.precision=" + precision});
    test::run_to_steady(run, test::steady_tolerance(precision), 1000, 100000);
    const std::vector<double>& m = run.simulation().timeseries().find("mass")->values;
    double worst_step_drift = 0.0;
    for (std::size_t i = 1; i < m.size(); ++i)
      worst_step_drift = std::max(worst_step_drift, std::abs(m[i] - m[i - 1]) / m[0]);
    const std::vector<double> u = test::profile_x(test::fields(run));
    const double rate = run.simulation().domain().shear_rate();
    CHECK(slope(u, 0, 32) == Approx(rate).epsilon(1e-4));
    // Linear flow is exact for half-way bounce-back: the profile is the line itself.
    double profile_error = 0.0, stress_error = 0.0;
    for (int y = 0; y < 32; ++y)
      profile_error = std::max(profile_error, std::abs(u[static_cast<std::size_t>(y)] - rate * (y + 0.5 - 16.0)));
    // The viscous stress read back from the populations is rho nu shear_rate in every cell.
    const double nu = run.simulation().units().viscosity_lattice();
    const test::Fields f = test::fields(run);
    for (std::size_t n = 0; n < f.density.size(); ++n)
      stress_error = std::max(stress_error, std::abs(f.viscous_stress[6 * n + 1] / (nu * rate) - 1.0));
    const double drift = std::abs(m.back() - m[0]) / m[0];
    INFO("steps " << m.size() - 1 << ", profile error " << profile_error / (rate * 16) << ", stress error "
                  << stress_error << ", worst step mass drift " << worst_step_drift << ", total " << drift);
    // Float measured: profile 1.5e-6, stress 6.9e-6, mass 1.0e-11 per step and 1.4e-10 over the run (BGK).
    CHECK(profile_error < (single ? 3e-6 : 1e-6) * rate * 16);
    CHECK(stress_error < (single ? 2e-5 : 1e-6));
    CHECK(worst_step_drift < (single ? 1e-10 : 1e-12));
    CHECK(drift < (single ? 1e-9 : 1e-12));
  }
}

TEST_CASE("Lees-Edwards shear develops the imposed linear profile through the planes", "[physics][lbm]") {
  const std::string stencil = GENERATE("D3Q19", "D3Q27");
  const std::string precision = GENERATE("double", "float");
  INFO(stencil << ", " << precision);
  Run run = test::make_run("validation/lees_edwards_couette.yaml", {"modules.observers.every=100",
                                                                    "modules.fluid_lbm.stencil=" + stencil,
                                                                    "modules.fluid_lbm.precision=" + precision});
  const double m0 = mass(run);
  const long steps = test::run_to_steady(run, test::steady_tolerance(precision), 1000, 200000);
  const std::vector<double> u = test::profile_x(test::fields(run));
  const double rate = run.simulation().domain().shear_rate();
  INFO("steady after " << steps << " steps; slope " << slope(u, 0, 32));
  CHECK(slope(u, 0, 32) == Approx(rate).epsilon(1e-4));
  // The jump across the plane is the plane velocity: u(0) + U - u(L-1) = rate (one cell).
  CHECK(u[0] + run.simulation().domain().image_velocity() - u[31] == Approx(rate).epsilon(1e-4));
  // The observed suspension stress of pure fluid is the Newtonian eta shear_rate: eta_r = 1.
  const Timeseries& ts = run.simulation().timeseries();
  const double eta = run.simulation().units().viscosity_lattice();
  CHECK(ts.find("stress_xy")->values.back() == Approx(eta * rate).epsilon(1e-4));
  CHECK(ts.find("relative_viscosity")->values.back() == Approx(1.0).epsilon(1e-4));
  // Linear interpolation and the Galilean shift both conserve mass exactly.
  const double drift = std::abs(mass(run) - m0) / m0;
  INFO("relative mass drift over " << steps << " steps: " << drift);
  CHECK(drift < (precision == "float" ? 1e-9 : 1e-12));  // float measured: 9.2e-11
}

TEST_CASE("a Lees-Edwards run at integer offset k equals the periodic run of its stack rolled by k", "[physics][lbm]") {
  constexpr int nx = 12, ny = 6, nz = 2, k = 3, copies = 4;  // copies * k = nx: the stack is periodic
  Run le = test::make_run_text(
      "domain:\n  cells: [12, 6, 2]\n  boundary: {y: lees_edwards}\n"
      "  lees_edwards_offset: 3\nrun: {steps: 1}\nmodules: {fluid_lbm: {}}\n");
  Run stack = test::make_run_text("domain:\n  cells: [12, 24, 2]\nrun: {steps: 1}\nmodules: {fluid_lbm: {}}\n");
  fluid::Lattice& a = le.simulation().lattice();
  fluid::Lattice& b = stack.simulation().lattice();
  // A lumpy state: populations near equilibrium at rest, perturbed cell by cell.
  auto pattern = [](int x, int y, int z, int q) {
    return fluid::D3Q19::w[q] * (1.0 + 0.01 * std::sin(1.3 * x + 2.1 * y + 0.7 * z + 0.37 * q));
  };
  for (int q = 0; q < 19; ++q)
    for (int z = 0; z < nz; ++z)
      for (int y = 0; y < ny; ++y)
        for (int x = 0; x < nx; ++x) {
          a.current<double>()[q * a.stride() + a.index(x, y, z)] = pattern(x, y, z, q);
          for (int j = 0; j < copies; ++j)
            b.current<double>()[q * b.stride() + b.index((x + j * k) % nx, y + j * ny, z)] = pattern(x, y, z, q);
        }
  fluid::HaloFill(a.stencil(), le.simulation().domain())(a, le.simulation().domain(), 0.0);
  fluid::HaloFill(b.stencil(), stack.simulation().domain())(b, stack.simulation().domain(), 0.0);
  for (int s = 0; s < 20; ++s) le.step(), stack.step();
  long mismatches = 0;
  for (int q = 0; q < 19; ++q)
    for (int z = 0; z < nz; ++z)
      for (int y = 0; y < ny; ++y)
        for (int x = 0; x < nx; ++x)
          for (int j = 0; j < copies; ++j)
            mismatches += a.current<double>()[q * a.stride() + a.index(x, y, z)] !=
                          b.current<double>()[q * b.stride() + b.index((x + j * k) % nx, y + j * ny, z)];
  CHECK(mismatches == 0);
}

TEST_CASE("a fractional Lees-Edwards offset interpolates linearly between image cells", "[physics][lbm]") {
  Run le = test::make_run_text(
      "domain:\n  cells: [8, 4, 1]\n  boundary: {y: lees_edwards}\n"
      "  lees_edwards_offset: 2.25\nrun: {steps: 1}\nmodules: {fluid_lbm: {}}\n");
  fluid::Lattice& lat = le.simulation().lattice();
  auto f = [&](int q, int x, int y) -> double& { return lat.current<double>()[q * lat.stride() + lat.index(x, y, 0)]; };
  for (int q = 0; q < 19; ++q)
    for (int y = 0; y < 4; ++y)
      for (int x = 0; x < 8; ++x) f(q, x, y) = fluid::D3Q19::w[q] * (1.0 + 0.1 * x + 0.01 * q);
  fluid::HaloFill(lat.stencil(), le.simulation().domain())(lat, le.simulation().domain(), 0.0);
  // Ghost row above (y = 4) at x sees row 0 at x - 2.25: 0.25 f(x - 3) + 0.75 f(x - 2), periodic in x.
  // Direction 4 is (0, -1, 0), entering from above; with the image at rest the Galilean shift vanishes.
  for (int x = 0; x < 8; ++x) {
    const double expected = 0.25 * f(4, (x - 3 + 8) % 8, 0) + 0.75 * f(4, (x - 2 + 8) % 8, 0);
    CHECK(f(4, x, 4) == Approx(expected).epsilon(1e-15));
  }
}
