#pragma once
// Mean and standard error of a correlated time series by blocking
// (Flyvbjerg & Petersen, J. Chem. Phys. 91, 461, 1989): the series is halved
// into blocks of 2, 4, 8, ... samples; the error estimate of the block means,
//   err_k = sqrt(var(block means) / (n_k - 1)),
// grows with the block length until blocks are longer than the correlation
// time and then levels off. We report the largest estimate over the levels
// that keep at least `min_blocks` blocks, a conservative plateau.
#include <cstddef>
#include <span>

namespace oobleck {

struct BlockAverage {
  double mean;
  double error;         // NaN with fewer than min_blocks samples
  std::size_t samples;  // finite samples used
};

/// Skips non-finite entries (steps where the quantity was not observed).
BlockAverage block_average(std::span<const double> series, std::size_t min_blocks = 8);

}  // namespace oobleck
