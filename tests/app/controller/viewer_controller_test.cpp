// graspscope: tests/app/controller/viewer_controller_test.cpp — the window's logic without a
// window: filters, picking into inspectors, annotations with undo and autosave, frame navigation,
// view states, and the camera gestures.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "engine/core/error.h"
#include "io/annotation/annotation_sidecar.h"
#include "io/formats/npy.h"
#include "io/formats/view_spec_json.h"
#include "tests/app/controller/viewer_fixture.h"

namespace graspscope {
namespace {
namespace fs = std::filesystem;
using test::pixelOf;

InputEvent mouse(InputEvent::Kind kind, const Eigen::Vector2d& at, double time = 0,
                 MouseButton b = MouseButton::Left) {
  InputEvent e;
  e.kind = kind;
  e.pixel = at;
  e.button = b;
  e.time = time;
  return e;
}

void click(app::ViewerController& c, const Eigen::Vector2d& at, double time = 0) {
  c.handle(mouse(InputEvent::Kind::Move, at, time));
  c.handle(mouse(InputEvent::Kind::Press, at, time));
  c.handle(mouse(InputEvent::Kind::Release, at, time));
  c.update();
}

InputEvent keyEvent(ViewerKey k) {
  InputEvent e;
  e.kind = InputEvent::Kind::Key;
  e.key = k;
  return e;
}

class ViewerController : public test::ViewerDataset {};

TEST_F(ViewerController, GraspFiltersFollowTheSettings) {
  app::ViewerController c(options(freshRoot("filters")));
  ViewerModel& m = c.model();
  ASSERT_GT(m.grasps, 100u);
  EXPECT_EQ(m.graspList.size(), 50u);  // top 50 by default
  for (std::size_t k = 1; k < m.graspList.size(); ++k)
    EXPECT_GE(m.graspList[k - 1].score, m.graspList[k].score);
  m.settings.nms = true;
  m.settings.top = 7;
  c.update();
  EXPECT_LT(m.graspsAfterNms, m.graspsInput);
  EXPECT_EQ(m.graspList.size(), 7u);
  m.settings.minScore = 2.0;  // above every score
  c.update();
  EXPECT_TRUE(m.graspList.empty());
  EXPECT_TRUE(c.picture().shownGrasps.empty());
}

TEST_F(ViewerController, FieldPanelOffersWhatTheInputCanShow) {
  app::ViewerController c(options(freshRoot("fields")));
  const auto find = [&](const std::string& name) {
    for (const auto& f : c.model().fields)
      if (f.name == name) return f;
    ADD_FAILURE() << name;
    return FieldChoice{};
  };
  EXPECT_TRUE(find("rgb").available);
  EXPECT_TRUE(find("graspness").available);  // a dataset frame: computed from its labels
  EXPECT_FALSE(find("graspness_pred").available);
  EXPECT_NE(find("error").why.find("bundle"), std::string::npos);
  c.model().settings.color = "graspness";
  c.update();
  EXPECT_EQ(c.model().resolvedColor, "graspness");
  ASSERT_TRUE(c.model().histogram.has_value());
  std::uint32_t n = 0;
  for (auto k : c.model().histogram->counts)
    n += k;
  EXPECT_EQ(n, c.session().cloud().size());
  // A field the input cannot give: the status says why and the picture stays as it was.
  c.model().settings.color = "objectness";
  c.update();
  EXPECT_EQ(c.model().settings.color, "graspness");
  EXPECT_NE(c.model().status.find("bundle"), std::string::npos) << c.model().status;
}

TEST_F(ViewerController, ClickingAPointOpensTheSeedInspector) {
  // Without grasps: a gripper drawn over the best point would take the click (grasps win over
  // points, as they are drawn on top), and this test is about the point.
  app::ViewerOptions o = options(freshRoot("seed"));
  o.session.grasps = {};
  app::ViewerController c(o);
  c.model().settings.color = "graspness";
  c.update();
  const PointCloud& cloud = c.session().cloud();
  const std::size_t i = test::bestObjectPoint(cloud, "graspness");
  click(c, pixelOf(c.view(), cloud.positions[i]));
  ASSERT_TRUE(c.model().seed.has_value()) << c.model().status;
  const SeedInspection& s = *c.model().seed;
  EXPECT_LT((s.position - cloud.positions[i]).norm(), 0.01f);
  ASSERT_TRUE(s.groundTruth.has_value());
  EXPECT_EQ(s.groundTruth->values.size(), 300u);
  EXPECT_FALSE(s.predicted.has_value());  // no bundle
  EXPECT_EQ(s.chosenView, s.groundTruth->best);
  ASSERT_TRUE(s.groundTruthTable.has_value());
  EXPECT_EQ(s.groundTruthTable->view, s.groundTruth->best);
  EXPECT_TRUE(c.picture().landscape.has_value());  // the sphere is drawn in the scene too
  c.model().requests.chooseView = 17;
  c.update();
  EXPECT_EQ(c.model().seed->groundTruthTable->view, 17);
  c.handle(keyEvent(ViewerKey::ClearSelection));
  c.update();
  EXPECT_FALSE(c.model().seed.has_value());
  EXPECT_FALSE(c.picture().landscape.has_value());
}

TEST_F(ViewerController, BundleGivesPredictedFieldsErrorAndLandscapes) {
  app::ViewerOptions o = options(freshRoot("bundle"));
  o.session.bundle = bundle_;
  o.session.grasps.clear();
  o.settings.color = "error";
  app::ViewerController c(o);
  const PointCloud& cloud = c.session().cloud();
  EXPECT_EQ(cloud.size(), 4000u);  // the network's input points are what is shown
  const ScalarField* err = cloud.field("error");
  ASSERT_NE(err, nullptr);
  const ScalarField *gt = cloud.field("graspness"), *pred = cloud.field("graspness_pred");
  for (std::size_t i = 0; i < cloud.size(); i += 97)
    EXPECT_FLOAT_EQ(err->values[i], pred->values[i] - gt->values[i]);
  const auto& seeds = c.session().bundle()->seeds;
  ASSERT_FALSE(seeds.empty());
  // Click the point that is the first seed.
  std::size_t k = 0;
  while ((cloud.positions[k] - seeds[0]).norm() > 1e-6f)
    ++k;
  click(c, pixelOf(c.view(), cloud.positions[k]));
  ASSERT_TRUE(c.model().seed.has_value())
      << c.model().status << (c.model().grasp ? " (a grasp)" : "");
  const SeedInspection& s = *c.model().seed;
  ASSERT_TRUE(s.groundTruth.has_value()) << s.groundTruthNote;
  ASSERT_TRUE(s.predicted.has_value()) << s.predictedNote;
  ASSERT_TRUE(s.predictedTable.has_value());
  EXPECT_NE(s.predictedNote.find("seed 0 "), std::string::npos) << s.predictedNote;
  EXPECT_EQ(s.predicted->values.size(), 300u);
  EXPECT_GE(s.predictedTable->view, 0);
}

TEST_F(ViewerController, GraspVerdictsAutosaveUndoRedoAndReopen) {
  const std::string root = freshRoot("verdicts");
  std::size_t row = 0;
  {
    app::ViewerOptions o = options(root);
    o.settings.top = 1;
    app::ViewerController c(o);
    ASSERT_EQ(c.picture().shownGrasps.size(), 1u);
    row = c.picture().selection.indices[0];
    click(c, pixelOf(c.view(), c.picture().shownGrasps[0].translation.cast<float>()));
    ASSERT_TRUE(c.model().grasp.has_value()) << c.model().status;
    EXPECT_EQ(c.model().grasp->index, row);
    EXPECT_TRUE(c.picture().graspContents.has_value());
    EXPECT_EQ(c.model().grasp->verdicts.size(), 2u);
    GraspAnnotation a;
    a.verdict = GraspVerdict::Bad;
    a.reason = BadReason::Slips;
    a.note = "thin handle";
    c.model().requests.annotateGrasp = a;
    c.update();
    const std::string sidecar = c.model().annotation.sidecar;
    ASSERT_TRUE(fs::exists(sidecar));
    const AnnotationDocument saved = io::loadAnnotations(sidecar);
    ASSERT_EQ(saved.grasps.count(row), 1u);
    EXPECT_EQ(saved.grasps.at(row).reason, BadReason::Slips);
    EXPECT_EQ(c.model().annotation.bad, 1u);
    c.handle(keyEvent(ViewerKey::Undo));
    c.update();
    EXPECT_TRUE(io::loadAnnotations(sidecar).grasps.empty());  // the undo is saved too
    c.handle(keyEvent(ViewerKey::Redo));
    c.update();
    EXPECT_EQ(io::loadAnnotations(sidecar).grasps.size(), 1u);
    c.model().requests.exportGrasps = true;
    c.update();
  }
  app::ViewerController reopened(options(root));
  EXPECT_EQ(reopened.model().annotation.bad, 1u);
  ASSERT_EQ(reopened.annotations()->document().grasps.count(row), 1u);
  EXPECT_EQ(reopened.annotations()->document().grasps.at(row).note, "thin handle");
}

TEST_F(ViewerController, BrushStrokeIsOneUndoStepAndShowsAsAField) {
  app::ViewerController c(options(freshRoot("brush")));
  c.model().tool = ClickTool::Paint;
  c.model().brushLabel = PointLabel::NotGraspable;
  c.model().brushRadius = 10;
  const Eigen::Vector2d a(300, 180), b(340, 190);
  c.handle(mouse(InputEvent::Kind::Press, a));
  for (int i = 1; i <= 8; ++i)
    c.handle(mouse(InputEvent::Kind::Move, a + (b - a) * (i / 8.0)));
  c.handle(mouse(InputEvent::Kind::Release, b));
  c.update();
  const AnnotationSession* s = c.annotations();
  ASSERT_NE(s, nullptr);
  EXPECT_EQ(s->undoDepth(), 1u);
  const std::size_t painted = c.model().annotation.paintedPoints;
  EXPECT_GT(painted, 100u);
  const ScalarField* f = c.session().cloud().field(app::kAnnotationField);
  ASSERT_NE(f, nullptr);
  std::size_t shown = 0;
  for (float v : f->values)
    shown += v == static_cast<float>(PointLabel::NotGraspable);
  EXPECT_EQ(shown, painted);
  c.model().requests.exportPointLabels = true;
  c.handle(keyEvent(ViewerKey::Undo));
  c.update();
  EXPECT_EQ(c.model().annotation.paintedPoints, 0u);
  for (float v : c.session().cloud().field(app::kAnnotationField)->values)
    ASSERT_EQ(v, 0.f);
}

TEST_F(ViewerController, FrameNavigationKeepsEachFramesAnnotations) {
  app::ViewerController c(options(freshRoot("frames")));
  EXPECT_TRUE(c.model().dataset);
  EXPECT_EQ(c.model().frameCount, 2);
  c.model().tool = ClickTool::Paint;
  c.handle(mouse(InputEvent::Kind::Press, {320, 200}));
  c.handle(mouse(InputEvent::Kind::Release, {320, 200}));
  c.update();
  const std::size_t painted = c.model().annotation.paintedPoints;
  ASSERT_GT(painted, 0u);
  const std::string frame0 = c.model().annotation.sidecar;
  c.handle(keyEvent(ViewerKey::NextFrame));
  c.update();
  EXPECT_EQ(c.session().frame(), 1);
  EXPECT_NE(c.model().annotation.sidecar, frame0);
  EXPECT_EQ(c.model().annotation.paintedPoints, 0u);
  c.handle(keyEvent(ViewerKey::NextFrame));  // there is no frame 2
  c.update();
  EXPECT_EQ(c.session().frame(), 1);
  EXPECT_NE(c.model().status.find("outside"), std::string::npos) << c.model().status;
  c.model().requests.frame = 0;
  c.update();
  EXPECT_EQ(c.model().annotation.paintedPoints, painted);
}

TEST_F(ViewerController, ViewStateCarriesCameraDisplayFrameAndSelection) {
  const std::string root = freshRoot("state");
  app::ViewerOptions o = options(root);
  o.session.grasps.clear();  // the click must land on a point, not on a gripper
  app::ViewerController c(o);
  c.model().settings.color = "graspness";
  c.model().settings.nms = true;
  c.update();
  const std::size_t i = test::bestObjectPoint(c.session().cloud(), "graspness");
  click(c, pixelOf(c.view(), c.session().cloud().positions[i]));
  const ViewState s = c.viewState();
  EXPECT_EQ(s.display.get(&PictureSettings::color), "graspness");
  EXPECT_EQ(s.display.get(&PictureSettings::nms), true);
  EXPECT_TRUE(s.display.get(&PictureSettings::landscapeAt).has_value());
  EXPECT_GT(*s.display.get(&PictureSettings::pointSize), 0.f);  // the automatic size, made explicit
  ASSERT_TRUE(s.frame.has_value());
  EXPECT_EQ(s.frame->frame, 0);
  const std::string path = (fs::path(root) / "state.json").string();
  c.saveView(path);
  EXPECT_EQ(io::readViewState(path), s);
  // A window opened from it shows the same picture settings.
  o.view = s;
  app::ViewerController again(o);
  EXPECT_EQ(again.viewState(), s);
}

TEST_F(ViewerController, CameraGestures) {
  app::ViewerController c(options(freshRoot("camera")));
  const ViewSpec start = c.view();
  EXPECT_TRUE(start.intrinsics.has_value());  // a frame opens in its sensor view
  c.handle(mouse(InputEvent::Kind::Press, {320, 180}));
  c.handle(mouse(InputEvent::Kind::Move, {360, 180}));
  c.handle(mouse(InputEvent::Kind::Release, {360, 180}));
  EXPECT_FALSE(c.view().eye.isApprox(start.eye));
  EXPECT_FALSE(c.model().seed.has_value());  // a drag is not a click
  const double before = c.camera().distance;
  InputEvent wheel = mouse(InputEvent::Kind::Scroll, {320, 180});
  wheel.scrollSteps = 2;
  c.handle(wheel);
  EXPECT_LT(c.camera().distance, before);
  c.handle(keyEvent(ViewerKey::SensorView));
  EXPECT_TRUE(c.view().eye.isZero(1e-9));
  // A double click orbits the point under the cursor.
  const Eigen::Vector3f p = c.session().cloud().positions[c.session().cloud().size() / 2];
  const Eigen::Vector2d at = pixelOf(c.view(), p);
  click(c, at, 10.0);
  click(c, at, 10.1);
  EXPECT_LT((c.camera().target - p.cast<double>()).norm(), 0.02);
}

TEST_F(ViewerController, BadInputFailsBeforeTheWindowOpens) {
  app::ViewerOptions o = options(freshRoot("bad"));
  o.settings.color = "graspness_pred";
  EXPECT_THROW(app::ViewerController{o}, Error);
  o = options(freshRoot("bad2"));
  o.session.bundle = (*dir_ / "missing.npz").string();
  try {
    app::ViewerController c(o);
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("missing.npz"), std::string::npos) << e.what();
  }
}

TEST_F(ViewerController, PointLabelsExportAsTheDepthImagesShape) {
  app::ViewerController c(options(freshRoot("export_shape")));
  c.model().tool = ClickTool::Paint;
  c.handle(mouse(InputEvent::Kind::Press, {320, 200}));
  c.handle(mouse(InputEvent::Kind::Release, {320, 200}));
  c.update();
  ASSERT_GT(c.model().annotation.paintedPoints, 0u);
  c.model().requests.exportPointLabels = true;
  c.update();
  const std::string sidecar = c.model().annotation.sidecar;
  const std::string npy = sidecar.substr(0, sidecar.rfind(".json")) + "_point_labels.npy";
  const io::NpyArray labels = io::readNpy(npy);
  const auto& frame = *c.session().input().frame;
  EXPECT_EQ(labels.shape,
            (std::vector<std::size_t>{std::size_t(frame.height), std::size_t(frame.width)}));
}

TEST_F(ViewerController, EditsThatCannotBeSavedAreRescuedBeforeTheWindowCloses) {
  const std::string root = freshRoot("rescue");
  const fs::path blocker = fs::path(root) / "not_a_folder";
  { std::ofstream(blocker) << "a file where the sidecar's folder should be"; }
  app::ViewerOptions o = options(root);
  o.session.annotations = (blocker / "labels.json").string();  // its folder cannot exist
  o.rescueAnnotationsTo = (fs::path(root) / "rescued" / "labels.json").string();
  {
    app::ViewerController c(o);
    c.model().tool = ClickTool::Paint;
    c.handle(mouse(InputEvent::Kind::Press, {320, 200}));
    c.handle(mouse(InputEvent::Kind::Release, {320, 200}));
    c.update();
    ASSERT_GT(c.model().annotation.paintedPoints, 0u);
    EXPECT_FALSE(c.model().annotation.saved);
    EXPECT_TRUE(c.flushAnnotationsOrRescue());
    EXPECT_EQ(c.rescuedTo(), o.rescueAnnotationsTo);
    EXPECT_NE(c.model().status.find("saved to " + o.rescueAnnotationsTo + " instead"),
              std::string::npos)
        << c.model().status;
  }
  const AnnotationDocument rescued = io::loadAnnotations(o.rescueAnnotationsTo);
  std::size_t painted = 0;
  for (PointLabel l : rescued.pointLabels)
    painted += l != PointLabel::Unlabelled ? 1 : 0;
  EXPECT_GT(painted, 0u);
}

TEST_F(ViewerController, AStrokeEndsWithTheBrushOrTheFrameAndWildDragsStayBounded) {
  app::ViewerController c(options(freshRoot("stroke_bounds")));
  c.model().tool = ClickTool::Paint;
  c.handle(mouse(InputEvent::Kind::Press, {300, 180}));
  c.handle(mouse(InputEvent::Kind::Move, {1e300, 0}));  // a replay's absurd drag: no hang
  c.handle(mouse(InputEvent::Kind::Move, {340, 190}));
  c.handle(keyEvent(ViewerKey::ToggleBrush));  // mid-drag: the stroke is committed at once
  c.update();
  ASSERT_NE(c.annotations(), nullptr);
  EXPECT_EQ(c.annotations()->undoDepth(), 1u);
  const std::size_t painted = c.model().annotation.paintedPoints;
  EXPECT_GT(painted, 0u);
  // The release that follows paints nothing more, and a frame change mid-stroke commits the
  // stroke on the frame it was painted on.
  c.handle(mouse(InputEvent::Kind::Release, {340, 190}));
  c.model().tool = ClickTool::Paint;
  c.handle(mouse(InputEvent::Kind::Press, {320, 200}));
  c.handle(keyEvent(ViewerKey::NextFrame));
  c.update();
  EXPECT_EQ(c.session().frame(), 1);
  EXPECT_EQ(c.model().annotation.paintedPoints, 0u) << "frame 1 got frame 0's stroke";
  c.handle(keyEvent(ViewerKey::PreviousFrame));
  c.update();
  EXPECT_GT(c.model().annotation.paintedPoints, painted);
}

}  // namespace
}  // namespace graspscope
