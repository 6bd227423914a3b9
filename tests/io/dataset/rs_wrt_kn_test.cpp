// graspscope: tests/io/dataset/rs_wrt_kn_test.cpp — rs_wrt_kn.npy of a dataset filmed with one
// camera.
#include <gtest/gtest.h>

#include <Eigen/LU>

#include "engine/synth/scene_layout.h"
#include "io/dataset/graspnet_layout.h"
#include "io/dataset/synthetic_dataset.h"
#include "tests/support/shared_dataset.h"

namespace graspscope {
namespace {

TEST(RsWrtKn, IsWrittenForAKinectOnlyDatasetAsTheRealSenseSweepInTheKinectFrame) {
  // The shared dataset renders the Kinect only; the RealSense sweep is still defined by the
  // scene (3 cm beside the Kinect's), and graspnetAPI's completeness check wants the file.
  const io::GraspNetLayout layout(test::sharedSyntheticDataset());
  const auto t = io::readTransforms(layout.rsWrtKnPath(0));
  const int frames = layout.frameCount(0, "kinect");
  ASSERT_EQ(static_cast<int>(t.size()), frames);
  const auto kinect = hemisphereTrajectory(frames, {}, 0.0);
  const auto realsense = hemisphereTrajectory(frames, {}, 0.03);
  for (int f = 0; f < frames; ++f) {
    const Eigen::Matrix4d want = kinect[f].inverse() * realsense[f];
    EXPECT_TRUE(t[f].isApprox(want, 1e-6)) << "frame " << f;
    // A rigid transform: rotation orthonormal, last row (0 0 0 1).
    const Eigen::Matrix3d r = t[f].topLeftCorner<3, 3>();
    EXPECT_TRUE((r.transpose() * r).isIdentity(1e-6));
    EXPECT_EQ(t[f].row(3), Eigen::RowVector4d(0, 0, 0, 1));
  }
}

}  // namespace
}  // namespace graspscope
