// Stokes rescaling (DESIGN.md sec. 2, framework/core/Units.hpp) and the shear
// thickening it makes affordable.
//  - Mechanics: a run at a physical shear rate bounded by run.max_steps is,
//    step for step, the run at s times the rate with every force scale times
//    s; its outputs are that run's converted back (stresses / s, times x s).
//  - Physics ([slow]): scenarios/validation/shear_thickening.yaml, phi = 0.56
//    with the critical load. Between sigma_tilde = 0.3 and 10, eta_r rises by
//    more than a factor of two and the frictional fraction f from near 0
//    towards 1; the paper (Results) fits f = exp(-1.45 / sigma_tilde), which
//    gives 0.008 and 0.87 there. Mari, Seto, Morris & Denn (J. Rheol. 58,
//    1693, 2014) find the same thickening with the same critical-load model.
//    In the Stokes limit the rheology does not depend on the scale s.
#include <catch2/catch.hpp>

#include <cmath>

#include "framework/core/BlockAverage.hpp"
#include "tests/support/TestSupport.hpp"

using namespace oobleck;

namespace {

const std::string kScene = "validation/shear_thickening.yaml";

using test::steady;

double sigma_0_si(const Run& run) {
  return run.simulation().units().to_si(test::onset_stress(run), dim::stress);
}

struct Point {
  BlockAverage eta_r, mu, f;
  double sigma_tilde;
};

Point run_to_end(const std::vector<std::string>& overrides) {
  Run run = test::make_run(kScene, overrides);
  run.execute();
  const Units& u = run.simulation().units();
  Point p{steady(run, "relative_viscosity"), steady(run, "macroscopic_friction"), steady(run, "frictional_fraction"),
          0.0};
  p.sigma_tilde = u.to_si(steady(run, "stress_xy").mean, dim::stress) / sigma_0_si(run);
  return p;
}

}  // namespace

TEST_CASE("a Stokes-rescaled run is the run at s times the rate with s times the force scales", "[physics][units]") {
  // 7 /s to strain 3 needs 2.6 million fluid steps; run.max_steps = 3000 makes it s = 859 times faster.
  Run rescaled = test::make_run(kScene, {"domain.shear_rate=7 /s"});
  const Units& u = rescaled.simulation().units();
  const double s = u.stokes_scale();
  const double steps_physical = 3.0 / (7.0 * u.dt());
  CHECK(s == Approx(steps_physical / 3000.0).epsilon(1e-12));
  CHECK(rescaled.simulation().clock().total_steps == 3000);
  CHECK_THAT(rescaled.describe(), Catch::Contains("Stokes rescaling") &&
                                      Catch::Contains("modules.critical_load.force (x s)") &&
                                      Catch::Contains("modules.repulsion.c0 (x s)") &&
                                      Catch::Contains("modules.friction_luding.stiffness (x s)") &&
                                      Catch::Contains("domain.shear_rate (x s)"));

  // The same run written out by hand: rate and force scales times s, no bound.
  Run by_hand = test::make_run(kScene, {"domain.shear_rate=" + test::num(7.0 * s) + " /s", "run={strain: 3}",
                                        "modules.critical_load.force=" + test::num(1e-10 * s) + " N",
                                        "modules.repulsion.c0=" + test::num(1e-16 * s) + " J",
                                        "modules.friction_luding.stiffness=" + test::num(0.25 * s) + " N/m"});
  REQUIRE_FALSE(by_hand.simulation().units().stokes_rescaled());
  REQUIRE(by_hand.simulation().clock().total_steps == 3000);
  for (int step = 0; step < 200; ++step) rescaled.step(), by_hand.step();

  const auto& a = rescaled.simulation().bodies();
  const auto& b = by_hand.simulation().bodies();
  double worst = 0.0;  // the two differ only by the rounding of the converted inputs
  for (std::size_t i = 0; i < a.size(); ++i) worst = std::max(worst, (a.position[i] - b.position[i]).norm());
  CHECK(worst < 1e-9);

  // Outputs are physical: stresses / s, times x s, viscosities as they are.
  const Units& v = by_hand.simulation().units();
  const double stress_lattice = rescaled.simulation().timeseries().find("stress_xy")->values.back();
  CHECK(u.to_si(stress_lattice, dim::stress) == Approx(v.to_si(stress_lattice, dim::stress) / s).epsilon(1e-12));
  CHECK(u.to_si(200.0, dim::time) == Approx(v.to_si(200.0, dim::time) * s).epsilon(1e-12));
  CHECK(u.to_si(0.1, dim::dynamic_viscosity) == Approx(v.to_si(0.1, dim::dynamic_viscosity)).epsilon(1e-14));
  CHECK(u.to_si(std::abs(rescaled.simulation().domain().shear_rate()), dim::rate) == Approx(7.0).epsilon(1e-12));
}

TEST_CASE("run.max_steps leaves a short run alone and refuses a run given in steps", "[units][config]") {
  Run short_run = test::make_run(kScene, {"domain.shear_rate=7 /s", "run={strain: 3, max_steps: 3000000}"});
  CHECK_FALSE(short_run.simulation().units().stokes_rescaled());
  CHECK_THROWS_WITH(test::make_run(kScene, {"run={steps: 10, max_steps: 5}"}),
                    Catch::Contains("run.max_steps") && Catch::Contains("time or strain"));
}

TEST_CASE("critical-load shear thickening at phi = 0.56", "[physics][slow]") {
  // Physical rates 7 and 20 /s, both in 3000 fluid steps at the same simulated rate (St = 0.1).
  const Point low = run_to_end({"domain.shear_rate=7 /s"});
  const Point high = run_to_end({"domain.shear_rate=20 /s"});
  INFO("low:  sigma_tilde " << low.sigma_tilde << ", eta_r " << low.eta_r.mean << " +- " << low.eta_r.error << ", f "
                            << low.f.mean);
  INFO("high: sigma_tilde " << high.sigma_tilde << ", eta_r " << high.eta_r.mean << " +- " << high.eta_r.error << ", f "
                            << high.f.mean);
  // The rates bracket the window sigma_tilde = 0.3 ... 10 (measured: 0.31 and 11).
  REQUIRE(low.sigma_tilde < 0.4);
  REQUIRE(high.sigma_tilde > 8.0);
  // eta_r rises more than twofold (measured: 14.6 +- 0.9 to 189 +- 37, a factor 13).
  CHECK(high.eta_r.mean - 2.0 * high.eta_r.error > 2.0 * (low.eta_r.mean + 2.0 * low.eta_r.error));
  // f from near 0 towards 1: exp(-1.45 / sigma_tilde) = 0.008 and 0.87 (measured: 0.003 and 0.70).
  CHECK(low.f.mean < std::exp(-1.45 / low.sigma_tilde) + 0.05);
  CHECK(high.f.mean > 0.5);
  CHECK(high.f.mean < 1.0);

  // The Stokes limit: half the scale (St = 0.05) gives the same rheology within its errors
  // (measured: eta_r 15.6 +- 0.9, mu 0.619 against 0.607).
  const Point slower = run_to_end({"domain.shear_rate=7 /s", "run.max_steps=6000"});
  INFO("slower: eta_r " << slower.eta_r.mean << " +- " << slower.eta_r.error << ", mu " << slower.mu.mean);
  CHECK(std::abs(slower.eta_r.mean - low.eta_r.mean) < 3.0 * std::hypot(slower.eta_r.error, low.eta_r.error));
  CHECK(std::abs(slower.mu.mean - low.mu.mean) < 3.0 * std::hypot(slower.mu.error, low.mu.error));
}
