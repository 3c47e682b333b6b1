#include "tests/support/TestSupport.hpp"

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>
#if defined(_OPENMP)
#include <omp.h>
#endif

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <sstream>

#include "framework/fluid/Fields.hpp"

namespace oobleck::test {

std::filesystem::path source_dir() { return OOBLECK_SOURCE_DIR; }
std::filesystem::path binary_dir() { return OOBLECK_BINARY_DIR; }
std::filesystem::path scenario(const std::string& relative) { return source_dir() / "scenarios" / relative; }

Run make_run(const std::string& scenario_relative, const std::vector<std::string>& overrides,
             const std::string& variant) {
  return Run(Scenario::from_file(scenario(scenario_relative), overrides, variant));
}

BlockAverage steady(const Run& run, const std::string& column) {
  const Timeseries& ts = run.simulation().timeseries();
  for (const auto& c : ts.columns())
    if (c.name == column || c.symbol == column) {
      const std::span<const double> v(c.values);
      return block_average(v.subspan(std::min(ts.steady_row(), v.size())));
    }
  throw std::invalid_argument("no time-series column named " + column);
}

Ringing ringing(const std::vector<double>& strain, const std::vector<double>& values, int from, int to) {
  Ringing r;
  r.fewest_samples = std::numeric_limits<int>::max();
  std::vector<double> spreads;
  for (int unit = from; unit < to; ++unit) {
    double sum = 0.0, squares = 0.0;
    int n = 0;
    for (std::size_t k = 0; k < values.size(); ++k)
      if (strain[k] >= unit && strain[k] < unit + 1) sum += values[k], squares += values[k] * values[k], ++n;
    r.fewest_samples = std::min(r.fewest_samples, n);
    spreads.push_back(n ? std::sqrt(std::max(0.0, squares / n - (sum / n) * (sum / n))) : 0.0);
  }
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  for (std::size_t k = 0; k < spreads.size(); ++k) {
    const double x = static_cast<double>(k);
    sx += x, sy += spreads[k], sxx += x * x, sxy += x * spreads[k];
  }
  const double m = static_cast<double>(spreads.size());
  r.trend = (m * sxy - sx * sy) / (m * sxx - sx * sx) * (m - 1.0);
  std::sort(spreads.begin(), spreads.end());
  r.median = spreads[spreads.size() / 2];
  return r;
}

double onset_stress(const Run& run) {
  const Units& u = run.simulation().units();
  const DimensionlessGroup* onset = u.group("sigma_0");
  if (!onset) throw std::invalid_argument("no sigma_0 in the units report");
  return u.to_lattice(onset->value, dim::stress);
}

BlockAverage steady_sigma_tilde(const Run& run) {
  const double sigma_0 = onset_stress(run);
  const BlockAverage sigma = steady(run, "sigma_shear");
  return {sigma.mean / sigma_0, sigma.error / sigma_0, sigma.samples};
}

#if defined(_OPENMP)
OpenMPThreads::OpenMPThreads(int threads) : before_(omp_get_max_threads()) { omp_set_num_threads(threads); }
OpenMPThreads::~OpenMPThreads() { omp_set_num_threads(before_); }
#else
OpenMPThreads::OpenMPThreads(int) {}
OpenMPThreads::~OpenMPThreads() = default;
#endif

Run make_run_text(const std::string& yaml, const std::vector<std::string>& overrides) {
  return Run(Scenario::from_text(yaml, "test.yaml", overrides));
}

Eigen::Vector3d Fields::u(int x, int y, int z) const {
  const std::size_t n = static_cast<std::size_t>(x + cells[0] * (y + cells[1] * z));
  return {velocity[3 * n], velocity[3 * n + 1], velocity[3 * n + 2]};
}

Fields fields(const Run& run) {
  Fields f;
  fluid::FluidFieldArrays arrays;
  fluid::fluid_fields(run.simulation().lattice(), arrays);
  f.density = std::move(arrays.density);
  f.velocity = std::move(arrays.velocity);
  f.viscous_stress = std::move(arrays.viscous_stress);
  f.cells = run.simulation().lattice().cells();
  return f;
}

std::vector<double> profile_x(const Fields& f) {
  const auto [nx, ny, nz] = f.cells;
  std::vector<double> p(static_cast<std::size_t>(ny), 0.0);
  for (int z = 0; z < nz; ++z)
    for (int y = 0; y < ny; ++y)
      for (int x = 0; x < nx; ++x) p[static_cast<std::size_t>(y)] += f.u(x, y, z).x() / (nx * nz);
  return p;
}

double steady_tolerance(const std::string& precision) { return precision == "float" ? 1e-7 : 1e-11; }

long run_to_steady(Run& run, double tolerance, long interval, long max_steps) {
  std::vector<double> before = fields(run).velocity;
  long steps = 0;
  while (steps < max_steps) {
    for (long i = 0; i < interval; ++i) run.step();
    steps += interval;
    const std::vector<double> now = fields(run).velocity;
    double change = 0.0, scale = 1e-300;
    for (std::size_t i = 0; i < now.size(); ++i) {
      change = std::max(change, std::abs(now[i] - before[i]));
      scale = std::max(scale, std::abs(now[i]));
    }
    if (change < tolerance * scale) break;
    before = now;
  }
  return steps;
}

std::string num(double value) {
  std::ostringstream s;
  s.precision(17);
  s << value;
  return s.str();
}

CommandResult run_oobleck(const std::string& arguments, const std::string& prefix) {
  return run_oobleck_signalled(arguments, "", 0, prefix);
}

CommandResult run_oobleck_signalled(const std::string& arguments, const std::string& marker, int signal,
                                    const std::string& prefix) {
  const std::string command = prefix + "exec " + (binary_dir() / "oobleck").string() + " " + arguments + " 2>&1";
  int pipe_fds[2];
  if (::pipe(pipe_fds) != 0) return {-1, "pipe failed"};
  const pid_t pid = ::fork();
  if (pid < 0) return {-1, "fork failed"};
  if (pid == 0) {
    ::dup2(pipe_fds[1], STDOUT_FILENO);
    ::close(pipe_fds[0]);
    ::close(pipe_fds[1]);
    ::execl("/bin/sh", "sh", "-c", command.c_str(), static_cast<char*>(nullptr));
    ::_exit(127);
  }
  ::close(pipe_fds[1]);
  FILE* out = ::fdopen(pipe_fds[0], "r");
  std::string output;
  bool signalled = signal == 0;
  std::array<char, 4096> buffer{};
  while (std::fgets(buffer.data(), static_cast<int>(buffer.size()), out)) {
    output += buffer.data();
    if (!signalled && output.find(marker) != std::string::npos) {
      ::kill(pid, signal);
      signalled = true;
    }
  }
  std::fclose(out);
  int status = 0;
  ::waitpid(pid, &status, 0);
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, output};
}

std::filesystem::path scratch_dir() {
  const auto dir = binary_dir() / "test-scratch";
  std::filesystem::create_directories(dir);
  return dir;
}

std::filesystem::path write_file(const std::string& name, const std::string& text) {
  const auto path = scratch_dir() / name;
  std::filesystem::create_directories(path.parent_path());
  std::ofstream(path) << text;
  return path;
}

}  // namespace oobleck::test
