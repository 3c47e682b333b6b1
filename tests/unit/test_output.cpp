// The run's output (framework/sim/RunOutput): one HDF5 file with /config, /units,
// /timeseries and /fields in the documented layout, an XDMF sidecar,
// summary.json, all written under temporary names and renamed.
#include <hdf5.h>
#include <sys/resource.h>
#include <catch2/catch.hpp>

#include <csignal>

#include <fstream>
#include <sstream>

#include "framework/core/Error.hpp"
#include "framework/sim/RunOutput.hpp"
#include "tests/support/TestSupport.hpp"

using namespace oobleck;

namespace {

std::vector<hsize_t> dims_of(hid_t file, const char* path) {
  const hid_t set = H5Dopen2(file, path, H5P_DEFAULT);
  if (set < 0) return {};
  const hid_t space = H5Dget_space(set);
  std::vector<hsize_t> d(static_cast<std::size_t>(H5Sget_simple_extent_ndims(space)));
  H5Sget_simple_extent_dims(space, d.data(), nullptr);
  H5Sclose(space);
  H5Dclose(set);
  return d;
}

std::vector<double> read_doubles(hid_t file, const char* path, std::size_t n) {
  std::vector<double> v(n);
  const hid_t set = H5Dopen2(file, path, H5P_DEFAULT);
  H5Dread(set, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data());
  H5Dclose(set);
  return v;
}

double read_attribute(hid_t file, const char* object, const char* name) {
  double v = NAN;
  const hid_t a = H5Aopen_by_name(file, object, name, H5P_DEFAULT, H5P_DEFAULT);
  if (a < 0) return v;
  H5Aread(a, H5T_NATIVE_DOUBLE, &v);
  H5Aclose(a);
  return v;
}

std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace

TEST_CASE("a run writes HDF5, XDMF and summary.json in the documented layout", "[io]") {
  Run run = test::make_run("validation/lees_edwards_couette.yaml",
                           {"domain.cells=[6, 8, 4]", "run.steps=20", "modules.observers.every=5"});
  run.execute();
  const auto dir = test::scratch_dir() / "output_layout";
  std::filesystem::remove_all(dir);
  const RunFiles files = write_run_output(run, dir);
  REQUIRE(std::filesystem::exists(files.hdf5));
  for (const auto& e : std::filesystem::directory_iterator(dir))
    CHECK(e.path().string().find(".tmp") == std::string::npos);

  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  const hid_t f = H5Fopen(files.hdf5.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  REQUIRE(f >= 0);
  CHECK(H5Lexists(f, "/config", H5P_DEFAULT) > 0);
  CHECK(read_attribute(f, "/units", "dx") == 1.0);
  CHECK(read_attribute(f, "/units", "dt") == 1.0);
  CHECK(read_attribute(f, "/units", "tau") == Approx(1.1));
  CHECK(read_attribute(f, "/units", "viscosity_lattice") == Approx(0.2));
  CHECK(read_attribute(f, "/units", "shear_rate_lattice") == Approx(1e-4));
  for (const char* series : {"/timeseries/step", "/timeseries/time", "/timeseries/kinetic_energy", "/timeseries/mass"})
    CHECK(dims_of(f, series) == std::vector<hsize_t>{5});  // t = 0, 5, 10, 15, 20
  CHECK(read_doubles(f, "/timeseries/time", 5) == std::vector<double>{0, 5, 10, 15, 20});
  CHECK(dims_of(f, "/fields/velocity") == std::vector<hsize_t>{6, 8, 4, 3});
  CHECK(dims_of(f, "/fields/density") == std::vector<hsize_t>{6, 8, 4});
  CHECK(dims_of(f, "/fields/viscous_stress") == std::vector<hsize_t>{6, 8, 4, 6});
  // Stored (nx, ny, nz, 3) with z fastest: entry (x, y, z) is the cell at (x, y, z).
  const auto v = read_doubles(f, "/fields/velocity", 6 * 8 * 4 * 3);
  const test::Fields fl = test::fields(run);
  for (int x : {0, 5})
    for (int y : {0, 3, 7})
      for (int z : {0, 3})
        for (int d = 0; d < 3; ++d)
          CHECK(v[static_cast<std::size_t>(((x * 8 + y) * 4 + z) * 3 + d)] == fl.u(x, y, z)[d]);
  H5Fclose(f);

  const std::string xdmf = slurp(files.xdmf);
  CHECK_THAT(xdmf, Catch::Contains("lees_edwards_couette.h5:/fields/velocity") &&
                       Catch::Contains("Dimensions=\"6 8 4 3\"") && Catch::Contains("/fields/coordinates"));
  const std::string summary = slurp(files.summary);
  CHECK_THAT(summary, Catch::Contains("\"steps\": 20") && Catch::Contains("\"kinetic_energy\"") &&
                          Catch::Contains("\"wall_time_s\"") && Catch::Contains("\"shear_rate_lattice\""));
}

TEST_CASE("snapshots carry a subsample of the fluid velocity and its ParaView sidecar", "[io]") {
  // 6 x 8 x 4 cells at stride 2: samples at cells 1, 3, 5 (x), 1, 3, 5, 7 (y), 1, 3 (z).
  Run run = test::make_run(
      "validation/lees_edwards_couette.yaml",
      {"domain.cells=[6, 8, 4]", "run.steps=20", "output.snapshot_every=10", "output.snapshot_fluid_stride=2"});
  run.execute();
  const auto dir = test::scratch_dir() / "fluid_snapshots";
  std::filesystem::remove_all(dir);
  const RunFiles files = write_run_output(run, dir);
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  const hid_t f = H5Fopen(files.hdf5.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  REQUIRE(f >= 0);
  for (const char* frame :
       {"/snapshots/0/fluid/velocity", "/snapshots/10/fluid/velocity", "/snapshots/20/fluid/velocity"})
    CHECK(dims_of(f, frame) == std::vector<hsize_t>{3, 4, 2, 3});
  // The last frame is the final field at the sampled cells.
  const auto v = read_doubles(f, "/snapshots/20/fluid/velocity", 3 * 4 * 2 * 3);
  const test::Fields fl = test::fields(run);
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 4; ++j)
      for (int k = 0; k < 2; ++k)
        for (int d = 0; d < 3; ++d)
          CHECK(v[static_cast<std::size_t>(((i * 4 + j) * 2 + k) * 3 + d)] == fl.u(1 + 2 * i, 1 + 2 * j, 1 + 2 * k)[d]);
  H5Fclose(f);
  REQUIRE_FALSE(files.fluid_xdmf.empty());
  const std::string xdmf = slurp(files.fluid_xdmf);
  CHECK_THAT(xdmf, Catch::Contains("CollectionType=\"Temporal\"") && Catch::Contains("Dimensions=\"3 4 2 3\"") &&
                       Catch::Contains("/snapshots/10/fluid/velocity") &&
                       Catch::Contains("/snapshots/fluid_coordinates"));

  // Asking for fluid snapshots of a scene without a fluid is an input error.
  CHECK_THROWS_WITH(test::make_run("stokes_drag_shear.yaml", {"output.snapshot_fluid_stride=4"}),
                    Catch::Contains("output.snapshot_fluid_stride") && Catch::Contains("no fluid module"));
}

TEST_CASE("SI scenarios write SI values with their units", "[io]") {
  Run run = test::make_run("validation/water_shear.yaml", {"domain.cells=[8, 8, 8]", "run.time=2 us"});
  run.execute();
  const auto dir = test::scratch_dir() / "output_si";
  const RunFiles files = write_run_output(run, dir);
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  const hid_t f = H5Fopen(files.hdf5.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  REQUIRE(f >= 0);
  CHECK(read_attribute(f, "/units", "dx") == 1e-6);
  const std::size_t rows = dims_of(f, "/timeseries/mass").at(0);
  // Mass of 512 cells of water, 1 um each: 512e-18 m^3 * 1000 kg/m^3.
  CHECK(read_doubles(f, "/timeseries/mass", rows).front() == Approx(512e-15).epsilon(1e-12));
  // Mean viscous shear stress of a Newtonian fluid under Lees-Edwards shear: eta * shear rate.
  CHECK(read_doubles(f, "/timeseries/fluid_shear_stress", rows).back() == Approx(1.002e-3 * 1000).epsilon(1e-6));
  H5Fclose(f);
}

TEST_CASE("an output that cannot be written leaves no partial file", "[io]") {
  Run run = test::make_run("validation/poiseuille.yaml", {"run.steps=2"});
  run.execute();
  const auto dir = test::scratch_dir() / "output_blocked";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir / "poiseuille.h5" / "occupied");  // a directory where the file must go
  CHECK_THROWS_WITH(write_run_output(run, dir), Catch::Contains((dir / "poiseuille.h5").string()));
  for (const auto& e : std::filesystem::directory_iterator(dir)) CHECK(e.path().filename() == "poiseuille.h5");
}

namespace {

/// While it lives, no file this process writes may grow past `bytes`: the
/// writes fail (EFBIG) as on a full disk.
class FileSizeLimit {
 public:
  explicit FileSizeLimit(rlim_t bytes) : previous_handler_(std::signal(SIGXFSZ, SIG_IGN)) {
    getrlimit(RLIMIT_FSIZE, &previous_);
    const rlimit limit{bytes, previous_.rlim_max};
    setrlimit(RLIMIT_FSIZE, &limit);
  }
  ~FileSizeLimit() {
    setrlimit(RLIMIT_FSIZE, &previous_);
    std::signal(SIGXFSZ, previous_handler_);
  }
  FileSizeLimit(const FileSizeLimit&) = delete;
  FileSizeLimit& operator=(const FileSizeLimit&) = delete;

 private:
  rlimit previous_{};
  void (*previous_handler_)(int);
};

}  // namespace

TEST_CASE("a full disk fails the output naming the file, and the previous output stays whole", "[io]") {
  const auto dir = test::scratch_dir() / "output_full_disk";
  std::filesystem::remove_all(dir);
  Run first = test::make_run("validation/poiseuille.yaml", {"run.steps=2"});
  first.execute();
  write_run_output(first, dir);
  const std::string summary = slurp(dir / "summary.json"), hdf5 = slurp(dir / "poiseuille.h5");
  REQUIRE(hdf5.size() > 8192);

  Run second = test::make_run("validation/poiseuille.yaml", {"run.steps=4"});
  second.execute();
  // The disk fills at the file's creation, in its first datasets, and just before its end.
  const rlim_t room = GENERATE_COPY(rlim_t{0}, rlim_t{4096}, rlim_t{hdf5.size() / 2}, rlim_t{hdf5.size() - 1});
  INFO("room for " << room << " bytes");
  {
    const FileSizeLimit full(room);
    CHECK_THROWS_WITH(write_run_output(second, dir),
                      Catch::Contains((dir / "poiseuille.h5").string()) && Catch::Contains("previous file is kept"));
  }
  CHECK(slurp(dir / "summary.json") == summary);
  CHECK(slurp(dir / "poiseuille.h5") == hdf5);
  for (const auto& e : std::filesystem::directory_iterator(dir))
    CHECK(e.path().string().find(".tmp") == std::string::npos);
}

namespace {

/// `oobleck run` of scenario `name` (its YAML) on two threads exits 1 with
/// each of `fragments` in its message, and leaves no output file.
void check_fails_saying(const std::string& name, const std::string& yaml, const std::vector<std::string>& fragments) {
  // Beside, not inside, the folder the other cli_run case clears: ctest runs them in parallel.
  const auto bad = test::write_file("cli_run_" + name + ".yaml", yaml);
  const auto dir = test::scratch_dir() / ("cli_run_" + name);
  std::filesystem::remove_all(dir);
  const auto r = test::run_oobleck("run " + bad.string() + " --out " + dir.string() + " --threads 2");
  INFO(r.output);
  CHECK(r.status == 1);
  for (const auto& fragment : fragments) CHECK_THAT(r.output, Catch::Contains(fragment));
  CHECK_FALSE(std::filesystem::exists(dir / (name + ".h5")));
}

}  // namespace

TEST_CASE("oobleck run writes its results, and an unstable run exits 1 saying where", "[io][cli]") {
  const auto dir = test::scratch_dir() / "cli_run";
  std::filesystem::remove_all(dir);
  const auto r = test::run_oobleck("run " + test::scenario("validation/poiseuille.yaml").string() +
                                   " --set run.steps=50 --out " + dir.string() + " --threads 2");
  INFO(r.output);
  CHECK(r.status == 0);
  CHECK(std::filesystem::exists(dir / "poiseuille.h5"));
  CHECK(std::filesystem::exists(dir / "summary.json"));
  CHECK(std::filesystem::exists(dir / "poiseuille.xdmf"));

  check_fails_saying("unstable",
                     "units: {tau: 0.5001}\ndomain: {cells: [8, 8, 1]}\nrun: {steps: 5000}\n"
                     "modules:\n  fluid_lbm:\n    initial: {flow: taylor_green, amplitude: 0.25}\n"
                     "  observers: {every: 10}\n",
                     {"failed at step", "no longer finite"});
}

TEST_CASE("bodies gone unstable stop the run, naming the first of them", "[io][cli]") {
  // 661 bodies, enough for the check to run on all threads; every one is
  // kicked to an infinite velocity in the first sub-step.
  check_fails_saying("unstable_bodies",
                     "domain: {cells: [24, 24, 24]}\nrun: {steps: 3}\nmodules:\n  shape_clumps:\n"
                     "    radius: 1\n    density: 1.0e-300\n    body_force: [1.0e10, 0, 0]\n"
                     "    packing: {volume_fraction: 0.2, seed: 1}\n",
                     {"step 0, sub-step 0: body 0 has a non-finite position or velocity"});
}
