// graspscope: engine/eval/grasp_evaluation.h — GraspNet-1Billion's evaluation of one frame
// (graspnetAPI GraspNetEval.eval_scene / eval_grasp, reference §4.3), with a verdict for every
// input grasp instead of three arrays for the survivors.
#pragma once

#include <Eigen/Core>
#include <array>
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "engine/eval/dexnet_contacts.h"
#include "engine/geometry/ray_caster.h"
#include "engine/grasp/grasp.h"
#include "engine/grasp/grasp_nms.h"

namespace graspscope {

/// The friction coefficients of the benchmark, in the order of the accuracy table's columns.
inline constexpr std::array<double, 6> kEvalFrictions = {0.2, 0.4, 0.6, 0.8, 1.0, 1.2};

/// The evaluation's constants (graspnetAPI's defaults).
struct EvalOptions {
  std::size_t topK = 50;
  double maxWidth = 0.1;
  NmsThresholds nms;  ///< 0.03 m, 30°
  std::size_t perObjectCap = 10;
  double modelVoxel = 0.008;  ///< voxel size of the sampled model points
  // The reference gripper of collision_detection.
  double height = 0.02, depthBase = 0.02, fingerWidth = 0.01;
  double cropMargin = 0.05;         ///< scene points within the object's box ± this
  std::size_t emptyThreshold = 10;  ///< fewer inner points than this: empty
};

/// One object of a scene as the evaluation sees it (model frame).
struct EvalModel {
  int modelId = -1;
  std::vector<Eigen::Vector3d> sampledPoints;  ///< nontextured.ply voxel-sampled at modelVoxel
  /// textured.sdf: the reference's contact model (dex-net's march, parabola and plane-fit
  /// normal). When present it decides every contact of this model.
  std::shared_ptr<const DexnetSdf> sdf;
  /// textured.obj: the fallback contact model (rays) for models without an SDF.
  std::shared_ptr<const RayCaster> mesh;
};

/// Which contact model decided a grasp's μ.
enum class ContactModel : int { None = 0, MeshRays = 1, DexnetSdf = 2 };
const char* contactModelName(ContactModel model);

/// One frame: the scene's models posed in the camera frame, and the table.
struct EvalFrame {
  std::vector<const EvalModel*> objects;     ///< in the annotation's order
  std::vector<Eigen::Matrix4d> poses;        ///< object → camera, one per object
  std::vector<Eigen::Vector3d> tablePoints;  ///< the table grid in the camera frame
};

/// Where a grasp left the pipeline.
enum class EvalStage : int {
  Evaluated = 0,  ///< reached collision check and force closure (in the top-K)
  RemovedByNms = 1,
  RemovedByObjectCap = 2,  ///< not among its object's 10 best
  RemovedByTopK = 3,       ///< below the frame's 50th best score
};

/// Why a grasp that was evaluated scored what it did.
enum class EvalOutcome : int {
  Success = 0,         ///< force closure at some μ ≤ 1.2 (see score)
  Collision = 1,       ///< gripper hits the scene
  Empty = 2,           ///< fewer than emptyThreshold points between the fingers
  NoContact = 3,       ///< a finger closes on nothing
  NoForceClosure = 4,  ///< contacts found, but not force closure even at μ = 1.2
  NotEvaluated = 5,    ///< removed earlier (see stage)
};
const char* evalStageName(EvalStage stage);
const char* evalOutcomeName(EvalOutcome outcome);

/// Everything the evaluation decided about one input grasp.
struct GraspEvalVerdict {
  EvalStage stage = EvalStage::Evaluated;
  EvalOutcome outcome = EvalOutcome::NotEvaluated;
  int widthClipped = 0;  ///< −1 raised to 0, +1 cut to maxWidth, 0 untouched
  int object = -1;       ///< index into EvalFrame::objects (after NMS; −1 when removed by it)
  int modelId = -1;
  double objectDistance = 0;  ///< to the nearest sampled model point
  // Collision check (evaluated grasps only).
  int leftPoints = 0, rightPoints = 0, bottomPoints = 0, innerPoints = 0;
  int tablePoints = 0, ownObjectPoints = 0, otherObjectPoints = 0;  ///< colliding points by source
  // Force closure (evaluated, collision-free grasps with contacts).
  int contacts = 0;               ///< fingers that met the mesh (0–2)
  double angle1 = 0, angle2 = 0;  ///< friction-cone angles at the contacts (rad)
  ContactModel contactModel = ContactModel::None;
  /// The jaws' contact points and unit surface normals in the camera frame (NaN for a jaw that
  /// found none), so that an inspector can show why a μ was given.
  Eigen::Vector3d contact1 = Eigen::Vector3d::Constant(std::nan("")),
                  contact2 = Eigen::Vector3d::Constant(std::nan(""));
  Eigen::Vector3d normal1 = Eigen::Vector3d::Constant(std::nan("")),
                  normal2 = Eigen::Vector3d::Constant(std::nan(""));
  std::array<int, 6> forceClosure{
      {-1, -1, -1, -1, -1, -1}};  ///< per kEvalFrictions: 1, 0, or −1 untested
  double score = -1;              ///< graspnetAPI's: the smallest μ with force closure, or −1
  int rank = -1;                  ///< position among the evaluated grasps, by predicted score
};

/// Where a frame's evaluation spent its time (milliseconds), for benchmarks and --verbose.
struct EvalStageTimes {
  double setup = 0;  ///< posing the models and the table into the camera frame
  double nms = 0;
  double assignment = 0;  ///< nearest model point per grasp
  double cut = 0;         ///< per-object cap + top-K
  double collision = 0;
  double forceClosure = 0;  ///< contacts on the mesh + cone test
};

/// The frame's result.
struct FrameEvaluation {
  EvalStageTimes times;

  std::vector<std::array<double, 6>> accuracy;  ///< topK rows: precision@k per friction
  double ap = 0, ap08 = 0, ap04 = 0;            ///< means of accuracy (×1, not ×100)
  std::vector<GraspEvalVerdict> verdicts;       ///< one per input grasp, input order
  std::size_t input = 0, afterNms = 0, afterCap = 0, evaluated = 0;
};

/// Evaluates `grasps` (rows as read, widths not yet clipped) on a frame. An empty group scores
/// zero. Throws graspscope::Error when the frame has no objects.
FrameEvaluation evaluateFrame(const GraspGroup& grasps, const EvalFrame& frame,
                              const EvalOptions& options = {});

/// Whether a grasp of graspnetAPI score `score` (its smallest closing μ; ≤ 0 for collided, empty
/// or failed grasps) counts as a success at friction kEvalFrictions[friction]: 0 < score ≤ μ.
inline bool succeedsAt(double score, std::size_t friction) {
  return score > 0 && score <= kEvalFrictions[friction] + 1e-9;
}

/// Means of accuracy tables: over everything, and over the μ = 0.8 and 0.4 columns.
void summariseAccuracy(const std::vector<std::array<double, 6>>& rows, double& ap, double& ap08,
                       double& ap04);

}  // namespace graspscope
