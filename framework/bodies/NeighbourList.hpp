#pragma once
// Pairs of spheres of different bodies that may interact: linked cells with a
// Verlet skin (Allen & Tildesley, Computer Simulation of Liquids, sec. 5.3),
// aware of periodic and Lees-Edwards images.
//
// A pair is listed when the surface gap of its nearest images is below
// range + skin. The list stays valid until some sphere has moved by more
// than half the skin (or grown by it), counting across a Lees-Edwards plane
// the drift of the image offset since the build, and in a box whose height
// follows an imposed pressure the change of that height; needs_rebuild() tells. Forces are evaluated
// on the listed pairs with Domain::separation at the current time. The cost
// of a build is linear in the number of spheres.
#include <Eigen/Core>
#include <array>
#include <utility>
#include <vector>

#include "framework/bodies/Bodies.hpp"
#include "framework/core/Domain.hpp"

namespace oobleck {
class StateArchive;
}

namespace oobleck::bodies {

class NeighbourList {
 public:
  /// `range`: the largest surface gap at which any pair law acts.
  NeighbourList(double range, double skin) : range_(range), skin_(skin) {}

  void build(const Bodies& bodies, const Domain& domain, double time);
  bool needs_rebuild(const Bodies& bodies, const Domain& domain, double time) const;
  /// Rebuilds when needed; returns true if it did.
  bool update(const Bodies& bodies, const Domain& domain, double time);

  /// Sphere index pairs (i < j) of different bodies.
  const std::vector<std::pair<int, int>>& pairs() const { return pairs_; }
  long builds() const { return builds_; }
  /// Saves or restores the list and the state it was built from (checkpoints).
  /// `height`: the box's height changes (an imposed pressure), so the list keeps the one it was built at.
  void archive(StateArchive& archive, bool height = false);
  double range() const { return range_; }
  double skin() const { return skin_; }

 private:

  double range_, skin_;
  std::vector<std::pair<int, int>> pairs_;
  std::vector<Eigen::Vector3d> built_at_;  // sphere positions at the last build
  std::vector<double> built_radius_;       // and radii (compression grows them)
  double built_offset_ = 0.0;
  double built_height_ = 0.0;
  long builds_ = 0;
  // linked cells, kept between builds so that rebuilding does not allocate
  std::vector<int> head_, next_;
  std::vector<std::array<int, 3>> home_;
};

}  // namespace oobleck::bodies
