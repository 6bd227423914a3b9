// graspscope: tests/app/controller/viewer_fixture.h — a small synthetic dataset with grasps and a
// prediction bundle, shared by the viewer's tests (generated once per test program).
#pragma once

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "app/controller/viewer_controller.h"

namespace graspscope::test {

class ViewerDataset : public ::testing::Test {
 protected:
  static void SetUpTestSuite();
  static void TearDownTestSuite();

  /// A fresh copy of the dataset root for one test (sidecars are written into it).
  std::string freshRoot(const std::string& name) const;
  /// Options that open frame 0 of `root` with its ground-truth grasps.
  app::ViewerOptions options(const std::string& root) const;

  static std::filesystem::path* dir_;
  static std::string grasps_;  ///< GT grasps of frame 0 (.npy)
  static std::string bundle_;  ///< a bundle on frame 0's masked cloud
};

/// The pixel where a world point shows in `view` (it must be in front of the camera).
Eigen::Vector2d pixelOf(const ViewSpec& view, const Eigen::Vector3f& point);

/// Index of an object point (label > 0) with the largest value of `field`.
std::size_t bestObjectPoint(const PointCloud& cloud, const std::string& field);

}  // namespace graspscope::test
