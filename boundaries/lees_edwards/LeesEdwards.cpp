// Lees-Edwards planes (y faces, shear in x; Lees & Edwards 1972): the
// periodic image above moves at U = shear_rate L_y and is displaced by
// offset(t) = offset_0 + U t (mod L_x) (Domain::image_shift). Bodies crossing
// a plane reappear shifted, their velocity relative to the shear continuous
// (Domain::wrap). The fluid (Lorenz, Caiazzo & Hoekstra 2009, Wagner &
// Pagonabarraga 2002): the image row above is row 0 displaced by the offset
// d (below: row n_y - 1 displaced by -d), linearly interpolated in x, and
// Galilean-shifted to the image velocity +-U by
//   f_q <- f_q + f_q^eq(rho, u +- U e_x) - f_q^eq(rho, u).
#include <cmath>
#include <stdexcept>

#include "boundaries/Registration.hpp"
#include "framework/core/ConfigNode.hpp"
#include "framework/core/Domain.hpp"
#include "framework/fluid/Simd.hpp"

namespace oobleck {
namespace {

class LeesEdwards final : public BoundaryType {
 public:
  bool periodic() const override { return true; }
  bool sliding() const override { return true; }
  bool carries_shear() const override { return true; }
  void check(const Domain& domain, int axis, const ConfigNode& faces, const std::string& key) const override {
    if (axis != 1)
      faces.fail(key, "= 'lees_edwards' is for the y faces, which carry the shear's gradient.");
    if (!domain.face(0).periodic() || domain.face(0).sliding())
      faces.fail("x", "= '" + domain.face(0).name() +
                          "' cannot be combined with y: lees_edwards; the sheared direction x must be periodic.");
  }
};

using fluid::kParallelCells;
using fluid::Lattice;
using fluid::D3Q19;
using fluid::D3Q27;
using fluid::Stored;
using fluid::static_for;
using fluid::add_scaled;


/// The ghost rows y = `ghost` (x in [-h, n_x + h), z in [z0, z1)) of a
/// Lees-Edwards face from the image rows y = `image`: ghost x = -h + m is
/// the image at k0 + s + m (mod n_x), interpolated linearly, then shifted
/// by f^eq(rho, u + du e_x) - f^eq(rho, u) in the directions entering the
/// box (c_y = `inward`). One pass per cell, the lattice velocities as constants.
template <class P, class S>
void fill_sheared_rows(Lattice& lat, int ghost, int image, int inward, int z0, int z1, int k0, double s, double du) {
  constexpr int Q = S::Q;
  const int nx = lat.cells()[0], h = lat.halo();
  const int width = nx + 2 * h;  // a ghost row spans x in [-h, nx + h), contiguous in memory
  const Eigen::Vector3d F = lat.model().body_force;
  P* f = lat.current<P>();
  const std::size_t stride = lat.stride();
#pragma omp parallel for schedule(static) if ((z1 - z0) * width * Q > 16 * kParallelCells)
  for (int z = z0; z < z1; ++z) {
    const std::ptrdiff_t row_ghost = lat.index(-h, ghost, z), row_image = lat.index(0, image, z);
    int i0 = k0;
    for (int m = 0; m < width; ++m) {
      const int i1 = i0 + 1 == nx ? 0 : i0 + 1;
      double g[Q];
      double rho = 0.0, jx = 0.0, jy = 0.0, jz = 0.0;
      static_for<0, Q>([&](auto q_) {
        constexpr int q = decltype(q_)::value;
        const P* from = f + static_cast<std::size_t>(q) * stride + row_image;
        g[q] = (1.0 - s) * Stored<P>::value(from[i0], S::w[q]) + s * Stored<P>::value(from[i1], S::w[q]);
        rho += g[q];
        add_scaled<S::c[q][0]>(jx, g[q]);
        add_scaled<S::c[q][1]>(jy, g[q]);
        add_scaled<S::c[q][2]>(jz, g[q]);
      });
      // Post-collision momentum is rho u + F/2 under Guo forcing.
      const double ux = (jx - 0.5 * F.x()) / rho, uy = (jy - 0.5 * F.y()) / rho, uz = (jz - 0.5 * F.z()) / rho;
      static_for<0, Q>([&](auto q_) {
        constexpr int q = decltype(q_)::value;
        constexpr double cx = S::c[q][0], cy = S::c[q][1], cz = S::c[q][2];
        double value = g[q];
        if (S::c[q][1] == inward) {
          const double cu = cx * ux + cy * uy + cz * uz;
          const double cdu = cx * du;
          // f^eq(rho, u + du e_x) - f^eq(rho, u) of the second-order equilibrium.
          value += S::w[q] * rho * (3.0 * cdu + 4.5 * (2.0 * cu * cdu + cdu * cdu) - 1.5 * (2.0 * ux * du + du * du));
        }
        f[static_cast<std::size_t>(q) * stride + row_ghost + m] = Stored<P>::store(value, S::w[q]);
      });
      i0 = i1;
    }
  }
}

/// Both ghost rows of the y faces, z over the z halo when it is filled.
void fill_planes(Lattice& lat, const Domain& domain, double time, const std::array<bool, 3>& filled) {
  const int nx = lat.cells()[0], ny = lat.cells()[1], nz = lat.cells()[2];
  const int h = lat.halo();
  const int z0 = filled[2] ? -h : 0, z1 = nz + (filled[2] ? h : 0);
  const double offset = domain.image_shift(time);
  const double U = domain.image_velocity();

  for (int side = 0; side < 2; ++side) {
    // Above (side 1): the image of row 0, displaced by +offset and moving at +U;
    // below (side 0): the image of row n_y - 1, displaced by -offset, moving at -U.
    const double shift = side == 1 ? -offset : offset;
    const double du = side == 1 ? U : -U;
    const int inward = side == 1 ? -1 : 1;  // c_y of the directions entering the box
    // Ghost x = -h + m reads the image at x + shift = k0 + s + m (mod n_x).
    const double first = -h + shift;
    const double base = std::floor(first);
    const double s = first - base;
    const int k0 = static_cast<int>(((static_cast<long>(base) % nx) + nx) % nx);
    for (int layer = 1; layer <= h; ++layer) {
      const int ghost = side == 1 ? ny - 1 + layer : -layer;
      const int image = side == 1 ? layer - 1 : ny - layer;
      with_precision(lat.precision(), [&](auto v) {
        using P = decltype(v);
        switch (lat.stencil().q) {
          case D3Q19::Q:
            fill_sheared_rows<P, D3Q19>(lat, ghost, image, inward, z0, z1, k0, s, du);
            break;
          case D3Q27::Q:
            fill_sheared_rows<P, D3Q27>(lat, ghost, image, inward, z0, z1, k0, s, du);
            break;
          default:
            throw std::logic_error("lees_edwards: no halo fill for stencil " + lat.stencil().name);
        }
      });
    }
  }
}

class LeesEdwardsHalo final : public fluid::HaloRule {
 public:
  bool fills_ghosts() const override { return true; }
  void fill(Lattice& lat, const Domain& domain, int, double time, const std::array<bool, 3>& filled,
            const fluid::InwardDirections&) const override {
    fill_planes(lat, domain, time, filled);
  }
};

}  // namespace

OOBLECK_REGISTER_BOUNDARY("lees_edwards", LeesEdwards, LeesEdwardsHalo);

}  // namespace oobleck
