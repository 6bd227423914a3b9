// graspscope: app/cli/view_verb.cpp — `graspscope view`: the interactive window.
#include <algorithm>
#include <cstdio>
#include <memory>

#include "app/cli/cli_support.h"
#include "app/cli/render_flags.h"
#include "app/cli/verbs.h"
#include "app/controller/viewer_controller.h"
#include "app/session/picture_flags.h"
#include "engine/core/error.h"
#include "engine/core/log.h"
#include "io/formats/replay_script.h"
#include "viewer/render/glfw_context.h"
#include "viewer/window/viewer_window.h"

namespace graspscope::app {
namespace {

struct ViewOptions {
  InputFlags input;
  PictureFlags picture;
  std::string view, replay;
  int width = 1280, height = 720;
  bool zUp = false, hidden = false, stats = false;
};

double percentile(std::vector<double> v, double p) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  return v[std::min(v.size() - 1,
                    static_cast<std::size_t>(p * static_cast<double>(v.size() - 1) + 0.5))];
}

void runView(const ViewOptions& o, const CLI::App& verb) {
  // Fail before loading anything big when the window cannot open.
  if (!render::haveDisplay())
    throw Error(
        "no display (DISPLAY and WAYLAND_DISPLAY are unset): `graspscope view` needs one. Render "
        "the same "
        "picture headless with `graspscope render INPUT -o OUT.png` (EGL, no X; --view FILE.json "
        "replays a "
        "view saved from the window), or run the window under xvfb-run");
  ViewerOptions vo = viewerOptionsFor(o.input, o.picture, o.view, givenFlags(verb), o.zUp);
  if (!o.replay.empty()) vo.session.otherInputs.push_back(o.replay);
  vo.width = o.width;
  vo.height = o.height;
  if (vo.view && !verb.count("--width") && !verb.count("--height")) {
    vo.width = vo.view->camera.width;  // the saved picture, pixel for pixel
    vo.height = vo.view->camera.height;
  }
  if (vo.width < 64 || vo.height < 64 || vo.width > 8192 || vo.height > 8192)
    throw Error("--width and --height must be between 64 and 8192");
  if (!o.replay.empty()) vo.replay = io::readReplayScript(o.replay);
  ViewerController controller(vo);
  WindowOptions wo;
  wo.width = vo.width;
  wo.height = vo.height;
  wo.title = "graspscope: " + o.input.input;
  wo.visible = !o.hidden;
  wo.continuous = !o.replay.empty() || o.stats;
  const WindowStats stats = runViewerWindow(controller, wo);
  if (!controller.flushAnnotationsOrRescue())
    throw Error("the annotations of this session could not be saved anywhere (see above)");
  if (o.stats && !stats.frameMs.empty()) {
    // The first frames pay for shader compilation and uploads: report them apart.
    const std::vector<double> steady(
        stats.frameMs.begin() + std::min<std::size_t>(stats.frameMs.size() - 1, 3),
        stats.frameMs.end());
    std::printf(
        "frames %zu, points %zu, first frame %.1f ms, median %.2f ms (%.0f fps), p90 %.2f ms "
        "[%s]\n",
        stats.frameMs.size(), controller.session().cloud().size(), stats.frameMs.front(),
        percentile(steady, 0.5), 1000.0 / std::max(1e-6, percentile(steady, 0.5)),
        percentile(steady, 0.9), stats.glRenderer.c_str());
  }
}

}  // namespace

void addViewVerb(CLI::App& root) {
  auto o = std::make_shared<ViewOptions>();
  CLI::App* verb = root.add_subcommand("view",
                                       "Open the interactive window (GLFW + ImGui): inspect "
                                       "graspness, grasps and view landscapes, annotate");
  o->input.add(*verb);
  o->picture.add(*verb);
  verb->add_option("--view", o->view,
                   "Start from a view JSON (camera, display, grasp filters, selection, frame) "
                   "saved by the window "
                   "or by render --save-view");
  verb->add_option("--width", o->width, "Window width in pixels")->capture_default_str();
  verb->add_option("--height", o->height, "Window height in pixels")->capture_default_str();
  verb->add_flag("--z-up", o->zUp,
                 "Turntable about +z (world-frame clouds) instead of the table's normal");
  verb->add_option(
      "--replay", o->replay,
      "Play a replay JSON of mouse, key and panel actions (see io/formats/replay_script.h), "
      "e.g. for tests");
  verb->add_flag("--hidden", o->hidden, "Do not show the window (replays and benchmarks)");
  verb->add_flag("--stats", o->stats,
                 "Redraw continuously and print frame-time statistics on exit");
  verb->footer(
      "Mouse: left drag rotates, right/middle or shift+left drag pans, wheel zooms to the cursor, "
      "double click "
      "orbits a point, click inspects a point or grasp.\nKeys: R reset, S sensor view, N/P "
      "next/previous frame, "
      "H hide panels, B brush, 1/2/3/0 brush label, G/X grasp good/bad, Ctrl+Z/Ctrl+Y undo/redo, "
      "Esc clear "
      "selection, Ctrl+Q quit.");
  verb->callback([o, verb] { runView(*o, *verb); });
}

}  // namespace graspscope::app
