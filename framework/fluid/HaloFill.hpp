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
  /// The rules of `domain`'s boundary types; throws InputError when a face's
  /// type has no halo rule.
  HaloFill(const StencilTable& stencil, const Domain& domain);

  /// Fills the halo of lattice.current() for the state at lattice time `time`
  /// of `domain` (the one the rules were chosen for, whose shear may have changed).
  /// `x_wrapped`: the x ghosts of a periodic x axis are already filled
  /// (stream_collide with wrap_x), so only the other faces are.
  void operator()(Lattice& lattice, const Domain& domain, double time, bool x_wrapped = false) const;
  /// True when stream_collide may fill the x ghosts (x is periodic).
  bool sweep_wraps_x() const;

 private:
  InwardDirections inward_;  // [axis][low, high face]: directions entering the box
  std::array<const HaloRule*, 3> rules_{};
};

}  // namespace oobleck::fluid
