// graspscope: tests/app/cli/graspness_parameters_test.cpp — `graspness` and `labels-to-grasps`
// refuse parameters that would write nonsense (friction outside (0, 1.2], an unknown camera) before
// they write anything, since renders read graspness files as the ground truth.
#include <gtest/gtest.h>

#include <filesystem>

#include "tests/support/cli_runner.h"
#include "tests/support/shared_dataset.h"
#include "tests/support/test_paths.h"

namespace graspscope {
namespace {
namespace fs = std::filesystem;
using test::runCli;
using test::says;

fs::path datasetCopy(const std::string& name) {
  return test::sharedSyntheticDatasetCopy(name);
}

TEST(GraspnessParameters, FrictionOutsideTheLabelledRangeIsRefusedBeforeAnyWrite) {
  const fs::path root = datasetCopy("graspness_friction");
  for (const char* friction : {"-1", "0", "1.5", "nan", "inf"}) {
    SCOPED_TRACE(friction);
    const test::CliResult r = runCli({"graspness", root.string(), "--friction", friction});
    EXPECT_EQ(r.exitCode, 1) << r.output;
    EXPECT_TRUE(says(r, "--friction must be in (0, 1.2]")) << r.output;
    EXPECT_FALSE(fs::exists(root / "graspness")) << "a refused run wrote graspness files";
  }
  const test::CliResult camera = runCli({"graspness", root.string(), "--camera", "kinnect"});
  EXPECT_EQ(camera.exitCode, 1) << camera.output;
  EXPECT_TRUE(says(camera, "--camera must be kinect or realsense")) << camera.output;
  EXPECT_FALSE(fs::exists(root / "graspness"));
  // The edge of the range is accepted and writes.
  const test::CliResult ok =
      runCli({"graspness", root.string(), "--friction", "1.2", "--frames", "0"});
  EXPECT_EQ(ok.exitCode, 0) << ok.output;
  EXPECT_TRUE(fs::exists(root / "graspness" / "scene_0000" / "kinect" / "0000.npy"));
}

TEST(GraspnessParameters, LabelsToGraspsRefusesFrictionOutsideTheRange) {
  const fs::path root = datasetCopy("labels_to_grasps_friction");
  const fs::path out = root.parent_path() / "g.npy";
  const test::CliResult r =
      runCli({"labels-to-grasps", root.string(), "--friction", "-1", "-o", out.string()});
  EXPECT_EQ(r.exitCode, 1) << r.output;
  EXPECT_TRUE(says(r, "--friction must be in (0, 1.2]")) << r.output;
  EXPECT_FALSE(fs::exists(out));
}

}  // namespace
}  // namespace graspscope
