#pragma once
// coupling_nt: bodies and lattice fluid coupled by the Noble-Torczynski
// partially saturated method (DESIGN.md sec. 3; Noble & Torczynski 1998,
// operators of Owen, Leonardi & Feng 2011).
//
// couple_prepare: for every body (and its periodic / Lees-Edwards images) the
// solid fraction eps of each cell it touches (SolidFraction.hpp), the weight
//   B1 = eps,  or  B2 = eps (tau - 1/2) / ((1 - eps) + (tau - 1/2)),
// entered in the lattice's SolidCoverage (cell -> body, B_s; cells of several
// bodies list them in body order), and each body's rigid motion, from which
// the collision takes the solid velocity u_s = V + Omega x (x - X) at every
// cell. Each body keeps its covers (cell, weight) with the pose they were
// mapped at. With remap_distance > 0 a body is mapped again only once it has
// moved (or turned its spheres, or its Lees-Edwards image has slid) by more
// than that; it then leaves its old cells and enters its new ones (only
// those of its images, where only the offset slid), and in between nothing
// per cell changes. A cell's content depends only on the
// covers, never on their history: restarts stay bit for bit.
// couple_forces: the collision deposited, per thread and body, the momentum
// F handed to it and its first moment sum (x - X) (x) F (SolidExchange.hpp;
// in a cell of several bodies the exact share F_s = B_s (G - K u_s)); here
// they are added up into the body's force, torque (the antisymmetric part of
// the moment) and moment for the hydrodynamic stress.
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
  /// One cell of a body's current mapping: lattice index and B_s > 0.
  using Cover = fluid::CellCover;
  /// A body's covers, its own cells first (covers[0, own)) and then those of
  /// its images across the y faces, and the pose and Lees-Edwards offset they
  /// were computed at (the offset moves only the images); `fresh` holds the
  /// new covers of a remap until they replace the old, `fresh_own` its own.
  struct Mapping {
    std::vector<Cover> covers, fresh;
    std::size_t own = 0, fresh_own = 0;
    Eigen::Vector3d position = Eigen::Vector3d::Zero();
    Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();
    double offset = 0.0;
  };
  /// Displacement of a body's images -1, 0, +1 across the y faces at Lees-Edwards offset `offset`.
  static std::array<Eigen::Vector3d, 3> image_shifts(const Domain& domain, double offset);
  /// Refuses bodies whose cells would not all see the body's nearest image.
  void check_box(const ConfigNode& own, const Simulation& sim) const;
  /// Maps bodies that moved past remap_distance (all when `all`) and enters their covers.
  void map_bodies(Simulation& sim, bool all);
  /// The bodies marked in remapped_ leave their cells (only their images'
  /// with Remap::images), are mapped again (at their present pose, or at the
  /// one recorded in mapping_) and enter their new cells.
  void remap(Simulation& sim, bool at_present_pose);
  /// What a body needs mapped anew: nothing, only its images across the y
  /// faces (the Lees-Edwards offset slid), or all of it (it moved or turned).
  enum class Remap : char { none, images, whole };
  /// Recomputes body b's covers (only its images' with `images_only`) at its
  /// pose in mapping_[b] into mapping_[b].fresh (thread `me`'s scratch).
  void map_body(const Simulation& sim, std::size_t b, int me, bool images_only);
  Remap needs_remap(const Simulation& sim, std::size_t b, double offset) const;
  /// Each body's rigid motion for the next collision.
  void set_motions(Simulation& sim);
  void hand_out_forces(Simulation& sim);

  bool weighting_b2_ = true;
  fluid::SolidOperator operator_ = fluid::SolidOperator::sc1;
  int lines_ = 4;
  double tau_ = 1.0;
  double remap_distance_ = 0.0;
  bool restored_ = false;  // poses loaded from a checkpoint, covers not yet rebuilt
  std::vector<Mapping> mapping_;
  std::vector<Remap> remapped_;              // per body: what is mapped anew this step
  std::vector<std::int32_t> remapped_list_;  // the bodies mapped anew, in order
  std::vector<double> reach_;                // per body: largest distance of a sphere centre from the body's centre
  std::vector<double> extent_;               // per body: largest distance of a sphere surface from the body's centre
  std::vector<std::vector<Eigen::Vector3d>> scratch_;  // per thread: sphere centres of the body being mapped
  std::vector<std::vector<double>> fractions_;         // per thread: solid fractions of its bounding box
};

}  // namespace oobleck
