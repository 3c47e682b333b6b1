// The `oobleck` command line: run, check, modules, bench (DESIGN.md sec. 6).
#include <spdlog/spdlog.h>

#include <csignal>
#include <cstdio>
#include <filesystem>
#include <initializer_list>
#include <iostream>
#if defined(_OPENMP)
#include <omp.h>
#endif

#include "bench/ContactsBench.hpp"
#include "bench/CouplingBench.hpp"
#include "bench/FluidBench.hpp"
#include "framework/app/CommandLine.hpp"
#include "framework/core/Error.hpp"
#include "framework/core/Progress.hpp"
#include "framework/core/Registry.hpp"
#include "framework/core/Schema.hpp"
#include "framework/sim/Run.hpp"
#include "framework/sim/RunOutput.hpp"

namespace oobleck::app {
namespace {

std::string scenario_path(const CommandLine& cl) {
  if (cl.positional.size() != 1) throw InputError("'oobleck " + cl.command + "' takes one scenario file.\n" + kUsage);
  return cl.positional.front();
}

/// " --variant NAME" when one was chosen, for the commands a message suggests.
std::string variant_option(const CommandLine& cl) { return cl.variant.empty() ? "" : " --variant " + cl.variant; }

void warn_about_groups(const Run& run) {
  for (const auto& g : run.simulation().units().groups())
    if (g.exceeded()) spdlog::warn("{} = {:.4g} exceeds its limit {:.4g} ({})", g.name, g.value, *g.limit, g.meaning);
}

/// Checks the blocks of each variant the run does not model (Run::check_blocks),
/// so that a mistake in one is found before any run, not when it is chosen.
void check_other_variants(const CommandLine& cl, const Scenario& scenario) {
  for (const auto& v : scenario.variants()) {
    if (v == cl.variant) continue;
    try {
      Run::check_blocks(Scenario::from_file(scenario_path(cl), cl.overrides, v));
    } catch (const InputError& e) {
      throw InputError("variant '" + v + "': " + e.what());
    }
  }
}

int check(const CommandLine& cl) {
  const Scenario scenario = Scenario::from_file(scenario_path(cl), cl.overrides, cl.variant);
  const Run run(scenario);
  check_other_variants(cl, scenario);
  std::cout << run.describe();
  if (!scenario.variants().empty()) {
    std::string list;
    for (const auto& v : scenario.variants()) list += (list.empty() ? "" : ", ") + v;
    std::cout << "variants: " << list << " (oobleck check " << scenario_path(cl) << " --variant NAME)\n";
  }
  warn_about_groups(run);
  std::cout << "ok\n";
  return 0;
}

/// `first`: the step this execution started from (a restarted run's rate
/// counts only the steps it has taken).
void progress_line(const Run& run, double elapsed, long first) {
  const Simulation& sim = run.simulation();
  const long step = sim.clock().step, total = sim.clock().total_steps;
  const double rate = static_cast<double>(step - first) / std::max(elapsed, 1e-9);
  std::string strain;
  if (sim.domain().sheared()) strain = fmt::format(", strain {:.3g}", sim.domain().strain(sim.clock().time()));
  std::string mlups;
  if (sim.has_lattice()) mlups = fmt::format(", {:.1f} MLUPS", rate * sim.lattice().interior_cells() / 1e6);
  spdlog::info("step {}/{} ({:.0f}%), t = {:.4g} {}{}, {:.0f} steps/s{}, ETA {:.0f} s", step, total,
               100.0 * step / std::max(total, 1L), sim.units().to_si(sim.clock().time(), dim::time),
               sim.units().label(dim::time), strain, rate, mlups, (total - step) / std::max(rate, 1e-9));
}

/// Set by SIGINT, SIGTERM or SIGHUP: the run stops after the step in progress.
volatile std::sig_atomic_t stop_signal = 0;
extern "C" void request_stop(int signal) { stop_signal = signal; }

int run(const CommandLine& cl) {
  // Before anything else, so that a signal during the set-up stops the run
  // cleanly too (it then takes no step).
  for (const int s : {SIGINT, SIGTERM, SIGHUP}) std::signal(s, request_stop);
#if defined(_OPENMP)
  if (cl.threads) omp_set_num_threads(*cl.threads);
#endif
  const Scenario scenario = Scenario::from_file(scenario_path(cl), cl.overrides, cl.variant);
  Run run(scenario);
  check_other_variants(cl, scenario);
  if (cl.out) run.set_output_directory(*cl.out);
  prepare_output_directory(run.output_directory());
  lock_output_directory(run.output_directory());
  run.enable_checkpoints();
  if (cl.restart) run.restore_checkpoint(*cl.restart);
  std::cout << run.describe();
  if (cl.restart) spdlog::info("continuing from {} at step {}", *cl.restart, run.simulation().clock().step);
  warn_about_groups(run);
  if (stop_signal != 0)
    spdlog::warn("signal {} arrived during the set-up, before the first step: stopping without stepping",
                 static_cast<int>(stop_signal));
  try {
    const long first = run.simulation().clock().step;
    run.execute([first](const Run& r, double elapsed) { progress_line(r, elapsed, first); }, &stop_signal);
  } catch (const RunError& e) {
    const bool kept = std::filesystem::exists(run.checkpoint());
    throw RunError("run '" + run.name() + "' failed at step " + std::to_string(run.simulation().clock().step) + ": " +
                   e.what() +
                   (kept ? "\nThe last checkpoint is " + run.checkpoint().string() + " (oobleck run " +
                               scenario_path(cl) + variant_option(cl) + " --restart " + run.checkpoint().string() + ")."
                         : std::string()));
  }
  run.save_checkpoint(run.checkpoint());
  const auto& contacts = run.simulation().contact_store().stats;
  if (contacts.overlaps > 0)
    spdlog::warn(
        "{} pair evaluations found overlapping spheres (contacts.overlap: count); the last at step {}: "
        "spheres {} and {}, gap {:.3g} dx",
        contacts.overlaps, contacts.last_overlap.step, contacts.last_overlap.sphere_i, contacts.last_overlap.sphere_j,
        contacts.last_overlap.gap);
  if (contacts.capped_steps > 0)
    spdlog::warn("{} fluid steps wanted more than contacts.max_substeps sub-steps", contacts.capped_steps);
  const RunFiles files = write_run_output(run, run.output_directory());
  if (stop_signal != 0) {
    spdlog::warn(
        "stopped by signal {} after step {} of {}; wrote {} and the output so far. Continue with: oobleck run {} "
        "--restart {}",
        static_cast<int>(stop_signal), run.simulation().clock().step, run.simulation().clock().total_steps,
        run.checkpoint().string(), scenario_path(cl) + variant_option(cl), run.checkpoint().string());
    return 128 + stop_signal;
  }
  spdlog::info("done: {} steps in {:.2f} s; wrote {}, {}{}, {}", run.simulation().clock().step, run.wall_seconds(),
               files.hdf5.string(), files.summary.string(), files.xdmf.empty() ? "" : ", " + files.xdmf.string(),
               run.checkpoint().string());
  return 0;
}

int modules() {
  for (const ModuleEntry* e : ModuleRegistry::instance().entries()) {
    std::cout << e->name << " (" << e->origin << ")\n  " << e->schema->doc() << "\n";
    e->schema->print(std::cout, 4);
    std::cout << "\n";
  }
  std::cout << "scenario blocks (outside modules):\n";
  Run::schema().print(std::cout, 2);
  return 0;
}

int bench(const CommandLine& cl) {
  const std::string target = cl.positional.empty() ? "fluid" : cl.positional.front();
  // An option with a few allowed words: the given one, checked, or the default.
  auto choose = [](const char* option, const std::optional<std::string>& given, std::string& chosen,
                   std::initializer_list<const char*> allowed) {
    if (!given) return;
    std::string list;
    for (const char* a : allowed) {
      if (*given == a) {
        chosen = *given;
        return;
      }
      list += (list.empty() ? "" : ", ") + std::string(a);
    }
    throw InputError("option " + std::string(option) + " = '" + *given + "': allowed " + list + ".");
  };
  if (target == "coupling") {
    bench::CouplingBenchOptions o;
    if (cl.rounds) o.rounds = *cl.rounds;
    choose("--precision", cl.precision, o.precision, {"double", "float"});
    return bench::bench_coupling(o);
  }
  if (target == "contacts") {
    bench::ContactsBenchOptions o;
    if (cl.rounds) o.steps = *cl.rounds;
    o.stability_only = cl.stability_only;
    return bench::bench_contacts(o);
  }
  if (target != "fluid")
    throw InputError("oobleck bench: unknown benchmark '" + target + "'; available: fluid, coupling, contacts.");
  bench::FluidBenchOptions o;
  if (!cl.sizes.empty()) o.sizes = cl.sizes;
  o.threads = cl.bench_threads;
  choose("--stencil", cl.stencil, o.stencil, {"D3Q19", "D3Q27"});
  choose("--collision", cl.collision, o.collision, {"trt", "bgk"});
  choose("--precision", cl.precision, o.precision, {"double", "float"});
  if (cl.seconds) o.seconds = *cl.seconds;
  if (cl.rounds) o.rounds = *cl.rounds;
  return bench::bench_fluid(o);
}

int dispatch(const CommandLine& cl) {
  if (cl.command == "run") return run(cl);
  if (cl.command == "check") return check(cl);
  if (cl.command == "modules") return modules();
  if (cl.command == "bench") return bench(cl);
  if (cl.command == "version") return std::cout << "oobleck " OOBLECK_VERSION "\n", 0;
  if (cl.command == "help") return std::cout << kUsage, 0;
  throw InputError("unknown command '" + cl.command + "'.\n" + kUsage);
}

}  // namespace
}  // namespace oobleck::app

int main(int argc, char** argv) {
  spdlog::set_pattern("[oobleck %l] %v");
  oobleck::set_progress_reporter([](const std::string& line) { spdlog::info("{}", line); });
  try {
    return oobleck::app::dispatch(oobleck::app::parse_command_line(argc, argv));
  } catch (const oobleck::InputError& e) {
    std::cerr << "oobleck: error: " << e.what() << "\n";
    return 2;
  } catch (const oobleck::RunError& e) {
    std::cerr << "oobleck: run failed: " << e.what() << "\n";
    return 1;
  } catch (const std::exception& e) {
    std::cerr << "oobleck: internal error: " << e.what() << "\n";
    return 1;
  }
}
