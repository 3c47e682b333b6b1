#pragma once
// coupling_nt: bodies and lattice fluid coupled by the Noble-Torczynski
// partially saturated method (DESIGN.md sec. 3; Noble & Torczynski 1998,
// operators of Owen, Leonardi & Feng 2011).
//
// couple_prepare: for every body (and its periodic / Lees-Edwards images) the
// solid fraction eps of each cell it touches (SolidFraction.hpp), the weight
//   B1 = eps,  or  B2 = eps (tau - 1/2) / ((1 - eps) + (tau - 1/2)),
// and the body's velocity at the cell centre, u_s = V + Omega x (x - X).
// Cells covered by several bodies take B = sum B_s and the B-weighted mean
// u_s; the lattice's collision then applies the solid term (Collision.hpp).
// Mapping is parallel over bodies; each thread files its cells by z slab, so
// that summing into the lattice is parallel over slabs without atomics.
// couple_forces: each body receives, from each of its cells,
//   F_s = B_s (G - K u_s),  G = F_cell / B + K u_mean,  K = k rho,
// k = 1 (SC1, SC2), 2 (SC3), with G and K stored by the collision
// (SolidCoverage.hpp): the exact share of the momentum F_cell the collision
// handed to the solids (the exchange is linear in u_s), the torque (x - X) x F_s and
// the first moment (x - X) (x) F_s for the hydrodynamic stress.
// Fluid and bodies exchange momentum exactly.
#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "framework/core/Domain.hpp"
#include "framework/core/Module.hpp"
#include "framework/fluid/SolidCoverage.hpp"

namespace oobleck {

class CouplingNT final : public Module {
 public:
  static const Schema& schema();

  std::string_view name() const override { return "coupling_nt"; }
  void configure(const ConfigNode& own, Simulation& sim) override;
  std::span<const Phase> phases() const override;
  void run(Phase phase, Simulation& sim) override;
  Access access() const override {
    return {{"bodies.pose", "lattice.solid_force"}, {"lattice.solid", "bodies.fluid_load"}};
  }
  Requirements requirements() const override { return {{"lattice.populations", "bodies.pose"}}; }
  std::string describe(Phase phase) const override;

 private:
  /// One (cell, body) pair of the current mapping, 20 bytes: the mapping
  /// is streamed three times a step, so its size is its cost.
  struct Cover {
    std::int32_t cell;  // lattice index
    std::int32_t body;
    float weight;            // B_s
    std::int16_t corner[3];  // the cell's unwrapped lower corner, next to the body's image
    std::int8_t image;       // -1, 0, +1: which periodic image of the body (y faces)
    /// Cell centre minus `centre`, the centre of the body's image.
    Eigen::Vector3d arm(const Eigen::Vector3d& centre) const {
      return Eigen::Vector3d(corner[0] + 0.5, corner[1] + 0.5, corner[2] + 0.5) - centre;
    }
  };
  /// Displacement of a body's images -1, 0, +1 across the y faces at lattice time t.
  static std::array<Eigen::Vector3d, 3> image_shifts(const Domain& domain, double t);
  void map_bodies(Simulation& sim);
  void hand_out_forces(Simulation& sim);
  /// Covers found by mapping thread m for cells in z slab s: bins_[m * threads_ + s].
  std::vector<Cover>& bin(int mapper, int slab) { return bins_[static_cast<std::size_t>(mapper * threads_ + slab)]; }

  bool weighting_b2_ = true;
  fluid::SolidOperator operator_ = fluid::SolidOperator::sc1;
  int lines_ = 4;
  double tau_ = 1.0;
  int threads_ = 1;
  std::vector<std::vector<Cover>> bins_;
  std::vector<std::vector<Eigen::Vector3d>> scratch_;  // per thread: sphere centres of the body being mapped
  std::vector<std::vector<double>> fractions_;         // per thread: solid fractions of its bounding box
};

}  // namespace oobleck
