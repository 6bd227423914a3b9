// graspscope: app/cli/explain_verb.cpp — `graspscope explain DATASET --dump DUMP --scene S
// --frame F --row R`: why one grasp scored what it did, as text, JSON and a 3D picture.
#include <cstdio>
#include <memory>

#include "app/cli/cli_support.h"
#include "app/cli/verbs.h"
#include "app/session/explain_picture.h"
#include "app/session/explain_request.h"
#include "app/session/request_parsing.h"
#include "engine/core/error.h"
#include "io/dataset/eval_dataset.h"
#include "io/formats/atomic_file.h"
#include "io/formats/png_io.h"
#include "viewer/picture_renderer.h"

namespace graspscope::app {
namespace {

struct ExplainFlags {
  ExplainRequest request;
  std::string json, picture;
  int width = 960, height = 720;
};

void runExplain(const ExplainFlags& o) {
  const ExplainRequest& q = o.request;
  // Outputs are checked before the work: neither may be an input.
  const std::vector<std::string> inputs = {q.dataset, q.dump};
  if (!o.json.empty() && o.json != "-") checkOutputPath(o.json, inputs, ".json");
  if (!o.picture.empty()) checkOutputPath(o.picture, inputs, ".png");
  if (!o.picture.empty() && !o.json.empty() && o.json != "-" && sameFile(o.json, o.picture))
    throw Error(o.json, "is named by both --json and -o");
  if (o.width < 64 || o.width > 4096 || o.height < 64 || o.height > 4096)
    throw Error("--width and --height must be between 64 and 4096");
  const ExplainedGrasp x = explainDumpGrasp(q);
  if (o.json == "-") {
    std::fputs(explanationJson(x).c_str(), stdout);
  } else {
    std::fputs(explanationText(x).c_str(), stdout);
    if (!o.json.empty()) {
      io::writeFileAtomic(o.json, explanationJson(x));
      std::printf("wrote %s\n", o.json.c_str());
    }
  }
  if (!o.picture.empty()) {
    PictureRenderer renderer;
    io::writePng(o.picture, renderExplanation(renderer, x, o.width, o.height));
    if (o.json != "-") std::printf("wrote %s\n", o.picture.c_str());
  }
}

}  // namespace

void addExplainVerb(CLI::App& root) {
  auto o = std::make_shared<ExplainFlags>();
  CLI::App* verb = root.add_subcommand(
      "explain",
      "Why one grasp of a dump scored what it did: the evaluator's verdict with what stands "
      "behind it (the grasp that suppressed it, its object, the points that hit each gripper "
      "part, the contacts, normals and friction cones, the smallest closing mu, the AP it "
      "earned or lost), as text, JSON and a 3D picture");
  verb->add_option("DATASET", o->request.dataset, "Dataset root in the GraspNet layout")
      ->required();
  verb->add_option("--dump", o->request.dump,
                   "Dump folder (scene_XXXX/<camera>/NNNN.npy) or one dump .npy file")
      ->required();
  verb->add_option("--camera", o->request.camera, "kinect or realsense")->capture_default_str();
  verb->add_option("--scene", o->request.scene, "Scene id")->required();
  verb->add_option("--frame", o->request.frame, "Frame (annotation id) of the scene")->required();
  verb->add_option("--row", o->request.row, "The grasp's row in the frame's dump file (0-based)")
      ->required();
  verb->add_option("--top", o->request.top, "Grasps ranked per frame, K of AP@K")
      ->capture_default_str();
  verb->add_option("--max-width", o->request.maxWidth, "Widths are clipped to [0, this] (m)")
      ->capture_default_str();
  verb->add_option("--json", o->json,
                   "Write the explanation as JSON to this file, or '-' for stdout (instead of "
                   "the text)");
  verb->add_option("-o,--output", o->picture, "Draw it in 3D into this PNG");
  verb->add_option("--width", o->width, "Picture width (pixels)")->capture_default_str();
  verb->add_option("--height", o->height, "Picture height (pixels)")->capture_default_str();
  verb->callback([o] { runExplain(*o); });
}

}  // namespace graspscope::app
