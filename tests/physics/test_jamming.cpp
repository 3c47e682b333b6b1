// Dry jamming by slow compression at a set pressure (scenarios/granular/):
// frictionless spheres jam isostatically with Z = 2d = 6 on the backbone
// (O'Hern et al., Phys. Rev. E 68, 011306, 2003) at phi_J ~ 0.64; strongly
// frictional ones (mu = 10) towards Z = d + 1 = 4 at phi_J ~ 0.55-0.57
// (Silbert, Soft Matter 6, 2918, 2010: Z = 4.1, phi = 0.555 at mu = 10).
// Measured (219 spheres, 10 % polydisperse, December 2026): frictionless
// phi_J = 0.628, Z = 5.70 with rattlers, 5.90 without; mu = 10: phi_J =
// 0.567, Z = 3.56 with rattlers, 4.08 without.
#include <catch2/catch.hpp>

#include "framework/contacts/Coordination.hpp"
#include "framework/sim/Simulation.hpp"
#include "tests/support/TestSupport.hpp"

using namespace oobleck;

namespace {

double result(const Run& run, const std::string& name) {
  for (const auto& r : run.simulation().results())
    if (r.name == name) return r.value;
  FAIL("no result " << name);
  return 0;
}

/// Four fixed spheres (a = 2) on a line at x = 4, 8.001, `third` and 24, in
/// a repulsion layer of d_c = 0.004, and `extra` modules.
std::string row_of_spheres(double third, const std::string& extra = "") {
  return "units: {tau: 1.0}\n"
         "domain: {cells: [32, 16, 16]}\n"
         "run: {steps: 1}\n"
         "modules:\n"
         "  shape_clumps:\n"
         "    placement: list\n"
         "    radius: 2\n"
         "    bodies: [{position: [4, 8, 8], prescribed: true}, {position: [8.001, 8, 8], prescribed: true},\n"
         "             {position: [" +
         test::num(third) +
         ", 8, 8], prescribed: true}, {position: [24, 8, 8], prescribed: true}]\n"
         "  repulsion: {c0: 1.0e-3, thickness: 0.004}\n" +
         extra;
}

}  // namespace

TEST_CASE("frictionless spheres jam with six contacts each", "[physics][jamming][slow]") {
  Run run = test::make_run("granular/jamming_frictionless.yaml");
  run.execute();
  std::vector<int> scratch;
  const auto z = contacts::coordination(run.simulation().contact_store(), run.simulation().bodies(), 4, scratch);
  const double phi = result(run, "compression.volume_fraction");
  INFO("phi_J " << phi << ", Z " << z.all << ", without " << z.rattlers << " rattlers " << z.backbone);
  CHECK(z.backbone == Approx(6.0).margin(0.3));
  CHECK(phi == Approx(0.64).margin(0.03));
  CHECK(result(run, "compression.pressure") == Approx(1e-2).epsilon(0.05));  // settled at the target pressure
}

TEST_CASE("strongly frictional spheres jam looser with about four contacts each", "[physics][jamming][slow]") {
  Run run = test::make_run("granular/jamming_frictional.yaml");
  run.execute();
  std::vector<int> scratch;
  const auto z = contacts::coordination(run.simulation().contact_store(), run.simulation().bodies(), 2, scratch);
  const double phi = result(run, "compression.volume_fraction");
  INFO("phi_J " << phi << ", Z " << z.all << ", without " << z.rattlers << " rattlers " << z.backbone);
  CHECK(z.backbone == Approx(4.1).margin(0.3));
  CHECK(phi == Approx(0.56).margin(0.02));
}

TEST_CASE("the coordination number peels rattlers off", "[physics][jamming]") {
  // Three spheres in a row touching (each end has one contact) and one
  // apart: Z = 2 * 2 / 4 = 1; with least = 2 every body is a rattler.
  Run run = test::make_run_text(row_of_spheres(12.002));
  run.step();
  std::vector<int> scratch;
  auto z = contacts::coordination(run.simulation().contact_store(), run.simulation().bodies(), 1, scratch);
  CHECK(z.all == Approx(1.0));
  CHECK(z.rattlers == 1);
  CHECK(z.backbone == Approx(4.0 / 3.0));
  z = contacts::coordination(run.simulation().contact_store(), run.simulation().bodies(), 2, scratch);
  CHECK(z.rattlers == 4);
  CHECK(z.backbone == 0.0);
}

TEST_CASE("the frictional particle fraction counts bodies with a frictional contact", "[physics][jamming]") {
  // Three spheres in a row at gaps 0.001 and 0.002 in the layer (d_c =
  // 0.004: |F_n| = 0.5625 and 0.125) and one apart; a critical load of 0.3
  // makes the first pair frictional only. The paper's f counts particles:
  // 2 of 4 (f_p = 0.5); the contacts' fraction is 1 of 2.
  Run run = test::make_run_text(row_of_spheres(12.003, "  critical_load: {force: 0.3}\n"));
  run.step();
  std::vector<int> scratch;
  const auto z = contacts::coordination(run.simulation().contact_store(), run.simulation().bodies(), 2, scratch);
  CHECK(z.contacts == 2);
  CHECK(z.frictional == 1);
  CHECK(z.frictional_bodies == 2);
}
