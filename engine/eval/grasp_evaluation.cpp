// graspscope: engine/eval/grasp_evaluation.cpp — eval_grasp and the precision table, stage by
// stage as graspnetAPI runs them.
#include "engine/eval/grasp_evaluation.h"

#include <Eigen/LU>
#include <algorithm>
#include <chrono>
#include <limits>
#include <numeric>

#include "engine/core/error.h"
#include "engine/core/reference_sort.h"
#include "engine/eval/eval_collision.h"
#include "engine/eval/force_closure.h"

namespace graspscope {

const char* evalStageName(EvalStage s) {
  switch (s) {
    case EvalStage::Evaluated:
      return "evaluated";
    case EvalStage::RemovedByNms:
      return "removed by NMS";
    case EvalStage::RemovedByObjectCap:
      return "removed by the per-object cap";
    case EvalStage::RemovedByTopK:
      return "removed by the top-K cut";
  }
  return "?";
}

const char* contactModelName(ContactModel m) {
  switch (m) {
    case ContactModel::None:
      return "none";
    case ContactModel::MeshRays:
      return "mesh rays (textured.obj)";
    case ContactModel::DexnetSdf:
      return "dex-net SDF (textured.sdf)";
  }
  return "?";
}

const char* evalOutcomeName(EvalOutcome o) {
  switch (o) {
    case EvalOutcome::Success:
      return "force closure";
    case EvalOutcome::Collision:
      return "collision";
    case EvalOutcome::Empty:
      return "empty";
    case EvalOutcome::NoContact:
      return "no contact";
    case EvalOutcome::NoForceClosure:
      return "no force closure";
    case EvalOutcome::NotEvaluated:
      return "not evaluated";
  }
  return "?";
}

void summariseAccuracy(const std::vector<std::array<double, 6>>& rows, double& ap, double& ap08,
                       double& ap04) {
  ap = ap08 = ap04 = 0;
  if (rows.empty()) return;
  for (const auto& r : rows) {
    for (double v : r)
      ap += v;
    ap08 += r[3];
    ap04 += r[1];
  }
  const double n = static_cast<double>(rows.size());
  ap /= 6 * n;
  ap08 /= n;
  ap04 /= n;
}

namespace {

std::vector<double> scoresOf(const GraspGroup& g, const std::vector<std::size_t>& rows) {
  std::vector<double> s(rows.size());
  for (std::size_t k = 0; k < rows.size(); ++k)
    s[k] = g[rows[k]].score;
  return s;
}

std::vector<std::size_t> permuted(const std::vector<std::size_t>& rows,
                                  const std::vector<std::size_t>& order) {
  std::vector<std::size_t> out(order.size());
  for (std::size_t k = 0; k < order.size(); ++k)
    out[k] = rows[order[k]];
  return out;
}

// Force closure on the mesh by rays (the fallback for models without textured.sdf).
void scoreOnMesh(const Grasp& g, const Eigen::Matrix4d& pose, const EvalModel& model,
                 GraspEvalVerdict& v) {
  const Eigen::Matrix3d Rp = pose.block<3, 3>(0, 0);
  const Eigen::Vector3d tp = pose.block<3, 1>(0, 3);
  const Eigen::Vector3d centerCam = g.translation + g.rotation * Eigen::Vector3d(g.depth, 0, 0);
  const Eigen::Vector3d center = Rp.transpose() * (centerCam - tp);
  const Eigen::Vector3d axis =
      (Rp.transpose() * g.rotation).col(1).normalized();  // dex-net's binormal
  const JawContacts c = closeJaws(*model.mesh, center, axis, g.width);
  v.contactModel = ContactModel::MeshRays;
  v.contacts = c.found;
  if (c.have1) {
    v.contact1 = Rp * c.p1 + tp;
    v.normal1 = Rp * c.n1;
  }
  if (c.have2) {
    v.contact2 = Rp * c.p2 + tp;
    v.normal2 = Rp * c.n2;
  }
  double a1 = 0, a2 = 0;
  if (!frictionConeAngles(c, a1, a2)) {
    v.outcome = EvalOutcome::NoContact;
    v.forceClosure.fill(0);
    v.score = -1;
    return;
  }
  v.angle1 = a1;
  v.angle2 = a2;
  for (std::size_t j = 0; j < kEvalFrictions.size(); ++j)
    v.forceClosure[j] = forceClosure(a1, a2, kEvalFrictions[j]);
  v.score = graspScore(a1, a2);
  v.outcome = v.score > 0 ? EvalOutcome::Success : EvalOutcome::NoForceClosure;
}

// Force closure as graspnetAPI's evaluator decides it: the grasp moved into the model frame
// with the reference's float32 pose (§2 of the force-closure spec), dex-net's contacts on the
// SDF, the descending μ scan.
void scoreOnSdf(const Grasp& g, const Eigen::Matrix4d& pose, const EvalModel& model,
                GraspEvalVerdict& v) {
  const Eigen::Matrix4d p32 = pose.cast<float>().cast<double>();
  const Eigen::Matrix4d pinv = p32.inverse().cast<float>().cast<double>();
  Eigen::Vector4d cCam;
  for (int i = 0; i < 3; ++i)
    cCam[i] = g.rotation(i, 0) * g.depth + g.translation[i];
  cCam[3] = 1;
  Eigen::Vector3d center, b;
  for (int i = 0; i < 3; ++i) {
    center[i] = ((pinv(i, 0) * cCam[0] + pinv(i, 1) * cCam[1]) + pinv(i, 2) * cCam[2]) +
                pinv(i, 3) * cCam[3];
    b[i] = (p32(0, i) * g.rotation(0, 1) + p32(1, i) * g.rotation(1, 1)) +
           p32(2, i) * g.rotation(2, 1);
  }
  const Eigen::Vector3d axis = b / std::sqrt((b.x() * b.x() + b.y() * b.y()) + b.z() * b.z());
  const DexnetClosing c = dexnetCloseFingers(*model.sdf, center, axis, g.width);
  v.contactModel = ContactModel::DexnetSdf;
  const Eigen::Matrix3d Rp = p32.block<3, 3>(0, 0);
  const Eigen::Vector3d tp = p32.block<3, 1>(0, 3);
  v.contacts =
      (c.jaws[0].found && c.jaws[0].normal ? 1 : 0) + (c.jaws[1].found && c.jaws[1].normal ? 1 : 0);
  if (c.jaws[0].found) v.contact1 = Rp * c.jaws[0].point + tp;
  if (c.jaws[1].found) v.contact2 = Rp * c.jaws[1].point + tp;
  if (c.jaws[0].normal) v.normal1 = Rp * c.jaws[0].surfaceNormal.cast<double>();
  if (c.jaws[1].normal) v.normal2 = Rp * c.jaws[1].surfaceNormal.cast<double>();
  std::array<int, 6> tested{};
  v.score = dexnetGraspScore(c, &tested);
  for (std::size_t j = 0; j < 6; ++j)  // tested is in scan order 1.2 … 0.2
    v.forceClosure[5 - j] = tested[j];
  if (!c.contacts || c.coincident) {
    v.outcome = EvalOutcome::NoContact;
    return;
  }
  v.angle1 = c.alpha1;
  v.angle2 = c.alpha2;
  v.outcome = v.score > 0 ? EvalOutcome::Success : EvalOutcome::NoForceClosure;
}

void scoreGrasp(const Grasp& g, const Eigen::Matrix4d& pose, const EvalModel& model,
                GraspEvalVerdict& v) {
  if (model.sdf) {
    scoreOnSdf(g, pose, model, v);
  } else if (model.mesh) {
    scoreOnMesh(g, pose, model, v);
  } else {
    throw Error("model " + std::to_string(model.modelId) +
                " has neither textured.sdf nor textured.obj to find contacts on");
  }
}

}  // namespace

FrameEvaluation evaluateFrame(const GraspGroup& input, const EvalFrame& frame,
                              const EvalOptions& o) {
  if (frame.objects.empty()) throw Error("the frame has no objects to evaluate grasps on");
  FrameEvaluation r;
  r.input = input.size();
  r.verdicts.resize(input.size());
  r.accuracy.assign(o.topK, std::array<double, 6>{});

  // 1. Width clip, in place as the reference does.
  GraspGroup g = input;
  for (std::size_t i = 0; i < g.size(); ++i) {
    if (g[i].width < 0) {
      g[i].width = 0;
      r.verdicts[i].widthClipped = -1;
    } else if (g[i].width > o.maxWidth) {
      g[i].width = o.maxWidth;
      r.verdicts[i].widthClipped = 1;
    }
  }
  // 2. NMS.
  using Clock = std::chrono::steady_clock;
  const auto ms = [](Clock::time_point a, Clock::time_point b) {
    return std::chrono::duration<double, std::milli>(b - a).count();
  };
  Clock::time_point t0 = Clock::now();
  const std::vector<std::size_t> kept = graspNms(g, o.nms);
  Clock::time_point t1 = Clock::now();
  r.times.nms = ms(t0, t1);
  for (auto& v : r.verdicts)
    v.stage = EvalStage::RemovedByNms;
  for (std::size_t i : kept)
    r.verdicts[i].stage = EvalStage::Evaluated;
  r.afterNms = kept.size();

  // 3. Assignment to the object of the nearest sampled model point (first minimum on ties).
  const EvalSceneCloud scene = poseEvalScene(frame);
  t0 = Clock::now();
  r.times.setup = ms(t1, t0);
  const std::size_t modelPoints = scene.objectRange.empty() ? 0 : scene.objectRange.back().second;
  if (modelPoints == 0) throw Error("the frame's models have no sampled points");
  std::vector<std::vector<std::size_t>> perObject(frame.objects.size());
  for (std::size_t i : kept) {
    double best = std::numeric_limits<double>::infinity();
    std::size_t arg = 0;
    for (std::size_t k = 0; k < modelPoints; ++k) {
      const double d = (scene.points[k] - g[i].translation).squaredNorm();
      if (d < best) {
        best = d;
        arg = k;
      }
    }
    GraspEvalVerdict& v = r.verdicts[i];
    v.object = scene.source[arg];
    v.modelId = frame.objects[static_cast<std::size_t>(v.object)]->modelId;
    v.objectDistance = std::sqrt(best);
    perObject[static_cast<std::size_t>(v.object)].push_back(i);
  }
  t1 = Clock::now();
  r.times.assignment = ms(t0, t1);
  // 4. Per-object cap: each object's best 10 in the order of sort_by_score(),
  // np.argsort(score)[::-1], which decides which of several tied grasps stay.
  std::vector<std::size_t> capped;
  for (auto& list : perObject) {
    list = permuted(list, numpyArgsortReversed(scoresOf(g, list)));
    for (std::size_t k = o.perObjectCap; k < list.size(); ++k)
      r.verdicts[list[k]].stage = EvalStage::RemovedByObjectCap;
    if (list.size() > o.perObjectCap) list.resize(o.perObjectCap);
    capped.insert(capped.end(), list.begin(), list.end());
  }
  r.afterCap = capped.size();
  if (capped.empty()) return r;  // an empty dump (or nothing left) scores zero
  // 5. Global top-K cut: keep everything scoring at least the K-th best (ties may keep more).
  std::vector<double> scores;
  for (std::size_t i : capped)
    scores.push_back(g[i].score);
  std::sort(scores.begin(), scores.end(), std::greater<>());
  const double minScore = scores[std::min(o.topK - 1, scores.size() - 1)];
  std::vector<std::size_t> evaluated;
  for (const auto& list : perObject)
    for (std::size_t i : list) {
      if (g[i].score >= minScore) {
        evaluated.push_back(i);
      } else {
        r.verdicts[i].stage = EvalStage::RemovedByTopK;
      }
    }
  r.evaluated = evaluated.size();
  t0 = Clock::now();
  r.times.cut = ms(t1, t0);

  // 6–7. Collision (with the empty test), then force closure on the mesh.
  std::vector<std::vector<std::size_t>> crops(frame.objects.size());
  for (std::size_t i : evaluated) {
    GraspEvalVerdict& v = r.verdicts[i];
    const std::size_t obj = static_cast<std::size_t>(v.object);
    if (crops[obj].empty()) crops[obj] = cropAroundObject(scene, obj, o.cropMargin);
    checkEvalCollision(g[i], v.object, scene, crops[obj], o, v);
    t1 = Clock::now();
    r.times.collision += ms(t0, t1);
    t0 = t1;
    if (v.leftPoints || v.rightPoints || v.bottomPoints) {
      v.outcome = EvalOutcome::Collision;
    } else if (static_cast<std::size_t>(v.innerPoints) < o.emptyThreshold) {
      v.outcome = EvalOutcome::Empty;
    } else {
      scoreGrasp(g[i], frame.poses[obj], *frame.objects[obj], v);
      t1 = Clock::now();
      r.times.forceClosure += ms(t0, t1);
      t0 = t1;
    }
  }

  // 8. Precision@k over the evaluated grasps ranked as eval_scene does,
  // np.argsort(-confidence) over the per-object lists concatenated in object order.
  evaluated = permuted(evaluated, numpyArgsortOfNegated(scoresOf(g, evaluated)));
  for (std::size_t rank = 0; rank < evaluated.size(); ++rank)
    r.verdicts[evaluated[rank]].rank = static_cast<int>(rank);
  for (std::size_t j = 0; j < kEvalFrictions.size(); ++j) {
    std::size_t good = 0;
    for (std::size_t k = 0; k < o.topK; ++k) {
      if (k < evaluated.size()) {
        const double s = r.verdicts[evaluated[k]].score;
        good += succeedsAt(s, j) ? 1 : 0;
      }
      r.accuracy[k][j] = static_cast<double>(good) / static_cast<double>(k + 1);
    }
  }
  summariseAccuracy(r.accuracy, r.ap, r.ap08, r.ap04);
  return r;
}

}  // namespace graspscope
