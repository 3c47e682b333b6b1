#include "bench/FluidBench.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#if defined(_OPENMP)
#include <omp.h>
#endif

#include "bench/Machine.hpp"
#include "bench/Median.hpp"
#include "bench/MemoryBandwidth.hpp"
#include "framework/core/Domain.hpp"
#include "framework/fluid/HaloFill.hpp"
#include "framework/fluid/Fields.hpp"
#include "framework/fluid/Precision.hpp"
#include "framework/fluid/StreamCollide.hpp"

namespace oobleck::bench {
namespace {

/// MLUPS of one periodic box, sampled repeatedly.
class FluidCase {
 public:
  FluidCase(int n, const FluidBenchOptions& o)
      : domain_({n, n, n}, {"periodic", "periodic", "periodic"}, 0.0),
        lattice_(
            o.stencil == "D3Q27" ? fluid::StencilTable::of<fluid::D3Q27>() : fluid::StencilTable::of<fluid::D3Q19>(),
            domain_.cells(), fluid::FluidModel{kTau, Eigen::Vector3d::Zero()}, fluid::precision_named(o.precision)),
        fill_(lattice_.stencil(), domain_),
        relaxation_(o.collision == "bgk" ? fluid::Relaxation::bgk(kTau) : fluid::Relaxation::trt(kTau, 3.0 / 16.0)) {
    fluid::initialize_equilibrium(lattice_, [](const Eigen::Vector3d&, double& rho, Eigen::Vector3d& u) {
      rho = 1.0;
      u = {0.01, 0.0, 0.0};
    });
    fill_(lattice_, domain_, 0.0);
    const auto start = clock::now();
    step(true);  // warm-up, and the calibration of the number of steps per sample
    const double once = std::chrono::duration<double>(clock::now() - start).count();
    steps_ = std::max(2, static_cast<int>(o.seconds / std::max(once, 1e-6)));
  }

  /// (sweep MLUPS, step MLUPS): stream-collide alone, and with the halo fill.
  std::pair<double, double> sample() {
    const double cells = static_cast<double>(lattice_.interior_cells()) * steps_;
    auto start = clock::now();
    for (int s = 0; s < steps_; ++s) step(false);
    const double sweep = std::chrono::duration<double>(clock::now() - start).count();
    start = clock::now();
    for (int s = 0; s < steps_; ++s) step(true);
    const double full = std::chrono::duration<double>(clock::now() - start).count();
    return {cells / sweep / 1e6, cells / full / 1e6};
  }

 private:
  using clock = std::chrono::steady_clock;
  static constexpr double kTau = 0.8;

  void step(bool with_halo) {
    fluid::stream_collide(lattice_, relaxation_, true);
    lattice_.swap();
    if (with_halo) fill_(lattice_, domain_, 0.0, true);
  }

  Domain domain_;
  fluid::Lattice lattice_;
  fluid::HaloFill fill_;
  fluid::Relaxation relaxation_;
  int steps_ = 2;
};

}  // namespace

int bench_fluid(const FluidBenchOptions& o) {
  std::vector<int> threads = o.threads;
  int available = 1;
#if defined(_OPENMP)
  available = omp_get_max_threads();
#endif
  if (threads.empty())
    for (int t = 1; t <= available; ++t) threads.push_back(t);
  const int q = o.stencil == "D3Q27" ? 27 : 19;
  const fluid::Precision precision = fluid::precision_named(o.precision);
  const bool single = precision == fluid::Precision::f32;
  const double bytes = 2.0 * q * static_cast<double>(fluid::population_bytes(precision));
  std::printf("oobleck bench fluid: %s %s, %s precision, periodic box, fused pull stream-collide\n",
              o.stencil.c_str(), o.collision == "bgk" ? "BGK" : "TRT", o.precision.c_str());
  std::printf("%s\n", machine_line().c_str());
  std::printf("bytes per cell update: %.0f (one read and one write of %d populations, %s)\n", bytes, q,
              single ? "floats f - w, relaxed in double" : "doubles");
  std::printf("roofline = copy bandwidth (streaming stores, which the kernel uses where they are faster) / %.0f B\n",
              bytes);
  std::printf("medians over %d rounds, each a copy measurement and %.1f s of stepping\n", o.rounds, 2 * o.seconds);
  std::printf("%6s %7s %12s %12s %12s %12s %12s %9s\n", "size", "threads", "copy GB/s", "copy-NT GB/s", "roofline",
              "sweep MLUPS", "step MLUPS", "of roof");
  for (int t : threads) {
#if defined(_OPENMP)
    omp_set_num_threads(t);
#endif
    const CopyBench copy;
    for (int n : o.sizes) {
      FluidCase fluid_case(n, o);
      // Bandwidth and MLUPS alternate, round by round, so that both see the
      // same state of a shared machine; the table gives medians over rounds.
      std::vector<double> cached, streaming, sweep, step, fraction;
      for (int round = 0; round < o.rounds; ++round) {
        const Bandwidth bw = copy.measure();
        const auto [sweep_mlups, step_mlups] = fluid_case.sample();
        cached.push_back(bw.cached_stores);
        streaming.push_back(bw.streaming_stores);
        sweep.push_back(sweep_mlups);
        step.push_back(step_mlups);
        fraction.push_back(step_mlups / (bw.streaming_stores * 1e9 / bytes / 1e6));
      }
      std::printf("%4d^3 %7d %12.1f %12.1f %12.1f %12.1f %12.1f %8.0f%%\n", n, t, median(cached), median(streaming),
                  median(streaming) * 1e9 / bytes / 1e6, median(sweep), median(step), 100.0 * median(fraction));
      std::fflush(stdout);
    }
  }
  return 0;
}

}  // namespace oobleck::bench
