#pragma once
// The sweep's side of the solid coverage (SolidCoverage.hpp), for one pack of
// cells side by side in x (T = Pack) or one cell (T = double): before the
// collision, each lane's weight B and mean solid velocity; after it, the
// momentum F each lane handed over, deposited with its first moment
// (x - X) (x) F on the solid covering that lane.
// A pack takes the first few solids met in it (PackSolids) with their
// weights per lane, works out the arms to their nearest images and their
// velocities u_s = V + Omega x (x - X) lane-parallel (the arm changes only in
// x along the pack), the mean B-weighted velocity, and after the collision
// the exact shares F_k = B_k (G - K u_k), the first solid taking F minus the
// others; each solid's shares and their moments are summed over the lanes
// together (lane_sums, Simd.hpp) and added to its load, twelve numbers. The
// rare lanes of yet another solid go lane by lane.
#include <cstdint>
#include <type_traits>

#include "framework/fluid/Collision.hpp"
#include "framework/fluid/SolidCoverage.hpp"

namespace oobleck::fluid {

/// Solid s of the shared cell `owner` at interior cell (x, y, z) receives
/// F_s = B_s (G - K u_s), G = F / sum B_s + K u_mean, K = k rho (k = 2 for
/// SC3, else 1), with the cell's F, u_mean and rho; the F_s add up to F.
template <SolidOperator Solid>
inline void share_out(const SolidCoverage& coverage, LoadPool& loads, std::int32_t owner, int x, int y, int z,
                      const double F[3], const double u_mean[3], double rho) {
  const SharedCell& record = coverage.shared(owner);
  const double total = record.total(), K = (Solid == SolidOperator::sc3 ? 2.0 : 1.0) * rho;
  double G[3];
  for (int a = 0; a < 3; ++a) G[a] = F[a] / total + K * u_mean[a];
  for (int k = 0; k < record.count; ++k) {
    double arm[3], u[3], Fs[3];
    coverage.arm_and_velocity(static_cast<std::size_t>(record.solid[k]), x, y, z, arm, u);
    for (int a = 0; a < 3; ++a) Fs[a] = record.weight[k] * (G[a] - K * u[a]);
    loads[record.solid[k]].add(arm, Fs);
  }
}

/// The momentum F that covered interior cell (x, y, z), array index i,
/// handed over, deposited on its one solid or shared out among several.
template <SolidOperator Solid>
inline void deposit_cell(const SolidCoverage& coverage, LoadPool& loads, std::ptrdiff_t i, int x, int y, int z,
                         const double F[3], const double u_mean[3], double rho) {
  const std::int32_t owner = coverage.owner()[i];
  if (owner < 0) return share_out<Solid>(coverage, loads, owner, x, y, z, F, u_mean, rho);
  double arm[3], u[3];
  coverage.arm_and_velocity(static_cast<std::size_t>(owner), x, y, z, arm, u);
  loads[owner].add(arm, F);
}

template <class T, SolidOperator Solid>
class SolidExchange;

/// One cell.
template <SolidOperator Solid>
class SolidExchange<double, Solid> {
 public:
  /// False when the cell is pure fluid.
  bool gather(const SolidCoverage& coverage, std::ptrdiff_t i, int x, int y, int z, SolidCell<double>& cell) const {
    if (coverage.weight()[i] == 0.0f) return false;
    double u[3];
    cell.weight = coverage.mean_velocity(i, x, y, z, u);
    cell.ux = u[0], cell.uy = u[1], cell.uz = u[2];
    return true;
  }

  void deposit(const SolidCoverage& coverage, std::ptrdiff_t i, int x, int y, int z, const SolidCell<double>& cell,
               LoadPool& loads) const {
    const double F[3] = {cell.fx, cell.fy, cell.fz}, u[3] = {cell.ux, cell.uy, cell.uz};
    deposit_cell<Solid>(coverage, loads, i, x, y, z, F, u, cell.rho);
  }
};

/// A pack of kPackWidth cells along x.
template <SolidOperator Solid>
class SolidExchange<Pack, Solid> {
  static constexpr int W = kPackWidth;
  using Mask = decltype(Pack{} < Pack{});

 public:
  /// False when no lane is covered.
  __attribute__((always_inline)) bool gather(const SolidCoverage& coverage, std::ptrdiff_t i, int x, int y, int z,
                                             SolidCell<Pack>& cell) {
    pack_ = &coverage.pack(i);
    const int n = pack_->count;
    if (n == 0) return false;
    for (int k = 0; k < n; ++k) {
      weight_[k] = widen(pack_->weight[k]);
      rigid(coverage, k, x, y, z);
    }
    if (n == 1) {
      cell.weight = weight_[0];
      cell.ux = velocity(0, 0), cell.uy = velocity(0, 1), cell.uz = velocity(0, 2);
    } else {
      // The B-weighted mean velocity, where the solids share a lane.
      Pack total = weight_[0],
           sum[3] = {weight_[0] * velocity(0, 0), weight_[0] * velocity(0, 1), weight_[0] * velocity(0, 2)};
      for (int k = 1; k < n; ++k) {
        total += weight_[k];
        for (int a = 0; a < 3; ++a) sum[a] += weight_[k] * velocity(k, a);
      }
      inverse_ = total > 0.0 ? 1.0 / total : Pack{};
      cell.weight = total < 1.0 ? total : Pack{} + 1.0;
      cell.ux = sum[0] * inverse_, cell.uy = sum[1] * inverse_, cell.uz = sum[2] * inverse_;
    }
    // Lanes of any other solid, one by one.
    for (unsigned bits = pack_->others; bits != 0; bits &= bits - 1) {
      const int l = __builtin_ctz(bits);
      double u[3];
      cell.weight[l] = coverage.mean_velocity(i + l, x + l, y, z, u);
      cell.ux[l] = u[0], cell.uy[l] = u[1], cell.uz[l] = u[2];
    }
    return true;
  }

  __attribute__((always_inline)) void deposit(const SolidCoverage& coverage, std::ptrdiff_t i, int x, int y, int z,
                                              const SolidCell<Pack>& cell, LoadPool& loads) const {
    Pack F[3] = {cell.fx, cell.fy, cell.fz};
    for (unsigned bits = pack_->others; bits != 0; bits &= bits - 1) {
      const int l = __builtin_ctz(bits);
      const double Fl[3] = {F[0][l], F[1][l], F[2][l]}, u[3] = {cell.ux[l], cell.uy[l], cell.uz[l]};
      deposit_cell<Solid>(coverage, loads, i + l, x + l, y, z, Fl, u, cell.rho[l]);
      F[0][l] = F[1][l] = F[2][l] = 0.0;
    }
    // F_k = B_k (G - K u_k), G = F / sum B + K u_mean, for all but the first solid, which takes the rest.
    const Pack K = (Solid == SolidOperator::sc3 ? 2.0 : 1.0) * cell.rho;
    const Pack G[3] = {F[0] * inverse_ + K * cell.ux, F[1] * inverse_ + K * cell.uy, F[2] * inverse_ + K * cell.uz};
    for (int k = 1; k < pack_->count; ++k) {
      Pack Fk[3];
      for (int a = 0; a < 3; ++a) {
        Fk[a] = weight_[k] * (G[a] - K * velocity(k, a));
        F[a] -= Fk[a];
      }
      add(loads[pack_->solid[k]], rigid_[k], Fk);
    }
    add(loads[pack_->solid[0]], rigid_[0], F);
  }

 private:
  /// Arms from solid k's nearest image to the lanes' centres and its
  /// velocity there (SolidCoverage::arm_and_velocity, lane-parallel; right
  /// in the lanes the solid covers).
  __attribute__((always_inline)) void rigid(const SolidCoverage& coverage, int k, int x, int y, int z) {
    const RigidMotion& m = coverage.motion(static_cast<std::size_t>(pack_->solid[k]));
    double dx = x + 0.5 - m.centre[0], dy = y + 0.5 - m.centre[1], dz = z + 0.5 - m.centre[2], vx = m.velocity[0];
    if (const double n = coverage.periodic_span(1); n > 0.0 && std::abs(dy) > 0.5 * n) {
      const double image = dy > 0.0 ? 1.0 : -1.0;  // +1: the image above
      dy -= image * n;
      dx -= image * coverage.lees_edwards_offset();
      vx += image * coverage.lees_edwards_velocity();
    }
    if (const double n = coverage.periodic_span(2); n > 0.0 && std::abs(dz) > 0.5 * n) dz -= dz > 0.0 ? n : -n;
    Pack ax;
    if (const double n = coverage.periodic_span(0); n > 0.0) {
      while (dx > 0.5 * n) dx -= n;  // lane 0 in (-n/2, n/2], then lanes past n/2 one period back
      while (dx <= -0.5 * n) dx += n;
      ax = lane_numbers() + dx;
      if (dx + (W - 1) > 0.5 * n) ax -= ax > 0.5 * n ? Pack{} + n : Pack{};
    } else {
      ax = lane_numbers() + dx;
    }
    Rigid& r = rigid_[k];
    r.ax = ax, r.dy = dy, r.dz = dz;
    r.ux = vx + m.spin[1] * dz - m.spin[2] * dy;
    r.uy = (m.velocity[1] - m.spin[0] * dz) + m.spin[2] * ax;
    r.uz = (m.velocity[2] + m.spin[0] * dy) - m.spin[1] * ax;
  }
  /// Solid k's arm and velocity at the lanes: along the pack only the arm's
  /// x and the velocity's y and z change, the rest are kept as numbers.
  struct Rigid {
    Pack ax, uy, uz;
    double dy, dz, ux;
  };
  Pack velocity(int k, int a) const { return a == 0 ? Pack{} + rigid_[k].ux : a == 1 ? rigid_[k].uy : rigid_[k].uz; }
  /// The lanes' F and moment (x - X) (x) F, added to a solid's load.
  __attribute__((always_inline)) static void add(SolidLoad& into, const Rigid& r, const Pack F[3]) {
    const Pack terms[6] = {F[0], F[1], F[2], r.ax * F[0], r.ax * F[1], r.ax * F[2]};
    const std::array<double, 6> s = lane_sums(terms);
    into.add_along_x(&s[0], &s[3], r.dy, r.dz);
  }

  static constexpr int kSolids = PackSolids::kSolids;
  const PackSolids* pack_ = nullptr;
  Pack weight_[kSolids], inverse_;
  Rigid rigid_[kSolids];
};

}  // namespace oobleck::fluid
