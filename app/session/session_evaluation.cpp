// graspscope: app/session/session_evaluation.cpp — the evaluator inside a session: `--compare B`
// (a second run's grasps beside the first, both judged, their ranked grasps matched) and the
// inspector's explanation of one grasp (engine/eval/grasp_explanation.h).
#include <filesystem>

#include "app/session/scene_session.h"
#include "engine/core/error.h"
#include "engine/eval/grasp_explanation.h"
#include "engine/eval/grasp_matching.h"
#include "io/dataset/eval_dataset.h"
#include "io/dataset/eval_results.h"
#include "io/dataset/graspnet_layout.h"
#include "io/formats/grasp_files.h"

namespace graspscope::app {
namespace fs = std::filesystem;

const io::EvalSceneModels& SceneSession::evalModels() {
  const auto& in = options_.input;
  if (!evalModels_ || evalScene_ != in.scene || evalCamera_ != in.camera) {
    auto layout = std::make_shared<const io::GraspNetLayout>(in.input);
    evalModels_ =
        std::make_shared<const io::EvalSceneModels>(*layout, in.scene, in.camera, EvalOptions{});
    evalLayout_ = std::move(layout);
    evalScene_ = in.scene;
    evalCamera_ = in.camera;
  }
  return *evalModels_;
}

std::vector<GraspEvalVerdict> SceneSession::evaluateHere(const GraspGroup& grasps) {
  if (grasps.empty()) return {};
  return evaluateFrame(grasps, evalModels().frame(options_.input.frame)).verdicts;
}

std::optional<GraspExplanation> SceneSession::explainGrasp(std::size_t row) {
  if (!dataset_ || row >= grasps_.size() || verdicts_.empty()) return std::nullopt;
  // The run the row belongs to, evaluated alone, as eval evaluated it.
  const std::size_t begin = row < comparedFrom_ ? 0 : comparedFrom_;
  const std::size_t end =
      row < comparedFrom_ ? std::min(comparedFrom_, grasps_.size()) : grasps_.size();
  const GraspGroup run(grasps_.begin() + static_cast<long>(begin),
                       grasps_.begin() + static_cast<long>(end));
  const EvalFrame frame = evalModels().frame(options_.input.frame);
  return graspscope::explainGrasp(run, frame, evaluateFrame(run, frame), row - begin);
}

void SceneSession::loadComparedRun() {
  comparedFrom_ = std::string::npos;
  graspChanges_.clear();
  comparePartners_.clear();
  if (options_.compareGrasps.empty()) return;
  if (!dataset_)
    throw Error(options_.compareGrasps,
                "--compare needs a dataset frame: the runs are compared by the evaluator's "
                "verdicts on the frame's models");
  GraspGroup b;
  const std::string bFile = frameFile(options_.compareGrasps, "compared grasps");
  if (!bFile.empty())
    b = fs::is_directory(options_.compareGrasps) ? io::readDump(bFile) : io::readGraspGroup(bFile);
  std::vector<GraspEvalVerdict> vb;
  const std::string vFile = options_.compareVerdicts.empty() || b.empty()
                                ? std::string()
                                : frameFile(options_.compareVerdicts, "compared verdicts");
  if (!vFile.empty()) {
    vb = io::readVerdicts(vFile);
    if (vb.size() != b.size())
      throw Error(vFile, "holds " + std::to_string(vb.size()) + " verdicts but " + bFile + " has " +
                             std::to_string(b.size()) +
                             " grasps (verdicts of another frame or dump?)");
  } else {
    vb = evaluateHere(b);
  }
  if (verdicts_.empty()) verdicts_ = evaluateHere(grasps_);
  const EvalOptions o;
  const std::vector<RankedGrasp> ra = rankedGrasps(grasps_, verdicts_, o.topK);
  const std::vector<RankedGrasp> rb = rankedGrasps(b, vb, o.topK);
  const std::size_t nA = grasps_.size();
  graspChanges_.assign(nA + b.size(), 0);
  comparePartners_.assign(nA + b.size(), -1);
  for (const GraspPair& p : matchRankedGrasps(ra, rb)) {
    const int change = static_cast<int>(graspChange(ra, rb, p));
    const long rowA = p.a >= 0 ? static_cast<long>(ra[static_cast<std::size_t>(p.a)].row) : -1;
    const long rowB = p.b >= 0 ? static_cast<long>(nA + rb[static_cast<std::size_t>(p.b)].row) : -1;
    for (const auto& [row, partner] : {std::pair{rowA, rowB}, std::pair{rowB, rowA}})
      if (row >= 0) {
        graspChanges_[static_cast<std::size_t>(row)] = change;
        comparePartners_[static_cast<std::size_t>(row)] = partner;
      }
  }
  grasps_.insert(grasps_.end(), b.begin(), b.end());
  verdicts_.insert(verdicts_.end(), vb.begin(), vb.end());
  comparedFrom_ = nA;
}

}  // namespace graspscope::app
