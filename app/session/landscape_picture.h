// graspscope: app/session/landscape_picture.h — `render --landscape`: a point's 300-view graspness
// landscape drawn as discs on a sphere around it, the best view as an approach arrow.
#pragma once

#include <string>

#include "app/session/request_parsing.h"
#include "engine/camera/view_spec.h"
#include "engine/scene/overlay_style.h"
#include "io/dataset/input.h"
#include "io/formats/prediction_bundle.h"

#include "io/dataset/view_landscape.h"

namespace graspscope {
class PictureRenderer;
}

namespace CLI {
class App;  // add() is defined in app/cli/
}

namespace graspscope::app {

struct LandscapeFlags {
  std::string at;       ///< POINT_INDEX or x,y,z (camera frame)
  std::string json;     ///< also write the landscape as JSON
  std::string closeup;  ///< close-up picture path (default: OUT with _closeup)
  float radius = 0.03f;
  void add(CLI::App& verb);
  bool enabled() const { return !at.empty(); }
};

/// Everything drawn for one landscape.
struct LandscapeOverlay {
  io::ViewLandscape landscape;
  Eigen::Vector3f center = Eigen::Vector3f::Zero();
  float radius = 0.03f;
  OverlayPoints discs;
  Mesh arrow;
  ResolvedOverlayStyle style;
};

/// The point flags.at names: a point index into the drawn cloud or x,y,z in the camera frame.
/// Throws graspscope::Error for a bad index or text.
Eigen::Vector3f landscapePoint(const LandscapeFlags& flags, const io::LoadedInput& in);

/// Computes the landscape at `point` for a dataset frame input; throws graspscope::Error for
/// other inputs.
LandscapeOverlay buildLandscape(const Eigen::Vector3f& point, float radius,
                                const io::LoadedInput& in, const InputFlags& input);

/// "no ground truth within 5 mm (...)": what to say of a landscape whose label point is out of
/// reach (io::ViewLandscape::hasGroundTruth() is false).
std::string noGroundTruthNote(const io::ViewLandscape& landscape);

/// The predicted landscape of the bundle seed nearest to `point`: its view_score over GSNet's
/// 300 template views, the decoded (top) view as the arrow. Throws graspscope::Error when the
/// bundle has no seeds or view scores.
LandscapeOverlay buildPredictedLandscape(const Eigen::Vector3f& point, float radius,
                                         const io::PredictionBundle& bundle);
/// Index of the bundle seed nearest to `point` (-1 when there are none).
int nearestSeed(const io::PredictionBundle& bundle, const Eigen::Vector3f& point);

/// Disc size (pixels) that makes neighbouring views touch at this view's distance.
float discSize(const LandscapeOverlay& overlay, const ViewSpec& view);

/// The close-up: the sphere alone, seen from the side of `mainView`.
ViewSpec closeupView(const LandscapeOverlay& overlay, const ViewSpec& mainView,
                     const CloudFrame& frame);

}  // namespace graspscope::app
