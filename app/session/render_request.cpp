// graspscope: app/session/render_request.cpp — renderRequest: what `graspscope render` does once
// its flags are parsed.
#include <cmath>
#include <filesystem>
#include <memory>
#include <optional>

#include "app/session/framed_picture.h"
#include "app/session/grasp_flags.h"
#include "app/session/landscape_picture.h"
#include "app/session/picture_composer.h"
#include "app/session/picture_flags.h"
#include "app/session/render_request.h"
#include "app/session/request_parsing.h"
#include "app/session/scene_session.h"
#include "engine/core/error.h"
#include "engine/core/log.h"
#include "engine/core/stage_timer.h"
#include "io/formats/atomic_file.h"
#include "io/formats/png_io.h"
#include "io/formats/view_spec_json.h"
#include "viewer/picture_renderer.h"

namespace graspscope::app {
namespace {

ViewSpec chooseView(const RenderRequest& o, const SceneSession& session,
                    const std::optional<ViewState>& state, bool& sensor) {
  const io::LoadedInput& in = session.input();

  std::string kind = state ? "file" : o.view.empty() ? (in.frame ? "sensor" : "orbit") : o.view;
  // "fit" starts from the frame's camera (or the orbit), then frames its content when drawn.
  if (kind == "fit") kind = in.frame ? "sensor" : "orbit";
  ViewSpec view;
  sensor = false;
  if (kind == "sensor") {
    if (!in.frame)
      throw Error(in.source,
                  "--view sensor needs an RGB-D frame (this input has no camera); use --view orbit "
                  "or a view JSON");
    view = sensorView(in.frame->intrinsics);
    sensor = true;
  } else if (kind == "orbit") {
    view = orbitView(session.sceneBox(), in.cloud.frame, {o.azimuth, o.elevation, o.zoom},
                     o.width ? o.width : 1280, o.height ? o.height : 720);
  } else {
    view = state->camera;
    sensor = in.frame && view.intrinsics && *view.intrinsics == in.frame->intrinsics;
  }
  if ((o.width && o.width != view.width) || (o.height && o.height != view.height)) {
    const int w = o.width
                      ? o.width
                      : static_cast<int>(std::lround(view.width * double(o.height) / view.height));
    const int h = o.height
                      ? o.height
                      : static_cast<int>(std::lround(view.height * double(o.width) / view.width));
    view = resizeView(view, w, h);
  }
  if (view.width > 16384 || view.height > 16384 || view.width <= 0 || view.height <= 0)
    throw Error("image size must be between 1x1 and 16384x16384");
  return view;
}

// Flags that would otherwise be ignored or give a silent wrong picture.
void checkRenderFlags(const RenderRequest& o) {
  const auto name = [&](const char* key) { return spelt(o.spelling, key); };
  for (const auto& [key, value] : {std::pair{"width", o.width}, std::pair{"height", o.height}})
    if (o.given.count(key) && value <= 0)
      throw Error(name(key) + " must be a positive number of pixels, not " + std::to_string(value));
  if (o.given.count("zoom") && !(o.zoom > 0 && std::isfinite(o.zoom)))
    throw Error(name("zoom") + " must be a positive distance scale (1 frames the scene), not " +
                std::to_string(o.zoom));
  for (const auto& [key, value] :
       {std::pair{"azimuth", o.azimuth}, std::pair{"elevation", o.elevation}})
    if (!std::isfinite(value)) throw Error(name(key) + " must be a finite angle in degrees");
  const CollisionFlags& c = o.picture.grasps.collide;
  if (!(c.voxel > 0 && std::isfinite(c.voxel)))
    throw Error(name("voxel") + " must be > 0 (m), not " + std::to_string(c.voxel));
  for (const auto& [key, value] :
       {std::pair{"approach", c.approach}, std::pair{"threshold", c.threshold},
        std::pair{"empty_threshold", c.emptyThreshold}})
    if (!(value >= 0 && std::isfinite(value)))
      throw Error(name(key) + " must be >= 0, not " + std::to_string(value));
  if (o.picture.batch < 0) throw Error(name("batch") + " must be >= 0");
  if (!(o.landscape.radius > 0 && std::isfinite(o.landscape.radius)))
    throw Error(name("landscape_radius") + " must be > 0 (m)");
}

// Every file the render reads, so that -o and --save-view can never replace one of them.
std::vector<std::string> renderInputs(const RenderRequest& o, const SceneSession& session) {
  std::vector<std::string> in = session.input().files;
  const PictureFlags& p = o.picture;
  for (const std::string& f : {o.view, p.bundle, p.annotations, p.model, p.grasps.path,
                               p.grasps.verdicts, p.grasps.gripperPath, o.input.label})
    if (!f.empty() && f != "sensor" && f != "orbit" && f != "fit" && f != "default")
      in.push_back(f);
  for (const std::string& field : o.input.fields) {
    const auto eq = field.find('=');
    if (eq != std::string::npos) in.push_back(field.substr(eq + 1));
  }
  return in;
}

}  // namespace

RenderResult renderRequest(const RenderRequest& o, const RenderMemory& memory) {
  checkRenderFlags(o);
  const auto platform = render::headlessPlatformFromName(o.glPlatform);
  if (!platform)
    throw Error(spelt(o.spelling, "gl_platform") + " must be auto, device or surfaceless");
  std::optional<ViewState> state;
  const bool fit = o.view == "fit";
  if (memory.view)
    state = memory.view;
  else if (!o.view.empty() && o.view != "sensor" && o.view != "orbit" && !fit)
    state = io::readViewState(o.view);
  PictureSettings settings = o.picture.settings(state);
  settings.landscapeRadius = o.landscape.radius;
  SessionOptions so = o.picture.session(o.input, o.given, state, settings);
  if (state && !memory.view) so.otherInputs.push_back(o.view);
  so.preloadedBundle = memory.bundle;
  so.preloadedInput = memory.input;
  so.preloadedGrasps = memory.grasps;
  std::optional<SceneSession> session;
  {
    StageTimer t("load input");
    session.emplace(so);
  }
  {
    std::vector<std::string> inputs = renderInputs(o, *session);
    if (!o.output.empty()) checkOutputPath(o.output, inputs, ".png");
    if (!o.saveView.empty()) {
      inputs.push_back(o.output);
      checkOutputPath(o.saveView, inputs, ".json");
    }
  }
  bool sensor = false;
  ViewSpec view = chooseView(o, *session, state, sensor);
  const GripperSpec gripper = o.picture.grasps.gripper();
  if (o.landscape
          .enabled()) {  // --landscape INDEX|x,y,z picks the point; the settings carry it as x,y,z
    settings.landscapeAt = landscapePoint(o.landscape, session->input());
  }
  PictureComposer composer(*session, gripper);
  {
    StageTimer t("compose picture");
    composer.update(settings, view, sensor);
  }
  Picture& picture = composer.picture();
  // Asked for by --landscape: refuse. From a view saved in the window: draw what it drew.
  if (!picture.noGroundTruth.empty() && o.landscape.enabled())
    throw Error(o.input.input, "--landscape " + o.landscape.at + ": " + picture.noGroundTruth +
                                   " (pick a point on an object)");
  if (picture.grasps) Log::info("grasps: " + describeSelection(picture.selection));
  if (picture.landscape && !o.landscape.json.empty())
    io::writeFileAtomic(o.landscape.json, io::viewLandscapeJson(picture.landscape->landscape));

  std::optional<StageTimer> t;
  t.emplace("GL context + shaders");
  PictureRenderer renderer(*platform);
  t.emplace("upload");
  renderer.setCloud(session->cloud());
  t.emplace("draw + read-back");
  ImageRgba8 image;
  if (fit) {  // the report's framing: objects and grippers whole, legends in a column
    FramedPicture framed = renderFramedPicture(renderer, *session, composer, settings, view);
    image = std::move(framed.image);
    view = framed.view;
  } else {
    image = renderPicture(renderer, picture, view, gripper);
  }
  if (!o.output.empty()) {
    t.emplace("PNG encode + write");
    io::writePng(o.output, image);
  }
  t.reset();
  if (!o.saveView.empty()) {
    ViewState saved{view, DisplayState::savedFrom(settings), std::nullopt};
    if (session->isDataset())
      saved.frame = FrameRef{so.input.scene, so.input.frame, so.input.camera};
    io::writeViewState(o.saveView, saved);
  }
  if (picture.landscape && (!o.output.empty() || !o.landscape.closeup.empty())) {
    LandscapeOverlay& l = *picture.landscape;
    const ViewSpec close = closeupView(l, view, session->cloud().frame);
    l.style.pointSize = discSize(l, close);
    std::string path = o.landscape.closeup;
    if (path.empty()) {
      const std::filesystem::path out(o.output);
      path = (out.parent_path() / (out.stem().string() + "_closeup" + out.extension().string()))
                 .string();
    }
    io::writePng(path, renderer.render(nullptr, picture.style, close, nullptr, &l.style));
    Log::info("wrote " + path + " (the landscape sphere alone)");
  }
  if (!o.output.empty()) {
    const std::string colour =
        picture.style.points.source == ColorSource::Rgb ? "rgb" : picture.style.points.field;
    Log::info("wrote " + o.output + " (" + std::to_string(view.width) + "x" +
              std::to_string(view.height) + ", " + std::to_string(session->cloud().size()) +
              " points, colour " + colour + ")");
  }
  return {std::move(image), view};
}

}  // namespace graspscope::app
