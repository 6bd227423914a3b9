// graspscope: app/landscape_picture.cpp
#include "app/landscape_picture.h"

#include <cmath>
#include <cstdlib>

#include "engine/core/error.h"
#include "engine/core/log.h"
#include "io/atomic_file.h"
#include "io/graspnet_layout.h"

namespace graspscope::app {

void LandscapeFlags::add(CLI::App& verb) {
  verb.add_option(
      "--landscape", at,
      "Draw the 300-view graspness landscape of a dataset point: POINT_INDEX (into the drawn "
      "cloud) or x,y,z (camera frame, m)");
  verb.add_option("--landscape-json", json,
                  "Also write the landscape (views, graspness, 12x4 tables) as JSON");
  verb.add_option("--landscape-closeup", closeup,
                  "Close-up PNG of the sphere alone (default: OUT_closeup.png)");
  verb.add_option("--landscape-radius", radius, "Sphere radius (m)")->capture_default_str();
}

LandscapeOverlay buildLandscape(const LandscapeFlags& f, const io::LoadedInput& in,
                                const InputFlags& input) {
  if (!in.frame || !io::GraspNetLayout::looksLikeDataset(input.input))
    throw Error(input.input,
                "--landscape needs a dataset root in the GraspNet layout (labels give the views)");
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
  } else {
    char* end = nullptr;
    const long index = std::strtol(f.at.c_str(), &end, 10);
    if (*end != '\0' || index < 0 || static_cast<std::size_t>(index) >= in.cloud.size())
      throw Error("--landscape point index must be in [0, " + std::to_string(in.cloud.size()) +
                  "); got '" + f.at + "'");
    point = in.cloud.positions[static_cast<std::size_t>(index)];
  }
  LandscapeOverlay o;
  o.landscape = io::computeViewLandscape(io::GraspNetLayout(input.input), input.scene, input.camera,
                                         input.frame, point);
  o.center = point;
  o.radius = f.radius;
  for (std::size_t v = 0; v < o.landscape.views.size(); ++v) {
    o.discs.positions.push_back(point + f.radius * o.landscape.views[v]);
    o.discs.values.push_back(o.landscape.graspness[v]);
  }
  const Eigen::Vector3f best = o.landscape.views[static_cast<std::size_t>(o.landscape.bestView)];
  o.arrow = makeArrowMesh(point + (f.radius * 2.8f) * best, point + (f.radius * 1.15f) * best,
                          f.radius * 0.06f);
  o.style.colormap = ColormapId::GraspNet;  // blue (0) stays visible on the dark background
  o.style.range = {0.f, 1.f};
  o.style.legend = LegendSpec{"view graspness", ColormapId::GraspNet, {0.f, 1.f}, {}};
  Log::info("landscape at (" + std::to_string(point.x()) + ", " + std::to_string(point.y()) + ", " +
            std::to_string(point.z()) + "): model " + std::to_string(o.landscape.modelId) +
            " label point " + std::to_string(o.landscape.labelIndex) + " (" +
            std::to_string(o.landscape.labelDistance * 1000).substr(0, 5) +
            " mm away), best view " + std::to_string(o.landscape.bestView));
  if (!f.json.empty()) io::writeFileAtomic(f.json, io::viewLandscapeJson(o.landscape));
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
