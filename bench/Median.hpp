#pragma once
// The median of a sample: benchmarks on shared machines report medians over
// rounds, each round measuring every variant over the same seconds.
#include <algorithm>
#include <vector>

namespace oobleck::bench {

inline double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t m = v.size() / 2;
  return v.size() % 2 ? v[m] : 0.5 * (v[m - 1] + v[m]);
}

}  // namespace oobleck::bench
