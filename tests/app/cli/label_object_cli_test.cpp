// graspscope: tests/app/cli/label_object_cli_test.cpp — `graspscope label-object` end to end: a
// synthetic scene whose model 2 is taken out and labelled again from its mesh alone scores
// ground truth AP ≥ 95 (labels-to-grasps, then eval); a mesh in millimetres is refused unless
// --scale says so; another object under a taken id is refused.
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>

#include "engine/core/log.h"
#include "io/dataset/eval_results.h"
#include "io/dataset/graspnet_layout.h"
#include "io/dataset/synthetic_dataset.h"
#include "io/formats/mesh_files.h"
#include "tests/support/cli_runner.h"
#include "tests/support/test_paths.h"

namespace graspscope {
namespace {
namespace fs = std::filesystem;
using test::runCli;

io::SynthOptions scene(const fs::path& root) {
  io::SynthOptions o;
  o.out = root.string();
  o.frames = 1;
  o.minObjects = o.maxObjects = 5;
  o.libraryModels = 5;
  o.cameras = {"kinect"};
  o.labelSpacing = 0.02f;
  o.sdf.dim = 60;
  o.seed = 5;
  return o;
}

TEST(LabelObjectCli, AModelLabelledFromItsMeshAloneScoresGroundTruthAsBefore) {
  const fs::path dir = test::freshOutputDir("label_object_scene");
  const fs::path root = dir / "ds";
  Log::setLevel(LogLevel::Quiet);
  io::generateSyntheticDataset(scene(root));
  const io::GraspNetLayout layout(root.string());
  const std::string mesh = (dir / "object.obj").string();
  fs::copy_file(layout.modelObjPath(2), mesh);
  for (const std::string& f : {layout.modelPlyPath(2), layout.modelSdfPath(2),
                               layout.graspLabelPath(2), layout.collisionLabelPath(0)})
    fs::remove(f);
  const auto r = runCli({"label-object", mesh, "--dataset", root.string(), "--id", "2", "--spacing",
                         "0.02", "--sdf-dim", "60"});
  ASSERT_EQ(r.exitCode, 0) << r.output;
  EXPECT_TRUE(test::says(r, "model 002")) << r.output;
  for (const std::string& f : {layout.modelPlyPath(2), layout.modelSdfPath(2)})
    EXPECT_TRUE(fs::exists(f)) << f;
  EXPECT_FALSE(fs::exists(layout.graspLabelPath(2) + ".parts"));
  // Labelled again with the same mesh: nothing to do.
  const auto again = runCli({"label-object", mesh, "--dataset", root.string(), "--id", "2",
                             "--spacing", "0.02", "--sdf-dim", "60"});
  ASSERT_EQ(again.exitCode, 0) << again.output;
  EXPECT_TRUE(test::says(again, "already labelled")) << again.output;
  // The scene's collision labels from the new labels (synth completes what is missing), then
  // ground truth through the evaluator.
  io::generateSyntheticDataset(scene(root));
  const fs::path dump = dir / "gt" / "scene_0000" / "kinect";
  fs::create_directories(dump);
  ASSERT_EQ(runCli({"labels-to-grasps", root.string(), "--frame", "0", "--friction", "1.0", "-o",
                    (dump / "0000.npy").string()})
                .exitCode,
            0);
  const std::string results = (dir / "eval" / "r.json").string();
  const auto e = runCli({"eval", root.string(), "--dump", (dir / "gt").string(), "-o", results});
  ASSERT_EQ(e.exitCode, 0) << e.output;
  const io::EvalRun run = io::readEvalResults(results);
  EXPECT_GE(run.ap, 0.95) << e.output;
}

TEST(LabelObjectCli, RefusesAMeshInMillimetresAndAnotherObjectUnderATakenId) {
  const fs::path dir = test::freshOutputDir("label_object_refusals");
  Mesh cube;
  for (int i = 0; i < 8; ++i)
    cube.vertices.emplace_back((i & 1) ? 30.f : -30.f, (i & 2) ? 20.f : -20.f,
                               (i & 4) ? 40.f : -40.f);  // millimetres: 6 x 4 x 8 cm
  const int f[12][3] = {{0, 2, 1}, {1, 2, 3}, {4, 5, 6}, {5, 7, 6}, {0, 1, 4}, {1, 5, 4},
                        {2, 6, 3}, {3, 6, 7}, {0, 4, 2}, {2, 4, 6}, {1, 3, 5}, {3, 7, 5}};
  for (const auto& t : f)
    cube.triangles.emplace_back(t[0], t[1], t[2]);
  const std::string mm = (dir / "box_mm.obj").string();
  io::writeObj(mm, cube);
  const std::string root = (dir / "ds").string();
  test::expectUserError(runCli({"label-object", mm, "--dataset", root, "--id", "0"}),
                        "an object over 1 m is probably in millimetres; pass --scale 0.001");
  EXPECT_FALSE(fs::exists(dir / "ds" / "models")) << "a refused mesh wrote something";
  const auto ok = runCli({"label-object", mm, "--dataset", root, "--id", "0", "--scale", "0.001",
                          "--spacing", "0.02", "--sdf-dim", "40"});
  ASSERT_EQ(ok.exitCode, 0) << ok.output;
  EXPECT_TRUE(test::says(ok, "0.060 x 0.040 x 0.080 m")) << ok.output;
  // A bigger box under the same id is another object.
  for (auto& v : cube.vertices)
    v *= 1.5f;
  const std::string other = (dir / "bigger.obj").string();
  io::writeObj(other, cube);
  test::expectUserError(
      runCli({"label-object", other, "--dataset", root, "--id", "0", "--scale", "0.001"}),
      "holds another object already");
  test::expectUserError(
      runCli({"label-object", (dir / "none.stl").string(), "--dataset", root, "--id", "1"}),
      "does not exist");
  test::expectUserError(runCli({"label-object", mm, "--dataset", root, "--id", "1000"}),
                        "--id must be a model id 0-999");
}

}  // namespace
}  // namespace graspscope
