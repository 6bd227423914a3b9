// graspscope: tests/app/cli/sdf_cli_test.cpp — `graspscope sdf` end to end with every bad input,
// and the textured.sdf that `graspscope synth` writes beside each model.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "engine/geometry/sdf_builder.h"
#include "engine/synth/shapes.h"
#include "io/dataset/graspnet_layout.h"
#include "io/formats/atomic_file.h"
#include "io/formats/mesh_files.h"
#include "io/formats/sdf_file.h"
#include "tests/support/cli_runner.h"
#include "tests/support/shared_dataset.h"
#include "tests/support/test_paths.h"

namespace graspscope {
namespace {
namespace fs = std::filesystem;
using test::runCli;

using test::says;

TEST(SdfCli, WritesTheGridOfAnObjMeshAsBuildSdfComputesIt) {
  const fs::path dir = test::freshOutputDir("sdf_cli_box");
  const Mesh box = makeBox({0.05f, 0.03f, 0.04f});
  const std::string obj = (dir / "box.obj").string(), sdf = (dir / "out" / "box.sdf").string();
  io::writeObj(obj, box);
  const auto r = runCli({"sdf", obj, "-o", sdf, "--dim", "40", "--padding", "3"});
  ASSERT_EQ(r.exitCode, 0) << r.output;
  EXPECT_TRUE(says(r, "40 x 27 x 34")) << r.output;  // 0.05 m over 33 cells: res 1.5152 mm
  const SdfGrid g = io::readSdf(sdf);
  SdfBuildOptions o;
  o.dim = 40;
  o.padding = 3;
  const SdfGrid want = buildSdf(io::readObj(obj), o);
  EXPECT_EQ(g.dims, want.dims);
  EXPECT_EQ(g.values, want.values);  // the same doubles, through the text file
  EXPECT_EQ(g.resolution, want.resolution);
  // Defaults: dim 100, padding 5; an existing output is replaced.
  const auto again = runCli({"sdf", obj, "-o", sdf});
  ASSERT_EQ(again.exitCode, 0) << again.output;
  EXPECT_EQ(io::readSdf(sdf).dims.x(), 100);
  EXPECT_TRUE(says(runCli({"sdf", "--help"}), "--padding"));
}

TEST(SdfCli, BadInputsAreOneLineErrorsThatExitOne) {
  const fs::path dir = test::freshOutputDir("sdf_cli_bad");
  const std::string obj = (dir / "box.obj").string(), out = (dir / "x.sdf").string();
  io::writeObj(obj, makeBox({0.05f, 0.03f, 0.04f}));
  const auto expectError = [&](const std::vector<std::string>& args, const std::string& text) {
    const auto r = runCli(args);
    EXPECT_EQ(r.exitCode, 1) << r.output;
    EXPECT_TRUE(says(r, "error")) << r.output;
    EXPECT_TRUE(says(r, text)) << "wanted '" << text << "' in: " << r.output;
  };
  const std::string missing = (dir / "missing.obj").string();
  expectError({"sdf", missing, "-o", out}, missing + ": no such file");
  const std::string bad = (dir / "bad.obj").string();
  std::ofstream(bad) << "v 0 0 0\nv 1 0 x\nf 1 2 3\n";
  expectError({"sdf", bad, "-o", out}, bad + ": line 2");
  const std::string noFaces = (dir / "points.obj").string();
  std::ofstream(noFaces) << "v 0 0 0\nv 1 0 0\nv 0 1 0\n";
  expectError({"sdf", noFaces, "-o", out}, noFaces + ": OBJ file has no faces");
  const std::string flat = (dir / "point.obj").string();
  std::ofstream(flat) << "v 0 0 0\nv 0 0 0\nv 0 0 0\nf 1 2 3\n";
  expectError({"sdf", flat, "-o", out}, flat + ": the mesh's bounding box is a single point");
  expectError({"sdf", obj, "-o", out, "--dim", "12"}, "--dim must be in 13..1000");
  expectError({"sdf", obj, "-o", out, "--dim", "1001"}, "--dim must be in");
  expectError({"sdf", obj, "-o", out, "--padding", "-1"}, "--padding must be >= 0");
  expectError({"sdf", obj, "-o", obj}, obj + ": is the input mesh");
  expectError({"sdf", obj, "-o", dir.string()}, dir.string() + ": is a folder");
  expectError({"sdf", obj, "-o", "/dev/null"}, "/dev/null: exists and is not a regular file");
  EXPECT_FALSE(fs::exists(out)) << "nothing is written on error";
  EXPECT_TRUE(fs::is_character_file("/dev/null"));
  // A bad option value is CLI11's usage error.
  EXPECT_NE(runCli({"sdf", obj, "-o", out, "--dim", "many"}).exitCode, 0);
}

TEST(SdfCli, SynthWritesAValidSdfBesideEveryModelAndResumesWithoutRewriting) {
  const std::string root = test::sharedSyntheticDataset();
  const io::GraspNetLayout layout(root);
  for (int m = 0; m < 9; ++m) {  // the shared dataset's library: 9 models
    const std::string path = layout.modelSdfPath(m);
    ASSERT_TRUE(fs::exists(path)) << path;
    const SdfGrid g = io::readSdf(path);
    const SdfGrid want = sdfLayout(io::readObj(layout.modelObjPath(m)));
    EXPECT_EQ(g.dims, want.dims) << path;
    EXPECT_EQ(g.origin, want.origin) << path;
    EXPECT_EQ(g.resolution, want.resolution) << path;
  }
  // `graspscope sdf` on a model's textured.obj gives the dataset's file byte for byte.
  const fs::path dir = test::freshOutputDir("sdf_cli_synth");
  const auto r = runCli({"sdf", layout.modelObjPath(2), "-o", (dir / "2.sdf").string()});
  ASSERT_EQ(r.exitCode, 0) << r.output;
  EXPECT_EQ(io::readFileBytes((dir / "2.sdf").string()), io::readFileBytes(layout.modelSdfPath(2)));

  // Resume: a missing or broken SDF is rebuilt, a valid one kept; the labels of a model whose
  // SDF is rebuilt are redone (here to the same bytes, as the SDF comes out the same).
  const fs::path copy = dir / "ds";
  fs::copy(root, copy, fs::copy_options::recursive);
  const io::GraspNetLayout c(copy.string());
  fs::remove(c.modelSdfPath(1));
  std::ofstream(c.modelSdfPath(3), std::ios::trunc) << "2 1 1\n0 0 0\n0.5\n1\n";  // truncated
  const auto before = fs::last_write_time(c.modelSdfPath(4));
  const auto s =
      runCli({"synth", "--out", copy.string(), "--frames", "2", "--camera", "kinect", "--objects",
              "5:5", "--models", "9", "--label-spacing", "0.02", "--seed", "5"});
  ASSERT_EQ(s.exitCode, 0) << s.output;
  EXPECT_TRUE(says(s, "2 model SDFs")) << s.output;
  EXPECT_EQ(io::readFileBytes(c.modelSdfPath(1)), io::readFileBytes(layout.modelSdfPath(1)));
  EXPECT_EQ(io::readFileBytes(c.modelSdfPath(3)), io::readFileBytes(layout.modelSdfPath(3)));
  EXPECT_EQ(fs::last_write_time(c.modelSdfPath(4)), before);
  int relabelled = 0;
  for (int m : {1, 3})
    if (fs::exists(layout.graspLabelPath(m))) {
      EXPECT_EQ(io::readFileBytes(c.graspLabelPath(m)),
                io::readFileBytes(layout.graspLabelPath(m)));
      ++relabelled;
    }
  EXPECT_TRUE(says(s, std::to_string(relabelled) + " grasp label files")) << s.output;
}

}  // namespace
}  // namespace graspscope
