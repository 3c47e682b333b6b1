// Every class of bad input stops `oobleck check` with exit status 2 and one
// paragraph naming the key (or file), the value and what is allowed.
#include <catch2/catch.hpp>

#include <cstdlib>
#include <filesystem>

#include "tests/support/TestSupport.hpp"

using namespace oobleck;

namespace {

const char* kValid = R"(domain:
  cells: [4, 4, 4]
run:
  steps: 2
modules:
  fluid_lbm: {}
)";

struct BadInput {
  const char* what;
  std::string yaml;
  std::vector<std::string> expected;  // fragments of the message
};

}  // namespace

TEST_CASE("bad input exits 2 with a message naming the key, value and what is allowed", "[config][cli]") {
  const std::vector<BadInput> cases{
      {"unknown key",
       "units:\n  tua: 0.8\n" + std::string(kValid),
       {"bad.yaml:2", "unknown key 'units.tua'", "did you mean 'tau'", "Allowed keys: dx, tau, mach_limit"}},
      {"wrong type (list length)",
       "domain:\n  cells: [4, 4]\nrun: {steps: 2}\nmodules: {fluid_lbm: {}}\n",
       {"bad.yaml:2", "domain.cells = '[4, 4]'", "three whole numbers"}},
      {"wrong type (word for number)",
       "domain:\n  cells: [4, 4, 4]\nrun:\n  steps: ten\nmodules: {fluid_lbm: {}}\n",
       {"bad.yaml:4", "run.steps = 'ten'", "whole number"}},
      {"out of range: tau <= 1/2",
       "units: {tau: 0.4}\n" + std::string(kValid),
       {"bad.yaml:1", "units.tau = '0.4'", "out of range", "> 0.5"}},
      {"unknown unit",
       "units: {dx: 1 furlong}\n" + std::string(kValid),
       {"units.dx = '1 furlong'", "unknown unit 'furlong'"}},
      {"malformed YAML", "domain:\n  cells: [4, 4, 4\nrun: {steps: 2}\n", {"bad.yaml:", "malformed YAML"}},
      {"unknown module",
       "domain: {cells: [4, 4, 4]}\nrun: {steps: 2}\nmodules:\n  fluid_lmb: {}\n",
       {"bad.yaml:4", "unknown module 'fluid_lmb'", "did you mean 'fluid_lbm'", "Registered modules:", "fluid_lbm",
        "observers"}},
      {"unknown choice",
       "domain: {cells: [4, 4, 4]}\nrun: {steps: 2}\nmodules:\n  fluid_lbm: {collision: mrt}\n",
       {"bad.yaml:4", "modules.fluid_lbm.collision = 'mrt'", "Allowed: trt, bgk"}},
      {"unknown precision",
       "domain: {cells: [4, 4, 4]}\nrun: {steps: 2}\nmodules:\n  fluid_lbm: {precision: half}\n",
       {"bad.yaml:4", "modules.fluid_lbm.precision = 'half'", "Allowed: double, float"}},
      {"missing plugin file",
       "plugins: [no_such_plugin.so]\n" + std::string(kValid),
       {"plugin", "no_such_plugin.so", "no such file"}},
      {"missing required block",
       "domain: {cells: [4, 4, 4]}\nmodules: {fluid_lbm: {}}\n",
       {"missing required key 'run'"}},
      {"physical unit in a lattice-unit scenario",
       "domain:\n  cells: [4, 4, 4]\n  boundary: {y: lees_edwards}\n  shear_rate: 100 /s\nrun: {steps: 2}\n"
       "modules: {fluid_lbm: {}}\n",
       {"bad.yaml:4", "domain.shear_rate = '100 /s'", "lattice units", "units.dx"}},
      {"bare number in an SI scenario",
       "units: {dx: 1 um}\ndomain:\n  cells: [4, 4, 4]\n  boundary: {y: lees_edwards}\n  shear_rate: 100\n"
       "run: {steps: 2}\nmodules: {fluid_lbm: {}}\n",
       {"bad.yaml:5", "domain.shear_rate = '100'", "has no unit", "rate (1/s)"}},
      {"Lees-Edwards with walls in x",
       "domain:\n  cells: [4, 4, 4]\n  boundary: {x: walls, y: lees_edwards}\nrun: {steps: 2}\nmodules: {fluid_lbm: "
       "{}}\n",
       {"domain.boundary.x", "lees_edwards", "must be periodic"}},
      {"Lees-Edwards planes normal to x",
       "domain:\n  cells: [4, 4, 4]\n  boundary: {x: lees_edwards}\nrun: {steps: 2}\nmodules: {fluid_lbm: {}}\n",
       {"domain.boundary.x", "lees_edwards", "y faces"}},
      {"a boundary type that is not registered",
       "domain:\n  cells: [4, 4, 4]\n  boundary: {y: mirror}\nrun: {steps: 2}\nmodules: {fluid_lbm: {}}\n",
       {"domain.boundary.y = 'mirror'", "Allowed", "lees_edwards", "periodic", "walls"}},
      {"two run lengths",
       "domain: {cells: [4, 4, 4]}\nrun: {steps: 2, time: 5}\nmodules: {fluid_lbm: {}}\n",
       {"run needs exactly one of steps, time or strain (2 given)"}},
      {"no modules", "domain: {cells: [4, 4, 4]}\nrun: {steps: 2}\n", {"names no modules"}},
      {"a body too large for the periodic box it is coupled in",
       "domain: {cells: [12, 12, 12]}\nrun: {steps: 2}\nmodules:\n  fluid_lbm: {}\n  shape_clumps:\n"
       "    placement: list\n    radius: 6\n    bodies: [{position: [6, 6, 6]}]\n  coupling_nt: {}\n",
       {"coupling_nt", "reaches 6 cells", "periodic box of 12 cells must exceed", "= 13 cells"}},
      {"bodies started with a shear the domain does not impose",
       "domain: {cells: [16, 16, 16]}\nrun: {steps: 2}\nmodules:\n  shape_clumps:\n    radius: 2\n"
       "    packing: {volume_fraction: 0.1, motion: affine}\n",
       {"bad.yaml:6", "modules.shape_clumps.packing.motion = affine", "needs a sheared domain", "choose rest"}},
      {"a quantity that overflows once in SI units",
       "units: {dx: 1 um}\ndomain: {cells: [16, 16, 16]}\nrun: {steps: 2}\nmodules:\n  shape_clumps:\n"
       "    radius: 2 um\n    packing: {volume_fraction: 0.1}\n  repulsion: {c0: 1e-16 J}\n"
       "  critical_load: {force: 1e300 GN}\n",
       {"critical_load.force", "1e300 GN", "too large"}},
      {"a clump of more spheres than an int holds",
       "domain: {cells: [16, 16, 16]}\nrun: {steps: 2}\nmodules:\n  shape_clumps:\n    shape: clump\n"
       "    radius: 2\n    clump: {spheres: 3000000000}\n    packing: {volume_fraction: 0.1}\n",
       {"spheres", "3000000000", "64"}},
      {"a module twice",
       "domain: {cells: [4, 4, 4]}\nrun: {steps: 2}\nmodules:\n  fluid_lbm: {}\n  fluid_lbm: {}\n",
       {"bad.yaml:5", "'modules.fluid_lbm' is given twice"}},
      {"a run of more steps than any machine takes", "domain: {cells: [4, 4, 4]}\nrun: {steps: 9223372036854775807}\nmodules: {fluid_lbm: {}}\n",
       {"run.steps", "fluid steps", "1e+10"}},
      {"a strain past any run", "domain:\n  cells: [4, 4, 4]\n  boundary: {y: lees_edwards}\n  shear_rate: 1e-4\n"
       "run: {strain: 1e300}\nmodules: {fluid_lbm: {}}\n",
       {"run.strain", "fluid steps", "1e+10"}},
      {"a lattice flow far past the speed of sound",
       "domain:\n  cells: [8, 8, 8]\n  boundary: {y: lees_edwards}\n  shear_rate: 0.5\nrun: {steps: 2}\n"
       "modules: {fluid_lbm: {}}\n",
       {"Mach_shear", "units.mach_limit", "Lower domain.shear_rate"}},
      {"an imposed shear stress of zero",
       "domain:\n  cells: [8, 8, 8]\n  boundary: {y: lees_edwards}\n  shear_stress: 0\nrun: {steps: 2}\n"
       "modules: {fluid_lbm: {}}\n",
       {"bad.yaml:4", "domain.shear_stress = '0'", "out of range", "> 0"}},
      {"an imposed shear stress on faces that cannot carry it",
       "domain:\n  cells: [8, 8, 8]\n  shear_stress: 1e-6\nrun: {steps: 2}\nmodules: {fluid_lbm: {}}\n",
       {"domain.shear_stress", "y faces are periodic", "cannot carry it", "lees_edwards"}},
      {"an imposed shear stress started from rest",
       "domain:\n  cells: [8, 8, 8]\n  boundary: {y: lees_edwards}\n  shear_stress: 1e-6\n  shear_rate: 0\n"
       "run: {steps: 2}\nmodules: {fluid_lbm: {}}\n",
       {"domain.shear_rate", "positive rate"}},
      {"an imposed shear stress the lattice cannot carry",
       "domain:\n  cells: [8, 8, 8]\n  boundary: {y: lees_edwards}\n  shear_stress: 0.1\nrun: {steps: 2}\n"
       "modules: {fluid_lbm: {}}\n",
       {"domain.shear_stress = 0.1", "largest admissible stress", "mach_limit", "domain.shear_rate"}},
      {"a shear control without an imposed stress",
       "domain:\n  cells: [8, 8, 8]\n  boundary: {y: lees_edwards}\n  shear_rate: 1e-4\nshear_control: {gain: 1}\n"
       "run: {steps: 2}\nmodules: {fluid_lbm: {}}\n",
       {"shear_control", "domain.shear_stress is not"}},
      {"two couplings acting on the same bodies",
       "domain: {cells: [16, 16, 16]}\nrun: {steps: 2}\nmodules:\n  fluid_lbm: {}\n  shape_clumps:\n"
       "    placement: list\n    radius: 2\n    bodies: [{position: [8, 8, 8]}]\n  coupling_nt: {}\n"
       "  coupling_stokes_drag: {}\n",
       {"coupling_nt", "coupling_stokes_drag", "bodies.fluid_load"}},
      {"listed bodies that overlap",
       "domain: {cells: [24, 24, 24]}\nrun: {steps: 2}\nmodules:\n  shape_clumps:\n    placement: list\n"
       "    radius: 3\n    bodies: [{position: [8, 8, 8]}, {position: [13, 8, 8]}]\n",
       {"modules.shape_clumps.bodies", "bodies 0 and 1 overlap", "must not overlap"}},
      {"a packing of more bodies than memory holds",
       "units: {dx: 1 um}\ndomain: {cells: [64, 64, 64]}\nrun: {steps: 2}\nmodules:\n  shape_clumps:\n"
       "    radius: 1e-3 um\n    packing: {volume_fraction: 0.3}\n",
       {"volume_fraction", "bodies, more than the"}},
      {"a radius spread that reaches zero",
       "domain: {cells: [16, 16, 16]}\nrun: {steps: 2}\nmodules:\n  shape_clumps:\n    radius: 2\n"
       "    radius_std: 1\n    packing: {volume_fraction: 0.1}\n",
       {"radius_std", "third of the radius"}},
      {"a box too long along an axis", "domain: {cells: [6, 536870909, 536870911]}\nrun: {steps: 2}\nmodules: {fluid_lbm: {}}\n",
       {"domain.cells", "536870909 cells along y", "65536"}},
      {"a lattice larger than the machine's memory", "domain: {cells: [2048, 2048, 2048]}\nrun: {steps: 2}\nmodules: {fluid_lbm: {}}\n",
       {"GiB", "more than this machine's", "domain.cells"}},
      {"snapshots past the machine's memory",
       "domain: {cells: [16, 16, 16]}\nrun: {steps: 2000000000}\noutput: {snapshot_every: 1, snapshot_fluid_stride: 1}\n"
       "modules: {fluid_lbm: {}}\n",
       {"snapshots", "GiB", "output.snapshot_every"}},
      {"a time series past the machine's memory",
       "domain: {cells: [4, 4, 4]}\nrun: {steps: 9000000000}\nmodules: {fluid_lbm: {}, observers: {every: 1}}\n",
       {"time series", "GiB", "modules.observers.every"}},
      {"a top-level block twice",
       "domain: {cells: [4, 4, 4]}\nrun: {steps: 2}\ndomain: {cells: [8, 8, 8]}\nmodules: {fluid_lbm: {}}\n",
       {"bad.yaml:3", "'domain' is given twice"}},
      {"a complex key", "? [a, b]\n: 1\n" + std::string(kValid), {"bad.yaml:1", "not a plain name"}},
  };
  int index = 0;
  for (const auto& c : cases) {
    DYNAMIC_SECTION(c.what) {
      const auto file = test::write_file("config_errors/" + std::to_string(index) + "/bad.yaml", c.yaml);
      const auto r = test::run_oobleck("check " + file.string());
      INFO(r.output);
      CHECK(r.status == 2);
      for (const auto& fragment : c.expected) CHECK_THAT(r.output, Catch::Contains(fragment));
    }
    ++index;
  }
}

TEST_CASE("a unit of the wrong dimension names both dimensions", "[config][cli]") {
  const auto file =
      test::write_file("config_errors/dimension/bad.yaml",
                       "units: {dx: 1 um}\ndomain:\n  cells: [4, 4, 4]\n  boundary: {y: walls}\n  shear_rate: 100 m\n"
                       "run: {steps: 2}\nmodules: {fluid_lbm: {}}\n");
  const auto r = test::run_oobleck("check " + file.string());
  INFO(r.output);
  CHECK(r.status == 2);
  CHECK_THAT(r.output, Catch::Contains("domain.shear_rate = '100 m'") && Catch::Contains("unit of length (m)") &&
                           Catch::Contains("rate (1/s)"));
}

TEST_CASE("a bad --set is refused with exit status 2", "[config][cli]") {
  const auto file = test::write_file("config_errors/set/ok.yaml", kValid);
  auto r = test::run_oobleck("check " + file.string() + " --set units.tau=0.3");
  CHECK(r.status == 2);
  CHECK_THAT(r.output, Catch::Contains("--set units.tau") && Catch::Contains("> 0.5"));
  r = test::run_oobleck("check " + file.string() + " --set nonsense");
  CHECK(r.status == 2);
  CHECK_THAT(r.output, Catch::Contains("expected key.path=value"));
  r = test::run_oobleck("check " + file.string() + " --set domain.cells.x=3");
  CHECK(r.status == 2);
  CHECK_THAT(r.output, Catch::Contains("holds a value, not a block"));
}

TEST_CASE("a missing scenario file and an unknown command exit 2", "[config][cli]") {
  auto r = test::run_oobleck("check /no/such/scenario.yaml");
  CHECK(r.status == 2);
  CHECK_THAT(r.output, Catch::Contains("/no/such/scenario.yaml") && Catch::Contains("cannot open"));
  r = test::run_oobleck("frobnicate");
  CHECK(r.status == 2);
  CHECK_THAT(r.output, Catch::Contains("unknown command 'frobnicate'"));
  r = test::run_oobleck("run x.yaml --speed 11");
  CHECK(r.status == 2);
  CHECK_THAT(r.output, Catch::Contains("unknown option '--speed'"));
  r = test::run_oobleck("run x.yaml --help");  // help wins over what cannot run
  CHECK(r.status == 0);
  CHECK_THAT(r.output, Catch::StartsWith("usage:"));
}

TEST_CASE("an output directory that cannot be written is refused before the run", "[config][cli]") {
  const auto file = test::write_file("config_errors/out/ok.yaml", kValid);
  const auto blocker = test::write_file("config_errors/out/a_file", "not a directory\n");
  const auto r = test::run_oobleck("run " + file.string() + " --out " + (blocker / "sub").string());
  INFO(r.output);
  CHECK(r.status == 2);
  CHECK_THAT(r.output, Catch::Contains("output directory") && Catch::Contains("--out"));
  CHECK_THAT(r.output, !Catch::Contains("pipeline"));  // refused before the run started
}

TEST_CASE("a valid scenario checks with exit status 0 and prints units and pipeline", "[config][cli]") {
  const auto file = test::write_file("config_errors/ok/ok.yaml", kValid);
  const auto r = test::run_oobleck("check " + file.string());
  INFO(r.output);
  CHECK(r.status == 0);
  CHECK_THAT(r.output, Catch::Contains("units:") && Catch::Contains("viscosity") &&
                           Catch::Contains("fluid_collide: fluid_lbm") && Catch::Contains("fluid_stream: fluid_lbm"));
}

TEST_CASE("a run name that is not a plain file name is refused before anything is written", "[config][cli]") {
  // A name names the run's files inside --out: a path, an empty name or a
  // control character would write elsewhere or fail late.
  const std::vector<std::pair<std::string, std::string>> names{
      {"../ESCAPED", "'../ESCAPED'"}, {"/tmp/ESCAPED", "'/tmp/ESCAPED'"}, {"\"\"", "''"},
      {"\"a\\nb\"", "is not a plain file name"}, {"a/b", "'a/b'"}, {".hidden", "'.hidden'"},
      {std::string(300, 'x'), "at most 200"}};
  int index = 0;
  for (const auto& [name, fragment] : names) {
    const auto dir = test::write_file("config_errors/name/" + std::to_string(index) + "/bad.yaml",
                                      "name: " + name + "\n" + std::string(kValid))
                         .parent_path();
    const auto out = dir / "out";
    const auto r = test::run_oobleck("run " + (dir / "bad.yaml").string() + " --out " + out.string());
    INFO(name << ": " << r.output);
    CHECK(r.status == 2);
    CHECK_THAT(r.output, Catch::Contains("name") && Catch::Contains(fragment));
    CHECK_FALSE(std::filesystem::exists(dir / "ESCAPED.h5"));
    CHECK_FALSE(std::filesystem::exists("/tmp/ESCAPED.h5"));
    CHECK((!std::filesystem::exists(out) || std::filesystem::is_empty(out)));
    ++index;
  }
}

TEST_CASE("a scenario path that is not a regular file is refused at once", "[config][cli]") {
  // A FIFO would block the reader forever, /dev/zero fill memory.
  auto r = test::run_oobleck("check /dev/zero");
  CHECK(r.status == 2);
  CHECK_THAT(r.output, Catch::Contains("/dev/zero") && Catch::Contains("not a regular file"));
  const auto dir = test::write_file("config_errors/fifo/placeholder", "").parent_path();
  const auto fifo = dir / "scenario.yaml";
  std::filesystem::remove(fifo);
  REQUIRE(std::system(("mkfifo " + fifo.string()).c_str()) == 0);
  r = test::run_oobleck("check " + fifo.string());
  CHECK(r.status == 2);
  CHECK_THAT(r.output, Catch::Contains("not a regular file"));
  r = test::run_oobleck("check " + dir.string());
  CHECK(r.status == 2);
  CHECK_THAT(r.output, Catch::Contains("not a regular file"));
}
