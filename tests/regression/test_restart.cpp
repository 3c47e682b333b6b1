// Checkpoint and restart (DESIGN.md sec. 5): N steps, a checkpoint
// and N more steps from it give the same state as 2N steps, bit for bit, at a
// fixed thread count: populations, bodies, contact histories and the time
// series. The quick-start suspension (lattice, Lees-Edwards shear, free
// bodies, lubrication, repulsion, critical load and Luding friction) carries
// every kind of state there is; at an imposed shear stress its rate, offset
// and strain vary too. SIGTERM stops a run after the step in progress
// with a checkpoint and complete output, and the run continues from it.
#include <catch2/catch.hpp>

#include <fcntl.h>
#include <signal.h>
#include <sys/file.h>
#include <unistd.h>

#include <algorithm>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iterator>

#include "tests/support/TestSupport.hpp"

using namespace oobleck;

namespace {

template <class T>
bool same_bytes(const std::vector<T>& a, const std::vector<T>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0;
}

const std::vector<std::string> kShort = {"run={steps: 240}", "output.checkpoint_every=0", "modules.observers.every=20"};

}  // namespace

TEST_CASE("a restarted run continues bit for bit", "[restart]") {
  // Two threads, so that the parallel sums must be reproducible too. With a
  // remap distance the coupling's covers date from earlier steps: the
  // checkpoint must bring back the poses they were mapped at.
  const test::OpenMPThreads two(2);
  std::vector<std::string> kShort = ::kShort;
  const auto [remap, integration, precision, driven] = GENERATE(table<std::string, std::string, std::string, std::string>(
      {{"0 um", "explicit", "double", "rate"},
       {"0.05 um", "explicit", "double", "rate"},
       {"0 um", "implicit", "double", "rate"},
       {"0.05 um", "implicit", "double", "rate"},
       {"0.05 um", "implicit", "float", "rate"},
       {"0.05 um", "implicit", "double", "stress"}}));
  if (driven == "stress") kShort.push_back("domain.shear_stress=41.5 Pa");
  kShort.push_back("modules.coupling_nt.remap_distance=" + remap);
  kShort.push_back("contacts.integration=" + integration);
  kShort.push_back("modules.fluid_lbm.precision=" + precision);
  INFO("remap_distance " << remap << ", contacts.integration " << integration << ", " << precision << " lattice, "
                          << driven << " imposed");
  Run straight = test::make_run("quickstart.yaml", kShort);
  for (int s = 0; s < 240; ++s) straight.step();

  const auto checkpoint = test::scratch_dir() / "bit_for_bit.checkpoint";
  {
    Run first = test::make_run("quickstart.yaml", kShort);
    for (int s = 0; s < 120; ++s) first.step();
    first.save_checkpoint(checkpoint);
  }
  Run resumed = test::make_run("quickstart.yaml", kShort);
  resumed.restore_checkpoint(checkpoint);
  REQUIRE(resumed.simulation().clock().step == 120);
  for (int s = 0; s < 120; ++s) resumed.step();

  const Simulation& a = straight.simulation();
  const Simulation& b = resumed.simulation();
  const std::size_t populations = a.lattice().stride() * static_cast<std::size_t>(a.lattice().stencil().q);
  fluid::with_precision(a.lattice().precision(), [&](auto p) {
    using P = decltype(p);
    CHECK(std::memcmp(a.lattice().current<P>(), b.lattice().current<P>(), populations * sizeof(P)) == 0);
  });
  CHECK(same_bytes(a.bodies().position, b.bodies().position));
  CHECK(same_bytes(a.bodies().orientation, b.bodies().orientation));
  CHECK(same_bytes(a.bodies().velocity, b.bodies().velocity));
  CHECK(same_bytes(a.bodies().angular_momentum, b.bodies().angular_momentum));
  CHECK(same_bytes(a.contact_store().sphere_i, b.contact_store().sphere_i));
  CHECK(same_bytes(a.contact_store().history_values, b.contact_store().history_values));
  CHECK(same_bytes(a.contact_store().engaged, b.contact_store().engaged));
  CHECK(same_bytes(a.contact_store().force_normal, b.contact_store().force_normal));
  CHECK(same_bytes(a.contact_store().force_friction, b.contact_store().force_friction));
  CHECK(same_bytes(a.timeseries().steps(), b.timeseries().steps()));
  const double time = a.clock().time();
  CHECK(a.domain().shear_rate() == b.domain().shear_rate());
  CHECK(a.domain().image_shift(time) == b.domain().image_shift(time));
  CHECK(a.domain().strain(time) == b.domain().strain(time));
  if (driven == "stress") {  // the rate did follow the stress
    const auto& rate = a.timeseries().find("shear_rate")->values;
    CHECK(rate.back() != rate.front());
  }
  for (const auto& column : a.timeseries().columns()) {
    if (column.name.starts_with("wall_time.")) continue;  // the one thing that may differ
    INFO(column.name);
    CHECK(same_bytes(column.values, b.timeseries().find(column.name)->values));
  }
  // The window held real contact physics, not a trivially smooth flow.
  CHECK(a.contact_store().size() > 0);
  CHECK(a.timeseries().find("contacts")->values.back() > 0);
  const auto& engaged = a.contact_store().engaged;
  CHECK(std::count(engaged.begin(), engaged.end(), std::uint8_t{1}) > 0);  // friction springs
}

TEST_CASE("a restarted run carries the wall time stepped before it", "[restart]") {
  const auto checkpoint = test::scratch_dir() / "wall_time.checkpoint";
  Run first = test::make_run("quickstart.yaml", {"run={steps: 20}", "output.checkpoint_every=0"});
  const double stepped = first.execute();
  REQUIRE(stepped > 0.0);
  first.save_checkpoint(checkpoint);
  Run resumed = test::make_run("quickstart.yaml", {"run={steps: 20}", "output.checkpoint_every=0"});
  resumed.restore_checkpoint(checkpoint);
  CHECK(resumed.wall_seconds() == stepped);  // summary.json's wall_time_s counts both runs
}

TEST_CASE("a checkpoint of another scenario is refused before any step", "[restart]") {
  const auto checkpoint = test::scratch_dir() / "other.checkpoint";
  {
    Run other = test::make_run("validation/sphere_in_shear.yaml");
    other.save_checkpoint(checkpoint);
  }
  const auto result =
      test::run_oobleck("run " + test::scenario("quickstart.yaml").string() + " --out " +
                        (test::scratch_dir() / "refused").string() + " --restart " + checkpoint.string());
  INFO(result.output);
  CHECK(result.status == 2);
  CHECK(result.output.find("sphere_in_shear") != std::string::npos);
  const auto garbage = test::write_file("garbage.checkpoint", "not a checkpoint");
  const auto bad =
      test::run_oobleck("run " + test::scenario("quickstart.yaml").string() + " --restart " + garbage.string());
  CHECK(bad.status == 2);
  CHECK(bad.output.find("is not an oobleck checkpoint") != std::string::npos);
}

TEST_CASE("a damaged checkpoint is refused naming the file, never restarted from", "[restart]") {
  // Every byte of the file is covered: the header's length, the checksum of
  // the state (a changed byte anywhere), truncation and appended bytes.
  const auto checkpoint = test::scratch_dir() / "damaged_source.checkpoint";
  {
    Run run = test::make_run("quickstart.yaml", kShort);
    for (int s = 0; s < 5; ++s) run.step();
    run.save_checkpoint(checkpoint);
  }
  std::ifstream in(checkpoint, std::ios::binary);
  const std::string good((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  REQUIRE(good.size() > 1000);
  const std::size_t header = std::string("oobleck checkpoint 2\n").size();
  struct Damage {
    const char* what;
    std::string bytes;
    const char* expected;
  };
  std::vector<Damage> damages;
  for (const std::size_t at :
       {header + 3, header + 12, header + 30, good.size() / 3, good.size() / 2, good.size() - 1}) {
    std::string flipped = good;
    flipped[at] = static_cast<char>(flipped[at] ^ 0x10);
    damages.push_back({"a changed byte", flipped, "damaged"});
  }
  damages.push_back({"truncated", good.substr(0, good.size() - 100), "truncated"});
  damages.push_back({"bytes appended", good + "trailing garbage", "appended"});
  std::string former = good;
  former[header - 2] = '1';
  damages.push_back({"another format", former, "another format"});
  int index = 0;
  for (const auto& d : damages) {
    const auto file = test::write_file("damaged/" + std::to_string(index++) + ".checkpoint", d.bytes);
    const auto r = test::run_oobleck("run " + test::scenario("quickstart.yaml").string() + " --out " +
                                     (test::scratch_dir() / "damaged_out").string() + " --restart " + file.string());
    INFO(d.what << ": " << r.output);
    CHECK(r.status == 2);
    CHECK_THAT(r.output, Catch::Contains(file.string()) && Catch::Contains(d.expected));
  }
}

TEST_CASE("a checkpoint whose indices do not fit its arrays is refused naming the record", "[restart]") {
  // A sound checksum over unsound state (a faulty or foreign writer): every
  // index and count is checked against its array before use.
  struct Fault {
    const char* record;
    std::function<void(Simulation&)> apply;
  };
  const std::vector<Fault> faults{
      {"bodies.first_sphere", [](Simulation& sim) { sim.bodies().first_sphere[3] += 1; }},
      {"bodies.number_of_spheres", [](Simulation& sim) { sim.bodies().number_of_spheres.back() = 1 << 30; }},
      {"bodies.body", [](Simulation& sim) { sim.bodies().body[2] = -7; }},
      {"contacts.sphere_pairs", [](Simulation& sim) { sim.contact_store().sphere_pairs.front() = 1 << 28; }},
      {"contacts.sphere_offset", [](Simulation& sim) { sim.contact_store().sphere_offset.back() += 5; }},
  };
  int index = 0;
  for (const auto& f : faults) {
    const auto checkpoint = test::scratch_dir() / ("unsound_" + std::to_string(index++) + ".checkpoint");
    {
      Run run = test::make_run("quickstart.yaml", kShort);
      for (int s = 0; s < 3; ++s) run.step();
      REQUIRE_FALSE(run.simulation().contact_store().sphere_pairs.empty());
      f.apply(run.simulation());
      run.save_checkpoint(checkpoint);
    }
    Run resumed = test::make_run("quickstart.yaml", kShort);
    INFO(f.record);
    CHECK_THROWS_WITH(resumed.restore_checkpoint(checkpoint),
                      Catch::Contains(checkpoint.string()) && Catch::Contains(std::string("'") + f.record + "'"));
  }
}

TEST_CASE("SIGTERM leaves a checkpoint and whole output, and the run goes on from it", "[restart][cli]") {
  const auto out = test::scratch_dir() / "sigterm";
  std::filesystem::remove_all(out);
  const std::string run = "run " + test::scenario("quickstart.yaml").string() + " --threads 1 --out " + out.string() +
                          " --set run.strain=0.8";
  // Signalled once it has stepped (its first progress line), however slow the build.
  const auto stopped = test::run_oobleck_signalled(run + " --set run.progress_interval=0.2", "] step ", SIGTERM);
  INFO(stopped.output);
  REQUIRE(stopped.status == 128 + 15);
  CHECK(stopped.output.find("stopped by signal 15") != std::string::npos);
  REQUIRE(std::filesystem::exists(out / "quickstart.checkpoint"));
  CHECK(std::filesystem::exists(out / "summary.json"));
  CHECK(std::filesystem::exists(out / "quickstart.h5"));
  for (const auto& entry : std::filesystem::directory_iterator(out))  // nothing half-written
    CHECK(entry.path().string().find(".tmp") == std::string::npos);
  const auto wall_time = [&] {  // summary.json's wall_time_s
    std::ifstream summary(out / "summary.json");
    const std::string text((std::istreambuf_iterator<char>(summary)), std::istreambuf_iterator<char>());
    const auto at = text.find("\"wall_time_s\": ");
    REQUIRE(at != std::string::npos);
    return std::make_pair(std::stod(text.substr(at + 15)), text);
  };
  const double stopped_wall = wall_time().first;

  const auto resumed = test::run_oobleck(run + " --restart " + (out / "quickstart.checkpoint").string());
  INFO(resumed.output);
  CHECK(resumed.status == 0);
  CHECK(resumed.output.find("continuing from") != std::string::npos);
  const auto [resumed_wall, text] = wall_time();
  CHECK(resumed_wall > stopped_wall);  // the time before the stop is carried over
  CHECK(text.find("\"steps\": 802") != std::string::npos);
  CHECK(text.find("\"complete\": true") != std::string::npos);
  CHECK(std::filesystem::exists(out / "quickstart_bodies.xdmf"));  // the snapshots, for ParaView
}

TEST_CASE("a full disk stops a run with exit 1 naming the checkpoint, and the previous checkpoint stays whole",
          "[restart][cli]") {
  const auto out = test::scratch_dir() / "full_disk";
  std::filesystem::remove_all(out);
  const std::string run = "run " + test::scenario("quickstart.yaml").string() + " --threads 1 --out " + out.string();
  const auto first = test::run_oobleck(run + " --set \"run={steps: 20}\"");
  INFO(first.output);
  REQUIRE(first.status == 0);
  const auto checkpoint = out / "quickstart.checkpoint";
  const auto slurp = [](const std::filesystem::path& p) {
    std::ifstream in(p, std::ios::binary);
    return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  };
  const std::string before = slurp(checkpoint), summary = slurp(out / "summary.json");

  // Files may grow to 1 MB (the shell counts in blocks of 512 or 1024 bytes):
  // the next checkpoint, several MB, cannot be written.
  const auto full = test::run_oobleck(
      run + " --set \"run={steps: 60}\" --set output.checkpoint_every=20 --restart " + checkpoint.string(),
      "trap '' XFSZ; ulimit -f 1024; ");
  INFO(full.output);
  CHECK(full.status == 1);
  CHECK_THAT(full.output, Catch::Contains("failed at step 40") &&
                              Catch::Contains("cannot write '" + checkpoint.string() + "'") &&
                              Catch::Contains("previous file is kept"));
  CHECK(slurp(checkpoint) == before);
  CHECK(slurp(out / "summary.json") == summary);
  for (const auto& entry : std::filesystem::directory_iterator(out))
    CHECK(entry.path().string().find(".tmp") == std::string::npos);
}

TEST_CASE("a second run into a held output folder is refused, and a later run clears a killed one's temporaries",
          "[restart][cli]") {
  // The lock is an flock on <out>/.oobleck.lock, released when its process
  // ends however it ends; here the test holds it as a running oobleck would.
  const auto out = test::scratch_dir() / "locked";
  std::filesystem::remove_all(out);
  std::filesystem::create_directories(out);
  const auto lock = out / ".oobleck.lock";
  const int fd = ::open(lock.c_str(), O_RDWR | O_CREAT, 0644);
  REQUIRE(fd >= 0);
  REQUIRE(::flock(fd, LOCK_EX | LOCK_NB) == 0);
  const std::string run = "run " + test::scenario("quickstart.yaml").string() + " --threads 1 --out " + out.string() +
                          " --set \"run={steps: 3}\"";
  const auto refused = test::run_oobleck(run);
  INFO(refused.output);
  CHECK(refused.status == 2);
  CHECK_THAT(refused.output, Catch::Contains("in use by another oobleck run") && Catch::Contains(lock.string()));
  CHECK_FALSE(std::filesystem::exists(out / "quickstart.h5"));
  ::close(fd);  // the first run ends, killed: it leaves a temporary
  const auto stale = out / "quickstart.checkpoint.tmp99999999";
  std::ofstream(stale) << "half a checkpoint";
  const auto second = test::run_oobleck(run);
  INFO(second.output);
  CHECK(second.status == 0);
  CHECK_FALSE(std::filesystem::exists(stale));
}

TEST_CASE("SIGHUP stops a run with its checkpoint like SIGTERM", "[restart][cli]") {
  const auto out = test::scratch_dir() / "sighup";
  std::filesystem::remove_all(out);
  const auto stopped =
      test::run_oobleck_signalled("run " + test::scenario("quickstart.yaml").string() + " --threads 1 --out " +
                                      out.string() + " --set run.strain=0.8 --set run.progress_interval=0.2",
                                  "] step ", SIGHUP);
  INFO(stopped.output);
  CHECK(stopped.status == 128 + 1);
  CHECK(stopped.output.find("stopped by signal 1") != std::string::npos);
  CHECK(std::filesystem::exists(out / "quickstart.checkpoint"));
  CHECK(std::filesystem::exists(out / "summary.json"));
}
