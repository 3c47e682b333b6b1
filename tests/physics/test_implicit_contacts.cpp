// The pair pipeline's implicit integration (contacts.integration: implicit,
// framework/contacts/ImplicitNetwork.hpp) against the explicit one and the
// laws themselves: the equilibrium gap of a pressed pair (the paper's eq. 1
// balanced by the push), the lubricated squeeze (Jeffrey & Onishi 1984, the
// explicit strategy at fine sub-steps as reference), Luding's (2008) stick
// and slip bounds, action equals reaction and the conservation of momentum,
// a pair held at 10^4 F_CL with one sub-step per fluid step, and the refusal
// of bad settings.
#include <catch2/catch.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <string>

#include "framework/core/BlockAverage.hpp"
#include "framework/core/Error.hpp"
#include "framework/sim/Simulation.hpp"
#include "modules/lubrication/Lubrication.hpp"
#include "tests/support/TestSupport.hpp"

using namespace oobleck;

namespace {

/// A fixed sphere at x = 20 and a free one (a = 4, density 2) at
/// 28 + gap0, pushed towards it by `push`, Stokes drag for damping.
std::string pressed_pair(double gap0, double push, const std::string& contacts, const std::string& extra = "",
                         const std::string& smallest_gap = "0.01") {
  return "units: {tau: 1.0}\n"
         "domain: {cells: [48, 24, 24]}\n"
         "run: {steps: 1}\n"
         "contacts: {" +
         contacts +
         "}\n"
         "modules:\n"
         "  shape_clumps:\n"
         "    placement: list\n"
         "    radius: 4\n"
         "    density: 2\n"
         "    body_force: [" +
         test::num(-push) +
         ", 0, 0]\n"
         "    bodies: [{position: [20, 12, 12], prescribed: true}, {position: [" +
         test::num(28.0 + gap0) +
         ", 12, 12]}]\n"
         "  coupling_stokes_drag: {}\n"
         "  repulsion: {c0: 1.0e-3, smallest_gap_relative: " +
         smallest_gap + "}\n" + extra;
}

double gap_of(const Run& run) {
  const auto& b = run.simulation().bodies();
  return (b.position[1] - b.position[0]).norm() - 8.0;
}

}  // namespace

TEST_CASE("implicit contacts settle a pressed pair at the explicit strategy's gap", "[physics][contacts][implicit]") {
  // At rest F_rep(d) = push on both strategies; 1e-6 relative (the bound).
  const std::string lubrication = "  lubrication: {}\n";
  Run explicit_run = test::make_run_text(pressed_pair(0.02, 0.05, "integration: explicit", lubrication));
  Run implicit_run = test::make_run_text(pressed_pair(0.02, 0.05, "integration: implicit", lubrication));
  for (int s = 0; s < 4000; ++s) explicit_run.step(), implicit_run.step();
  INFO("explicit " << gap_of(explicit_run) << ", implicit " << gap_of(implicit_run) << "; sub-steps "
                   << explicit_run.simulation().clock().substeps << " and "
                   << implicit_run.simulation().clock().substeps);
  CHECK(gap_of(implicit_run) == Approx(gap_of(explicit_run)).epsilon(1e-6));
  CHECK(implicit_run.simulation().clock().substeps == 1);
  CHECK(implicit_run.simulation().contact_store().stats.overlaps == 0);
}

TEST_CASE("implicit contacts hold a pair pressed at 10^4 F_CL with one sub-step per fluid step",
          "[physics][contacts][implicit]") {
  // F_CL = 0.01, push 100 from a gap of 2e-5 dx, inside the layer: it
  // (smallest_gap 1e-4 d_c, so that it can hold 100) balances the push at
  // d ~ c0 / push = 1e-5 dx, where its spring constant c0 / d^2 = 1e7 asks
  // an explicit step for dt < 2 sqrt(m_red / k) = 0.015: here dt = 1.
  // (From a gap of 0.05 the sphere arrives at 0.02 dx per step, faster than
  // the layer, which can take up 9e-3 of energy, can stop: ½ m u^2 = 0.12.)
  Run run = test::make_run_text(pressed_pair(2e-5, 100.0, "integration: implicit, adaptive: false",
                                             "  lubrication: {}\n"
                                             "  critical_load: {force: 0.01}\n"
                                             "  friction_luding: {mu: 0.5, stiffness: 0.01}\n",
                                             "1.0e-4"));
  for (int s = 0; s < 1500; ++s) run.step();
  const double gap = gap_of(run);
  // F_rep(d) = c0 (d - d_c)^2 / (d d_c^2) with c0 = 1e-3, d_c = 0.004
  const double c0 = 1e-3, dc = 0.004;
  const double force = c0 * (gap - dc) * (gap - dc) / (gap * dc * dc);
  INFO("gap " << gap);
  CHECK(gap > 0.0);
  CHECK(force == Approx(100.0).epsilon(1e-6));
  CHECK(run.simulation().clock().substeps == 1);
  CHECK(run.simulation().contact_store().stats.overlaps == 0);
}

TEST_CASE("Newton-corrected implicit contacts stop a pair driven at 10^4 F_CL into the layer in one sub-step",
          "[physics][contacts][implicit]") {
  // The pair of the test above driven from a gap of 0.05 dx: it crosses the
  // lubrication range and the layer at up to 0.02 dx per step, where the
  // linearly implicit step, its squeeze resistance and layer linearised at
  // the step's starting gap, closes the gap past contact (bench/README.md,
  // "Where each strategy fails"). Newton's corrections (contacts.newton_iterations)
  // make the step backward Euler in the gap, which keeps it positive: the
  // pair comes to rest where the layer balances the push (1e-6 relative).
  const std::string laws = "  lubrication: {}\n"
                           "  critical_load: {force: 0.01}\n"
                           "  friction_luding: {mu: 0.5, stiffness: 0.01}\n";
  Run run = test::make_run_text(
      pressed_pair(0.05, 100.0, "integration: implicit, adaptive: false, newton_iterations: 30", laws, "1.0e-4"));
  double closest = 1.0;
  for (int s = 0; s < 1500; ++s) {
    run.step();
    closest = std::min(closest, gap_of(run));
  }
  const double gap = gap_of(run), c0 = 1e-3, dc = 0.004;
  const double force = c0 * (gap - dc) * (gap - dc) / (gap * dc * dc);
  INFO("gap " << gap << ", closest " << closest);
  CHECK(closest > 0.0);
  CHECK(force == Approx(100.0).epsilon(1e-6));
  CHECK(run.simulation().clock().substeps == 1);
  CHECK(run.simulation().contact_store().stats.overlaps == 0);
  // the same without the corrections overlaps
  Run linear = test::make_run_text(
      pressed_pair(0.05, 100.0, "integration: implicit, adaptive: false, overlap: count", laws, "1.0e-4"));
  for (int s = 0; s < 1500; ++s) linear.step();
  CHECK(linear.simulation().contact_store().stats.overlaps > 0);
}

TEST_CASE("implicit contacts follow the explicit lubricated squeeze within 1 %", "[physics][contacts][implicit]") {
  // A sphere pushed through the lubrication range towards a fixed one:
  // the lubrication force along the way, sampled as the gap closes from 0.5
  // to 0.02 dx, against the explicit strategy at fine sub-steps.
  const std::string lubrication = "  lubrication: {}\n";
  Run reference = test::make_run_text(pressed_pair(0.8, 0.01, "integration: explicit, stiffness_fraction: 0.05",
                                                   lubrication));
  Run run = test::make_run_text(pressed_pair(0.8, 0.01, "integration: implicit", lubrication));
  const auto squeeze_at = [](Run& r, double gap) {
    while (gap_of(r) > gap) r.step();
    return r.simulation().contact_store().force_lubrication[0].norm();
  };
  for (double gap : {0.5, 0.2, 0.1, 0.05, 0.02}) {
    const double expected = squeeze_at(reference, gap), got = squeeze_at(run, gap);
    INFO("gap " << gap << ": explicit " << expected << ", implicit " << got);
    CHECK(got == Approx(expected).epsilon(0.01));
  }
}

TEST_CASE("implicit contacts keep Luding's stick and slip bounds", "[physics][contacts][implicit]") {
  // Two spheres at a fixed gap inside the layer (F_rep = c0 / (2 d_c) = 0.125),
  // one sliding past the other at 1e-4 per step: the spring sticks at
  // F = -k_t xi while k_t |xi| <= mu_s F_n, then slides at mu_k F_n, never
  // stretching beyond mu_s F_n / k_t, with F_n = F_rep - F_CL (to round-off).
  const double mu = 0.4, kt = 5.0, critical = 0.05;
  Run run = test::make_run_text(
      "units: {tau: 1.0}\n"
      "domain: {cells: [48, 24, 24]}\n"
      "run: {steps: 1}\n"
      "contacts: {integration: implicit}\n"
      "modules:\n"
      "  shape_clumps:\n"
      "    placement: list\n"
      "    radius: 4\n"
      "    bodies: [{position: [20, 12, 12], prescribed: true},\n"
      "             {position: [28.002, 12, 12], velocity: [0, 1.0e-4, 0], prescribed: true}]\n"
      "  repulsion: {c0: 1.0e-3}\n"
      "  critical_load: {force: " +
      test::num(critical) + "}\n  friction_luding: {mu: " + test::num(mu) + ", stiffness: " + test::num(kt) + "}\n");
  auto& store = run.simulation().contact_store();
  bool stuck = false, slid = false;
  for (int s = 0; s < 200; ++s) {
    run.step();
    REQUIRE(store.frictional[0] == 1);
    // the gate's normal force: the layer at the sub-step's starting gap
    const double d = store.gap[0], c0 = 1e-3, dc = 0.004;
    const double friction_normal = c0 * (d - dc) * (d - dc) / (d * dc * dc) - critical;
    const double spring = store.history(0).vector(0).norm(), force = store.force_friction[0].norm();
    INFO("step " << s << ": F_n " << friction_normal << ", friction " << force << ", k_t |xi| " << kt * spring);
    CHECK(kt * spring <= mu * friction_normal * (1 + 1e-12));
    CHECK((store.force_friction[0] + kt * store.history(0).vector(0)).norm() <= 1e-12 * force);
    if (force < mu * friction_normal * (1 - 1e-12)) {
      stuck = true;
      CHECK(!slid);  // once sliding at constant speed it keeps sliding
    } else {
      slid = true;
      CHECK(force == Approx(mu * friction_normal).epsilon(1e-12));
    }
  }
  CHECK(stuck);
  CHECK(slid);
}

TEST_CASE("implicit friction follows the explicit strategy with a stiff spring at one sub-step per fluid step",
          "[physics][contacts][implicit]") {
  // The free sphere pressed on the fixed one (F_n = push - F_CL = 0.04) and
  // pushed along y by 0.01 < mu F_n: the spring holds and the sphere rolls
  // and creeps round the fixed one against its Stokes drag. k_t = 5e4 gives
  // k_t dt^2 / m_red = 93 at one sub-step per fluid step, where an explicit
  // spring needs dt < 2 sqrt(m_red / k_t) = 0.2; the reference is the
  // explicit strategy at a quarter of its default stiffness fraction (about
  // 200 sub-steps per fluid step). The friction force and the displacement
  // agree within 1 % as the sphere goes round.
  const std::string friction = "  critical_load: {force: 0.01}\n  friction_luding: {mu: 0.5, stiffness: 5.0e4}\n";
  const auto scene = [&](const std::string& contacts) {
    std::string text = pressed_pair(0.0035, 0.05, contacts, friction);
    const std::string push = "body_force: [" + test::num(-0.05) + ", 0, 0]";
    text.replace(text.find(push), push.size(), "body_force: [" + test::num(-0.05) + ", 0.01, 0]");
    return text;
  };
  Run reference = test::make_run_text(scene("integration: explicit, stiffness_fraction: 0.05"));
  Run run = test::make_run_text(scene("integration: implicit, adaptive: false"));
  const Eigen::Vector3d start = run.simulation().bodies().position[1];
  for (int sample = 1; sample <= 4; ++sample) {
    // the friction force averaged over the window: the explicit spring rings
    // at its period 2 pi sqrt(m_red / k_t) = 0.65 fluid steps, which the
    // implicit step damps
    Eigen::Vector3d friction = Eigen::Vector3d::Zero(), expected_friction = Eigen::Vector3d::Zero();
    for (int s = 0; s < 100; ++s) {
      reference.step(), run.step();
      friction += run.simulation().contact_store().force_friction[0] / 100.0;
      expected_friction += reference.simulation().contact_store().force_friction[0] / 100.0;
    }
    REQUIRE(run.simulation().contact_store().frictional[0] == 1);
    const Eigen::Vector3d moved = run.simulation().bodies().position[1] - start;
    const Eigen::Vector3d expected = reference.simulation().bodies().position[1] - start;
    INFO("steps " << 100 * sample - 99 << " to " << 100 * sample << ": friction " << friction.transpose()
                  << " against " << expected_friction.transpose() << "; displacement " << moved.transpose()
                  << " against " << expected.transpose() << "; sub-steps "
                  << reference.simulation().clock().substeps);
    CHECK((friction - expected_friction).norm() <= 0.01 * expected_friction.norm());
    CHECK((moved - expected).norm() <= 0.01 * expected.norm());
  }
  CHECK(run.simulation().clock().substeps == 1);
  CHECK(run.simulation().contact_store().stats.overlaps == 0);
}

TEST_CASE("implicit_friction auto solves for the spring only where its explicit bound asks for over 4 sub-steps",
          "[unit][contacts][implicit]") {
  // The pressed pair of the test above, rolling under the side push. auto
  // estimates on the lightest pair of free spheres, m_red = m / 2, twice
  // the pressed pair's 93 for k_t dt^2 / m_red: k_t = 5e4 asks for
  // sqrt(186) / 0.2 = 68 sub-steps per fluid step (stiffness_fraction 0.2),
  // k_t = 100 for 3.0. auto must run bit for bit as true in the first case
  // and as false in the second.
  const auto scene = [](double stiffness, const std::string& choice) {
    std::string text = pressed_pair(0.0035, 0.05, "integration: implicit, implicit_friction: " + choice,
                                    "  critical_load: {force: 0.01}\n  friction_luding: {mu: 0.5, stiffness: " +
                                        test::num(stiffness) + "}\n");
    const std::string push = "body_force: [" + test::num(-0.05) + ", 0, 0]";
    text.replace(text.find(push), push.size(), "body_force: [" + test::num(-0.05) + ", 0.01, 0]");
    return text;
  };
  for (const auto& [stiffness, equivalent] : {std::pair{5.0e4, "true"}, std::pair{1.0e2, "false"}}) {
    Run automatic = test::make_run_text(scene(stiffness, "auto"));
    Run chosen = test::make_run_text(scene(stiffness, equivalent));
    Run other = test::make_run_text(scene(stiffness, std::string(equivalent) == "true" ? "false" : "true"));
    for (int s = 0; s < 50; ++s) automatic.step(), chosen.step(), other.step();
    INFO("k_t = " << stiffness << ": auto should run as implicit_friction: " << equivalent);
    REQUIRE(automatic.simulation().contact_store().frictional[0] == 1);
    const auto& position = [](const Run& run) { return run.simulation().bodies().position[1]; };
    CHECK(position(automatic) == position(chosen));
    CHECK(position(automatic) != position(other));
  }
}

TEST_CASE("implicit contacts: action equals reaction and momentum is conserved", "[physics][contacts][implicit]") {
  // Three free spheres in a row squeezed together, no drag: the contact
  // loads are internal, so the total momentum only changes by the external
  // push; with and without Newton's corrections (which act in the first
  // steps of the squeeze).
  for (const char* contacts : {"{integration: implicit}", "{integration: implicit, newton_iterations: 10}"}) {
    INFO("contacts: " << contacts);
    Run run = test::make_run_text(
        "units: {tau: 1.0}\n"
        "domain: {cells: [48, 24, 24]}\n"
        "run: {steps: 1}\n"
        "contacts: " +
        std::string(contacts) +
        "\n"
        "modules:\n"
        "  shape_clumps:\n"
        "    placement: list\n"
        "    radius: 4\n"
        "    bodies: [{position: [12, 12, 12], velocity: [1.0e-3, 0, 0]}, {position: [20.01, 12.3, 12]},\n"
        "             {position: [28.02, 12, 12.2], velocity: [-1.0e-3, 1.0e-4, 0], angular_velocity: [0, 0, "
        "1.0e-3]}]\n"
        "  lubrication: {}\n"
        "  repulsion: {c0: 1.0e-3}\n"
        "  critical_load: {force: 1.0e-4}\n"
        "  friction_luding: {mu: 0.5, stiffness: 0.05}\n");
    const auto& b = run.simulation().bodies();
    const Eigen::Vector3d before = b.momentum();
    for (int s = 0; s < 300; ++s) run.step();
    const Eigen::Vector3d after = b.momentum();
    INFO("momentum before " << before.transpose() << ", after " << after.transpose());
    CHECK((after - before).norm() <= 1e-14 * b.mass[0] * 1e-3 * 300);
    auto& store = run.simulation().contact_store();
    if (std::string(contacts).find("newton") != std::string::npos)
      CHECK(store.stats.interval_solves > store.stats.interval_substeps);  // corrections were made
    REQUIRE(store.size() >= 2);
    for (std::size_t p = 0; p < store.size(); ++p) {
      const auto& load = store.load[p];
      CHECK((store.force_lubrication[p] + store.force_normal[p] + store.force_friction[p] - load.force).norm() <=
            1e-15 * (1.0 + load.force.norm()));
    }
  }
}

TEST_CASE("bad implicit-contact settings are refused naming the key", "[unit][contacts][implicit]") {
  const auto scene = [](const std::string& contacts) { return pressed_pair(0.02, 0.05, contacts); };
  CHECK_THROWS_WITH(test::make_run_text(scene("integration: rosenbrock")),
                    Catch::Contains("integration") && Catch::Contains("explicit"));
  CHECK_THROWS_WITH(test::make_run_text(scene("integration: implicit, tolerance: -1e-6")),
                    Catch::Contains("tolerance"));
  CHECK_THROWS_WITH(test::make_run_text(scene("integration: implicit, max_iterations: 0")),
                    Catch::Contains("max_iterations"));
  CHECK_THROWS_WITH(test::make_run_text(scene("integration: implicit, friction_fraction: -0.5")),
                    Catch::Contains("friction_fraction"));
  CHECK_THROWS_WITH(test::make_run_text(scene("integration: implicit, implicit_friction: maybe")),
                    Catch::Contains("implicit_friction"));
  CHECK_THROWS_WITH(test::make_run_text(scene("integration: implicit, newton_iterations: -1")),
                    Catch::Contains("newton_iterations"));
  CHECK_THROWS_WITH(test::make_run_text(scene("integration: implicit, newton_tolerance: 0")),
                    Catch::Contains("newton_tolerance"));
}

TEST_CASE("implicit contacts give the dense frictional rheology of the explicit strategy at fine sub-steps",
          "[physics][contacts][implicit][slow]") {
  // scenarios/validation/shear_thickening.yaml at 20 /s: phi = 0.56, the
  // critical load, sigma_tilde about 5-40, most contacts frictional. The
  // reference is the explicit strategy at a quarter of its default stiffness
  // fraction (100-300 sub-steps per fluid step); the implicit strategy at
  // its defaults, friction in the solve, takes about 8 (friction_fraction
  // of the spring's interval at Stokes scale 300). Over two units of strain
  // this box's stress bursts make one packing's mu differ between the
  // strategies by more than its block errors (measured on an AMD EPYC: seed
  // 1, 0.568 +- 0.038 against 0.464 +- 0.023; seed 2, 0.504 +- 0.026 against
  // 0.569 +- 0.026), so the test averages two packings and takes the
  // larger of the block errors' and the two differences' spread as the
  // error of the mean difference, which must lie within two of it. Without
  // the friction_fraction bound (2 sub-steps) friction in the solve gave mu
  // 0.649 +- 0.021 and f 0.24 against 0.71: too long a step damps the
  // network's elastic response. eta_r is not compared (its bursts are
  // larger still); bench/README.md compares whole runs of the paper's system.
  using test::steady;
  const auto point = [&](const std::vector<std::string>& overrides) {
    Run run = test::make_run("validation/shear_thickening.yaml", overrides);
    run.execute();
    return std::array{steady(run, "macroscopic_friction"), steady(run, "substeps_mean")};
  };
  std::vector<double> differences;
  double variance = 0.0;
  for (const char* seed : {"1", "2"}) {
    const std::string packing = std::string("modules.shape_clumps.packing.seed=") + seed;
    const auto reference = point({"domain.shear_rate=20 /s", "contacts.stiffness_fraction=0.05", packing});
    const auto implicit = point({"domain.shear_rate=20 /s", "contacts.integration=implicit", packing});
    INFO("seed " << seed << ": mu " << implicit[0].mean << " +- " << implicit[0].error << " against "
                 << reference[0].mean << " +- " << reference[0].error << "; sub-steps per fluid step "
                 << implicit[1].mean << " against " << reference[1].mean);
    CHECK(implicit[1].mean <= 0.25 * reference[1].mean);
    differences.push_back(implicit[0].mean - reference[0].mean);
    variance += implicit[0].error * implicit[0].error + reference[0].error * reference[0].error;
  }
  const double mean = 0.5 * (differences[0] + differences[1]);
  const double error = std::max(0.5 * std::sqrt(variance), 0.5 * std::abs(differences[0] - differences[1]));
  INFO("mean difference in mu " << mean << " +- " << error);
  CHECK(std::abs(mean) <= 2.0 * error);
}

TEST_CASE(
    "friction in the solve at the scenario's fluid step matches the explicit spring at four times the fluid steps",
    "[physics][contacts][implicit][lattice][slow]") {
  // scenarios/paper/base.yaml in a 48^3 box at 30 /s (sigma_tilde about 6,
  // most contacts frictional), double populations, strain 0.1-0.3. The
  // lattice's force on a body is evaluated once per fluid step; the explicit
  // friction spring's period spans 4.5 fluid steps at the file's Stokes
  // scale of 20 and 9 at four times the fluid steps per strain (scale 5).
  // The reference is the explicit spring at scale 5; friction in the solve
  // (implicit_friction: auto here) at the file's scale must agree with it
  // in mu within two combined standard errors. Measured on an AMD EPYC:
  // mu 0.744 +- 0.018 in the solve against 0.734 +- 0.018; the explicit
  // spring at the file's scale gives 0.810 +- 0.015, 3.2 combined errors off
  // (bench/README.md, "The explicit friction spring and the fluid step").
  using test::steady;
  const auto mu = [](const std::string& run_keys, const std::string& friction) {
    Run run = test::make_run("paper/base.yaml", {"domain.cells=[48, 48, 48]", "domain.shear_rate=30 /s", run_keys,
                                                 "modules.observers.discard_strain=0.1", "modules.observers.every=10",
                                                 "output.checkpoint_every=0", "modules.fluid_lbm.precision=double",
                                                 "contacts.implicit_friction=" + friction});
    run.execute();
    return steady(run, "macroscopic_friction");
  };
  const BlockAverage reference = mu("run={strain: 0.3, max_steps: 12024}", "false");
  const BlockAverage solved = mu("run={strain: 0.3, max_steps: 3006}", "auto");
  INFO("mu " << solved.mean << " +- " << solved.error << " against " << reference.mean << " +- " << reference.error);
  CHECK(std::abs(solved.mean - reference.mean) <= 2.0 * std::hypot(solved.error, reference.error));
}

TEST_CASE("the lubrication response is the Jeffrey-Onishi law's own Jacobian", "[physics][contacts][implicit]") {
  // The network solve sees lubrication through PairResponse: squeeze and
  // shear resistances on the contact velocity and the rotation block. The
  // law is linear in the velocities, so a unit change of each gives its
  // Jacobian exactly; for equal spheres the response reproduces it to
  // O(h / a) (the contact arms are a + h / 2, the law's coefficients use a).
  const double h = 0.01, a = 4.0;
  const JeffreyOnishi jo{1.0 / 6.0, 1.0, 1.0, 1.0, 4e-4, true};
  const LubricationLaw law(jo, false);
  contacts::PairState p;
  p.normal = Eigen::Vector3d::UnitX();
  p.gap = h;
  p.radius_i = p.radius_j = a;
  p.velocity.setZero();
  p.omega_i.setZero();
  p.omega_j.setZero();
  p.reduced_mass = 100.0;
  const contacts::PairResponse r = law.response(p);
  const auto load = [&](const Eigen::Vector3d& v, const Eigen::Vector3d& wi, const Eigen::Vector3d& wj) {
    contacts::PairState q = p;
    q.velocity = v, q.omega_i = wi, q.omega_j = wj;
    return jo(q);
  };
  const Eigen::Vector3d zero = Eigen::Vector3d::Zero(), n = p.normal, t = Eigen::Vector3d::UnitY();
  // squeeze and sliding: exact
  CHECK(load(n, zero, zero).force.dot(n) == Approx(-r.normal).epsilon(1e-12));
  CHECK(load(t, zero, zero).force.dot(t) == Approx(-r.tangential).epsilon(1e-12));
  // a turn of sphere i about z: the contact point moves by l_i (e_z x n)
  const Eigen::Vector3d e = Eigen::Vector3d::UnitZ();
  const double li = p.arm_i(), lj = p.arm_j();
  const Eigen::Vector3d force = -r.tangential * li * e.cross(n);
  const Eigen::Vector3d torque_i = li * n.cross(force) - r.rotation_ii * e;
  const Eigen::Vector3d torque_j = lj * n.cross(force) - r.rotation_ij * e;
  const contacts::PairLoad turned = load(zero, e, zero);
  const double tolerance = 2.0 * h / a;
  CHECK((turned.force - force).norm() <= tolerance * force.norm());
  CHECK((turned.torque_i - torque_i).norm() <= tolerance * torque_i.norm());
  CHECK((turned.torque_j - torque_j).norm() <= tolerance * torque_i.norm());
}
