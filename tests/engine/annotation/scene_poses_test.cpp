// graspscope: tests/engine/annotation/scene_poses_test.cpp — placed objects through a sequence:
// a pose set in one frame reaches the others through the camera poses, a refinement stays in
// its frame, undo and redo walk the whole history (a drag's moves are one step), and objects
// drop onto the table where a pixel's ray meets it, resting on it.
#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include "engine/annotation/scene_poses.h"

namespace graspscope {
namespace {

Eigen::Matrix4d at(double x, double y, double z, double turnDeg = 0) {
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  m.topLeftCorner<3, 3>() =
      Eigen::AngleAxisd(turnDeg * M_PI / 180, Eigen::Vector3d::UnitZ()).matrix();
  m.topRightCorner<3, 1>() = Eigen::Vector3d(x, y, z);
  return m;
}

TEST(ScenePoses, OnePoseServesEveryFrameAndARefinementStaysInItsFrame) {
  // Camera 1 sits 10 cm to the right of camera 0, turned 20° (camera 1 → camera 0).
  const std::vector<Eigen::Matrix4d> cameras = {Eigen::Matrix4d::Identity(), at(0.1, 0, 0, 20)};
  ScenePoses s;
  const std::size_t i = s.add(3, at(0, 0, 0.6));
  EXPECT_TRUE(s.poseIn(i, 1, cameras).isApprox(cameras[1].inverse() * at(0, 0, 0.6)));
  // Set from frame 1: the shared pose moves, and frame 0 sees it through the camera poses.
  const Eigen::Matrix4d seenIn1 = at(0.02, 0.01, 0.55, 5);
  s.setPose(i, 1, seenIn1, cameras);
  EXPECT_TRUE(s.poseIn(i, 1, cameras).isApprox(seenIn1));
  EXPECT_TRUE(s.poseIn(i, 0, cameras).isApprox(cameras[1] * seenIn1));
  // A refinement in frame 1 leaves frame 0 where it was.
  const Eigen::Matrix4d before0 = s.poseIn(i, 0, cameras);
  s.setPose(i, 1, at(0.03, 0.01, 0.55, 5), cameras, true);
  EXPECT_TRUE(s.poseIn(i, 1, cameras).isApprox(at(0.03, 0.01, 0.55, 5)));
  EXPECT_TRUE(s.poseIn(i, 0, cameras).isApprox(before0));
  s.clearRefinement(i, 1);
  EXPECT_TRUE(s.poseIn(i, 1, cameras).isApprox(seenIn1));
}

TEST(ScenePoses, UndoAndRedoWalkTheHistoryAndADragIsOneStep) {
  const std::vector<Eigen::Matrix4d> one = {Eigen::Matrix4d::Identity()};
  ScenePoses s;
  EXPECT_FALSE(s.canUndo());
  s.add(1, at(0, 0, 0.5));
  s.add(2, at(0.1, 0, 0.5));
  for (int k = 1; k <= 5; ++k)  // five moves of one drag
    s.setPose(1, 0, at(0.1 + 0.01 * k, 0, 0.5), one, false, k > 1);
  EXPECT_TRUE(s.dirty());
  s.markSaved();
  EXPECT_FALSE(s.dirty());
  ASSERT_TRUE(s.undo());  // the whole drag
  EXPECT_TRUE(s.dirty());
  EXPECT_TRUE(s.objects()[1].toCamera0.isApprox(at(0.1, 0, 0.5)));
  ASSERT_TRUE(s.undo());
  EXPECT_EQ(s.objects().size(), 1u);
  ASSERT_TRUE(s.undo());
  EXPECT_TRUE(s.objects().empty());
  EXPECT_FALSE(s.undo());
  ASSERT_TRUE(s.redo());
  ASSERT_TRUE(s.redo());
  ASSERT_TRUE(s.redo());
  EXPECT_TRUE(s.objects()[1].toCamera0.isApprox(at(0.15, 0, 0.5)));
  EXPECT_FALSE(s.redo());
  s.undo();
  s.remove(0);  // a new change drops what could be redone
  EXPECT_FALSE(s.canRedo());
  EXPECT_EQ(s.objects().size(), 1u);
  EXPECT_EQ(s.objects()[0].modelId, 2);
}

TEST(ScenePoses, ADroppedObjectRestsOnTheTableUnderThePixel) {
  // The table 0.5 m in front of a camera looking straight down at it.
  Eigen::Matrix4d camToTable = Eigen::Matrix4d::Identity();
  camToTable.topLeftCorner<3, 3>() = Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX()).matrix();
  camToTable(2, 3) = 0.5;
  const std::vector<Eigen::Vector3f> cube = {{-0.02f, -0.02f, -0.03f}, {0.02f, 0.02f, 0.03f}};
  Eigen::Matrix4d toCamera;
  ASSERT_TRUE(dropOnTable(cube, Eigen::Matrix3d::Identity(), 420, 240, 600, 600, 320, 240,
                          camToTable, toCamera));
  const Eigen::Matrix4d inTable = camToTable * toCamera;
  EXPECT_NEAR(inTable(2, 3), 0.03, 1e-8);  // its lowest (float) vertex on the table
  // The pixel 100 px right of the centre sees the table 0.5 · 100 / 600 m along x.
  EXPECT_NEAR(inTable(0, 3), 0.5 * 100 / 600, 1e-12);
  EXPECT_NEAR(inTable(1, 3), 0, 1e-12);
  const Eigen::Matrix3d upright = inTable.topLeftCorner<3, 3>();
  EXPECT_TRUE(upright.isIdentity(1e-12));  // as given
  // A ray that never meets the table: the camera turned to look away from it.
  Eigen::Matrix4d away = Eigen::Matrix4d::Identity();
  away(2, 3) = 0.5;  // looking up (+z) from above the table
  EXPECT_FALSE(
      dropOnTable(cube, Eigen::Matrix3d::Identity(), 320, 240, 600, 600, 320, 240, away, toCamera));
}

}  // namespace
}  // namespace graspscope
