// graspscope: app/session/landscape_picture.cpp
#include "app/session/landscape_picture.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>

#include "engine/core/error.h"
#include "engine/grasp/grasp_grid.h"

#include "engine/core/log.h"
#include "io/dataset/graspnet_layout.h"
#include "io/formats/atomic_file.h"

namespace graspscope::app {

Eigen::Vector3f landscapePoint(const LandscapeFlags& f, const io::LoadedInput& in) {
  Eigen::Vector3f point;
  if (f.at.find(',') != std::string::npos) {
    char* end = nullptr;
    const char* s = f.at.c_str();
    for (int i = 0; i < 3; ++i) {
      point[i] = std::strtof(s, &end);
      if (end == s || (i < 2 && *end != ','))
        throw Error("--landscape expects POINT_INDEX or x,y,z; got '" + f.at + "'");
      s = end + 1;
    }
    return point;
  }
  char* end = nullptr;
  const long index = std::strtol(f.at.c_str(), &end, 10);
  if (*end != '\0' || index < 0 || static_cast<std::size_t>(index) >= in.cloud.size())
    throw Error("--landscape point index must be in [0, " + std::to_string(in.cloud.size()) +
                "); got '" + f.at + "'");
  return in.cloud.positions[static_cast<std::size_t>(index)];
}

// The discs, the arrow and the style around `center` for per-view values in [0, 1].
static void drawLandscape(LandscapeOverlay& o, const Eigen::Vector3f& center, float radius) {
  o.center = center;
  o.radius = radius;
  for (std::size_t v = 0; v < o.landscape.views.size(); ++v) {
    o.discs.positions.push_back(center + radius * o.landscape.views[v]);
    o.discs.values.push_back(o.landscape.graspness[v]);
  }
  const Eigen::Vector3f best = o.landscape.views[static_cast<std::size_t>(o.landscape.bestView)];
  o.arrow = makeArrowMesh(center + (radius * 2.8f) * best, center + (radius * 1.15f) * best,
                          radius * 0.06f);
  o.style.colormap = ColormapId::GraspNet;  // blue (0) stays visible on the dark background
  o.style.range = {0.f, 1.f};
}

LandscapeOverlay buildLandscape(const Eigen::Vector3f& point, float radius,
                                const io::LoadedInput& in, const InputFlags& input) {
  if (!in.frame || !io::GraspNetLayout::looksLikeDataset(input.input))
    throw Error(input.input,
                "--landscape needs a dataset root in the GraspNet layout (labels give the views)");
  LandscapeOverlay o;
  o.landscape = io::computeViewLandscape(io::GraspNetLayout(input.input), input.scene, input.camera,
                                         input.frame, point);
  drawLandscape(o, point, radius);
  o.style.legend = LegendSpec{
      "view graspness", ColormapId::GraspNet, {0.f, 1.f}, {}, false, false, {}, {}, 0.f, {}};
  Log::info("landscape at (" + std::to_string(point.x()) + ", " + std::to_string(point.y()) + ", " +
            std::to_string(point.z()) + "): model " + std::to_string(o.landscape.modelId) +
            " label point " + std::to_string(o.landscape.labelIndex) + " (" +
            std::to_string(o.landscape.labelDistance * 1000).substr(0, 5) +
            " mm away), best view " + std::to_string(o.landscape.bestView));
  return o;
}

std::string noGroundTruthNote(const io::ViewLandscape& l) {
  char text[200];
  std::snprintf(text, sizeof text,
                "no ground truth within %.0f mm: the nearest label point (model %d) is %.1f mm "
                "away",
                l.reach() * 1000.0, l.modelId, l.labelDistance * 1000.0);
  return text;
}

int nearestSeed(const io::PredictionBundle& bundle, const Eigen::Vector3f& point) {
  int best = -1;
  float bestD = std::numeric_limits<float>::infinity();
  for (std::size_t i = 0; i < bundle.seeds.size(); ++i) {
    const float d = (bundle.seeds[i] - point).squaredNorm();
    if (d < bestD) {
      bestD = d;
      best = static_cast<int>(i);
    }
  }
  return best;
}

LandscapeOverlay buildPredictedLandscape(const Eigen::Vector3f& point, float radius,
                                         const io::PredictionBundle& bundle) {
  const int seed = nearestSeed(bundle, point);
  if (seed < 0 || bundle.viewScores.size() != bundle.seeds.size() * kNumViews)
    throw Error(bundle.source,
                "a predicted view landscape needs xyz_graspable and view_score in the bundle");
  LandscapeOverlay o;
  io::ViewLandscape& l = o.landscape;
  l.query = point;
  l.labelPoint = bundle.seeds[static_cast<std::size_t>(seed)];
  l.labelDistance = (l.labelPoint - point).norm();
  l.labelIndex = seed;
  l.views = generateViews(kNumViews);
  const float* scores = &bundle.viewScores[static_cast<std::size_t>(seed) * kNumViews];
  l.graspness.assign(scores, scores + kNumViews);
  l.bestView = bundle.topViews.size() == bundle.seeds.size()
                   ? bundle.topViews[static_cast<std::size_t>(seed)]
                   : static_cast<int>(std::max_element(scores, scores + kNumViews) - scores);
  drawLandscape(o, l.labelPoint, radius);
  o.style.legend = LegendSpec{"predicted view graspness",
                              ColormapId::GraspNet,
                              {0.f, 1.f},
                              {},
                              false,
                              false,
                              {},
                              {},
                              0.f,
                              {}};
  Log::info("predicted landscape of seed " + std::to_string(seed) + " (" +
            std::to_string(l.labelDistance * 1000).substr(0, 5) +
            " mm from the point), decoded view " + std::to_string(l.bestView));
  return o;
}

float discSize(const LandscapeOverlay& o, const ViewSpec& view) {
  const double dist = (view.eye - o.center.cast<double>()).norm();
  const double f = effectiveIntrinsics(view).fy;
  // 300 views on a sphere: neighbours are about r·√(4π/300) ≈ 0.2·r apart.
  const double px = f * 0.2 * o.radius / std::max(dist, 1e-3);
  return static_cast<float>(std::clamp(px, 3.0, 48.0));
}

ViewSpec closeupView(const LandscapeOverlay& o, const ViewSpec& main, const CloudFrame& frame) {
  OrientedBox box;
  box.center = o.center;
  box.halfExtent = Eigen::Vector3f::Constant(o.radius * 1.3f);
  CloudFrame side = frame;
  side.front =
      (main.eye.cast<float>() - o.center).normalized();  // look from where the main camera is
  return orbitView(box, side, {0, 20, 1.0}, main.width, main.height);
}

}  // namespace graspscope::app
