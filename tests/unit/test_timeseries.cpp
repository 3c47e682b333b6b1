// The time series (framework/core/Timeseries): a column of finite values
// refuses NaN and infinity with a RunError naming the column and the step,
// so an unstable run stops at its first non-finite observable; a ratio
// column records NaN where it is undefined.
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>

#include "framework/core/Error.hpp"
#include "framework/core/Timeseries.hpp"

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
