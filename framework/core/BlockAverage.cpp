#include "framework/core/BlockAverage.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace oobleck {

BlockAverage block_average(std::span<const double> series, std::size_t min_blocks) {
  std::vector<double> blocks;
  blocks.reserve(series.size());
  for (double v : series)
    if (std::isfinite(v)) blocks.push_back(v);
  const std::size_t n = blocks.size();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  if (n == 0) return {nan, nan, 0};
  double mean = 0.0;
  for (double v : blocks) mean += v;
  mean /= static_cast<double>(n);
  double error = nan;
  while (blocks.size() >= std::max<std::size_t>(min_blocks, 2)) {
    const std::size_t m = blocks.size();
    double block_mean = 0.0, variance = 0.0;
    for (double v : blocks) block_mean += v;
    block_mean /= static_cast<double>(m);
    for (double v : blocks) variance += (v - block_mean) * (v - block_mean);
    variance /= static_cast<double>(m);
    const double estimate = std::sqrt(variance / static_cast<double>(m - 1));
    error = std::isnan(error) ? estimate : std::max(error, estimate);
    for (std::size_t i = 0; i + 1 < m; i += 2) blocks[i / 2] = 0.5 * (blocks[i] + blocks[i + 1]);
    blocks.resize(m / 2);
  }
  return {mean, error, n};
}

}  // namespace oobleck
