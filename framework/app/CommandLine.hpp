#pragma once
// Parsing of `oobleck <command> [arguments]` (DESIGN.md sec. 6).
#include <optional>
#include <string>
#include <vector>

namespace oobleck::app {

struct CommandLine {
  std::string command;                   // run | check | modules | bench | help | version
  std::vector<std::string> positional;   // scenario file, bench target
  std::vector<std::string> overrides;    // --set key=value
  std::string variant;                   // --variant NAME ("" for none)
  std::optional<std::string> out;        // --out DIR
  std::optional<std::string> restart;    // --restart CHECKPOINT
  std::optional<int> threads;            // --threads N
  std::vector<int> sizes;                // bench --size 64,128
  std::vector<int> bench_threads;        // bench --threads 1,2
  std::optional<std::string> stencil;    // bench --stencil
  std::optional<std::string> collision;  // bench --collision
  std::optional<std::string> precision;  // bench --precision
  std::optional<double> seconds;         // bench --seconds
  std::optional<int> rounds;             // bench --rounds
  bool stability_only = false;           // bench contacts --stability
};

/// Throws InputError on an unknown option or a missing value.
CommandLine parse_command_line(int argc, char** argv);

extern const char* const kUsage;

}  // namespace oobleck::app
