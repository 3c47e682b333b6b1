#include "framework/bodies/Snapshots.hpp"

#include "framework/core/StateArchive.hpp"

namespace oobleck::bodies {

void Snapshots::reserve(std::size_t frames, const Bodies& b) {
  bodies_ = b.size(), spheres_ = b.sphere_count();
  steps_.reserve(frames);
  body_values_.reserve(frames * bodies_ * kBodyValues);
  sphere_values_.reserve(frames * spheres_ * kSphereValues);
}

void Snapshots::record(long step, const Bodies& b) {
  steps_.push_back(step);
  for (std::size_t i = 0; i < b.size(); ++i) {
    const Eigen::Quaterniond& q = b.orientation[i];
    const double values[kBodyValues] = {b.position[i].x(),
                                        b.position[i].y(),
                                        b.position[i].z(),
                                        q.w(),
                                        q.x(),
                                        q.y(),
                                        q.z(),
                                        b.velocity[i].x(),
                                        b.velocity[i].y(),
                                        b.velocity[i].z(),
                                        b.angular_velocity[i].x(),
                                        b.angular_velocity[i].y(),
                                        b.angular_velocity[i].z()};
    body_values_.insert(body_values_.end(), values, values + kBodyValues);
  }
  for (std::size_t s = 0; s < b.sphere_count(); ++s) {
    const double values[kSphereValues] = {b.sphere_position[s].x(), b.sphere_position[s].y(), b.sphere_position[s].z(),
                                          b.radius[s]};
    sphere_values_.insert(sphere_values_.end(), values, values + kSphereValues);
  }
}

const double* Snapshots::body(std::size_t frame, std::size_t b) const {
  return body_values_.data() + (frame * bodies_ + b) * kBodyValues;
}

const double* Snapshots::sphere(std::size_t frame, std::size_t s) const {
  return sphere_values_.data() + (frame * spheres_ + s) * kSphereValues;
}

void Snapshots::archive(StateArchive& a) {
  a.vector("snapshots.steps", steps_);
  a.vector("snapshots.bodies", body_values_);
  a.vector("snapshots.spheres", sphere_values_);
}

}  // namespace oobleck::bodies
