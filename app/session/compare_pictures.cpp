// graspscope: app/session/compare_pictures.cpp
#include "app/session/compare_pictures.h"

#include <algorithm>
#include <cmath>

#include "app/session/framed_picture.h"
#include "app/session/picture_composer.h"
#include "app/session/scene_session.h"
#include "engine/camera/view_fit.h"
#include "engine/core/error.h"
#include "engine/scene/grasp_style.h"
#include "io/formats/grasp_files.h"
#include "viewer/picture_renderer.h"

namespace graspscope::app {
namespace {

// A run's ranked grasps as drawn (widths clipped as the evaluator clips them) and the change
// of each, from the pairs.
struct RunGrasps {
  GraspGroup grasps;
  std::vector<float> values;
};

RunGrasps runGrasps(const io::FrameGraspMatch& m, bool b) {
  const std::vector<RankedGrasp>& list = b ? m.b : m.a;
  RunGrasps out;
  out.grasps.resize(list.size());
  out.values.resize(list.size());
  for (std::size_t i = 0; i < list.size(); ++i) {
    out.grasps[i] = list[i].grasp;
    out.grasps[i].width = std::clamp(out.grasps[i].width, 0.0, 0.1);
  }
  for (const GraspPair& p : m.pairs) {
    const int i = b ? p.b : p.a;
    if (i >= 0)
      out.values[static_cast<std::size_t>(i)] = static_cast<float>(graspChange(m.a, m.b, p));
  }
  return out;
}

GraspStyle transitionStyle(const std::string& run) {
  GraspStyle gs;
  gs.colormap = ColormapId::Transition;
  gs.title = "run " + run + ": what happened";
  gs.categoryNames.push_back("");
  for (int c = 1; c <= 6; ++c)
    gs.categoryNames.push_back(graspChangeName(static_cast<GraspChange>(c)));
  return gs;
}

}  // namespace

ComparedFramePictures renderComparedFrame(PictureRenderer& renderer, const std::string& dataset,
                                          const std::string& camera, int scene, int frame,
                                          const io::FrameGraspMatch& match, int width) {
  SessionOptions so;
  so.input.input = dataset;
  so.input.scene = scene;
  so.input.frame = frame;
  so.input.camera = camera;
  SceneSession session(so);
  const io::LoadedInput& in = session.input();
  if (!in.frame) throw Error(dataset, "frame " + std::to_string(frame) + " has no camera");
  const ViewSpec full = sensorView(in.frame->intrinsics);
  const int height = static_cast<int>(std::lround(full.height * double(width) / full.width));
  const ViewSpec camera0 = resizeView(full, width, height);

  PictureComposer composer(session, io::defaultGripperSpec());
  PictureSettings settings;
  const bool rgb = session.cloud().hasColors();
  settings.color = rgb ? "rgb" : "depth";  // depth-only frames: grey by depth, for the shapes
  if (!rgb) settings.colormap = "gray";
  composer.update(settings, camera0, true);
  Picture& p = composer.picture();
  p.points.legend.reset();
  p.points.style.muted = 0.45f;  // the grippers' colours carry the picture
  p.style.legendPlacement = LegendPlacement::RightColumn;

  const RunGrasps a = runGrasps(match, false), b = runGrasps(match, true);
  GraspGroup both = a.grasps;
  both.insert(both.end(), b.grasps.begin(), b.grasps.end());
  const DrawingGripper gripper = pictureGripper(io::defaultGripperSpec().drawing, both, camera0,
                                                gripperPixelsFor(width, height));
  // Framed on both runs' grippers and the labelled objects (a frame without labels: the
  // grippers only, which sit on the objects, rather than the whole table).
  Picture framing = p;
  framing.shownGrasps = both;
  std::vector<Eigen::Vector3d> content = framedContent(session, framing, gripper);
  const std::vector<std::uint8_t> objects = session.foregroundMask();
  if (!both.empty() &&
      std::all_of(objects.begin(), objects.end(), [](std::uint8_t m) { return m; })) {
    framing.shownGrasps.clear();
    content.clear();
    for (const Grasp& g : both)
      for (const auto& v : gripperMesh(g, gripper).vertices)
        content.push_back(v);
  }

  renderer.setCloud(session.cloud());
  const GraspStyle styleA = transitionStyle("A"), styleB = transitionStyle("B");
  // Both runs' legends list every change, so both pictures lay out alike.
  std::vector<float> allIds = {1, 2, 3, 4, 5, 6};
  const GraspGroup six(6);
  const ResolvedGraspStyle legendA = resolveGraspStyle(six, std::vector<bool>(6), styleA, &allIds);
  renderer.setGrasps(six, std::vector<bool>(6), gripper, &allIds);
  const std::vector<PixelRect> legends =
      renderer.layoutLegends(&p.points, p.style, camera0, &legendA, nullptr);
  PixelRect area{0, 0, static_cast<float>(width), static_cast<float>(height)};
  for (const PixelRect& r : legends)
    area.x1 = std::min(area.x1, r.x0);
  ComparedFramePictures out;
  out.view = fitViewToContent(camera0, content, area);
  p.points.style.pointSize = std::max(
      2.f, static_cast<float>(std::ceil(out.view.intrinsics->fx / in.frame->intrinsics.fx)));
  const DrawingGripper drawn = pictureGripper(io::defaultGripperSpec().drawing, both, out.view,
                                              gripperPixelsFor(width, height));
  for (const auto& [run, style, image] :
       {std::tuple{&a, &styleA, &out.a}, std::tuple{&b, &styleB, &out.b}}) {
    const std::vector<bool> flagged(run->grasps.size(), false);
    renderer.setGrasps(run->grasps, flagged, drawn, &run->values);
    ResolvedGraspStyle gs = resolveGraspStyle(run->grasps, flagged, *style, &run->values);
    *image =
        renderer.render(&p.points, p.style, out.view, run->grasps.empty() ? nullptr : &gs, nullptr);
  }
  return out;
}

}  // namespace graspscope::app
