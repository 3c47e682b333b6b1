#include "bench/CouplingBench.hpp"

#include <chrono>
#include <cstdio>
#include <map>
#include <string>

#include "framework/bodies/NeighbourList.hpp"
#include "framework/core/Run.hpp"

namespace oobleck::bench {
namespace {

const char* kFluid = R"(domain:
  cells: [96, 64, 96]
  boundary: {y: lees_edwards}
  shear_rate: 1.0e-4
run: {steps: 1000000}
modules:
  fluid_lbm: {initial: {flow: shear}}
)";

/// The remap distance with which the third column runs (CouplingNT.hpp).
constexpr double kRemapDistance = 0.05;

std::string with_bodies(double phi, double remap_distance) {
  return std::string(kFluid) +
         "  shape_clumps:\n    radius: 4\n    radius_std: 0.2\n    packing: {volume_fraction: " + std::to_string(phi) +
         ", gap: 0.04, seed: 1}\n  coupling_nt: {remap_distance: " + std::to_string(remap_distance) + "}\n";
}

/// Seconds per step of each "phase: module" over `steps` steps after a warm-up.
std::map<std::string, double> profile(Run& run, int steps) {
  for (int s = 0; s < 3; ++s) run.step();
  std::map<std::string, double> before, per_step;
  for (const auto& t : run.scheduler().timings())
    before[std::string(phase_name(t.phase)) + ": " + t.module] = t.seconds;
  for (int s = 0; s < steps; ++s) run.step();
  for (const auto& t : run.scheduler().timings()) {
    const std::string key = std::string(phase_name(t.phase)) + ": " + t.module;
    per_step[key] = (t.seconds - before[key]) / steps;
  }
  return per_step;
}

double sum(const std::map<std::string, double>& m) {
  double s = 0.0;
  for (const auto& [k, v] : m) s += v;
  return s;
}

}  // namespace

int bench_coupling(const CouplingBenchOptions& o) {
  std::printf(
      "oobleck bench coupling: 96 x 64 x 96 cells, Lees-Edwards shear, D3Q19 TRT; bodies a = 4 +- 0.2, phi = %.2f\n",
      o.volume_fraction);
  Run fluid(Scenario::from_text(kFluid, "bench-fluid"));
  const auto start = std::chrono::steady_clock::now();
  Run coupled(Scenario::from_text(with_bodies(o.volume_fraction, 0.0), "bench-coupled"));
  const double setup = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  Run lagged(Scenario::from_text(with_bodies(o.volume_fraction, kRemapDistance), "bench-lagged"));
  const auto& b = coupled.simulation().bodies();
  std::printf("%zu spheres packed in %.2f s (setup, once)\n", b.size(), setup);

  const auto alone = profile(fluid, o.steps);
  const auto with = profile(coupled, o.steps);
  const auto with_lag = profile(lagged, o.steps);
  std::printf("%-34s %14s %14s %14s\n", "phase: module", "fluid ms/step", "coupled", "remap 0.05 dx");
  for (const auto& [key, seconds] : with) {
    const auto it = alone.find(key);
    std::printf("%-34s %14s %14.2f %14.2f\n", key.c_str(),
                it == alone.end() ? "-" : std::to_string(it->second * 1e3).substr(0, 6).c_str(), seconds * 1e3,
                with_lag.at(key) * 1e3);
  }
  const double base = sum(alone), total = sum(with), total_lag = sum(with_lag);
  std::printf("%-34s %14.2f %14.2f %14.2f   coupling adds %.0f%% (%.0f%% with remap 0.05 dx)\n", "step", base * 1e3,
              total * 1e3, total_lag * 1e3, 100.0 * (total - base) / base, 100.0 * (total_lag - base) / base);

  // The neighbour list the contact modules will use: one build, and one check.
  bodies::NeighbourList list(0.4, 0.4);
  auto t0 = std::chrono::steady_clock::now();
  list.build(b, coupled.simulation().domain(), coupled.simulation().clock().time());
  const double build = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  t0 = std::chrono::steady_clock::now();
  const bool stale = list.needs_rebuild(b, coupled.simulation().domain(), coupled.simulation().clock().time());
  const double check = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::printf("neighbours: build %.2f ms (%zu pairs), rebuild check %.3f ms%s\n", build * 1e3, list.pairs().size(),
              check * 1e3, stale ? " (stale)" : "");
  return 0;
}

}  // namespace oobleck::bench
