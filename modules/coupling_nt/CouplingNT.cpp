#include "modules/coupling_nt/CouplingNT.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "framework/core/ConfigNode.hpp"
#include "framework/core/Registry.hpp"
#include "framework/core/Simulation.hpp"
#include "framework/core/Threads.hpp"
#include "framework/fluid/Fields.hpp"
#include "modules/coupling_nt/SolidFraction.hpp"

namespace oobleck {

OOBLECK_REGISTER_MODULE("coupling_nt", CouplingNT);

const Schema& CouplingNT::schema() {
  static const Schema s = [] {
    Schema s(
        "Noble-Torczynski partially saturated coupling of bodies and lattice fluid: solid fraction per cell, the "
        "solid collision term, and the hydrodynamic force and torque on each body.");
    s.choice("weighting", {"B1", "B2"}, "B1 = eps; B2 = eps (tau - 1/2) / ((1 - eps) + (tau - 1/2))").fallback("B2");
    s.choice("operator", {"SC1", "SC2", "SC3"},
             "solid collision operator of Owen et al. (2011): SC1 (Noble-Torczynski), SC2 (superposition), SC3 "
             "(fixed bodies only: a free, neutrally buoyant body goes unstable with it)")
        .fallback("SC1");
    s.integer("lines", "sub-cell lines per axis on cells the surface cuts (exact along each line)")
        .fallback("4")
        .at_least(1);
    return s;
  }();
  return s;
}

namespace {
constexpr Phase kPhases[] = {Phase::couple_prepare, Phase::couple_forces};

}  // namespace

std::span<const Phase> CouplingNT::phases() const { return kPhases; }

void CouplingNT::configure(const ConfigNode& own, Simulation& sim) {
  if (!sim.has_lattice()) own.fail("", "couples bodies to a lattice fluid, but the scenario has none (add fluid_lbm).");
  if (sim.bodies().empty()) own.fail("", "couples bodies to the fluid, but the scenario has none (add shape_clumps).");
  weighting_b2_ = own.text("weighting") == "B2";
  const std::string op = own.text("operator");
  operator_ = op == "SC1"   ? fluid::SolidOperator::sc1
              : op == "SC2" ? fluid::SolidOperator::sc2
                            : fluid::SolidOperator::sc3;
  lines_ = static_cast<int>(own.integer("lines"));
  tau_ = sim.units().tau();
  threads_ = thread_count();
  bins_.assign(static_cast<std::size_t>(threads_ * threads_), {});
  scratch_.assign(static_cast<std::size_t>(threads_), {});
  fractions_.assign(static_cast<std::size_t>(threads_), {});
  fluid::Lattice& lat = sim.lattice();
  lat.enable_solid(operator_);
  map_bodies(sim);  // the state at t = 0, before the first collision
  // The fluid in a covered cell starts moving with the solid there (as in
  // waLBerla's initializeDomainForPSM): u = (1 - B) u_fluid + B u_s.
  const fluid::SolidCoverage& cover = *lat.solid();
  for (const auto& list : bins_)
    for (const Cover& c : list) {
      const double B = std::min(cover.weight()[c.cell], 1.0);
      const Eigen::Vector3d solid =
          Eigen::Vector3d(cover.weighted_velocity(0)[c.cell], cover.weighted_velocity(1)[c.cell],
                          cover.weighted_velocity(2)[c.cell]) /
          cover.weight()[c.cell];
      double rho = 1.0;
      Eigen::Vector3d u;
      fluid::cell_state(lat, c.cell, rho, u);
      fluid::set_cell_equilibrium(lat, c.cell, rho, (1.0 - B) * u + B * solid);
    }
}

void CouplingNT::run(Phase phase, Simulation& sim) {
  if (phase == Phase::couple_prepare)
    map_bodies(sim);
  else
    hand_out_forces(sim);
}

namespace {

/// Velocity of body b's image (its velocity shifted by +-U across a Lees-Edwards plane).
Eigen::Vector3d image_velocity(const bodies::Bodies& b, std::size_t body, int image, const Domain& domain) {
  Eigen::Vector3d v = b.velocity[body];
  if (image != 0 && domain.boundary(1) == Boundary::lees_edwards) v.x() += image * domain.lees_edwards_velocity();
  return v;
}

}  // namespace

void CouplingNT::map_bodies(Simulation& sim) {
  const bodies::Bodies& b = sim.bodies();
  const Domain& domain = sim.domain();
  fluid::Lattice& lat = sim.lattice();
  fluid::SolidCoverage& coverage = *lat.solid();
  double* B = coverage.weight();
  double* Bu[3] = {coverage.weighted_velocity(0), coverage.weighted_velocity(1), coverage.weighted_velocity(2)};
  const auto [nx, ny, nz] = lat.cells();
  const double t = sim.clock().time();
  const bool periodic_y = domain.boundary(1) != Boundary::walls;
  const auto shifts = image_shifts(domain, t);
  const int T = threads_;

#pragma omp parallel num_threads(T)
  {
    const int me = thread_id(), team = team_size();  // the team may be smaller than asked
    // Forget the last mapping: each thread clears the cells of its slabs.
    for (int slab = me; slab < T; slab += team)
      for (int m = 0; m < T; ++m)
        for (const Cover& c : bin(m, slab)) B[c.cell] = Bu[0][c.cell] = Bu[1][c.cell] = Bu[2][c.cell] = 0.0;
#pragma omp barrier
#pragma omp for schedule(static)
    for (int m = 0; m < T; ++m)
      for (int s = 0; s < T; ++s) bin(m, s).clear();
    std::vector<Eigen::Vector3d>& centres = scratch_[static_cast<std::size_t>(me)];
    // Static: which thread maps a body, and so the order in which bodies sharing
    // a cell add to it, must not change from run to run (restarts are bit for bit).
    // Dealt out one at a time: bodies next to a y face map an image too, and the
    // packing lists them by position, so contiguous blocks would not balance.
#pragma omp for schedule(static, 1)
    for (std::ptrdiff_t bi = 0; bi < static_cast<std::ptrdiff_t>(b.size()); ++bi) {
      const auto body = static_cast<std::size_t>(bi);
      const int first = b.first_sphere[body], count = b.number_of_spheres[body];
      const std::span<const double> radii(b.radius.data() + first, static_cast<std::size_t>(count));
      // The body itself and, through a periodic or Lees-Edwards y face, its image above or below.
      for (int image = -1; image <= 1; ++image) {
        if (image != 0 && !periodic_y) continue;
        const Eigen::Vector3d& shift = shifts[static_cast<std::size_t>(image + 1)];
        centres.clear();
        Eigen::Vector3d lo = Eigen::Vector3d::Constant(1e300), hi = Eigen::Vector3d::Constant(-1e300);
        for (int s = 0; s < count; ++s) {
          centres.push_back(b.sphere_position[static_cast<std::size_t>(first + s)] + shift);
          lo = lo.cwiseMin(centres.back() - Eigen::Vector3d::Constant(radii[static_cast<std::size_t>(s)]));
          hi = hi.cwiseMax(centres.back() + Eigen::Vector3d::Constant(radii[static_cast<std::size_t>(s)]));
        }
        const int y0 = std::max(0, static_cast<int>(std::floor(lo.y())));
        const int y1 = std::min(ny - 1, static_cast<int>(std::floor(hi.y())));
        if (y0 > y1) continue;
        const int x0 = static_cast<int>(std::floor(lo.x())), x1 = static_cast<int>(std::floor(hi.x()));
        const int z0 = static_cast<int>(std::floor(lo.z())), z1 = static_cast<int>(std::floor(hi.z()));
        const Eigen::Vector3i box_lo(x0, y0, z0), box(x1 - x0 + 1, y1 - y0 + 1, z1 - z0 + 1);
        std::vector<double>& eps_box = fractions_[static_cast<std::size_t>(me)];
        eps_box.resize(static_cast<std::size_t>(box.prod()));
        solid_fractions(box_lo, box, centres, radii, lines_, eps_box);
        const double* eps_at = eps_box.data();
        for (int z = z0; z <= z1; ++z) {
          const int wz = ((z % nz) + nz) % nz, slab = wz * T / nz;
          const bool outside_z = domain.boundary(2) == Boundary::walls && (z < 0 || z >= nz);
          for (int y = y0; y <= y1; ++y)
            for (int x = x0; x <= x1; ++x) {
              const double eps = *eps_at++;
              if (eps <= 0.0 || outside_z) continue;
              if (domain.boundary(0) == Boundary::walls && (x < 0 || x >= nx)) continue;
              const double weight = weighting_b2_ ? eps * (tau_ - 0.5) / ((1.0 - eps) + (tau_ - 0.5)) : eps;
              const int wx = ((x % nx) + nx) % nx;
              bin(me, slab).push_back(
                  {static_cast<std::int32_t>(lat.index(wx, y, wz)),
                   static_cast<std::int32_t>(bi),
                   static_cast<float>(weight),
                   {static_cast<std::int16_t>(x), static_cast<std::int16_t>(y), static_cast<std::int16_t>(z)},
                   static_cast<std::int8_t>(image)});
            }
        }
      }
    }
    // Sum this mapping into the lattice's coverage, slab by slab.
    for (int slab = me; slab < T; slab += team)
      for (int m = 0; m < T; ++m)
        for (const Cover& c : bin(m, slab)) {
          const auto body = static_cast<std::size_t>(c.body);
          const Eigen::Vector3d arm = c.arm(b.position[body] + shifts[static_cast<std::size_t>(c.image + 1)]);
          const Eigen::Vector3d u = image_velocity(b, body, c.image, domain) + b.angular_velocity[body].cross(arm);
          B[c.cell] += c.weight;
          for (int a = 0; a < 3; ++a) Bu[a][c.cell] += c.weight * u[a];
        }
  }
}

std::array<Eigen::Vector3d, 3> CouplingNT::image_shifts(const Domain& domain, double t) {
  std::array<Eigen::Vector3d, 3> shift;
  for (int image = -1; image <= 1; ++image) {
    const bool sheared = image != 0 && domain.boundary(1) == Boundary::lees_edwards;
    shift[static_cast<std::size_t>(image + 1)] =
        Eigen::Vector3d(sheared ? image * domain.lees_edwards_offset(t) : 0.0, image * domain.length().y(), 0.0);
  }
  return shift;
}

void CouplingNT::hand_out_forces(Simulation& sim) {
  bodies::Bodies& b = sim.bodies();
  const Domain& domain = sim.domain();
  const fluid::SolidCoverage& cover = *sim.lattice().solid();
  const double* G[3] = {cover.share(0), cover.share(1), cover.share(2)};
  const double* K = cover.share_rate();
  const auto shifts = image_shifts(domain, sim.clock().time());
  for (auto& f : b.force_fluid) f.setZero();
  for (auto& t : b.torque_fluid) t.setZero();
  for (auto& m : b.moment_fluid) m.setZero();
    // All covers of a body were filed by the thread that mapped it: threads
    // working on different mappers' bins touch different bodies.
#pragma omp parallel for schedule(static) num_threads(threads_)
  for (int m = 0; m < threads_; ++m)
    for (int s = 0; s < threads_; ++s)
      for (const Cover& c : bin(m, s)) {
        const auto body = static_cast<std::size_t>(c.body);
        const Eigen::Vector3d arm = c.arm(b.position[body] + shifts[static_cast<std::size_t>(c.image + 1)]);
        const Eigen::Vector3d u = image_velocity(b, body, c.image, domain) + b.angular_velocity[body].cross(arm);
        const Eigen::Vector3d share(G[0][c.cell], G[1][c.cell], G[2][c.cell]);
        const Eigen::Vector3d f = c.weight * (share - K[c.cell] * u);  // SolidCoverage.hpp
        b.force_fluid[body] += f;
        b.torque_fluid[body] += arm.cross(f);
        b.moment_fluid[body] += arm * f.transpose();
      }
}

std::string CouplingNT::describe(Phase phase) const {
  std::ostringstream s;
  if (phase == Phase::couple_prepare)
    s << "solid fraction per cell (" << lines_ << "x" << lines_ << " exact lines on cut cells), "
      << (weighting_b2_ ? "B2" : "B1") << " weights, solid velocity";
  else
    s << "hydrodynamic force and torque on each body from the solid term ("
      << (operator_ == fluid::SolidOperator::sc1   ? "SC1"
          : operator_ == fluid::SolidOperator::sc2 ? "SC2"
                                                   : "SC3")
      << ")";
  return s.str();
}

}  // namespace oobleck
