// graspscope: tests/app/cli/annotate_scene_cli_test.cpp — `graspscope annotate-scene` end to
// end on a synthetic scene whose poses are known: its annotations, labels and collision labels
// removed, a script drops every object on the table, places it 1 cm and 10° off its true pose
// and snaps it; the recovered poses are within 2 mm and 1° of the truth (modulo a symmetric
// object's turn about its axis) in both frames, the written label images agree with the
// original on ≥ 99 % of object pixels, and the collision labels and ground-truth AP match.
// Bad scripts and scenes are refused by name before anything is written; poses under the
// table or inside another object are written but flagged.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "engine/core/log.h"
#include "engine/synth/object_library.h"
#include "io/dataset/dataset_frames.h"
#include "io/dataset/eval_results.h"
#include "io/dataset/graspnet_layout.h"
#include "io/dataset/synthetic_dataset.h"
#include "io/formats/annotation_xml.h"
#include "io/formats/npz.h"
#include "io/formats/png_io.h"
#include "tests/support/cli_runner.h"
#include "tests/support/test_paths.h"

namespace graspscope {
namespace {
namespace fs = std::filesystem;
using test::runCli;

io::SynthOptions sceneOptions(const fs::path& root) {
  io::SynthOptions o;
  o.out = root.string();
  o.frames = 2;
  o.minObjects = o.maxObjects = 5;
  o.libraryModels = 8;
  o.cameras = {"kinect"};
  o.labelSpacing = 0.02f;
  o.sdf.dim = 60;
  o.seed = 5;
  return o;
}

nlohmann::json poseJson(const Eigen::Matrix4d& m) {
  nlohmann::json a = nlohmann::json::array();
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c)
      a.push_back(m(r, c));
  return a;
}

bool symmetric(ShapeKind k) {
  return k == ShapeKind::Cylinder || k == ShapeKind::Sphere || k == ShapeKind::Capsule ||
         k == ShapeKind::Cone || k == ShapeKind::Torus || k == ShapeKind::Bottle;
}

// The truth scene and a copy stripped to what a capture import leaves.
struct Scenes {
  fs::path dir, truth, work;
};

// Made per test (ctest runs the tests of this file at once, each in its own process).
Scenes scenes(const std::string& name) {
  {
    Scenes s;
    s.dir = test::freshOutputDir(name);
    s.truth = s.dir / "truth";
    s.work = s.dir / "work";
    Log::setLevel(LogLevel::Quiet);
    io::generateSyntheticDataset(sceneOptions(s.truth));
    fs::copy(s.truth, s.work, fs::copy_options::recursive);
    const io::GraspNetLayout w(s.work.string());
    const std::string cam = w.cameraDir(0, "kinect");
    fs::remove_all(cam + "/annotations");
    fs::remove_all(cam + "/label");
    fs::remove_all(fs::path(w.collisionLabelPath(0)).parent_path());
    fs::remove(w.objectIdListPath(0));
    for (int f = 0; f < 2; ++f) {
      const RgbdFrame frame = io::loadDatasetFrame(w, 0, "kinect", f);
      io::writeMeta(w.metaPath(0, "kinect", f), frame.intrinsics, frame.factorDepth, {}, {});
    }
    return s;
  }
}

std::string writeScript(const fs::path& path, const nlohmann::json& actions) {
  std::ofstream(path) << nlohmann::json{{"version", 1}, {"actions", actions}}.dump(1);
  return path.string();
}

TEST(AnnotateSceneCli, ASyntheticSceneIsRecoveredFromPosesOneCentimetreAndTenDegreesOff) {
  const Scenes s = scenes("annotate_scene");
  const io::GraspNetLayout truth(s.truth.string()), work(s.work.string());
  const auto objects = io::readAnnotations(truth.annotationPath(0, "kinect", 0));
  const RgbdFrame frame0 = io::loadDatasetFrame(truth, 0, "kinect", 0);
  const auto& k = frame0.intrinsics;
  nlohmann::json actions = nlohmann::json::array();
  for (std::size_t i = 0; i < objects.size(); ++i) {
    const Eigen::Matrix4d pose = objects[i].pose();
    const Eigen::Vector3d c = pose.topRightCorner<3, 1>();
    actions.push_back({{"add",
                        {{"model", objects[i].objId},
                         {"pixel", {k.fx * c.x() / c.z() + k.cx, k.fy * c.y() / c.z() + k.cy}}}}});
    // The user's placement: 10° about an axis that changes with the object, 1 cm aside.
    const Eigen::Vector3d axis = Eigen::Vector3d(1.0 + i, 2.0 - i, 0.5 * i + 1).normalized();
    Eigen::Matrix4d start = pose;
    start.topLeftCorner<3, 3>() =
        Eigen::AngleAxisd(10 * M_PI / 180, axis).matrix() * pose.topLeftCorner<3, 3>();
    start.topRightCorner<3, 1>() += 0.01 * Eigen::Vector3d(-axis.y(), axis.x(), 0).normalized();
    actions.push_back({{"set_pose", poseJson(start)}});
    actions.push_back({{"snap", true}});
  }
  actions.push_back({{"undo", true}});  // the last snap undone and redone
  actions.push_back({{"redo", true}});
  actions.push_back({{"write_scene", true}});
  const auto r = runCli({"annotate-scene", s.work.string(), "--scene", "0", "--camera", "kinect",
                         "--script", writeScript(s.dir / "recover.json", actions)});
  ASSERT_EQ(r.exitCode, 0) << r.output;
  EXPECT_TRUE(test::says(r, "write_scene: 2 frame(s), 5 objects")) << r.output;
  EXPECT_TRUE(test::says(r, "; 0 pose(s) flagged")) << r.output;

  const auto library = makeObjectLibrary(8, 5);
  for (int f = 0; f < 2; ++f) {
    SCOPED_TRACE("frame " + std::to_string(f));
    const auto want = io::readAnnotations(truth.annotationPath(0, "kinect", f));
    const auto got = io::readAnnotations(work.annotationPath(0, "kinect", f));
    ASSERT_EQ(got.size(), want.size());
    for (std::size_t i = 0; i < want.size(); ++i) {
      SCOPED_TRACE("object " + std::to_string(i));
      EXPECT_EQ(got[i].objId, want[i].objId);
      const Eigen::Matrix4d a = got[i].pose(), b = want[i].pose();
      EXPECT_LT((a.topRightCorner<3, 1>() - b.topRightCorner<3, 1>()).norm(), 0.002);
      const ShapeKind kind = library[static_cast<std::size_t>(want[i].objId)].kind;
      double degrees;
      if (kind == ShapeKind::Sphere) {
        degrees = 0;
      } else if (symmetric(kind)) {  // the tilt of the axis; its turn is not seen
        const Eigen::Vector3d za = a.block<3, 1>(0, 2), zb = b.block<3, 1>(0, 2);
        degrees = std::acos(std::clamp(za.dot(zb), -1.0, 1.0)) * 180 / M_PI;
      } else {
        degrees = Eigen::AngleAxisd(Eigen::Matrix3d(a.topLeftCorner<3, 3>() *
                                                    b.topLeftCorner<3, 3>().transpose()))
                      .angle() *
                  180 / M_PI;
      }
      EXPECT_LT(degrees, 1.0);
    }
    const auto l0 = io::readPng(truth.labelPath(0, "kinect", f)).data8;
    const auto l1 = io::readPng(work.labelPath(0, "kinect", f)).data8;
    std::size_t objectPixels = 0, agree = 0;
    for (std::size_t i = 0; i < l0.size(); ++i)
      if (l0[i]) {
        ++objectPixels;
        agree += l1[i] == l0[i] ? 1 : 0;
      }
    EXPECT_GE(double(agree), 0.99 * double(objectPixels)) << agree << " of " << objectPixels;
    const RgbdFrame meta = io::loadDatasetFrame(work, 0, "kinect", f);
    EXPECT_EQ(meta.clsIndexes.size(), 5u);
  }
  EXPECT_EQ(io::readObjectIdList(work.objectIdListPath(0)),
            io::readObjectIdList(truth.objectIdListPath(0)));
  // Collision labels: the same shapes, nearly every grasp the same.
  const io::NpzReader c0(truth.collisionLabelPath(0)), c1(work.collisionLabelPath(0));
  ASSERT_EQ(c0.names(), c1.names());
  std::size_t grasps = 0, same = 0;
  for (const auto& name : c0.names()) {
    const auto a = c0.read(name), b = c1.read(name);
    ASSERT_EQ(a.shape, b.shape) << name;
    for (std::size_t i = 0; i < a.bytes.size(); ++i) {
      ++grasps;
      same += (a.bytes[i] != 0) == (b.bytes[i] != 0) ? 1 : 0;
    }
  }
  EXPECT_GE(double(same), 0.98 * double(grasps)) << same << " of " << grasps;
  std::printf("collision labels agree on %zu of %zu grasps\n", same, grasps);
  // Ground-truth AP of both scenes.
  double ap[2];
  for (int d = 0; d < 2; ++d) {
    const fs::path root = d ? s.work : s.truth;
    const fs::path gt = s.dir / ("gt" + std::to_string(d));
    const fs::path dump = gt / "scene_0000" / "kinect";
    fs::create_directories(dump);
    for (int f = 0; f < 2; ++f)
      ASSERT_EQ(
          runCli({"labels-to-grasps", root.string(), "--frame", std::to_string(f), "--friction",
                  "1.0", "-o", (dump / ("000" + std::to_string(f) + ".npy")).string()})
              .exitCode,
          0);
    const std::string results = (s.dir / ("r" + std::to_string(d) + ".json")).string();
    const auto e = runCli({"eval", root.string(), "--dump", gt.string(), "-o", results});
    ASSERT_EQ(e.exitCode, 0) << e.output;
    ap[d] = io::readEvalResults(results).ap;
  }
  std::printf("ground-truth AP: original %.4f, rewritten %.4f\n", ap[0], ap[1]);
  // The scene reads like a published one: its ground-truth graspness too.
  const auto g = runCli({"graspness", s.work.string(), "--scenes", "0", "--camera", "kinect"});
  EXPECT_EQ(g.exitCode, 0) << g.output;
  EXPECT_NEAR(ap[1], ap[0], 0.01);
}

TEST(AnnotateSceneCli, BadScriptsAndScenesAreRefusedAndOddPosesFlagged) {
  const Scenes s = scenes("annotate_scene_bad");
  const fs::path dir = test::freshOutputDir("annotate_scene_refusals");
  const fs::path root = dir / "ds";
  fs::copy(s.work, root, fs::copy_options::recursive);
  const io::GraspNetLayout layout(root.string());
  const std::string doc = layout.cameraDir(0, "kinect") + "/pose_annotation.json";
  fs::remove(doc);
  fs::remove_all(layout.cameraDir(0, "kinect") + "/annotations");
  const auto run = [&](const nlohmann::json& actions, const std::string& name) {
    return runCli({"annotate-scene", root.string(), "--scene", "0", "--camera", "kinect",
                   "--script", writeScript(dir / name, actions)});
  };
  // A typo late in the script stops it before the first action runs: no document appears.
  test::expectUserError(
      run({{{"add", {{"model", 0}, {"pixel", {640, 360}}}}}, {{"snapp", true}}}, "typo.json"),
      "action 1: unknown action \"snapp\"");
  EXPECT_FALSE(fs::exists(doc));
  test::expectUserError(run({{{"add", {{"model", 99}, {"pixel", {640, 360}}}}}}, "missing.json"),
                        "models/099/textured.obj: missing");
  test::expectUserError(run({{{"add", {{"model", 0}, {"pixel", {640, -3}}}}}}, "off.json"),
                        "pixel (640, -3) is outside the 1280x720 image");
  test::expectUserError(run({{{"snap", true}}}, "nothing.json"), "no object is selected");
  test::expectUserError(run({{{"set_pose", nlohmann::json::array({1, 2, 3})}}}, "short.json"),
                        "set_pose needs 16 numbers");
  test::expectUserError(run({{{"write_scene", true}}}, "empty.json"), "no objects are posed");
  test::expectUserError(run({{{"frame", 7}}}, "frame.json"), "the scene has frames 0-1");
  // The truth scene's own annotations are not replaced.
  test::expectUserError(runCli({"annotate-scene", s.truth.string(), "--scene", "0", "--camera",
                                "kinect", "--script", (dir / "empty.json").string()}),
                        "was not written by annotate-scene");
  // Under the table and inside another: written, flagged.
  const auto objects =
      io::readAnnotations(io::GraspNetLayout(s.truth.string()).annotationPath(0, "kinect", 0));
  Eigen::Matrix4d sunk = objects[0].pose();
  const auto camToTable = io::readTransform(layout.cam0WrtTablePath(0, "kinect"));
  const Eigen::Vector3d down = -camToTable.inverse().block<3, 1>(0, 2);
  sunk.topRightCorner<3, 1>() += 0.03 * down;
  const auto r = run({{{"add", {{"model", objects[0].objId}, {"pose", poseJson(sunk)}}}},
                      {{"add", {{"model", objects[1].objId}, {"pose", poseJson(sunk)}}}},
                      {{"write_scene", {{"collision_labels", false}}}}},
                     "odd.json");
  ASSERT_EQ(r.exitCode, 0) << r.output;
  EXPECT_TRUE(test::says(r, "mm under the table")) << r.output;
  EXPECT_TRUE(test::says(r, "inside object")) << r.output;
  EXPECT_TRUE(fs::exists(layout.annotationPath(0, "kinect", 1)));
}

}  // namespace
}  // namespace graspscope
