#include "modules/coupling_nt/SolidFraction.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <utility>

namespace oobleck {
namespace {

/// Adds weight * |[a, b) n [x, x + 1)| to row[x - x_lo] for the `cells`
/// cells of the row: the cells the chord ends in get their parts, those
/// between the whole weight, the others nothing. Written without branches
/// over the whole row, which vectorises; a loop over the chord's own cells
/// does less work, but with a mispredicted branch or two per line it took
/// twice as long (`perf` on `oobleck bench coupling`).
void share_out(double a, double b, int x_lo, int cells, double weight, double* row) {
  for (int x = 0; x < cells; ++x) {
    const double left = x_lo + x;
    row[x] += weight * std::max(0.0, std::min(b, left + 1.0) - std::max(a, left));
  }
}

}  // namespace

void solid_fractions(const Eigen::Vector3i& lo, const Eigen::Vector3i& size, std::span<const Eigen::Vector3d> centres,
                     std::span<const double> radii, int lines, std::span<double> out) {
  std::fill(out.begin(), out.end(), 0.0);
  const double h = 1.0 / lines, weight = h * h;
  constexpr std::size_t kMaxSpheres = 64;
  std::array<std::pair<double, double>, kMaxSpheres> chords;
  for (int z = 0; z < size.z(); ++z)
    for (int y = 0; y < size.y(); ++y) {
      double* row =
          out.data() + static_cast<std::ptrdiff_t>(size.x()) * (y + static_cast<std::ptrdiff_t>(size.y()) * z);
      for (int j = 0; j < lines; ++j) {
        const double ly = lo.y() + y + (j + 0.5) * h;
        for (int k = 0; k < lines; ++k) {
          const double lz = lo.z() + z + (k + 0.5) * h;
          std::size_t n = 0;
          for (std::size_t s = 0; s < radii.size() && n < kMaxSpheres; ++s) {
            const double dy = ly - centres[s].y(), dz = lz - centres[s].z();
            const double d2 = radii[s] * radii[s] - dy * dy - dz * dz;
            if (d2 <= 0.0) continue;
            const double half = std::sqrt(d2);
            chords[n++] = {centres[s].x() - half, centres[s].x() + half};
          }
          if (n == 0) continue;
          if (n == 1) {
            share_out(chords[0].first, chords[0].second, lo.x(), size.x(), weight, row);
            continue;
          }
          // Merge the chords of the body's spheres: overlaps count once.
          std::sort(chords.begin(), chords.begin() + static_cast<std::ptrdiff_t>(n));
          double a = chords[0].first, b = chords[0].second;
          for (std::size_t i = 1; i < n; ++i) {
            if (chords[i].first > b) {
              share_out(a, b, lo.x(), size.x(), weight, row);
              a = chords[i].first;
            }
            b = std::max(b, chords[i].second);
          }
          share_out(a, b, lo.x(), size.x(), weight, row);
        }
      }
    }
}

}  // namespace oobleck
