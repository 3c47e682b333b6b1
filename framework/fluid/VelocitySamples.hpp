#pragma once
// A subsample of the fluid velocity at chosen steps, for /snapshots/<step>/
// of the output (DESIGN.md sec. 5): every `stride`-th cell along each axis,
// starting at stride / 2, so that a frame of a 96 x 64 x 96 box at stride 4
// is 24 x 16 x 24 points. Room for every frame is reserved before the run, so
// recording never allocates. Lattice units, the velocity with the forcing
// shift (Fields.hpp).
#include <array>
#include <vector>

#include "framework/fluid/Lattice.hpp"

namespace oobleck {
class StateArchive;
}

namespace oobleck::fluid {

class VelocitySamples {
 public:
  /// stride 0: no samples (record() does nothing).
  void reserve(std::size_t frames, const Lattice& lattice, int stride);
  /// Sample points per axis of a lattice of `cells` at `stride`: cells N/2, N/2 + N, ...
  static std::array<int, 3> points(std::array<int, 3> cells, int stride);
  /// Bytes one frame takes.
  static double frame_bytes(std::array<int, 3> cells, int stride);
  void record(long step, const Lattice& lattice);

  bool enabled() const { return stride_ > 0; }
  int stride() const { return stride_; }
  /// Sample points per axis, and the lattice coordinate of sample i along an axis.
  const std::array<int, 3>& points() const { return points_; }
  int cell(int i) const { return stride_ / 2 + i * stride_; }
  std::size_t frames() const { return steps_.size(); }
  long step(std::size_t frame) const { return steps_[frame]; }
  /// Frame f's velocity at sample (i, j, k): three values, x fastest over the samples.
  const double* velocity(std::size_t frame, int i, int j, int k) const;

  void archive(StateArchive& archive);

 private:
  std::size_t per_frame() const {
    return 3 * static_cast<std::size_t>(points_[0]) * static_cast<std::size_t>(points_[1]) *
           static_cast<std::size_t>(points_[2]);
  }
  int stride_ = 0;
  std::array<int, 3> points_{0, 0, 0};
  std::vector<long> steps_;
  std::vector<double> values_;
};

}  // namespace oobleck::fluid
