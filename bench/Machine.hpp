#pragma once
// What a benchmark ran on, printed with its figures: a figure means little
// without the CPU that gave it.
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

}  // namespace oobleck::bench
