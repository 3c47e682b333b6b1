#include "modules/shape_clumps/ShapeClumps.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <numeric>
#include <random>
#include <sstream>

#include "framework/bodies/NeighbourList.hpp"
#include "framework/bodies/Packing.hpp"
#include "framework/bodies/RigidMotion.hpp"
#include "framework/core/ConfigNode.hpp"
#include "framework/core/Error.hpp"
#include "framework/core/Registry.hpp"
#include "framework/sim/Simulation.hpp"
#include "modules/shape_clumps/BodyFile.hpp"
#include "modules/shape_clumps/ClumpGenerator.hpp"
#include "modules/shape_clumps/SizeDistribution.hpp"

namespace oobleck {

OOBLECK_REGISTER_MODULE("shape_clumps", ShapeClumps);

const Schema& ShapeClumps::schema() {
  static const Schema s = [] {
    auto clump = std::make_shared<Schema>("Cornstarch-like clumps: overlapping spheres around a central one.");
    clump->integer("spheres", "spheres per clump").fallback("5").at_least(2).at_most(64);
    clump->real("size_spread", dim::none, "relative spread of the satellite radii").fallback("0.25").at_least(0);
    clump->real("compactness", dim::none, "0: a sphere; 1: satellites at the edge of the central sphere")
        .fallback("0.6")
        .at_least(0)
        .at_most(1);
    clump->integer("templates", "distinct random clump shapes, shared among the bodies")
        .fallback("16")
        .at_least(1)
        .at_most(4096);
    clump->real("tolerance", dim::none, "relative accuracy of the mass properties").fallback("1e-4").above(0);
    auto rod = std::make_shared<Schema>("Rods: equal spheres on a line.");
    rod->integer("spheres", "spheres per rod").fallback("5").at_least(1).at_most(256);
    rod->real("aspect_ratio", dim::none, "length over diameter").fallback("3").at_least(1);
    auto packing = std::make_shared<Schema>("A dense random packing without contacts (FIRE relaxation of overlaps).");
    packing->real("volume_fraction", dim::none, "solid volume fraction of the box").mandatory().above(0).below(0.74);
    packing->real("gap", dim::length, "smallest surface distance between bodies (to a wall: half of it)").fallback("0");
    packing->integer("seed", "random seed: the same seed gives the same packing").fallback("1").at_least(0);
    packing
        ->choice("sizes", {"gaussian", "lognormal", "bidisperse"},
                 "radius distribution (SizeDistribution.hpp): gaussian or lognormal of mean radius and standard "
                 "deviation radius_std, cut at 3 sigma (of ln a for lognormal); bidisperse: radius and size_ratio x "
                 "radius")
        .fallback("gaussian");
    packing->real("size_ratio", dim::none, "bidisperse: large over small radius (Mari et al. 2014: 1.4)").above(1);
    packing->real("large_volume_share", dim::none,
                  "bidisperse: share of the solid volume in the large bodies (Mari et al. 2014: 0.5)")
        .above(0)
        .below(1);
    packing
        ->choice("motion", {"rest", "affine"},
                 "motion at t = 0: at rest, or that of the imposed shear, u_x = shear_rate (y - L_y / 2) and spin "
                 "-shear_rate / 2 about z (for a fluid that starts in shear flow)")
        .fallback("rest");
    auto entry = std::make_shared<Schema>("One body.");
    entry->vector3("position", dim::length, "centre of mass").mandatory();
    entry->real("radius", dim::length, "equivalent-volume radius (default: the module's radius)").above(0);
    entry->vector3("velocity", dim::velocity, "initial velocity").fallback("[0, 0, 0]");
    entry->vector3("angular_velocity", dim::rate, "initial angular velocity (space frame)").fallback("[0, 0, 0]");
    entry->vector3("orientation", dim::none, "rotation vector (axis times angle in radians) from the body frame")
        .fallback("[0, 0, 0]");
    entry->boolean("prescribed", "moves at its given velocities, whatever the loads (validation)").fallback("false");
    Schema s(
        "Rigid bodies as clumps of spheres (a sphere is the one-sphere clump): shapes, mass properties, placement, "
        "and their motion each sub-step.");
    s.choice("shape", {"sphere", "clump", "rod"}, "body shape").fallback("sphere");
    s.real("radius", dim::length, "mean equivalent-volume radius a (packing.sizes: bidisperse: the small bodies')")
        .above(0);
    s.real("radius_std", dim::length, "standard deviation of the radius (packing.sizes: gaussian or lognormal)")
        .fallback("0");
    s.real("density", dim::density, "body density (default: the fluid's, neutrally buoyant)").above(0);
    s.block("clump", clump, "clump recipe (shape: clump)").fallback("{}");
    s.block("rod", rod, "rod recipe (shape: rod)").fallback("{}");
    s.choice("placement", {"packing", "list", "file"}, "where the bodies come from").fallback("packing");
    s.block("packing", packing, "random packing (placement: packing)");
    s.block_list("bodies", entry, "explicit bodies (placement: list)");
    s.text("file", "CSV file with columns x, y, z, radius[, vx, vy, vz, wx, wy, wz] (placement: file)");
    s.vector3("body_force", dim::force, "constant force on every free body, e.g. gravity less buoyancy")
        .fallback("[0, 0, 0]");
    return s;
  }();
  return s;
}

namespace {

constexpr Phase kPhases[] = {Phase::integrate, Phase::constraints};

/// Most bodies a packing may make (a typo in the radius or the box would
/// otherwise fill the memory before the packer starts).
constexpr double kMostPackedBodies = 5e6;
/// The densest packing of equal spheres, pi / sqrt(18) (Kepler; Hales 2005).
constexpr double kDensestPacking = 0.7405;

/// Refuses given bodies whose spheres overlap those of another body, naming
/// the first such pair (by index in the list or file, from 0) and the key.
void refuse_overlaps(const bodies::Bodies& b, const Domain& domain, const char* key) {
  bodies::NeighbourList list(0.0, 0.0);
  list.build(b, domain, 0.0);
  for (const auto& [i, j] : list.pairs()) {
    const auto si = static_cast<std::size_t>(i), sj = static_cast<std::size_t>(j);
    const double gap =
        domain.separation(b.sphere_position[si], b.sphere_position[sj], 0.0).norm() - b.radius[si] - b.radius[sj];
    if (gap < 0.0) {
      std::ostringstream m;
      m << "modules.shape_clumps." << key << ": bodies " << b.body[si] << " and " << b.body[sj]
        << " overlap (surface gap " << gap << " dx at radii " << b.radius[si] << " and " << b.radius[sj]
        << "); given bodies must not overlap: check their positions and radius.";
      throw InputError(m.str());
    }
  }
}

/// Makes the shape of one body of equivalent radius a.
class ShapeMaker {
 public:
  ShapeMaker(const ConfigNode& own, std::mt19937_64& rng) : kind_(own.text("shape")) {
    if (kind_ == "clump") {
      const ConfigNode c = own.block("clump");
      const ClumpRecipe recipe{static_cast<int>(c.integer("spheres")), c.real("size_spread"), c.real("compactness")};
      for (long i = 0; i < c.integer("templates"); ++i)
        templates_.push_back(cornstarch_clump(recipe, 1.0, rng, c.real("tolerance")));
    } else if (kind_ == "rod") {
      const ConfigNode r = own.block("rod");
      const auto spheres = static_cast<int>(r.integer("spheres"));
      const double aspect = r.real("aspect_ratio");
      if (spheres > 1 && aspect >= spheres)
        r.fail("aspect_ratio", "= " + std::to_string(aspect) + " needs more than " + std::to_string(spheres) +
                                   " spheres to keep them overlapping; raise rod.spheres.");
      if (spheres == 1 && aspect != 1.0) r.fail("aspect_ratio", "must be 1 for a one-sphere rod.");
      templates_.push_back(rod_clump(spheres, aspect, 1.0));
    }
  }
  bodies::Shape operator()(double radius, std::size_t index) const {
    if (templates_.empty()) return bodies::Shape::sphere(radius);
    return scaled(templates_[index % templates_.size()], radius);
  }

 private:
  std::string kind_;
  std::vector<bodies::Shape> templates_;
};

/// Every body moving with the imposed shear flow u_x = shear_rate (y - L_y / 2)
/// at its centre and spinning with half its vorticity, omega_z = -shear_rate / 2
/// (the motion of a torque-free sphere in simple shear).
void start_affine(bodies::Bodies& store, const Domain& domain, const ConfigNode& packing) {
  if (!domain.sheared())
    packing.fail("motion", "= affine needs a sheared domain (domain.shear_rate); without shear choose rest.");
  for (std::size_t i = 0; i < store.size(); ++i) {
    store.velocity[i] = {domain.shear_velocity(store.position[i].y()), 0.0, 0.0};
    store.set_angular_velocity(static_cast<int>(i), {0.0, 0.0, -0.5 * domain.shear_rate()});
  }
}

Eigen::Quaterniond rotation(const Eigen::Vector3d& v) {
  const double angle = v.norm();
  return angle > 0 ? Eigen::Quaterniond(Eigen::AngleAxisd(angle, v / angle)) : Eigen::Quaterniond::Identity();
}

}  // namespace

std::span<const Phase> ShapeClumps::phases() const { return kPhases; }

void ShapeClumps::configure(const ConfigNode& own, Simulation& sim) {
  const Units& units = sim.units();
  const Domain& domain = sim.domain();
  bodies::Bodies& store = sim.bodies();
  const std::string placement = own.text("placement");
  const double density = own.has("density") ? own.real("density") : 1.0;  // lattice density of the fluid is 1
  const Eigen::Vector3d body_force = own.vector3("body_force");
  const long seed = own.has("packing") ? own.block("packing").integer("seed") : 1;
  std::mt19937_64 rng(static_cast<std::uint64_t>(seed));
  const ShapeMaker make_shape(own, rng);

  auto need_radius = [&](const char* why) {
    if (!own.has("radius")) own.fail("radius", std::string("is needed ") + why + ".");
    return own.real("radius");
  };
  std::ostringstream what;
  if (placement == "list") {
    const auto entries = own.blocks("bodies");
    if (entries.empty()) own.fail("bodies", "must list at least one body for placement: list.");
    for (std::size_t i = 0; i < entries.size(); ++i) {
      const ConfigNode& e = entries[i];
      const double a = e.has("radius") ? e.real("radius") : need_radius("for bodies without their own radius");
      bodies::BodyState state{e.vector3("position"), rotation(e.vector3("orientation")), e.vector3("velocity"),
                              e.vector3("angular_velocity"), e.boolean("prescribed")};
      store.add(make_shape(a, i), density, state);
    }
    store.update_sphere_positions();
    refuse_overlaps(store, domain, "bodies");
    what << entries.size() << " listed bodies";
  } else if (placement == "file") {
    if (!own.has("file")) own.fail("file", "must name a CSV file for placement: file.");
    const auto records = read_body_file(own.file_path("file"));
    for (std::size_t i = 0; i < records.size(); ++i) {
      const BodyRecord& r = records[i];
      bodies::BodyState state{units.to_lattice(1.0, dim::length) * r.position, Eigen::Quaterniond::Identity(),
                              units.to_lattice(1.0, dim::velocity) * r.velocity,
                              units.to_lattice(1.0, dim::rate) * r.angular_velocity, false};
      store.add(make_shape(units.to_lattice(r.radius, dim::length), i), density, state);
    }
    store.update_sphere_positions();
    refuse_overlaps(store, domain, "file");
    what << records.size() << " bodies from " << own.text("file");
  } else {
    if (!own.has("packing")) own.fail("packing", "must be given (volume_fraction, gap, seed) for placement: packing.");
    const ConfigNode p = own.block("packing");
    const double a = need_radius("for a packing");
    const SizeDistribution sizes = SizeDistribution::from_config(own, p);
    const double target = p.real("volume_fraction") * domain.volume();
    const double expected = target / (4.0 / 3.0 * std::numbers::pi * std::pow(sizes.smallest(), 3));
    if (!(expected <= kMostPackedBodies))
      p.fail("volume_fraction", "in this box at radius " + std::to_string(a) + " asks for about " +
                                    std::to_string(expected) + " bodies, more than the " +
                                    std::to_string(kMostPackedBodies) +
                                    " a packing may hold; use a larger radius or a smaller box.");
    if (!(target >= 0.5 * make_shape(a, 0).volume))
      p.fail("volume_fraction", "= " + std::to_string(p.real("volume_fraction")) +
                                    " holds less than half a body of radius " + std::to_string(a) +
                                    " in this box; give a larger volume_fraction (or a smaller radius).");
    // With the gap, every body fills the volume of one grown by gap / 2: past
    // the densest packing of spheres no packing exists.
    const double gap = p.real("gap"), smallest = sizes.smallest();
    if (!(gap >= 0.0 && p.real("volume_fraction") * std::pow(1.0 + 0.5 * gap / smallest, 3) < kDensestPacking))
      p.fail("gap", "= " + std::to_string(gap) + " at volume_fraction " + std::to_string(p.real("volume_fraction")) +
                        " and smallest radius " + std::to_string(smallest) +
                        " leaves no packing: bodies grown by half the gap would fill more than " +
                        std::to_string(kDensestPacking) + " of the box. Give a gap of a few hundredths of the radius.");
    double volume = 0.0;
    const std::vector<double> radii =
        sizes.draw(target, [&](double r, std::size_t i) { return make_shape(r, i).volume; }, rng, volume);
    const double k = std::cbrt(target / volume);  // exact fraction: scale every radius alike
    for (std::size_t i = 0; i < radii.size(); ++i) store.add(make_shape(k * radii[i], i), density, {});
    const bodies::PackingResult packed = bodies::pack(store, domain, gap, rng);
    // In the order of z, the vorticity axis that a shear in x-y does not
    // advect: a thread's share of the bodies then stays one slab of the box,
    // and so do the pairs it walks (the list follows the spheres' order).
    // The packed bodies are numbered in that order.
    std::vector<std::size_t> order(store.size());
    std::iota(order.begin(), order.end(), std::size_t{0});
    std::stable_sort(order.begin(), order.end(),
                     [&](std::size_t i, std::size_t j) { return store.position[i].z() < store.position[j].z(); });
    store.reorder(order);
    std::sort(store.id.begin(), store.id.end());
    if (p.text("motion") == "affine") start_affine(store, domain, p);
    what << store.size() << " bodies packed to phi = " << p.real("volume_fraction") << " (" << sizes.describe()
         << ", scaled by " << k
         << ", smallest gap " << packed.smallest_gap << ", " << packed.iterations << " FIRE steps)";
  }
  for (auto& f : store.force_external) f = body_force;
  double solid = 0.0;
  for (double v : store.volume) solid += v;
  sim.units().report("volume_fraction", solid / domain.volume(), std::nullopt, "solid volume over box volume");
  const double mean_radius = store.mean_equivalent_radius();
  double largest_extent = 0.0;
  for (std::size_t i = 0; i < store.size(); ++i) {
    for (int k = 0; k < store.number_of_spheres[i]; ++k) {
      const auto s = static_cast<std::size_t>(store.first_sphere[i] + k);
      largest_extent = std::max(largest_extent, store.offset[s].norm() + store.radius[s]);
    }
  }
  sim.units().report("equivalent_radius_lattice", mean_radius, std::nullopt,
                     "mean equivalent-volume radius of the bodies, in cells");
  std::ostringstream s;
  s << own.text("shape") << "s: " << what.str() << "; mean equivalent radius " << mean_radius
    << " cells, largest extent " << largest_extent << " cells";
  summary_ = s.str();
}

void ShapeClumps::run(Phase phase, Simulation& sim) {
  bodies::Bodies& b = sim.bodies();
  const Clock& clock = sim.clock();
  if (phase == Phase::integrate) {
    bodies::advance(b, clock.substep_length());
    b.clear_loads();
    return;
  }
  const double t = clock.end_of_substep_time();
  const auto n = static_cast<std::ptrdiff_t>(b.size());
  std::ptrdiff_t unstable = n;  // the first body with a non-finite position or velocity
#pragma omp parallel for schedule(static) reduction(min : unstable) if (n > 512)
  for (std::ptrdiff_t k = 0; k < n; ++k) {
    const auto i = static_cast<std::size_t>(k);
    if (!b.position[i].allFinite() || !b.velocity[i].allFinite())
      unstable = std::min(unstable, k);
    else
      sim.domain().wrap(b.position[i], b.velocity[i], t);
  }
  if (unstable < n)
    throw RunError("step " + std::to_string(clock.step) + ", sub-step " + std::to_string(clock.substep) + ": body " +
                   std::to_string(b.id[static_cast<std::size_t>(unstable)]) +
                   " has a non-finite position or velocity; the coupling or a pair law went unstable "
                   "(try a smaller shear rate, another coupling_nt.operator, or more sub-steps).");
  b.update_sphere_positions();
}

std::string ShapeClumps::describe(Phase phase) const {
  return phase == Phase::integrate ? summary_ + "; rigid-body step (leapfrog + DLM rotation)"
                                   : "map bodies back through periodic and Lees-Edwards faces";
}

}  // namespace oobleck
