// graspscope: app/render_verb.cpp — `graspscope render`: one headless PNG of an input.
#include <memory>

#include "app/render_request.h"
#include "app/verbs.h"

namespace graspscope::app {

void addRenderOptions(CLI::App& verb, RenderOptions& o) {
  o.input.add(verb);
  verb.add_option(
      "--view", o.view,
      "sensor (the frame's own camera: pixel-aligned with color.png), orbit, fit (the sensor "
      "camera zoomed onto the objects and the drawn grasps, legends in a column at the right, "
      "as report pictures), or a view JSON saved by --save-view or the window (its display, "
      "grasp and selection settings apply too, unless a flag overrides them)");
  verb.add_option("--width", o.width, "Image width (default: the frame's, or 1280)");
  verb.add_option("--height", o.height, "Image height (default: the frame's, or 720)");
  verb.add_option("--azimuth", o.azimuth, "Orbit view: degrees around the up axis from the front");
  verb.add_option("--elevation", o.elevation, "Orbit view: degrees above the horizon");
  verb.add_option("--zoom", o.zoom, "Orbit view: distance scale (1 frames the scene)");
  verb.add_option("--save-view", o.saveView,
                  "Also write the view used (camera and display) as JSON for --view");
  verb.add_option("--gl-platform", o.glPlatform,
                  "EGL platform: auto (GPU device, else surfaceless), device, surfaceless");
  o.picture.add(verb);
  o.landscape.add(verb);
}

void addRenderVerb(CLI::App& root) {
  auto o = std::make_shared<RenderOptions>();
  CLI::App* verb =
      root.add_subcommand("render", "Render an input to a PNG without a display (EGL)");
  verb->add_option("-o,--output", o->output, "Output PNG")->required();
  addRenderOptions(*verb, *o);
  verb->callback([o, verb] { renderRequest(*o, *verb); });
}

}  // namespace graspscope::app
