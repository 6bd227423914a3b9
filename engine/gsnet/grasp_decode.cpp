// graspscope: engine/gsnet/grasp_decode.cpp
#include "engine/gsnet/grasp_decode.h"

#include <algorithm>
#include <string>

#include "engine/core/error.h"
#include "engine/grasp/grasp_grid.h"
#include "engine/gsnet/gsnet_constants.h"

namespace graspscope::gsnet {

GraspGroup decodeGrasps(std::span<const Eigen::Vector3f> seeds,
                        std::span<const Eigen::Vector3f> topViewXyz, std::span<const float> scores,
                        std::span<const float> widths) {
  const std::size_t m = seeds.size(), cells = kGraspsPerView;
  if (topViewXyz.size() != m || scores.size() != m * cells || widths.size() != m * cells)
    throw Error("GSNet decode: " + std::to_string(m) + " seeds, " +
                std::to_string(topViewXyz.size()) + " views, " + std::to_string(scores.size()) +
                " scores and " + std::to_string(widths.size()) + " widths (want seeds × " +
                std::to_string(cells) + ")");
  GraspGroup out(m);
  for (std::size_t i = 0; i < m; ++i) {
    const float* row = scores.data() + i * cells;
    const std::size_t idx = static_cast<std::size_t>(std::max_element(row, row + cells) - row);
    const int angleBin = static_cast<int>(idx) / kNumDepths;
    const int depthBin = static_cast<int>(idx) % kNumDepths;
    // torch does these in float32: (idx % 4 + 1)·0.01 and 1.2·w/10.
    const float depth = static_cast<float>(depthBin + 1) * 0.01f;
    const float width = std::clamp(1.2f * widths[i * cells + idx] / 10.0f, 0.0f, kGraspMaxWidth);
    Grasp& g = out[i];
    g.score = row[idx];
    g.width = width;
    g.height = 0.02f;
    g.depth = depth;
    // torch rotates by the float32 angle in float32 arithmetic; the float64 helper with the
    // bin's exact angle agrees to about an ulp of the float32 result.
    g.rotation =
        viewpointToMatrix(-topViewXyz[i].cast<double>(), angleOfBin(angleBin)).cast<double>();
    g.translation = seeds[i].cast<double>();
    g.objectId = -1.0;
  }
  return out;
}

}  // namespace graspscope::gsnet
