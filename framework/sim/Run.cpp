#include "framework/sim/Run.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <set>
#include <sstream>

#include "framework/core/Error.hpp"
#include "framework/core/Memory.hpp"
#include "framework/core/Plugins.hpp"
#include "framework/core/Registry.hpp"
#include "framework/core/StateArchive.hpp"
#include "framework/sim/PairPipeline.hpp"
#include "framework/sim/PressureControl.hpp"
#include "framework/sim/ShearControl.hpp"

namespace oobleck {
namespace {

std::shared_ptr<const Schema> shared(const Schema& s) {
  return std::shared_ptr<const Schema>(&s, [](const Schema*) {});
}

const Schema& run_schema() {
  static const Schema s = [] {
    Schema s("How long to run: give exactly one of steps, time or strain.");
    s.integer("steps", "number of fluid steps").at_least(0);
    s.real("time", dim::time, "simulated time; rounded up to whole fluid steps").above(0);
    s.real("strain", dim::none,
           "accumulated shear strain, the integral of |shear_rate| dt; needs domain.shear_rate or "
           "domain.shear_stress (whose run ends when the varying rate has reached it)")
        .above(0);
    s.integer("max_steps",
              "most fluid steps for a run given by time or strain: a longer one is Stokes-rescaled, run s times "
              "faster with every rate and force scale x s (DESIGN.md sec. 2; the report gives s and the Re_p, St "
              "used)")
        .at_least(1);
    s.real("progress_interval", dim::none, "seconds of wall time between progress lines").fallback("5").above(0);
    return s;
  }();
  return s;
}

const Schema& output_schema() {
  static const Schema s = [] {
    Schema s("Where and what to write.");
    s.text("directory", "output directory (default out/<name>); --out overrides it");
    s.boolean("fields", "write the final fluid fields (velocity, density) to /fields").fallback("true");
    s.integer("checkpoint_every",
              "fluid steps between checkpoints (<name>.checkpoint, for --restart); 0: only at the end and on "
              "SIGINT/SIGTERM. Default: a tenth of the run")
        .at_least(0);
    s.integer("snapshot_every",
              "fluid steps between snapshots of the bodies in /snapshots (and <name>_bodies.xdmf); 0: none. "
              "Default: a tenth of the run")
        .at_least(0);
    s.integer("snapshot_fluid_stride",
              "add the fluid velocity at every N-th cell along each axis to the snapshots (<name>_fluid.xdmf); 0: "
              "none")
        .fallback("0")
        .at_least(0);
    return s;
  }();
  return s;
}

YAML::Node without_modules(const YAML::Node& root) {
  YAML::Node copy(YAML::NodeType::Map);
  for (const auto& item : root)
    if (item.first.as<std::string>() != "modules") copy[item.first] = item.second;
  return copy;
}

/// The run's length in fluid steps, before rounding up to whole steps.
double run_length(const ConfigNode& run, const Domain& domain) {
  const int given = int(run.given("steps")) + int(run.given("time")) + int(run.given("strain"));
  if (given != 1) run.fail("", "needs exactly one of steps, time or strain (" + std::to_string(given) + " given).");
  if (run.given("steps")) {
    if (run.given("max_steps"))
      run.fail("max_steps", "bounds a run given by time or strain; this one gives its steps.");
    return static_cast<double>(run.integer("steps"));
  }
  if (run.given("time")) return run.real("time");
  if (!domain.sheared())
    run.fail("strain", "is given, but domain.shear_rate is 0 and no domain.shear_stress is set: there is no strain "
                       "to count.");
  return run.real("strain") / std::abs(domain.shear_rate());
}

long whole_steps(double length) { return static_cast<long>(std::ceil(length - 1e-9)); }

/// Most fluid steps a run may take: past it a length is a typo or an overflow
/// (1e10 steps is four months at a thousand steps a second).
constexpr double kLongestRun = 1e10;

/// The run's fluid steps, refused naming the key when past kLongestRun.
long checked_steps(const ConfigNode& run, double length) {
  if (!(length <= kLongestRun)) {
    const char* key = run.given("steps") ? "steps" : run.given("time") ? "time" : "strain";
    std::ostringstream m;
    m << "asks for " << length << " fluid steps" << (run.given("strain") ? " (the strain over domain.shear_rate)" : "")
      << ", more than the " << kLongestRun
      << " a run may take; give a shorter run, or run.max_steps to Stokes-rescale a slow shear.";
    run.fail(key, m.str());
  }
  return whole_steps(length);
}

/// Configure order: a module that writes what another reads is configured
/// first (it may create that state); cycles fall back to name order.
std::vector<std::string> configure_order(const std::vector<std::pair<std::string, Access>>& modules) {
  std::vector<std::size_t> remaining(modules.size());
  for (std::size_t i = 0; i < modules.size(); ++i) remaining[i] = i;
  std::vector<std::string> order;
  while (!remaining.empty()) {
    std::size_t pick = remaining.front();
    bool found = false;
    for (std::size_t b : remaining) {
      bool blocked = false;
      for (std::size_t a : remaining)
        for (const auto& w : modules[a].second.writes)
          blocked =
              blocked || (a != b && std::count(modules[b].second.reads.begin(), modules[b].second.reads.end(), w));
      if (!blocked && (!found || modules[b].first < modules[pick].first)) pick = b, found = true;
    }
    order.push_back(modules[pick].first);
    remaining.erase(std::find(remaining.begin(), remaining.end(), pick));
  }
  return order;
}

}  // namespace

const Schema& Run::schema() {
  static const Schema s = [] {
    Schema s("A scenario: the units, the box, how long to run, and the modules that make up the physics.");
    s.text("name", "name of the run and its output files (default: the scenario file's stem)");
    s.text("description", "free text, kept in the output");
    s.text_list("plugins", "shared libraries adding modules; relative paths start at the scenario's directory");
    s.text_list("replace_modules", "module names a plugin may take over from a built-in module");
    s.block("units", shared(Units::schema()), Units::schema().doc()).fallback("{}");
    s.block("fluid", shared(Units::fluid_schema()), Units::fluid_schema().doc()).fallback("{}");
    s.block("domain", shared(Domain::schema()), Domain::schema().doc()).mandatory();
    s.block("run", shared(run_schema()), run_schema().doc()).mandatory();
    s.block("output", shared(output_schema()), output_schema().doc()).fallback("{}");
    s.block("contacts", shared(contacts::PairPipeline::schema()), contacts::PairPipeline::schema().doc())
        .fallback("{}");
    s.block("shear_control", shared(ShearControl::schema()), ShearControl::schema().doc()).fallback("{}");
    s.block("pressure_control", shared(PressureControl::schema()), PressureControl::schema().doc()).fallback("{}");
    return s;
  }();
  return s;
}

void Run::check_blocks(const Scenario& scenario) {
  const YAML::Node& root = scenario.root();
  const auto source = scenario.source();
  const ConfigNode units_node(root["units"], Units::schema(), "units", source, nullptr);
  const ConfigNode fluid_node(root["fluid"], Units::fluid_schema(), "fluid", source, nullptr);
  const Units units = Units::from_config(units_node, fluid_node);
  const ConfigNode top(without_modules(root), schema(), "", source, &units);
  const YAML::Node modules = root["modules"];
  if (!modules || !modules.IsMap()) return;  // the scenario's own Run refuses that
  for (const auto& item : modules) {
    const std::string name = item.first.as<std::string>();
    const ModuleEntry* entry = ModuleRegistry::instance().find(name);
    if (!entry) {
      try {
        ModuleRegistry::instance().create(name);  // its message lists the modules there are
      } catch (const InputError& e) {
        throw InputError(source->file + ":" + std::to_string(item.first.Mark().line + 1) + ": modules: " + e.what());
      }
      throw std::logic_error("Run: the registry creates module '" + name + "' but does not find it");
    }
    const ConfigNode own(item.second, *entry->schema, "modules." + name, source, &units);
  }
}

Run::Run(const Scenario& scenario) : name_(scenario.name()), variant_(scenario.variant()) {
  const YAML::Node& root = scenario.root();
  const auto source = scenario.source();

  // Plugins first: they add module names the modules map may use.
  if (root["plugins"] && root["plugins"].IsSequence()) {
    std::vector<std::filesystem::path> files;
    for (const auto& p : root["plugins"]) {
      if (!p.IsScalar() || p.Scalar().empty())
        throw InputError(source->file + ":" + std::to_string(p.Mark().line + 1) +
                         ": plugins: each entry must be the path of a shared library.");
      std::filesystem::path f(p.Scalar());
      files.push_back(f.is_absolute() ? f : scenario.directory() / f);
    }
    std::set<std::string> replace;
    if (root["replace_modules"] && root["replace_modules"].IsSequence())
      for (const auto& n : root["replace_modules"]) replace.insert(n.Scalar());
    plugin_log_ = load_plugins(files, replace);
  }

  // Units come before everything else: the other blocks convert through them.
  const ConfigNode units_node(root["units"], Units::schema(), "units", source, nullptr);
  const ConfigNode fluid_node(root["fluid"], Units::fluid_schema(), "fluid", source, nullptr);
  Units units = Units::from_config(units_node, fluid_node);
  double steps_physical = 0.0;
  {  // Stokes rescaling: a run longer than run.max_steps goes s times faster (Units.hpp).
    const ConfigNode plain(without_modules(root), schema(), "", source, &units);
    const ConfigNode run = plain.block("run");
    steps_physical = run_length(run, Domain::from_config(plain.block("domain"), units.viscosity_lattice()));
    if (run.given("max_steps") && whole_steps(steps_physical) > run.integer("max_steps"))
      units.set_stokes_scale(steps_physical / static_cast<double>(run.integer("max_steps")));
  }
  const ConfigNode top(without_modules(root), schema(), "", source, &units);
  Domain domain = Domain::from_config(top.block("domain"), units.viscosity_lattice());
  sim_ = std::make_unique<Simulation>(std::move(units), std::move(domain));
  Simulation& sim = *sim_;

  const ConfigNode run = top.block("run");
  sim.clock().total_steps = checked_steps(run, run_length(run, sim.domain()));
  if (sim.units().stokes_rescaled())
    sim.units().report("stokes_scale", sim.units().stokes_scale(), std::nullopt,
                       "Stokes rescaling: the physical run needs " + std::to_string(whole_steps(steps_physical)) +
                           " fluid steps, run.max_steps allows " + std::to_string(run.integer("max_steps")));
  progress_interval_s_ = run.real("progress_interval");
  const ConfigNode output = top.block("output");
  output_directory_ =
      output.has("directory") ? std::filesystem::path(output.text("directory")) : std::filesystem::path("out") / name_;
  write_fields_ = output.boolean("fields");
  auto every = [&](const char* key) {  // default: a tenth of the run
    return output.has(key) ? output.integer(key) : std::max(1L, sim.clock().total_steps / 10);
  };
  snapshot_every_ = every("snapshot_every");
  const int fluid_stride = static_cast<int>(output.integer("snapshot_fluid_stride"));
  checkpoint_every_ = every("checkpoint_every");

  if (sim.domain().sheared()) {
    sim.units().report("shear_rate_lattice", std::abs(sim.domain().shear_rate()), std::nullopt,
                       sim.domain().imposed_stress() ? "shear rate in 1/dt at the start of the imposed stress"
                                                     : "imposed shear rate in 1/dt");
    sim.units().report("Mach_shear", sim.domain().max_shear_speed() / std::sqrt(fluid::kCs2), sim.units().mach_limit(),
                       "largest imposed shear speed over the lattice speed of sound");
  }

  // Modules: created by name, configured writers-first, scheduled by data flow.
  const YAML::Node modules = root["modules"];
  if (modules && !modules.IsNull() && !modules.IsMap())
    throw InputError(source->file + ":" + std::to_string(modules.Mark().line + 1) +
                     ": modules must be a block of 'module_name: {parameters}' entries.");
  if (!modules || modules.IsNull() || modules.size() == 0)
    throw InputError(source->file + ": the scenario names no modules; add a 'modules:' block (see `oobleck modules`).");
  std::vector<std::pair<std::string, Access>> accesses;
  std::vector<std::unique_ptr<Module>> built;
  for (const auto& item : modules) {
    const std::string name = item.first.as<std::string>();
    for (const auto& [seen, unused] : accesses)
      if (seen == name)
        throw InputError(source->file + ":" + std::to_string(item.first.Mark().line + 1) + ": module '" + name +
                         "' is listed twice under modules; a scenario has one instance of each module.");
    try {
      built.push_back(ModuleRegistry::instance().create(name));
    } catch (const InputError& e) {
      throw InputError(source->file + ":" + std::to_string(item.first.Mark().line + 1) + ": modules: " + e.what());
    }
    accesses.emplace_back(name, built.back()->access());
  }
  // State that one module alone may set: two would act on it twice.
  for (const char* resource : {"bodies.fluid_load", "lattice.populations"}) {
    std::vector<std::string> writers;
    for (const auto& [name, access] : accesses)
      if (std::find(access.writes.begin(), access.writes.end(), resource) != access.writes.end())
        writers.push_back(name);
    if (writers.size() > 1)
      throw InputError(source->file + ": modules." + writers[0] + " and modules." + writers[1] + " both set " +
                       resource + "; a scenario has one module for it (remove one of them).");
  }
  resolved_ = YAML::Clone(top.resolved());
  if (!variant_.empty()) resolved_["name"] = name_;  // the variant's run, rerunnable as it stands
  for (const std::string& name : configure_order(accesses)) {
    // the registry named each module as the scenario did (ModuleRegistry::create)
    const auto it = std::find_if(built.begin(), built.end(), [&](const auto& m) { return m->name() == name; });
    if (it == built.end()) throw std::logic_error("Run: module '" + name + "' was ordered but not built");
    const ConfigNode own(modules[name], *ModuleRegistry::instance().find(name)->schema, "modules." + name, source,
                         &sim.units());
    (*it)->configure(own, sim);
    resolved_["modules"][name] = own.resolved();
  }
  if (sim.pair_slots().any()) {  // the pair pipeline runs the laws the modules plugged in
    auto pipeline = std::make_unique<contacts::PairPipeline>();
    pipeline->configure(top.block("contacts"), sim);
    built.push_back(std::move(pipeline));
  }
  if (const auto& reduced = sim.domain().reduced_stress()) {  // domain.sigma_tilde: sigma_0 is known now
    const DimensionlessGroup* onset = sim.units().group("sigma_0");
    if (!onset)
      top.block("domain").fail("sigma_tilde", "= " + std::to_string(*reduced) +
                                                  " is the stress over the critical load's onset stress sigma_0, "
                                                  "but no module gives sigma_0: add critical_load, or give "
                                                  "domain.shear_stress.");
    sim.domain().set_onset_stress(sim.units().to_lattice(onset->value, dim::stress));
  }
  if (sim.domain().imposed_stress()) {  // the rate follows the stress
    auto control = std::make_unique<ShearControl>();
    control->configure(top.block("shear_control"), sim,
                       run.given("strain") ? std::optional<double>(run.real("strain")) : std::nullopt);
    built.push_back(std::move(control));
  } else if (top.given("shear_control")) {
    top.fail("shear_control", "is given, but domain.shear_stress is not: it sets how the rate follows an imposed "
                              "stress.");
  } else {
    resolved_.remove("shear_control");  // its defaults mean nothing at an imposed rate
  }
  if (const auto& pressure = sim.domain().imposed_pressure()) {  // the box's height follows the pressure
    const Units& u = sim.units();
    const std::string given = "domain.pressure = " + std::to_string(u.to_si(*pressure, dim::stress)) + " " +
                              u.label(dim::stress);
    if (sim.has_lattice())
      throw InputError(given + " lets the box's height follow the particle pressure, which a lattice of fixed "
                               "cells cannot: use it with a lattice-free medium (coupling_stokes_drag in place of "
                               "fluid_lbm and coupling_nt; the paper's scenarios: --variant stokes_drag).");
    if (sim.bodies().empty() || !sim.pair_slots().any())
      throw InputError(given + " needs bodies and pair laws, whose pressure the box's height follows.");
    if (!sim.domain().sheared())
      throw InputError(given + " needs a shear (domain.shear_rate or domain.shear_stress): the control works in "
                               "strain.");
    auto control = std::make_unique<PressureControl>();
    control->configure(top.block("pressure_control"), sim);
    built.push_back(std::move(control));
  } else if (top.given("pressure_control")) {
    top.fail("pressure_control", "is given, but domain.pressure is not: it sets how the box's height follows an "
                                 "imposed pressure.");
  } else {
    resolved_.remove("pressure_control");
  }
  // A lattice flow far past the speed of sound is no flow at all: refuse it.
  if (sim.has_lattice())
    for (const auto& g : sim.units().groups())
      if (g.name.starts_with("Mach") && g.limit && !(g.value <= Units::kMachRefusal * *g.limit)) {
        std::ostringstream m;
        m << source->file << ": " << g.name << " = " << g.value << " (" << g.meaning << ") is more than "
          << Units::kMachRefusal << " times units.mach_limit = " << *g.limit << ": the lattice cannot carry that flow. Lower "
          << (g.name == "Mach_shear" ? "domain.shear_rate"
                                     : "modules.fluid_lbm.body_force or the initial flow's amplitude")
          << ", or refine units.dx.";
        throw InputError(m.str());
      }
  scheduler_ = std::make_unique<Scheduler>(std::move(built));
  scheduler_->run_phase(Phase::observe, sim);  // the state at t = 0
  if (!sim.timeseries().empty()) scheduler_->declare_timings(sim.timeseries());
  if (fluid_stride > 0 && !sim.has_lattice())
    output.fail("snapshot_fluid_stride", "= " + std::to_string(fluid_stride) +
                                             " asks for fluid snapshots, but the scenario has no fluid module.");
  if (snapshot_every_ > 0) {
    const auto frames = static_cast<std::size_t>(sim.clock().total_steps / snapshot_every_ + 2);
    const double per_frame =
        bodies::Snapshots::frame_bytes(sim.bodies()) +
        (fluid_stride > 0 ? fluid::VelocitySamples::frame_bytes(sim.lattice().cells(), fluid_stride) : 0.0);
    refuse_beyond_memory(
        static_cast<double>(frames) * per_frame,
        "keeping " + std::to_string(frames) + " snapshots (output.snapshot_every = " + std::to_string(snapshot_every_) +
            ")",
        "raise output.snapshot_every" + std::string(fluid_stride > 0 ? " or output.snapshot_fluid_stride." : "."));
    if (!sim.bodies().empty()) sim.snapshots().reserve(frames, sim.bodies());
    if (fluid_stride > 0) sim.fluid_samples().reserve(frames, sim.lattice(), fluid_stride);
    record_snapshot();
  }
}

void Run::record_snapshot() {
  Simulation& sim = *sim_;
  if (!sim.bodies().empty()) sim.snapshots().record(sim.clock().step, sim.bodies());
  if (sim.fluid_samples().enabled()) sim.fluid_samples().record(sim.clock().step, sim.lattice());
}

std::string Run::resolved_config() const {
  YAML::Emitter e;
  e << resolved_;
  return std::string(e.c_str()) + "\n";
}

std::string Run::describe() const {
  std::ostringstream s;
  s << "scenario '" << name_ << "'" << (variant_.empty() ? "" : " (variant " + variant_ + ")") << ": "
    << sim_->clock().total_steps << " fluid steps\n";
  for (const auto& line : plugin_log_) s << "  " << line << "\n";
  s << "units:\n" << sim_->units().describe();
  s << "domain:\n" << sim_->domain().describe();
  s << "pipeline (each fluid step, in order):\n" << scheduler_->describe();
  return s.str();
}

namespace {
/// The state outside the Simulation: each module's, in schedule order.
void archive_run(StateArchive& a, Simulation& sim, Scheduler& scheduler, const std::string& name) {
  std::string scenario = name;
  a.text("scenario", scenario);
  if (a.loading() && scenario != name)
    throw InputError("the checkpoint was written by scenario '" + scenario + "', not '" + name + "'.");
  sim.archive(a);
  for (const auto& m : scheduler.modules()) {
    a.scope("modules." + std::string(m->name()) + ".");
    m->archive(a);
    a.scope("");
  }
}
}  // namespace

void Run::save_checkpoint(const std::filesystem::path& path) {
  StateArchive a;
  archive_run(a, *sim_, *scheduler_, name_);
  double wall = wall_seconds();
  a.value("run.wall_seconds", wall);
  a.write(path);
}

void Run::restore_checkpoint(const std::filesystem::path& path) {
  StateArchive a = StateArchive::read(path);
  archive_run(a, *sim_, *scheduler_, name_);
  if (a.next_is("run.wall_seconds")) a.value("run.wall_seconds", wall_seconds_);  // absent before it was kept
  if (sim_->clock().step > sim_->clock().total_steps)
    throw InputError("checkpoint '" + path.string() + "' is at step " + std::to_string(sim_->clock().step) +
                     ", past this run's " + std::to_string(sim_->clock().total_steps) + " steps.");
}

double Run::execute(const std::function<void(const Run&, double)>& progress, const volatile std::sig_atomic_t* stop) {
  const auto start = std::chrono::steady_clock::now();
  stepping_ = true;
  stepping_since_ = start;
  const auto stop_clock = [this] {
    wall_seconds_ = wall_seconds();
    stepping_ = false;
  };
  try {
    steps(progress, stop, start);
  } catch (...) {  // the time stepped counts also when a step fails
    stop_clock();
    throw;
  }
  stop_clock();
  return wall_seconds_;
}

void Run::steps(const std::function<void(const Run&, double)>& progress, const volatile std::sig_atomic_t* stop,
                std::chrono::steady_clock::time_point start) {
  using clock = std::chrono::steady_clock;
  auto last = start;
  while (!finished() && !(stop && *stop)) {
    step();
    const long step = sim_->clock().step;
    if (snapshot_every_ > 0 && (step % snapshot_every_ == 0 || finished())) record_snapshot();
    if (checkpoints_ && checkpoint_every_ > 0 && step % checkpoint_every_ == 0 && !finished())
      save_checkpoint(checkpoint());
    const auto now = clock::now();
    if (progress && std::chrono::duration<double>(now - last).count() >= progress_interval_s_) {
      last = now;
      progress(*this, std::chrono::duration<double>(now - start).count());
    }
  }
}

double Run::wall_seconds() const {
  if (!stepping_) return wall_seconds_;
  return wall_seconds_ + std::chrono::duration<double>(std::chrono::steady_clock::now() - stepping_since_).count();
}

}  // namespace oobleck
