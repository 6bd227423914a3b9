// graspscope: app/cli/info_verb.cpp — `graspscope info`: what an input holds.
#include <cstdio>
#include <memory>

#include "app/cli/cli_support.h"
#include "app/cli/verbs.h"
#include "io/dataset/input.h"

namespace graspscope::app {
namespace {

void runInfo(const InputFlags& flags) {
  const io::LoadedInput in = io::loadInput(flags.input, flags.options());
  const PointCloud& c = in.cloud;
  const Aabb b = c.bounds();
  std::printf("input: %s\n", in.source.c_str());
  if (in.frame) {
    const auto& f = *in.frame;
    std::printf("frame: %dx%d, factor_depth %g, fx %.3f fy %.3f cx %.3f cy %.3f\n", f.width,
                f.height, f.factorDepth, f.intrinsics.fx, f.intrinsics.fy, f.intrinsics.cx,
                f.intrinsics.cy);
    std::printf("objects: %zu (cls_indexes:", f.clsIndexes.size());
    for (int id : f.clsIndexes)
      std::printf(" %d", id);
    std::printf(")\nworkspace mask: %s, label image: %s\n", f.mask.empty() ? "no" : "yes",
                f.label.empty() ? "no" : "yes");
  }
  std::printf("points: %zu%s\n", c.size(), c.hasColors() ? " (with colours)" : "");
  std::printf("bounds: [%.4f, %.4f, %.4f] .. [%.4f, %.4f, %.4f]\n", b.min.x(), b.min.y(), b.min.z(),
              b.max.x(), b.max.y(), b.max.z());
  for (const auto& f : c.fields()) {
    const ValueRange r = finiteRange(f.values);
    std::printf("field %s%s: %g .. %g\n", f.name.c_str(), f.categorical ? " (categorical)" : "",
                r.min, r.max);
  }
}

}  // namespace

void addInfoVerb(CLI::App& root) {
  auto flags = std::make_shared<InputFlags>();
  CLI::App* verb = root.add_subcommand(
      "info", "Print what an input holds (points, bounds, fields, frame metadata)");
  flags->add(*verb);
  verb->callback([flags] { runInfo(*flags); });
}

}  // namespace graspscope::app
