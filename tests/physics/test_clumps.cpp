// Rigid clumps of spheres (modules/shape_clumps, framework/bodies/RigidMotion).
// References: mass properties of two overlapping spheres and of a dumbbell by
// the disk method (exact for these axisymmetric unions: r(x)^2 is a
// polynomial on each piece, integrated by 5-point Gauss-Legendre, exact to
// degree 9); torque-free rotation of an asymmetric rigid body conserves its
// angular momentum exactly and its kinetic energy (Landau & Lifshitz,
// Mechanics, sec. 37); a body with equal principal moments turns uniformly
// about its angular momentum at omega = L / I (ibid., sec. 33).
#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>
#include <random>

#include "framework/bodies/RigidMotion.hpp"
#include "modules/shape_clumps/ClumpGenerator.hpp"
#include "modules/shape_clumps/MassProperties.hpp"

using namespace oobleck;

namespace {

/// Volume, centroid and principal moments (axial, transverse) of the union of
/// spheres on the x axis, by disk integration of r^2(x) = max_i (R_i^2 - (x - c_i)^2).
struct Axisymmetric {
  double volume, centre, axial, transverse;
};

Axisymmetric disk_method(const std::vector<double>& c, const std::vector<double>& R) {
  // Breakpoints: sphere ends and the planes where two profiles cross.
  std::vector<double> x;
  for (std::size_t i = 0; i < c.size(); ++i) x.push_back(c[i] - R[i]), x.push_back(c[i] + R[i]);
  for (std::size_t i = 0; i < c.size(); ++i)
    for (std::size_t j = i + 1; j < c.size(); ++j)
      x.push_back((c[j] * c[j] - c[i] * c[i] + R[i] * R[i] - R[j] * R[j]) / (2 * (c[j] - c[i])));
  std::sort(x.begin(), x.end());
  const double g[5] = {-0.9061798459386640, -0.5384693101056831, 0.0, 0.5384693101056831, 0.9061798459386640};
  const double w[5] = {0.2369268850561891, 0.4786286704993665, 0.5688888888888889, 0.4786286704993665,
                       0.2369268850561891};
  auto r2 = [&](double s) {
    double best = 0.0;
    for (std::size_t i = 0; i < c.size(); ++i) best = std::max(best, R[i] * R[i] - (s - c[i]) * (s - c[i]));
    return best;
  };
  double V = 0, M = 0, Ixx = 0, Iyy0 = 0;
  for (std::size_t k = 0; k + 1 < x.size(); ++k) {
    const double a = x[k], b = x[k + 1], h = 0.5 * (b - a), m = 0.5 * (a + b);
    for (int q = 0; q < 5; ++q) {
      const double s = m + h * g[q], rr = r2(s), wt = h * w[q];
      V += wt * std::numbers::pi * rr;
      M += wt * std::numbers::pi * rr * s;
      Ixx += wt * 0.5 * std::numbers::pi * rr * rr;
      Iyy0 += wt * std::numbers::pi * (0.25 * rr * rr + rr * s * s);
    }
  }
  const double xc = M / V;
  return {V, xc, Ixx, Iyy0 - V * xc * xc};
}

void check_against_disks(const std::vector<double>& c, const std::vector<double>& R, double tol) {
  std::vector<Eigen::Vector3d> centres;
  for (double x : c) centres.emplace_back(x, 0.0, 0.0);
  const UnionIntegral u = integrate_union(centres, R, 1e-6);
  const Axisymmetric exact = disk_method(c, R);
  INFO("grid " << u.grid << ", volume " << u.volume << " vs " << exact.volume);
  CHECK(u.volume == Approx(exact.volume).epsilon(tol));
  CHECK(u.centre.x() == Approx(exact.centre).margin(tol * R[0]));
  CHECK(u.inertia(0, 0) == Approx(exact.axial).epsilon(tol));
  CHECK(u.inertia(1, 1) == Approx(exact.transverse).epsilon(tol));
  CHECK(u.inertia(2, 2) == Approx(exact.transverse).epsilon(tol));
  CHECK(std::abs(u.inertia(0, 1)) < tol * exact.axial);
}

}  // namespace

TEST_CASE("mass properties of two overlapping spheres count the lens once", "[physics][clumps]") {
  check_against_disks({0.0, 1.2}, {1.0, 0.8}, 2e-5);  // unequal, overlapping
  check_against_disks({0.0, 1.0}, {1.0, 1.0}, 2e-5);  // equal, half-overlapping
}

TEST_CASE("mass properties of a dumbbell are those of its two spheres", "[physics][clumps]") {
  // Two separate spheres: V = V1 + V2, transverse I by the parallel-axis theorem.
  const double R1 = 1.0, R2 = 0.6, d = 3.0;
  const double V1 = 4.0 / 3.0 * std::numbers::pi * R1 * R1 * R1, V2 = 4.0 / 3.0 * std::numbers::pi * R2 * R2 * R2;
  const double xc = V2 * d / (V1 + V2);
  const double axial = 0.4 * (V1 * R1 * R1 + V2 * R2 * R2);
  const double transverse = axial + V1 * xc * xc + V2 * (d - xc) * (d - xc);
  const bodies::Shape s = shape_of_union({{0, 0, 0}, {d, 0, 0}}, {R1, R2}, 1e-6);
  CHECK(s.volume == Approx(V1 + V2).epsilon(2e-5));
  CHECK(s.inertia[0] == Approx(axial).epsilon(2e-5));
  CHECK(s.inertia[1] == Approx(transverse).epsilon(2e-5));
  CHECK(s.inertia[2] == Approx(transverse).epsilon(2e-5));
  // The principal frame puts the centre of mass at the origin and the axis along x.
  CHECK((s.offsets[0] * V1 + s.offsets[1] * V2).norm() < 1e-4);
  CHECK(std::abs(std::abs((s.offsets[1] - s.offsets[0]).normalized().x()) - 1.0) < 1e-9);
}

TEST_CASE("a generated clump has the requested equivalent radius", "[clumps]") {
  std::mt19937_64 rng(7);
  const bodies::Shape c = cornstarch_clump({6, 0.3, 0.7}, 4.0, rng);
  CHECK(c.equivalent_radius() == Approx(4.0).epsilon(1e-12));
  CHECK(c.radii.size() == 6);
  CHECK(c.bounding_radius() > 4.0);  // not a sphere
  const bodies::Shape rod = rod_clump(5, 3.0, 2.0);
  CHECK(rod.equivalent_radius() == Approx(2.0).epsilon(1e-12));
  const double length = (rod.offsets.back() - rod.offsets.front()).norm() + 2 * rod.radii[0];
  CHECK(length / (2 * rod.radii[0]) == Approx(3.0).epsilon(1e-12));
}

TEST_CASE("a free sphere turns uniformly about its angular momentum", "[physics][clumps]") {
  bodies::Bodies b;
  bodies::BodyState state;
  // Turned at the start, so that a rotation applied in the body's frame instead of space's would show.
  state.orientation = Eigen::Quaterniond(Eigen::AngleAxisd(0.9, Eigen::Vector3d(1, 2, 3).normalized()));
  state.angular_velocity = Eigen::Vector3d(0.02, -0.03, 0.05);
  b.add(bodies::Shape::sphere(2.0), 1.0, state);
  const Eigen::Quaterniond q0 = b.orientation[0];
  const Eigen::Vector3d omega = state.angular_velocity;
  const int steps = 1000;
  for (int step = 0; step < steps; ++step) bodies::advance(b, 0.7);
  // After t = 0.7 * steps the body has turned by |omega| t about omega (taken mod 2 pi by the quaternion).
  const Eigen::Quaterniond expected =
      Eigen::Quaterniond(Eigen::AngleAxisd(omega.norm() * 0.7 * steps, omega.normalized())) * q0;
  INFO("angle to the exact orientation " << expected.angularDistance(b.orientation[0]));
  CHECK(expected.angularDistance(b.orientation[0]) < 1e-10);
  CHECK((b.angular_velocity[0] - omega).norm() < 1e-14 * omega.norm());
}

TEST_CASE("a free asymmetric clump conserves angular momentum and energy", "[physics][clumps]") {
  std::mt19937_64 rng(3);
  const bodies::Shape shape = cornstarch_clump({5, 0.3, 0.8}, 3.0, rng);
  REQUIRE(shape.inertia[0] < shape.inertia[1]);
  REQUIRE(shape.inertia[1] < shape.inertia[2]);
  bodies::Bodies b;
  // Spin mostly about the intermediate axis: the unstable case that tumbles.
  bodies::BodyState state;
  state.angular_velocity = Eigen::Vector3d(1e-3, 0.05, 1e-3);
  b.add(shape, 1.0, state);
  const Eigen::Vector3d L0 = b.angular_momentum[0];
  const double E0 = b.kinetic_energy();
  double worst_energy = 0.0;
  double turned = 0.0;
  const Eigen::Quaterniond q0 = b.orientation[0];
  for (int step = 0; step < 20000; ++step) {
    bodies::advance(b, 1.0);
    worst_energy = std::max(worst_energy, std::abs(b.kinetic_energy() - E0) / E0);
    turned = std::max(turned, q0.angularDistance(b.orientation[0]));
  }
  INFO("largest relative energy error " << worst_energy);
  CHECK((b.angular_momentum[0] - L0).norm() < 1e-12 * L0.norm());
  CHECK(worst_energy < 1e-3);
  CHECK(std::abs(b.orientation[0].norm() - 1.0) < 1e-14);
  CHECK(turned > 1.0);  // it did rotate substantially
}
