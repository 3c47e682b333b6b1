#pragma once
// What a benchmark ran on, printed with its figures: a figure means little
// without the CPU that gave it.
#include <algorithm>
#include <atomic>
#include <chrono>
#include <fstream>
#include <string>

#include "framework/core/Threads.hpp"

namespace oobleck::bench {

/// "cpu: <model name from /proc/cpuinfo>, <threads> threads".
inline std::string machine_line() {
  std::string model = "unknown CPU";
  std::ifstream cpuinfo("/proc/cpuinfo");
  for (std::string line; std::getline(cpuinfo, line);)
    if (line.rfind("model name", 0) == 0) {
      const auto colon = line.find(':');
      if (colon != std::string::npos) model = line.substr(colon + 2);
      break;
    }
  return "cpu: " + model + ", " + std::to_string(thread_count()) + " threads";
}

/// One-way time, in ns, for a cache line written by OpenMP thread 0 to
/// reach thread 1 and back half-way: a flag bounced between the two, the
/// best of three rounds of 20 000 (0 with fewer than two threads). The
/// short loops of the contact sub-steps hand data between the cores every
/// few microseconds, so their time follows this figure, which on a shared
/// machine changes with where the host places the two vCPUs.
inline double handoff_nanoseconds() {
  if (thread_count() < 2) return 0.0;
  constexpr int kBounces = 20000;
  double best = 1e300;
  for (int round = 0; round < 3; ++round) {
    alignas(64) std::atomic<int> flag{0};
    std::chrono::steady_clock::time_point start;
#pragma omp parallel num_threads(2)
    {
      const int me = thread_id();
#pragma omp barrier
      if (me == 0) start = std::chrono::steady_clock::now();
      for (int k = 0; k < kBounces; ++k) {
        while (flag.load(std::memory_order_acquire) != 2 * k + me) {
        }
        flag.store(2 * k + me + 1, std::memory_order_release);
      }
    }
    const double ns = std::chrono::duration<double, std::nano>(std::chrono::steady_clock::now() - start).count();
    best = std::min(best, ns / (2.0 * kBounces));
  }
  return best;
}

}  // namespace oobleck::bench
