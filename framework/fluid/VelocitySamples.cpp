#include "framework/fluid/VelocitySamples.hpp"

#include "framework/core/StateArchive.hpp"
#include "framework/fluid/Fields.hpp"

namespace oobleck::fluid {

std::array<int, 3> VelocitySamples::points(std::array<int, 3> cells, int stride) {
  std::array<int, 3> p{};
  for (int a = 0; a < 3; ++a) p[a] = (cells[a] - stride / 2 + stride - 1) / stride;
  return p;
}

double VelocitySamples::frame_bytes(std::array<int, 3> cells, int stride) {
  const auto p = points(cells, stride);
  return 3.0 * sizeof(double) * p[0] * p[1] * static_cast<double>(p[2]);
}

void VelocitySamples::reserve(std::size_t frames, const Lattice& lattice, int stride) {
  stride_ = stride;
  if (stride_ <= 0) return;
  points_ = points(lattice.cells(), stride_);
  steps_.reserve(frames);
  values_.reserve(frames * per_frame());
}

void VelocitySamples::record(long step, const Lattice& lattice) {
  if (!enabled()) return;
  steps_.push_back(step);
  const std::size_t first = values_.size();
  values_.resize(first + per_frame());  // within the reserved room
  double* out = values_.data() + first;
#pragma omp parallel for schedule(static)
  for (int k = 0; k < points_[2]; ++k)
    for (int j = 0; j < points_[1]; ++j)
      for (int i = 0; i < points_[0]; ++i) {
        double rho = 0.0;
        Eigen::Vector3d u;
        cell_state(lattice, lattice.index(cell(i), cell(j), cell(k)), rho, u);
        double* v = out + 3 * (static_cast<std::size_t>(i) +
                               static_cast<std::size_t>(points_[0]) *
                                   (static_cast<std::size_t>(j) + static_cast<std::size_t>(points_[1]) * k));
        v[0] = u.x(), v[1] = u.y(), v[2] = u.z();
      }
}

const double* VelocitySamples::velocity(std::size_t frame, int i, int j, int k) const {
  return values_.data() + frame * per_frame() +
         3 * (static_cast<std::size_t>(i) +
              static_cast<std::size_t>(points_[0]) *
                  (static_cast<std::size_t>(j) + static_cast<std::size_t>(points_[1]) * static_cast<std::size_t>(k)));
}

void VelocitySamples::archive(StateArchive& a) {
  a.vector("fluid_samples.steps", steps_);
  a.vector("fluid_samples.velocity", values_);
}

}  // namespace oobleck::fluid
