// Walls: nothing crosses the faces. Along y they move at -+ shear_rate L_y / 2
// and carry the imposed shear. Bodies do not wrap through them (the packing
// keeps a sphere gap / 2 off a face). The fluid: half-way bounce-back at the
// face, moving walls after Ladd (1994):
//   f_q(x_f) = f*_qbar(x_f) + 6 w_q rho_0 c_q . u_wall,  rho_0 = 1,
// written for every link that crosses the faces, after the ghosts of the
// other axes are filled.
#include "boundaries/Registration.hpp"
#include "framework/core/Domain.hpp"

namespace oobleck {
namespace {

class Walls final : public BoundaryType {
 public:
  bool periodic() const override { return false; }
  bool carries_shear() const override { return true; }
  Eigen::Vector3d face_velocity(const Domain& domain, int axis, int side) const override {
    if (axis != 1) return Eigen::Vector3d::Zero();
    return {domain.shear_velocity(side == 0 ? 0.0 : domain.length().y()), 0.0, 0.0};
  }
};

using fluid::kParallelCells;
using fluid::Lattice;
using fluid::Plane;
using fluid::InwardDirections;
using fluid::Stored;
using fluid::index_at;
using fluid::opposite;

/// Half-way bounce-back of the directions entering the box through the walls normal to `axis`.
template <class P>
void bounce_back(Lattice& lat, int axis, const Plane& p, const InwardDirections& entering, const Domain& domain) {
  const auto& st = lat.stencil();
  const int n = lat.cells()[static_cast<std::size_t>(axis)];
  P* f = lat.current<P>();
  const std::size_t stride = lat.stride();
  for (int side = 0; side < 2; ++side) {
    const Eigen::Vector3d uw = domain.face_velocity(axis, side);
    const std::vector<int>& inward = entering[static_cast<std::size_t>(axis)][static_cast<std::size_t>(side)];
    const int layer = side == 0 ? 0 : n - 1;
#pragma omp parallel for schedule(static) if ((p.b1 - p.b0) * (p.a1 - p.a0) > kParallelCells)
    for (int j = p.b0; j < p.b1; ++j)
      for (int i = p.a0; i < p.a1; ++i) {
        const std::ptrdiff_t cell = index_at(lat, axis, layer, p, i, j);
        for (int q : inward) {
          const auto& c = st.c[static_cast<std::size_t>(q)];
          const double cu = c[0] * uw.x() + c[1] * uw.y() + c[2] * uw.z();
          const double w = st.w[static_cast<std::size_t>(q)];  // w_q = w_qbar
          f[static_cast<std::size_t>(q) * stride + cell - lat.offset(q)] = Stored<P>::store(
              Stored<P>::value(f[static_cast<std::size_t>(opposite(q)) * stride + cell], w) + 6.0 * w * cu, w);
        }
      }
  }
}

class WallsHalo final : public fluid::HaloRule {
 public:
  bool fills_ghosts() const override { return false; }
  void fill(Lattice& lat, const Domain& domain, int axis, double, const std::array<bool, 3>&,
            const InwardDirections& inward) const override {
    const Plane p = fluid::plane_of(lat, axis, {false, false, false});
    fluid::with_precision(lat.precision(), [&](auto v) { bounce_back<decltype(v)>(lat, axis, p, inward, domain); });
  }
};

}  // namespace

OOBLECK_REGISTER_BOUNDARY("walls", Walls, WallsHalo);

}  // namespace oobleck
