// Lattice units and SI (framework/core/Units): dt from tau, conversions, report.
#include <catch2/catch.hpp>

#include "framework/core/Units.hpp"

using namespace oobleck;

TEST_CASE("the time step follows from dx, tau and the kinematic viscosity", "[units]") {
  // Water, dx = 0.5 um, tau = 0.8: nu_lattice = 0.1, dt = 0.1 (0.5e-6)^2 / 1.002e-6 s.
  const Units u = Units::physical(0.5e-6, 0.8, 1.002e-3, 1000.0);
  CHECK(u.viscosity_lattice() == Approx(0.1).epsilon(1e-15));
  CHECK(u.dt() == Approx(0.1 * 0.25e-12 / 1.002e-6).epsilon(1e-15));
  // The lattice viscosity converts back to the fluid's.
  CHECK(u.to_si(u.viscosity_lattice(), dim::kinematic_viscosity) == Approx(1.002e-6).epsilon(1e-14));
  CHECK(u.to_si(u.viscosity_lattice(), dim::dynamic_viscosity) == Approx(1.002e-3).epsilon(1e-14));
}

TEST_CASE("conversions round-trip and scale as their dimension", "[units]") {
  const Units u = Units::physical(2e-6, 1.0, 1e-3, 1000.0);
  for (const Dimension d : {dim::length, dim::time, dim::velocity, dim::force, dim::stress, dim::rate, dim::energy})
    CHECK(u.to_si(u.to_lattice(3.7, d), d) == Approx(3.7).epsilon(1e-14));
  CHECK(u.to_lattice(2e-6, dim::length) == Approx(1.0));
  CHECK(u.to_lattice(u.dt(), dim::time) == Approx(1.0));
  CHECK(u.to_lattice(1000.0, dim::density) == Approx(1.0));
  CHECK(u.to_lattice(1000.0 * 8e-18, dim::mass) == Approx(1.0));  // rho dx^3
}

TEST_CASE("lattice units are the identity", "[units]") {
  const Units u = Units::lattice(0.8);
  CHECK_FALSE(u.physical());
  CHECK(u.to_lattice(0.25, dim::velocity) == 0.25);
  CHECK(u.label(dim::velocity) == "lattice");
}

TEST_CASE("the report warns above a group's limit", "[units]") {
  Units u = Units::lattice(1.0);
  u.report("Mach", 0.05, 0.1, "speed over c_s");
  CHECK_FALSE(u.groups().front().exceeded());
  u.report("Mach", 0.2, 0.1, "speed over c_s");
  REQUIRE(u.groups().size() == 1);
  CHECK(u.groups().front().exceeded());
  CHECK_THAT(u.describe(), Catch::Contains("WARNING"));
}

TEST_CASE("the Stokes frame scales rates and force scales by s and leaves viscosity and inertia", "[units]") {
  // Stokes rescaling (DESIGN.md sec. 2): at fixed viscosity the overdamped dynamics at s times the rate with s
  // times the force scales is the physical one with time running s times faster.
  const Units plain = Units::physical(1e-6, 1.0, 1e-3, 1000.0);
  Units fast = plain;
  fast.set_stokes_scale(50.0);
  for (const Dimension d : {dim::rate, dim::velocity, dim::force, dim::energy, dim::stress, dim::stiffness,
                            dim::force_density, dim::acceleration})
    CHECK(fast.to_lattice(2.0, d) == Approx(50.0 * plain.to_lattice(2.0, d)).epsilon(1e-14));
  CHECK(fast.to_lattice(2.0, dim::time) == Approx(plain.to_lattice(2.0, dim::time) / 50.0).epsilon(1e-14));
  for (const Dimension d : {dim::length, dim::mass, dim::density, dim::dynamic_viscosity, dim::kinematic_viscosity,
                            dim::damping, dim::none})
    CHECK(fast.to_lattice(2.0, d) == Approx(plain.to_lattice(2.0, d)).epsilon(1e-14));
  // The invariants: eta gamma_dot a^2 / F_CL and the strain gamma_dot t.
  const double a = fast.to_lattice(4e-6, dim::length), eta = fast.to_lattice(1e-3, dim::dynamic_viscosity);
  CHECK(eta * fast.to_lattice(10.0, dim::rate) * a * a / fast.to_lattice(1e-10, dim::force) ==
        Approx(eta * plain.to_lattice(10.0, dim::rate) * a * a / plain.to_lattice(1e-10, dim::force)));
  CHECK(fast.to_lattice(10.0, dim::rate) * fast.to_lattice(0.3, dim::time) == Approx(3.0));
  CHECK(fast.to_si(fast.to_lattice(3.7, dim::stress), dim::stress) == Approx(3.7).epsilon(1e-14));
  // A dimension without a meaning in the frame is refused.
  CHECK_THROWS_WITH(Units::stokes_exponent(Dimension{-2, 1, -1}), Catch::Contains("run.max_steps"));
}
