// graspscope: app/session/framed_picture.cpp
#include "app/session/framed_picture.h"

#include <algorithm>
#include <cmath>

#include "engine/camera/view_fit.h"
#include "viewer/picture_renderer.h"

namespace graspscope::app {

std::vector<Eigen::Vector3d> framedContent(const SceneSession& session, const Picture& picture,
                                           const DrawingGripper& gripper) {
  std::vector<Eigen::Vector3d> content;
  const PointCloud& cloud = session.cloud();
  const std::vector<std::uint8_t> objects = session.foregroundMask();
  for (std::size_t i = 0; i < cloud.size(); ++i)
    if (objects[i]) content.push_back(cloud.positions[i].cast<double>());
  for (const Grasp& g : picture.shownGrasps)
    for (const auto& v : gripperMesh(g, gripper).vertices)
      content.push_back(v);
  return content;
}

namespace {

// One depth pixel per sprite closes only the sensor's own picture: a resampled depth grid
// leaves a regular pattern of holes at 1 px, and a zoomed one needs proportionally more.
float spriteSizeFor(const ViewSpec& view, const SceneSession& session) {
  const auto& frame = session.input().frame;
  if (!frame || !view.intrinsics) return 2.f;
  const double scale = view.intrinsics->fx / frame->intrinsics.fx;
  if (std::abs(scale - 1) < 1e-9) return 1.f;
  return static_cast<float>(std::max(2.0, std::ceil(scale - 1e-6)));
}

/// True when some content point, seen through `view`, lands on a legend (grown by a gap).
bool contentUnderLegends(const ViewSpec& view, const std::vector<Eigen::Vector3d>& content,
                         const std::vector<PixelRect>& legends) {
  const Eigen::Matrix4d toCamera = worldToCamera(view);
  const PinholeIntrinsics k = effectiveIntrinsics(view);
  constexpr float kGap = 8.f;
  for (const auto& p : content) {
    const Eigen::Vector4d c = toCamera * p.homogeneous();
    if (!(c.z() > view.zNear)) continue;
    const double u = k.fx * c.x() / c.z() + k.cx + 0.5, v = k.fy * c.y() / c.z() + k.cy + 0.5;
    for (const PixelRect& r : legends)
      if (u >= r.x0 - kGap && u <= r.x1 + kGap && v >= r.y0 - kGap && v <= r.y1 + kGap) return true;
  }
  return false;
}

}  // namespace

FramedPicture renderFramedPicture(PictureRenderer& renderer, SceneSession& session,
                                  PictureComposer& composer, PictureSettings settings,
                                  const ViewSpec& camera) {
  const auto compose = [&](const ViewSpec& view) {
    composer.update(settings, view, true);
    composer.picture().style.legendPlacement = LegendPlacement::RightColumn;
    composer.refitGripper(view);
  };
  compose(camera);
  renderer.setCloud(session.cloud());
  Picture& p = composer.picture();
  uploadPicture(renderer, p, composer.gripper());
  const std::vector<PixelRect> legends = renderer.layoutLegends(
      &p.points, p.style, camera, p.grasps ? &*p.grasps : nullptr, p.overlayStyle());
  FramedPicture out;
  const PixelRect whole{0, 0, static_cast<float>(camera.width), static_cast<float>(camera.height)};
  // The gripper as thickened for the unfitted view is at least as thick as the final one
  // (zooming in only thins it in metres), so framing with it leaves the drawn grippers inside.
  const DrawingGripper framing = p.drawnGripper ? *p.drawnGripper : composer.gripper().drawing;
  const std::vector<Eigen::Vector3d> content = framedContent(session, p, framing);
  // Centred in the whole picture when the legends (top right) then cover none of it: a subject
  // narrower than the picture leaves room beside it, and a column kept free for the legends
  // would push it left and leave a third of the picture empty. Else left of the legend column.
  out.sceneArea = whole;
  out.view = fitViewToContent(camera, content, whole);
  if (!legends.empty() && contentUnderLegends(out.view, content, legends)) {
    for (const PixelRect& r : legends)  // the scene ends where the legend column begins
      out.sceneArea.x1 = std::min(out.sceneArea.x1, r.x0);
    out.view = fitViewToContent(camera, content, out.sceneArea);
  }
  // Automatic sprites close the frame's pixels at the new zoom; an explicit --point-size wins
  // (a bundle's ~15k sampled points need larger discs than the frame's own pixels).
  if (!(settings.pointSize > 0)) settings.pointSize = spriteSizeFor(out.view, session);
  compose(out.view);
  out.image = renderPicture(renderer, composer.picture(), out.view, composer.gripper());
  out.legends = renderer.legendRects();
  return out;
}

}  // namespace graspscope::app
