// Stress-controlled shear (domain.shear_stress; framework/sim/ShearControl.hpp).
// References: a Newtonian fluid at an imposed shear stress sigma flows at
// sigma / eta (plane Couette flow); a suspension at the mean stress of a
// rate-imposed run returns that run's rate, and its eta_r, within their
// combined standard errors (on the branch where sigma grows with the rate,
// Mari et al., PNAS 112, 15326, 2015). The Lees-Edwards offset and the
// strain stay continuous when the rate changes.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <limits>

#include "framework/core/BlockAverage.hpp"
#include "framework/core/Domain.hpp"
#include "tests/support/TestSupport.hpp"

using namespace oobleck;

using test::steady;

TEST_CASE("the image offset and the strain stay continuous when the shear rate changes", "[unit][shear_control]") {
  Domain d({16, 8, 4}, {"periodic", "lees_edwards", "periodic"}, 1e-3, 2.0);
  // offset(t) = offset_0 + U t with U = rate L_y, until the change at t = 100
  CHECK(d.image_shift(100.0) == Approx(2.0 + 1e-3 * 8 * 100.0).epsilon(1e-14));
  d.set_shear_rate(4e-3, 100.0);
  CHECK(d.image_shift(100.0) == Approx(2.8).epsilon(1e-14));
  CHECK(d.image_shift(150.0) == Approx(2.8 + 4e-3 * 8 * 50.0).epsilon(1e-14));
  CHECK(d.strain(150.0) == Approx(1e-3 * 100.0 + 4e-3 * 50.0).epsilon(1e-14));
  CHECK(d.image_velocity() == Approx(4e-3 * 8));
  // through the top the image is displaced by the offset of the moment
  Eigen::Vector3d x(3.0, 8.5, 1.0), v(0.0, 0.0, 0.0);
  d.wrap(x, v, 150.0);
  CHECK(x.x() == Approx(16.0 + 3.0 - 4.4).epsilon(1e-14));  // x - offset, back into [0, L_x)
  CHECK(x.y() == Approx(0.5).epsilon(1e-14));
  CHECK(v.x() == Approx(-4e-3 * 8).epsilon(1e-14));
}

TEST_CASE("a Newtonian fluid at an imposed shear stress flows at sigma / eta", "[physics][shear_control][lbm]") {
  // The control starts at twice the rate and must settle within 0.5 % by
  // strain 0.5 (steady state within a few tenths of a strain).
  const std::string scenario = GENERATE("validation/lees_edwards_couette.yaml", "validation/couette_walls.yaml");
  INFO(scenario);
  const double eta = (1.1 - 0.5) / 3.0, expected = 1e-4;
  Run run = test::make_run(scenario, {"domain.shear_stress=" + std::to_string(eta * expected), "domain.shear_rate=2e-4",
                                      "run={strain: 0.5}", "modules.observers.every=100"});
  run.execute();
  const Simulation& sim = run.simulation();
  CHECK(sim.domain().strain(sim.clock().time()) == Approx(0.5).epsilon(1e-3));
  CHECK(sim.domain().shear_rate() == Approx(expected).epsilon(5e-3));
  CHECK(sim.timeseries().find("stress_xy")->values.back() == Approx(eta * expected).epsilon(5e-3));
}

TEST_CASE("a suspension at the mean stress of a rate-imposed run returns its rate and eta_r",
          "[physics][shear_control][stokes_drag][heavy]") {
  // The quick-start suspension (phi = 0.40, sigma / sigma_0 ~ 100, friction
  // active) without the lattice, to strain 4 (steady from strain 1).
  const std::vector<std::string> keys = {"run={strain: 4}", "modules.observers.discard_strain=1"};
  Run imposed_rate = test::make_run("quickstart.yaml", keys, "stokes_drag");
  imposed_rate.execute();
  const Units& u = imposed_rate.simulation().units();
  const BlockAverage sigma = steady(imposed_rate, "sigma_shear"), eta_r = steady(imposed_rate, "eta_r");
  const double rate = imposed_rate.simulation().domain().shear_rate();

  std::vector<std::string> stress_keys = keys;
  stress_keys.push_back("domain.shear_stress=" + std::to_string(u.to_si(sigma.mean, dim::stress)) + " Pa");
  Run imposed_stress = test::make_run("quickstart.yaml", stress_keys, "stokes_drag");
  imposed_stress.execute();
  const BlockAverage followed = steady(imposed_stress, "shear_rate"), eta_r_followed = steady(imposed_stress, "eta_r");
  const BlockAverage sigma_held = steady(imposed_stress, "sigma_shear");
  INFO("rate " << followed.mean << " +- " << followed.error << " against " << rate);
  INFO("eta_r " << eta_r_followed.mean << " +- " << eta_r_followed.error << " against " << eta_r.mean << " +- "
                << eta_r.error);
  INFO("sigma " << sigma_held.mean << " +- " << sigma_held.error << " against " << sigma.mean);
  CHECK(std::abs(followed.mean - rate) < 2.0 * followed.error);
  CHECK(std::abs(eta_r_followed.mean - eta_r.mean) < 2.0 * std::hypot(eta_r.error, eta_r_followed.error));
  CHECK(std::abs(sigma_held.mean - sigma.mean) < 2.0 * std::hypot(sigma.error, sigma_held.error));
}

TEST_CASE("a dilute suspension at an imposed stress gives the eta_r of its rate-imposed run",
          "[physics][shear_control][lbm][heavy]") {
  // The quick-start box on the lattice at phi = 0.05 (six spheres, nearly
  // Einstein's 1 + 2.5 phi): a stress-imposed run at the rate-imposed run's
  // mean stress returns its rate and eta_r within two combined errors.
  const std::vector<std::string> keys = {"modules.shape_clumps.packing.volume_fraction=0.05", "run={strain: 3}",
                                         "modules.observers.discard_strain=1"};
  Run imposed_rate = test::make_run("quickstart.yaml", keys);
  imposed_rate.execute();
  const Units& u = imposed_rate.simulation().units();
  const BlockAverage sigma = steady(imposed_rate, "sigma_shear"), eta_r = steady(imposed_rate, "eta_r");
  const double rate = imposed_rate.simulation().domain().shear_rate();
  std::vector<std::string> stress_keys = keys;
  stress_keys.push_back("domain.shear_stress=" + test::num(u.to_si(sigma.mean, dim::stress)) + " Pa");
  Run imposed_stress = test::make_run("quickstart.yaml", stress_keys);
  imposed_stress.execute();
  const BlockAverage followed = steady(imposed_stress, "shear_rate"), eta_r_followed = steady(imposed_stress, "eta_r");
  INFO("rate " << followed.mean << " +- " << followed.error << " against " << rate << "; eta_r " << eta_r_followed.mean
               << " +- " << eta_r_followed.error << " against " << eta_r.mean << " +- " << eta_r.error);
  CHECK(eta_r.mean == Approx(1.0 + 2.5 * 0.05).epsilon(0.05));  // dilute: near Einstein's
  CHECK(std::abs(followed.mean - rate) < 2.0 * followed.error);
  CHECK(std::abs(eta_r_followed.mean - eta_r.mean) < 2.0 * std::hypot(eta_r.error, eta_r_followed.error));
}

TEST_CASE("the shear control neither runs away nor rings up over strain 10", "[physics][shear_control][slow]") {
  // The quick-start suspension at sigma_tilde = sigma / sigma_0 about 100
  // and 1 (sigma_0 = 0.34 Pa), the rate started 30 % off the one it settles
  // at. Stable: the rate stays inside a factor 3 of its mean, the stress
  // averages to the target within 5 % over strain 2 to 10, and the spread of
  // ln(rate) within each unit of strain does not grow: its least-squares
  // trend over strains 1 to 10 adds less than its median (a ringing control
  // grows it exponentially). The spread itself is the suspension's: at
  // sigma_tilde = 100 it is about 0.1, with excursions to 0.2 where a
  // frictional network forms and lets go.
  const auto [stress, start] = GENERATE(table<double, std::string>({{41.5, "4200 /s"}, {0.34, "70 /s"}}));
  INFO("sigma = " << stress << " Pa, starting at " << start);
  Run run = test::make_run("quickstart.yaml", {"domain.shear_stress=" + std::to_string(stress) + " Pa",
                                               "domain.shear_rate=" + start, "run={strain: 10, max_steps: 10000}",
                                               "modules.observers.every=10"});
  run.execute();
  const Timeseries& ts = run.simulation().timeseries();
  const Units& u = run.simulation().units();
  const auto& rate = ts.find("shear_rate")->values;
  const auto& strain = ts.find("strain")->values;
  const auto& sigma = ts.find("stress_xy")->values;
  std::vector<double> log_rate(rate.size());
  std::transform(rate.begin(), rate.end(), log_rate.begin(), [](double r) { return std::log(r); });
  double log_sum = 0.0, sigma_sum = 0.0;
  int late = 0;
  for (std::size_t k = 0; k < rate.size(); ++k)
    if (strain[k] >= 2.0) log_sum += log_rate[k], sigma_sum += sigma[k], ++late;
  const test::Ringing spread = test::ringing(strain, log_rate, 1, 10);
  REQUIRE(spread.fewest_samples > 10);
  const double mean_rate = std::exp(log_sum / late);
  INFO("ln(rate) spread per unit strain: median " << spread.median << ", trend over the run " << spread.trend);
  CHECK(spread.trend < spread.median);
  CHECK(u.to_si(sigma_sum / late, dim::stress) == Approx(stress).epsilon(0.05));
  bool bounded = true;
  for (double r : rate) bounded = bounded && r > mean_rate / 3.0 && r < 3.0 * mean_rate;
  CHECK(bounded);
  CHECK(run.simulation().domain().strain(run.simulation().clock().time()) == Approx(10.0).epsilon(1e-3));
}

TEST_CASE("domain.sigma_tilde imposes sigma_tilde sigma_0, and is refused where sigma_0 is unknown",
          "[unit][shear_control]") {
  // The quick start's onset stress sigma_0 = F_CL / (6 pi R^2) (its units
  // report): sigma_tilde = 10 must give the target of shear_stress = 10 sigma_0.
  Run reduced = test::make_run("quickstart.yaml", {"domain.sigma_tilde=10"});
  const Simulation& sim = reduced.simulation();
  const double sigma_0 = sim.units().to_si(test::onset_stress(reduced), dim::stress);
  Run direct = test::make_run("quickstart.yaml", {"domain.shear_stress=" + test::num(10.0 * sigma_0) + " Pa"});
  REQUIRE(sim.domain().imposed_stress());
  CHECK(*sim.domain().imposed_stress() == Approx(*direct.simulation().domain().imposed_stress()).epsilon(1e-12));
  CHECK_THROWS_WITH(test::make_run("quickstart.yaml", {"domain.sigma_tilde=10", "domain.shear_stress=1 Pa"}),
                    Catch::Contains("sigma_tilde") && Catch::Contains("shear_stress"));
  CHECK_THROWS_WITH(test::make_run("quickstart.yaml", {"domain.sigma_tilde=-1"}), Catch::Contains("sigma_tilde"));
  CHECK_THROWS_WITH(test::make_run("quickstart.yaml", {"domain.sigma_tilde=10"}, "coulomb"),
                    Catch::Contains("sigma_tilde") && Catch::Contains("critical_load"));
}

TEST_CASE("on the stable branch a stress-imposed run returns the rate of a rate-imposed one, below and above sigma_0",
          "[physics][shear_control][stokes_drag][slow]") {
  // The paper's system without the lattice (base.yaml and
  // stress_controlled.yaml, variant stokes_drag) in a 48 x 32 x 48 um box
  // (about 150 spheres) at phi = 0.56, mu_m = 0.5, strain 5 (steady from 1):
  // at 1 /s, below the onset stress sigma_0, and at 30 /s, above it, a run
  // at the rate-imposed run's mean sigma_tilde returns its rate and eta_r
  // within two combined errors (the stable branch, Mari et al. 2015). The
  // rate's combined error holds the target's own: the rate-imposed mean
  // stress is uncertain by its error, which moves the rate that gives it by
  // as much relatively where sigma grows at least as the rate (n >= 1).
  // Above sigma_0 this box's stress bursts make that error a third of the
  // mean (measured: sigma_tilde 36.8 +- 12.0, the rate followed 1.33 +- 0.15
  // times the imposed one, eta_r 367 +- 59 against 402 +- 132; below,
  // sigma_tilde 0.067 +- 0.003, rate 0.927 +- 0.044 times, eta_r 24.8 +- 1.6
  // against 22.1 +- 0.9).
  const std::string rate = GENERATE(std::string("1/s"), std::string("30/s"));
  INFO("rate-imposed at " << rate);
  const std::vector<std::string> box = {"domain.cells=[48, 32, 48]"};
  std::vector<std::string> rate_keys = box;
  rate_keys.push_back("domain.shear_rate=" + rate);
  Run imposed_rate = test::make_run("paper/base.yaml", rate_keys, "stokes_drag");
  imposed_rate.execute();
  const BlockAverage eta_r = steady(imposed_rate, "eta_r"), sigma_tilde = test::steady_sigma_tilde(imposed_rate);
  const double imposed = imposed_rate.simulation().domain().shear_rate();
  std::vector<std::string> stress_keys = rate_keys;
  stress_keys.push_back("domain.sigma_tilde=" + test::num(sigma_tilde.mean));
  Run imposed_stress = test::make_run("paper/stress_controlled.yaml", stress_keys, "stokes_drag");
  imposed_stress.execute();
  const BlockAverage followed = steady(imposed_stress, "shear_rate"), eta_r_followed = steady(imposed_stress, "eta_r");
  INFO("sigma_tilde " << sigma_tilde.mean << " +- " << sigma_tilde.error << "; rate " << followed.mean << " +- "
                      << followed.error << " against " << imposed << "; eta_r " << eta_r_followed.mean << " +- "
                      << eta_r_followed.error << " against " << eta_r.mean << " +- " << eta_r.error);
  CHECK((rate == "1/s" ? sigma_tilde.mean < 1.0 : sigma_tilde.mean > 1.0));
  CHECK(std::abs(followed.mean - imposed) <
        2.0 * std::hypot(followed.error, imposed * sigma_tilde.error / sigma_tilde.mean));
  CHECK(std::abs(eta_r_followed.mean - eta_r.mean) < 2.0 * std::hypot(eta_r.error, eta_r_followed.error));
}

TEST_CASE("at an imposed stress the flow curve of discontinuous thickening is S-shaped",
          "[physics][shear_control][stokes_drag][slow]") {
  // The lattice-free medium of the paper's system at phi = 0.56 with
  // mu_m = 1 in a 64^3 um box (542 spheres), each run to strain 5 (steady
  // from strain 1), as the campaigns s_curve_stress_64 and s_curve_rate_64
  // run it (each run on two threads; about an hour and a half on two cores).
  // Across the onset of friction, sigma_tilde = 0.3 .. 16, the rate that
  // the imposed stress holds rises, falls over a range of stress by more
  // than two combined standard errors, and rises again above it: the
  // S-shaped flow curve of the critical-load model (Mari, Seto, Morris &
  // Denn, PRE 91, 052302, 2015). Rate control at the two rates of that
  // falling range cannot hold it: its stress does not rise as the rate
  // falls. (At sigma_tilde = 32 this box jams.)
  const test::OpenMPThreads two(2);
  const std::vector<std::string> box = {"domain.cells=[64, 64, 64]", "modules.friction_luding.mu=1",
                                        "modules.shape_clumps.packing.volume_fraction=0.56"};
  const std::vector<double> stresses = {0.3, 1, 2, 4, 8, 16};
  std::vector<BlockAverage> rates;
  for (double sigma_tilde : stresses) {
    std::vector<std::string> keys = box;
    keys.push_back("domain.sigma_tilde=" + test::num(sigma_tilde));
    // each run starts near the rate it holds (the Stokes rescaling follows the start)
    keys.push_back(sigma_tilde < 1 ? "domain.shear_rate=5/s" : "domain.shear_rate=10/s");
    Run run = test::make_run("paper/stress_controlled.yaml", keys, "stokes_drag");
    run.execute();
    const Units& u = run.simulation().units();
    const BlockAverage r = steady(run, "shear_rate");
    rates.push_back({u.to_si(r.mean, dim::rate), u.to_si(r.error, dim::rate), r.samples});
    UNSCOPED_INFO("sigma_tilde " << sigma_tilde << ": rate " << rates.back().mean << " +- " << rates.back().error
                                 << " /s");
  }
  // the falling range: the pair k < m whose drop in rate is the most combined errors
  std::size_t k = 0, m = 1;
  double drop = -std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < rates.size(); ++i)
    for (std::size_t j = i + 1; j < rates.size(); ++j) {
      const double d = (rates[i].mean - rates[j].mean) / std::hypot(rates[i].error, rates[j].error);
      if (d > drop) drop = d, k = i, m = j;
    }
  INFO("falling from sigma_tilde " << stresses[k] << " to " << stresses[m] << ": " << drop << " combined errors");
  CHECK(drop > 2.0);
  REQUIRE(k > 0);  // the lower branch: the rate rises up to the falling range
  CHECK(rates[k].mean - rates[0].mean > 2.0 * std::hypot(rates[k].error, rates[0].error));
  // the upper branch: above the falling range the rate rises again
  const BlockAverage& top = rates.back();
  CHECK(top.mean - rates[m].mean > 2.0 * std::hypot(top.error, rates[m].error));

  std::vector<BlockAverage> imposed;  // sigma_tilde at the rates of k and m
  for (std::size_t at : {k, m}) {
    std::vector<std::string> keys = box;
    keys.push_back("domain.shear_rate=" + test::num(rates[at].mean) + "/s");
    Run run = test::make_run("paper/base.yaml", keys, "stokes_drag");
    run.execute();
    imposed.push_back(test::steady_sigma_tilde(run));
    UNSCOPED_INFO("rate " << rates[at].mean << " /s imposed: sigma_tilde " << imposed.back().mean << " +- "
                          << imposed.back().error);
  }
  CHECK(imposed[1].mean - imposed[0].mean < 2.0 * std::hypot(imposed[0].error, imposed[1].error));
  CHECK(stresses[m] - imposed[1].mean > 2.0 * imposed[1].error);
}
