#pragma once
// Progress lines from long work outside the step loop (a packing's
// relaxation, for one): the framework says how far it is, the application
// decides where the line goes. Without a reporter nothing is printed.
#include <chrono>
#include <functional>
#include <string>

namespace oobleck {

using ProgressReporter = std::function<void(const std::string& line)>;

/// Installs the reporter that report_progress hands its lines to.
void set_progress_reporter(ProgressReporter reporter);
void report_progress(const std::string& line);

/// Says when a progress line is due: once every `interval` of wall time.
class ProgressTimer {
 public:
  explicit ProgressTimer(std::chrono::duration<double> interval = std::chrono::seconds(5)) : interval_(interval) {}
  bool due() {
    const auto now = std::chrono::steady_clock::now();
    if (now - last_ < interval_) return false;
    last_ = now;
    return true;
  }

 private:
  std::chrono::duration<double> interval_;
  std::chrono::steady_clock::time_point last_ = std::chrono::steady_clock::now();
};

}  // namespace oobleck
