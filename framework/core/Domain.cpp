#include "framework/core/Domain.hpp"

#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "framework/core/ConfigNode.hpp"
#include "framework/core/Error.hpp"
#include "framework/core/Schema.hpp"
#include "framework/core/StateArchive.hpp"

namespace oobleck {

namespace {
constexpr const char* kAxes = "xyz";
/// Largest box: an axis of 2^16 cells, and 2^36 cells in all (64 GiB per
/// double per cell), far past what one node holds but safe for the indices.
constexpr int kMostCellsPerAxis = 1 << 16;
constexpr double kMostCells = 68719476736.0;

std::string listed(const std::vector<std::string>& names) {
  std::string s;
  for (const auto& n : names) s += (s.empty() ? "" : ", ") + n;
  return s;
}
}  // namespace

const Schema& Domain::schema() {
  static const Schema s = [] {
    auto faces = std::make_shared<Schema>("What the box does at each pair of faces (a registered boundary type).");
    const std::vector<std::string> kinds = BoundaryRegistry::instance().names();
    faces->choice("x", kinds, "faces normal to x").fallback("periodic");
    faces->choice("y", kinds, "faces normal to y: walls or Lees-Edwards planes carry the imposed shear")
        .fallback("periodic");
    faces->choice("z", kinds, "faces normal to z").fallback("periodic");
    Schema s("The simulation box in lattice cells, its boundaries and the imposed shear (x velocity, y gradient).");
    s.int_vector3("cells", "lattice cells along x, y, z").at_least(1).mandatory();
    s.block("boundary", faces, "a boundary type per axis: " + listed(kinds)).fallback("{}");
    s.real("shear_rate", dim::rate,
           "imposed shear rate du_x/dy; needs walls or lees_edwards on y. With shear_stress: the rate the control "
           "starts from (default shear_stress over the fluid's viscosity)");
    s.real("shear_stress", dim::stress,
           "imposed shear stress sigma_xy of the suspension in place of an imposed rate: the rate follows it "
           "(the shear_control block says how); needs walls or lees_edwards on y")
        .above(0);
    s.real("sigma_tilde", dim::none,
           "imposed shear stress in units of the critical load's onset stress sigma_0 = F_CL / (6 pi R^2), in "
           "place of shear_stress; needs domain.shear_rate, the rate the control starts from")
        .above(0);
    s.real("pressure", dim::stress,
           "imposed particle pressure P = -tr(sigma_particle) / 3: the box's height along y follows it and the "
           "volume fraction is an output (the pressure_control block says how); lattice-free media only, with "
           "periodic or lees_edwards y faces")
        .above(0);
    s.real("lees_edwards_offset", dim::length, "x displacement of the image above the Lees-Edwards plane at t = 0")
        .fallback("0");
    return s;
  }();
  return s;
}

Domain Domain::from_config(const ConfigNode& node, double viscosity) {
  const ConfigNode faces = node.block("boundary");
  std::array<std::string, 3> names;
  for (int a = 0; a < 3; ++a) names[static_cast<std::size_t>(a)] = faces.text(std::string(1, kAxes[a]));
  std::optional<double> stress;
  if (node.has("shear_stress")) stress = node.real("shear_stress");
  if (node.has("sigma_tilde")) {
    if (stress) node.fail("sigma_tilde", "and domain.shear_stress are both set; give the stress one way.");
    if (!node.has("shear_rate"))
      node.fail("sigma_tilde", "needs domain.shear_rate, the rate the control starts from: sigma_0, and so the "
                               "stress, is known only once the bodies and the critical load are set up.");
    stress = std::numeric_limits<double>::quiet_NaN();  // set_onset_stress() gives it
  }
  const double shear_rate = node.has("shear_rate") ? node.real("shear_rate") : stress ? *stress / viscosity : 0.0;
  if (stress && !(shear_rate > 0.0))
    node.fail("shear_rate", "= " + std::to_string(shear_rate) +
                                " would start the imposed shear stress from rest or backwards; give a positive rate "
                                "(or leave it out: the stress over the fluid's viscosity).");
  const std::array<int, 3> cells = node.int_vector3("cells");
  // Cell indices are 32-bit per axis and 64-bit overall: bound both, with the halo.
  double total = 1.0;
  for (int a = 0; a < 3; ++a) {
    const int n = cells[static_cast<std::size_t>(a)];
    if (n > kMostCellsPerAxis)
      node.fail("cells", "has " + std::to_string(n) + " cells along " + std::string(1, kAxes[a]) + ", more than the " +
                             std::to_string(kMostCellsPerAxis) + " an axis may have.");
    total *= n + 2.0;
  }
  if (total > kMostCells)
    node.fail("cells", "asks for " + std::to_string(total) + " cells with the halo, more than the " +
                           std::to_string(kMostCells) + " a box may have.");
  Domain domain(cells, names, shear_rate, node.real("lees_edwards_offset"));
  domain.imposed_stress_ = stress;
  if (node.has("sigma_tilde")) domain.reduced_stress_ = node.real("sigma_tilde");
  if (node.has("pressure")) {
    domain.imposed_pressure_ = node.real("pressure");
    if (!domain.face(1).periodic())
      node.fail("pressure", "is set, but the y faces are " + names[1] +
                                ": the box's height follows the pressure through periodic y faces (periodic or "
                                "lees_edwards).");
  }
  const std::string driver = stress ? "shear_stress" : "shear_rate";
  if (shear_rate != 0.0 && !domain.face(1).carries_shear()) {
    std::vector<std::string> carrying;
    for (const auto& n : BoundaryRegistry::instance().names())
      if (BoundaryRegistry::instance().find(n)->carries_shear()) carrying.push_back(n);
    node.fail(driver, "is set, but the y faces are " + names[1] +
                                ", which cannot carry it: set domain.boundary.y to one of " + listed(carrying) + ".");
  }
  if (shear_rate != 0.0 && !(domain.face(0).periodic() && !domain.face(0).sliding()))
    node.fail(driver, "is set, but the x faces are " + names[0] + ": the sheared direction x must be periodic.");
  if (node.real("lees_edwards_offset") != 0.0 && !domain.face(1).sliding())
    node.fail("lees_edwards_offset", "is set, but domain.boundary.y (" + names[1] + ") does not slide.");
  for (int a = 0; a < 3; ++a) domain.face(a).check(domain, a, faces, std::string(1, kAxes[a]));
  return domain;
}

Domain::Domain(std::array<int, 3> cells, const std::array<std::string, 3>& boundaries, double shear_rate,
               double offset0)
    : cells_(cells),
      length_(double(cells[0]), double(cells[1]), double(cells[2])),
      shear_rate_(shear_rate),
      offset_at_change_(offset0) {
  for (std::size_t a = 0; a < 3; ++a) {
    faces_[a] = BoundaryRegistry::instance().find(boundaries[a]);
    if (!faces_[a])
      throw std::invalid_argument("Domain: no boundary type '" + boundaries[a] + "' (registered: " +
                                  listed(BoundaryRegistry::instance().names()) + ")");
  }
}

double Domain::image_shift(double time) const {
  if (!face(1).sliding()) return 0.0;
  const double lx = length_.x();
  const double d = std::fmod(offset_at_change_ + image_velocity() * (time - changed_at_), lx);
  return d < 0 ? d + lx : d;
}

void Domain::set_shear_rate(double rate, double time) {
  offset_at_change_ = image_shift(time);
  strain_at_change_ = strain(time);
  changed_at_ = time;
  shear_rate_ = rate;
}

void Domain::set_onset_stress(double sigma_0) {
  if (reduced_stress_) imposed_stress_ = *reduced_stress_ * sigma_0;
}

void Domain::set_height(double height, double time) {
  offset_at_change_ = image_shift(time);
  strain_at_change_ = strain(time);
  changed_at_ = time;
  length_.y() = height;
}

void Domain::archive(StateArchive& a) {
  a.value("domain.shear_rate", shear_rate_);
  a.value("domain.offset_at_change", offset_at_change_);
  a.value("domain.changed_at", changed_at_);
  a.value("domain.strain_at_change", strain_at_change_);
  if (imposed_pressure_) {
    a.value("domain.height", length_.y());
    a.value("domain.dilation_rate", dilation_rate_);
  }
}

void Domain::wrap(Eigen::Vector3d& x, Eigen::Vector3d& v, double time) const {
  const Eigen::Vector3d L = length();
  if (face(1).periodic()) {
    const double images = std::floor(x.y() / L.y());  // planes crossed upwards (negative: downwards)
    v.y() -= images * dilation_rate_ * L.y();
    if (images != 0.0 && face(1).sliding()) {
      x.y() -= images * L.y();
      x.x() -= images * image_shift(time);
      v.x() -= images * image_velocity();
      if (x.y() >= L.y()) x.y() = 0.0;  // rounding of a tiny negative y
    }
  }
  for (int a = 0; a < 3; ++a)
    if (face(a).periodic()) {
      x[a] = std::fmod(x[a], L[a]);
      if (x[a] < 0.0) x[a] += L[a];
      if (x[a] >= L[a]) x[a] = 0.0;  // fmod of a tiny negative number rounds up to L
    }
}

Eigen::Vector3d Domain::separation(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double time,
                                   Eigen::Vector3d* image_velocity) const {
  const Eigen::Vector3d L = length();
  Eigen::Vector3d d = b - a;
  if (image_velocity) image_velocity->setZero();
  if (face(1).periodic() && std::abs(d.y()) > 0.5 * L.y()) {
    const double sign = d.y() > 0 ? -1.0 : 1.0;  // use b's image below (-1) or above (+1)
    d.y() += sign * L.y();
    if (image_velocity) image_velocity->y() = sign * dilation_rate_ * L.y();
    if (face(1).sliding()) {
      d.x() += sign * image_shift(time);
      if (image_velocity) image_velocity->x() = sign * this->image_velocity();
    }
  }
  for (int axis : {0, 2})
    if (face(axis).periodic())
      d[axis] -= L[axis] * std::round(d[axis] / L[axis]);
  return d;
}

std::string Domain::describe() const {
  std::ostringstream s;
  s << "  box " << cells_[0] << " x " << cells_[1] << " x " << cells_[2]
    << " cells; faces x: " << face(0).name() << ", y: " << face(1).name() << ", z: " << face(2).name();
  if (imposed_pressure_)
    s << "; particle pressure " << *imposed_pressure_ << " (lattice) imposed, the height following it";
  if (imposed_stress_)
    s << "; shear stress " << *imposed_stress_ << " (lattice) imposed, the rate starting at " << shear_rate_ << " /dt";
  else if (sheared())
    s << "; shear rate " << shear_rate_ << " /dt (lattice)";
  s << "\n";
  return s.str();
}

}  // namespace oobleck
