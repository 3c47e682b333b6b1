#include "framework/bodies/RigidMotion.hpp"

#include <cmath>

namespace oobleck::bodies {
namespace {

/// Rotation of the body about its own axis k by the flow of H_k for time s.
void rotate_about_axis(int k, double s, Eigen::Quaterniond& q, Eigen::Vector3d& pi, const Eigen::Vector3d& inertia) {
  const double theta = s * pi[k] / inertia[k];
  const Eigen::Vector3d axis = Eigen::Vector3d::Unit(k);
  q = q * Eigen::Quaterniond(Eigen::AngleAxisd(theta, axis));
  pi = Eigen::AngleAxisd(-theta, axis) * pi;
}

}  // namespace

void rotate_free(Eigen::Quaterniond& q, const Eigen::Vector3d& L, const Eigen::Vector3d& inertia, double h) {
  if (inertia[0] == inertia[1] && inertia[1] == inertia[2]) {
    // Equal moments (a sphere): omega = L / I is constant, the exact flow is one turn about L.
    const double turn = h * L.norm() / inertia[0];
    if (turn > 0.0) q = (Eigen::Quaterniond(Eigen::AngleAxisd(turn, L.normalized())) * q).normalized();
    return;
  }
  Eigen::Vector3d pi = q.conjugate() * L;
  rotate_about_axis(0, 0.5 * h, q, pi, inertia);
  rotate_about_axis(1, 0.5 * h, q, pi, inertia);
  rotate_about_axis(2, h, q, pi, inertia);
  rotate_about_axis(1, 0.5 * h, q, pi, inertia);
  rotate_about_axis(0, 0.5 * h, q, pi, inertia);
  q.normalize();
}

void advance(Bodies& bodies, double h) {
  const auto n = static_cast<std::ptrdiff_t>(bodies.size());
#pragma omp parallel for schedule(static) if (n > 256)
  for (std::ptrdiff_t i = 0; i < n; ++i) {
    const auto b = static_cast<std::size_t>(i);
    if (bodies.prescribed[b]) {
      bodies.position[b] += h * bodies.velocity[b];
      const Eigen::Vector3d turn = h * bodies.angular_velocity[b];
      if (turn.norm() > 0.0)
        bodies.orientation[b] =
            (Eigen::Quaterniond(Eigen::AngleAxisd(turn.norm(), turn.normalized())) * bodies.orientation[b])
                .normalized();
      bodies.set_angular_velocity(static_cast<int>(b), bodies.angular_velocity[b]);
      continue;
    }
    bodies.velocity[b] += (h / bodies.mass[b]) * (bodies.force_fluid[b] + bodies.force_external[b] + bodies.force[b]);
    bodies.position[b] += h * bodies.velocity[b];
    bodies.angular_momentum[b] += h * (bodies.torque_fluid[b] + bodies.torque[b]);
    rotate_free(bodies.orientation[b], bodies.angular_momentum[b], bodies.inertia[b], h);
    bodies.update_angular_velocity(static_cast<int>(b));
  }
  bodies.update_sphere_positions();
}

}  // namespace oobleck::bodies
