// The time series (framework/core/Timeseries): a column of finite values
// refuses NaN and infinity with a RunError naming the column and the step,
// so an unstable run stops at its first non-finite observable; a ratio
// column records NaN where it is undefined. A checkpoint restores into a
// time series that observes a column more, that column NaN in its rows.
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>

#include "framework/core/Error.hpp"
#include "framework/core/StateArchive.hpp"
#include "framework/core/Timeseries.hpp"
#include "tests/support/TestSupport.hpp"

using namespace oobleck;

TEST_CASE("a non-finite observable stops the run naming it and the step", "[unit][timeseries]") {
  Timeseries ts;
  const int energy = ts.declare("kinetic_energy", dim::energy, "fluid kinetic energy");
  const int mu = ts.declare("macroscopic_friction", dim::none, "mu = sigma / P", Timeseries::Values::may_be_undefined);
  ts.reserve(4);
  ts.record(energy, 0, 1.0);
  ts.record(mu, 0, std::numeric_limits<double>::quiet_NaN());  // P = 0 at the start
  CHECK(std::isnan(ts.columns()[1].values[0]));
  for (const double bad : {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity(),
                           -std::numeric_limits<double>::infinity()}) {
    try {
      ts.record(energy, 100, bad);
      FAIL("recorded " << bad);
    } catch (const RunError& e) {
      CHECK_THAT(e.what(), Catch::Contains("step 100") && Catch::Contains("'kinetic_energy'") &&
                               Catch::Contains(std::isnan(bad) ? "NaN" : "infinite"));
    }
  }
  CHECK(ts.steps().size() == 1);  // the refused value opened no row
}

TEST_CASE("a checkpoint restores into a time series with a column it lacks, NaN in its rows", "[unit][timeseries]") {
  Timeseries before;
  const int energy = before.declare("kinetic_energy", dim::energy, "fluid kinetic energy");
  for (long step = 0; step < 3; ++step) before.record(energy, step, 1.0 + static_cast<double>(step));
  StateArchive saved;
  before.archive(saved);
  const auto path = test::scratch_dir() / "timeseries_column_added.checkpoint";
  saved.write(path);

  Timeseries after;
  after.declare("kinetic_energy", dim::energy, "fluid kinetic energy");
  after.declare("solves_per_substep", dim::none, "network solves per sub-step");
  StateArchive loaded = StateArchive::read(path);
  after.archive(loaded);
  REQUIRE(after.steps().size() == 3);
  CHECK(after.columns()[0].values == before.columns()[0].values);
  REQUIRE(after.columns()[1].values.size() == 3);
  for (double v : after.columns()[1].values) CHECK(std::isnan(v));
}
