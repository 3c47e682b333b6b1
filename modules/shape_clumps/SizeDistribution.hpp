#pragma once
// The equivalent-volume radii a packing draws (shape_clumps.packing.sizes),
// before the packer scales them all alike to the exact volume fraction:
//
//   gaussian    a = m + s g, g ~ N(0, 1) cut at |g| <= 3 (m = radius, s = radius_std; 3 s < m)
//   lognormal   ln a = mu + sigma g, g cut at |g| <= 3, with sigma^2 = ln(1 + s^2 / m^2) and
//               mu = ln m - sigma^2 / 2, so that a has mean m and standard deviation s
//   bidisperse  a = m for the small bodies, r m for the large (r = size_ratio), their
//               solid volumes in the share x : 1 - x (x = large_volume_share); Mari,
//               Seto, Morris & Denn, J. Rheol. 58, 1693 (2014): r = 1.4, x = 1/2
//
// Bidisperse bodies are drawn in turn, each time of the species whose share
// of the volume drawn so far is below its target, so that the shares are
// exact to one body's volume whatever the shapes' volumes.
#include <functional>
#include <random>
#include <string>
#include <vector>

namespace oobleck {

class ConfigNode;

class SizeDistribution {
 public:
  /// Reads radius and radius_std of `own` and sizes, size_ratio and
  /// large_volume_share of its packing block; refuses, naming the key, a
  /// combination that does not define a distribution.
  static SizeDistribution from_config(const ConfigNode& own, const ConfigNode& packing);

  /// Radii of bodies whose volumes, volume(radius, index), sum to at least
  /// `target`, the last one taking the sum past it; `drawn` receives that sum.
  std::vector<double> draw(double target, const std::function<double(double, std::size_t)>& volume,
                           std::mt19937_64& rng, double& drawn) const;

  /// Smallest radius the distribution can draw.
  double smallest() const;
  /// "bidisperse 1 : 1.4, large bodies 0.5 of the volume", for the pipeline's description.
  std::string describe() const;

 private:
  enum class Kind { gaussian, lognormal, bidisperse };
  Kind kind_ = Kind::gaussian;
  double radius_ = 0.0, radius_std_ = 0.0;  // m and s
  double log_mean_ = 0.0, log_std_ = 0.0;   // lognormal: mu and sigma of ln a
  double ratio_ = 1.0, share_ = 0.0;        // bidisperse: r and x
};

}  // namespace oobleck
