#pragma once
// The pair pipeline and the adaptive sub-step count (DESIGN.md sec. 2 and 4).
// Run adds it to the schedule when a module has filled a slot; the
// scenario's top-level `contacts` block sets it up. It holds no physics law.
//
// neighbours (each sub-step): keep the Verlet list current; on a rebuild the
//   ContactStore carries pair history over. With `adaptive` it then sets the
//   length of the sub-step about to run from the state now: the shortest
//   wanted by any listed pair, where a pair wants
//     v dt + a dt^2 / 2 <= gap_fraction * h           (closing by at most a fraction of its gap;
//                                                      v = -dh/dt, a from the held fluid and external loads)
//     dt_sub <= stiffness_fraction * t_law(pair)      (each law's stable interval)
//     dt_sub <= friction_fraction * t_friction(pair)  (implicit_friction, frictional pairs: accuracy)
//   what is left of the fluid step is split evenly into sub-steps no longer
//   than that, with at least `substeps` per step and none shorter than
//   1 / max_substeps (a step that needed shorter ones is counted as capped).
//   Without `adaptive` every fluid step has `substeps` equal sub-steps.
// pair_forces (each sub-step): walks the pairs in batches, fills each batch's
//   PairState once, applies lubrication, normal law, gate and tangential law,
//   keeps every pair's load by part, then gathers loads per body (no atomics:
//   every body sums its own spheres' pairs, so results do not depend on the
//   thread count). An implicit lubrication law runs in a second pass, on the
//   velocities the bodies reach under all other loads.
// integration: explicit (above) or implicit. Implicit takes the laws that
//   give their linear response (PairLaw::linearized: lubrication, the normal
//   law and, with implicit_friction, a sticking friction spring) into one
//   linearly implicit Euler step of the bodies' velocities over the contact
//   network (ImplicitNetwork.hpp): the loads at the sub-step's start and
//   their responses give (M + dt J^T C J) dV = dt F, solved by conjugate
//   gradients; those laws are then evaluated on V_1 = V_0 + dV (lubrication
//   on V_1, the normal load at h_0 plus dt k_n u_1 with u_1 the approach
//   speed, the friction spring advanced from its starting history on V_1),
//   so the bodies receive the loads of the solve, and their stable intervals
//   no longer bound the sub-step. The gate acts at the sub-step's start, as
//   under explicit integration; a tangential law that is not solved for is
//   advanced there too, and its stable interval bounds the sub-step.
//   implicit_friction: auto (the default) solves for friction only where
//   that bound would cost more sub-steps than the solve's re-solves.
// newton_iterations (implicit): the step above linearises the normal law and
//   the squeeze resistance R(h) at the starting gap h_0; for a pair driven
//   hard into the layer the linear model is too weak at the gap it reaches,
//   h_1 = h_0 - dt u_1, and the step closes the gap past contact. Each
//   Newton correction linearises them again about g = h_1 (F_n(g) + k_n(g)
//   (g - h), and R(g) u plus Newton's term -dt u_g dR/dh (u - u_g), u_g =
//   (h_0 - g) / dt, kept only while closing so that the matrix stays
//   positive definite) and solves again from the sub-step's start; g moves
//   at most nine tenths of the way to contact per correction (kGapFloor, a
//   fraction-to-boundary rule). The iterates then tend to the backward
//   Euler step in the gaps, whose gaps stay positive because the layer's
//   force diverges as the gap closes: for one pair the equation in h_1 is
//   convex and decreasing, so after the first correction Newton's iterates
//   lie on the near side of the root and climb to it. The shear and
//   rotation resistances are taken at g too, without their derivative in h
//   (they grow only as ln(1/h)); friction and the gate keep the sub-step's
//   start. The corrections stop when no reached gap differs from its g by
//   more than newton_tolerance of it.
#include <algorithm>
#include <memory>
#include <vector>

#include "framework/bodies/NeighbourList.hpp"
#include "framework/contacts/ImplicitNetwork.hpp"
#include "framework/contacts/PairLaw.hpp"
#include "framework/contacts/PairSlots.hpp"
#include "framework/core/Module.hpp"

namespace oobleck {

class Schema;

namespace contacts {

class PairPipeline final : public Module {
 public:
  static const Schema& schema();

  PairPipeline() : Module("contacts") {}
  void configure(const ConfigNode& own, Simulation& sim) override;
  std::span<const Phase> phases() const override;
  void run(Phase phase, Simulation& sim) override;
  Access access() const override { return {{"bodies.pose"}, {"bodies.contact_load", "contacts.statistics"}}; }
  std::string describe(Phase phase) const override;
  void archive(StateArchive& archive) override;

 private:
  static constexpr std::size_t kBatch = 64;
  /// implicit_friction: most re-solves of a sub-step after releasing sliding pairs.
  static constexpr int kFrictionRounds = 3;
  /// implicit_friction: the rounds' solves, which decide which pairs slide,
  /// stop at this relative residual (or contacts.tolerance if looser); the
  /// last is refined to contacts.tolerance. On the paper's system at 30 /s
  /// this takes 105 iterations per fluid step instead of 163, and moves the
  /// stress after 500 fluid steps by 4e-4 of itself, a tenth of what one
  /// sub-step more moves it (bench/README.md, "The network solve's tolerance").
  static constexpr double kRoundsTolerance = 1e-2;
  /// implicit_friction: auto puts friction in the solve where its explicit
  /// stable interval would ask for more sub-steps per fluid step than this,
  /// for accuracy: the medium's force on a body is evaluated once per fluid
  /// step and held over its sub-steps, and where the explicit spring's
  /// period 2 pi sqrt(m_red / k_t) = 2 pi / (stiffness_fraction N) spans
  /// fewer than about 8 fluid steps (N > 4 at stiffness_fraction 0.2) the
  /// lattice's lagged response to its undamped oscillation loosens the
  /// frictional network. Measured on the paper's system in a 48^3 box at 30 /s (N = 7):
  /// eta_r 106 +- 5 with the spring explicit against 283 +- 47 in the solve
  /// and 304 +- 32 with the spring explicit at four times the fluid steps
  /// (N = 4; bench/README.md, "The explicit friction spring and the fluid
  /// step"). The solve's L-stable step damps the oscillation and is
  /// insensitive to the fluid step.
  static constexpr double kAutoFrictionSubsteps = 4.0;
  /// newton_iterations: a correction moves a pair's linearisation gap at most
  /// this far towards contact, g_new >= kGapFloor g (a fraction-to-boundary
  /// rule, as interior-point methods keep their iterates feasible).
  static constexpr double kGapFloor = 0.1;
  /// Relative step of the forward difference for the squeeze resistance's dR/dh.
  static constexpr double kGapDifference = 1e-6;
  /// Scratch for one batch, one per thread.
  struct Batch {
    std::array<PairState, kBatch> state;
    std::array<PairLoad, kBatch> lubrication, normal, friction;
    std::array<double, kBatch> normal_force, friction_normal_force;
    std::array<std::uint8_t, kBatch> frictional;
  };

  /// The pairs' states at the start of the sub-step (states_), which serve
  /// the plan and the forces, and with `adaptive` the sub-step's length.
  void fill_and_plan(Simulation& sim, double t);
  /// Fills states[k] for pairs [first, first + states.size()) of the list at
  /// lattice time t, and their image velocities.
  void fill_states(const Simulation& sim, std::size_t first, std::span<PairState> states, double t);
  /// The shortest sub-step the pairs [first, first + states.size()) want.
  /// `engaged`: the pairs whose friction law holds a history (frictional).
  double shortest_wanted(const bodies::Bodies& b, std::span<const std::uint8_t> engaged, std::size_t first,
                         std::span<const PairState> states) const;
  void count_substeps(Simulation& sim);
  /// Sub-steps per fluid step the tangential law's stable interval asks for
  /// on the lightest pair of free bodies: 1 / (stiffness_fraction t_law).
  double explicit_friction_substeps(const bodies::Bodies& b) const;
  /// implicit_friction's choice (auto|true|false) resolved on these bodies.
  bool friction_in_solve(const std::string& choice, const bodies::Bodies& b);
  /// All slots on a batch of pairs at their states; the lubrication law
  /// with `lubrication_dt` (skipped if it is implicit and that is negative),
  /// the tangential law only if `tangential`.
  void load_batch(const PairSlots& slots, std::span<const PairState> states, double lubrication_dt,
                  const PairHistories& history, double dt, Batch& batch, std::size_t count,
                  bool tangential = true) const;
  /// Writes a batch's loads by part and its geometry into the store; counts its overlaps.
  void store_batch(Simulation& sim, std::size_t first, std::span<const PairState> states, const Batch& batch,
                   long& overlaps, std::ptrdiff_t& first_overlap) const;
  /// Counts the sub-step's overlaps; fails the run at one if so configured.
  void report_overlaps(Simulation& sim, long overlaps, std::ptrdiff_t first_overlap) const;
  void evaluate(Simulation& sim);
  /// The implicit integration's sub-step (integration: implicit): the
  /// loads and responses at the start (friction advanced there unless solved for),
  /// the network solve, and the solved-for loads at the solved velocities;
  /// a step that would close a gap by more than gap_fraction of it is taken
  /// again, shorter, from the same friction history.
  void evaluate_network(Simulation& sim);
  void linearize(Simulation& sim, double dt, long& overlaps, std::ptrdiff_t& first_overlap);
  /// Solves for the velocities at the sub-step's end (predicted_,
  /// predicted_angular_), to a relative residual `tolerance`. `refine`: the
  /// system of the last solve again (no pair released since), its right-hand
  /// side and preconditioner kept, continued from its solution.
  void solve_network(Simulation& sim, double dt, double tolerance, bool refine);
  /// The solve with implicit_friction's rounds: solved to kRoundsTolerance,
  /// sliding pairs released and the network solved again, at most
  /// kFrictionRounds times, then the last solution refined to the
  /// tolerance (warm-started from it). Which pairs slide is decided
  /// on the rounds' looser velocities; without implicit_friction one solve
  /// to the tolerance.
  void solve_releasing(Simulation& sim, double dt);
  /// newton_iterations: linearises the normal law and the squeeze resistance
  /// of each pair whose reached gap left its linearisation gap afresh about
  /// the reached gap (PairPipeline.hpp, integration); returns how many moved.
  long relinearize(Simulation& sim, double dt);
  /// The linear model's normal load beyond F_n(g) at approach speed u over
  /// dt: k_n (g - h_1) = k_n (dt u - shift), never below -F_n(g) (it never pulls).
  double normal_increment(std::size_t p, double u, double dt) const {
    return std::max(-normal_force_[p], dt * normal_stiffness_[p] * u - normal_stiffness_[p] * linearization_shift_[p]);
  }
  /// Newton's squeeze term -dt u_g dR/dh (u - u_g) at approach speed u, u_g = shift / dt.
  double squeeze_newton_force(std::size_t p, double u, double dt) const {
    return squeeze_correction_[p] * (u - linearization_shift_[p] / dt);
  }
  /// The longest sub-step over which no pair closes by more than gap_fraction
  /// of its gap at the solved velocities (infinity: no pair closes).
  double longest_accepted(const Simulation& sim, double dt) const;
  /// The loads at the solved velocities, added to the bodies'.
  void apply_network(Simulation& sim, double dt);
  /// The velocities the bodies reach over dt under their loads (predicted_, predicted_angular_).
  void reached_velocities(Simulation& sim, double dt);
  /// Calls per_batch(batch, first, states) on every batch of pairs, on all
  /// threads, with the batch's states at the solved velocities; returns the
  /// sum of what it returns.
  template <class PerBatch>
  long over_solved_batches(const bodies::Bodies& b, PerBatch&& per_batch);
  /// The states of the pairs [first, first + states.size()) at the solved velocities.
  void solved_states(const bodies::Bodies& b, std::size_t first, std::span<PairState> states) const;
  /// implicit_friction: the pairs solved as sticking whose law slides at the
  /// solved velocities leave the solve's springs, their force there held
  /// constant in the next solve; returns how many.
  long release_sliding(Simulation& sim, double dt);
  /// The pairs' histories at the start of the implicit sub-step (values_before_).
  PairHistories histories_before(const ContactStore& store, std::size_t first, std::size_t count);
  /// implicit_friction: the tangential law on the pairs [first, first +
  /// states.size()) at their solved states, from the histories at the
  /// sub-step's start, into batch.friction.
  void advance_friction(Simulation& sim, std::size_t first, std::span<const PairState> states, double dt,
                        Batch& batch);
  /// Takes apply_network's loads back.
  void withdraw_network(Simulation& sim);
  /// Second pass for an implicit lubrication law (PairLaw.hpp).
  void evaluate_implicit_lubrication(Simulation& sim);
  /// Adds each pair's load to its bodies' force and torque.
  void gather(Simulation& sim, std::span<const PairLoad> loads) const;
  void gather(const Simulation& sim, std::span<const PairLoad> loads, std::span<Eigen::Vector3d> force,
              std::span<Eigen::Vector3d> torque) const;

  std::unique_ptr<bodies::NeighbourList> list_;
  std::vector<Batch> batches_;
  std::vector<PairState> states_;                // per pair, at the start of the sub-step
  std::vector<Eigen::Vector3d> image_velocity_;  // per pair: velocity of j's image (Lees-Edwards) over j's
  std::vector<PairLoad> lubrication_loads_;      // per pair, implicit pass
  std::vector<Eigen::Vector3d> predicted_;  // per body: held accelerations (plan), predicted velocities (implicit pass)
  std::vector<const PairLaw*> timed_laws_;  // the laws whose stable interval bounds the sub-step
  const TangentialLaw* tangential_ = nullptr;
  // implicit integration
  ImplicitNetwork network_;
  std::vector<PairLoad> normal_loads_, friction_loads_;  // per pair: the normal law's at h_0, friction's at V_0
  std::vector<double> normal_force_, normal_stiffness_, friction_normal_force_;  // per pair
  std::vector<double> friction_resistance_;  // per pair: the friction spring's -dF/dw_t in the solve
  std::vector<double> linearization_shift_;  // per pair: h_0 - g, g the gap the normal laws are linearised about
  std::vector<double> squeeze_correction_;   // per pair: Newton's -dt u dR/dh of the squeeze term at g
  std::vector<std::uint8_t> sticking_;       // per pair: in the solve as a sticking spring
  std::vector<Eigen::Vector3d> force_, torque_, rhs_linear_, rhs_angular_;  // per body
  std::vector<Eigen::Vector3d> predicted_angular_;  // per body: omega at the sub-step's end
  std::vector<double> values_before_;               // the pairs' histories, for a sub-step taken again
  std::vector<std::uint8_t> engaged_before_;
  bool implicit_ = false, implicit_friction_ = false;
  bool moving_height_ = false;  // the box's height follows an imposed pressure
  double tolerance_ = 1e-6;
  int max_iterations_ = 500;
  bool warm_start_ = true;
  int newton_iterations_ = 0;
  double newton_tolerance_ = 1e-3;
  double last_solve_dt_ = 0.0;  // 0 until the first solve
  double range_ = 0.0;
  bool adaptive_ = true, fail_on_overlap_ = true, capped_ = false;
  int substeps_ = 1, max_substeps_ = 1000;
  double gap_fraction_ = 0.1, stiffness_fraction_ = 0.2, friction_fraction_ = 0.6;
  double explicit_friction_substeps_ = 0.0;  // implicit_friction auto: its estimate (0 otherwise)
  std::string slots_text_;
};

}  // namespace contacts
}  // namespace oobleck
