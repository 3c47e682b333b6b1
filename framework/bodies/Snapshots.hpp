#pragma once
// The bodies' state at chosen steps, kept for /snapshots/<step>/ of the
// output (DESIGN.md sec. 5): per frame the step, and per body its position,
// orientation (w, x, y, z), velocity and angular velocity; per sphere its
// world position and radius (offsets and owners are written from Bodies,
// they do not change). Room for every frame is reserved before the run, so
// recording never allocates. Lattice units.
#include <vector>

#include "framework/bodies/Bodies.hpp"

namespace oobleck {
class StateArchive;
}

namespace oobleck::bodies {

class Snapshots {
 public:
  static constexpr std::size_t kBodyValues = 13, kSphereValues = 4;

  void reserve(std::size_t frames, const Bodies& bodies);
  /// Bytes one frame of `bodies` takes.
  static double frame_bytes(const Bodies& bodies) {
    return sizeof(double) * (kBodyValues * static_cast<double>(bodies.size()) +
                             kSphereValues * static_cast<double>(bodies.sphere_count()));
  }
  void record(long step, const Bodies& bodies);

  std::size_t frames() const { return steps_.size(); }
  long step(std::size_t frame) const { return steps_[frame]; }
  /// Frame f's body b: position 0-2, orientation 3-6 (w x y z), velocity 7-9, angular velocity 10-12.
  const double* body(std::size_t frame, std::size_t b) const;
  /// Frame f's sphere s: world position 0-2, radius 3.
  const double* sphere(std::size_t frame, std::size_t s) const;
  std::size_t bodies() const { return bodies_; }
  std::size_t spheres() const { return spheres_; }

  void archive(StateArchive& archive);

 private:
  std::size_t bodies_ = 0, spheres_ = 0;
  std::vector<long> steps_;
  std::vector<double> body_values_, sphere_values_;
};

}  // namespace oobleck::bodies
