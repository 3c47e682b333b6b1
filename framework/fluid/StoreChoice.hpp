#pragma once
// Whether the stream-collide sweep writes next() with streaming
// (non-temporal) stores. They save the write-allocate read, a third of the
// traffic, when the two buffers are not resident in the last-level cache,
// and evict useful lines when they are. The cache size the CPU reports does
// not say which: multi-die CPUs and virtual machines report a whole
// package's L3 (508 MB on a 2-core AMD EPYC guest, where streaming
// takes the 96 x 64 x 96 sweep from 3.0 to 2.0 ms). So lattices that would
// fit in kResident never stream, and larger ones time both kinds of store
// over their first sweeps and keep the faster. The choice changes no value.
#include <limits>

namespace oobleck::fluid {

class StoreChoice {
 public:
  /// `bytes`: both population buffers; `possible`: the rows allow aligned streaming stores.
  StoreChoice(double bytes, bool possible) : possible_(possible), decided_(possible && bytes > kResident ? -1 : 0) {}

  /// Settles the choice instead (benchmarks and tests that compare the two);
  /// streaming only where `possible`, else throws std::logic_error.
  void fix(bool streaming);

  /// For the coming sweep.
  bool streaming() const {
    if (decided_ >= 0) return decided_ == 1;
    return sweeps_ >= kWarmUp && (sweeps_ - kWarmUp) % 2 == 1;
  }
  /// The coming sweep took `seconds`.
  void record(double seconds);

 private:
  static constexpr double kResident = 16.0 * (1 << 20);  // buffers this small stay in any current L3
  static constexpr int kWarmUp = 2;                      // first sweeps also fault pages in: not timed
  static constexpr int kTrials = 6;                      // then each kind three times, the best counts
  bool possible_;
  int decided_;  // -1 still timing, 0 plain, 1 streaming
  int sweeps_ = 0;
  double best_[2] = {std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity()};
};

}  // namespace oobleck::fluid
