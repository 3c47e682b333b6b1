// Decaying Taylor-Green vortex (scenarios/validation/taylor_green.yaml).
// Reference: the exact Navier-Stokes solution of Taylor & Green (1937),
// kinetic energy E(t) = E(0) exp(-2 nu (k_x^2 + k_y^2) t). The viscosity
// measured from the decay must match (tau - 1/2)/3 within 1% at 64^3, and
// its error must fall with second order in the resolution.
#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>

#include "tests/support/TestSupport.hpp"

using namespace oobleck;

namespace {

/// Relative error of the viscosity measured from the energy decay on an N^2 x nz box.
double viscosity_error(int N, int nz, const std::string& precision) {
  const double tau = 0.8, nu = (tau - 0.5) / 3.0;
  const double k = 2.0 * std::numbers::pi / N;
  // Run for the same physical time at every resolution: E falls by e^2.
  const long steps = static_cast<long>(std::round(2.0 / (4.0 * nu * k * k)));
  Run run =
      test::make_run("validation/taylor_green.yaml",
                     {"domain.cells=[" + std::to_string(N) + ", " + std::to_string(N) + ", " + std::to_string(nz) + "]",
                      "run.steps=" + std::to_string(steps), "units.tau=" + std::to_string(tau),
                      "modules.observers.every=" + std::to_string(std::max(1L, steps / 40)),
                      "modules.fluid_lbm.precision=" + precision});
  run.execute();
  const auto& ts = run.simulation().timeseries();
  const auto& E = ts.find("kinetic_energy")->values;
  // Least-squares fit of ln E against t, skipping the first tenth (initial layer).
  double st = 0, se = 0, stt = 0, ste = 0;
  int n = 0;
  for (std::size_t i = 0; i < E.size(); ++i) {
    const double t = static_cast<double>(ts.steps()[i]);
    if (t < 0.1 * steps) continue;
    const double e = std::log(E[i]);
    st += t, se += e, stt += t * t, ste += t * e, ++n;
  }
  const double rate = -(n * ste - st * se) / (n * stt - st * st);
  const double measured = rate / (4.0 * k * k);
  return (measured - nu) / nu;
}

}  // namespace

TEST_CASE("the Taylor-Green decay gives the lattice viscosity and converges with second order",
          "[physics][lbm][heavy]") {
  const std::string precision = GENERATE("double", "float");
  const double e16 = viscosity_error(16, 1, precision), e32 = viscosity_error(32, 1, precision),
               e64 = viscosity_error(64, 64, precision);
  INFO(precision << ": relative viscosity errors: N=16 " << e16 << ", N=32 " << e32 << ", N=64 (64^3) " << e64);
  CHECK(std::abs(e64) < 0.01);
  // Least-squares order over the three resolutions.
  const double x[3] = {std::log(16.0), std::log(32.0), std::log(64.0)};
  const double y[3] = {std::log(std::abs(e16)), std::log(std::abs(e32)), std::log(std::abs(e64))};
  const double xm = (x[0] + x[1] + x[2]) / 3, ym = (y[0] + y[1] + y[2]) / 3;
  double sxy = 0, sxx = 0;
  for (int i = 0; i < 3; ++i) sxy += (x[i] - xm) * (y[i] - ym), sxx += (x[i] - xm) * (x[i] - xm);
  const double order = -sxy / sxx;
  INFO("fitted order " << order);
  CHECK(order > 1.8);
}
