// The pack helpers of Simd.hpp that the sweep's solid coupling uses: the
// transposing lane sums, which hand each solid the momentum of a pack of
// cells (every sum is its pack's lanes added up, whatever the number of
// packs), and the widening of a pack's float weights to doubles.
#include <catch2/catch.hpp>

#include <cmath>
#include <random>

#include "framework/fluid/Simd.hpp"

using oobleck::fluid::kPackWidth;
using oobleck::fluid::lane_sums;
using oobleck::fluid::Pack;
using oobleck::fluid::widen;

namespace {

/// Checks lane_sums on N packs of random numbers against the sums lane by lane.
template <std::size_t N>
void check_sums(std::mt19937& random) {
  std::uniform_real_distribution<double> value(-1.0, 1.0);
  Pack v[N];
  for (auto& pack : v)
    for (int l = 0; l < kPackWidth; ++l) pack[l] = value(random);
  const auto sums = lane_sums(v);
  for (std::size_t k = 0; k < N; ++k) {
    double expected = 0.0, size = 0.0;
    for (int l = 0; l < kPackWidth; ++l) expected += v[k][l], size += std::abs(v[k][l]);
    // Only the order of the additions differs: kPackWidth roundings of at most size * 2^-53 each.
    CHECK(std::abs(sums[k] - expected) <= kPackWidth * 0x1p-53 * size);
  }
}

}  // namespace

TEST_CASE("lane sums add up each pack's lanes, for fewer, as many and more packs than lanes", "[unit][lbm]") {
  std::mt19937 random(7);
  check_sums<1>(random);
  check_sums<6>(random);
  check_sums<kPackWidth>(random);
  check_sums<kPackWidth + 3>(random);
  check_sums<3 * kPackWidth>(random);

  // Whole numbers add exactly in any order: each lane of each pack told apart.
  Pack v[kPackWidth + 1];
  for (int k = 0; k <= kPackWidth; ++k)
    for (int l = 0; l < kPackWidth; ++l) v[k][l] = (k + 1) * 100.0 + l;
  const auto sums = lane_sums(v);
  for (int k = 0; k <= kPackWidth; ++k)
    CHECK(sums[static_cast<std::size_t>(k)] == (k + 1) * 100.0 * kPackWidth + kPackWidth * (kPackWidth - 1) / 2);
}

TEST_CASE("widening a pack of floats gives each lane its own float, exactly", "[unit][lbm]") {
  // Read from an offset that is no multiple of a vector's size, as from a PackSolids row.
  std::mt19937 random(5);
  std::uniform_real_distribution<float> value(-2.0f, 2.0f);
  float floats[kPackWidth + 1];
  for (float& f : floats) f = value(random);
  floats[1] = 0x1p-149f;  // the smallest subnormal: widened exactly too
  const Pack wide = widen(floats + 1);
  for (int l = 0; l < kPackWidth; ++l) CHECK(wide[l] == static_cast<double>(floats[l + 1]));
}
