#pragma once
// Helpers shared by the test suite: where the tree and the build are,
// building a Run from a shipped scenario with overrides, reading fields
// back, and running the command line.
#include <Eigen/Core>
#include <filesystem>
#include <string>
#include <vector>

#include "framework/core/BlockAverage.hpp"
#include "framework/sim/Run.hpp"

namespace oobleck::test {

/// Source tree root and build tree root.
std::filesystem::path source_dir();
std::filesystem::path binary_dir();
std::filesystem::path scenario(const std::string& relative);  // scenarios/<relative>

/// A Run of a shipped scenario with --set style overrides, as its `variant` if one is named.
Run make_run(const std::string& scenario_relative, const std::vector<std::string>& overrides = {},
             const std::string& variant = "");
/// A Run from inline YAML (lattice units unless the text says otherwise).
Run make_run_text(const std::string& yaml, const std::vector<std::string>& overrides = {});

/// Steady-state mean and block-averaged error of the time-series column whose
/// name or short name (symbol) is `column`, as summary.json reports it.
BlockAverage steady(const Run& run, const std::string& column);
/// How a controlled quantity fluctuates over a run: the spread (standard
/// deviation) of `values` within each unit of strain from `from` to `to`,
/// their median, and the least-squares trend of the spreads over the whole
/// run (the slope times the number of units less one). A ringing control
/// grows its spread exponentially, so its trend exceeds its median; a
/// stable one fluctuates about a constant spread.
struct Ringing {
  double median = 0.0, trend = 0.0;
  int fewest_samples = 0;  // the fewest samples in one unit of strain
};
Ringing ringing(const std::vector<double>& strain, const std::vector<double>& values, int from, int to);

/// The critical load's onset stress sigma_0 from the units report, in lattice units.
double onset_stress(const Run& run);
/// The steady shear stress over sigma_0, sigma_tilde, with its error.
BlockAverage steady_sigma_tilde(const Run& run);

/// Sets the OpenMP thread count for its lifetime (tests whose parallel sums
/// must be reproducible, or that want both cores), restoring it however the
/// test ends; does nothing without OpenMP.
class OpenMPThreads {
 public:
  explicit OpenMPThreads(int threads);
  ~OpenMPThreads();
  OpenMPThreads(const OpenMPThreads&) = delete;
  OpenMPThreads& operator=(const OpenMPThreads&) = delete;

 private:
  int before_ = 1;
};

/// The steady-state criterion of run_to_steady for a lattice precision
/// ("double" or "float"): float's populations stop changing at its rounding.
double steady_tolerance(const std::string& precision);

/// Steps `run` until the velocity field changes by less than `tolerance`
/// (max norm, relative to the largest speed) over `interval` steps, or
/// until `max_steps`. Returns the number of steps taken.
long run_to_steady(Run& run, double tolerance, long interval, long max_steps);

/// Density, velocity (3 per cell) and viscous stress (6 per cell: xx xy xz
/// yy yz zz) of the interior, x fastest.
struct Fields {
  std::vector<double> density, velocity, viscous_stress;
  std::array<int, 3> cells;
  Eigen::Vector3d u(int x, int y, int z) const;
};
Fields fields(const Run& run);

/// u_x averaged over x and z, per y.
std::vector<double> profile_x(const Fields& f);

/// A number written with full precision, for --set overrides.
std::string num(double value);

/// Runs `oobleck <arguments>` after the shell commands `prefix` (e.g.
/// "ulimit -f 64; ") and returns its exit status and combined output.
struct CommandResult {
  int status;
  std::string output;
};
CommandResult run_oobleck(const std::string& arguments, const std::string& prefix = "");
/// As run_oobleck, and sends `signal` to the run once its output contains
/// `marker` (an event in the run, not a fixed delay, so that a slow build
/// is signalled at the same point as a fast one).
CommandResult run_oobleck_signalled(const std::string& arguments, const std::string& marker, int signal,
                                    const std::string& prefix = "");

/// Writes text to a fresh file under the test's scratch directory.
std::filesystem::path write_file(const std::string& name, const std::string& text);
std::filesystem::path scratch_dir();

}  // namespace oobleck::test
