// Steady-state error bars by blocking (framework/core/BlockAverage.hpp,
// Flyvbjerg & Petersen, J. Chem. Phys. 91, 461, 1989).
//  - Independent samples of variance s^2: the error of the mean is s / sqrt(N).
//  - An AR(1) series x_k = a x_{k-1} + noise, of stationary variance s^2, has
//    correlated samples; the error of its mean is s / sqrt(N) sqrt((1 + a) / (1 - a))
//    (Priestley, Spectral Analysis and Time Series, 1981, sec. 5.3), which the
//    naive estimate misses by that factor and blocking must recover.
// Tolerances: the blocking estimate at 8 blocks scatters by about 1/sqrt(14), and
// we report the largest level, so the band is wide on the upper side.
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "framework/core/BlockAverage.hpp"

using namespace oobleck;

TEST_CASE("blocking gives the error of the mean of independent samples", "[unit][statistics]") {
  std::mt19937_64 rng(7);
  std::normal_distribution<double> noise(2.0, 1.0);
  std::vector<double> x(4096);
  for (double& v : x) v = noise(rng);
  const BlockAverage b = block_average(x);
  const double expected = 1.0 / std::sqrt(4096.0);
  INFO("error " << b.error << " against " << expected);
  CHECK(b.samples == 4096);
  CHECK(b.mean == Approx(2.0).margin(4 * expected));
  CHECK(b.error > 0.8 * expected);
  CHECK(b.error < 1.6 * expected);
}

TEST_CASE("blocking recovers the error of a correlated series", "[unit][statistics]") {
  const double a = 0.9;
  std::mt19937_64 rng(11);
  std::normal_distribution<double> noise(0.0, std::sqrt(1.0 - a * a));  // stationary variance 1
  std::vector<double> x(1 << 15);
  double v = 0.0;
  for (double& out : x) out = v = a * v + noise(rng);
  const BlockAverage b = block_average(x);
  const double naive = 1.0 / std::sqrt(static_cast<double>(x.size()));
  const double expected = naive * std::sqrt((1.0 + a) / (1.0 - a));
  INFO("error " << b.error << " against " << expected << " (naive " << naive << ")");
  CHECK(b.error > 0.7 * expected);
  CHECK(b.error < 1.6 * expected);
}

TEST_CASE("blocking skips unobserved rows and says when there are too few", "[unit][statistics]") {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const std::vector<double> constant = {3.0, nan, 3.0, 3.0, 3.0, 3.0, 3.0, 3.0, 3.0, 3.0};
  const BlockAverage c = block_average(constant);
  CHECK(c.samples == 9);
  CHECK(c.mean == 3.0);
  CHECK(c.error == 0.0);
  const BlockAverage few = block_average(std::vector<double>{1.0, 2.0, 3.0});
  CHECK(few.mean == 2.0);
  CHECK(std::isnan(few.error));
}
