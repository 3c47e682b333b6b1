#include "framework/core/Timeseries.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "framework/core/Error.hpp"
#include "framework/core/StateArchive.hpp"

namespace oobleck {

int Timeseries::declare(const std::string& name, Dimension dimension, const std::string& doc, Values allowed,
                        const std::string& symbol) {
  for (std::size_t i = 0; i < columns_.size(); ++i)
    if (columns_[i].name == name) return static_cast<int>(i);
  columns_.push_back({name, dimension, doc, {}, allowed, symbol, ""});
  columns_.back().values.reserve(reserved_);
  columns_.back().values.resize(steps_.size(), std::numeric_limits<double>::quiet_NaN());
  return static_cast<int>(columns_.size() - 1);
}

void Timeseries::reserve(std::size_t rows) {
  reserved_ = std::max(reserved_, rows);
  steps_.reserve(reserved_);
  for (auto& c : columns_) c.values.reserve(reserved_);
}

void Timeseries::record(int id, long step, double value) {
  const Column& column = columns_[static_cast<std::size_t>(id)];
  if (!std::isfinite(value) && column.allowed == Values::finite)
    throw RunError("step " + std::to_string(step) + ": the observable '" + column.name + "' (" + column.doc +
                   ") is " + (std::isnan(value) ? "NaN" : "infinite") +
                   "; the run has gone unstable. Check the report's Mach, Re_p and stable-interval figures "
                   "(oobleck check), or shorten the steps.");
  if (steps_.empty() || steps_.back() != step) {
    steps_.push_back(step);
    for (auto& c : columns_) c.values.push_back(std::numeric_limits<double>::quiet_NaN());
  }
  columns_[static_cast<std::size_t>(id)].values.back() = value;
}

std::size_t Timeseries::steady_row() const {
  return static_cast<std::size_t>(std::lower_bound(steps_.begin(), steps_.end(), steady_start_) - steps_.begin());
}

void Timeseries::archive(StateArchive& a) {
  a.scope("timeseries.");
  a.vector("step", steps_);
  for (auto& c : columns_) {
    // a column this version adds to a checkpoint's: unrecorded (NaN) in the restored rows
    if (a.loading() && !a.next_is(c.name))
      c.values.assign(steps_.size(), std::numeric_limits<double>::quiet_NaN());
    else
      a.vector(c.name, c.values);
  }
  a.scope("");
}

const Timeseries::Column* Timeseries::find(const std::string& name) const {
  for (const auto& c : columns_)
    if (c.name == name) return &c;
  return nullptr;
}

}  // namespace oobleck
