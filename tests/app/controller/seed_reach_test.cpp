// graspscope: tests/app/controller/seed_reach_test.cpp — the seed inspector shows a ground-truth
// landscape only where a label point is within reach; a table point far from every label point says
// so instead of showing another surface's labels.
#include <gtest/gtest.h>

#include "tests/app/controller/viewer_fixture.h"

namespace graspscope {
namespace {

class SeedReach : public test::ViewerDataset {};

void click(app::ViewerController& c, const Eigen::Vector2d& at) {
  for (auto kind : {InputEvent::Kind::Move, InputEvent::Kind::Press, InputEvent::Kind::Release}) {
    InputEvent e;
    e.kind = kind;
    e.pixel = at;
    e.button = MouseButton::Left;
    c.handle(e);
  }
  c.update();
}

/// A background point (label 0) well inside the picture and far from every object point.
std::size_t farTablePoint(app::ViewerController& c) {
  const PointCloud& cloud = c.session().cloud();
  const ScalarField* label = cloud.field("label");
  Eigen::Vector3f centre = Eigen::Vector3f::Zero();
  std::size_t objects = 0;
  for (std::size_t i = 0; i < cloud.size(); ++i)
    if (label->values[i] > 0) centre += cloud.positions[i], ++objects;
  centre /= float(objects);
  std::size_t best = 0;
  float bestDistance = -1.f;
  for (std::size_t i = 0; i < cloud.size(); i += 7) {
    if (label->values[i] != 0) continue;
    const Eigen::Vector2d px = test::pixelOf(c.view(), cloud.positions[i]);
    if (px.x() < 40 || px.y() < 40 || px.x() > c.view().width - 40 || px.y() > c.view().height - 40)
      continue;
    const float d = (cloud.positions[i] - centre).norm();
    if (d > bestDistance) bestDistance = d, best = i;
  }
  return best;
}

TEST_F(SeedReach, ATablePointFarFromTheLabelsHasNoGroundTruth) {
  app::ViewerOptions o = options(freshRoot("seed_reach"));
  o.session.grasps = {};
  app::ViewerController c(o);
  const std::size_t i = farTablePoint(c);
  click(c, test::pixelOf(c.view(), c.session().cloud().positions[i]));
  ASSERT_TRUE(c.model().seed.has_value()) << c.model().status;
  const SeedInspection& s = *c.model().seed;
  EXPECT_FALSE(s.groundTruth.has_value());
  EXPECT_FALSE(s.groundTruthTable.has_value());
  EXPECT_NE(s.groundTruthNote.find("no ground truth within"), std::string::npos)
      << s.groundTruthNote;
  EXPECT_NE(s.groundTruthNote.find("mm away"), std::string::npos) << s.groundTruthNote;
  EXPECT_FALSE(c.picture().landscape.has_value());  // no sphere of another surface's labels

  // An object point still gets its landscape.
  c.model().settings.color = "graspness";
  c.update();
  const std::size_t k = test::bestObjectPoint(c.session().cloud(), "graspness");
  click(c, test::pixelOf(c.view(), c.session().cloud().positions[k]));
  ASSERT_TRUE(c.model().seed.has_value()) << c.model().status;
  EXPECT_TRUE(c.model().seed->groundTruth.has_value()) << c.model().seed->groundTruthNote;
  EXPECT_TRUE(c.picture().landscape.has_value());
}

TEST_F(SeedReach, WithABundleTheTablePointStillShowsThePrediction) {
  app::ViewerOptions o = options(freshRoot("seed_reach_bundle"));
  o.session.grasps = {};
  o.session.bundle = bundle_;
  app::ViewerController c(o);
  const std::size_t i = farTablePoint(c);
  click(c, test::pixelOf(c.view(), c.session().cloud().positions[i]));
  ASSERT_TRUE(c.model().seed.has_value()) << c.model().status;
  EXPECT_FALSE(c.model().seed->groundTruth.has_value());
  EXPECT_NE(c.model().seed->groundTruthNote.find("no ground truth within"), std::string::npos);
  EXPECT_TRUE(c.model().seed->predicted.has_value());
  ASSERT_TRUE(c.picture().landscape.has_value());
  EXPECT_EQ(c.picture().landscape->style.legend->title, "predicted view graspness");
}

}  // namespace
}  // namespace graspscope
