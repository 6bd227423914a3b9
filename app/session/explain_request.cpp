// graspscope: app/session/explain_request.cpp — loading and evaluating the frame of one grasp.
#include "app/session/explain_request.h"

#include <chrono>
#include <filesystem>

#include "app/session/request_parsing.h"
#include "engine/core/error.h"
#include "io/dataset/eval_dataset.h"
#include "io/dataset/graspnet_layout.h"
#include "io/dataset/model_names.h"
#include "io/formats/mesh_files.h"

namespace graspscope::app {
namespace {
namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

double secondsSince(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

// Checks what can be checked before anything is loaded.
std::string checkedDumpFile(const ExplainRequest& q, const io::GraspNetLayout& layout) {
  requireCamera(q.camera);
  if (!io::GraspNetLayout::looksLikeDataset(q.dataset))
    throw Error(q.dataset, "is not a dataset root in the GraspNet layout (scenes/, models/)");
  // The defaults (−1) mean "not given"; CLI11 requires the flags, Python its keywords.
  if (q.scene < 0)
    throw Error("--scene must be a scene id (0 or more), not " + std::to_string(q.scene));
  if (q.frame < 0)
    throw Error("--frame must be a frame id (0 or more), not " + std::to_string(q.frame));
  if (q.row < 0)
    throw Error("--row must be a row of the frame's dump file (0 or more), not " +
                std::to_string(q.row));
  if (!fs::is_directory(layout.sceneDir(q.scene)))
    throw Error(layout.sceneDir(q.scene), "is missing: --scene " + std::to_string(q.scene) +
                                              " is not a scene of this dataset");
  const int frames = layout.frameCount(q.scene, q.camera);
  if (q.frame >= frames)
    throw Error("--frame " + std::to_string(q.frame) + " is out of range: scene " +
                std::to_string(q.scene) + " has " + std::to_string(frames) + " " + q.camera +
                " frames (0–" + std::to_string(frames - 1) + ")");
  if (q.top < 1 || q.top > 1000) throw Error("--top must be between 1 and 1000");
  if (!(q.maxWidth > 0)) throw Error("--max-width must be positive");
  std::error_code ec;
  if (fs::is_regular_file(q.dump, ec)) return q.dump;  // one dump file, named directly
  if (!fs::is_directory(q.dump, ec))
    throw Error(q.dump, "is neither a dump folder (scene_XXXX/<camera>/NNNN.npy) nor a .npy file");
  const std::string file = io::dumpPath(q.dump, q.scene, q.camera, q.frame);
  if (!fs::exists(file)) throw Error(file, "is missing: the dump has no file for this frame");
  return file;
}

}  // namespace

struct SceneExplainer::Models {
  io::GraspNetLayout layout;
  io::EvalSceneModels models;
  Models(const std::string& dataset, int scene, const std::string& camera, const EvalOptions& o)
      : layout(dataset), models(layout, scene, camera, o) {}
};

SceneExplainer::SceneExplainer(const std::string& dataset, const std::string& camera, int scene,
                               const EvalOptions& options)
    : dataset_(dataset),
      options_(options),
      models_(std::make_unique<Models>(dataset, scene, camera, options)) {}

SceneExplainer::~SceneExplainer() = default;

std::vector<ExplainedGrasp> SceneExplainer::explain(int frameId, const std::string& dumpFile,
                                                    const GraspGroup& grasps,
                                                    const std::vector<std::size_t>& rows) const {
  const EvalFrame frame = models_->models.frame(frameId);
  const Clock::time_point t1 = Clock::now();
  const FrameEvaluation e = evaluateFrame(grasps, frame, options_);
  const double evaluated = secondsSince(t1);
  const EvalSceneCloud scene = poseEvalScene(frame);
  std::vector<ExplainedGrasp> out;
  for (std::size_t row : rows) {
    ExplainedGrasp x;
    x.dumpFile = dumpFile;
    x.rows = grasps.size();
    const Clock::time_point t2 = Clock::now();
    x.explanation = explainGrasp(grasps, frame, e, row, options_);
    x.evaluateSeconds = evaluated + secondsSince(t2);
    x.frameAp = e.ap;
    for (const EvalModel* m : frame.objects) {
      x.modelIds.push_back(m->modelId);
      x.objectNames.push_back(io::labelName(dataset_, m->modelId + 1));
    }
    // What a picture draws: the evaluator's points around the grasp's object (or around the
    // grasp when NMS removed it before it had one), and the object's mesh.
    const int object = x.explanation.verdict.object;
    if (object >= 0) {
      for (std::size_t k :
           cropAroundObject(scene, static_cast<std::size_t>(object), options_.cropMargin)) {
        x.scenePoints.push_back(scene.points[k]);
        x.sceneSource.push_back(scene.source[k]);
      }
      const std::string obj =
          models_->layout.modelObjPath(x.modelIds[static_cast<std::size_t>(object)]);
      if (fs::exists(obj)) {
        x.objectMesh = io::readObj(obj);
        const Eigen::Matrix4d& pose = frame.poses[static_cast<std::size_t>(object)];
        x.objectMesh.transform(pose.block<3, 3>(0, 0).cast<float>(),
                               pose.block<3, 1>(0, 3).cast<float>());
      }
    } else {
      const Eigen::Vector3d c = x.explanation.evaluated.translation;
      for (std::size_t k = 0; k < scene.points.size(); ++k)
        if ((scene.points[k] - c).cwiseAbs().maxCoeff() < 0.12) {
          x.scenePoints.push_back(scene.points[k]);
          x.sceneSource.push_back(scene.source[k]);
        }
    }
    out.push_back(std::move(x));
  }
  return out;
}

ExplainedGrasp explainDumpGrasp(const ExplainRequest& q) {
  const io::GraspNetLayout layout(q.dataset);
  const std::string dumpFile = checkedDumpFile(q, layout);
  const GraspGroup grasps = io::readDump(dumpFile);
  if (static_cast<std::size_t>(q.row) >= grasps.size())
    throw Error(dumpFile,
                "--row " + std::to_string(q.row) + " is out of range: the frame has " +
                    std::to_string(grasps.size()) + " grasps" +
                    (grasps.empty() ? "" : " (rows 0–" + std::to_string(grasps.size() - 1) + ")"));
  EvalOptions options;
  options.topK = q.top;
  options.maxWidth = q.maxWidth;
  const Clock::time_point t0 = Clock::now();
  const SceneExplainer explainer(q.dataset, q.camera, q.scene, options);
  const double load = secondsSince(t0);
  ExplainedGrasp x = std::move(
      explainer.explain(q.frame, dumpFile, grasps, {static_cast<std::size_t>(q.row)}).front());
  x.loadSeconds = load;
  return x;
}

}  // namespace graspscope::app
