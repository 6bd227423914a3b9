// graspscope: app/render_verb.cpp — `graspscope render`: one headless PNG of an input.
#include <cmath>
#include <filesystem>
#include <memory>
#include <optional>

#include "app/cli_support.h"
#include "app/grasp_flags.h"
#include "app/landscape_picture.h"
#include "app/verbs.h"
#include "engine/core/error.h"
#include "engine/core/log.h"
#include "engine/core/stage_timer.h"
#include "io/grasp_files.h"
#include "io/graspnet_layout.h"
#include "io/input.h"
#include "io/png_io.h"
#include "io/view_spec_json.h"
#include "viewer/headless_renderer.h"

namespace graspscope::app {
namespace {

struct RenderOptions {
  InputFlags input;
  GraspFlags grasps;
  LandscapeFlags landscape;
  std::string color = "auto", colormap = "viridis", range, view, background, saveView, output;
  std::string glPlatform = "auto";
  float pointSize = 0.f;  // 0 = automatic
  int width = 0, height = 0;
  double azimuth = 25, elevation = 35, zoom = 1;
  bool noLegend = false;
};

PictureStyle pictureStyle(const RenderOptions& o, const io::LoadedInput& in) {
  PictureStyle picture;
  PointStyle& s = picture.points;
  std::string color = o.color;
  if (color == "auto") color = in.cloud.hasColors() ? "rgb" : "height";
  if (color == "rgb") {
    s.source = ColorSource::Rgb;
  } else {
    s.source = ColorSource::Field;
    s.field = color;
  }
  s.colormap = parseColormap(o.colormap);
  if (!o.range.empty()) s.range = parseRange(o.range, "--range");
  picture.legend = !o.noLegend;
  if (!o.background.empty()) picture.background = parseColor(o.background, "--background");
  return picture;
}

// What an orbit view frames: the objects when a label field says where they are (with 5 cm
// around them), otherwise the whole cloud.
OrientedBox sceneBox(const PointCloud& cloud) {
  const ScalarField* label = cloud.field("label");
  if (label) {
    std::vector<bool> keep(cloud.size());
    std::size_t n = 0;
    for (std::size_t i = 0; i < cloud.size(); ++i)
      n += (keep[i] = label->values[i] > 0) ? 1 : 0;
    if (n > 100) {
      OrientedBox box = cloud.select(keep).frameAlignedBounds(0.002f, 0.998f);
      box.halfExtent += Eigen::Vector3f::Constant(0.05f);
      return box;
    }
  }
  return cloud.frameAlignedBounds();
}

ViewSpec chooseView(const RenderOptions& o, const io::LoadedInput& in, bool& sensor) {
  const std::string kind = o.view.empty() ? (in.frame ? "sensor" : "orbit") : o.view;
  ViewSpec view;
  sensor = false;
  if (kind == "sensor") {
    if (!in.frame) {
      throw Error(in.source,
                  "--view sensor needs an RGB-D frame (this input has no camera); "
                  "use --view orbit or a view JSON");
    }
    view = sensorView(in.frame->intrinsics);
    sensor = true;
  } else if (kind == "orbit") {
    view = orbitView(sceneBox(in.cloud), in.cloud.frame, {o.azimuth, o.elevation, o.zoom},
                     o.width ? o.width : 1280, o.height ? o.height : 720);
  } else {
    view = io::readViewSpec(kind);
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

void runRender(const RenderOptions& o) {
  const auto platform = render::headlessPlatformFromName(o.glPlatform);
  if (!platform) throw Error("--gl-platform must be auto, device or surfaceless");
  io::InputOptions inputOptions = o.input.options();
  inputOptions.groundTruthGraspness =
      o.color == "graspness" && io::GraspNetLayout::looksLikeDataset(o.input.input);
  io::LoadedInput in = [&] {
    StageTimer t("load input");
    return io::loadInput(o.input.input, inputOptions);
  }();
  if (o.color == "graspness" && !in.cloud.field("graspness"))
    throw Error(in.source,
                "--color graspness needs a dataset root in the GraspNet layout (ground truth from "
                "its labels) "
                "or --field graspness=FILE.npy");
  std::optional<LandscapeOverlay> landscape;
  if (o.landscape.enabled()) landscape = buildLandscape(o.landscape, in, o.input);
  PictureStyle picture = pictureStyle(o, in);
  bool sensor = false;
  const ViewSpec view = chooseView(o, in, sensor);
  if (o.pointSize > 0) {
    picture.points.pointSize = o.pointSize;
  } else {
    // One pixel per depth pixel fills a sensor view exactly; scale it with the picture.
    const double scale = sensor ? double(view.width) / in.frame->width : 1.0;
    picture.points.pointSize = sensor ? static_cast<float>(std::max(1.0, std::ceil(scale - 1e-9)))
                                      : autoPointSize(in.cloud.size(), view.width, view.height);
  }
  const ResolvedPointStyle resolved = resolvePointStyle(in.cloud, picture, in.source);

  // Grasps: read, select (NMS → collision → top-K), style.
  GraspGroup shown;
  std::vector<bool> flagged;
  std::optional<ResolvedGraspStyle> graspStyle;
  const GripperSpec gripper = o.grasps.gripper();
  if (o.grasps.enabled()) {
    StageTimer tg("grasps");
    const GraspGroup all = io::readGraspGroup(o.grasps.path);
    const GraspSelection sel = selectGrasps(all, o.grasps.selection(in.cloud, gripper));
    shown = subset(all, sel.indices);
    flagged = sel.flagged;
    graspStyle = resolveGraspStyle(shown, flagged, o.grasps.style());
    Log::info("grasps: " + std::to_string(sel.input) + " read, " + std::to_string(sel.afterNms) +
              " after NMS, " + std::to_string(sel.afterCollision) +
              " after the collision filter, " + std::to_string(shown.size()) + " drawn");
  }

  std::optional<StageTimer> t;
  t.emplace("GL context + shaders");
  HeadlessRenderer renderer(*platform);
  t.emplace("upload");
  renderer.setCloud(in.cloud);
  if (graspStyle) renderer.setGrasps(shown, flagged, gripper.drawing);
  if (landscape) {
    renderer.setOverlay(landscape->discs, landscape->arrow);
    landscape->style.pointSize = discSize(*landscape, view);
  }
  t.emplace("draw + read-back");
  const ImageRgba8 image =
      renderer.render(resolved, picture, view, graspStyle ? &*graspStyle : nullptr,
                      landscape ? &landscape->style : nullptr);
  t.emplace("PNG encode + write");
  io::writePng(o.output, image);
  t.reset();
  if (!o.saveView.empty()) io::writeViewSpec(o.saveView, view);
  if (landscape) {
    const ViewSpec close = closeupView(*landscape, view, in.cloud.frame);
    landscape->style.pointSize = discSize(*landscape, close);
    std::string path = o.landscape.closeup;
    if (path.empty()) {
      const std::filesystem::path out(o.output);
      path = (out.parent_path() / (out.stem().string() + "_closeup" + out.extension().string()))
                 .string();
    }
    io::writePng(path, renderer.render(nullptr, picture, close, nullptr, &landscape->style));
    Log::info("wrote " + path + " (the landscape sphere alone)");
  }
  const std::string colour =
      picture.points.source == ColorSource::Rgb ? "rgb" : picture.points.field;
  Log::info("wrote " + o.output + " (" + std::to_string(view.width) + "x" +
            std::to_string(view.height) + ", " + std::to_string(in.cloud.size()) +
            " points, colour " + colour + ")");
}

}  // namespace

void addRenderVerb(CLI::App& root) {
  auto o = std::make_shared<RenderOptions>();
  CLI::App* verb =
      root.add_subcommand("render", "Render an input to a PNG without a display (EGL)");
  o->input.add(*verb);
  verb->add_option("-o,--output", o->output, "Output PNG")->required();
  verb->add_option(
      "--color", o->color,
      "rgb, depth, height, label or any field of the input (auto: rgb when the input has "
      "colours, else height)");
  verb->add_option("--colormap", o->colormap, "viridis, turbo, graspnet (s,0,1-s), coolwarm, gray");
  verb->add_option("--range", o->range,
                   "Fixed colormap range MIN:MAX (default: the field's min:max)");
  verb->add_option(
      "--view", o->view,
      "sensor (the frame's own camera: pixel-aligned with color.png), orbit, or a view "
      "JSON file (default: sensor for frames, orbit for clouds)");
  verb->add_option("--point-size", o->pointSize,
                   "Point sprite diameter in pixels (default: 1 per depth pixel in sensor view, "
                   "else from the point density)");
  verb->add_option("--width", o->width, "Image width (default: the frame's, or 1280)");
  verb->add_option("--height", o->height, "Image height (default: the frame's, or 720)");
  verb->add_option("--azimuth", o->azimuth,
                   "Orbit view: degrees around the up axis from the front");
  verb->add_option("--elevation", o->elevation, "Orbit view: degrees above the horizon");
  verb->add_option("--zoom", o->zoom, "Orbit view: distance scale (1 frames the scene)");
  verb->add_option("--background", o->background,
                   "Background colour R,G,B, white, black or #rrggbb");
  verb->add_flag("--no-legend", o->noLegend, "Do not draw the colour legend");
  verb->add_option("--save-view", o->saveView,
                   "Also write the view used as JSON (reusable with --view)");
  verb->add_option("--gl-platform", o->glPlatform,
                   "EGL platform: auto (GPU device, else surfaceless), device, surfaceless");
  o->grasps.add(*verb);
  o->landscape.add(*verb);
  verb->callback([o] { runRender(*o); });
}

}  // namespace graspscope::app
