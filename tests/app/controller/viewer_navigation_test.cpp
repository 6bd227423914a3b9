// graspscope: tests/app/controller/viewer_navigation_test.cpp — grasps that belong to a frame (a
// single file is dropped on another frame, a dump folder follows the frame), and the camera limits
// a person meets first: R restores the opening view, the wheel cannot shrink the scene to a
// thumbnail, and a cursor that leaves the picture reports no point.
#include <gtest/gtest.h>

#include <filesystem>

#include "io/dataset/dataset_grasps.h"
#include "io/dataset/eval_dataset.h"
#include "io/formats/grasp_files.h"
#include "tests/app/controller/viewer_fixture.h"

namespace graspscope {
namespace {
namespace fs = std::filesystem;
using test::pixelOf;

InputEvent event(InputEvent::Kind kind, const Eigen::Vector2d& at = {0, 0}) {
  InputEvent e;
  e.kind = kind;
  e.pixel = at;
  return e;
}

void pressKey(app::ViewerController& c, ViewerKey k) {
  InputEvent e = event(InputEvent::Kind::Key);
  e.key = k;
  c.handle(e);
  c.update();
}

class ViewerNavigation : public test::ViewerDataset {};

TEST_F(ViewerNavigation, ASingleGraspFileIsDroppedWithANoticeOnAnotherFrame) {
  app::ViewerController c(options(freshRoot("single_grasps")));
  ASSERT_FALSE(c.picture().shownGrasps.empty());
  EXPECT_TRUE(c.model().graspsNotice.empty());
  pressKey(c, ViewerKey::NextFrame);
  ASSERT_EQ(c.session().frame(), 1);
  EXPECT_TRUE(c.picture().shownGrasps.empty()) << "frame 0's grippers float over frame 1";
  EXPECT_TRUE(c.model().graspList.empty());
  EXPECT_NE(c.model().graspsNotice.find("belong to frame 0"), std::string::npos)
      << c.model().graspsNotice;
  EXPECT_NE(c.model().status.find("belong to frame 0"), std::string::npos) << c.model().status;
  pressKey(c, ViewerKey::PreviousFrame);  // their own frame shows them again
  EXPECT_FALSE(c.picture().shownGrasps.empty());
  EXPECT_TRUE(c.model().graspsNotice.empty());
}

TEST_F(ViewerNavigation, ADumpFolderFollowsTheFrame) {
  const std::string root = freshRoot("dump_grasps");
  const io::GraspNetLayout layout(root);
  const std::string dump = (fs::path(root) / "dump").string();
  std::vector<GraspGroup> frames;
  for (int f = 0; f < 2; ++f) {
    frames.push_back(io::loadFrameGrasps(layout, 0, "kinect", f));
    ASSERT_FALSE(frames.back().empty());
    const std::string file = io::dumpPath(dump, 0, "kinect", f);
    fs::create_directories(fs::path(file).parent_path());
    io::writeGraspGroup(file, frames.back());
  }
  ASSERT_FALSE(frames[0][0].translation.isApprox(frames[1][0].translation))
      << "the test needs frames whose grasps differ";
  app::ViewerOptions o = options(root);
  o.session.grasps = dump;
  app::ViewerController c(o);
  EXPECT_EQ(c.model().grasps, frames[0].size());
  pressKey(c, ViewerKey::NextFrame);
  ASSERT_EQ(c.session().frame(), 1);
  EXPECT_EQ(c.model().grasps, frames[1].size());
  ASSERT_FALSE(c.picture().shownGrasps.empty());
  EXPECT_TRUE(c.model().graspsNotice.empty()) << c.model().graspsNotice;
  EXPECT_TRUE(c.session().grasps()[0].translation.isApprox(frames[1][0].translation));
  // A frame the dump lacks: no grasps, and the window says which file is missing.
  fs::remove(io::dumpPath(dump, 0, "kinect", 0));
  pressKey(c, ViewerKey::PreviousFrame);
  ASSERT_EQ(c.session().frame(), 0);
  EXPECT_EQ(c.model().grasps, 0u);
  EXPECT_TRUE(c.picture().shownGrasps.empty());
  EXPECT_NE(c.model().graspsNotice.find("0000.npy"), std::string::npos) << c.model().graspsNotice;
}

TEST_F(ViewerNavigation, ResetRestoresExactlyTheOpeningView) {
  app::ViewerController c(options(freshRoot("reset")));
  const ViewSpec opening = c.view();
  c.handle(event(InputEvent::Kind::Press, {320, 180}));
  c.handle(event(InputEvent::Kind::Move, {400, 220}));
  c.handle(event(InputEvent::Kind::Release, {400, 220}));
  InputEvent wheel = event(InputEvent::Kind::Scroll, {100, 100});
  wheel.scrollSteps = 3;
  c.handle(wheel);
  ASSERT_FALSE(c.view() == opening);
  pressKey(c, ViewerKey::ResetCamera);
  EXPECT_TRUE(c.view() == opening) << "R gave another view than the opening one";
  c.model().requests.resetCamera = true;  // the panel's "reset (R)" button
  c.update();
  EXPECT_TRUE(c.view() == opening);
}

TEST_F(ViewerNavigation, TheWheelKeepsTheSceneLargerThanAThumbnail) {
  app::ViewerController c(options(freshRoot("zoom")));
  const OrientedBox box = c.session().sceneBox();
  InputEvent wheel = event(InputEvent::Kind::Scroll, {320, 180});
  wheel.scrollSteps = -20;
  c.handle(wheel);
  c.handle(wheel);
  // The scene sphere's projected radius, from its distance and the vertical field of view.
  const ViewSpec v = c.view();
  const double depth = (box.center.cast<double>() - v.eye).norm();
  const double focal =
      v.intrinsics ? v.intrinsics->fy : 0.5 * v.height / std::tan(0.5 * v.fovYDeg * M_PI / 180);
  const double radiusPx = focal * double(box.radius()) / depth;
  EXPECT_GT(radiusPx, v.height / 8.0) << "the scene became a thumbnail";
  wheel.scrollSteps = 60;  // and the other way it stops before flying through everything
  c.handle(wheel);
  EXPECT_GT(c.camera().distance, 0.005 * double(box.radius()));
}

TEST_F(ViewerNavigation, LeavingThePictureClearsTheHover) {
  app::ViewerOptions o = options(freshRoot("hover"));
  o.session.grasps.clear();
  app::ViewerController c(o);
  const std::size_t i = test::bestObjectPoint(c.session().cloud(), "depth");
  c.handle(event(InputEvent::Kind::Move, pixelOf(c.view(), c.session().cloud().positions[i])));
  ASSERT_TRUE(c.model().hover.has_value());
  c.handle(event(InputEvent::Kind::Leave));  // the window sends it when a panel is under it
  EXPECT_FALSE(c.model().hover.has_value());
  EXPECT_FALSE(c.model().cursor.has_value());
}

}  // namespace
}  // namespace graspscope
