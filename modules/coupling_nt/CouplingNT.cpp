#include "modules/coupling_nt/CouplingNT.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "framework/core/ConfigNode.hpp"
#include "framework/core/Error.hpp"
#include "framework/core/Registry.hpp"
#include "framework/core/Simulation.hpp"
#include "framework/core/StateArchive.hpp"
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
    s.real("remap_distance", dim::length,
           "map a body's solid fractions anew only once it (a sphere centre, or its Lees-Edwards image) has moved "
           "this far since; in between only the solid velocities are updated. 0: every step")
        .fallback("0")
        .at_least(0);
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
  remap_distance_ = own.real("remap_distance");
  tau_ = sim.units().tau();
  const int threads = thread_count();
  slabs_ = std::max(1, std::min(threads, sim.lattice().cells()[2]));
  const bodies::Bodies& b = sim.bodies();
  mapping_.assign(b.size(), {});
  reach_.assign(b.size(), 0.0);
  extent_.assign(b.size(), 0.0);
  for (std::size_t body = 0; body < b.size(); ++body) {
    mapping_[body].slab_begin.assign(static_cast<std::size_t>(slabs_ + 1), 0);
    for (int s = b.first_sphere[body]; s < b.first_sphere[body] + b.number_of_spheres[body]; ++s) {
      const double r = b.offset[static_cast<std::size_t>(s)].norm();
      reach_[body] = std::max(reach_[body], r);
      extent_[body] = std::max(extent_[body], r + b.radius[static_cast<std::size_t>(s)]);
    }
  }
  work_.assign(static_cast<std::size_t>(threads), {});
  work_cursor_.assign(static_cast<std::size_t>(threads), std::vector<std::int32_t>(static_cast<std::size_t>(slabs_)));
  scratch_.assign(static_cast<std::size_t>(threads), {});
  fractions_.assign(static_cast<std::size_t>(threads), {});
  fluid::Lattice& lat = sim.lattice();
  lat.enable_solid(operator_);
  map_bodies(sim, true);  // the state at t = 0, before the first collision
  // The fluid in a covered cell starts moving with the solid there (as in
  // waLBerla's initializeDomainForPSM): u = (1 - B) u_fluid + B u_s.
  const fluid::SolidCoverage& cover = *lat.solid();
  for (const Mapping& m : mapping_)
    for (const Cover& c : m.covers) {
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
    map_bodies(sim, remap_distance_ <= 0.0);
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

/// Lees-Edwards offset at lattice time t (0 without Lees-Edwards faces).
double offset_at(const Domain& domain, double t) {
  return domain.boundary(1) == Boundary::lees_edwards ? domain.lees_edwards_offset(t) : 0.0;
}

}  // namespace

std::array<Eigen::Vector3d, 3> CouplingNT::image_shifts(const Domain& domain, double offset) {
  std::array<Eigen::Vector3d, 3> shift;
  for (int image = -1; image <= 1; ++image)
    shift[static_cast<std::size_t>(image + 1)] = Eigen::Vector3d(image * offset, image * domain.length().y(), 0.0);
  return shift;
}

bool CouplingNT::needs_remap(const Simulation& sim, std::size_t body, double offset) const {
  const bodies::Bodies& b = sim.bodies();
  const Mapping& m = mapping_[body];
  const double d = remap_distance_;
  if ((b.position[body] - m.position).norm() > d) return true;
  // Turning moves a sphere centre by at most the angle times its distance from the body's centre.
  if (reach_[body] > 0.0 && b.orientation[body].angularDistance(m.orientation) * reach_[body] > d) return true;
  // A body within reach of the y faces has images whose x shift slides with the Lees-Edwards offset.
  if (std::abs(offset - m.offset) > d) {
    const double y = b.position[body].y(), margin = extent_[body] + d + 1.0;
    if (y < margin || y > sim.domain().length().y() - margin) return true;
  }
  return false;
}

void CouplingNT::map_body(const Simulation& sim, std::size_t body, int me) {
  const bodies::Bodies& b = sim.bodies();
  const Domain& domain = sim.domain();
  const fluid::Lattice& lat = sim.lattice();
  const auto [nx, ny, nz] = lat.cells();
  const bool periodic_y = domain.boundary(1) != Boundary::walls;
  Mapping& m = mapping_[body];
  const auto shifts = image_shifts(domain, m.offset);
  const Eigen::Matrix3d rotation = m.orientation.toRotationMatrix();
  const int first = b.first_sphere[body], count = b.number_of_spheres[body];
  const std::span<const double> radii(b.radius.data() + first, static_cast<std::size_t>(count));
  std::vector<Eigen::Vector3d>& centres = scratch_[static_cast<std::size_t>(me)];
  std::vector<Cover>& work = work_[static_cast<std::size_t>(me)];
  work.clear();
  // The body itself and, through a periodic or Lees-Edwards y face, its image above or below.
  for (int image = -1; image <= 1; ++image) {
    if (image != 0 && !periodic_y) continue;
    const Eigen::Vector3d centre = m.position + shifts[static_cast<std::size_t>(image + 1)];
    centres.clear();
    Eigen::Vector3d lo = Eigen::Vector3d::Constant(1e300), hi = Eigen::Vector3d::Constant(-1e300);
    for (int s = 0; s < count; ++s) {
      centres.push_back(centre + rotation * b.offset[static_cast<std::size_t>(first + s)]);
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
      const int wz = ((z % nz) + nz) % nz;
      const bool outside_z = domain.boundary(2) == Boundary::walls && (z < 0 || z >= nz);
      for (int y = y0; y <= y1; ++y)
        for (int x = x0; x <= x1; ++x) {
          const double eps = *eps_at++;
          if (eps <= 0.0 || outside_z) continue;
          if (domain.boundary(0) == Boundary::walls && (x < 0 || x >= nx)) continue;
          const double weight = weighting_b2_ ? eps * (tau_ - 0.5) / ((1.0 - eps) + (tau_ - 0.5)) : eps;
          const int wx = ((x % nx) + nx) % nx;
          work.push_back({static_cast<std::int32_t>(lat.index(wx, y, wz)),
                          static_cast<float>(weight),
                          {static_cast<std::int16_t>(x), static_cast<std::int16_t>(y), static_cast<std::int16_t>(z)},
                          static_cast<std::int8_t>(image)});
        }
    }
  }
  // File the covers by slab, keeping their order within a slab (a counting sort).
  std::vector<std::int32_t>& begin = m.slab_begin;
  std::fill(begin.begin(), begin.end(), 0);
  auto slab_of = [&](const Cover& c) { return (((c.corner[2] % nz) + nz) % nz) * slabs_ / nz; };
  int last = 0;
  bool in_order = true;  // the usual case: z order is slab order
  for (const Cover& c : work) {
    const int slab = slab_of(c);
    ++begin[static_cast<std::size_t>(slab + 1)];
    in_order = in_order && slab >= last;
    last = slab;
  }
  for (int s = 0; s < slabs_; ++s) begin[static_cast<std::size_t>(s + 1)] += begin[static_cast<std::size_t>(s)];
  if (in_order) {
    std::swap(m.covers, work);  // the old covers' room becomes the scratch
    return;
  }
  m.covers.resize(work.size());
  std::vector<std::int32_t>& cursor = work_cursor_[static_cast<std::size_t>(me)];
  std::copy(begin.begin(), begin.end() - 1, cursor.begin());
  for (std::size_t i = 0; i < work.size(); ++i)
    m.covers[static_cast<std::size_t>(cursor[static_cast<std::size_t>(slab_of(work[i]))]++)] = work[i];
}

void CouplingNT::clear_coverage(Simulation& sim) {
  fluid::SolidCoverage& coverage = *sim.lattice().solid();
  double* B = coverage.weight();
  double* Bu[3] = {coverage.weighted_velocity(0), coverage.weighted_velocity(1), coverage.weighted_velocity(2)};
#pragma omp parallel for schedule(static, 1)
  for (int slab = 0; slab < slabs_; ++slab)
    for (const Mapping& m : mapping_)
      for (auto c = m.covers.begin() + m.slab_begin[static_cast<std::size_t>(slab)],
                end = m.covers.begin() + m.slab_begin[static_cast<std::size_t>(slab + 1)];
           c != end; ++c)
        B[c->cell] = Bu[0][c->cell] = Bu[1][c->cell] = Bu[2][c->cell] = 0.0;
}

void CouplingNT::sum_coverage(Simulation& sim) {
  const bodies::Bodies& b = sim.bodies();
  const Domain& domain = sim.domain();
  fluid::SolidCoverage& coverage = *sim.lattice().solid();
  double* B = coverage.weight();
  double* Bu[3] = {coverage.weighted_velocity(0), coverage.weighted_velocity(1), coverage.weighted_velocity(2)};
  const auto shifts = image_shifts(domain, offset_at(domain, sim.clock().time()));
  // Each slab adds its bodies in index order: the sums do not depend on the thread count's timing.
#pragma omp parallel for schedule(static, 1)
  for (int slab = 0; slab < slabs_; ++slab)
    for (std::size_t body = 0; body < mapping_.size(); ++body) {
      const Mapping& m = mapping_[body];
      for (auto c = m.covers.begin() + m.slab_begin[static_cast<std::size_t>(slab)],
                end = m.covers.begin() + m.slab_begin[static_cast<std::size_t>(slab + 1)];
           c != end; ++c) {
        const Eigen::Vector3d arm = c->arm(b.position[body] + shifts[static_cast<std::size_t>(c->image + 1)]);
        const Eigen::Vector3d u = image_velocity(b, body, c->image, domain) + b.angular_velocity[body].cross(arm);
        B[c->cell] += c->weight;
        for (int a = 0; a < 3; ++a) Bu[a][c->cell] += c->weight * u[a];
      }
    }
}

void CouplingNT::map_bodies(Simulation& sim, bool all) {
  const bodies::Bodies& b = sim.bodies();
  const double offset = offset_at(sim.domain(), sim.clock().time());
  clear_coverage(sim);  // forget the last mapping's sums
  if (restored_) {      // from a checkpoint: the covers at the poses it recorded
#pragma omp parallel for schedule(dynamic, 8)
    for (std::ptrdiff_t bi = 0; bi < static_cast<std::ptrdiff_t>(b.size()); ++bi)
      map_body(sim, static_cast<std::size_t>(bi), thread_id());
    restored_ = false;
  }
  // Which bodies are mapped anew, and the covers each gets, depend only on the
  // state: the schedule may balance freely (restarts stay bit for bit).
#pragma omp parallel for schedule(dynamic, 8)
  for (std::ptrdiff_t bi = 0; bi < static_cast<std::ptrdiff_t>(b.size()); ++bi) {
    const auto body = static_cast<std::size_t>(bi);
    if (!all && !needs_remap(sim, body, offset)) continue;
    mapping_[body].position = b.position[body];
    mapping_[body].orientation = b.orientation[body];
    mapping_[body].offset = offset;
    map_body(sim, body, thread_id());
  }
  sum_coverage(sim);
}

void CouplingNT::hand_out_forces(Simulation& sim) {
  bodies::Bodies& b = sim.bodies();
  const Domain& domain = sim.domain();
  const fluid::SolidCoverage& cover = *sim.lattice().solid();
  const double* G[3] = {cover.share(0), cover.share(1), cover.share(2)};
  const double* K = cover.share_rate();
  const auto shifts = image_shifts(domain, offset_at(domain, sim.clock().time()));
  // Each body sums its own covers.
#pragma omp parallel for schedule(dynamic, 8)
  for (std::ptrdiff_t bi = 0; bi < static_cast<std::ptrdiff_t>(b.size()); ++bi) {
    const auto body = static_cast<std::size_t>(bi);
    Eigen::Vector3d force = Eigen::Vector3d::Zero(), torque = Eigen::Vector3d::Zero();
    Eigen::Matrix3d moment = Eigen::Matrix3d::Zero();
    for (const Cover& c : mapping_[body].covers) {
      const Eigen::Vector3d arm = c.arm(b.position[body] + shifts[static_cast<std::size_t>(c.image + 1)]);
      const Eigen::Vector3d u = image_velocity(b, body, c.image, domain) + b.angular_velocity[body].cross(arm);
      const Eigen::Vector3d share(G[0][c.cell], G[1][c.cell], G[2][c.cell]);
      const Eigen::Vector3d f = c.weight * (share - K[c.cell] * u);  // SolidCoverage.hpp
      force += f;
      torque += arm.cross(f);
      moment += arm * f.transpose();
    }
    b.force_fluid[body] = force;
    b.torque_fluid[body] = torque;
    b.moment_fluid[body] = moment;
  }
}

void CouplingNT::archive(StateArchive& a) {
  // The poses the covers were mapped at: from them the covers follow exactly.
  std::vector<Eigen::Vector3d> position(mapping_.size());
  std::vector<Eigen::Quaterniond> orientation(mapping_.size());
  std::vector<double> offset(mapping_.size());
  for (std::size_t i = 0; i < mapping_.size(); ++i)
    position[i] = mapping_[i].position, orientation[i] = mapping_[i].orientation, offset[i] = mapping_[i].offset;
  a.vector("mapped_position", position);
  a.vector("mapped_orientation", orientation);
  a.vector("mapped_offset", offset);
  if (!a.loading()) return;
  if (position.size() != mapping_.size() || orientation.size() != mapping_.size() || offset.size() != mapping_.size())
    throw InputError("the checkpoint maps " + std::to_string(position.size()) + " bodies, this scenario has " +
                     std::to_string(mapping_.size()) + ".");
  for (std::size_t i = 0; i < mapping_.size(); ++i)
    mapping_[i].position = position[i], mapping_[i].orientation = orientation[i], mapping_[i].offset = offset[i];
  restored_ = true;  // the covers follow at the next mapping
}

std::string CouplingNT::describe(Phase phase) const {
  std::ostringstream s;
  if (phase == Phase::couple_prepare) {
    s << "solid fraction per cell (" << lines_ << "x" << lines_ << " exact lines on cut cells), "
      << (weighting_b2_ ? "B2" : "B1") << " weights, solid velocity; bodies mapped ";
    if (remap_distance_ > 0.0)
      s << "anew once moved " << remap_distance_ << " dx";
    else
      s << "every step";
  } else
    s << "hydrodynamic force and torque on each body from the solid term ("
      << (operator_ == fluid::SolidOperator::sc1   ? "SC1"
          : operator_ == fluid::SolidOperator::sc2 ? "SC2"
                                                   : "SC3")
      << ")";
  return s.str();
}

}  // namespace oobleck
