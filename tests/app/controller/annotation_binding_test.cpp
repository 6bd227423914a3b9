// graspscope: tests/app/controller/annotation_binding_test.cpp — annotations belong to the frame's
// own pixels, not to the colouring they were made in; a damaged sidecar is kept aside and never
// locks the frame, and stepping frames never mixes two frames' annotations.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "engine/core/error.h"
#include "io/annotation/annotation_sidecar.h"
#include "io/formats/atomic_file.h"
#include "tests/app/controller/viewer_fixture.h"

namespace graspscope {
namespace {
namespace fs = std::filesystem;

class AnnotationBinding : public test::ViewerDataset {};

void paintStroke(app::ViewerController& c, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  c.model().tool = ClickTool::Paint;
  c.model().brushLabel = PointLabel::Graspable;
  c.model().brushRadius = 12;
  for (auto kind : {InputEvent::Kind::Press, InputEvent::Kind::Move, InputEvent::Kind::Release}) {
    InputEvent e;
    e.kind = kind;
    e.pixel = kind == InputEvent::Kind::Press ? a : b;
    e.button = MouseButton::Left;
    c.handle(e);
  }
  c.update();
}

std::size_t labelledPoints(const PointCloud& cloud) {
  std::size_t n = 0;
  for (float v : cloud.field(app::kAnnotationField)->values)
    n += v != 0.f;
  return n;
}

std::vector<fs::path> corruptCopies(const fs::path& sidecar) {
  std::vector<fs::path> out;
  for (const auto& e : fs::directory_iterator(sidecar.parent_path()))
    if (e.path().filename().string().find(".corrupt-") != std::string::npos)
      out.push_back(e.path());
  return out;
}

TEST_F(AnnotationBinding, PaintedInRgbShowsInGraspnessAndBack) {
  const std::string root = freshRoot("bind_colourings");
  app::ViewerOptions o = options(root);
  o.session.grasps.clear();
  std::string sidecar;
  std::size_t painted = 0;
  {
    app::ViewerController c(o);
    paintStroke(c, {300, 180}, {360, 200});
    painted = c.model().annotation.paintedPoints;
    ASSERT_GT(painted, 50u);
    sidecar = c.model().annotation.sidecar;
    const AnnotationDocument doc = io::loadAnnotations(sidecar);
    EXPECT_EQ(doc.pointSpace, AnnotationPointSpace::FramePixels);
    ASSERT_TRUE(c.session().input().frame.has_value());
    EXPECT_EQ(doc.pointCount, std::size_t(c.session().input().frame->width) *
                                  std::size_t(c.session().input().frame->height));
    EXPECT_EQ(labelledPoints(c.session().cloud()), painted);
  }
  // The graspness colouring shows GraspNet's masked cloud, another subset of the same pixels.
  app::SessionOptions g = o.session;
  g.groundTruthGraspness = true;
  const app::SceneSession graspness(g);
  const PointCloud& cloud = graspness.cloud();
  ASSERT_NE(cloud.field("graspness"), nullptr);
  const AnnotationDocument doc = io::loadAnnotations(sidecar);
  std::size_t agree = 0;
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    const auto pixel = static_cast<std::size_t>(graspness.input().pixelIndex[i]);
    const float expected = static_cast<float>(doc.pointLabels[pixel]);
    ASSERT_EQ(cloud.field(app::kAnnotationField)->values[i], expected) << i;
    agree += expected != 0.f;
  }
  EXPECT_GT(agree, 0u);
  EXPECT_LE(agree, painted);

  // Painting in the graspness colouring lands on the same pixels when RGB opens again.
  app::ViewerOptions go = o;
  go.settings.color = "graspness";
  {
    app::ViewerController c(go);
    EXPECT_EQ(c.model().annotation.paintedPoints, painted);
    paintStroke(c, {200, 250}, {230, 260});
    EXPECT_GT(c.model().annotation.paintedPoints, painted);
    painted = c.model().annotation.paintedPoints;
  }
  app::ViewerController rgb(o);
  EXPECT_EQ(rgb.model().annotation.paintedPoints, painted);
  EXPECT_EQ(labelledPoints(rgb.session().cloud()), painted);
}

TEST_F(AnnotationBinding, VersionOneSidecarsOfEitherColouringAreConverted) {
  const std::string root = freshRoot("bind_version1");
  app::SessionOptions g = options(root).session;
  g.grasps.clear();
  g.groundTruthGraspness = true;
  const app::SceneSession graspness(g);
  const std::size_t n = graspness.cloud().size();
  const std::string sidecar = graspness.annotationPath();
  // What version 1 wrote in the graspness colouring: indices of its masked cloud.
  io::writeFileAtomic(sidecar, R"({"format": "graspscope-annotations", "version": 1,
    "point_count": )" + std::to_string(n) +
                                   R"(, "point_labels": {"encoding": "runs",
    "runs": [[10, 20, 2]]}})");
  app::SessionOptions rgbOptions = g;
  rgbOptions.groundTruthGraspness = false;
  const app::SceneSession rgb(rgbOptions);
  ASSERT_TRUE(rgb.annotations().has_value());
  EXPECT_EQ(rgb.annotations()->pointSpace, AnnotationPointSpace::FramePixels);
  // Points 10..29 of the masked cloud are labelled 2 in the RGB cloud, at their pixels.
  std::size_t twos = 0;
  const ScalarField* f = rgb.cloud().field(app::kAnnotationField);
  for (std::size_t i = 0; i < rgb.cloud().size(); ++i) {
    const std::int32_t pixel = rgb.input().pixelIndex[i];
    bool inRun = false;
    for (std::size_t k = 10; k < 30; ++k)
      inRun |= graspness.input().pixelIndex[k] == pixel;
    EXPECT_EQ(f->values[i], inRun ? 2.f : 0.f) << i;
    twos += f->values[i] == 2.f;
  }
  EXPECT_EQ(twos, 20u);
  // A version-1 file of some other cloud is refused, naming it.
  io::writeFileAtomic(sidecar, R"({"format": "graspscope-annotations", "version": 1,
    "point_count": 77})");
  try {
    app::SceneSession other(rgbOptions);
    ADD_FAILURE() << "a sidecar of another cloud was accepted";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find(sidecar), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("77 points"), std::string::npos) << e.what();
  }
}

TEST_F(AnnotationBinding, ADamagedSidecarIsKeptAsideAndTheFrameOpensEmpty) {
  const std::string root = freshRoot("bind_damaged");
  app::ViewerOptions o = options(root);
  o.session.grasps.clear();
  const fs::path sidecar = app::SceneSession(o.session).annotationPath();
  fs::create_directories(sidecar.parent_path());
  for (const std::string& damage :
       {std::string(R"({"format": "graspscope-annotations", "version": 2, "point_sp)"),
        std::string()}) {
    SCOPED_TRACE(damage.empty() ? "empty" : "truncated");
    for (const auto& p : corruptCopies(sidecar))
      fs::remove(p);
    io::writeFileAtomic(sidecar.string(), damage);
    {
      app::ViewerController c(o);
      EXPECT_EQ(c.model().annotation.paintedPoints, 0u);
      EXPECT_NE(c.model().annotation.lastError.find("damaged"), std::string::npos)
          << c.model().annotation.lastError;
      const auto copies = corruptCopies(sidecar);
      ASSERT_EQ(copies.size(), 1u);
      EXPECT_NE(c.model().annotation.lastError.find(copies[0].string()), std::string::npos);
      const auto kept = io::readFileBytes(copies[0].string());
      EXPECT_EQ(std::string(kept.begin(), kept.end()), damage);
      // Opening it again reuses the copy rather than piling up new ones.
      app::ViewerController again(o);
      EXPECT_EQ(corruptCopies(sidecar).size(), 1u);
      paintStroke(c, {300, 180}, {330, 190});
      EXPECT_GT(c.model().annotation.paintedPoints, 0u);
    }
    EXPECT_GT(io::loadAnnotations(sidecar.string()).pointLabels.size(), 0u);  // valid again
  }
}

TEST_F(AnnotationBinding, SteppingIntoADamagedFrameShowsNothingOfThePreviousOne) {
  const std::string root = freshRoot("bind_step");
  app::ViewerOptions o = options(root);
  o.session.grasps.clear();
  app::ViewerController c(o);
  paintStroke(c, {300, 180}, {360, 200});
  const std::size_t painted = c.model().annotation.paintedPoints;
  ASSERT_GT(painted, 0u);
  const std::string frame0 = c.model().annotation.sidecar;
  const auto frame0Bytes = io::readFileBytes(frame0);
  app::SessionOptions f1 = o.session;
  f1.input.frame = 1;
  const std::string frame1 = app::SceneSession(f1).annotationPath();
  io::writeFileAtomic(frame1, "{\"format\": \"graspscope-annotations\", \"vers");
  c.model().requests.frame = 1;
  c.update();
  EXPECT_EQ(c.session().frame(), 1);
  EXPECT_EQ(c.model().annotation.sidecar, frame1);
  EXPECT_EQ(c.model().annotation.paintedPoints, 0u);
  EXPECT_EQ(labelledPoints(c.session().cloud()), 0u);
  EXPECT_NE(c.model().status.find("damaged"), std::string::npos) << c.model().status;
  paintStroke(c, {200, 250}, {230, 260});
  const std::size_t painted1 = c.model().annotation.paintedPoints;
  EXPECT_GT(painted1, 0u);
  EXPECT_EQ(io::readFileBytes(frame0), frame0Bytes);  // frame 0's file untouched
  EXPECT_EQ(io::loadAnnotations(frame1).grasps.size(), 0u);
  c.model().requests.frame = 0;
  c.update();
  EXPECT_EQ(c.model().annotation.paintedPoints, painted);
}

}  // namespace
}  // namespace graspscope
