#pragma once
// What the lattice needs from rigid bodies for the Noble-Torczynski partially
// saturated method (Noble & Torczynski, Int. J. Mod. Phys. C 9, 1189, 1998),
// and what it gives back, in the lattice's own index space.
//
// In: per cell, the solids covering it and their weights B_s; per solid, its
// rigid motion, u_s(x) = V + Omega x (x - X), X the nearest periodic (or
// Lees-Edwards) image of its centre. A cell covered by one solid holds that
// solid and B_s; a cell covered by several holds a SharedCell record listing
// them in solid order, so that its sums never depend on the order in which
// the solids were added or removed. The collision uses B = min(sum B_s, 1)
// and the mean u = sum B_s u_s / sum B_s.
//
// Out: per solid, the momentum the collision handed to it,
// F = -sum_q c_q B Omega^s_q, and its first moment sum (x - X) (x) F (whose
// antisymmetric part is the torque). The exchange is linear in the solid
// velocity, so in a shared cell solid s receives exactly
//   F_s = B_s (G - K u_s),  G = F / sum B_s + K u_mean,  K = k rho,
// k = 1 for SC1 and SC2, 2 for SC3; the F_s add up to F. Each thread of the
// sweep sums into its own loads, and only for the solids its cells touch
// (no atomics; fixed order at a fixed thread count); the coupling module
// adds them up.
//
// The coupling module fills the inputs and reads the outputs; the fluid's
// stream-collide sweep uses and writes them (SolidExchange.hpp), so neither
// module reaches into the other.
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <span>
#include <vector>

#include "framework/fluid/Collision.hpp"
#include "framework/fluid/Simd.hpp"

namespace oobleck::fluid {

/// Rigid motion of one solid, lattice units: u(x) = velocity + spin x (x - centre).
struct RigidMotion {
  double centre[3]{};
  double velocity[3]{};
  double spin[3]{};
};

/// What the collision handed to one solid: force F and its first moment,
/// moment[3 i + j] = sum over cells of (x - X)_i F_j.
struct SolidLoad {
  double force[3]{};
  double moment[9]{};
  /// Adds one cell's F at arm x - X.
  void add(const double arm[3], const double F[3]) {
    for (int j = 0; j < 3; ++j) {
      force[j] += F[j];
      for (int i = 0; i < 3; ++i) moment[3 * i + j] += arm[i] * F[j];
    }
  }
  /// Adds cells along x with arms (x_c - X, dy, dz), given their sum F_j and
  /// their sum (x_c - X) F_j.
  void add_along_x(const double F[3], const double xF[3], double dy, double dz) {
    for (int j = 0; j < 3; ++j) {
      force[j] += F[j];
      moment[j] += xF[j];
      moment[3 + j] += dy * F[j];
      moment[6 + j] += dz * F[j];
    }
  }
};

/// One thread's loads, kept only for the solids its share of the sweep
/// touched: room grows to the most it has needed, then nothing is allocated.
class LoadPool {
 public:
  void resize(std::size_t solids) { stamp_.assign(solids, 0), slot_.assign(solids, 0), sweep_ = 0; }
  /// Forgets the last sweep's loads.
  void begin() { ++sweep_, touched_.clear(); }
  /// Solid s's load in this sweep, zero at first touch.
  __attribute__((always_inline)) SolidLoad& operator[](std::int32_t s) {
    const auto i = static_cast<std::size_t>(s);
    if (stamp_[i] != sweep_) [[unlikely]]
      first_touch(s);
    return loads_[static_cast<std::size_t>(slot_[i])];
  }
  /// The solids touched in this sweep, in first-touch order, and the load of the k-th.
  std::span<const std::int32_t> touched() const { return touched_; }
  const SolidLoad& load(std::size_t k) const { return loads_[k]; }

 private:
  void first_touch(std::int32_t s);
  std::vector<std::uint32_t> stamp_;
  std::vector<std::int32_t> slot_;
  std::uint32_t sweep_ = 0;
  std::vector<std::int32_t> touched_;
  std::vector<SolidLoad> loads_;
};

/// A cell covered by several solids, in increasing solid order.
struct SharedCell {
  static constexpr int kMaxSolids = 8;
  int count = 0;
  std::int32_t solid[kMaxSolids]{};
  float weight[kMaxSolids]{};
  /// sum_s B_s, in solid order.
  double total() const {
    double t = 0.0;
    for (int k = 0; k < count; ++k) t += weight[k];
    return t;
  }
};

/// One cell a solid covers, and its weight B_s > 0 there.
struct CellCover {
  std::int32_t cell;
  float weight;
};

/// The solids of a pack of kPackWidth cells along x, as the sweep wants
/// them: the first kSolids solids met in the pack with their weight in each
/// lane (0 where they do not cover it), and the lanes (bit l: lane l) covered
/// by any other solid, which need a look of their own.
struct alignas(16) PackSolids {
  static constexpr int kSolids = 3;
  float weight[kSolids][kPackWidth]{};
  std::int32_t solid[kSolids]{};
  std::uint8_t count = 0;  // solids listed; 0: no lane is covered
  std::uint8_t others = 0;
};

class SolidCoverage {
 public:
  /// `cells` as the lattice's stride; `n` the interior cells per axis and
  /// which axes are periodic (the nearest image is used along those).
  SolidCoverage(std::size_t cells, std::array<int, 3> n, std::array<bool, 3> periodic, SolidOperator op);

  SolidOperator op() const { return op_; }

  // ---- per cell ----
  /// sum_s B_s (0 in pure fluid).
  const float* weight() const { return weight_.data(); }
  /// >= 0: the one solid covering the cell; < 0: shared cell -(1 + k). Meaningless where weight is 0.
  const std::int32_t* owner() const { return owner_.data(); }
  const SharedCell& shared(std::int32_t owner) const { return shared_[static_cast<std::size_t>(-1 - owner)]; }
  /// The pack of cells starting at array index i (a multiple of kPackWidth), as of the last refresh().
  const PackSolids& pack(std::ptrdiff_t i) const { return packs_[static_cast<std::size_t>(i / kPackWidth)]; }
  const PackSolids* packs() const { return packs_.data(); }
  /// Adds solid s with weight B_s > 0 to the cell (s must not cover it yet).
  void cover(std::ptrdiff_t cell, std::int32_t solid, float weight);
  /// Removes solid s from the cell.
  void uncover(std::ptrdiff_t cell, std::int32_t solid);
  /// A solid's cells, by solid.
  using CoversOf = std::function<std::span<const CellCover>(std::int32_t)>;
  /// For each of `solids` in turn, uncover() of the cells leaving(s), then
  /// cover() of the cells entering(s), and the packs it changed brought up
  /// to date. The cells are shared out among the threads in whole packs, each
  /// cell seeing the same steps in the same order as one by one; the next
  /// cells' lines are fetched while these are done.
  void replace(std::span<const std::int32_t> solids, const CoversOf& leaving, const CoversOf& entering);
  /// Removes every solid from every cell.
  void clear();
  /// Enters the covers of solids 0 .. n-1 (covers_of(s): solid s's) into the
  /// cleared coverage, the cells shared out among the threads in whole
  /// packs: each cell gets its solids in solid order, as by cover() one by one.
  void cover_all(std::size_t n, const std::function<std::span<const CellCover>(std::size_t)>& covers_of);
  /// Brings pack() up to date with the cells covered and uncovered since the last call.
  void refresh();

  // ---- per solid ----
  void resize_solids(std::size_t n, int threads);
  RigidMotion& motion(std::size_t s) { return motion_[s]; }
  const RigidMotion& motion(std::size_t s) const { return motion_[s]; }
  /// The Lees-Edwards state the images above (+) and below (-) are seen at.
  void set_lees_edwards(double offset, double velocity) { le_offset_ = offset, le_velocity_ = velocity; }

  /// Arm x - X from the nearest image of solid s to the centre of interior
  /// cell (x, y, z), and that image's velocity there.
  void arm_and_velocity(std::size_t s, double x, double y, double z, double arm[3], double u[3]) const {
    const RigidMotion& m = motion_[s];
    double dy = y + 0.5 - m.centre[1], dx = x + 0.5 - m.centre[0], dz = z + 0.5 - m.centre[2];
    double vx = m.velocity[0];
    if (periodic_[1] && std::abs(dy) > 0.5 * n_[1]) {
      const double image = dy > 0.0 ? 1.0 : -1.0;  // +1: the image above the box
      dy -= image * n_[1];
      dx -= image * le_offset_;
      vx += image * le_velocity_;
    }
    if (periodic_[0])
      while (std::abs(dx) > 0.5 * n_[0]) dx -= dx > 0.0 ? n_[0] : -n_[0];
    if (periodic_[2] && std::abs(dz) > 0.5 * n_[2]) dz -= dz > 0.0 ? n_[2] : -n_[2];
    arm[0] = dx, arm[1] = dy, arm[2] = dz;
    u[0] = vx + m.spin[1] * dz - m.spin[2] * dy;
    u[1] = m.velocity[1] + m.spin[2] * dx - m.spin[0] * dz;
    u[2] = m.velocity[2] + m.spin[0] * dy - m.spin[1] * dx;
  }
  /// B = min(sum B_s, 1) and the mean solid velocity of an interior cell (zero in fluid).
  double mean_velocity(std::ptrdiff_t cell, int x, int y, int z, double u[3]) const;
  /// Cells along `axis` where it is periodic, else 0.
  int periodic_span(int axis) const {
    return periodic_[static_cast<std::size_t>(axis)] ? n_[static_cast<std::size_t>(axis)] : 0;
  }
  double lees_edwards_offset() const { return le_offset_; }
  double lees_edwards_velocity() const { return le_velocity_; }

  // ---- out ----
  /// Thread t's loads; the sweep begins them, then adds.
  LoadPool& loads(int thread) { return loads_[static_cast<std::size_t>(thread)]; }
  const LoadPool& loads(int thread) const { return loads_[static_cast<std::size_t>(thread)]; }
  /// Threads that summed into their loads in the last sweep.
  int load_threads() const { return load_threads_; }
  void set_load_threads(int n) { load_threads_ = n; }

 private:
  std::size_t new_shared();
  /// Marks the cell's pack for refresh(), listing it in `stale` the first
  /// time, and fetches the pack's lines to be rewritten (they are out of
  /// cache after a sweep; the stores of the refresh waited on them).
  void touch(std::size_t cell, std::vector<std::int32_t>& stale) {
    const std::size_t p = cell / kPackWidth;
    if (stale_[p]) return;
    stale_[p] = 1, stale.push_back(static_cast<std::int32_t>(p));
    const char* line = reinterpret_cast<const char*>(&packs_[p]);
    __builtin_prefetch(line, 1), __builtin_prefetch(line + sizeof(PackSolids) - 1, 1);
  }
  void touch(std::size_t cell) { touch(cell, stale_list_); }
  /// Pack p from its cells (PackSolids), no longer stale.
  void refresh_pack(std::size_t p);
  struct EntryShare;
  /// Fetches what cover() and uncover() will read of cells[k + ahead] and,
  /// once its owner is in cache, the record of a shared cells[k + ahead / 2],
  /// where those are the thread's.
  void prefetch(std::span<const CellCover> cells, std::size_t k, const EntryShare& mine) const;
  /// Removes solid s from cell c (touched already), handing a record it no longer needs to free_record.
  template <class FreeRecord>
  void leave(std::size_t c, std::int32_t solid, FreeRecord free_record);
  /// Adds solid s to cell c (touched already); a cell it makes shared gets
  /// the record records[new_record()]. False if the cell is full.
  template <class NewRecord>
  bool enter(std::size_t c, std::int32_t solid, float weight, std::vector<SharedCell>& records, NewRecord new_record);
  /// One thread's part of cover_all() (the shared records it made, their
  /// cells) or of replace() (the records it may take, how many cells it
  /// enters), and of both: its cells [first, last), whole packs, so that it
  /// alone touches them, and the packs it touched.
  struct alignas(128) EntryShare {  // a line pair of its own: the threads write theirs at once
    std::vector<SharedCell> records;
    std::vector<std::size_t> cells;
    std::vector<std::size_t> free;
    std::size_t entering = 0;
    std::size_t first = 0, last = 0;
    std::vector<std::int32_t> stale;
    bool full = false;
    bool holds(std::size_t c) const { return c >= first && c < last; }
  };
  /// In a parallel region, on every thread: its share, emptied (its free records kept).
  EntryShare& begin_share();
  /// Refuses, if a thread found a cell covered by more solids than a record holds.
  void refuse_if_full() const;
  SolidOperator op_;
  std::array<int, 3> n_;
  std::array<bool, 3> periodic_;
  std::vector<float> weight_;
  std::vector<std::int32_t> owner_;
  std::vector<SharedCell> shared_;
  std::vector<std::size_t> free_;  // shared records no cell uses
  std::vector<PackSolids> packs_;
  std::vector<std::uint8_t> stale_;  // per pack: changed since the last refresh()
  std::vector<std::int32_t> stale_list_;
  std::vector<EntryShare> entry_shares_;
  std::vector<RigidMotion> motion_;
  std::vector<LoadPool> loads_;
  int load_threads_ = 0;
  double le_offset_ = 0.0, le_velocity_ = 0.0;
};

}  // namespace oobleck::fluid
