#include "framework/bodies/NeighbourList.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include "framework/core/StateArchive.hpp"

namespace oobleck::bodies {

void NeighbourList::archive(StateArchive& a, bool height) {
  a.scope("neighbours.");
  a.vector("pairs", pairs_);
  a.vector("built_at", built_at_);
  a.vector("built_radius", built_radius_);
  a.value("built_offset", built_offset_);
  a.value("builds", builds_);
  if (height) a.value("built_height", built_height_);
  a.scope("");
}
namespace {

double max_radius(const Bodies& b) {
  double r = 0.0;
  for (double x : b.radius) r = std::max(r, x);
  return r;
}

}  // namespace

bool NeighbourList::needs_rebuild(const Bodies& bodies, const Domain& domain, double time) const {
  if (built_at_.size() != bodies.sphere_count()) return true;
  double worst = 0.0;
  const auto n = static_cast<std::ptrdiff_t>(bodies.sphere_count());
#pragma omp parallel for schedule(static) reduction(max : worst) if (n > 512)
  for (std::ptrdiff_t i = 0; i < n; ++i) {
    const auto s = static_cast<std::size_t>(i);
    // Positions are compared through the nearest image, so wrapping is not
    // motion; a sphere that grew closes its gaps as if it had moved.
    worst = std::max(worst, domain.separation(built_at_[s], bodies.sphere_position[s], time).norm() +
                                std::max(0.0, bodies.radius[s] - built_radius_[s]));
  }
  double drift = 0.0;
  if (domain.face(1).sliding()) {
    drift = std::abs(domain.image_shift(time) - built_offset_);
    drift = std::min(drift, domain.length().x() - drift);
  }
  // a box whose height follows a pressure moves the images above and below
  if (domain.imposed_pressure()) drift += std::abs(domain.length().y() - built_height_);
  return 2.0 * worst + drift > skin_;
}

bool NeighbourList::update(const Bodies& bodies, const Domain& domain, double time) {
  if (!needs_rebuild(bodies, domain, time)) return false;
  build(bodies, domain, time);
  return true;
}

void NeighbourList::build(const Bodies& bodies, const Domain& domain, double time) {
  ++builds_;
  pairs_.clear();
  built_at_ = bodies.sphere_position;
  built_radius_ = bodies.radius;
  built_offset_ = domain.image_shift(time);
  built_height_ = domain.length().y();
  const std::size_t n = bodies.sphere_count();
  if (n < 2) return;

  // Cells at least one interaction length wide. Along an axis of one or two
  // cells the scan below meets a cell more than once (wrapped); the duplicate
  // pairs go with the others at the end.
  const Eigen::Vector3d L = domain.length();
  const double reach = 2.0 * max_radius(bodies) + range_ + skin_;
  std::array<int, 3> cells{};
  for (int a = 0; a < 3; ++a) cells[static_cast<std::size_t>(a)] = std::max(1, static_cast<int>(L[a] / reach));
  const Eigen::Vector3d size(L.x() / cells[0], L.y() / cells[1], L.z() / cells[2]);
  auto cell_of = [&](Eigen::Vector3d x) {
    Eigen::Vector3d v = Eigen::Vector3d::Zero();
    domain.wrap(x, v, time);
    std::array<int, 3> c{};
    for (int a = 0; a < 3; ++a)
      c[static_cast<std::size_t>(a)] =
          std::clamp(static_cast<int>(std::floor(x[a] / size[a])), 0, cells[static_cast<std::size_t>(a)] - 1);
    return c;
  };
  auto flat = [&](int x, int y, int z) { return (z * cells[1] + y) * cells[0] + x; };
  head_.assign(static_cast<std::size_t>(cells[0] * cells[1] * cells[2]), -1);
  next_.assign(n, -1);
  auto& home = home_;
  home.resize(n);
  for (std::size_t s = 0; s < n; ++s) {
    home[s] = cell_of(bodies.sphere_position[s]);
    const int c = flat(home[s][0], home[s][1], home[s][2]);
    next_[s] = head_[static_cast<std::size_t>(c)];
    head_[static_cast<std::size_t>(c)] = static_cast<int>(s);
  }
  const bool sheared = domain.face(1).sliding();
  const double offset_cells = domain.image_shift(time) / size.x();
  auto wrap_index = [](int i, int m) { return ((i % m) + m) % m; };

  for (std::size_t s = 0; s < n; ++s) {
    const auto [cx, cy, cz] = home[s];
    for (int dz = -1; dz <= 1; ++dz)
      for (int dy = -1; dy <= 1; ++dy) {
        const int y = cy + dy;
        const bool across = y < 0 || y >= cells[1];
        if (across && !domain.face(1).periodic()) continue;
        // Across sliding y faces the neighbour row is shifted in x.
        int shift = 0, extra = 0;
        if (across && sheared) {
          const double cells_shifted = (y >= cells[1] ? -1.0 : 1.0) * offset_cells;
          shift = static_cast<int>(std::floor(cells_shifted));
          extra = 1;
        }
        for (int dx = -1; dx <= 1 + extra; ++dx) {
          if (!domain.face(2).periodic() && (cz + dz < 0 || cz + dz >= cells[2])) continue;
          if (!domain.face(0).periodic() && (cx + dx + shift < 0 || cx + dx + shift >= cells[0])) continue;
          const int c =
              flat(wrap_index(cx + dx + shift, cells[0]), wrap_index(y, cells[1]), wrap_index(cz + dz, cells[2]));
          for (int t = head_[static_cast<std::size_t>(c)]; t >= 0; t = next_[static_cast<std::size_t>(t)]) {
            const auto j = static_cast<std::size_t>(t);
            if (j <= s || bodies.body[j] == bodies.body[s]) continue;
            const double d = domain.separation(bodies.sphere_position[s], bodies.sphere_position[j], time).norm();
            if (d - bodies.radius[s] - bodies.radius[j] < range_ + skin_)
              pairs_.emplace_back(static_cast<int>(s), static_cast<int>(j));
          }
        }
      }
  }
  // A pair can be met from two scanned cells when a row wraps: keep one.
  std::sort(pairs_.begin(), pairs_.end());
  pairs_.erase(std::unique(pairs_.begin(), pairs_.end()), pairs_.end());
}

}  // namespace oobleck::bodies
