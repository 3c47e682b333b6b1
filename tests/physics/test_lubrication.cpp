// Lubrication: the Jeffrey & Onishi (1984) near-contact resistance less its
// lattice-resolved part (modules/lubrication/JeffreyOnishi.hpp), checked
// against independent limits, and the full two-sphere squeeze in the fluid
// against the exact resistance of Brenner (1961).
#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>

#include "framework/sim/Simulation.hpp"
#include "modules/lubrication/JeffreyOnishi.hpp"
#include "tests/support/TestSupport.hpp"

using namespace oobleck;
using contacts::PairState;

namespace {

constexpr double kPi = std::numbers::pi;

PairState pair(double ai, double aj, double gap) {
  PairState p;
  p.normal = Eigen::Vector3d(0.3, -0.4, 0.866).normalized();
  p.gap = gap;
  p.radius_i = ai;
  p.radius_j = aj;
  p.velocity.setZero();
  p.omega_i.setZero();
  p.omega_j.setZero();
  p.reduced_mass = 1.0;
  return p;
}

/// Force on each of two equal spheres approaching each other at U, over
/// 6 pi eta a U: Brenner (1961), free-surface series (the symmetry plane of
/// the approach is shear free), cosh(alpha) = 1 + h / (2a).
double brenner_approach(double gap_over_radius) {
  const double alpha = std::acosh(1.0 + 0.5 * gap_over_radius);
  double sum = 0.0;
  for (int n = 1; n < 4000; ++n) {
    const double m = n, k = 2 * m + 1;
    const double num = 4 * std::pow(std::cosh((m + 0.5) * alpha), 2) + k * k * std::pow(std::sinh(alpha), 2);
    const double den = 2 * std::sinh(k * alpha) - k * std::sinh(2 * alpha);
    if (!std::isfinite(num) || !std::isfinite(den)) break;
    const double term = m * (m + 1) / ((2 * m - 1) * (2 * m + 3)) * (num / den - 1);
    sum += term;
    if (std::abs(term) < 1e-16 * std::abs(sum)) break;
  }
  return 4.0 / 3.0 * std::sinh(alpha) * sum;
}

}  // namespace

TEST_CASE("the exact approach resistance has the known limits", "[physics][lubrication]") {
  // far: 1 + 3a/(2r) + 9a^2/(4r^2), r = 2a + h (method of reflections); near:
  // a/(2h) + (9/20) ln(a/h) + O(1) (Jeffrey & Onishi 1984, X11A - X12A)
  const double r = 2.0 + 40.0;
  CHECK(brenner_approach(40.0) == Approx(1 + 1.5 / r + 2.25 / (r * r)).epsilon(2e-4));
  const double near1 = brenner_approach(1e-3) - (0.5e3 + 0.45 * std::log(1e3));
  const double near2 = brenner_approach(1e-4) - (0.5e4 + 0.45 * std::log(1e4));
  CHECK(near1 == Approx(near2).margin(0.01));
}

TEST_CASE("lubrication vanishes continuously at its cutoff", "[physics][lubrication]") {
  for (bool linear : {true, false}) {
    const JeffreyOnishi law{1.0 / 6.0, 1.0, 1.0, 1.0, 1e-4, linear};
    PairState p = pair(4.0, 2.5, 1.0 - 1e-9);
    p.velocity = Eigen::Vector3d(1e-3, 2e-3, -1e-3);
    p.omega_i = Eigen::Vector3d(1e-3, 0, 2e-4);
    p.omega_j = Eigen::Vector3d(-3e-4, 1e-3, 0);
    const contacts::PairLoad at = law(p);
    p.gap = 0.5;
    const contacts::PairLoad inside = law(p);
    CHECK(at.force.norm() < 1e-8 * inside.force.norm());
    CHECK(at.torque_i.norm() < 1e-8 * inside.torque_i.norm());
    p.gap = 1.0;
    CHECK(law(p).force.norm() == 0.0);
  }
}

TEST_CASE("near a wall the terms reduce to Goldman, Cox & Brenner's", "[physics][lubrication]") {
  // Sphere i (a = 1) next to a sphere 1e7 times larger, i.e. a plane
  // (Goldman, Cox & Brenner, Chem. Eng. Sci. 22, 637, 1967):
  //   translation parallel: F = -6 pi eta a U (8/15) ln(a/h)
  //   rotation:             T = -8 pi eta a^3 Omega (2/5) ln(a/h),  F = 6 pi eta a^2 Omega (2/15) ln(a/h)
  //   normal approach:      F = -6 pi eta a^2 U / h
  const double eta = 0.2, h = 1e-6;
  const JeffreyOnishi law{eta, 1.0, 1.0, 1.0, 1e-12, false};  // constant subtraction: log(h_c/h) = ln(1/h)
  PairState p = pair(1.0, 1e7, h);
  p.normal = Eigen::Vector3d::UnitZ();  // the plane is above
  const double L = std::log(1.0 / h);
  p.velocity = Eigen::Vector3d(1.0, 0, 0);
  contacts::PairLoad load = law(p);
  CHECK(load.force.x() == Approx(-6 * kPi * eta * (8.0 / 15.0) * L).epsilon(2e-6));
  p.velocity = Eigen::Vector3d(0, 0, 1.0);
  load = law(p);
  CHECK(load.force.z() == Approx(-6 * kPi * eta / h).epsilon(1e-5));
  p.velocity.setZero();
  p.omega_i = Eigen::Vector3d(0, 1.0, 0);
  load = law(p);
  CHECK(load.torque_i.y() == Approx(-8 * kPi * eta * 0.4 * L).epsilon(2e-6));
  // rotating about y with the plane above, the contact point moves in +x: the force pushes -x
  CHECK(load.force.x() == Approx(-6 * kPi * eta * (2.0 / 15.0) * L).epsilon(2e-6));
}

TEST_CASE("a rigid motion of an unequal pair feels no singular lubrication", "[physics][lubrication]") {
  const double eta = 1.0 / 6.0, ai = 4.0, aj = 2.5, h = 1e-5;
  const JeffreyOnishi law{eta, 1.0, 1.0, 1.0, 1e-12, false};
  PairState p = pair(ai, aj, h);
  const Eigen::Vector3d omega(2e-3, -1e-3, 3e-3);
  const double d = ai + aj + h;
  p.omega_i = p.omega_j = omega;
  p.velocity = omega.cross(-d * p.normal);  // v_i - v_j = Omega x (x_i - x_j)
  const contacts::PairLoad rigid = law(p);
  // the same rotation of sphere i alone, for scale
  PairState alone = p;
  alone.omega_j.setZero();
  alone.velocity.setZero();
  const contacts::PairLoad one = law(alone);
  INFO("rigid: |F| " << rigid.force.norm() << ", |T_i| " << rigid.torque_i.norm() << "; one sphere turning: |F| "
                     << one.force.norm());
  CHECK(rigid.force.norm() < 1e-4 * one.force.norm());
  CHECK(rigid.torque_i.norm() < 1e-4 * one.torque_i.norm());
  CHECK(rigid.torque_j.norm() < 1e-4 * one.torque_j.norm());
  // the torques balance about the contact: T_i + T_j - d n x F = 0 (angular momentum)
  const contacts::PairLoad any = law(alone);
  const Eigen::Vector3d balance = any.torque_i + any.torque_j - d * p.normal.cross(any.force);
  CHECK(balance.norm() < 1e-4 * any.torque_i.norm());
}

TEST_CASE("lubrication between free spheres conserves momentum", "[physics][lubrication]") {
  // Two unequal free spheres without a fluid, approaching and sheared past
  // each other: the pair forces are equal and opposite, so the total
  // momentum stays what it was to round-off.
  Run run = test::make_run_text(
      "units: {tau: 1.0}\n"
      "domain: {cells: [40, 24, 24]}\n"
      "run: {steps: 1}\n"
      "modules:\n"
      "  shape_clumps:\n"
      "    placement: list\n"
      "    bodies: [{position: [14, 12, 12], radius: 4, velocity: [2e-3, 1e-3, 0]},\n"
      "             {position: [20.8, 12.3, 12], radius: 2.5, angular_velocity: [0, 0, 1e-3]}]\n"
      "  lubrication: {}\n");
  auto& b = run.simulation().bodies();
  const Eigen::Vector3d before = b.momentum();
  for (int s = 0; s < 300; ++s) run.step();
  INFO("momentum before " << before.transpose() << ", after " << b.momentum().transpose());
  CHECK((b.momentum() - before).norm() <= 1e-15 * before.norm());
  CHECK(run.simulation().contact_store().force_lubrication[0].norm() > 0.0);
}

namespace {

/// Samples of (gap / a, F / (6 pi eta a U)) after the start-up transient.
void check_squeeze(Run& run, double smallest, double largest, double tolerance) {
  run.execute();
  const Timeseries& ts = run.simulation().timeseries();
  const auto& gaps = ts.find("pair_gap_over_radius")->values;
  const auto& forces = ts.find("pair_force_over_stokes")->values;
  double worst = 0.0, at = 0.0;
  int checked = 0;
  for (std::size_t k = 0; k < gaps.size(); ++k) {
    if (ts.steps()[k] < 200 || gaps[k] > largest || gaps[k] < smallest) continue;  // two Stokes times a^2 / nu
    const double error = forces[k] / brenner_approach(gaps[k]) - 1.0;
    if (std::abs(error) > std::abs(worst)) worst = error, at = gaps[k];
    ++checked;
  }
  INFO("worst relative deviation " << worst << " at h/a = " << at << " over " << checked << " samples");
  CHECK(checked > 100);
  CHECK(std::abs(worst) < tolerance);
}

}  // namespace

TEST_CASE("two spheres squeezed together feel the exact resistance near contact", "[physics][lubrication][heavy]") {
  // The last part of two_sphere_squeeze.yaml, from h = a to h = 0.01a, in a
  // narrower box (64 x 40 x 40: periodic images add about 1 % at h = a).
  // Measured: -4.3 % to +4.6 % (Brenner 1961; Jeffrey & Onishi 1984).
  Run run = test::make_run(
      "validation/two_sphere_squeeze.yaml",
      {"domain.cells=[64, 40, 40]", "run.steps=2380", "modules.observers.every=5",
       "modules.shape_clumps.bodies=[{position: [25.6, 20, 20], velocity: [1.0e-3, 0, 0], prescribed: true}, "
       "{position: [38.4, 20, 20], velocity: [-1.0e-3, 0, 0], prescribed: true}]"});
  check_squeeze(run, 0.0099, 1.0, 0.05);
}

TEST_CASE("two spheres squeezed together feel the exact resistance from 2a to 0.01a", "[physics][lubrication][slow]") {
  // scenarios/validation/two_sphere_squeeze.yaml as shipped. Measured: -4.8 % to +4.5 %.
  Run run = test::make_run("validation/two_sphere_squeeze.yaml");
  check_squeeze(run, 0.0099, 2.0, 0.05);
  CHECK(run.simulation().results().size() >= 2);
}
