// Pressure-imposed shear (domain.pressure; framework/sim/PressureControl.hpp).
// References: a pressure-imposed run holds its mean particle pressure at the
// target, and a volume-imposed run at its mean volume fraction gives the
// same pressure and macroscopic friction within their combined standard
// errors (the equivalence of the two ensembles behind mu(I_v) and phi(I_v),
// Boyer, Guazzelli & Pouliquen, PRL 107, 188301, 2011). The box's height,
// its images and the imposed dilation flow are continuous; a restart is bit
// for bit; bad settings are refused naming the key.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstring>

#include "framework/core/BlockAverage.hpp"
#include "framework/core/Domain.hpp"
#include "framework/core/Error.hpp"
#include "tests/support/TestSupport.hpp"

using namespace oobleck;

namespace {

/// The quick-start suspension without the lattice (coupling_stokes_drag).
Run lattice_free(const std::vector<std::string>& keys) {
  return test::make_run("quickstart.yaml", keys, "stokes_drag");
}

template <class T>
bool same_bytes(const std::vector<T>& a, const std::vector<T>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0;
}

}  // namespace

TEST_CASE("a box whose height changes keeps its image offset, its strain and the flow across its y faces",
          "[unit][pressure_control]") {
  Domain d({16, 8, 4}, {"periodic", "lees_edwards", "periodic"}, 1e-3, 2.0);
  d.set_height(10.0, 100.0);  // offset 2 + 1e-3 * 8 * 100 at the change, U = 1e-3 * 10 after it
  CHECK(d.image_shift(100.0) == Approx(2.8).epsilon(1e-14));
  CHECK(d.image_shift(150.0) == Approx(2.8 + 1e-3 * 10 * 50.0).epsilon(1e-14));
  CHECK(d.strain(150.0) == Approx(1e-3 * 150.0).epsilon(1e-14));
  CHECK(d.length().y() == 10.0);
  CHECK(d.volume() == Approx(16.0 * 10.0 * 4.0));
  // the dilation: the imposed flow u_y = rate (y - L_y / 2), the image above moving at rate L_y
  d.set_dilation_rate(2e-4);
  CHECK(d.imposed_flow({1.0, 9.0, 0.0}).y() == Approx(2e-4 * 4.0).epsilon(1e-14));
  Eigen::Vector3d image_velocity;
  const Eigen::Vector3d across = d.separation({1.0, 0.5, 1.0}, {1.0, 9.5, 1.0}, 150.0, &image_velocity);
  CHECK(across.y() == Approx(-1.0).epsilon(1e-14));
  CHECK(image_velocity.y() == Approx(-2e-4 * 10.0).epsilon(1e-14));
  // a body leaving through the top keeps its velocity relative to the imposed flow
  Eigen::Vector3d x(3.0, 10.5, 1.0), v = d.imposed_flow(x);
  d.wrap(x, v, 150.0);
  CHECK(x.y() == Approx(0.5).epsilon(1e-14));
  CHECK((v - d.imposed_flow(x)).norm() == Approx(0.0).margin(1e-15));
}

TEST_CASE("a pressure-imposed suspension holds its pressure, and a volume-imposed one at its phi gives P and mu",
          "[physics][pressure_control][stokes_drag][heavy]") {
  // The quick-start suspension (from phi = 0.40, sigma_tilde ~ 100) without
  // the lattice at P = 40 Pa, to strain 6 (steady from strain 2): it
  // compresses to about phi = 0.44. The same suspension packed at that mean
  // phi, volume imposed, gives P and mu within two combined standard errors.
  const std::vector<std::string> keys = {"run={strain: 6}", "modules.observers.discard_strain=2"};
  std::vector<std::string> pressure_keys = keys;
  pressure_keys.push_back("domain.pressure=40 Pa");
  Run imposed_pressure = lattice_free(pressure_keys);
  imposed_pressure.execute();
  const Units& u = imposed_pressure.simulation().units();
  const BlockAverage phi = test::steady(imposed_pressure, "phi"), P = test::steady(imposed_pressure, "P");
  const BlockAverage mu = test::steady(imposed_pressure, "mu");
  const double target = u.to_lattice(40.0, dim::stress);
  INFO("phi " << phi.mean << " +- " << phi.error << "; P " << P.mean << " +- " << P.error << " against " << target);
  CHECK(phi.mean > 0.41);  // it did compress
  CHECK(std::abs(P.mean - target) < 2.0 * P.error);

  std::vector<std::string> volume_keys = keys;
  volume_keys.push_back("modules.shape_clumps.packing.volume_fraction=" + std::to_string(phi.mean));
  Run imposed_volume = lattice_free(volume_keys);
  imposed_volume.execute();
  const BlockAverage P_volume = test::steady(imposed_volume, "P"), mu_volume = test::steady(imposed_volume, "mu");
  INFO("volume imposed: P " << P_volume.mean << " +- " << P_volume.error << ", mu " << mu_volume.mean << " +- "
                            << mu_volume.error << " against " << mu.mean << " +- " << mu.error);
  CHECK(std::abs(P_volume.mean - P.mean) < 2.0 * std::hypot(P.error, P_volume.error));
  CHECK(std::abs(mu_volume.mean - mu.mean) < 2.0 * std::hypot(mu.error, mu_volume.error));
}

TEST_CASE("the pressure control neither runs away nor rings up over strain 10",
          "[physics][pressure_control][stokes_drag][slow]") {
  // The quick-start suspension without the lattice at sigma_tilde about 100
  // (6000 /s) and about 1 (70 /s), each at a pressure that compresses it
  // from phi = 0.40, to 0.44 and 0.47. Stable: from strain 2 on, phi stays
  // within 0.05 of its mean and P averages to its target within 10 %; the
  // spread of phi within each unit of strain does not grow: its least-
  // squares trend over strains 1 to 10 adds less than its median.
  const auto [pressure, rate] = GENERATE(table<double, std::string>({{40.0, "6000 /s"}, {0.5, "70 /s"}}));
  INFO("P = " << pressure << " Pa at " << rate);
  Run run = lattice_free({"domain.pressure=" + test::num(pressure) + " Pa", "domain.shear_rate=" + rate,
                          "run={strain: 10, max_steps: 10000}", "modules.observers.every=10",
                          "modules.observers.discard_strain=2"});
  run.execute();
  const Timeseries& ts = run.simulation().timeseries();
  const auto& phi = ts.find("volume_fraction")->values;
  std::vector<double> strain;  // at the imposed rate, strain = rate t
  for (long step : ts.steps()) strain.push_back(run.simulation().domain().strain(static_cast<double>(step)));
  const test::Ringing spread = test::ringing(strain, phi, 1, 10);
  REQUIRE(spread.fewest_samples > 10);
  const BlockAverage phi_mean = test::steady(run, "phi"), P = test::steady(run, "P");
  const double target = run.simulation().units().to_lattice(pressure, dim::stress);
  INFO("phi " << phi_mean.mean << " +- " << phi_mean.error << ", spread per unit strain: median " << spread.median
              << ", trend " << spread.trend << "; P " << P.mean << " +- " << P.error << " against " << target);
  CHECK(phi_mean.mean > 0.41);  // it did compress
  CHECK(spread.trend < spread.median);
  CHECK(P.mean == Approx(target).epsilon(0.10));
  bool bounded = true;
  for (std::size_t k = 0; k < phi.size(); ++k)
    bounded = bounded && (strain[k] < 2.0 || std::abs(phi[k] - phi_mean.mean) < 0.05);
  CHECK(bounded);
  CHECK(run.simulation().domain().strain(run.simulation().clock().time()) == Approx(10.0).epsilon(1e-3));
}

TEST_CASE("a pressure-imposed run restarts bit for bit", "[restart][pressure_control]") {
  const test::OpenMPThreads two(2);
  const std::vector<std::string> keys = {"run={steps: 400}", "output.checkpoint_every=0",
                                         "modules.observers.every=20", "domain.pressure=80 Pa"};
  Run straight = lattice_free(keys);
  for (int s = 0; s < 400; ++s) straight.step();
  const auto checkpoint = test::scratch_dir() / "pressure_bit_for_bit.checkpoint";
  {
    Run first = lattice_free(keys);
    for (int s = 0; s < 200; ++s) first.step();
    first.save_checkpoint(checkpoint);
  }
  Run resumed = lattice_free(keys);
  resumed.restore_checkpoint(checkpoint);
  for (int s = 0; s < 200; ++s) resumed.step();
  const Simulation& a = straight.simulation();
  const Simulation& b = resumed.simulation();
  CHECK(a.domain().length().y() != 32.0);  // the box did move
  CHECK(a.domain().length().y() == b.domain().length().y());
  CHECK(a.domain().dilation_rate() == b.domain().dilation_rate());
  CHECK(a.domain().image_shift(a.clock().time()) == b.domain().image_shift(b.clock().time()));
  CHECK(same_bytes(a.bodies().position, b.bodies().position));
  CHECK(same_bytes(a.bodies().velocity, b.bodies().velocity));
  CHECK(same_bytes(a.contact_store().history_values, b.contact_store().history_values));
  for (const auto& column : a.timeseries().columns()) {
    if (column.name.starts_with("wall_time.")) continue;
    INFO(column.name);
    CHECK(same_bytes(column.values, b.timeseries().find(column.name)->values));
  }
}

TEST_CASE("bad pressure-control settings are refused naming the key", "[unit][pressure_control]") {
  const auto refused = [](const std::vector<std::string>& keys, const std::string& variant) {
    try {
      test::make_run("quickstart.yaml", keys, variant);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  CHECK_THAT(refused({"domain.pressure=40 Pa"}, "lattice"),
             Catch::Contains("domain.pressure") && Catch::Contains("lattice") && Catch::Contains("stokes_drag"));
  CHECK_THAT(refused({"domain.pressure=-1 Pa"}, "stokes_drag"), Catch::Contains("pressure"));
  CHECK_THAT(refused({"domain.pressure=0 Pa"}, "stokes_drag"), Catch::Contains("pressure"));
  CHECK_THAT(refused({"pressure_control.gain=0.1"}, "stokes_drag"),
             Catch::Contains("pressure_control") && Catch::Contains("domain.pressure"));
  CHECK_THAT(refused({"domain.pressure=40 Pa", "pressure_control.gain=-1"}, "stokes_drag"), Catch::Contains("gain"));
  CHECK_THAT(refused({"domain.pressure=40 Pa", "domain.boundary.y=walls"}, "stokes_drag"),
             Catch::Contains("pressure") && Catch::Contains("periodic"));
}
