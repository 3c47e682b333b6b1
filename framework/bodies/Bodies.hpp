#pragma once
// Rigid bodies and their spheres, structure of arrays (DESIGN.md sec. 2).
// All quantities in lattice units. Per body b (arrays of n_bodies):
//   position[b]          centre of mass (3)                     [dx]
//   orientation[b]       unit quaternion, body frame -> space
//   velocity[b]          centre-of-mass velocity (3)            [dx/dt]
//   angular_momentum[b]  about the centre of mass, space frame  [m dx^2/dt]
//   angular_velocity[b]  space frame, derived from the above    [1/dt]
//   force_fluid[b], torque_fluid[b]  hydrodynamic load, held over a fluid step
//   moment_fluid[b]      first moment of that load, sum (x - X) (x) F over cells [force dx]
//   force[b], torque[b]  other loads, accumulated each sub-step and cleared
//   force_external[b]    a constant load, e.g. gravity less buoyancy
//   mass[b], inertia[b]  mass and principal moments (body frame)
//   prescribed[b]        1: moves at its given velocities, loads ignored
//   id[b]                stable identity, kept through reordering
//   first_sphere[b], number_of_spheres[b]  its spheres, contiguous
// Per sphere s (arrays of n_spheres): body[s], offset[s] (body frame),
// radius[s], and the world-position cache sphere_position[s].
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>
#include <vector>

#include "framework/bodies/Shape.hpp"

namespace oobleck {
class StateArchive;
}

namespace oobleck::bodies {

struct BodyState {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();
  Eigen::Vector3d angular_velocity = Eigen::Vector3d::Zero();
  bool prescribed = false;
};

class Bodies {
 public:
  /// Appends a body of the given shape and density; returns its index.
  int add(const Shape& shape, double density, const BodyState& state);

  std::size_t size() const { return position.size(); }
  std::size_t sphere_count() const { return radius.size(); }
  bool empty() const { return position.empty(); }

  /// Recomputes sphere_position from the bodies' poses (unwrapped: a sphere
  /// of a body near a face may lie outside the box).
  void update_sphere_positions();
  /// omega = R I^-1 R^T L for body b, from its angular momentum.
  void update_angular_velocity(int b);
  /// L = R I R^T omega, setting the angular momentum from a given omega.
  void set_angular_velocity(int b, const Eigen::Vector3d& omega);
  /// Velocity of the material point of body b at `point` (space frame).
  Eigen::Vector3d velocity_at(int b, const Eigen::Vector3d& point) const {
    return velocity[static_cast<std::size_t>(b)] +
           angular_velocity[static_cast<std::size_t>(b)].cross(point - position[static_cast<std::size_t>(b)]);
  }
  void clear_loads();
  /// Scales body b about its centre by `factor`: sphere radii and offsets
  /// (x f), volume and mass (x f^3), inertia (x f^5), keeping its velocity and
  /// angular velocity. Sphere positions are updated.
  void scale(int b, double factor);
  /// Radius of the sphere with body b's volume, (3 V / 4 pi)^(1/3).
  double equivalent_radius(int b) const;
  /// Mean of equivalent_radius over the bodies (the paper's R).
  double mean_equivalent_radius() const;

  double kinetic_energy() const;
  Eigen::Vector3d momentum() const;

  /// Puts the bodies in the given order: body k becomes the one at index
  /// order[k] before (every per-body array, the spheres kept contiguous per
  /// body, ids carried along). Spatially sorted bodies keep each thread's
  /// share of the pair loops and of the bodies on the same region.
  void reorder(const std::vector<std::size_t>& order);

  /// Saves or restores every array (checkpoints); a restored one is checked
  /// (sizes, each body's consecutive spheres, masses) before use.
  void archive(StateArchive& archive);

  std::vector<std::int64_t> id;
  std::vector<Eigen::Vector3d> position;
  std::vector<Eigen::Quaterniond> orientation;
  std::vector<Eigen::Vector3d> velocity;
  std::vector<Eigen::Vector3d> angular_momentum;
  std::vector<Eigen::Vector3d> angular_velocity;
  std::vector<Eigen::Vector3d> force_fluid, torque_fluid;
  std::vector<Eigen::Matrix3d> moment_fluid;  // sum over its cells of (x - X) (x) F_fluid, for the stress
  std::vector<Eigen::Vector3d> force, torque;
  std::vector<Eigen::Vector3d> force_external;  // constant load (gravity less buoyancy), every sub-step
  std::vector<double> mass;
  std::vector<Eigen::Vector3d> inertia;
  std::vector<std::uint8_t> prescribed;
  std::vector<int> first_sphere, number_of_spheres;
  std::vector<double> volume;  // of the union of the body's spheres

  std::vector<int> body;
  std::vector<Eigen::Vector3d> offset;
  std::vector<double> radius;
  std::vector<Eigen::Vector3d> sphere_position;

 private:
  void check_restored(const StateArchive& archive) const;
  std::int64_t next_id_ = 0;
};

}  // namespace oobleck::bodies
