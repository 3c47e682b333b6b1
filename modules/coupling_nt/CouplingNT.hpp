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
// Each body keeps its covers (cell, weight) filed by z slab, with the pose
// they were mapped at. With remap_distance > 0 a body is mapped again only
// once it has moved (or turned its spheres, or its Lees-Edwards image has
// slid) by more than that; in between only the solid velocities are new.
// Mapping is parallel over bodies; summing into the lattice is parallel over
// slabs, each adding its bodies in index order (deterministic, no atomics).
// couple_forces: each body receives, from each of its cells,
//   F_s = B_s (G - K u_s),  G = F_cell / B + K u_mean,  K = k rho,
// k = 1 (SC1, SC2), 2 (SC3), with G and K stored by the collision
// (SolidCoverage.hpp): the exact share of the momentum F_cell the collision
// handed to the solids (the exchange is linear in u_s), the torque (x - X) x F_s and
// the first moment (x - X) (x) F_s for the hydrodynamic stress.
// Fluid and bodies exchange momentum exactly.
#include <Eigen/Core>
#include <Eigen/Geometry>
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
  void archive(StateArchive& archive) override;

 private:
  /// One cell of a body's current mapping, 16 bytes: the covers are streamed
  /// three times a step, so their size is their cost.
  struct Cover {
    std::int32_t cell;       // lattice index
    float weight;            // B_s
    std::int16_t corner[3];  // the cell's unwrapped lower corner, next to the body's image
    std::int8_t image;       // -1, 0, +1: which periodic image of the body (y faces)
    /// Cell centre minus `centre`, the centre of the body's image.
    Eigen::Vector3d arm(const Eigen::Vector3d& centre) const {
      return Eigen::Vector3d(corner[0] + 0.5, corner[1] + 0.5, corner[2] + 0.5) - centre;
    }
  };
  /// A body's covers, slab s in [slab_begin[s], slab_begin[s + 1]), and the
  /// pose and Lees-Edwards offset they were computed at.
  struct Mapping {
    std::vector<Cover> covers;
    std::vector<std::int32_t> slab_begin;
    Eigen::Vector3d position = Eigen::Vector3d::Zero();
    Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();
    double offset = 0.0;
  };
  /// Displacement of a body's images -1, 0, +1 across the y faces at Lees-Edwards offset `offset`.
  static std::array<Eigen::Vector3d, 3> image_shifts(const Domain& domain, double offset);
  /// Maps bodies that moved past remap_distance (all when `all`), then sums the coverage.
  void map_bodies(Simulation& sim, bool all);
  /// Recomputes body b's covers at its pose in mapping_[b] (thread `me`'s scratch).
  void map_body(const Simulation& sim, std::size_t b, int me);
  bool needs_remap(const Simulation& sim, std::size_t b, double offset) const;
  /// Zeroes the coverage of every cell the current covers touch.
  void clear_coverage(Simulation& sim);
  void sum_coverage(Simulation& sim);
  void hand_out_forces(Simulation& sim);

  bool weighting_b2_ = true;
  fluid::SolidOperator operator_ = fluid::SolidOperator::sc1;
  int lines_ = 4;
  double tau_ = 1.0;
  double remap_distance_ = 0.0;
  bool restored_ = false;  // poses loaded from a checkpoint, covers not yet rebuilt
  int slabs_ = 1;
  std::vector<Mapping> mapping_;
  std::vector<double> reach_;             // per body: largest distance of a sphere centre from the body's centre
  std::vector<double> extent_;            // per body: largest distance of a sphere surface from the body's centre
  std::vector<std::vector<Cover>> work_;  // per thread: covers of the body being mapped
  std::vector<std::vector<std::int32_t>> work_cursor_;  // per thread: next free place per slab
  std::vector<std::vector<Eigen::Vector3d>> scratch_;   // per thread: sphere centres of the body being mapped
  std::vector<std::vector<double>> fractions_;          // per thread: solid fractions of its bounding box
};

}  // namespace oobleck
