#include "framework/bodies/Packing.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "framework/bodies/NeighbourList.hpp"
#include "framework/core/Error.hpp"
#include "framework/core/Progress.hpp"

namespace oobleck::bodies {
namespace {

/// Overlap forces and torques; returns the largest overlap.
double overlap_loads(Bodies& b, const NeighbourList& list, const Domain& domain, double gap) {
  b.clear_loads();
  double worst = 0.0;
  for (const auto& [i, j] : list.pairs()) {
    const auto si = static_cast<std::size_t>(i), sj = static_cast<std::size_t>(j);
    const Eigen::Vector3d d = domain.separation(b.sphere_position[si], b.sphere_position[sj], 0.0);
    const double dist = d.norm();
    const double overlap = b.radius[si] + b.radius[sj] + gap - dist;
    if (overlap <= 0.0) continue;
    worst = std::max(worst, overlap);
    const Eigen::Vector3d n = dist > 0 ? Eigen::Vector3d(d / dist) : Eigen::Vector3d::UnitX();
    const Eigen::Vector3d f = overlap * n;  // on j, away from i
    const auto bi = static_cast<std::size_t>(b.body[si]), bj = static_cast<std::size_t>(b.body[sj]);
    b.force[bj] += f;
    b.force[bi] -= f;
    const Eigen::Vector3d contact_i = domain.separation(b.position[bi], b.sphere_position[si], 0.0) + b.radius[si] * n;
    const Eigen::Vector3d contact_j = domain.separation(b.position[bj], b.sphere_position[sj], 0.0) - b.radius[sj] * n;
    b.torque[bi] -= contact_i.cross(f);
    b.torque[bj] += contact_j.cross(f);
  }
  // Walls: a sphere keeps gap / 2 from a wall face, as from the mirror image of itself.
  const Eigen::Vector3d L = domain.length();
  for (int a = 0; a < 3; ++a) {
    if (domain.face(a).periodic()) continue;
    for (std::size_t s = 0; s < b.sphere_count(); ++s) {
      const auto bs = static_cast<std::size_t>(b.body[s]);
      const double x = b.sphere_position[s][a], r = b.radius[s] + 0.5 * gap;
      for (const double sign : {1.0, -1.0}) {  // the low face pushes up, the high face down
        const double push = sign > 0 ? r - x : x + r - L[a];
        if (push <= 0.0) continue;
        worst = std::max(worst, push);
        Eigen::Vector3d f = Eigen::Vector3d::Zero();
        f[a] = sign * push;
        b.force[bs] += f;
        b.torque[bs] += domain.separation(b.position[bs], b.sphere_position[s], 0.0).cross(f);
      }
    }
  }
  return worst;
}

}  // namespace

PackingResult pack(Bodies& b, const Domain& domain, double gap, std::mt19937_64& rng, long max_iterations) {
  const Eigen::Vector3d L = domain.length();
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  std::normal_distribution<double> gauss(0.0, 1.0);
  for (std::size_t i = 0; i < b.size(); ++i) {
    for (int a = 0; a < 3; ++a) b.position[i][a] = uniform(rng) * L[a];
    b.orientation[i] = Eigen::Quaterniond(gauss(rng), gauss(rng), gauss(rng), gauss(rng)).normalized();
  }
  b.update_sphere_positions();

  double mean_radius = 0.0;
  for (double r : b.radius) mean_radius += r / static_cast<double>(b.radius.size());
  NeighbourList list(gap, 0.5 * mean_radius);

  // FIRE on (translation, rotation) with unit mass and moment of inertia.
  const double dt_max = 0.2, tolerance = 1e-9 * mean_radius;
  double dt = 0.02, alpha = 0.1;
  int since_negative = 0;
  std::vector<Eigen::Vector3d> v(b.size(), Eigen::Vector3d::Zero()), w(b.size(), Eigen::Vector3d::Zero());
  PackingResult result;
  ProgressTimer progress;
  for (long it = 0; it < max_iterations; ++it) {
    list.update(b, domain, 0.0);
    // The extra 1e-9 relative margin makes the final gaps at least `gap`.
    const double worst = overlap_loads(b, list, domain, gap * (1.0 + 1e-9) + tolerance);
    result.iterations = it;
    if (worst <= tolerance) {
      result.converged = true;
      break;
    }
    if (progress.due()) {
      std::ostringstream line;
      line.precision(3);
      line << "packing " << b.size() << " bodies: relaxation step " << it << " of at most " << max_iterations
           << ", largest overlap " << worst / mean_radius << " mean radii";
      report_progress(line.str());
    }
    double power = 0.0, vnorm = 0.0, fnorm = 0.0;
    for (std::size_t i = 0; i < b.size(); ++i) {
      power += v[i].dot(b.force[i]) + w[i].dot(b.torque[i]);
      vnorm += v[i].squaredNorm() + w[i].squaredNorm();
      fnorm += b.force[i].squaredNorm() + b.torque[i].squaredNorm();
    }
    vnorm = std::sqrt(vnorm), fnorm = std::sqrt(fnorm);
    if (power > 0.0) {
      const double mix = fnorm > 0 ? alpha * vnorm / fnorm : 0.0;
      for (std::size_t i = 0; i < b.size(); ++i) {
        v[i] = (1.0 - alpha) * v[i] + mix * b.force[i];
        w[i] = (1.0 - alpha) * w[i] + mix * b.torque[i];
      }
      if (++since_negative > 5) dt = std::min(1.1 * dt, dt_max), alpha *= 0.99;
    } else {
      for (auto& x : v) x.setZero();
      for (auto& x : w) x.setZero();
      since_negative = 0;
      dt *= 0.5;
      alpha = 0.1;
    }
    for (std::size_t i = 0; i < b.size(); ++i) {
      v[i] += dt * b.force[i];
      w[i] += dt * b.torque[i];
      b.position[i] += dt * v[i];
      const Eigen::Vector3d turn = dt * w[i];
      if (b.number_of_spheres[i] > 1 && turn.norm() > 0.0)
        b.orientation[i] =
            (Eigen::Quaterniond(Eigen::AngleAxisd(turn.norm(), turn.normalized())) * b.orientation[i]).normalized();
      Eigen::Vector3d unused = Eigen::Vector3d::Zero();
      domain.wrap(b.position[i], unused, 0.0);
    }
    b.update_sphere_positions();
  }
  b.clear_loads();
  for (std::size_t i = 0; i < b.size(); ++i) b.set_angular_velocity(static_cast<int>(i), Eigen::Vector3d::Zero());
  if (!result.converged)
    throw RunError(
        "packing: overlaps remain after " + std::to_string(max_iterations) +
        " relaxation steps; the volume fraction is too close to jamming for this shape, or the box too small.");
  // Report the smallest surface gap actually reached.
  list.build(b, domain, 0.0);
  result.smallest_gap = 1e300;
  for (const auto& [i, j] : list.pairs()) {
    const auto si = static_cast<std::size_t>(i), sj = static_cast<std::size_t>(j);
    const double d = domain.separation(b.sphere_position[si], b.sphere_position[sj], 0.0).norm();
    result.smallest_gap = std::min(result.smallest_gap, d - b.radius[si] - b.radius[sj]);
  }
  return result;
}

}  // namespace oobleck::bodies
