#include "bench/ContactsBench.hpp"

#include <cstdio>
#include <numbers>
#include <string>

#include "bench/Machine.hpp"
#include "framework/sim/Run.hpp"
#include "framework/sim/Simulation.hpp"

namespace oobleck::bench {
namespace {

constexpr double kShearRate = 1e-3, kViscosity = 1.0 / 6.0, kRadius = 4.0, kLayer = 0.004;

/// F_CL at sigma / sigma_0 = ratio, sigma = eta_f gamma_dot.
double critical_load(double ratio) {
  return kViscosity * kShearRate / ratio * 6.0 * std::numbers::pi * kRadius * kRadius;
}

/// The contact keys of a strategy: "implicit" (the network solve,
/// contacts.integration: implicit, friction explicit as in paper/base.yaml),
/// "newton" (the same with Newton's corrections to backward Euler in the
/// gaps, contacts.newton_iterations), "pairwise" (explicit contacts, each
/// pair's lubrication by backward Euler) or "explicit" (all laws explicit).
std::string contacts_keys(const std::string& strategy) {
  if (strategy == "implicit") return "integration: implicit, implicit_friction: false";
  if (strategy == "newton") return "integration: implicit, implicit_friction: false, newton_iterations: 30";
  return "integration: explicit";
}
std::string lubrication_keys(const std::string& strategy) {
  return strategy == "pairwise" ? "{integration: implicit}" : "{integration: explicit}";
}

/// The scene at sigma / sigma_0 = ratio: the same flow and contact stiffness, a lower critical load.
std::string scene(double ratio, const std::string& strategy) {
  const double c0 = 20.0 * critical_load(1.0) * kLayer;  // F_rep(d_c / 2) = c0 / (2 d_c) = 10 F_CL at ratio 1
  return "units: {tau: 1.0}\n"
         "domain: {cells: [96, 64, 96], boundary: {y: lees_edwards}, shear_rate: " +
         std::to_string(kShearRate) +
         "}\n"
         "run: {steps: 1000000}\n"
         "contacts: {max_substeps: 2000, " +
         contacts_keys(strategy) +
         "}\n"
         "modules:\n"
         "  shape_clumps:\n"
         "    radius: 4\n"
         "    radius_std: 0.2\n"
         "    packing: {volume_fraction: 0.56, gap: 0.01, seed: 1}\n"
         "  coupling_stokes_drag: {}\n"
         "  lubrication: " +
         lubrication_keys(strategy) +
         "\n"
         "  repulsion: {c0: " +
         std::to_string(c0) +
         "}\n"
         "  critical_load: {force: " +
         std::to_string(critical_load(ratio)) +
         "}\n"
         "  friction_luding: {mu: 0.5, stiffness: " +
         std::to_string(10.0 * critical_load(1.0) / kLayer) + "}\n";
}

struct Cost {
  double pair_seconds = 0.0, neighbour_seconds = 0.0;
  long pair_calls = 0, neighbour_calls = 0;
};

Cost costs(const Run& run) {
  Cost c;
  for (const auto& t : run.scheduler().timings()) {
    if (t.module != "contacts") continue;
    if (t.phase == Phase::pair_forces) c.pair_seconds = t.seconds, c.pair_calls = t.calls;
    if (t.phase == Phase::neighbours) c.neighbour_seconds = t.seconds, c.neighbour_calls = t.calls;
  }
  return c;
}

/// Two spheres (a = 4, fixed and free) pressed together at `push` F_CL
/// through lubrication into the repulsion layer, Stokes drag for damping:
/// the scene of the stability tests (tests/physics/test_contacts.cpp,
/// test_implicit_contacts.cpp). The layer's overlap regularisation sits at
/// 1e-4 d_c, where the layer gives up to 2.5e5 F_CL (at the default 0.01 d_c
/// at most 2450 F_CL, below the table's last row).
std::string pressed_pair(double push, const std::string& strategy, bool adaptive) {
  const double critical_load = 1e-2;
  return "units: {tau: 1.0}\n"
         "domain: {cells: [48, 24, 24]}\n"
         "run: {steps: 1000000}\n"
         "contacts: {adaptive: " +
         std::string(adaptive ? "true" : "false") + ", " + contacts_keys(strategy) +
         ", max_substeps: 100000}\n"
         "modules:\n"
         "  shape_clumps:\n"
         "    placement: list\n"
         "    radius: 4\n"
         "    density: 2\n"
         "    body_force: [" +
         std::to_string(-push * critical_load) +
         ", 0, 0]\n"
         "    bodies: [{position: [20, 12, 12], prescribed: true}, {position: [28.05, 12, 12]}]\n"
         "  coupling_stokes_drag: {}\n"
         "  repulsion: {c0: 1.0e-3, smallest_gap_relative: 1.0e-4}\n"
         "  lubrication: " +
         lubrication_keys(strategy) +
         "\n"
         "  critical_load: {force: " +
         std::to_string(critical_load) + "}\n  friction_luding: {mu: 0.5, stiffness: 0.01}\n";
}

/// Where each strategy fails: the pressed pair at rising loads.
void stability_table() {
  std::printf("\nstability: a pair pressed at F / F_CL through lubrication into the layer (1500 steps)\n");
  std::printf("%-10s %-10s %-10s %14s %12s %12s\n", "F/F_CL", "strategy", "sub-steps", "outcome", "final gap",
              "most n_sub");
  for (double push : {1.0, 10.0, 100.0, 1000.0, 10000.0})
    for (const char* strategy : {"explicit", "pairwise", "implicit", "newton"})
      for (bool adaptive : {true, false}) {
        Run run(Scenario::from_text(pressed_pair(push, strategy, adaptive), "bench-stability"));
        std::string outcome = "holds";
        int most = 0;
        try {
          for (int s = 0; s < 1500; ++s) {
            run.step();
            most = std::max(most, run.simulation().clock().substeps);
          }
        } catch (const std::exception&) {
          outcome = "overlap";
        }
        const auto& b = run.simulation().bodies();
        std::printf("%-10.0f %-10s %-10s %14s %12.3e %12d\n", push, strategy, adaptive ? "adaptive" : "one",
                    outcome.c_str(), (b.position[1] - b.position[0]).norm() - 8.0, most);
      }
}

}  // namespace

int bench_contacts(const ContactsBenchOptions& o) {
  std::printf(
      "oobleck bench contacts: 96 x 64 x 96 box, a = 4 +- 0.2, phi = 0.56, Lees-Edwards shear %.0e /dt, Stokes drag;\n"
      "lubrication + repulsion (d_c = %.3f) + critical load + Luding friction; %d steps after %d of warm-up\n",
      kShearRate, kLayer, o.steps, 2 * o.steps);
  std::printf("%s; core-to-core hand-off %.0f ns one way\n", machine_line().c_str(), handoff_nanoseconds());
  if (o.stability_only) {
    stability_table();
    return 0;
  }
  std::printf("%-10s %-10s %8s %10s %12s %12s %8s %8s %9s %14s %14s %12s %12s %10s\n", "sigma/s0", "strategy",
              "bodies", "pairs", "frictional", "substeps", "retaken", "solves", "CG iter.", "pairs/s", "body-subst/s",
              "ms/substep", "ms/step", "overlaps");
  for (double ratio : {1.0, 10.0, 100.0})
    for (const char* strategy : {"implicit", "newton", "pairwise", "explicit"}) {
      Run run(Scenario::from_text(scene(ratio, strategy), "bench-contacts"));
      for (int s = 0; s < 2 * o.steps; ++s) run.step();
      const Cost before = costs(run);
      const long substeps_before = before.pair_calls;
      const auto& stats = run.simulation().contact_store().stats;
      const long solves_before = stats.interval_solves, iterations_before = stats.interval_iterations,
                 rejected_before = stats.interval_rejected;
      for (int s = 0; s < o.steps; ++s) run.step();
      const Cost after = costs(run);
      const double iterations = stats.interval_solves > solves_before
                                    ? static_cast<double>(stats.interval_iterations - iterations_before) /
                                          static_cast<double>(stats.interval_solves - solves_before)
                                    : 0.0;
      const double rejected = static_cast<double>(stats.interval_rejected - rejected_before) / o.steps;
      const long substeps = after.pair_calls - substeps_before;
      const double solves =
          static_cast<double>(stats.interval_solves - solves_before) / static_cast<double>(substeps);
      const double seconds =
          (after.pair_seconds - before.pair_seconds) + (after.neighbour_seconds - before.neighbour_seconds);
      const auto& store = run.simulation().contact_store();
      const double pairs = static_cast<double>(store.size());
      const long frictional = std::count(store.frictional.begin(), store.frictional.end(), std::uint8_t{1});
      const double bodies = static_cast<double>(run.simulation().bodies().size());
      std::printf("%-10.0f %-10s %8.0f %10.0f %12ld %12.1f %8.1f %8.2f %9.1f %14.3e %14.3e %12.3f %12.3f %10ld\n",
                  ratio, strategy, bodies, pairs, frictional, static_cast<double>(substeps) / o.steps, rejected, solves,
                  iterations,
                  pairs * static_cast<double>(substeps) / seconds, bodies * static_cast<double>(substeps) / seconds,
                  1e3 * seconds / static_cast<double>(substeps), 1e3 * seconds / o.steps, store.stats.overlaps);
    }
  std::printf(
      "pairs: listed pairs (gap < lubrication cutoff + skin); pairs/s and body-subst/s count each listed pair or\n"
      "body once per sub-step through the whole pipeline, the neighbour-list upkeep included; solves: network\n"
      "solves per sub-step (friction's rounds, sub-steps taken again, Newton's corrections); ms/step is the\n"
      "contact time per fluid step, the figure the strategies compete on. Strategies: explicit (every law on the\n"
      "sub-step's start), pairwise (explicit, lubrication by backward Euler per pair), implicit (one linearly\n"
      "implicit step over the contact network, contacts.integration: implicit), newton (implicit with Newton\n"
      "corrections of the gaps, contacts.newton_iterations: 30).\n");
  stability_table();
  return 0;
}

}  // namespace oobleck::bench
