// Noble-Torczynski coupling (modules/coupling_nt) against Stokes-flow references.
//  - Solid fraction: the fractions of a body summed over cells are its volume.
//  - Drag in a simple cubic array: K = F / (6 pi eta a U) against Zick & Homsy
//    (J. Fluid Mech. 115, 13, 1982, Table 2), scenarios/validation/sphere_array_drag.yaml.
//  - Torque on a sphere rotating in a simple cubic array: Hofmann et al.
//    (Physica A 1999, eqs. 5.1 and 5.5), T = 8 pi eta a^3 omega / (1 - phi - 1.95708 phi^(10/3)).
//  - Momentum: fluid and free bodies in a closed periodic box exchange it exactly.
#include <catch2/catch.hpp>

#include <cmath>
#include <fstream>
#include <numbers>
#include <sstream>

#include "framework/fluid/Fields.hpp"
#include "tests/support/TestSupport.hpp"

using namespace oobleck;

namespace {

double result(const Run& run, const std::string& name) {
  for (const auto& r : run.simulation().results())
    if (r.name == name) return r.value;
  FAIL("no result " << name);
  return 0;
}

/// Steady drag coefficient of sphere_array_drag.yaml in an N^3 box at volume fraction phi.
double drag_coefficient(int N, double phi, const std::string& op, const std::string& weighting,
                        const std::string& precision = "double") {
  const double a = N * std::cbrt(3.0 * phi / (4.0 * std::numbers::pi));
  const std::string n = std::to_string(N), c = test::num(N / 2.0);
  Run run =
      test::make_run("validation/sphere_array_drag.yaml",
                     {"domain.cells=[" + n + "," + n + "," + n + "]", "modules.shape_clumps.radius=" + test::num(a),
                      "modules.shape_clumps.bodies=[{position: [" + c + "," + c + "," + c + "], prescribed: true}]",
                      "modules.coupling_nt.operator=" + op, "modules.coupling_nt.weighting=" + weighting,
                      "modules.observers.every=250", "modules.fluid_lbm.precision=" + precision});
  double K = 0.0, before = -1.0;
  for (long steps = 0; steps < 40000; steps += 500) {
    for (int i = 0; i < 500; ++i) run.step();
    K = result(run, "validation.drag_coefficient_K");
    if (std::abs(K - before) < 1e-5 * K) break;
    before = K;
  }
  CHECK(result(run, "validation.volume_fraction") == Approx(phi).epsilon(1e-12));
  CHECK(result(run, "validation.radius_lattice") == Approx(a).epsilon(1e-12));
  return K;
}

/// Each variant with the largest relative errors measured (a = 4.5 and 7.4 in
/// a 24^3 box for the drag, a = 6 for the torque) plus a margin: the
/// tolerances this coupling reaches, not targets.
struct Variant {
  std::string op, weighting;
  double drag_tolerance, torque_tolerance;
};

const std::vector<Variant> kVariants{{"SC1", "B1", 0.03, 0.04}, {"SC1", "B2", 0.09, 0.08}, {"SC2", "B1", 0.12, 0.12},
                                     {"SC2", "B2", 0.19, 0.20}, {"SC3", "B1", 0.19, 0.10}, {"SC3", "B2", 0.10, 0.03}};

}  // namespace

TEST_CASE("the solid fractions of a body sum to its volume, across periodic and sheared faces", "[physics][coupling]") {
  for (const int lines : {4, 8}) {
    const std::string yaml =
        "domain: {cells: [24, 24, 24], boundary: {y: lees_edwards}, shear_rate: 0.001}\n"
        "run: {steps: 1}\nmodules:\n  fluid_lbm: {}\n  shape_clumps:\n    placement: list\n"
        "    radius: 4\n    bodies:\n      - {position: [0.3, 23.1, 11.7]}\n      - {position: [12, 12, 12]}\n"
        "  coupling_nt: {weighting: B1, lines: " +
        std::to_string(lines) + "}\n";
    Run run = test::make_run_text(yaml);
    const fluid::Lattice& lat = run.simulation().lattice();
    double sum = 0.0;
    for (int z = 0; z < 24; ++z)
      for (int y = 0; y < 24; ++y)
        for (int x = 0; x < 24; ++x) sum += lat.solid()->weight()[lat.index(x, y, z)];
    INFO("lines = " << lines);
    CHECK(sum == Approx(2 * 4.0 / 3.0 * std::numbers::pi * 64).epsilon(1e-3));
  }
}

TEST_CASE("a body across the sheared face keeps its volume while the offset slides its image", "[physics][coupling]") {
  // With a remap distance, a body near the y faces has its images mapped
  // anew (alone) each time the Lees-Edwards offset slides 0.05 dx past
  // their last mapping, its own cells only once it moves that far: both
  // parts must stay entered exactly once.
  const std::string yaml =
      "domain: {cells: [24, 24, 24], boundary: {y: lees_edwards}, shear_rate: 0.001}\n"
      "run: {steps: 40}\nmodules:\n  fluid_lbm: {}\n  shape_clumps:\n    placement: list\n"
      "    radius: 4\n    bodies:\n      - {position: [0.3, 22.1, 11.7]}\n      - {position: [12, 12, 12]}\n"
      "  coupling_nt: {weighting: B1, remap_distance: 0.05}\n";
  Run run = test::make_run_text(yaml);
  const fluid::Lattice& lat = run.simulation().lattice();
  const double volume = 2 * 4.0 / 3.0 * std::numbers::pi * 64;
  for (int step = 0; step < 40; ++step) {  // the offset slides 0.024 dx a step, ~1 dx in all
    run.step();
    double sum = 0.0;
    for (int z = 0; z < 24; ++z)
      for (int y = 0; y < 24; ++y)
        for (int x = 0; x < 24; ++x) sum += lat.solid()->weight()[lat.index(x, y, z)];
    INFO("step " << step);
    REQUIRE(sum == Approx(volume).epsilon(1e-3));
  }
}

TEST_CASE("drag in a simple cubic array matches Zick and Homsy for every operator and weighting",
          "[physics][coupling]") {
  for (const auto& v : kVariants) {
    for (const auto& [phi, reference] : {std::pair{0.027, 2.008}, std::pair{0.125, 4.292}}) {
      const double K = drag_coefficient(24, phi, v.op, v.weighting);
      INFO(v.op << " " << v.weighting << ", phi = " << phi << ": K = " << K << " vs " << reference);
      CHECK(K == Approx(reference).epsilon(v.drag_tolerance));
    }
  }
}

TEST_CASE("the recommended coupling stays within 3% of Zick and Homsy at a second resolution",
          "[physics][coupling][heavy]") {
  for (const auto& [phi, reference] : {std::pair{0.027, 2.008}, std::pair{0.125, 4.292}}) {
    const double K = drag_coefficient(32, phi, "SC1", "B1");
    INFO("32^3, phi = " << phi << ": K = " << K << " vs " << reference);
    CHECK(K == Approx(reference).epsilon(0.03));
  }
}

// Single precision changes the drag by its rounding only: K of the float
// lattice against the double one at 24^3 (the array test above), the
// recommended coupling at both volume fractions.
TEST_CASE("the sphere-array drag of a float lattice is the double lattice's", "[physics][coupling]") {
  for (const double phi : {0.027, 0.125}) {
    const double K = drag_coefficient(24, phi, "SC1", "B1"), K_float = drag_coefficient(24, phi, "SC1", "B1", "float");
    INFO("24^3, phi = " << phi << ": K = " << K << " (double), " << K_float << " (float)");
    CHECK(K_float == Approx(K).epsilon(1e-8));  // measured: 7e-10
  }
}

TEST_CASE("B2 weighting converges towards Zick and Homsy with resolution", "[physics][coupling][slow]") {
  for (const std::string op : {"SC1", "SC2"}) {
    const double coarse = drag_coefficient(24, 0.125, op, "B2"), fine = drag_coefficient(48, 0.125, op, "B2");
    INFO(op << " B2: K = " << coarse << " (24^3), " << fine << " (48^3) vs 4.292");
    CHECK(std::abs(fine / 4.292 - 1.0) < std::abs(coarse / 4.292 - 1.0));
  }
}

TEST_CASE("a sphere rotating in a periodic array feels the torque of Hofmann et al.", "[physics][coupling][heavy]") {
  const double a = 6.0, L = 24.0, omega = 1e-4, tau = 1.0, eta = (tau - 0.5) / 3.0;
  const double phi = 4.0 / 3.0 * std::numbers::pi * a * a * a / (L * L * L);
  const double expected =
      8.0 * std::numbers::pi * eta * a * a * a * omega / (1.0 - phi - 1.95708 * std::pow(phi, 10.0 / 3.0));
  for (const auto& v : kVariants) {
    Run run = test::make_run("validation/rotating_sphere.yaml",
                             {"modules.coupling_nt.operator=" + v.op, "modules.coupling_nt.weighting=" + v.weighting});
    double torque = 0.0, before = 1.0;
    for (int chunk = 0; chunk < 100 && std::abs(torque - before) > 1e-6 * std::abs(torque); ++chunk) {
      before = torque;
      for (int i = 0; i < 200; ++i) run.step();
      torque = -run.simulation().bodies().torque_fluid[0].y();
    }
    INFO(v.op << " " << v.weighting << ": torque " << torque << " vs " << expected);
    CHECK(torque == Approx(expected).epsilon(v.torque_tolerance));
  }
}

TEST_CASE("fluid and free bodies in a closed periodic box conserve momentum", "[physics][coupling]") {
  Run run = test::make_run("validation/momentum_exchange.yaml");
  run.execute();
  const auto& ts = run.simulation().timeseries();
  const char* axes[] = {"x", "y", "z"};
  for (int a = 0; a < 3; ++a) {
    const auto& fluid = ts.find(std::string("momentum_") + axes[a])->values;
    const auto& bodies = ts.find(std::string("bodies_momentum_") + axes[a])->values;
    const double initial = fluid.front() + bodies.front();
    const double final = fluid.back() + bodies.back();
    INFO(axes[a] << ": total momentum " << initial << " -> " << final << "; bodies kept " << bodies.back());
    CHECK(std::abs(final - initial) < 1e-10 * std::abs(initial));
    CHECK(std::abs(bodies.back()) < 0.9 * std::abs(bodies.front()));  // the fluid did take momentum
  }
}

TEST_CASE("bodies shifted along x by a few cells feel the same hydrodynamic load", "[physics][coupling]") {
  // The sweep handles a cell in a pack of its row or alone in the row's tail,
  // a solid alone, sharing a pack with up to two others, or sharing cells
  // (SolidExchange.hpp). Shifting everything by 3 cells in a box 30 cells
  // long moves cells between these paths; translation invariance says the
  // loads must not change. The bodies sit close (gaps 0.06-0.2), across the
  // periodic x and z seams and the Lees-Edwards plane.
  const std::vector<Eigen::Vector3d> centres{{4, 4, 12},      {11.2, 4.5, 12.3}, {7.5, 10.5, 12},
                                             {27.5, 20.5, 5}, {1.0, 13, 20},     {20, 12, 2}};
  auto loads = [&](double shift) {
    std::string bodies;
    for (const Eigen::Vector3d& c : centres)
      bodies += "{position: [" + test::num(std::fmod(c.x() + shift, 30.0)) + ", " + test::num(c.y()) + ", " +
                test::num(c.z()) + "]}, ";
    Run run = test::make_run_text(
        "domain: {cells: [30, 24, 24], boundary: {y: lees_edwards}, shear_rate: 0.002}\nrun: {steps: 2}\n"
        "modules:\n  fluid_lbm: {initial: {flow: shear}}\n  shape_clumps:\n    placement: list\n    radius: 3.5\n"
        "    bodies: [" +
        bodies + "]\n  coupling_nt: {}\n");
    run.step();
    run.step();
    const auto& b = run.simulation().bodies();
    std::vector<double> out;
    for (std::size_t i = 0; i < b.size(); ++i) {
      for (int a = 0; a < 3; ++a) out.push_back(b.force_fluid[i][a]);
      for (int a = 0; a < 3; ++a) out.push_back(b.torque_fluid[i][a]);
      for (int k = 0; k < 9; ++k) out.push_back(b.moment_fluid[i](k / 3, k % 3));
    }
    return out;
  };
  const std::vector<double> here = loads(0.0);
  double scale = 0.0;
  for (double v : here) scale = std::max(scale, std::abs(v));
  REQUIRE(scale > 0.0);
  for (const double shift : {3.0, 5.0}) {
    const std::vector<double> there = loads(shift);
    for (std::size_t k = 0; k < here.size(); ++k) {
      INFO("shift " << shift << ", body " << k / 15 << ", entry " << k % 15 << ": " << here[k] << " vs " << there[k]);
      CHECK(std::abs(here[k] - there[k]) < 1e-10 * scale);
    }
  }
}

TEST_CASE("a coupled run gives the same bodies on one thread and on two", "[physics][coupling][cli]") {
  const auto dir = test::scratch_dir() / "threads";
  std::filesystem::remove_all(dir);
  for (const char* threads : {"1", "2"}) {
    const auto r =
        test::run_oobleck("run " + test::scenario("validation/sphere_array_drag.yaml").string() +
                          " --set run.steps=300 --out " + (dir / threads).string() + " --threads " + threads);
    INFO(r.output);
    REQUIRE(r.status == 0);
  }
  auto read = [&](const char* threads) {
    std::ifstream in(dir / threads / "summary.json");
    std::stringstream s;
    s << in.rdbuf();
    const std::string text = s.str();
    const auto at = text.find("\"drag_coefficient_K\": ", text.find("\"validation\""));
    REQUIRE(at != std::string::npos);
    return std::stod(text.substr(at + 22));
  };
  CHECK(read("1") == Approx(read("2")).epsilon(1e-12));
}
