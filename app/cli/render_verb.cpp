// graspscope: app/cli/render_verb.cpp — `graspscope render`: one headless PNG of an input, or (with
// --all-frames) one per frame of a dataset, each drawn by renderRequest.
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <memory>

#include "app/cli/cli_support.h"
#include "app/cli/render_flags.h"
#include "app/cli/verbs.h"
#include "app/session/eval_flags.h"
#include "engine/core/error.h"
#include "engine/core/progress.h"

namespace graspscope::app {
namespace {

/// The verb's own flags, on top of RenderRequest (the Python module draws one picture a call).
struct RenderBatch : FrameBatchFlags {  ///< --all-frames: the frames to draw
  bool allFrames = false;
};

/// --all-frames: one picture per selected dataset frame, DIR/scene_XXXX_<camera>_NNNN.png, each
/// drawn exactly as `render ROOT --scene S --frame F` draws it.
void runRenderBatch(const RenderRequest& o, const RenderBatch& b, const CLI::App& verb) {
  if (!o.saveView.empty() || !o.landscape.json.empty() || !o.landscape.closeup.empty())
    throw Error(
        "--all-frames draws one picture per frame: --save-view, --landscape-json and "
        "--closeup name a single file");
  const std::vector<std::pair<int, int>> items =
      datasetFrames(o.input.input, o.input.camera, b.scenes, b.frames, b.shard);
  std::error_code ec;
  if (std::filesystem::exists(o.output, ec) && !std::filesystem::is_directory(o.output, ec))
    throw Error(o.output, "is a file; with --all-frames, -o names the folder of pictures");
  std::filesystem::create_directories(o.output);
  Progress progress("render " + o.input.camera, items.size());
  for (const auto& [scene, frame] : items) {
    char name[96];
    std::snprintf(name, sizeof name, "scene_%04d_%s_%04d.png", scene, o.input.camera.c_str(),
                  frame);
    RenderRequest one = o;
    one.input.scene = scene;
    one.input.frame = frame;
    one.output = (std::filesystem::path(o.output) / name).string();
    if (!(b.resume && std::filesystem::exists(one.output))) renderRequest(one);
    progress.advance();
  }
}

}  // namespace

GivenFlags givenFlags(const CLI::App& verb) {
  GivenFlags given;
  for (const CLI::Option* opt : verb.get_options()) {
    if (opt->count() == 0) continue;
    for (std::string n : opt->get_lnames()) {
      std::replace(n.begin(), n.end(), '-', '_');
      given.insert(n);
    }
  }
  return given;
}

void addRenderOptions(CLI::App& verb, RenderRequest& o) {
  o.input.add(verb);
  verb.add_option(
      "--view", o.view,
      "sensor (the frame's own camera: pixel-aligned with color.png), orbit, fit (the sensor "
      "camera zoomed onto the objects and the drawn grasps, legends in a column at the right, "
      "as report pictures), or a view JSON saved by --save-view or the window (its display, "
      "grasp and selection settings apply too, unless a flag overrides them)");
  verb.add_option("--width", o.width, "Image width (default: the frame's, or 1280)");
  verb.add_option("--height", o.height, "Image height (default: the frame's, or 720)");
  verb.add_option("--azimuth", o.azimuth, "Orbit view: degrees around the up axis from the front")
      ->check(finiteNumber());
  verb.add_option("--elevation", o.elevation, "Orbit view: degrees above the horizon")
      ->check(finiteNumber());
  verb.add_option("--zoom", o.zoom, "Orbit view: distance scale (1 frames the scene)");
  verb.add_option("--save-view", o.saveView,
                  "Also write the view used (camera and display) as JSON for --view");
  verb.add_option("--gl-platform", o.glPlatform,
                  "EGL platform: auto (GPU device, else surfaceless), device, surfaceless");
  o.picture.add(verb);
  o.landscape.add(verb);
}

void addRenderVerb(CLI::App& root) {
  auto o = std::make_shared<RenderRequest>();
  auto b = std::make_shared<RenderBatch>();
  CLI::App* verb =
      root.add_subcommand("render", "Render an input to a PNG without a display (EGL)");
  verb->add_option("-o,--output", o->output, "Output PNG (with --all-frames: a folder)")
      ->required();
  addRenderOptions(*verb, *o);
  verb->add_flag("--all-frames", b->allFrames,
                 "INPUT is a dataset root: draw every frame of --camera that --scenes and "
                 "--frames select, -o DIR gets DIR/scene_XXXX_<camera>_NNNN.png");
  addFrameBatchFlags(*verb, *b, "--all-frames", "pictures");
  verb->callback([o, b, verb] {
    o->given = givenFlags(*verb);
    if (b->allFrames) {
      runRenderBatch(*o, *b, *verb);
      return;
    }
    if (b->any() || b->resume)
      throw Error(
          "--shard, --scenes, --frames and --resume select dataset frames: they need "
          "--all-frames");
    renderRequest(*o);
  });
}

}  // namespace graspscope::app
