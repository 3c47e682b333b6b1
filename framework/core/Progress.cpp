#include "framework/core/Progress.hpp"

namespace oobleck {
namespace {

ProgressReporter& reporter() {
  static ProgressReporter r;
  return r;
}

}  // namespace

void set_progress_reporter(ProgressReporter r) { reporter() = std::move(r); }

void report_progress(const std::string& line) {
  if (reporter()) reporter()(line);
}

}  // namespace oobleck
