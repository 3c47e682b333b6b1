// Periodic faces: what leaves through one face enters through the opposite
// one. Bodies and pairs take the nearest image (Domain::wrap, separation);
// the fluid's ghosts are copies of the opposite face, as stored.
#include "boundaries/Registration.hpp"

namespace oobleck {
namespace {

class Periodic final : public BoundaryType {
 public:
  bool periodic() const override { return true; }
};

using fluid::InwardDirections;
using fluid::Lattice;
using fluid::Plane;
using fluid::index_at;
using fluid::kParallelCells;

/// Copies the ghosts of a periodic axis from the opposite face, as stored.
template <class P>
void copy_periodic(Lattice& lat, int axis, const Plane& p, const InwardDirections& entering) {
  const int n = lat.cells()[static_cast<std::size_t>(axis)];
  P* f = lat.current<P>();
  const std::size_t stride = lat.stride();
  for (int side = 0; side < 2; ++side) {
    const std::vector<int>& inward = entering[static_cast<std::size_t>(axis)][static_cast<std::size_t>(side)];
    for (int layer = 1; layer <= lat.halo(); ++layer) {
      const int ghost = side == 0 ? -layer : n - 1 + layer;
      const int image = side == 0 ? n - layer : layer - 1;
#pragma omp parallel for schedule(static) if ((p.b1 - p.b0) * (p.a1 - p.a0) > kParallelCells)
      for (int j = p.b0; j < p.b1; ++j)
        for (int i = p.a0; i < p.a1; ++i) {
          const std::ptrdiff_t g = index_at(lat, axis, ghost, p, i, j), s = index_at(lat, axis, image, p, i, j);
          for (int q : inward)
            f[static_cast<std::size_t>(q) * stride + g] = f[static_cast<std::size_t>(q) * stride + s];
        }
    }
  }
}

class PeriodicHalo final : public fluid::HaloRule {
 public:
  bool fills_ghosts() const override { return true; }
  bool sweep_may_wrap() const override { return true; }
  void fill(fluid::Lattice& lat, const Domain&, int axis, double, const std::array<bool, 3>& filled,
            const fluid::InwardDirections& inward) const override {
    const fluid::Plane p = fluid::plane_of(lat, axis, filled);
    fluid::with_precision(lat.precision(), [&](auto v) { copy_periodic<decltype(v)>(lat, axis, p, inward); });
  }
};

}  // namespace

OOBLECK_REGISTER_BOUNDARY("periodic", Periodic, PeriodicHalo);

}  // namespace oobleck
