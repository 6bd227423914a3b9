// graspscope: app/session/picture_composer.cpp
#include "app/session/picture_composer.h"

#include "engine/eval/grasp_matching.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "app/session/request_parsing.h"
#include "engine/core/error.h"
#include "engine/core/log.h"
#include "io/dataset/model_names.h"
#include "viewer/picture_renderer.h"

namespace graspscope::app {
namespace {

std::string formatRangeText(const ValueRange& r) {
  char text[64];
  std::snprintf(text, sizeof text, "%.4g:%.4g", double(r.min), double(r.max));
  return text;
}

}  // namespace

// What each cached part was computed from.
struct PictureComposer::Keys {
  std::uint64_t generation = ~0ull;
  std::optional<bool> hideBackground;
  // Grasps.
  std::optional<std::tuple<bool, bool, bool, std::size_t, std::size_t, std::optional<double>,
                           std::string, std::optional<ValueRange>, double, double, double, double,
                           std::string, std::string, std::string>>
      grasps;
  // Selection.
  std::optional<
      std::tuple<std::optional<Eigen::Vector3f>, float, std::optional<std::size_t>, double>>
      selection;
  // The picture size the drawn gripper was thickened for.
  std::optional<std::pair<int, int>> gripperSize;
};

const ResolvedOverlayStyle* Picture::overlayStyle() const {
  if (landscape) return &landscape->style;
  if (graspContents) return &graspContents->style;
  return nullptr;
}

PictureComposer::PictureComposer(SceneSession& session, GripperSpec gripper)
    : session_(session), gripper_(std::move(gripper)), keys_(std::make_unique<Keys>()) {}

PictureComposer::~PictureComposer() = default;

void PictureComposer::invalidate() {
  *keys_ = Keys{};
}

const ModelFreeCollisionDetector& PictureComposer::detector(double voxel) {
  if (!detector_ || detectorVoxel_ != voxel || detectorGeneration_ != session_.generation()) {
    std::vector<Eigen::Vector3d> scene;
    scene.reserve(session_.cloud().size());
    for (const auto& q : session_.cloud().positions)
      scene.push_back(q.cast<double>());
    detector_ = std::make_unique<ModelFreeCollisionDetector>(scene, voxel, gripper_.detector);
    detectorVoxel_ = voxel;
    detectorGeneration_ = session_.generation();
  }
  return *detector_;
}

PictureChanges PictureComposer::update(const PictureSettings& s, const ViewSpec& view,
                                       bool sensor) {
  PictureChanges changes;
  if (keys_->generation != session_.generation()) invalidate();
  composePoints(s, view, sensor);
  if (keys_->hideBackground != s.hideBackground || keys_->generation != session_.generation()) {
    picture_.visibility =
        s.hideBackground ? session_.foregroundMask() : std::vector<std::uint8_t>{};
    keys_->hideBackground = s.hideBackground;
    changes.visibility = true;
  }
  const auto& co = s.collisionOptions;
  const auto graspKey = std::make_tuple(
      s.nms, s.collision, s.showCollided, s.top, s.perObject, s.minScore, s.graspColormap,
      s.graspRange, s.collisionVoxel, co.approachDistance, co.collisionThreshold, co.emptyThreshold,
      s.graspColor, s.verdictFilter, s.compareRun);
  if (keys_->grasps != graspKey) {
    composeGrasps(s);
    keys_->grasps = graspKey;
    keys_->gripperSize.reset();
    changes.grasps = true;
  }
  // Thickened per picture size, not per camera move: a moving window camera re-uploads nothing.
  if (composeGripperThickness(view)) changes.grasps = true;
  const auto selectionKey =
      std::make_tuple(s.landscapeAt, s.landscapeRadius, s.inspectGrasp, s.collisionVoxel);
  if (keys_->selection != selectionKey) {
    composeSelection(s, view);
    keys_->selection = selectionKey;
    changes.overlay = true;
  }
  // The inspected grasp among those drawn (a new grasp list or a new inspection moves it).
  std::optional<std::size_t> inspected;
  if (s.inspectGrasp) {
    const auto& rows = picture_.selection.indices;
    const auto at = std::find(rows.begin(), rows.end(), *s.inspectGrasp);
    if (at != rows.end()) inspected = static_cast<std::size_t>(at - rows.begin());
  }
  if (inspected != picture_.inspectedShown) {
    picture_.inspectedShown = inspected;
    changes.grasps = true;
  }
  keys_->generation = session_.generation();
  followView(view);
  return changes;
}

void PictureComposer::composePoints(const PictureSettings& s, const ViewSpec& view, bool sensor) {
  Picture& p = picture_;
  const PointCloud& cloud = session_.cloud();
  std::string color = s.color;
  if (color == "auto") color = cloud.hasColors() ? "rgb" : "height";
  if (color != "rgb" && !cloud.field(color) && !session_.ensureField(color)) {
    if (color == "graspness")
      throw Error(session_.input().source,
                  "--color graspness needs a dataset root in the GraspNet layout (ground truth "
                  "from its labels) "
                  "or --field graspness=FILE.npy");
    if (color == "graspness_pred" || color == "objectness" || color == "error")
      throw Error(session_.input().source,
                  "--color " + color + " needs a prediction bundle (--bundle B.npz)" +
                      (color == "error" ? " and a dataset frame for the ground truth" : ""));
  }
  PictureStyle style;
  PointStyle& ps = style.points;
  ps.source = color == "rgb" ? ColorSource::Rgb : ColorSource::Field;
  ps.field = color == "rgb" ? "" : color;
  ps.colormap = parseColormap(s.colormap);
  ps.range = s.range;
  ps.centredAtZero = isSignedDifference(color);
  style.legend = s.legend;
  if (s.background) style.background = *s.background;
  if (s.pointSize > 0) {
    ps.pointSize = s.pointSize;
  } else if (sensor && session_.input().frame &&
             4 * cloud.size() >= static_cast<std::size_t>(session_.input().frame->width) *
                                     static_cast<std::size_t>(session_.input().frame->height) / 4) {
    // One pixel per depth pixel fills a sensor view exactly; scale it with the picture. (A
    // sparse cloud in the sensor view, a 15,000-point bundle, would be dust at 1 px: it takes
    // the density's size below.)
    const double scale = double(view.width) / session_.input().frame->width;
    ps.pointSize = static_cast<float>(std::max(1.0, std::ceil(scale - 1e-9)));
  } else {
    ps.pointSize = autoPointSize(cloud.size(), view.width, view.height);
  }
  // Verdict colours are a few saturated hues; under them the points go grey-ish and lighter,
  // so a purple "no contact" never sits on a viridis-purple table.
  if ((s.graspColor == "verdict" || s.graspColor == "transition") && !session_.grasps().empty())
    ps.muted = 0.8f;
  // Painted labels over the scene in grey (its RGB shaded), so the objects stay visible.
  ps.zeroAsContext = color == kAnnotationField && cloud.hasColors();
  p.points = resolvePointStyle(session_.cloud(), style, session_.input().source);
  if (p.points.legend && color == "error")
    p.points.legend->title = s.range ? "error = pred - GT" : "error = pred - GT (0 at centre)";
  p.style = style;
  nameLabels(p.points);
  if (p.points.legend && color == kAnnotationField) {  // names, not the uint8 values
    LegendSpec& legend = *p.points.legend;
    legend.title = "painted labels";
    legend.categoryNames.clear();
    for (int id : legend.categories)
      legend.categoryNames.push_back(
          id == 0 && ps.zeroAsContext ? std::string("unlabelled (the scene in grey)")
          : id >= 0 && id <= 3        ? pointLabelName(static_cast<PointLabel>(id))
                                      : std::to_string(id));
  }
}

void PictureComposer::composeGrasps(const PictureSettings& s) {
  Picture& p = picture_;
  p.selection = {};
  p.shownGrasps.clear();
  p.flagged.clear();
  p.graspValues.clear();
  p.grasps.reset();
  if (session_.grasps().empty()) return;
  const std::vector<GraspEvalVerdict>& verdicts = session_.verdicts();
  const bool byVerdict = s.graspColor == "verdict";
  const bool byFriction = s.graspColor == "friction";
  const bool byTransition = s.graspColor == "transition";
  if (s.graspColor != "score" && !byVerdict && !byFriction && !byTransition)
    throw Error("--grasp-color must be score, friction, verdict or transition, not " +
                s.graspColor);
  if (s.compareRun != "both" && s.compareRun != "a" && s.compareRun != "b")
    throw Error("--compare-run must be a, b or both, not '" + s.compareRun + "'");
  const std::size_t fromB = session_.comparedFrom();
  const bool comparing = fromB != std::string::npos;
  if ((byTransition || s.compareRun != "both") && !comparing)
    throw Error(session_.input().source,
                byTransition ? "--grasp-color transition needs --compare B (a second run's dump)"
                             : "--compare-run needs --compare B (a second run's dump)");
  if ((byVerdict || !s.verdictFilter.empty()) && verdicts.empty())
    throw Error(session_.input().source,
                "colouring or filtering grasps by verdict needs --verdicts V.npy (written by "
                "graspscope eval)");
  // The verdict filter picks the candidates; the usual pipeline (NMS, collision, top-K) runs on
  // them, so "evaluated" with the defaults shows exactly the frame's evaluated top-K. With
  // --compare it runs per run (A's rows, then B's), so each shows its own top-K.
  std::vector<std::size_t> candidates;
  std::optional<VerdictFilter> filter;
  if (!verdicts.empty()) {
    filter = VerdictFilter::parse(s.verdictFilter.empty() ? "evaluated" : s.verdictFilter);
    if (!filter) {
      std::string all;
      for (const auto& n : VerdictFilter::names())
        all += (all.empty() ? "" : ", ") + n;
      throw Error("unknown verdict filter '" + s.verdictFilter + "' (one of " + all + ")");
    }
    for (std::size_t i = 0; i < verdicts.size(); ++i) {
      if (comparing && s.compareRun == (i < fromB ? "b" : "a")) continue;
      if (filter->matches(verdicts[i])) candidates.push_back(i);
    }
  }
  GraspSelectionOptions o;
  o.nms = s.nms;
  o.topK = s.top;
  o.perObject = s.perObject;
  o.minScore = s.minScore;
  if (s.collision || s.showCollided) {
    o.dropCollided = !s.showCollided;
    const ModelFreeCollisionDetector& d = detector(s.collisionVoxel);
    const CollisionOptions co = s.collisionOptions;
    o.collisionCheck = [&d, co](const GraspGroup& grasps) { return d.detect(grasps, co); };
  }
  const auto selectAmong = [&](const std::vector<std::size_t>& rows) {
    GraspSelection sel = selectGrasps(subset(session_.grasps(), rows), o);
    for (std::size_t& i : sel.indices)
      i = rows[i];
    return sel;
  };
  if (filter && comparing) {  // each run its own top-K, A's then B's
    std::vector<std::size_t> rowsA, rowsB;
    for (std::size_t i : candidates)
      (i < fromB ? rowsA : rowsB).push_back(i);
    p.selection = selectAmong(rowsA);
    const GraspSelection b = selectAmong(rowsB);
    p.selection.indices.insert(p.selection.indices.end(), b.indices.begin(), b.indices.end());
    p.selection.flagged.insert(p.selection.flagged.end(), b.flagged.begin(), b.flagged.end());
    p.selection.collisions.insert(p.selection.collisions.end(), b.collisions.begin(),
                                  b.collisions.end());
    p.selection.input += b.input;
    p.selection.afterNms += b.afterNms;
    p.selection.afterCollision += b.afterCollision;
    p.selection.afterMinScore += b.afterMinScore;
    p.selection.afterPerObject += b.afterPerObject;
  } else if (filter) {
    p.selection = selectAmong(candidates);
  } else {
    p.selection = selectGrasps(session_.grasps(), o);
  }
  p.shownGrasps = subset(session_.grasps(), p.selection.indices);
  p.flagged = p.selection.flagged;
  GraspStyle gs;
  gs.colormap = parseColormap(s.graspColormap);
  gs.range = s.graspRange;
  gs.autoRange = !s.graspRange;  // the scores present, stated in the legend
  if (byTransition) {
    gs.colormap = ColormapId::Transition;
    gs.title = std::string("A -> B: what happened (") +
               (s.compareRun == "both" ? "both runs"
                                       : "run " + std::string(s.compareRun == "a" ? "A" : "B")) +
               ")";
    gs.categoryNames.push_back("holds no ranked position");
    for (int c = 1; c <= 6; ++c)
      gs.categoryNames.push_back(graspChangeName(static_cast<GraspChange>(c)));
    for (std::size_t i : p.selection.indices)
      p.graspValues.push_back(static_cast<float>(session_.graspChanges()[i]));
    p.grasps = resolveGraspStyle(p.shownGrasps, p.flagged, gs, &p.graspValues);
    return;
  }
  if (byVerdict) {
    gs.colormap = ColormapId::Verdict;
    gs.title = "grasp verdict (" + filter->name + ")";
    for (int c = 0; c < kVerdictCategoryCount; ++c)
      gs.categoryNames.push_back(verdictCategoryName(static_cast<VerdictCategory>(c)));
    for (std::size_t i : p.selection.indices)
      p.graspValues.push_back(static_cast<float>(verdictCategory(verdicts[i])));
    p.grasps = resolveGraspStyle(p.shownGrasps, p.flagged, gs, &p.graspValues);
    return;
  }
  if (byFriction) {
    // Ground truth's score is 1.1 - mu: colour by mu itself, red where little friction closes
    // the grasp (0.1, GraspNet's best) to blue at 1.0, and say so in the legend.
    std::size_t outside = 0;
    for (const Grasp& g : p.shownGrasps) {
      const double mu = 1.1 - g.score;
      outside += mu < 0.1 - 1e-6 || mu > 1.0 + 1e-6 ? 1 : 0;
      p.graspValues.push_back(static_cast<float>(mu));
    }
    if (outside)
      Log::warn(std::to_string(outside) + " of the " + std::to_string(p.shownGrasps.size()) +
                " grasps drawn have a score outside [0.1, 1.0], so 1.1 - score is no friction "
                "(--grasp-color friction is for ground-truth grasps)");
    gs.title = "friction mu that closes the grasp";
    if (!p.graspValues.empty() &&
        std::all_of(p.graspValues.begin(), p.graspValues.end(),
                    [&](float v) { return std::abs(v - p.graspValues.front()) < 1e-6f; })) {
      char all[32];
      std::snprintf(all, sizeof all, " (all %.2f)", double(p.graspValues.front()));
      gs.title += all;
    }
    gs.colormap = ColormapId::Friction;
    if (!s.graspRange) gs.range = ValueRange{0.1f, 1.0f};
    gs.autoRange = false;
    p.grasps = resolveGraspStyle(p.shownGrasps, p.flagged, gs, &p.graspValues);
    return;
  }
  p.grasps = resolveGraspStyle(p.shownGrasps, p.flagged, gs);
  if (gs.range) {  // a fixed range that leaves scores out says so (the bar shows arrow ends)
    std::size_t outside = 0;
    for (const Grasp& g : p.shownGrasps)
      outside += g.score < gs.range->min || g.score > gs.range->max ? 1 : 0;
    if (outside)
      Log::warn(std::to_string(outside) + " of the " + std::to_string(p.shownGrasps.size()) +
                " grasps drawn score outside --grasp-range " + formatRangeText(*gs.range) +
                ": they take the end colours");
  }
}

void PictureComposer::composeSelection(const PictureSettings& s, const ViewSpec& view) {
  Picture& p = picture_;
  p.landscape.reset();
  p.noGroundTruth.clear();
  p.graspContents.reset();
  if (s.landscapeAt) {
    const bool predicted = session_.bundle() && !session_.bundle()->viewScores.empty();
    if (session_.isDataset()) {
      p.landscape = buildLandscape(*s.landscapeAt, s.landscapeRadius, session_.input(),
                                   session_.options().input);
      if (!p.landscape->landscape.hasGroundTruth()) {
        // A label point this far away speaks for another surface: show no landscape of it.
        p.noGroundTruth = noGroundTruthNote(p.landscape->landscape);
        p.landscape.reset();
        if (predicted)
          p.landscape =
              buildPredictedLandscape(*s.landscapeAt, s.landscapeRadius, *session_.bundle());
      }
    } else if (predicted) {
      p.landscape = buildPredictedLandscape(*s.landscapeAt, s.landscapeRadius, *session_.bundle());
    } else {
      throw Error(
          session_.input().source,
          "a view landscape needs a dataset frame (labels) or a prediction bundle with view_score");
    }
    if (p.landscape) p.landscape->style.pointSize = discSize(*p.landscape, view);
  }
  if (s.inspectGrasp) {
    const std::size_t i = *s.inspectGrasp;
    if (i >= session_.grasps().size())
      throw Error(session_.input().source,
                  "the selected grasp " + std::to_string(i) + " is not among the " +
                      std::to_string(session_.grasps().size()) + " grasps");
    GraspContentsOverlay g;
    g.inspection =
        inspectGrasp(i, session_.grasps()[i], detector(s.collisionVoxel), s.collisionOptions);
    // Palette ids: 1 between the fingers, 2.. the parts (0 is the palette's background grey).
    for (const auto& q : g.inspection.pointsBetweenFingers) {
      g.points.positions.push_back(q);
      g.points.values.push_back(1.f);
    }
    for (int part = 0; part < kGripperPartCount; ++part)
      for (const auto& q : g.inspection.pointsInParts[static_cast<std::size_t>(part)]) {
        g.points.positions.push_back(q);
        g.points.values.push_back(static_cast<float>(part + 2));
      }
    g.style.colormap = ColormapId::Categorical;
    g.style.pointSize = std::max(4.f, p.points.style.pointSize + 3.f);
    LegendSpec legend;
    legend.title = "grasp " + std::to_string(i) + " contents";
    legend.colormap = ColormapId::Categorical;
    legend.categories = {1, 2, 3, 4, 5};
    legend.categoryNames = {"between the fingers", gripperPartName(GripperPart::LeftFinger),
                            gripperPartName(GripperPart::RightFinger),
                            gripperPartName(GripperPart::Palm),
                            gripperPartName(GripperPart::ApproachCorridor)};

    g.style.legend = legend;
    p.graspContents = std::move(g);
  }
}

void PictureComposer::nameLabels(ResolvedPointStyle& points) {
  // A frame's label values are model ids + 1 (GraspNet's label.png); other clouds' labels
  // (builtin:tabletop, a .ply field) are just ids and keep them.
  if (!points.legend || points.style.field != "label" || !points.legend->categoryNames.empty())
    return;
  if (!session_.isDataset() && !session_.input().frame) return;
  const std::string root = session_.isDataset() ? session_.options().input.input : "";
  LegendSpec& legend = *points.legend;
  for (int id : legend.categories) {
    auto it = labelNames_.find(id);
    if (it == labelNames_.end()) it = labelNames_.emplace(id, io::labelName(root, id)).first;
    legend.categoryNames.push_back(it->second);
  }
  legend.title = "object";
}

bool PictureComposer::composeGripperThickness(const ViewSpec& view) {
  const std::pair<int, int> size{view.width, view.height};
  if (keys_->gripperSize == size) return false;
  keys_->gripperSize = size;
  picture_.drawnGripper = pictureGripper(gripper_.drawing, picture_.shownGrasps, view,
                                         gripperPixelsFor(view.width, view.height));
  return true;
}

void PictureComposer::refitGripper(const ViewSpec& view) {
  keys_->gripperSize.reset();
  composeGripperThickness(view);
}

void PictureComposer::followView(const ViewSpec& view) {
  if (picture_.landscape) picture_.landscape->style.pointSize = discSize(*picture_.landscape, view);
}

void uploadPicture(PictureRenderer& r, const Picture& p, const GripperSpec& gripper,
                   const PictureChanges* changes) {
  if (!changes || changes->grasps)
    r.setGrasps(p.shownGrasps, p.flagged, p.drawnGripper ? *p.drawnGripper : gripper.drawing,
                p.graspValues.empty() ? nullptr : &p.graspValues, p.inspectedShown);

  if (!changes || changes->visibility) r.setVisibility(p.visibility);
  if (!changes || changes->overlay) {
    if (p.landscape) {
      r.setOverlay(p.landscape->discs, p.landscape->arrow);
    } else if (p.graspContents) {
      r.setOverlay(p.graspContents->points, {});
    } else {
      r.setOverlay({}, {});
    }
  }
}

void drawPicture(PictureRenderer& r, const Picture& p, const ViewSpec& view) {
  r.draw(&p.points, p.style, view, p.grasps ? &*p.grasps : nullptr, p.overlayStyle());
}

ImageRgba8 renderPicture(PictureRenderer& r, const Picture& p, const ViewSpec& view,
                         const GripperSpec& gripper) {
  uploadPicture(r, p, gripper);
  return r.render(&p.points, p.style, view, p.grasps ? &*p.grasps : nullptr, p.overlayStyle());
}

}  // namespace graspscope::app
