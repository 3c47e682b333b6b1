#include "modules/coupling_nt/CouplingNT.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "framework/core/ConfigNode.hpp"
#include "framework/core/Error.hpp"
#include "framework/core/Registry.hpp"
#include "framework/core/StateArchive.hpp"
#include "framework/core/Threads.hpp"
#include "framework/fluid/Fields.hpp"
#include "framework/sim/Simulation.hpp"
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
  const bodies::Bodies& b = sim.bodies();
  mapping_.assign(b.size(), {});
  remapped_.assign(b.size(), Remap::none);
  reach_.assign(b.size(), 0.0);
  extent_.assign(b.size(), 0.0);
  for (std::size_t body = 0; body < b.size(); ++body)
    for (int s = b.first_sphere[body]; s < b.first_sphere[body] + b.number_of_spheres[body]; ++s) {
      const double r = b.offset[static_cast<std::size_t>(s)].norm();
      reach_[body] = std::max(reach_[body], r);
      extent_[body] = std::max(extent_[body], r + b.radius[static_cast<std::size_t>(s)]);
    }
  check_box(own, sim);
  scratch_.assign(static_cast<std::size_t>(threads), {});
  fractions_.assign(static_cast<std::size_t>(threads), {});
  fluid::Lattice& lat = sim.lattice();
  const Domain& domain = sim.domain();
  fluid::SolidCoverage& coverage =
      lat.enable_solid(operator_, {domain.face(0).periodic(), domain.face(1).periodic(), domain.face(2).periodic()});
  coverage.resize_solids(b.size(), threads);
  map_bodies(sim, true);  // the state at t = 0, before the first collision
  // The fluid in a covered cell starts moving with the solid there (as in
  // waLBerla's initializeDomainForPSM): u = (1 - B) u_fluid + B u_s.
  const int nx = lat.cells()[0], ny = lat.cells()[1], nz = lat.cells()[2];
  for (int z = 0; z < nz; ++z)
    for (int y = 0; y < ny; ++y)
      for (int x = 0; x < nx; ++x) {
        const std::ptrdiff_t cell = lat.index(x, y, z);
        Eigen::Vector3d solid;
        const double B = coverage.mean_velocity(cell, x, y, z, solid.data());
        if (B == 0.0) continue;
        double rho = 1.0;
        Eigen::Vector3d u;
        fluid::cell_state(lat, cell, rho, u);
        fluid::set_cell_equilibrium(lat, cell, rho, (1.0 - B) * u + B * solid);
      }
}

void CouplingNT::check_box(const ConfigNode& own, const Simulation& sim) const {
  // A covered cell's centre lies within extent + 1/2 of the mapped centre along
  // each axis, and the body moves up to remap_distance before it is mapped
  // anew: the collision, which takes the nearest image, must find this one.
  const Domain& domain = sim.domain();
  double widest = 0.0;
  for (double e : extent_) widest = std::max(widest, e);
  const double need = 2.0 * (widest + 0.5 + remap_distance_);
  for (int axis = 0; axis < 3; ++axis) {
    if (!domain.face(axis).periodic() || domain.length()[axis] > need) continue;
    std::ostringstream m;
    m << "a body reaches " << widest << " cells from its centre; along "
      << "xyz"[axis] << " the periodic box of " << domain.length()[axis]
      << " cells must exceed 2 (reach + 1/2 + remap_distance) = " << need
      << " cells, so that every cell sees the body through one periodic image.";
    own.fail("", m.str());
  }
}

void CouplingNT::run(Phase phase, Simulation& sim) {
  if (phase == Phase::couple_prepare)
    map_bodies(sim, remap_distance_ <= 0.0);
  else
    hand_out_forces(sim);
}

std::array<Eigen::Vector3d, 3> CouplingNT::image_shifts(const Domain& domain, double offset) {
  std::array<Eigen::Vector3d, 3> shift;
  for (int image = -1; image <= 1; ++image)
    shift[static_cast<std::size_t>(image + 1)] = Eigen::Vector3d(image * offset, image * domain.length().y(), 0.0);
  return shift;
}

CouplingNT::Remap CouplingNT::needs_remap(const Simulation& sim, std::size_t body, double offset) const {
  const bodies::Bodies& b = sim.bodies();
  const Mapping& m = mapping_[body];
  const double d = remap_distance_;
  if ((b.position[body] - m.position).norm() > d) return Remap::whole;
  // Turning moves a sphere centre by at most the angle times its distance from the body's centre.
  if (reach_[body] > 0.0 && b.orientation[body].angularDistance(m.orientation) * reach_[body] > d) return Remap::whole;
  // A body within reach of the y faces has images whose x shift slides with the Lees-Edwards offset.
  if (std::abs(offset - m.offset) > d) {
    const double y = b.position[body].y(), margin = extent_[body] + d + 1.0;
    if (y < margin || y > sim.domain().length().y() - margin) return Remap::images;
  }
  return Remap::none;
}

void CouplingNT::map_body(const Simulation& sim, std::size_t body, int me, bool images_only) {
  const bodies::Bodies& b = sim.bodies();
  const Domain& domain = sim.domain();
  const fluid::Lattice& lat = sim.lattice();
  const int nx = lat.cells()[0], ny = lat.cells()[1], nz = lat.cells()[2];
  const bool periodic_y = domain.face(1).periodic();
  Mapping& m = mapping_[body];
  const auto shifts = image_shifts(domain, m.offset);
  const Eigen::Matrix3d rotation = m.orientation.toRotationMatrix();
  const int first = b.first_sphere[body], count = b.number_of_spheres[body];
  const std::span<const double> radii(b.radius.data() + first, static_cast<std::size_t>(count));
  std::vector<Eigen::Vector3d>& centres = scratch_[static_cast<std::size_t>(me)];
  std::vector<Cover>& covers = m.fresh;
  covers.clear();
  m.fresh_own = 0;
  // The body itself and, through a periodic or Lees-Edwards y face, its image below and above.
  for (const int image : {0, -1, 1}) {
    if (image == 0 && images_only) continue;
    if (image != 0 && !periodic_y) break;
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
      const bool outside_z = !domain.face(2).periodic() && (z < 0 || z >= nz);
      for (int y = y0; y <= y1; ++y)
        for (int x = x0; x <= x1; ++x) {
          const double eps = *eps_at++;
          if (eps <= 0.0 || outside_z) continue;
          if (!domain.face(0).periodic() && (x < 0 || x >= nx)) continue;
          const auto weight =
              static_cast<float>(weighting_b2_ ? eps * (tau_ - 0.5) / ((1.0 - eps) + (tau_ - 0.5)) : eps);
          if (weight == 0.0f) continue;
          const int wx = ((x % nx) + nx) % nx;
          covers.push_back({static_cast<std::int32_t>(lat.index(wx, y, wz)), weight});
        }
    }
    if (image == 0) m.fresh_own = covers.size();
  }
}

void CouplingNT::set_motions(Simulation& sim) {
  const bodies::Bodies& b = sim.bodies();
  const Domain& domain = sim.domain();
  fluid::SolidCoverage& coverage = *sim.lattice().solid();
  if (domain.face(1).sliding())
    coverage.set_lees_edwards(domain.image_shift(sim.clock().time()), domain.image_velocity());
  for (std::size_t body = 0; body < b.size(); ++body) {
    fluid::RigidMotion& m = coverage.motion(body);
    for (int a = 0; a < 3; ++a) {
      m.centre[a] = b.position[body][a];
      m.velocity[a] = b.velocity[body][a];
      m.spin[a] = b.angular_velocity[body][a];
    }
  }
}

void CouplingNT::remap(Simulation& sim, bool at_present_pose) {
  const bodies::Bodies& b = sim.bodies();
  const double offset = sim.domain().image_shift(sim.clock().time());
  fluid::SolidCoverage& coverage = *sim.lattice().solid();
  const bool all = std::all_of(remapped_.begin(), remapped_.end(), [](Remap r) { return r == Remap::whole; });
  // The covers each body gets depend only on the state: the schedule may balance freely.
#pragma omp parallel for schedule(dynamic, 8)
  for (std::ptrdiff_t bi = 0; bi < static_cast<std::ptrdiff_t>(b.size()); ++bi) {
    const auto body = static_cast<std::size_t>(bi);
    if (remapped_[body] == Remap::none) continue;
    if (at_present_pose) {
      if (remapped_[body] == Remap::whole) {
        mapping_[body].position = b.position[body];
        mapping_[body].orientation = b.orientation[body];
      }
      mapping_[body].offset = offset;
    }
    map_body(sim, body, thread_id(), remapped_[body] == Remap::images);
  }
  if (all) {
    coverage.clear();
    for (Mapping& m : mapping_) std::swap(m.covers, m.fresh), m.own = m.fresh_own;
    coverage.cover_all(b.size(), [&](std::size_t body) { return std::span<const Cover>(mapping_[body].covers); });
    return;
  }
  // Body by body, its old cells left and its new ones entered (mostly the
  // same cells), each thread in its own part of the lattice. A cell's solids
  // and weights depend only on the final covers, not on the order.
  remapped_list_.clear();
  for (std::size_t body = 0; body < b.size(); ++body)
    if (remapped_[body] != Remap::none) remapped_list_.push_back(static_cast<std::int32_t>(body));
  if (remapped_list_.empty()) return;  // a step with no body to map anew starts no team
  auto kept = [&](std::int32_t body) {
    return remapped_[static_cast<std::size_t>(body)] == Remap::images ? mapping_[static_cast<std::size_t>(body)].own
                                                                      : std::size_t{0};
  };
  coverage.replace(
      remapped_list_,
      [&](std::int32_t body) {
        return std::span<const Cover>(mapping_[static_cast<std::size_t>(body)].covers).subspan(kept(body));
      },
      [&](std::int32_t body) { return std::span<const Cover>(mapping_[static_cast<std::size_t>(body)].fresh); });
#pragma omp parallel for schedule(dynamic, 8)
  for (std::size_t k = 0; k < remapped_list_.size(); ++k) {
    const std::int32_t body = remapped_list_[k];
    Mapping& m = mapping_[static_cast<std::size_t>(body)];
    if (const std::size_t own = kept(body); own == 0) {
      std::swap(m.covers, m.fresh), m.own = m.fresh_own;
    } else {
      m.covers.resize(own);
      m.covers.insert(m.covers.end(), m.fresh.begin(), m.fresh.end());
    }
  }
}

void CouplingNT::map_bodies(Simulation& sim, bool all) {
  const bodies::Bodies& b = sim.bodies();
  if (restored_) {  // from a checkpoint: first the covers at the poses it recorded
    std::fill(remapped_.begin(), remapped_.end(), Remap::whole);
    remap(sim, false);
    restored_ = false;
  }
  const double offset = sim.domain().image_shift(sim.clock().time());
#pragma omp parallel for schedule(static)
  for (std::ptrdiff_t bi = 0; bi < static_cast<std::ptrdiff_t>(b.size()); ++bi)
    remapped_[static_cast<std::size_t>(bi)] =
        all ? Remap::whole : needs_remap(sim, static_cast<std::size_t>(bi), offset);
  remap(sim, true);
  fluid::SolidCoverage& coverage = *sim.lattice().solid();
  coverage.refresh();
  set_motions(sim);
}

void CouplingNT::hand_out_forces(Simulation& sim) {
  bodies::Bodies& b = sim.bodies();
  const fluid::SolidCoverage& coverage = *sim.lattice().solid();
  const int threads = coverage.load_threads();
  // Each body adds up what the collision's threads deposited, in thread order.
#pragma omp parallel for schedule(static)
  for (std::ptrdiff_t bi = 0; bi < static_cast<std::ptrdiff_t>(b.size()); ++bi) {
    const auto body = static_cast<std::size_t>(bi);
    b.force_fluid[body].setZero();
    b.moment_fluid[body].setZero();
  }
  // What each thread's share of the sweep deposited, in thread order.
  for (int t = 0; t < threads; ++t) {
    const fluid::LoadPool& pool = coverage.loads(t);
    const auto touched = pool.touched();
#pragma omp parallel for schedule(static)
    for (std::size_t k = 0; k < touched.size(); ++k) {
      const auto body = static_cast<std::size_t>(touched[k]);
      const fluid::SolidLoad& load = pool.load(k);
      for (int i = 0; i < 3; ++i) {
        b.force_fluid[body][i] += load.force[i];
        for (int j = 0; j < 3; ++j) b.moment_fluid[body](i, j) += load.moment[3 * i + j];
      }
    }
  }
#pragma omp parallel for schedule(static)
  for (std::ptrdiff_t bi = 0; bi < static_cast<std::ptrdiff_t>(b.size()); ++bi) {
    const auto body = static_cast<std::size_t>(bi);
    const Eigen::Matrix3d& moment = b.moment_fluid[body];  // moment(i, j) = sum (x - X)_i F_j
    b.torque_fluid[body] = Eigen::Vector3d(moment(1, 2) - moment(2, 1), moment(2, 0) - moment(0, 2),
                                           moment(0, 1) - moment(1, 0));  // sum (x - X) x F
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
      << (weighting_b2_ ? "B2" : "B1") << " weights, rigid motion per body; bodies mapped ";
    if (remap_distance_ > 0.0)
      s << "anew once moved " << remap_distance_ << " dx";
    else
      s << "every step";
  } else
    s << "hydrodynamic force, torque and first moment on each body, as the collision's solid term ("
      << (operator_ == fluid::SolidOperator::sc1   ? "SC1"
          : operator_ == fluid::SolidOperator::sc2 ? "SC2"
                                                   : "SC3")
      << ") deposited them";
  return s.str();
}

}  // namespace oobleck
