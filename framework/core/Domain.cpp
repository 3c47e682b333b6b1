#include "framework/core/Domain.hpp"

#include <cmath>
#include <sstream>

#include "framework/core/ConfigNode.hpp"
#include "framework/core/Error.hpp"
#include "framework/core/Schema.hpp"

namespace oobleck {

namespace {
constexpr const char* kAxes = "xyz";
/// Largest box: an axis of 2^16 cells, and 2^36 cells in all (64 GiB per
/// double per cell), far past what one node holds but safe for the indices.
constexpr int kMostCellsPerAxis = 1 << 16;
constexpr double kMostCells = 68719476736.0;

Boundary parse_boundary(const std::string& s) {
  if (s == "walls") return Boundary::walls;
  if (s == "lees_edwards") return Boundary::lees_edwards;
  return Boundary::periodic;
}
}  // namespace

const char* boundary_name(Boundary b) {
  switch (b) {
    case Boundary::periodic:
      return "periodic";
    case Boundary::walls:
      return "walls";
    case Boundary::lees_edwards:
      return "lees_edwards";
  }
  return "?";
}

const Schema& Domain::schema() {
  static const Schema s = [] {
    auto faces = std::make_shared<Schema>("What the box does at each pair of faces.");
    const std::vector<std::string> kinds{"periodic", "walls", "lees_edwards"};
    faces->choice("x", {"periodic", "walls"}, "faces normal to x").fallback("periodic");
    faces->choice("y", kinds, "faces normal to y: walls or Lees-Edwards planes carry the imposed shear")
        .fallback("periodic");
    faces->choice("z", {"periodic", "walls"}, "faces normal to z").fallback("periodic");
    Schema s("The simulation box in lattice cells, its boundaries and the imposed shear (x velocity, y gradient).");
    s.int_vector3("cells", "lattice cells along x, y, z").at_least(1).mandatory();
    s.block("boundary", faces, "periodic | walls | lees_edwards per axis").fallback("{}");
    s.real("shear_rate", dim::rate, "imposed shear rate du_x/dy; needs walls or lees_edwards on y").fallback("0");
    s.real("lees_edwards_offset", dim::length, "x displacement of the image above the Lees-Edwards plane at t = 0")
        .fallback("0");
    return s;
  }();
  return s;
}

Domain Domain::from_config(const ConfigNode& node) {
  const ConfigNode faces = node.block("boundary");
  std::array<Boundary, 3> b{};
  for (int a = 0; a < 3; ++a) b[static_cast<std::size_t>(a)] = parse_boundary(faces.text(std::string(1, kAxes[a])));
  const double shear_rate = node.real("shear_rate");
  if (shear_rate != 0.0 && b[1] == Boundary::periodic)
    node.fail("shear_rate", "is set, but the y faces are periodic: set domain.boundary.y to walls or lees_edwards.");
  if (shear_rate != 0.0 && b[0] != Boundary::periodic)
    node.fail("shear_rate", "is set, but the x faces are walls: the sheared direction x must be periodic.");
  if (b[1] == Boundary::lees_edwards && b[0] != Boundary::periodic)
    faces.fail("x", "= 'walls' cannot be combined with y: lees_edwards; the sheared direction x must be periodic.");
  if (node.real("lees_edwards_offset") != 0.0 && b[1] != Boundary::lees_edwards)
    node.fail("lees_edwards_offset", "is set, but domain.boundary.y is not lees_edwards.");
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
  return Domain(cells, b, shear_rate, node.real("lees_edwards_offset"));
}

Domain::Domain(std::array<int, 3> cells, std::array<Boundary, 3> boundaries, double shear_rate, double offset0)
    : cells_(cells), boundaries_(boundaries), shear_rate_(shear_rate), offset0_(offset0) {}

Eigen::Vector3d Domain::wall_velocity(int axis, int side) const {
  if (axis != 1 || boundary(1) != Boundary::walls) return Eigen::Vector3d::Zero();
  return {shear_velocity(side == 0 ? 0.0 : cells_[1]), 0.0, 0.0};
}

double Domain::lees_edwards_offset(double time) const {
  const double lx = cells_[0];
  const double d = std::fmod(offset0_ + lees_edwards_velocity() * time, lx);
  return d < 0 ? d + lx : d;
}

void Domain::wrap(Eigen::Vector3d& x, Eigen::Vector3d& v, double time) const {
  const Eigen::Vector3d L = length();
  if (boundaries_[1] == Boundary::lees_edwards) {
    const double images = std::floor(x.y() / L.y());  // planes crossed upwards (negative: downwards)
    if (images != 0.0) {
      x.y() -= images * L.y();
      x.x() -= images * lees_edwards_offset(time);
      v.x() -= images * lees_edwards_velocity();
      if (x.y() >= L.y()) x.y() = 0.0;  // rounding of a tiny negative y
    }
  }
  for (int a = 0; a < 3; ++a)
    if (boundaries_[static_cast<std::size_t>(a)] != Boundary::walls) {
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
  if (boundaries_[1] != Boundary::walls && std::abs(d.y()) > 0.5 * L.y()) {
    const double sign = d.y() > 0 ? -1.0 : 1.0;  // use b's image below (-1) or above (+1)
    d.y() += sign * L.y();
    if (boundaries_[1] == Boundary::lees_edwards) {
      d.x() += sign * lees_edwards_offset(time);
      if (image_velocity) image_velocity->x() = sign * lees_edwards_velocity();
    }
  }
  for (int axis : {0, 2})
    if (boundaries_[static_cast<std::size_t>(axis)] != Boundary::walls)
      d[axis] -= L[axis] * std::round(d[axis] / L[axis]);
  return d;
}

std::string Domain::describe() const {
  std::ostringstream s;
  s << "  box " << cells_[0] << " x " << cells_[1] << " x " << cells_[2]
    << " cells; faces x: " << boundary_name(boundaries_[0]) << ", y: " << boundary_name(boundaries_[1])
    << ", z: " << boundary_name(boundaries_[2]);
  if (sheared()) s << "; shear rate " << shear_rate_ << " /dt (lattice)";
  s << "\n";
  return s.str();
}

}  // namespace oobleck
