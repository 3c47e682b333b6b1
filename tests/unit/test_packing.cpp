// Dense random packings (framework/bodies/Packing via shape_clumps): the
// requested volume fraction is reached exactly and no two bodies come closer
// than the requested gap, for polydisperse spheres and for clumps;
// the same seed gives the same packing.
#include <catch2/catch.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>

#include "framework/bodies/NeighbourList.hpp"
#include "framework/core/Error.hpp"
#include "tests/support/TestSupport.hpp"

using namespace oobleck;

namespace {

double smallest_gap(const Run& run) {
  const auto& b = run.simulation().bodies();
  const Domain& d = run.simulation().domain();
  bodies::NeighbourList list(1.0, 1.0);
  list.build(b, d, 0.0);
  double gap = 1e300;
  for (const auto& [i, j] : list.pairs())
    gap = std::min(gap, d.separation(b.sphere_position[static_cast<std::size_t>(i)],
                                     b.sphere_position[static_cast<std::size_t>(j)], 0.0)
                                .norm() -
                            b.radius[static_cast<std::size_t>(i)] - b.radius[static_cast<std::size_t>(j)]);
  return gap;
}

double volume_fraction(const Run& run) {
  double v = 0.0;
  for (double x : run.simulation().bodies().volume) v += x;
  return v / run.simulation().domain().volume();
}

}  // namespace

TEST_CASE("the paper's system packs to phi = 0.56 with no pair closer than the gap", "[bodies][packing]") {
  // 96 x 64 x 96 cells, a = 4 +- 0.2 (the paper's 8 um +- 0.4 um diameter at 1 um cells).
  const std::string yaml = R"(domain: {cells: [96, 64, 96]}
run: {steps: 0}
modules:
  shape_clumps:
    radius: 4
    radius_std: 0.2
    packing: {volume_fraction: 0.56, gap: 0.04, seed: 5}
)";
  const auto start = std::chrono::steady_clock::now();
  Run run = test::make_run_text(yaml);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  INFO(run.simulation().bodies().size() << " spheres packed in " << seconds << " s");
  CHECK(run.simulation().bodies().size() > 600);
  CHECK(volume_fraction(run) == Approx(0.56).epsilon(1e-12));
  CHECK(smallest_gap(run) >= 0.04);
  // Reproducible: the same seed, the same first body.
  Run again = test::make_run_text(yaml);
  CHECK(again.simulation().bodies().position[0] == run.simulation().bodies().position[0]);
}

TEST_CASE("spheres pack to phi = 0.60 and clumps to phi = 0.50", "[bodies][packing]") {
  Run spheres = test::make_run_text(
      "domain: {cells: [40, 40, 40]}\nrun: {steps: 0}\nmodules:\n  shape_clumps:\n    radius: 3\n"
      "    radius_std: 0.15\n    packing: {volume_fraction: 0.6, gap: 0.03, seed: 2}\n");
  CHECK(volume_fraction(spheres) == Approx(0.6).epsilon(1e-12));
  CHECK(smallest_gap(spheres) >= 0.03);
  Run clumps = test::make_run_text(
      "domain: {cells: [40, 40, 40]}\nrun: {steps: 0}\nmodules:\n  shape_clumps:\n    shape: clump\n"
      "    radius: 3.5\n    clump: {spheres: 4, templates: 4}\n    packing: {volume_fraction: 0.5, gap: 0.03, seed: "
      "3}\n");
  CHECK(volume_fraction(clumps) == Approx(0.5).epsilon(1e-12));
  CHECK(smallest_gap(clumps) >= 0.03);
  CHECK(clumps.simulation().bodies().sphere_count() == 4 * clumps.simulation().bodies().size());
}

TEST_CASE("a packing between walls keeps half the gap from the walls", "[bodies][packing]") {
  Run run = test::make_run_text(
      "domain: {cells: [30, 30, 30], boundary: {y: walls}}\nrun: {steps: 0}\nmodules:\n  shape_clumps:\n"
      "    radius: 3\n    packing: {volume_fraction: 0.45, gap: 0.1}\n");
  const auto& b = run.simulation().bodies();
  for (std::size_t s = 0; s < b.sphere_count(); ++s) {
    CHECK(b.sphere_position[s].y() - b.radius[s] >= 0.05);
    CHECK(30.0 - b.sphere_position[s].y() - b.radius[s] >= 0.05);
  }
  CHECK(smallest_gap(run) >= 0.1);
}

TEST_CASE("a bidisperse packing holds its volume share in bodies of two radii, at the exact phi", "[bodies][packing]") {
  // The 1 : 1.4 equal-volume mix of Mari, Seto, Morris & Denn, J. Rheol. 58, 1693 (2014).
  Run run = test::make_run_text(
      "domain: {cells: [40, 40, 40]}\nrun: {steps: 0}\nmodules:\n  shape_clumps:\n    radius: 2.5\n"
      "    packing: {volume_fraction: 0.5, gap: 0.03, seed: 4, sizes: bidisperse, size_ratio: 1.4, "
      "large_volume_share: 0.5}\n");
  const auto& b = run.simulation().bodies();
  const double small = *std::min_element(b.radius.begin(), b.radius.end());
  double large_volume = 0.0, total = 0.0, one_large = 0.0;
  std::size_t larges = 0;
  for (std::size_t i = 0; i < b.size(); ++i) {
    const double r = b.radius[static_cast<std::size_t>(b.first_sphere[i])];
    const bool large = std::abs(r - 1.4 * small) <= 1e-12 * small;
    CHECK((large || std::abs(r - small) <= 1e-12 * small));  // one of the two radii, scaled alike
    total += b.volume[i];
    if (large) large_volume += b.volume[i], one_large = b.volume[i], ++larges;
  }
  CHECK(larges > 50);
  CHECK(std::abs(large_volume / total - 0.5) <= one_large / total);  // exact to one body's volume
  CHECK(small == Approx(2.5).epsilon(0.01));                           // the scaling to phi is slight
  CHECK(volume_fraction(run) == Approx(0.5).epsilon(1e-12));
  CHECK(smallest_gap(run) >= 0.03);
}

TEST_CASE("lognormal radii have the asked mean and spread, and their logarithm is Gaussian", "[bodies][packing]") {
  // m = 2.5, s = 0.9: sigma^2 = ln(1 + s^2 / m^2), mu = ln m - sigma^2 / 2 (SizeDistribution.hpp). A Gaussian
  // of that spread would be refused (3 s > m).
  Run run = test::make_run_text(
      "domain: {cells: [64, 64, 64]}\nrun: {steps: 0}\nmodules:\n  shape_clumps:\n    radius: 2.5\n"
      "    radius_std: 0.9\n    packing: {volume_fraction: 0.3, gap: 0.03, seed: 6, sizes: lognormal}\n");
  const auto& r = run.simulation().bodies().radius;
  const double n = static_cast<double>(r.size());
  REQUIRE(n > 600);
  double mean = 0.0, log_mean = 0.0;
  for (double x : r) mean += x / n, log_mean += std::log(x) / n;
  double log_var = 0.0, log_m3 = 0.0;
  for (double x : r) {
    const double d = std::log(x) - log_mean;
    log_var += d * d / n, log_m3 += d * d * d / n;
  }
  const double sigma = std::sqrt(std::log1p(0.9 * 0.9 / (2.5 * 2.5))), mu = std::log(2.5) - 0.5 * sigma * sigma;
  // Cut at 3 sigma the standard deviation of ln a is sigma sqrt(1 - 6 phi(3) / (1 - 2 Phi(-3))) = 0.98658 sigma.
  const double cut_sigma = 0.98658 * sigma;
  // Four standard errors of each sample statistic (mean: s / sqrt(n); standard deviation: sigma / sqrt(2 n);
  // skewness: sqrt(6 / n)).
  CHECK(std::abs(mean - 2.5) <= 4.0 * 0.9 / std::sqrt(n));
  CHECK(std::abs(log_mean - mu) <= 4.0 * sigma / std::sqrt(n));
  CHECK(std::abs(std::sqrt(log_var) - cut_sigma) <= 4.0 * sigma / std::sqrt(2.0 * n));
  CHECK(std::abs(log_m3 / std::pow(log_var, 1.5)) <= 4.0 * std::sqrt(6.0 / n));
  CHECK(volume_fraction(run) == Approx(0.3).epsilon(1e-12));
  CHECK(smallest_gap(run) >= 0.03);
}

TEST_CASE("size-distribution keys that do not fit the distribution are refused naming them", "[bodies][packing]") {
  const std::string head = "domain: {cells: [20, 20, 20]}\nrun: {steps: 0}\nmodules:\n  shape_clumps:\n    radius: 2\n";
  auto refusal = [&](const std::string& rest) {
    try {
      test::make_run_text(head + rest);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  CHECK_THAT(refusal("    packing: {volume_fraction: 0.3, size_ratio: 1.4}\n"),
             Catch::Contains("modules.shape_clumps.packing.size_ratio") && Catch::Contains("sizes: bidisperse"));
  CHECK_THAT(refusal("    packing: {volume_fraction: 0.3, sizes: bidisperse, size_ratio: 1.4}\n"),
             Catch::Contains("large_volume_share") && Catch::Contains("is needed"));
  CHECK_THAT(refusal("    radius_std: 0.1\n    packing: {volume_fraction: 0.3, sizes: bidisperse, size_ratio: 1.4, "
                     "large_volume_share: 0.5}\n"),
             Catch::Contains("radius_std") && Catch::Contains("two radii"));
  CHECK_THAT(refusal("    radius_std: 0.7\n    packing: {volume_fraction: 0.3}\n"),
             Catch::Contains("radius_std") && Catch::Contains("lognormal allows"));
  CHECK_THAT(refusal("    packing: {volume_fraction: 0.3, sizes: bimodal}\n"),
             Catch::Contains("sizes") && Catch::Contains("bidisperse"));
}

TEST_CASE("bidisperse and lognormal packings are the same from the same seed", "[bodies][packing]") {
  for (const char* sizes : {"sizes: bidisperse, size_ratio: 1.4, large_volume_share: 0.5", "sizes: lognormal"}) {
    INFO(sizes);
    const std::string yaml = std::string("domain: {cells: [24, 24, 24]}\nrun: {steps: 0}\nmodules:\n  shape_clumps:\n"
                                         "    radius: 2\n") +
                             (std::string(sizes) == "sizes: lognormal" ? "    radius_std: 0.5\n" : "") +
                             "    packing: {volume_fraction: 0.4, gap: 0.03, seed: 9, " + sizes + "}\n";
    Run a = test::make_run_text(yaml), b = test::make_run_text(yaml);
    const auto &pa = a.simulation().bodies(), &pb = b.simulation().bodies();
    REQUIRE(pa.size() == pb.size());
    for (std::size_t i = 0; i < pa.size(); ++i) {
      CHECK(pa.position[i] == pb.position[i]);
      CHECK(pa.volume[i] == pb.volume[i]);
    }
  }
}
