#pragma once
// How the fluid's halo is filled at the faces of one boundary type, so that
// the next pull sweep reads, for each interior cell, exactly the populations
// those faces send it. A rule registers under its boundary type's name
// (BoundaryType.hpp), beside the type in boundaries/<name>/. HaloFill runs
// the rules that fill ghost layers axis by axis (x, y, z), each over the
// halos of the axes filled before it, so edges and corners come out right,
// then the rules that write the links crossing their faces directly.
#include <array>
#include <cstddef>
#include <memory>
#include <string>
#include <vector>

#include "framework/fluid/Lattice.hpp"

namespace oobleck {
class Domain;
}

namespace oobleck::fluid {

/// Faces smaller than this are filled by one thread: forking costs more.
inline constexpr int kParallelCells = 2048;

/// [axis][low, high face]: the directions entering the box through that face.
using InwardDirections = std::array<std::array<std::vector<int>, 2>, 3>;

/// Index ranges of the two axes other than `axis`: with halos for axes
/// already filled, interior only for the others.
struct Plane {
  int a, b;            // the two other axes
  int a0, a1, b0, b1;  // [a0, a1) x [b0, b1)
};
Plane plane_of(const Lattice& lat, int axis, const std::array<bool, 3>& filled);
/// The cell at `coord` along `axis` and (i, j) along the plane's axes.
std::ptrdiff_t index_at(const Lattice& lat, int axis, int coord, const Plane& p, int i, int j);

class HaloRule {
 public:
  virtual ~HaloRule() = default;
  /// True: fills the ghost layers of its axis in the first pass; false: writes
  /// the links entering through its faces once every ghost layer is filled.
  virtual bool fills_ghosts() const = 0;
  /// The fused sweep may fill these ghosts itself along x (stream_collide's wrap_x).
  virtual bool sweep_may_wrap() const { return false; }
  /// Fills the halo of lattice.current() at the faces normal to `axis` for the
  /// state at lattice time `time`; `filled`: the axes whose ghosts are already filled.
  virtual void fill(Lattice& lattice, const Domain& domain, int axis, double time, const std::array<bool, 3>& filled,
                    const InwardDirections& inward) const = 0;
};

/// Halo rules by boundary type name.
class HaloRules {
 public:
  static HaloRules& instance();
  /// Adds a rule; a second under a taken name throws std::logic_error.
  void add(const std::string& name, std::unique_ptr<HaloRule> rule);
  const HaloRule* find(const std::string& name) const;

 private:
  std::vector<std::pair<std::string, std::unique_ptr<HaloRule>>> rules_;
};

}  // namespace oobleck::fluid
