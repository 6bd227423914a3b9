// graspscope: engine/image/line_plot.h — a small CPU line plot (training loss curves) for a
// PNG next to the CSV; no text: the series' colours are listed where the plot is described.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "engine/image/image.h"

namespace graspscope {

struct PlotSeries {
  std::vector<double> values;  ///< one per step; non-positive or non-finite values are skipped
  Eigen::Vector3f color{0.f, 0.f, 0.f};
};

/// Draws every series against its index on a log10 y axis shared by all, with a light grid at
/// each power of ten, on white. Empty series draw nothing.
ImageRgba8 plotLogSeries(const std::vector<PlotSeries>& series, int width = 900, int height = 420);

}  // namespace graspscope
