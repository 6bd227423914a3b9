// graspscope: app/session/explain_request.h — `graspscope explain`'s request for every caller:
// one grasp of a dump, evaluated on its frame as `eval` does, with everything behind its verdict.
#pragma once

#include <Eigen/Core>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "engine/eval/grasp_explanation.h"
#include "engine/geometry/mesh.h"

namespace graspscope::app {

/// Which grasp to explain, and the evaluation's constants.
struct ExplainRequest {
  std::string dataset;  ///< a GraspNet-layout root
  /// A dump folder (<dump>/scene_XXXX/<camera>/NNNN.npy) or one dump file (.npy).
  std::string dump;
  std::string camera = "kinect";
  int scene = -1, frame = -1;
  long row = -1;  ///< the grasp's row in the frame's dump file
  std::size_t top = 50;
  double maxWidth = 0.1;
};

/// The explanation with what callers print and draw around it.
struct ExplainedGrasp {
  GraspExplanation explanation;
  std::string dumpFile;
  std::size_t rows = 0;                  ///< grasps in the dump file
  std::vector<int> modelIds;             ///< per object index of the frame
  std::vector<std::string> objectNames;  ///< per object index
  double frameAp = 0;                    ///< the frame's AP (×1), as eval reports it ×100
  /// The evaluator's scene points around the grasp's object (its crop), camera frame, with
  /// their source (object index, −1 table), and the object's mesh posed (empty without one).
  std::vector<Eigen::Vector3d> scenePoints;
  std::vector<int> sceneSource;
  Mesh objectMesh;
  double loadSeconds = 0, evaluateSeconds = 0;
};

/// Explains grasps of one scene's frames with its models loaded once (the report's close-ups).
class SceneExplainer {
 public:
  /// Loads the scene's models; throws graspscope::Error naming a missing or malformed file.
  SceneExplainer(const std::string& dataset, const std::string& camera, int scene,
                 const EvalOptions& options);
  ~SceneExplainer();
  /// Evaluates `grasps` (read from `dumpFile`) on `frame` and explains each of `rows`.
  std::vector<ExplainedGrasp> explain(int frame, const std::string& dumpFile,
                                      const GraspGroup& grasps,
                                      const std::vector<std::size_t>& rows) const;

 private:
  struct Models;
  std::string dataset_;
  EvalOptions options_;
  std::unique_ptr<Models> models_;
};

/// Loads the scene's models and the frame's dump, evaluates the frame and explains the row.
/// Throws graspscope::Error naming the option or file at fault (a row out of range names the
/// frame's row count).
ExplainedGrasp explainDumpGrasp(const ExplainRequest& request);

/// The explanation as JSON (the `explain --json` schema, README "explain").
std::string explanationJson(const ExplainedGrasp& explained);

/// A few lines for a terminal: rank, object, stage, each test's verdict, the AP contribution.
std::string explanationText(const ExplainedGrasp& explained);

}  // namespace graspscope::app
