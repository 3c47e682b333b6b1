#pragma once
// Filling the halo of current() so that the next pull sweep reads, for each
// interior cell, exactly the populations its boundaries send it: each axis's
// boundary type has a halo rule (HaloRule.hpp; periodic, Lees-Edwards and
// walls in boundaries/). Rules that fill ghost layers go first, in order
// x, y, z, each over the halos of the axes filled before it, so edges and
// corners come out right; rules that write the links crossing their faces
// directly (walls) go last.
#include <array>

#include "framework/core/Domain.hpp"
#include "framework/fluid/HaloRule.hpp"
#include "framework/fluid/Lattice.hpp"

namespace oobleck::fluid {

class HaloFill {
 public:
  /// Throws InputError when a face's boundary type has no halo rule.
  HaloFill(const StencilTable& stencil, Domain domain);

  /// Fills the halo of lattice.current() for the state at lattice time `time`.
  /// `x_wrapped`: the x ghosts of a periodic x axis are already filled
  /// (stream_collide with wrap_x), so only the other faces are.
  void operator()(Lattice& lattice, double time, bool x_wrapped = false) const;
  /// True when stream_collide may fill the x ghosts (x is periodic).
  bool sweep_wraps_x() const;

 private:
  Domain domain_;
  InwardDirections inward_;  // [axis][low, high face]: directions entering the box
  std::array<const HaloRule*, 3> rules_{};
};

}  // namespace oobleck::fluid
