// graspscope: app/controller/viewer_inspection.cpp — the seed and grasp inspectors.
#include <algorithm>
#include <cstdio>

#include "app/controller/viewer_controller.h"

#include "engine/core/error.h"
#include "engine/eval/grasp_matching.h"
#include "engine/grasp/grasp_grid.h"

namespace graspscope::app {
namespace {

LandscapeSphere sphereOf(const io::ViewLandscape& l, std::string title) {
  LandscapeSphere s;
  s.title = std::move(title);
  s.views = l.views;
  s.values = l.graspness;
  s.best = l.bestView;
  return s;
}

std::string millimetres(double metres) {
  char text[32];
  std::snprintf(text, sizeof text, "%.1f mm", metres * 1000);
  return text;
}

}  // namespace

void ViewerController::inspectPoint(std::size_t index) {
  const Eigen::Vector3f p = session_->cloud().positions[index];
  const auto& bundle = session_->bundle();
  const bool predicted = bundle && !bundle->viewScores.empty() && !bundle->seeds.empty();
  model_.settings.inspectGrasp.reset();
  model_.settings.landscapeAt.reset();
  if (session_->isDataset() || predicted) model_.settings.landscapeAt = p;
  model_.grasp.reset();
  recompose();
  if (model_.settings.landscapeAt != p && (session_->isDataset() || predicted))
    return;  // it failed; status says why

  SeedInspection s;
  s.point = index;
  s.position = p;
  const Picture& pic = picture();
  if (!pic.noGroundTruth.empty()) {
    s.groundTruthNote = pic.noGroundTruth;
  } else if (session_->isDataset() && pic.landscape) {
    const io::ViewLandscape& l = pic.landscape->landscape;
    s.groundTruth = sphereOf(l, "ground truth");
    s.groundTruthNote = "label point " + std::to_string(l.labelIndex) + " of model " +
                        std::to_string(l.modelId) + ", " + millimetres(l.labelDistance) + " away";
  } else {
    s.groundTruthNote = "ground truth needs a dataset frame (its grasp labels)";
  }
  if (predicted) {
    const LandscapeOverlay o =
        session_->isDataset() ? buildPredictedLandscape(p, 0.03f, *bundle) : *pic.landscape;
    s.predicted = sphereOf(o.landscape, "predicted");
    s.predictedNote = "seed " + std::to_string(o.landscape.labelIndex) + " of the bundle, " +
                      millimetres(o.landscape.labelDistance) + " away; decoded view " +
                      std::to_string(o.landscape.bestView);
    predictedSeed_ = o.landscape.labelIndex;
  } else {
    s.predictedNote = "predictions need a bundle with xyz_graspable and view_score";
    predictedSeed_ = -1;
  }
  model_.seed = std::move(s);
  chooseView(model_.seed->groundTruth ? model_.seed->groundTruth->best
             : model_.seed->predicted ? model_.seed->predicted->best
                                      : -1);
}

void ViewerController::chooseView(int view) {
  if (!model_.seed || view < 0 || view >= kNumViews) return;
  SeedInspection& s = *model_.seed;
  s.chosenView = view;
  s.groundTruthTable.reset();
  s.predictedTable.reset();
  if (s.groundTruth && picture().landscape) {
    const io::ViewLandscape& l = picture().landscape->landscape;
    AngleDepthTable t;
    t.title = "ground truth, view " + std::to_string(view);
    t.view = view;
    t.scoreIsFriction = true;
    t.hasCollision = !l.collision.empty();
    for (int a = 0; a < kNumAngles; ++a)
      for (int d = 0; d < kNumDepths; ++d) {
        const std::size_t k = static_cast<std::size_t>(a * kNumDepths + d);
        t.score[k] = l.score(view, a, d);
        t.width[k] = l.width(view, a, d);
        t.collision[k] = t.hasCollision && l.collides(view, a, d) ? 1 : 0;
      }
    s.groundTruthTable = t;
  }
  const auto& bundle = session_->bundle();
  if (predictedSeed_ >= 0 && bundle && bundle->graspScores.size() == bundle->seeds.size() * 48) {
    const std::size_t seed = static_cast<std::size_t>(predictedSeed_);
    AngleDepthTable t;
    t.view = bundle->topViews.size() == bundle->seeds.size() ? bundle->topViews[seed] : -1;
    // GSNet decodes grasps from one view per seed; other views have no predicted table.
    t.title = "predicted, decoded view " + std::to_string(t.view);
    for (std::size_t k = 0; k < 48; ++k) {
      t.score[k] = bundle->graspScores[seed * 48 + k];
      t.width[k] = bundle->graspWidths.size() == bundle->graspScores.size()
                       ? bundle->graspWidths[seed * 48 + k]
                       : 0.f;
    }
    s.predictedTable = t;
  }
}

void ViewerController::addExplanation(std::size_t row) {
  std::optional<GraspExplanation> x;
  try {
    x = session_->explainGrasp(row);
  } catch (const Error& e) {  // no models to explain with: the verdict lines stand alone
    model_.grasp->verdicts.emplace_back("explain", std::string("unavailable: ") + e.what());
    return;
  }
  if (!x) return;
  // Explained with eval's defaults (top 50, widths to 0.1 m): verdicts loaded from a run with
  // other options would be contradicted, so say so instead.
  const GraspEvalVerdict& loaded = session_->verdicts()[row];
  if (loaded.stage != x->verdict.stage || loaded.rank != x->verdict.rank ||
      loaded.score != x->verdict.score) {
    model_.grasp->verdicts.emplace_back(
        "explain",
        "not shown: evaluated again with eval's defaults (--top 50, --max-width "
        "0.1), this grasp's verdict differs from the loaded one (another --top?)");
    return;
  }
  char line[200];
  const auto add = [&](const std::string& text) {
    model_.grasp->verdicts.emplace_back("explain", text);
  };
  if (x->suppressedBy >= 0) {
    std::snprintf(line, sizeof line, "suppressed by row %ld, %.1f mm and %.1f deg away",
                  x->suppressedBy, 1000 * x->suppressorDistance,
                  x->suppressorAngle * 180 / 3.14159265358979323846);
    add(line);
    return;
  }
  if (x->objectPlace >= 0) {
    std::snprintf(line, sizeof line, "place %d of %zu in its object's list (the cap keeps 10)",
                  x->objectPlace + 1, x->objectCandidates);
    add(line);
  }
  if (x->verdict.stage == EvalStage::RemovedByTopK) {
    std::snprintf(line, sizeof line, "score %.4g below the 50th best, %.4g", x->evaluated.score,
                  x->topKScore);
    add(line);
  }
  if (x->rankWeight > 0) {
    std::snprintf(line, sizeof line, "rank %d (weight %.4f): earned %.3f, lost %.3f AP%s%s",
                  x->verdict.rank + 1, x->rankWeight, 100 * x->apContribution, 100 * x->apLost,
                  x->lossCause ? " to " : "", x->lossCause ? lossCauseName(*x->lossCause) : "");
    add(line);
  }
  if (!x->hits.empty()) add(std::to_string(x->hits.size()) + " scene points inside the boxes");
}

void ViewerController::inspectGraspRow(std::size_t row) {
  if (row >= session_->grasps().size()) return fail("there is no grasp " + std::to_string(row));
  model_.settings.landscapeAt.reset();
  model_.settings.inspectGrasp = row;
  model_.seed.reset();
  recompose();
  if (!picture().graspContents) return;
  model_.grasp = picture().graspContents->inspection;
  if (!session_->verdicts().empty()) {
    // The evaluation's verdict (on the posed meshes) next to the model-free detector's.
    for (const std::string& line : describeVerdict(session_->verdicts()[row]))
      model_.grasp->verdicts.emplace_back("evaluation", line);
  }
  addExplanation(row);
  if (const std::size_t fromB = session_->comparedFrom(); fromB != std::string::npos) {
    const auto name = [fromB](std::size_t r) {
      return r < fromB ? "A row " + std::to_string(r) : "B row " + std::to_string(r - fromB);
    };
    const long partner = session_->comparePartners()[row];
    const int change = session_->graspChanges()[row];
    model_.grasp->verdicts.emplace_back(
        "compared",
        name(row) +
            (partner >= 0 ? ", matched with " + name(static_cast<std::size_t>(partner))
                          : std::string(change ? ", no match" : "")) +
            (change ? std::string(": ") + graspChangeName(static_cast<GraspChange>(change))
                    : std::string(": holds no ranked position")));
  }

  refreshModel();
}

}  // namespace graspscope::app
