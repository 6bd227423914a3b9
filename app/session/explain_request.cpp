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
  if (q.scene < 0) throw Error("--scene is needed: the scene of the grasp to explain");
  if (q.frame < 0) throw Error("--frame is needed: the frame of the grasp to explain");
  if (q.row < 0) throw Error("--row is needed: the grasp's row in the frame's dump file");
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

ExplainedGrasp explainDumpGrasp(const ExplainRequest& q) {
  const io::GraspNetLayout layout(q.dataset);
  ExplainedGrasp out;
  out.dumpFile = checkedDumpFile(q, layout);
  const GraspGroup grasps = io::readDump(out.dumpFile);
  out.rows = grasps.size();
  if (static_cast<std::size_t>(q.row) >= grasps.size())
    throw Error(out.dumpFile,
                "--row " + std::to_string(q.row) + " is out of range: the frame has " +
                    std::to_string(grasps.size()) + " grasps" +
                    (grasps.empty() ? "" : " (rows 0–" + std::to_string(grasps.size() - 1) + ")"));
  EvalOptions options;
  options.topK = q.top;
  options.maxWidth = q.maxWidth;

  const Clock::time_point t0 = Clock::now();
  const io::EvalSceneModels models(layout, q.scene, q.camera, options);
  const EvalFrame frame = models.frame(q.frame);
  out.loadSeconds = secondsSince(t0);

  const Clock::time_point t1 = Clock::now();
  const FrameEvaluation e = evaluateFrame(grasps, frame, options);
  out.explanation = explainGrasp(grasps, frame, e, static_cast<std::size_t>(q.row), options);
  out.evaluateSeconds = secondsSince(t1);
  out.frameAp = e.ap;

  for (const EvalModel* m : frame.objects) {
    out.modelIds.push_back(m->modelId);
    out.objectNames.push_back(io::labelName(q.dataset, m->modelId + 1));
  }
  // What a picture draws: the evaluator's points around the grasp's object (or around the
  // grasp when NMS removed it before it had one), and the object's mesh.
  const EvalSceneCloud scene = poseEvalScene(frame);
  const int object = out.explanation.verdict.object;
  if (object >= 0) {
    for (std::size_t k : cropAroundObject(scene, static_cast<std::size_t>(object), 0.05)) {
      out.scenePoints.push_back(scene.points[k]);
      out.sceneSource.push_back(scene.source[k]);
    }
    const std::string obj = layout.modelObjPath(out.modelIds[static_cast<std::size_t>(object)]);
    if (fs::exists(obj)) {
      out.objectMesh = io::readObj(obj);
      const Eigen::Matrix4d& pose = frame.poses[static_cast<std::size_t>(object)];
      out.objectMesh.transform(pose.block<3, 3>(0, 0).cast<float>(),
                               pose.block<3, 1>(0, 3).cast<float>());
    }
  } else {
    const Eigen::Vector3d c = out.explanation.evaluated.translation;
    for (std::size_t k = 0; k < scene.points.size(); ++k)
      if ((scene.points[k] - c).cwiseAbs().maxCoeff() < 0.12) {
        out.scenePoints.push_back(scene.points[k]);
        out.sceneSource.push_back(scene.source[k]);
      }
  }
  return out;
}

}  // namespace graspscope::app
