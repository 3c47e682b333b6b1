// Free bodies moving with the fluid (shape_clumps + coupling_nt).
//  - A neutrally buoyant sphere in simple shear u_x = shear_rate y turns at
//    omega_z = -shear_rate / 2 (Jeffery 1922; the Stokes limit, Re_p << 1).
//  - Crossing a Lees-Edwards plane leaves its velocity relative to the imposed
//    shear continuous: no kick at the plane.
//  - A sphere settling under a force F in a periodic box, the fluid carrying
//    the opposite force, moves relative to the fluid at the superficial speed
//    |U| = F / ((1 - phi) 6 pi eta a K(phi)), K the simple-cubic-array drag of
//    Sangani & Acrivos (Int. J. Multiphase Flow 8, 343, 1982, their eq. 4.10):
//    K = 1 / (1 - 1.7601 phi^1/3 + phi - 1.5593 phi^2 + 3.9799 phi^8/3 - 3.0734 phi^10/3),
//    with the SC1/B1 coupling whose drag matches Zick & Homsy within 3% (test_coupling.cpp).
#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>

#include "framework/fluid/Fields.hpp"
#include "tests/support/TestSupport.hpp"

using namespace oobleck;

TEST_CASE("a free sphere in shear turns at half the shear rate", "[physics][coupling]") {
  Run run = test::make_run("validation/sphere_in_shear.yaml");
  for (int s = 0; s < 1500; ++s) run.step();
  const double ratio = run.simulation().bodies().angular_velocity[0].z() / (-0.5e-4);
  INFO("omega_z / (-shear_rate / 2) = " << ratio);
  CHECK(ratio == Approx(1.0).epsilon(0.01));
  CHECK(run.simulation().bodies().velocity[0].norm() < 1e-12);  // at the centre it stays put
}

TEST_CASE("a sphere crosses a Lees-Edwards plane without a kick", "[physics][coupling]") {
  // Pushed up through the top plane; the fluid carries the opposite force.
  Run run = test::make_run("validation/sphere_in_shear.yaml", {"modules.shape_clumps.bodies=[{position: [16, 29, 16]}]",
                                                               "modules.shape_clumps.body_force=[0, 0.028, 0]",
                                                               "modules.fluid_lbm.body_force=[0, -8.5449e-7, 0]"});
  const auto& b = run.simulation().bodies();
  const Domain& d = run.simulation().domain();
  double previous_peculiar = 0.0, previous_vy = 0.0, previous_y = b.position[0].y();
  double largest_elsewhere = 0.0, at_crossing = -1.0;
  for (int s = 0; s < 3000; ++s) {
    run.step();
    const double y = b.position[0].y(), peculiar = b.velocity[0].x() - d.shear_velocity(y), vy = b.velocity[0].y();
    const double change = std::max(std::abs(peculiar - previous_peculiar), std::abs(vy - previous_vy));
    if (y < previous_y - 16.0)
      at_crossing = change;
    else if (s > 300)
      largest_elsewhere = std::max(largest_elsewhere, change);
    previous_peculiar = peculiar, previous_vy = vy, previous_y = y;
  }
  INFO("velocity change at the crossing " << at_crossing << ", largest elsewhere " << largest_elsewhere);
  REQUIRE(at_crossing >= 0.0);  // it did cross
  CHECK(at_crossing <= largest_elsewhere);
  CHECK(std::abs(b.velocity[0].y() - 1.55e-3) < 1e-4);  // still settling upwards at its terminal speed
}

TEST_CASE("a sphere settles at the hindered Stokes speed of a periodic array", "[physics][coupling][heavy]") {
  const int N = 32;
  const double a = 4.0, F = 0.03, tau = 1.0, eta = (tau - 0.5) / 3.0;
  const double V = 4.0 / 3.0 * std::numbers::pi * a * a * a, cell = N * N * N, phi = V / cell;
  const double s = std::cbrt(phi);
  const double K =
      1.0 / (1.0 - 1.7601 * s + phi - 1.5593 * phi * phi + 3.9799 * std::pow(s, 8) - 3.0734 * std::pow(s, 10));
  const double expected = F / ((1.0 - phi) * 6.0 * std::numbers::pi * eta * a * K);
  Run run = test::make_run("validation/settling_sphere.yaml",
                           {"modules.fluid_lbm.body_force=[0, " + test::num(F / (cell - V)) + ", 0]",
                            "modules.shape_clumps.body_force=[0, " + test::num(-F) + ", 0]"});
  double superficial = 0.0, before = 1.0;
  for (int chunk = 0; chunk < 60 && std::abs(superficial - before) > 1e-5 * std::abs(superficial); ++chunk) {
    before = superficial;
    for (int i = 0; i < 500; ++i) run.step();
    const fluid::FluidTotals t = fluid::fluid_totals(run.simulation().lattice());
    // Superficial velocity of the fluid relative to the sphere: the all-cell mean minus V.
    superficial = t.momentum.y() / t.mass - run.simulation().bodies().velocity[0].y();
  }
  INFO("superficial relative speed " << superficial << " vs " << expected << " (K = " << K << ")");
  CHECK(superficial == Approx(expected).epsilon(0.03));
}

TEST_CASE("mapping a body anew only past remap_distance keeps its settling speed", "[physics][coupling]") {
  // The sphere of the test above, 1500 steps; mapped every step and only once it has moved 0.05 cells
  // (about every 30 steps at its speed). The lag of at most 0.05 dx in the solid's boundary changes
  // the speed by far less than the coupling's own error against Sangani & Acrivos (3 %).
  const int N = 32;
  const double F = 0.03, V = 4.0 / 3.0 * std::numbers::pi * 64.0, cell = N * N * N;
  auto speed = [&](const std::string& remap) {
    Run run = test::make_run("validation/settling_sphere.yaml",
                             {"modules.fluid_lbm.body_force=[0, " + test::num(F / (cell - V)) + ", 0]",
                              "modules.shape_clumps.body_force=[0, " + test::num(-F) + ", 0]",
                              "modules.coupling_nt.remap_distance=" + remap});
    for (int i = 0; i < 1500; ++i) run.step();
    return run.simulation().bodies().velocity[0].y();
  };
  const double every_step = speed("0"), lagged = speed("0.05");
  INFO("settling velocity " << every_step << " mapped every step, " << lagged << " with remap_distance 0.05");
  CHECK(lagged == Approx(every_step).epsilon(2e-3));
}

// Jeffery (1922): a spheroid of aspect ratio r in simple shear tumbles with
// period T = (2 pi / shear_rate)(r + 1/r); a rod of five overlapping spheres
// with length / diameter 3 is taken as r = 3. Starting across the flow, it is
// across the flow again, turned by pi, after T/2.
TEST_CASE("a rod-like clump tumbles with the Jeffery period of its aspect ratio", "[physics][coupling][slow]") {
  Run run = test::make_run("validation/jeffery_orbit.yaml");
  const auto& b = run.simulation().bodies();
  const double shear_rate = run.simulation().domain().shear_rate(), r = 3.0;
  const double expected = 2.0 * std::numbers::pi / shear_rate * (r + 1.0 / r);
  double turned = 0.0, previous = std::numbers::pi / 2;
  long half_period = -1;
  for (long s = 1; s <= 16000 && half_period < 0; ++s) {
    run.step();
    const Eigen::Vector3d axis = b.orientation[0] * Eigen::Vector3d::UnitX();
    const double angle = std::atan2(axis.y(), axis.x());
    double d = angle - previous;  // the rod is symmetric: angles are defined modulo pi
    while (d > std::numbers::pi / 2) d -= std::numbers::pi;
    while (d < -std::numbers::pi / 2) d += std::numbers::pi;
    turned += d, previous = angle;
    if (turned <= -std::numbers::pi) half_period = s;
  }
  INFO("half a tumble in " << half_period << " steps; period " << 2 * half_period << " vs " << expected);
  REQUIRE(half_period > 0);
  CHECK(2.0 * half_period == Approx(expected).epsilon(0.10));
  CHECK(std::abs((b.orientation[0] * Eigen::Vector3d::UnitX()).z()) < 0.05);  // it stayed in the shear plane
}

TEST_CASE("bodies packed to start with the shear stay with it from the first step", "[physics][coupling]") {
  // A torque- and force-free sphere in simple shear moves with the flow at its
  // centre and turns at omega_z = -shear_rate / 2 (Jeffery 1922), so bodies
  // started so (packing.motion: affine) in a fluid started in shear flow are
  // near their steady motion at once; started at rest they are dragged up
  // to it, in ~20 steps here (the Stokes time 2 a^2 / 9 nu; spin in a^2 / 15 nu).
  // At phi = 0.05 the neighbours' disturbances are a few percent (measured:
  // 1.7 % in velocity, 2.2 % in spin after 20 steps; from rest 76 % and 18 %).
  auto departure = [](const std::string& motion) {
    Run run =
        test::make_run("validation/dilute_suspension_shear.yaml", {"modules.shape_clumps.packing.motion=" + motion});
    const auto& b = run.simulation().bodies();
    const Domain& d = run.simulation().domain();
    const double rate = d.shear_rate(), a = 4.0;
    for (int s = 0; s < 20; ++s) run.step();
    double peculiar = 0.0, spin = 0.0;
    for (std::size_t i = 0; i < b.size(); ++i) {
      peculiar += (b.velocity[i] - Eigen::Vector3d(d.shear_velocity(b.position[i].y()), 0.0, 0.0)).norm() / (rate * a);
      spin += (b.angular_velocity[i] - Eigen::Vector3d(0.0, 0.0, -0.5 * rate)).norm() / (0.5 * rate);
    }
    return std::pair{peculiar / b.size(), spin / b.size()};
  };
  const auto [affine_velocity, affine_spin] = departure("affine");
  const auto [rest_velocity, rest_spin] = departure("rest");
  INFO("after 20 steps, mean |v - u_shear| / (shear_rate a): affine " << affine_velocity << ", at rest "
                                                                      << rest_velocity);
  INFO("mean |omega + shear_rate / 2| / (shear_rate / 2): affine " << affine_spin << ", at rest " << rest_spin);
  CHECK(affine_velocity < 0.05);
  CHECK(affine_spin < 0.05);
  CHECK(rest_velocity > 10 * affine_velocity);
}
