#include "framework/sim/PairPipeline.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <utility>

#include "framework/core/ConfigNode.hpp"
#include "framework/core/Error.hpp"
#include "framework/core/Schema.hpp"
#include "framework/core/StateArchive.hpp"
#include "framework/core/Threads.hpp"
#include "framework/sim/Simulation.hpp"

namespace oobleck::contacts {

const Schema& PairPipeline::schema() {
  static const Schema s = [] {
    Schema s(
        "The pair pipeline (lubrication, repulsion, friction gate, tangential law) and the sub-step loop; used when "
        "a module fills a pair-law slot.");
    s.real("skin", dim::length, "Verlet skin of the neighbour list (default 0.5 lattice spacings)").above(0);
    s.boolean("adaptive", "choose the sub-step count each fluid step from the pairs' gaps and stiffness")
        .fallback("true");
    s.integer("substeps", "sub-steps per fluid step without adaptive; the least number with it")
        .fallback("1")
        .at_least(1);
    s.integer("max_substeps", "most sub-steps in one fluid step").fallback("1000").at_least(1);
    s.real("gap_fraction", dim::none, "largest fraction of its gap a pair may close in one sub-step")
        .fallback("0.1")
        .above(0)
        .at_most(1);
    s.real("stiffness_fraction", dim::none, "sub-step over the stiffest pair's stable interval (laws' time scales)")
        .fallback("0.2")
        .above(0)
        .at_most(2);
    s.choice("integration", {"explicit", "implicit"},
             "explicit: each law on the sub-step's starting state, the sub-steps short enough for the stiffest "
             "law; implicit: one linearly implicit Euler step over the contact network for lubrication, the "
             "normal law and (implicit_friction) a sticking friction spring, the sub-steps set by the gaps")
        .fallback("explicit");
    s.choice("implicit_friction", {"auto", "true", "false"},
             "implicit: true puts a sticking pair's friction spring in the solve where the tangential law gives "
             "its response; false advances friction at the sub-step's start, its stable interval bounding the "
             "sub-step; auto puts it in the solve where that bound would ask for more than 4 sub-steps per fluid "
             "step, where the medium, coupled once per fluid step, no longer resolves the explicit spring's "
             "oscillation")
        .fallback("auto");
    s.real("tolerance", dim::none,
           "implicit: relative residual at which the conjugate-gradient solve of the network stops")
        .fallback("1e-6")
        .above(0)
        .below(1);
    s.integer("max_iterations", "implicit: most conjugate-gradient iterations per sub-step; a solve that needs "
                                "more fails the run")
        .fallback("500")
        .at_least(1);
    s.integer("newton_iterations",
              "implicit: most Newton corrections of a sub-step's solve, each linearising the normal law and the "
              "squeeze resistance about the gaps the last solve reached (each kept above a tenth of the last "
              "linearisation gap), so that the step tends to backward Euler in the gaps; 0: the linearly implicit "
              "step alone")
        .fallback("0")
        .at_least(0);
    s.real("newton_tolerance", dim::none,
           "implicit: the Newton corrections stop once no pair's reached gap differs from its linearisation gap "
           "by more than this fraction of it")
        .fallback("1e-3")
        .above(0)
        .below(1);
    s.boolean("warm_start",
              "implicit: start each solve from the last one's velocity changes scaled by the sub-step lengths' "
              "ratio (false: from zero)")
        .fallback("true");
    s.real("friction_fraction", dim::none,
           "implicit_friction: sub-step at most this fraction of a frictional pair's spring interval (the "
           "tangential law's stable interval, sqrt(m_red / k_t) for Luding's), for accuracy: at longer sub-steps "
           "backward Euler damps the contact network's elastic response and the frictional fraction falls")
        .fallback("0.6")
        .above(0)
        .at_most(10);
    s.choice("overlap", {"fail", "count"},
             "at a gap <= 0: fail the run naming the pair and step, or count the event and go on")
        .fallback("fail");
    return s;
  }();
  return s;
}

namespace {
constexpr Phase kPhases[] = {Phase::neighbours, Phase::pair_forces};
constexpr double kInfinity = std::numeric_limits<double>::infinity();

/// Velocity of sphere si's centre relative to sj's image, the bodies moving
/// at `velocities` and turning at `angular_velocities`.
Eigen::Vector3d relative_velocity(const bodies::Bodies& b, std::size_t si, std::size_t sj,
                                  const Eigen::Vector3d& image_velocity, const Eigen::Vector3d* velocities,
                                  const Eigen::Vector3d* angular_velocities) {
  const auto bi = static_cast<std::size_t>(b.body[si]), bj = static_cast<std::size_t>(b.body[sj]);
  return velocities[bi] + angular_velocities[bi].cross(b.sphere_position[si] - b.position[bi]) - velocities[bj] -
         angular_velocities[bj].cross(b.sphere_position[sj] - b.position[bj]) - image_velocity;
}

}  // namespace

std::span<const Phase> PairPipeline::phases() const { return kPhases; }

void PairPipeline::archive(StateArchive& archive) {
  list_->archive(archive, moving_height_);
  // the implicit plan's accelerations use the last sub-step's contact loads,
  // the solve's warm start the last solution
  if (implicit_) {
    archive.vector("last_contact_force", force_);
    network_.archive(archive);
    archive.value("last_solve_dt", last_solve_dt_);
  }
}

double PairPipeline::explicit_friction_substeps(const bodies::Bodies& b) const {
  // the lightest pair: two of the lightest free bodies, m_red = m_min / 2
  // (a free body against a prescribed one has m_red = m_free)
  double lightest = kInfinity;
  for (std::size_t k = 0; k < b.size(); ++k)
    if (!b.prescribed[k]) lightest = std::min(lightest, b.mass[k]);
  PairState pair;
  pair.reduced_mass = lightest / 2.0;
  return 1.0 / (stiffness_fraction_ * tangential_->stable_interval(pair));
}

bool PairPipeline::friction_in_solve(const std::string& choice, const bodies::Bodies& b) {
  if (choice != "auto") return choice == "true";
  explicit_friction_substeps_ = explicit_friction_substeps(b);
  return explicit_friction_substeps_ > kAutoFrictionSubsteps;
}

void PairPipeline::configure(const ConfigNode& own, Simulation& sim) {
  const PairSlots& slots = sim.pair_slots();
  if (slots.tangential && !slots.gate)
    throw InputError("modules." + slots.tangential.owner() +
                     ": a friction law needs a friction gate to say which pairs are frictional; add critical_load or "
                     "coulomb.");
  if (slots.gate && !slots.normal)
    throw InputError("modules." + slots.gate.owner() +
                     ": the friction gate works on the normal contact force, but no module gives one; add repulsion.");
  if (sim.bodies().empty()) throw InputError("modules: pair laws are set, but the scenario has no bodies.");
  implicit_ = own.text("integration") == "implicit";
  moving_height_ = sim.domain().imposed_pressure().has_value();
  stiffness_fraction_ = own.real("stiffness_fraction");
  tangential_ = slots.tangential.get();
  implicit_friction_ = implicit_ && tangential_ && tangential_->linearized() &&
                       friction_in_solve(own.text("implicit_friction"), sim.bodies());
  // The implicit solve takes the laws that give their response (friction
  // only with implicit_friction); every other law keeps its stable interval
  // as a bound.
  for (const auto& [law, solvable] : {std::pair<const PairLaw*, bool>{slots.lubrication.get(), true},
                                      {slots.normal.get(), true},
                                      {slots.tangential.get(), implicit_friction_}})
    if (law) {
      range_ = std::max(range_, law->range());
      if (!(implicit_ && solvable && law->linearized())) timed_laws_.push_back(law);
    }
  std::ostringstream text;
  if (slots.lubrication) text << "lubrication: " << slots.lubrication->describe() << "; ";
  if (slots.normal) text << "normal: " << slots.normal->describe() << "; ";
  if (slots.gate) text << "gate: " << slots.gate->describe() << "; ";
  if (slots.tangential) text << "tangential: " << slots.tangential->describe() << "; ";
  slots_text_ = text.str();
  if (!slots_text_.empty()) slots_text_.resize(slots_text_.size() - 2);
  adaptive_ = own.boolean("adaptive");
  substeps_ = static_cast<int>(own.integer("substeps"));
  max_substeps_ = static_cast<int>(own.integer("max_substeps"));
  if (substeps_ > max_substeps_)
    own.fail("substeps",
             "= " + std::to_string(substeps_) + " is above max_substeps = " + std::to_string(max_substeps_) + ".");
  gap_fraction_ = own.real("gap_fraction");
  friction_fraction_ = own.real("friction_fraction");
  fail_on_overlap_ = own.text("overlap") == "fail";
  tolerance_ = own.real("tolerance");
  max_iterations_ = static_cast<int>(own.integer("max_iterations"));
  warm_start_ = own.boolean("warm_start");
  newton_iterations_ = static_cast<int>(own.integer("newton_iterations"));
  newton_tolerance_ = own.real("newton_tolerance");
  const double skin = own.has("skin") ? own.real("skin") : 0.5;
  list_ = std::make_unique<bodies::NeighbourList>(range_, skin);
  batches_.resize(static_cast<std::size_t>(thread_count()));
  sim.clock().planned_substeps = substeps_;
  sim.bodies().update_sphere_positions();
  list_->build(sim.bodies(), sim.domain(), sim.clock().time());
  sim.contact_store().set_history_layout(slots.tangential ? slots.tangential->history_layout() : HistoryLayout{});
  sim.contact_store().rebuild(list_->pairs(), sim.bodies());
}

void PairPipeline::run(Phase phase, Simulation& sim) {
  const double t = sim.clock().substep_time();
  if (phase == Phase::neighbours) {
    if (list_->update(sim.bodies(), sim.domain(), t)) sim.contact_store().rebuild(list_->pairs(), sim.bodies());
    fill_and_plan(sim, t);
    return;
  }
  evaluate(sim);
  if (sim.clock().end_of_substep_time() >= sim.clock().end_of_step_time() - 1e-12) count_substeps(sim);
}

void PairPipeline::fill_and_plan(Simulation& sim, double t) {
  const bodies::Bodies& b = sim.bodies();
  const auto n = static_cast<std::ptrdiff_t>(list_->pairs().size());
  states_.resize(list_->pairs().size());
  image_velocity_.resize(list_->pairs().size());
  predicted_.resize(b.size());
  const auto bodies_count = static_cast<std::ptrdiff_t>(b.size());
  double shortest = kInfinity;
#pragma omp parallel
  {
    // Accelerations by the loads held over the step (fluid, external): a
    // pair starting at rest under them must not close its gap in one go.
    if (adaptive_) {
#pragma omp for schedule(static)
      for (std::ptrdiff_t body = 0; body < bodies_count; ++body) {
        const auto k = static_cast<std::size_t>(body);
        // with implicit contacts, also the contact loads of the last sub-step
        const bool contact = implicit_ && k < force_.size();
        predicted_[k] = b.prescribed[k]
                            ? Eigen::Vector3d::Zero()
                            : Eigen::Vector3d((b.force_fluid[k] + b.force_external[k] +
                                               (contact ? force_[k] : Eigen::Vector3d::Zero())) /
                                              b.mass[k]);
      }
    }
    // Each batch's states, then what its pairs want of the sub-step while they are in cache.
#pragma omp for schedule(static) reduction(min : shortest)
    for (std::ptrdiff_t first = 0; first < n; first += static_cast<std::ptrdiff_t>(kBatch)) {
      const auto f = static_cast<std::size_t>(first);
      const std::span<PairState> states(states_.data() + f, std::min(kBatch, states_.size() - f));
      fill_states(sim, f, states, t);
      if (adaptive_) shortest = std::min(shortest, shortest_wanted(b, sim.contact_store().engaged, f, states));
    }
  }
  if (!adaptive_) return;
  // Split what is left of the fluid step evenly into sub-steps no longer
  // than the shortest wanted, and none shorter than 1 / max_substeps.
  Clock& clock = sim.clock();
  const double remaining = 1.0 - clock.substep_start;
  double dt = shortest < remaining ? remaining / std::ceil(remaining / shortest) : remaining;
  if (dt < 1.0 / max_substeps_) {
    dt = 1.0 / max_substeps_;
    capped_ = true;
  }
  clock.substep_dt = std::min(clock.substep_dt, dt);
}

void PairPipeline::fill_states(const Simulation& sim, std::size_t first, std::span<PairState> states, double t) {
  const bodies::Bodies& b = sim.bodies();
  const auto& pairs = list_->pairs();
  for (std::size_t k = 0; k < states.size(); ++k) {
    const auto [i, j] = pairs[first + k];
    const auto si = static_cast<std::size_t>(i), sj = static_cast<std::size_t>(j);
    const auto bi = static_cast<std::size_t>(b.body[si]), bj = static_cast<std::size_t>(b.body[sj]);
    Eigen::Vector3d& image_velocity = image_velocity_[first + k];
    const Eigen::Vector3d r = sim.domain().separation(b.sphere_position[si], b.sphere_position[sj], t, &image_velocity);
    const double distance = r.norm();
    PairState& p = states[k];
    p.normal = r / distance;
    p.radius_i = b.radius[si];
    p.radius_j = b.radius[sj];
    p.gap = distance - p.radius_i - p.radius_j;
    p.velocity = relative_velocity(b, si, sj, image_velocity, b.velocity.data(), b.angular_velocity.data());
    p.omega_i = b.angular_velocity[bi];
    p.omega_j = b.angular_velocity[bj];
    const double mi = b.prescribed[bi] ? kInfinity : b.mass[bi];
    const double mj = b.prescribed[bj] ? kInfinity : b.mass[bj];
    p.reduced_mass = std::isinf(mi) ? mj : std::isinf(mj) ? mi : mi * mj / (mi + mj);
  }
}

double PairPipeline::shortest_wanted(const bodies::Bodies& b, std::span<const std::uint8_t> engaged,
                                     std::size_t first, std::span<const PairState> states) const {
  double shortest = kInfinity;
  for (std::size_t k = 0; k < states.size(); ++k) {
    const PairState& p = states[k];
    const auto [i, j] = list_->pairs()[first + k];
    // closing by v dt + a dt^2 / 2 <= gap_fraction h
    const double v = p.approach_speed(), budget = gap_fraction_ * p.gap;
    const double a = std::max(0.0, (predicted_[static_cast<std::size_t>(b.body[static_cast<std::size_t>(i)])] -
                                    predicted_[static_cast<std::size_t>(b.body[static_cast<std::size_t>(j)])])
                                       .dot(p.normal));
    if (p.gap > 0.0 && (v > 0.0 || a > 0.0)) {
      const double dt = a > 0.0 ? (std::sqrt(v * v + 2.0 * a * budget) - v) / a : budget / v;
      shortest = std::min(shortest, dt);
    }
    if (p.gap < range_)
      for (const PairLaw* law : timed_laws_)
        shortest = std::min(shortest, stiffness_fraction_ * law->stable_interval(p));
    if (implicit_friction_ && engaged[first + k])
      shortest = std::min(shortest, friction_fraction_ * tangential_->stable_interval(p));
  }
  return shortest;
}

void PairPipeline::count_substeps(Simulation& sim) {
  ContactStats& stats = sim.contact_store().stats;
  const int taken = sim.clock().substep + 1;
  ++stats.interval_steps;
  stats.interval_substeps += taken;
  stats.interval_max_substeps = std::max(stats.interval_max_substeps, taken);
  if (capped_) ++stats.capped_steps;
  capped_ = false;
}

void PairPipeline::load_batch(const PairSlots& slots, std::span<const PairState> states, double lubrication_dt,
                              const PairHistories& history, double dt, Batch& batch, std::size_t count,
                              bool tangential) const {
  const auto zero = [count](std::array<PairLoad, kBatch>& loads) {
    std::fill(loads.begin(), loads.begin() + static_cast<std::ptrdiff_t>(count), PairLoad{});
    return std::span<PairLoad>(loads.data(), count);
  };
  const auto lubrication = zero(batch.lubrication), normal = zero(batch.normal), friction = zero(batch.friction);
  const std::span<double> normal_force(batch.normal_force.data(), count);
  const std::span<double> friction_force(batch.friction_normal_force.data(), count);
  const std::span<std::uint8_t> is_frictional(batch.frictional.data(), count);
  std::fill(normal_force.begin(), normal_force.end(), 0.0);
  std::fill(is_frictional.begin(), is_frictional.end(), std::uint8_t{0});
  if (slots.lubrication && lubrication_dt >= 0.0) slots.lubrication->evaluate(states, lubrication_dt, lubrication);
  if (slots.normal) slots.normal->evaluate(states, normal_force, normal);
  if (slots.gate) {
    slots.gate->evaluate(normal_force, is_frictional, friction_force);
    for (std::size_t k = 0; k < count; ++k)
      if (!is_frictional[k]) history[k].clear();
    if (slots.tangential && tangential)
      slots.tangential->evaluate(states, is_frictional, friction_force, history, dt, friction);
  }
}

void PairPipeline::store_batch(Simulation& sim, std::size_t first, std::span<const PairState> states,
                               const Batch& batch, long& overlaps, std::ptrdiff_t& first_overlap) const {
  ContactStore& store = sim.contact_store();
  const bodies::Bodies& b = sim.bodies();
  for (std::size_t k = 0; k < states.size(); ++k) {
    const std::size_t p = first + k;
    const PairState& s = states[k];
    PairLoad& total = store.load[p];
    total.force = batch.lubrication[k].force + batch.normal[k].force + batch.friction[k].force;
    total.torque_i = batch.lubrication[k].torque_i + batch.normal[k].torque_i + batch.friction[k].torque_i;
    total.torque_j = batch.lubrication[k].torque_j + batch.normal[k].torque_j + batch.friction[k].torque_j;
    store.force_lubrication[p] = batch.lubrication[k].force;
    store.force_normal[p] = batch.normal[k].force;
    store.force_friction[p] = batch.friction[k].force;
    store.gap[p] = s.gap;
    store.frictional[p] = batch.frictional[k];
    const auto [i, j] = list_->pairs()[p];
    const auto si = static_cast<std::size_t>(i), sj = static_cast<std::size_t>(j);
    // centre of j's body image minus centre of i's body
    const Eigen::Vector3d centre_distance = s.normal * (s.gap + s.radius_i + s.radius_j);
    store.branch[p] = centre_distance - (b.sphere_position[sj] - b.position[static_cast<std::size_t>(b.body[sj])]) +
                      (b.sphere_position[si] - b.position[static_cast<std::size_t>(b.body[si])]);
    if (s.gap <= 0.0) ++overlaps, first_overlap = std::min(first_overlap, static_cast<std::ptrdiff_t>(p));
  }
}

void PairPipeline::report_overlaps(Simulation& sim, long overlaps, std::ptrdiff_t first_overlap) const {
  ContactStore& store = sim.contact_store();
  const bodies::Bodies& b = sim.bodies();
  store.stats.overlaps += overlaps;
  if (overlaps == 0) return;
  const auto p = static_cast<std::size_t>(first_overlap);
  store.stats.last_overlap = {sim.clock().step, list_->pairs()[p].first, list_->pairs()[p].second, store.gap[p]};
  if (!fail_on_overlap_) return;
  const auto [i, j] = list_->pairs()[p];
  std::ostringstream m;
  m << "step " << sim.clock().step << ", sub-step " << sim.clock().substep + 1 << " (lattice time "
    << sim.clock().substep_time() << "): spheres " << i << " (body id "
    << b.id[static_cast<std::size_t>(b.body[static_cast<std::size_t>(i)])] << ") and " << j << " (body id "
    << b.id[static_cast<std::size_t>(b.body[static_cast<std::size_t>(j)])] << ") overlap (gap " << store.gap[p]
    << " dx; " << overlaps
    << " overlapping pairs). The sub-steps do not resolve the contact forces: keep contacts.adaptive on, lower "
       "contacts.gap_fraction or raise contacts.max_substeps (or set contacts.overlap: count to go on).";
  throw RunError(m.str());
}

void PairPipeline::evaluate(Simulation& sim) {
  if (implicit_) {
    evaluate_network(sim);
    return;
  }
  const PairSlots& slots = sim.pair_slots();
  ContactStore& store = sim.contact_store();
  const auto n = static_cast<std::ptrdiff_t>(list_->pairs().size());
  const double dt = sim.clock().substep_length();
  const double lubrication_dt = slots.lubrication && slots.lubrication->implicit() ? -1.0 : 0.0;
  long overlaps = 0;
  std::ptrdiff_t first_overlap = n;

#pragma omp parallel for schedule(static) reduction(+ : overlaps) reduction(min : first_overlap)
  for (std::ptrdiff_t first = 0; first < n; first += static_cast<std::ptrdiff_t>(kBatch)) {
    Batch& batch = batches_[static_cast<std::size_t>(thread_id())];
    const auto f = static_cast<std::size_t>(first);
    const auto count = static_cast<std::size_t>(std::min<std::ptrdiff_t>(kBatch, n - first));
    const std::span<const PairState> states(states_.data() + f, count);
    load_batch(slots, states, lubrication_dt, store.histories(f, count), dt, batch, count);
    store_batch(sim, f, states, batch, overlaps, first_overlap);
  }
  report_overlaps(sim, overlaps, first_overlap);
  gather(sim, store.load);
  if (slots.lubrication && slots.lubrication->implicit()) evaluate_implicit_lubrication(sim);
}

void PairPipeline::evaluate_network(Simulation& sim) {
  ContactStore& store = sim.contact_store();
  bodies::Bodies& b = sim.bodies();
  const std::size_t pairs = list_->pairs().size();
  network_.resize(pairs, b.size());
  for (auto* v : {&normal_force_, &normal_stiffness_, &friction_normal_force_, &friction_resistance_,
                  &linearization_shift_, &squeeze_correction_})
    v->resize(pairs);
  sticking_.resize(pairs);
  for (auto* v : {&normal_loads_, &friction_loads_}) v->resize(pairs);
  for (auto* v : {&force_, &torque_, &rhs_linear_, &rhs_angular_, &predicted_, &predicted_angular_})
    v->resize(b.size());
  Clock& clock = sim.clock();
  long overlaps = 0;
  std::ptrdiff_t first_overlap = 0;
  // A step that closes a gap by more than gap_fraction of it, at the solved
  // velocities or at those the bodies reach under the loads the laws give
  // there (a layer that lets go), is taken again, shorter, from the same
  // friction history.
  values_before_.assign(store.history_values.begin(), store.history_values.end());
  engaged_before_.assign(store.engaged.begin(), store.engaged.end());
  for (bool retake = false;; retake = true) {
    if (retake) {
      std::copy(values_before_.begin(), values_before_.end(), store.history_values.begin());
      std::copy(engaged_before_.begin(), engaged_before_.end(), store.engaged.begin());
    }
    const double dt = clock.substep_length();
    linearize(sim, dt, overlaps, first_overlap);
    solve_releasing(sim, dt);
    for (int newton = 0; newton < newton_iterations_ && relinearize(sim, dt) > 0; ++newton) solve_releasing(sim, dt);
    double longest = longest_accepted(sim, dt);
    if (longest >= dt) {
      apply_network(sim, dt);
      reached_velocities(sim, dt);
      longest = longest_accepted(sim, dt);
      if (longest >= dt || !adaptive_ || dt <= 1.0 / max_substeps_) break;
      withdraw_network(sim);
    } else if (!adaptive_ || dt <= 1.0 / max_substeps_) {
      apply_network(sim, dt);
      break;
    }
    clock.substep_dt = std::max(1.0 / max_substeps_, 0.9 * longest);
    ++store.stats.interval_rejected;
  }
  report_overlaps(sim, overlaps, first_overlap);
}

void PairPipeline::reached_velocities(Simulation& sim, double dt) {
  const bodies::Bodies& b = sim.bodies();
  const auto bodies_count = static_cast<std::ptrdiff_t>(b.size());
#pragma omp parallel for schedule(static)
  for (std::ptrdiff_t body = 0; body < bodies_count; ++body) {
    const auto k = static_cast<std::size_t>(body);
    if (b.prescribed[k]) continue;
    predicted_[k] = b.velocity[k] + (dt / b.mass[k]) * (b.force_fluid[k] + b.force_external[k] + b.force[k]);
    predicted_angular_[k] =
        b.angular_velocity[k] + network_.world_inertia()[k].inverse() * (dt * (b.torque_fluid[k] + b.torque[k]));
  }
}

void PairPipeline::withdraw_network(Simulation& sim) {
  bodies::Bodies& b = sim.bodies();
  const auto bodies_count = static_cast<std::ptrdiff_t>(b.size());
#pragma omp parallel for schedule(static)
  for (std::ptrdiff_t body = 0; body < bodies_count; ++body) {
    const auto k = static_cast<std::size_t>(body);
    b.force[k] -= force_[k];
    b.torque[k] -= torque_[k];
  }
}

void PairPipeline::linearize(Simulation& sim, double dt, long& overlaps, std::ptrdiff_t& first_overlap) {
  const PairSlots& slots = sim.pair_slots();
  ContactStore& store = sim.contact_store();
  const bodies::Bodies& b = sim.bodies();
  const auto n = static_cast<std::ptrdiff_t>(list_->pairs().size());
  const std::span<ImplicitNetwork::Link> links = network_.links();
  long count_overlaps = 0;
  std::ptrdiff_t first = n;
#pragma omp parallel for schedule(static) reduction(+ : count_overlaps) reduction(min : first)
  for (std::ptrdiff_t start = 0; start < n; start += static_cast<std::ptrdiff_t>(kBatch)) {
    Batch& batch = batches_[static_cast<std::size_t>(thread_id())];
    const auto f = static_cast<std::size_t>(start);
    const auto count = static_cast<std::size_t>(std::min<std::ptrdiff_t>(kBatch, n - start));
    const std::span<const PairState> states(states_.data() + f, count);
    // friction is advanced here, at the sub-step's start, once per try; with
    // implicit_friction every frictional pair starts the solve as sticking,
    // on its linear model from the starting history, and the law is advanced
    // only on the solved velocities (apply_network)
    load_batch(slots, states, 0.0, store.histories(f, count), dt, batch, count, !implicit_friction_);
    const PairHistories before = histories_before(store, f, count);
    for (std::size_t k = 0; k < count && implicit_friction_; ++k) {
      const std::size_t p = f + k;
      sticking_[p] = batch.frictional[k];
      if (!sticking_[p]) continue;
      const TangentialResponse r =
          slots.tangential->response(states[k], batch.friction_normal_force[k], before[k], dt);
      friction_resistance_[p] = r.resistance;
      batch.friction[k] = PairLoad::at_contact(states[k], r.force - r.resistance * states[k].tangential_velocity());
    }
    store_batch(sim, f, states, batch, count_overlaps, first);
    for (std::size_t k = 0; k < count; ++k) {
      const std::size_t p = f + k;
      const PairState& s = states[k];
      normal_loads_[p] = batch.normal[k];
      friction_loads_[p] = batch.friction[k];
      normal_force_[p] = batch.normal_force[k];
      friction_normal_force_[p] = batch.friction_normal_force[k];
      normal_stiffness_[p] = slots.normal && slots.normal->linearized() ? slots.normal->stiffness(s) : 0.0;
      linearization_shift_[p] = 0.0;
      squeeze_correction_[p] = 0.0;
      // The normal load at h_0 - dt u_0: F(X_0 + dt V_0), so that the solve's
      // response to dV gives the load at h_0 - dt u_1 (as the spring's trial does).
      const double increment = normal_increment(p, s.approach_speed(), dt);
      store.load[p].force -= increment * s.normal;
      PairResponse r;
      if (slots.lubrication && slots.lubrication->linearized()) r = slots.lubrication->response(s);
      r.normal += dt * normal_stiffness_[p];
      if (implicit_friction_ && sticking_[p]) r.tangential += friction_resistance_[p];
      const auto [i, j] = list_->pairs()[p];
      const auto si = static_cast<std::size_t>(i), sj = static_cast<std::size_t>(j);
      ImplicitNetwork::Link& l = links[p];
      l.body_i = b.body[si];
      l.body_j = b.body[sj];
      l.normal = s.normal;
      l.arm_i = b.sphere_position[si] - b.position[static_cast<std::size_t>(l.body_i)] + s.arm_i() * s.normal;
      l.arm_j = b.sphere_position[sj] - b.position[static_cast<std::size_t>(l.body_j)] - s.arm_j() * s.normal;
      l.normal_coefficient = r.normal;
      l.tangential_coefficient = r.tangential;
      l.rotation_ii = r.rotation_ii;
      l.rotation_ij = r.rotation_ij;
      l.rotation_jj = r.rotation_jj;
    }
  }
  overlaps = count_overlaps;
  first_overlap = first;
}

void PairPipeline::solve_releasing(Simulation& sim, double dt) {
  if (!implicit_friction_) {
    solve_network(sim, dt, tolerance_, false);
    return;
  }
  const double rounds = std::max(tolerance_, kRoundsTolerance);
  solve_network(sim, dt, rounds, false);
  for (int round = 0; round < kFrictionRounds && release_sliding(sim, dt) > 0; ++round)
    solve_network(sim, dt, rounds, false);
  if (rounds > tolerance_) solve_network(sim, dt, tolerance_, true);
}

void PairPipeline::solve_network(Simulation& sim, double dt, double tolerance, bool refine) {
  ContactStore& store = sim.contact_store();
  const bodies::Bodies& b = sim.bodies();
  const auto bodies_count = static_cast<std::ptrdiff_t>(b.size());
  if (!refine) {
#pragma omp parallel for schedule(static)
    for (std::ptrdiff_t body = 0; body < bodies_count; ++body) {
      const auto k = static_cast<std::size_t>(body);
      force_[k].setZero();
      torque_[k].setZero();
    }
    gather(sim, store.load, force_, torque_);
#pragma omp parallel for schedule(static)
    for (std::ptrdiff_t body = 0; body < bodies_count; ++body) {
      const auto k = static_cast<std::size_t>(body);
      rhs_linear_[k] = dt * (b.force_fluid[k] + b.force_external[k] + b.force[k] + force_[k]);
      rhs_angular_[k] = dt * (b.torque_fluid[k] + b.torque[k] + torque_[k]);
    }
  }
  const double guess = refine ? 1.0 : warm_start_ && last_solve_dt_ > 0.0 ? dt / last_solve_dt_ : 0.0;
  const ImplicitNetwork::Result solved =
      network_.solve(b, store, dt, rhs_linear_, rhs_angular_, tolerance, max_iterations_, guess, refine);
  last_solve_dt_ = dt;
  ContactStats& stats = store.stats;
  ++stats.interval_solves;
  stats.interval_iterations += solved.iterations;
  if (!solved.converged) {
    std::ostringstream m;
    m << "step " << sim.clock().step << ", sub-step " << sim.clock().substep + 1
      << ": the implicit contact solve did not reach a relative residual of " << tolerance
      << " (contacts.tolerance = " << tolerance_ << ") in " << max_iterations_ << " iterations ("
      << list_->pairs().size()
      << " pairs). Raise contacts.max_iterations or contacts.tolerance, or shorten the sub-steps "
         "(contacts.gap_fraction, contacts.substeps).";
    throw RunError(m.str());
  }
#pragma omp parallel for schedule(static)
  for (std::ptrdiff_t body = 0; body < bodies_count; ++body) {
    const auto k = static_cast<std::size_t>(body);
    predicted_[k] = b.velocity[k] + network_.linear()[k];
    predicted_angular_[k] = b.angular_velocity[k] + network_.angular()[k];
  }
}

template <class PerBatch>
long PairPipeline::over_solved_batches(const bodies::Bodies& b, PerBatch&& per_batch) {
  const auto n = static_cast<std::ptrdiff_t>(list_->pairs().size());
  long total = 0;
#pragma omp parallel for schedule(static) reduction(+ : total)
  for (std::ptrdiff_t first = 0; first < n; first += static_cast<std::ptrdiff_t>(kBatch)) {
    Batch& batch = batches_[static_cast<std::size_t>(thread_id())];
    const auto f = static_cast<std::size_t>(first);
    const auto count = static_cast<std::size_t>(std::min<std::ptrdiff_t>(kBatch, n - first));
    const std::span<PairState> states(batch.state.data(), count);
    solved_states(b, f, states);
    total += per_batch(batch, f, states);
  }
  return total;
}

long PairPipeline::relinearize(Simulation& sim, double dt) {
  const PairSlots& slots = sim.pair_slots();
  ContactStore& store = sim.contact_store();
  const std::span<ImplicitNetwork::Link> links = network_.links();
  const bool normal_law = slots.normal && slots.normal->linearized();
  const bool squeeze_law = slots.lubrication && slots.lubrication->linearized();
  return over_solved_batches(sim.bodies(), [&](Batch& batch, std::size_t f, std::span<PairState> states) {
    const std::size_t count = states.size();
    // The pairs whose reached gap h_1 = h_0 - dt u_1 left their linearisation
    // gap g: each moves g to h_1, but by at most 9/10 of the way to contact.
    std::array<std::size_t, kBatch> which{};
    std::size_t m = 0;
    for (std::size_t k = 0; k < count; ++k) {
      const std::size_t p = f + k;
      const double h0 = states_[p].gap, g = h0 - linearization_shift_[p];
      if (!(h0 > 0.0)) continue;
      const double reached = std::max(h0 - dt * states[k].approach_speed(), kGapFloor * g);
      if (std::min(reached, g) >= range_ || std::abs(reached - g) <= newton_tolerance_ * g) continue;
      which[m] = p;
      states[m] = states_[p];  // the sub-step's starting velocities, at the new gap
      states[m].gap = reached;
      ++m;
    }
    if (m == 0) return 0L;
    const std::span<const PairState> moved_states(states.data(), m);
    const std::span<PairLoad> lubrication(batch.lubrication.data(), m), normal(batch.normal.data(), m);
    std::fill(lubrication.begin(), lubrication.end(), PairLoad{});
    std::fill(normal.begin(), normal.end(), PairLoad{});
    std::fill_n(batch.normal_force.begin(), m, 0.0);
    if (slots.lubrication) slots.lubrication->evaluate(moved_states, 0.0, lubrication);
    if (slots.normal) slots.normal->evaluate(moved_states, std::span<double>(batch.normal_force.data(), m), normal);
    for (std::size_t k = 0; k < m; ++k) {
      const std::size_t p = which[k];
      const PairState& s = moved_states[k];
      const double shift = states_[p].gap - s.gap, u0 = s.approach_speed();
      PairResponse r;
      double correction = 0.0;
      if (squeeze_law) {
        r = slots.lubrication->response(s);
        // Newton's term of the squeeze force R(h) u on h = h_0 - dt u:
        // -dt u dR/dh = -shift dR/dh at the linearisation point (closing only,
        // so that the matrix stays positive definite); dR/dh by a forward difference
        PairState wider = s;
        wider.gap = s.gap * (1.0 + kGapDifference);
        const double slope = (slots.lubrication->response(wider).normal - r.normal) / (s.gap * kGapDifference);
        correction = shift > 0.0 ? std::max(0.0, -slope * shift) : 0.0;
      }
      const double stiffness = normal_law ? slots.normal->stiffness(s) : 0.0;
      linearization_shift_[p] = shift;
      squeeze_correction_[p] = correction;
      normal_loads_[p] = normal[k];
      normal_force_[p] = batch.normal_force[k];
      normal_stiffness_[p] = stiffness;
      // the loads of the new linear model at the sub-step's starting velocities
      PairLoad& total = store.load[p];
      const PairLoad& friction = friction_loads_[p];
      total.force = lubrication[k].force + normal[k].force - normal_increment(p, u0, dt) * s.normal -
                    squeeze_newton_force(p, u0, dt) * s.normal + friction.force;
      total.torque_i = lubrication[k].torque_i + normal[k].torque_i + friction.torque_i;
      total.torque_j = lubrication[k].torque_j + normal[k].torque_j + friction.torque_j;
      ImplicitNetwork::Link& l = links[p];
      l.normal_coefficient = r.normal + dt * stiffness + correction;
      l.tangential_coefficient = r.tangential + (implicit_friction_ && sticking_[p] ? friction_resistance_[p] : 0.0);
      l.rotation_ii = r.rotation_ii;
      l.rotation_ij = r.rotation_ij;
      l.rotation_jj = r.rotation_jj;
    }
    return static_cast<long>(m);
  });
}

double PairPipeline::longest_accepted(const Simulation& sim, double dt) const {
  const bodies::Bodies& b = sim.bodies();
  const auto n = static_cast<std::ptrdiff_t>(list_->pairs().size());
  double longest = kInfinity;
#pragma omp parallel for schedule(static) reduction(min : longest)
  for (std::ptrdiff_t k = 0; k < n; ++k) {
    const auto p = static_cast<std::size_t>(k);
    const PairState& s = states_[p];
    if (!(s.gap > 0.0)) continue;
    const auto [i, j] = list_->pairs()[p];
    const double approach = relative_velocity(b, static_cast<std::size_t>(i), static_cast<std::size_t>(j),
                                              image_velocity_[p], predicted_.data(), predicted_angular_.data())
                                .dot(s.normal);
    if (approach * dt > gap_fraction_ * s.gap) longest = std::min(longest, gap_fraction_ * s.gap / approach);
  }
  return longest;
}

void PairPipeline::apply_network(Simulation& sim, double dt) {
  const PairSlots& slots = sim.pair_slots();
  ContactStore& store = sim.contact_store();
  const bodies::Bodies& b = sim.bodies();
  over_solved_batches(b, [&](Batch& batch, std::size_t f, std::span<PairState> states) {
    const std::size_t count = states.size();
    const std::span<PairLoad> lubrication(batch.lubrication.data(), count);
    std::fill(lubrication.begin(), lubrication.end(), PairLoad{});
    // lubrication at the linearisation gaps (h_0 unless Newton moved them)
    const bool moved = newton_iterations_ > 0;
    if (moved)
      for (std::size_t k = 0; k < count; ++k) states[k].gap -= linearization_shift_[f + k];
    if (slots.lubrication) slots.lubrication->evaluate(states, 0.0, lubrication);
    if (moved)
      for (std::size_t k = 0; k < count; ++k) states[k].gap = states_[f + k].gap;
    if (implicit_friction_) advance_friction(sim, f, states, dt, batch);
    for (std::size_t k = 0; k < count; ++k) {
      const std::size_t p = f + k;
      const PairLoad& friction = implicit_friction_ ? batch.friction[k] : friction_loads_[p];
      const double u = states[k].approach_speed();
      // the normal load at h_1 = h_0 - dt u_1, linearised about the gap
      // g = h_0 - shift; it never pulls
      PairLoad normal = normal_loads_[p];
      normal.force -= normal_increment(p, u, dt) * states[k].normal;
      if (squeeze_correction_[p] > 0.0) lubrication[k].force -= squeeze_newton_force(p, u, dt) * states[k].normal;
      PairLoad& total = store.load[p];
      total.force = lubrication[k].force + normal.force + friction.force;
      total.torque_i = lubrication[k].torque_i + normal.torque_i + friction.torque_i;
      total.torque_j = lubrication[k].torque_j + normal.torque_j + friction.torque_j;
      store.force_lubrication[p] = lubrication[k].force;
      store.force_normal[p] = normal.force;
      store.force_friction[p] = friction.force;
    }
    return 0L;
  });
  // The bodies' contact loads, kept for the next sub-step's plan.
  const auto bodies_count = static_cast<std::ptrdiff_t>(b.size());
#pragma omp parallel for schedule(static)
  for (std::ptrdiff_t body = 0; body < bodies_count; ++body) {
    const auto k = static_cast<std::size_t>(body);
    force_[k].setZero();
    torque_[k].setZero();
  }
  gather(sim, store.load, force_, torque_);
  bodies::Bodies& bodies = sim.bodies();
#pragma omp parallel for schedule(static)
  for (std::ptrdiff_t body = 0; body < bodies_count; ++body) {
    const auto k = static_cast<std::size_t>(body);
    bodies.force[k] += force_[k];
    bodies.torque[k] += torque_[k];
  }
}

void PairPipeline::solved_states(const bodies::Bodies& b, std::size_t first, std::span<PairState> states) const {
  for (std::size_t k = 0; k < states.size(); ++k) {
    const auto [i, j] = list_->pairs()[first + k];
    const auto si = static_cast<std::size_t>(i), sj = static_cast<std::size_t>(j);
    states[k] = states_[first + k];
    states[k].velocity =
        relative_velocity(b, si, sj, image_velocity_[first + k], predicted_.data(), predicted_angular_.data());
    states[k].omega_i = predicted_angular_[static_cast<std::size_t>(b.body[si])];
    states[k].omega_j = predicted_angular_[static_cast<std::size_t>(b.body[sj])];
  }
}

long PairPipeline::release_sliding(Simulation& sim, double dt) {
  const PairSlots& slots = sim.pair_slots();
  ContactStore& store = sim.contact_store();
  const std::span<ImplicitNetwork::Link> links = network_.links();
  constexpr std::uint8_t kReleased = 2;
  return over_solved_batches(sim.bodies(), [&](Batch& batch, std::size_t f, std::span<PairState> states) {
    const std::size_t count = states.size();
    const PairHistories before = histories_before(store, f, count);
    long here = 0;
    for (std::size_t k = 0; k < count; ++k) {
      const std::size_t p = f + k;
      if (sticking_[p] && !slots.tangential->response(states[k], friction_normal_force_[p], before[k], dt).holds)
        sticking_[p] = kReleased, ++here;
    }
    if (here == 0) return 0L;
    // a released pair's force at the solved velocities, held in the next solve
    advance_friction(sim, f, states, dt, batch);
    for (std::size_t k = 0; k < count; ++k) {
      const std::size_t p = f + k;
      if (sticking_[p] != kReleased) continue;
      sticking_[p] = 0;
      links[p].tangential_coefficient -= friction_resistance_[p];
      const PairLoad& now = batch.friction[k];
      PairLoad& total = store.load[p];
      total.force += now.force - friction_loads_[p].force;
      total.torque_i += now.torque_i - friction_loads_[p].torque_i;
      total.torque_j += now.torque_j - friction_loads_[p].torque_j;
      friction_loads_[p] = now;
      store.force_friction[p] = now.force;
    }
    return here;
  });
}

PairHistories PairPipeline::histories_before(const ContactStore& store, std::size_t first, std::size_t count) {
  const std::size_t size = store.history_layout().size();
  return {values_before_.data() + first * size, size, engaged_before_.data() + first, count};
}

void PairPipeline::advance_friction(Simulation& sim, std::size_t first, std::span<const PairState> states, double dt,
                                    Batch& batch) {
  ContactStore& store = sim.contact_store();
  const std::size_t count = states.size();
  const std::size_t size = store.history_layout().size();
  // each frictional pair's spring back to the sub-step's start, the others
  // left cleared by the gate
  for (std::size_t k = 0; k < count; ++k) {
    const std::size_t p = first + k;
    if (!store.frictional[p]) continue;
    std::copy_n(values_before_.begin() + static_cast<std::ptrdiff_t>(p * size), size,
                store.history_values.begin() + static_cast<std::ptrdiff_t>(p * size));
    store.engaged[p] = engaged_before_[p];
  }
  const std::span<PairLoad> friction(batch.friction.data(), count);
  std::fill(friction.begin(), friction.end(), PairLoad{});
  sim.pair_slots().tangential->evaluate(states, std::span<const std::uint8_t>(store.frictional).subspan(first, count),
                                         std::span<const double>(friction_normal_force_).subspan(first, count),
                                         store.histories(first, count), dt, friction);
}

void PairPipeline::evaluate_implicit_lubrication(Simulation& sim) {
  ContactStore& store = sim.contact_store();
  const bodies::Bodies& b = sim.bodies();
  const double dt = sim.clock().substep_length();
  const auto bodies_count = static_cast<std::ptrdiff_t>(b.size());
  predicted_.resize(b.size());
#pragma omp parallel for schedule(static)
  for (std::ptrdiff_t body = 0; body < bodies_count; ++body) {
    const auto k = static_cast<std::size_t>(body);
    const Eigen::Vector3d load = b.force_fluid[k] + b.force_external[k] + b.force[k];
    predicted_[k] = b.prescribed[k] ? b.velocity[k] : Eigen::Vector3d(b.velocity[k] + (dt / b.mass[k]) * load);
  }
  const auto n = static_cast<std::ptrdiff_t>(store.size());
  lubrication_loads_.resize(store.size());
#pragma omp parallel for schedule(static)
  for (std::ptrdiff_t first = 0; first < n; first += static_cast<std::ptrdiff_t>(kBatch)) {
    Batch& batch = batches_[static_cast<std::size_t>(thread_id())];
    const auto f = static_cast<std::size_t>(first);
    const auto count = static_cast<std::size_t>(std::min<std::ptrdiff_t>(kBatch, n - first));
    // The states of the sub-step's start with the predicted velocities.
    const std::span<PairState> states(batch.state.data(), count);
    for (std::size_t k = 0; k < count; ++k) {
      const auto [i, j] = list_->pairs()[f + k];
      states[k] = states_[f + k];
      states[k].velocity = relative_velocity(b, static_cast<std::size_t>(i), static_cast<std::size_t>(j),
                                             image_velocity_[f + k], predicted_.data(), b.angular_velocity.data());
    }
    const std::span<PairLoad> loads(lubrication_loads_.data() + f, count);
    sim.pair_slots().lubrication->evaluate(states, dt, loads);
    for (std::size_t k = 0; k < count; ++k) {
      PairLoad& total = store.load[f + k];
      total.force += loads[k].force;
      total.torque_i += loads[k].torque_i;
      total.torque_j += loads[k].torque_j;
      store.force_lubrication[f + k] = loads[k].force;
    }
  }
  gather(sim, lubrication_loads_);
}

void PairPipeline::gather(Simulation& sim, std::span<const PairLoad> loads) const {
  gather(sim, loads, sim.bodies().force, sim.bodies().torque);
}

void PairPipeline::gather(const Simulation& sim, std::span<const PairLoad> loads, std::span<Eigen::Vector3d> forces,
                          std::span<Eigen::Vector3d> torques) const {
  const ContactStore& store = sim.contact_store();
  const bodies::Bodies& b = sim.bodies();
  // Each body sums the loads of its own spheres' pairs.
  const auto bodies_count = static_cast<std::ptrdiff_t>(b.size());
#pragma omp parallel for schedule(static)
  for (std::ptrdiff_t body = 0; body < bodies_count; ++body) {
    const auto bb = static_cast<std::size_t>(body);
    Eigen::Vector3d force = Eigen::Vector3d::Zero(), torque = Eigen::Vector3d::Zero();
    for (int s = b.first_sphere[bb]; s < b.first_sphere[bb] + b.number_of_spheres[bb]; ++s) {
      const Eigen::Vector3d arm = b.sphere_position[static_cast<std::size_t>(s)] - b.position[bb];
      for (int e = store.sphere_offset[static_cast<std::size_t>(s)];
           e < store.sphere_offset[static_cast<std::size_t>(s) + 1]; ++e) {
        const int entry = store.sphere_pairs[static_cast<std::size_t>(e)];
        const PairLoad& load = loads[static_cast<std::size_t>(entry >> 1)];
        const bool as_i = (entry & 1) == 0;
        const Eigen::Vector3d f = as_i ? load.force : Eigen::Vector3d(-load.force);
        force += f;
        torque += (as_i ? load.torque_i : load.torque_j) + arm.cross(f);
      }
    }
    forces[bb] += force;
    torques[bb] += torque;
  }
}

std::string PairPipeline::describe(Phase phase) const {
  std::ostringstream s;
  if (phase == Phase::neighbours) {
    s << "Verlet list (range " << range_ << " + skin " << list_->skin() << " dx); sub-steps ";
    if (adaptive_)
      s << "adaptive in [" << substeps_ << ", " << max_substeps_ << "] (gap fraction " << gap_fraction_
        << ", stiffness fraction " << stiffness_fraction_ << ")";
    else
      s << "fixed at " << substeps_;
  } else {
    s << slots_text_;
    if (implicit_)
      s << "; implicit network (conjugate gradients to a relative residual of " << tolerance_ << "), friction "
        << (implicit_friction_ ? "in the solve" : "explicit");
    if (implicit_ && newton_iterations_ > 0)
      s << "; up to " << newton_iterations_ << " Newton corrections of the gaps (tolerance " << newton_tolerance_ << ")";
    if (explicit_friction_substeps_ > 0.0)
      s << " (auto: the explicit friction spring would need " << std::ceil(explicit_friction_substeps_)
        << " sub-steps per fluid step)";
  }
  return s.str();
}

}  // namespace oobleck::contacts
