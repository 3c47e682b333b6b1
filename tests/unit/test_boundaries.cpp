// Boundary types are registered by name (framework/core/BoundaryType.hpp):
// a new one is a class and a registration, and the Domain's geometry takes
// it like the built-in ones; the lattice fluid refuses a type that brings no
// halo rule (framework/fluid/HaloRule.hpp), naming the key.
#include <catch2/catch.hpp>

#include "framework/core/Domain.hpp"
#include "framework/core/Error.hpp"
#include "framework/fluid/HaloFill.hpp"

using namespace oobleck;

namespace {

/// Closed faces that do not move, with no halo rule.
class Closed final : public BoundaryType {
 public:
  bool periodic() const override { return false; }
};

void register_closed() {
  if (!BoundaryRegistry::instance().find("test_closed"))
    BoundaryRegistry::instance().add("test_closed", std::make_unique<Closed>());
}

}  // namespace

TEST_CASE("a registered boundary type sets the domain's geometry, and a lattice needs its halo rule", "[domain]") {
  register_closed();
  const Domain d({8, 8, 8}, {"periodic", "test_closed", "periodic"}, 0.0);
  CHECK(d.face(1).name() == "test_closed");
  CHECK(d.face(0).name() == "periodic");
  // Nothing wraps through closed faces; periodic x still does.
  Eigen::Vector3d x(9.0, 9.5, 1.0), v = Eigen::Vector3d::Zero();
  d.wrap(x, v, 0.0);
  CHECK(x.x() == 1.0);
  CHECK(x.y() == 9.5);
  // The nearest image is not taken across them: 7 cells apart stays 7.
  CHECK(d.separation({1.0, 0.5, 1.0}, {1.0, 7.5, 1.0}, 0.0).y() == 7.0);
  CHECK(d.separation({0.5, 1.0, 1.0}, {7.5, 1.0, 1.0}, 0.0).x() == -1.0);
  CHECK(d.image_shift(3.0) == 0.0);
  CHECK(d.face_velocity(1, 1).isZero());

  try {
    fluid::HaloFill fill(fluid::StencilTable::of<fluid::D3Q19>(), d);
    FAIL("a boundary type without a halo rule was taken by the lattice");
  } catch (const InputError& e) {
    const std::string m = e.what();
    CHECK(m.find("domain.boundary.y") != std::string::npos);
    CHECK(m.find("test_closed") != std::string::npos);
  }
  CHECK_THROWS_AS(Domain({8, 8, 8}, {"periodic", "no_such_type", "periodic"}, 0.0), std::invalid_argument);
}
