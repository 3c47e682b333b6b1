#pragma once
// What the lattice needs from rigid bodies for the Noble-Torczynski partially
// saturated method (Noble & Torczynski, Int. J. Mod. Phys. C 9, 1189, 1998),
// per cell, in the lattice's own index space: the weight B = sum_s B_s of the
// solid term and the weighted velocity sum_s B_s u_s of the solids covering
// the cell (the collision uses min(B, 1) and the mean u_s = sum B_s u_s / B);
// and what the collision gives back so that the solids can share out the
// momentum it handed to them, F = -sum_q c_q B Omega^s_q, exactly. The
// exchange is linear in the solid velocity, so solid s (weight B_s, velocity
// u_s at the cell) receives
//   F_s = B_s (G - K u_s),  G = F / B + K u_mean,  K = k rho,
// with k = 1 for SC1 and SC2, 2 for SC3; the F_s add up to F. The collision
// stores G and K, so that sharing out reads four numbers per cell. The
// coupling module fills the inputs and reads the outputs; the fluid's
// stream-collide sweep uses and writes them (Collision.hpp), so neither
// module reaches into the other.
#include <cstddef>
#include <memory>

namespace oobleck::fluid {

/// The solid collision operators of Owen, Leonardi & Feng (Int. J. Numer.
/// Meth. Eng. 87, 66, 2011), eqs. 28, 29 and 33.
enum class SolidOperator { sc1, sc2, sc3 };

class SolidCoverage {
 public:
  SolidCoverage(std::size_t cells, SolidOperator op);

  SolidOperator op() const { return op_; }
  double* weight() { return data_.get(); }                                           // B, 0 in pure fluid
  double* weighted_velocity(int axis) { return data_.get() + (1 + axis) * cells_; }  // sum of B_s u_s
  double* share(int axis) { return data_.get() + (4 + axis) * cells_; }              // G, last sweep
  double* share_rate() { return data_.get() + 7 * cells_; }                          // K, last sweep
  const double* weight() const { return data_.get(); }
  const double* weighted_velocity(int axis) const { return data_.get() + (1 + axis) * cells_; }
  const double* share(int axis) const { return data_.get() + (4 + axis) * cells_; }
  const double* share_rate() const { return data_.get() + 7 * cells_; }

 private:
  struct Free {
    void operator()(double* p) const;
  };
  std::size_t cells_;
  SolidOperator op_;
  std::unique_ptr<double[], Free> data_;
};

}  // namespace oobleck::fluid
