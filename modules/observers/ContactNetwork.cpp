// The pair pipeline, when a module fills a pair-law slot:
//   substeps_mean, substeps_max sub-steps per fluid step since the last observation
//   solver_iterations           CG iterations per network solve of the implicit contacts
//   solves_per_substep          network solves per sub-step (friction's release rounds, retaken sub-steps)
//   overlaps                    pair evaluations at a gap <= 0 so far
//   contacts                    pairs the normal law pushes (gap < d_c)
//   frictional_contacts         pairs the friction gate holds frictional
//   frictional_fraction (f)     frictional_contacts / contacts
//   frictional_particle_fraction (f_p)  bodies with a frictional contact / bodies (the paper's f)
//   coordination_number_frictional  Z_f = 2 frictional_contacts / bodies
//   coordination_number (Z)     2 contacts / bodies (contacts: pairs the normal law pushes)
//   coordination_number_backbone (Z_backbone)  Z without rattlers (framework/contacts/Coordination.hpp)
// Each observation restarts the pipeline's per-row counters (contacts.statistics).
#include <cmath>

#include "framework/contacts/Coordination.hpp"
#include "framework/sim/Simulation.hpp"
#include "modules/observers/Observer.hpp"

namespace oobleck {
namespace {

class ContactNetwork final : public Observer {
 public:
  bool wanted(const ConfigNode&, const Simulation& sim) const override { return sim.pair_slots().any(); }
  void configure(const ConfigNode&, Simulation& sim, std::size_t) override {
    Timeseries& ts = sim.timeseries();
    substeps_mean_ =
        ts.declare("substeps_mean", dim::none, "sub-steps per fluid step, mean since the last observation");
    substeps_max_ = ts.declare("substeps_max", dim::none, "sub-steps per fluid step, most since the last observation");
    solver_iterations_ = ts.declare("solver_iterations", dim::none,
                                    "implicit contacts: conjugate-gradient iterations per network solve, mean since "
                                    "the last observation (0 with explicit contacts)");
    solves_ = ts.declare("solves_per_substep", dim::none,
                         "implicit contacts: network solves per sub-step, mean since the last observation (above 1 "
                         "where sliding pairs were released and the network solved again, or a sub-step was taken "
                         "again shorter; 0 with explicit contacts)");
    overlaps_ = ts.declare("overlaps", dim::none, "pair evaluations at a gap <= 0 so far");
    contact_count_ = ts.declare("contacts", dim::none, "pairs the normal law pushes (gap < d_c)");
    frictional_count_ = ts.declare("frictional_contacts", dim::none, "pairs the friction gate holds frictional");
    frictional_fraction_ =
        ts.declare("frictional_fraction", dim::none, "f = frictional contacts / contacts (NaN without contacts)",
                   Timeseries::Values::may_be_undefined, "frictional_fraction");
    frictional_particles_ = ts.declare(
        "frictional_particle_fraction", dim::none,
        "f_p = bodies with at least one frictional contact / bodies: the paper's f (Sivadasan et al., eq. 4)",
        Timeseries::Values::finite, "frictional_particle_fraction");
    coordination_frictional_ =
        ts.declare("coordination_number_frictional", dim::none, "Z_f = 2 frictional contacts / bodies");
    coordination_ =
        ts.declare("coordination_number", dim::none, "Z = 2 contacts / bodies", Timeseries::Values::finite, "Z");
    backbone_ =
        ts.declare("coordination_number_backbone", dim::none,
                   "Z without rattlers (bodies with fewer than 4 contacts, 2 if frictional), peeled repeatedly",
                   Timeseries::Values::finite, "Z_backbone");
    rattler_count_ = sim.pair_slots().gate ? 2 : 4;
    for (const int c : {coordination_, backbone_, coordination_frictional_}) ts.set_panel(c, "coordination number");
    for (const int c : {frictional_fraction_, frictional_particles_}) ts.set_panel(c, "frictional fraction $f$");
    for (const int c : {substeps_mean_, substeps_max_}) ts.set_panel(c, "sub-steps per fluid step");
  }
  void observe(Simulation& sim, const Observation& now) override {
    Timeseries& ts = sim.timeseries();
    const long step = now.step;
    contacts::ContactStats& stats = sim.contact_store().stats;
    const double steps = static_cast<double>(stats.interval_steps);
    ts.record(substeps_mean_, step,
              steps > 0 ? static_cast<double>(stats.interval_substeps) / steps : sim.clock().planned_substeps);
    ts.record(substeps_max_, step, steps > 0 ? stats.interval_max_substeps : sim.clock().planned_substeps);
    ts.record(solver_iterations_, step,
              stats.interval_solves > 0
                  ? static_cast<double>(stats.interval_iterations) / static_cast<double>(stats.interval_solves)
                  : 0.0);
    ts.record(solves_, step,
              stats.interval_substeps > 0
                  ? static_cast<double>(stats.interval_solves) / static_cast<double>(stats.interval_substeps)
                  : 0.0);
    ts.record(overlaps_, step, static_cast<double>(stats.overlaps));
    const contacts::Coordination z = contacts::coordination(sim.contact_store(), sim.bodies(), rattler_count_, counts_);
    ts.record(contact_count_, step, static_cast<double>(z.contacts));
    ts.record(frictional_count_, step, static_cast<double>(z.frictional));
    ts.record(frictional_fraction_, step,
              z.contacts > 0 ? static_cast<double>(z.frictional) / static_cast<double>(z.contacts) : NAN);
    ts.record(frictional_particles_, step,
              static_cast<double>(z.frictional_bodies) / static_cast<double>(sim.bodies().size()));
    ts.record(coordination_frictional_, step,
              2.0 * static_cast<double>(z.frictional) / static_cast<double>(sim.bodies().size()));
    ts.record(coordination_, step, z.all);
    ts.record(backbone_, step, z.backbone);
    stats.interval_steps = stats.interval_substeps = 0;
    stats.interval_max_substeps = 0;
    stats.interval_solves = stats.interval_iterations = 0;
    stats.interval_rejected = 0;
  }
  std::string describe() const override { return "sub-steps, overlaps, contacts"; }

 private:
  int substeps_mean_ = -1, substeps_max_ = -1, solver_iterations_ = -1, solves_ = -1, overlaps_ = -1, contact_count_ = -1,
      frictional_count_ = -1, frictional_fraction_ = -1, frictional_particles_ = -1, coordination_ = -1, coordination_frictional_ = -1,
      backbone_ = -1;
  int rattler_count_ = 4;
  std::vector<int> counts_;
};

}  // namespace

std::unique_ptr<Observer> contact_network() { return std::make_unique<ContactNetwork>(); }

}  // namespace oobleck
