#pragma once
// Observables recorded during a run, one column per quantity and one row per
// observation step. Owned by the Simulation so that output and checkpoints
// handle every module's series alike. Columns are declared at configure time
// and rows reserved for the whole run: recording never allocates.
#include <string>
#include <vector>

#include "framework/core/Dimension.hpp"

namespace oobleck {

class StateArchive;

class Timeseries {
 public:
  /// What a column may record: finite values only (a non-finite one means the
  /// run has gone unstable), or also NaN where the quantity is undefined (a
  /// ratio whose denominator vanishes, such as mu = sigma / P at P = 0).
  enum class Values { finite, may_be_undefined };
  struct Column {
    std::string name;
    Dimension dimension;
    std::string doc;
    std::vector<double> values;  // lattice units; NaN where not observed at a row's step
    Values allowed = Values::finite;
    std::string symbol;  // the paper's short name, for summary.json's "rheology" block and the tools; "" for none
    std::string panel;   // the title of the figure panel tools/plot_run draws it in, with the panel's other columns
  };

  /// Declares a column (or returns the existing one of that name). A column
  /// with a `symbol` is one of the quantities the paper reports ("mu", "Iv",
  /// "eta_r", ...): its steady mean and error also appear under that name.
  int declare(const std::string& name, Dimension dimension, const std::string& doc,
              Values allowed = Values::finite, const std::string& symbol = "");
  /// Puts column `id` in the figure panel titled `title` (plot_run's run figure).
  void set_panel(int id, const std::string& title) { columns_[static_cast<std::size_t>(id)].panel = title; }
  /// Reserves room for `rows` observations in every column.
  void reserve(std::size_t rows);
  /// Records value (lattice units) of column `id` at `step`; a new step opens
  /// a new row. A non-finite value in a column of finite values throws
  /// RunError naming the column and the step: the run stops there, before the
  /// value reaches a checkpoint or the summary.
  void record(int id, long step, double value);

  const std::vector<long>& steps() const { return steps_; }
  const std::vector<Column>& columns() const { return columns_; }
  const Column* find(const std::string& name) const;
  bool empty() const { return steps_.empty(); }

  /// First step of the steady state: rows from here on enter the run's
  /// averages (summary.json); the start-up before it is discarded.
  void set_steady_start(long step) { steady_start_ = step; }
  long steady_start() const { return steady_start_; }
  /// Index of the first row at or after steady_start().
  std::size_t steady_row() const;

  /// Saves or restores the rows recorded so far, column by column
  /// (checkpoints). A column the checkpoint lacks (one a later version
  /// observes) restores as NaN rows, so that a run resumes across it.
  void archive(StateArchive& archive);

 private:
  std::vector<long> steps_;
  std::vector<Column> columns_;
  std::size_t reserved_ = 0;
  long steady_start_ = 0;
};

}  // namespace oobleck
