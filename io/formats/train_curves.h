// graspscope: io/formats/train_curves.h — the CSV tables `graspscope train` keeps beside its
// checkpoints (losses.csv per step, validation.csv per validated epoch) and their log plots.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace graspscope::io {

/// A table of numbers with named columns; every row has columns.size() values. Written
/// atomically (CSV + a PNG plot of every column after the first `keyColumns`), read back on
/// resume so an interrupted run's curves continue where they stopped.
struct CurveTable {
  std::vector<std::string> columns;
  std::size_t keyColumns = 2;  ///< Leading columns that index rows (epoch, step), not plotted.
  std::vector<std::vector<double>> rows;

  /// Writes DIR/NAME.csv and DIR/NAME.png atomically.
  void write(const std::filesystem::path& dir, const std::string& name) const;
  /// Appends the rows of an existing CSV with the same header; a header with fewer
  /// columns (a file from an older graspscope) gets NaN for the missing trailing ones.
  void read(const std::filesystem::path& file);
  /// Drops rows whose first value is at least `epoch` (an epoch that is being redone).
  void dropFromEpoch(double epoch);
  /// Drops rows at or after (epoch, step) in (first, second) column order (steps being redone
  /// after a mid-epoch checkpoint).
  void dropFrom(double epoch, double step);
};

}  // namespace graspscope::io
