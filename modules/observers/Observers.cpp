#include "modules/observers/Observers.hpp"

#include <cmath>
#include <numbers>
#include <numeric>

#include "framework/contacts/Coordination.hpp"
#include "framework/core/ConfigNode.hpp"
#include "framework/core/Error.hpp"
#include "framework/core/Memory.hpp"
#include "framework/core/Registry.hpp"
#include "framework/core/StateArchive.hpp"
#include "framework/fluid/Fields.hpp"
#include "framework/sim/Simulation.hpp"
#include "modules/observers/SuspensionStress.hpp"

namespace oobleck {

OOBLECK_REGISTER_MODULE("observers", Observers);

const Schema& Observers::schema() {
  static const Schema s = [] {
    Schema s("Records the run's observables into /timeseries every `every` fluid steps (and at t = 0).");
    s.integer("every", "fluid steps between observations").fallback("10").at_least(1);
    s.real("discard_strain", dim::none,
           "start-up strain left out of the steady-state averages in summary.json (sheared scenes)")
        .fallback("1")
        .at_least(0);
    s.real("discard_fraction", dim::none,
           "share of the run left out of the steady-state averages (scenes without shear)")
        .fallback("0.5")
        .at_least(0)
        .below(1);
    s.boolean("drag_coefficient",
              "record K = F / (6 pi eta a U) of the one body against the mean flow, and put it in summary.json "
              "(validation of drag in periodic arrays)")
        .fallback("false");
    s.boolean("pair_resistance",
              "record the gap and the normal force over Stokes drag of two bodies driven against each other, and put "
              "them in summary.json (validation of lubrication)")
        .fallback("false");
    return s;
  }();
  return s;
}

namespace {
constexpr Phase kPhases[] = {Phase::observe};
constexpr Dimension kMomentum{1, 1, -1};
}  // namespace

std::span<const Phase> Observers::phases() const { return kPhases; }

void Observers::configure(const ConfigNode& own, Simulation& sim) {
  every_ = own.integer("every");
  const Clock& clock = sim.clock();
  const double rate = std::abs(sim.domain().shear_rate());
  const long start =
      sim.domain().sheared()
          ? static_cast<long>(std::ceil(own.real("discard_strain") / rate))
          : static_cast<long>(std::ceil(own.real("discard_fraction") * static_cast<double>(clock.total_steps)));
  sim.timeseries().set_steady_start(start);
  if (sim.domain().sheared() && !sim.bodies().empty()) {  // the simulated ones (Units.hpp: Stokes rescaling)
    const bodies::Bodies& b = sim.bodies();
    const double a = b.mean_equivalent_radius(), nu = sim.units().viscosity_lattice();  // rho_f = 1
    const double density =
        std::accumulate(b.mass.begin(), b.mass.end(), 0.0) / std::accumulate(b.volume.begin(), b.volume.end(), 0.0);
    if (sim.has_lattice())
      sim.units().report("Re_p", rate * a * a / nu, 0.1, "particle Reynolds number rho_f shear_rate a^2 / eta_f");
    sim.units().report("St", density * rate * a * a / nu, 0.1, "Stokes number rho_p shear_rate a^2 / eta_f");
  }
  fluid_ = sim.has_lattice();
  bodies_ = !sim.bodies().empty();
  if (!fluid_ && !bodies_) own.fail("", "has nothing to observe: the scenario has neither a fluid nor bodies.");
  Timeseries& ts = sim.timeseries();
  const char* axes[] = {"x", "y", "z"};
  if (fluid_) {
    mass_ = ts.declare("mass", dim::mass, "total fluid mass");
    kinetic_energy_ = ts.declare("kinetic_energy", dim::energy, "fluid kinetic energy, sum of rho u^2/2");
    for (int a = 0; a < 3; ++a)
      momentum_[a] = ts.declare(std::string("momentum_") + axes[a], kMomentum,
                                std::string("total fluid momentum along ") + axes[a]);
    shear_stress_ = ts.declare("fluid_shear_stress", dim::stress, "volume mean of the fluid viscous stress sigma'_xy");
  }
  if (bodies_) {
    bodies_energy_ = ts.declare("bodies_kinetic_energy", dim::energy, "kinetic energy of the bodies");
    volume_fraction_ = ts.declare("volume_fraction", dim::none, "solid volume of the bodies over the box volume",
                                  Timeseries::Values::finite, "phi");
    for (int a = 0; a < 3; ++a)
      bodies_momentum_[a] = ts.declare(std::string("bodies_momentum_") + axes[a], kMomentum,
                                       std::string("total momentum of the bodies along ") + axes[a]);
  }
  drag_ = own.boolean("drag_coefficient");
  if (drag_ && !fluid_) own.fail("drag_coefficient", "needs a lattice fluid (fluid_lbm).");
  if (drag_) {
    if (sim.bodies().size() != 1)
      own.fail("drag_coefficient",
               "needs exactly one body (the scenario has " + std::to_string(sim.bodies().size()) + ").");
    drag_coefficient_ =
        ts.declare("drag_coefficient_K", dim::none, "hydrodynamic drag over Stokes drag at the mean flow");
    sim.set_result("validation.volume_fraction", sim.bodies().volume[0] / sim.domain().volume());
    sim.set_result("validation.radius_lattice", sim.bodies().equivalent_radius(0));
  }
  // The stress: always its total; each particle part only where a module makes it.
  stress_xy_ = ts.declare("stress_xy", dim::stress, "sigma_xy of the suspension: fluid, hydrodynamic and pair parts",
                          Timeseries::Values::finite, "sigma_shear");
  normal_difference_[0] = ts.declare("normal_stress_difference_1", dim::stress, "N1 = sigma_xx - sigma_yy",
                                     Timeseries::Values::finite, "N1");
  normal_difference_[1] = ts.declare("normal_stress_difference_2", dim::stress, "N2 = sigma_yy - sigma_zz",
                                     Timeseries::Values::finite, "N2");
  const contacts::PairSlots& slots = sim.pair_slots();
  const bool made[] = {fluid_ && bodies_, static_cast<bool>(slots.lubrication), static_cast<bool>(slots.normal),
                       static_cast<bool>(slots.tangential)};
  const char* parts[] = {"hydrodynamic", "lubrication", "repulsion", "friction"};
  for (int k = 0; k < 4; ++k)
    if (made[k])
      stress_part_[k] =
          ts.declare(std::string("stress_xy_") + parts[k], dim::stress,
                     std::string("sigma_xy, ") + parts[k] + " part (modules/observers/SuspensionStress.hpp)");
  if (bodies_)
    pressure_ = ts.declare("pressure", dim::stress, "particle pressure P = -tr(sigma_particle) / 3",
                           Timeseries::Values::finite, "P");
  if (sim.domain().sheared()) {
    relative_viscosity_ = ts.declare("relative_viscosity", dim::none, "eta_r = sigma_xy / (eta_f shear_rate)",
                                     Timeseries::Values::finite, "eta_r");
    if (bodies_) {
      mu_ = ts.declare("macroscopic_friction", dim::none, "mu = sigma_shear / P (NaN at P = 0)",
                       Timeseries::Values::may_be_undefined, "mu");
      viscous_number_ = ts.declare("viscous_number", dim::none, "Iv = eta_f |shear_rate| / P (NaN at P = 0)",
                                   Timeseries::Values::may_be_undefined, "Iv");
    }
  }
  contacts_ = sim.pair_slots().any();
  if (contacts_) {
    substeps_mean_ =
        ts.declare("substeps_mean", dim::none, "sub-steps per fluid step, mean since the last observation");
    substeps_max_ = ts.declare("substeps_max", dim::none, "sub-steps per fluid step, most since the last observation");
    solver_iterations_ = ts.declare("solver_iterations", dim::none,
                                    "implicit contacts: conjugate-gradient iterations per sub-step, mean since the "
                                    "last observation (0 with explicit contacts)");
    overlaps_ = ts.declare("overlaps", dim::none, "pair evaluations at a gap <= 0 so far");
    contact_count_ = ts.declare("contacts", dim::none, "pairs the normal law pushes (gap < d_c)");
    frictional_count_ = ts.declare("frictional_contacts", dim::none, "pairs the friction gate holds frictional");
    frictional_fraction_ =
        ts.declare("frictional_fraction", dim::none, "f = frictional contacts / contacts (NaN without contacts)",
                   Timeseries::Values::may_be_undefined, "frictional_fraction");
    coordination_frictional_ =
        ts.declare("coordination_number_frictional", dim::none, "Z_f = 2 frictional contacts / bodies");
    coordination_ =
        ts.declare("coordination_number", dim::none, "Z = 2 contacts / bodies", Timeseries::Values::finite, "Z");
    backbone_ =
        ts.declare("coordination_number_backbone", dim::none,
                   "Z without rattlers (bodies with fewer than 4 contacts, 2 if frictional), peeled repeatedly",
                   Timeseries::Values::finite, "Z_backbone");
    rattler_count_ = sim.pair_slots().gate ? 2 : 4;
  }
  pair_resistance_ = own.boolean("pair_resistance");
  const std::size_t rows = static_cast<std::size_t>(sim.clock().total_steps / every_ + 2);
  if (pair_resistance_) {
    if (sim.bodies().size() != 2)
      own.fail("pair_resistance",
               "needs exactly two bodies (the scenario has " + std::to_string(sim.bodies().size()) + ").");
    pair_gap_ = ts.declare("pair_gap_over_radius", dim::none, "surface gap over the equivalent radius of body 0");
    pair_force_ = ts.declare("pair_force_over_stokes", dim::none,
                             "normal force on body 0 (fluid and pair loads) over 6 pi eta a U");
    pair_gaps_.reserve(rows);
    pair_forces_.reserve(rows);
  }
  refuse_beyond_memory(
      // the step column, and a few for the per-phase timings declared after the modules
      static_cast<double>(rows) * sizeof(double) * static_cast<double>(ts.columns().size() + 3),
      "the time series of " + std::to_string(rows) + " rows (modules.observers.every = " + std::to_string(every_) + ")",
      "raise modules.observers.every.");
  ts.reserve(rows);
}

void Observers::observe_stress(Simulation& sim, long step, const Eigen::Matrix3d& fluid_sum) {
  Timeseries& ts = sim.timeseries();
  const SuspensionStress s = suspension_stress(sim, fluid_sum);
  const Eigen::Matrix3d total = s.total();
  const Eigen::Matrix3d* parts[] = {&s.hydrodynamic, &s.lubrication, &s.repulsion, &s.friction};
  ts.record(stress_xy_, step, total(0, 1));
  for (int k = 0; k < 4; ++k)
    if (stress_part_[k] >= 0) ts.record(stress_part_[k], step, (*parts[k])(0, 1));
  ts.record(normal_difference_[0], step, total(0, 0) - total(1, 1));
  ts.record(normal_difference_[1], step, total(1, 1) - total(2, 2));
  const double P = s.pressure(), rate = sim.domain().shear_rate(), eta = sim.units().viscosity_lattice();
  if (pressure_ >= 0) ts.record(pressure_, step, P);
  if (relative_viscosity_ >= 0) ts.record(relative_viscosity_, step, total(0, 1) / (eta * rate));
  if (mu_ >= 0) {
    ts.record(mu_, step, P != 0.0 ? (rate > 0 ? total(0, 1) : -total(0, 1)) / P : NAN);
    ts.record(viscous_number_, step, P != 0.0 ? eta * std::abs(rate) / P : NAN);
  }
}

void Observers::observe_contacts(Simulation& sim, long step) {
  Timeseries& ts = sim.timeseries();
  contacts::ContactStats& stats = sim.contact_store().stats;
  const double steps = static_cast<double>(stats.interval_steps);
  ts.record(substeps_mean_, step,
            steps > 0 ? static_cast<double>(stats.interval_substeps) / steps : sim.clock().planned_substeps);
  ts.record(substeps_max_, step, steps > 0 ? stats.interval_max_substeps : sim.clock().planned_substeps);
  ts.record(solver_iterations_, step,
            stats.interval_solves > 0
                ? static_cast<double>(stats.interval_iterations) / static_cast<double>(stats.interval_solves)
                : 0.0);
  ts.record(overlaps_, step, static_cast<double>(stats.overlaps));
  const contacts::Coordination z = contacts::coordination(sim.contact_store(), sim.bodies(), rattler_count_, counts_);
  ts.record(contact_count_, step, static_cast<double>(z.contacts));
  ts.record(frictional_count_, step, static_cast<double>(z.frictional));
  ts.record(frictional_fraction_, step,
            z.contacts > 0 ? static_cast<double>(z.frictional) / static_cast<double>(z.contacts) : NAN);
  ts.record(coordination_frictional_, step,
            2.0 * static_cast<double>(z.frictional) / static_cast<double>(sim.bodies().size()));
  ts.record(coordination_, step, z.all);
  ts.record(backbone_, step, z.backbone);
  stats.interval_steps = stats.interval_substeps = 0;
  stats.interval_max_substeps = 0;
  stats.interval_solves = stats.interval_iterations = 0;
  stats.interval_rejected = 0;
}

void Observers::observe_pair_resistance(Simulation& sim, long step) {
  const bodies::Bodies& b = sim.bodies();
  const Eigen::Vector3d r = sim.domain().separation(b.position[0], b.position[1], sim.clock().time());
  const Eigen::Vector3d e = r.normalized();
  const double a = b.equivalent_radius(0), U = b.velocity[0].norm();
  Eigen::Vector3d force = b.force_fluid[0];
  const contacts::ContactStore& store = sim.contact_store();
  for (std::size_t p = 0; p < store.size(); ++p) force += store.load[p].force;  // body 0 holds sphere i of each pair
  double gap = r.norm();
  for (int s = 0; s < 2; ++s) gap -= b.radius[static_cast<std::size_t>(b.first_sphere[static_cast<std::size_t>(s)])];
  const double eta = sim.units().viscosity_lattice();
  const double ratio = U > 0 ? -force.dot(e) / (6.0 * std::numbers::pi * eta * a * U) : 0.0;
  sim.timeseries().record(pair_gap_, step, gap / a);
  sim.timeseries().record(pair_force_, step, ratio);
  pair_gaps_.push_back(gap / a);
  pair_forces_.push_back(ratio);
  if (step == sim.clock().total_steps) {
    sim.set_result("validation.gap_over_radius", pair_gaps_);
    sim.set_result("validation.force_over_stokes", pair_forces_);
  }
}

void Observers::run(Phase, Simulation& sim) {
  const long step = sim.clock().step;
  if (step % every_ != 0 && step != sim.clock().total_steps) return;
  Timeseries& ts = sim.timeseries();
  fluid::FluidTotals t;
  if (fluid_) {
    t = fluid::fluid_totals(sim.lattice());
    if (!std::isfinite(t.mass) || !std::isfinite(t.kinetic_energy))
      throw RunError("step " + std::to_string(step) + ": the fluid state is no longer finite (mass " +
                     std::to_string(t.mass) +
                     "); the lattice Boltzmann scheme went unstable. Lower the Mach number (speeds below 0.1 c_s) "
                     "or raise units.tau.");
    ts.record(mass_, step, t.mass);
    ts.record(kinetic_energy_, step, t.kinetic_energy);
    for (int a = 0; a < 3; ++a) ts.record(momentum_[a], step, t.momentum[a]);
    ts.record(shear_stress_, step, t.viscous_stress(0, 1) / static_cast<double>(sim.lattice().interior_cells()));
  }
  if (bodies_) {
    const bodies::Bodies& b = sim.bodies();
    const double energy = b.kinetic_energy();
    if (!std::isfinite(energy))
      throw RunError("step " + std::to_string(step) + ": a body's motion is no longer finite.");
    ts.record(bodies_energy_, step, energy);
    double solid = 0.0;
    for (double v : b.volume) solid += v;
    ts.record(volume_fraction_, step, solid / sim.domain().volume());
    const Eigen::Vector3d p = b.momentum();
    for (int a = 0; a < 3; ++a) ts.record(bodies_momentum_[a], step, p[a]);
  }
  if (drag_) {
    const Eigen::Vector3d U = t.momentum / t.mass;  // mean velocity over all cells, solid ones included
    const double eta = sim.units().viscosity_lattice() * t.mass / static_cast<double>(sim.lattice().interior_cells());
    const bodies::Bodies& b = sim.bodies();
    // The drag of Zick & Homsy is the whole force the fluid exerts on the sphere, including the
    // mean pressure gradient's share, which a body force on the fluid alone leaves out: + F V_s.
    const Eigen::Vector3d drag = b.force_fluid[0] + sim.lattice().model().body_force * b.volume[0];
    const double K = U.norm() > 0
                         ? drag.dot(U.normalized()) / (6.0 * std::numbers::pi * eta * b.equivalent_radius(0) * U.norm())
                         : 0.0;
    ts.record(drag_coefficient_, step, K);
    sim.set_result("validation.drag_coefficient_K", K);
  }
  observe_stress(sim, step, fluid_ ? t.viscous_stress : Eigen::Matrix3d::Zero());
  if (contacts_) observe_contacts(sim, step);
  if (pair_resistance_) observe_pair_resistance(sim, step);
}

void Observers::archive(StateArchive& a) {
  a.vector("pair_gaps", pair_gaps_);
  a.vector("pair_forces", pair_forces_);
}

std::string Observers::describe(Phase) const {
  return std::string(fluid_ ? "fluid mass, energy, momentum, shear stress" : "") +
         (bodies_ ? std::string(fluid_ ? "; " : "") + "bodies' energy and momentum" : "") +
         (drag_ ? "; drag coefficient K" : "") + (contacts_ ? "; sub-steps, overlaps, contacts" : "") +
         (pair_resistance_ ? "; pair gap and force" : "") + " every " + std::to_string(every_) + " steps";
}

}  // namespace oobleck
