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
#include <memory>
#include <vector>

#include "framework/bodies/NeighbourList.hpp"
#include "framework/contacts/PairLaw.hpp"
#include "framework/core/Module.hpp"

namespace oobleck {

class Schema;

namespace contacts {

class PairPipeline final : public Module {
 public:
  static const Schema& schema();

  std::string_view name() const override { return "contacts"; }
  void configure(const ConfigNode& own, Simulation& sim) override;
  std::span<const Phase> phases() const override;
  void run(Phase phase, Simulation& sim) override;
  Access access() const override { return {{"bodies.pose"}, {"bodies.contact_load"}}; }
  std::string describe(Phase phase) const override;
  void archive(StateArchive& archive) override { list_->archive(archive); }

 private:
  /// The pairs' states at the start of the sub-step (states_), which serve
  /// the plan and the forces, and with `adaptive` the sub-step's length.
  void fill_and_plan(Simulation& sim, double t);
  /// Fills states[k] for pairs [first, first + states.size()) of the list at
  /// lattice time t, and their image velocities.
  void fill_states(const Simulation& sim, std::size_t first, std::span<PairState> states, double t);
  /// The shortest sub-step the pairs [first, first + states.size()) want.
  double shortest_wanted(const bodies::Bodies& b, std::size_t first, std::span<const PairState> states) const;
  void count_substeps(Simulation& sim);
  void evaluate(Simulation& sim);
  /// Second pass for an implicit lubrication law (PairLaw.hpp).
  void evaluate_implicit_lubrication(Simulation& sim);
  /// Adds each pair's load to its bodies' force and torque.
  void gather(Simulation& sim, std::span<const PairLoad> loads) const;

  static constexpr std::size_t kBatch = 64;
  /// Scratch for one batch, one per thread.
  struct Batch {
    std::array<PairState, kBatch> state;
    std::array<PairLoad, kBatch> lubrication, normal, friction;
    std::array<double, kBatch> normal_force, friction_normal_force;
    std::array<std::uint8_t, kBatch> frictional;
  };

  std::unique_ptr<bodies::NeighbourList> list_;
  std::vector<Batch> batches_;
  std::vector<PairState> states_;                // per pair, at the start of the sub-step
  std::vector<Eigen::Vector3d> image_velocity_;  // per pair: velocity of j's image (Lees-Edwards) over j's
  std::vector<PairLoad> lubrication_loads_;      // per pair, implicit pass
  std::vector<Eigen::Vector3d> predicted_;  // per body: held accelerations (plan), predicted velocities (implicit pass)
  std::vector<const PairLaw*> laws_;        // the filled slots with a range (for planning)
  double range_ = 0.0;
  bool adaptive_ = true, fail_on_overlap_ = true, capped_ = false;
  int substeps_ = 1, max_substeps_ = 1000;
  double gap_fraction_ = 0.1, stiffness_fraction_ = 0.2;
  std::string slots_text_;
};

}  // namespace contacts
}  // namespace oobleck
