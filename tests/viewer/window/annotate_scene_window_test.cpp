// graspscope: tests/viewer/window/annotate_scene_window_test.cpp — annotate-scene's window under
// Xvfb, driven by replays through the window's own input path: a model placed 10° and 1 cm off
// snaps back on the Space key, undo and redo travel the history, Ctrl+S writes the scene; a
// mouse drag of an object slides it on the table as one undo step, Shift+drag turns it about
// the table normal and Ctrl+drag freely; a panel click chooses a
// model and a click on the table drops it there; real X key presses (xdotool) snap and write.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "io/dataset/annotated_scene.h"
#include "io/dataset/dataset_frames.h"
#include "io/dataset/graspnet_layout.h"
#include "io/dataset/scene_pose_file.h"
#include "io/formats/annotation_xml.h"
#include "tests/support/cli_runner.h"
#include "tests/support/test_paths.h"

namespace graspscope {
namespace {
namespace fs = std::filesystem;
using test::runCli;

const std::vector<std::string> kXvfb = {"xvfb-run", "-a", "-s", "-screen 0 1280x800x24"};

struct Scene {
  fs::path dir;
  std::string root;
  std::vector<io::AnnotatedObject> truth;
  PinholeIntrinsics k;
};

// A synthetic scene stripped to what an import leaves (its truth kept aside).
Scene scene(const std::string& name) {
  Scene s;
  s.dir = test::freshOutputDir(name);
  s.root = (s.dir / "ds").string();
  const auto r =
      runCli({"-q", "synth", "--out", s.root, "--frames", "1", "--objects", "3:3", "--camera",
              "kinect", "--models", "5", "--label-spacing", "0.03", "--seed", "5"});
  EXPECT_EQ(r.exitCode, 0) << r.output;
  const io::GraspNetLayout l(s.root);
  s.truth = io::readAnnotations(l.annotationPath(0, "kinect", 0));
  s.k = io::loadDatasetFrame(l, 0, "kinect", 0).intrinsics;
  fs::remove_all(l.cameraDir(0, "kinect") + "/annotations");
  fs::remove_all(l.cameraDir(0, "kinect") + "/label");
  return s;
}

nlohmann::json pose(const Eigen::Matrix4d& m) {
  nlohmann::json a = nlohmann::json::array();
  for (int i = 0; i < 16; ++i)
    a.push_back(m(i / 4, i % 4));
  return a;
}

Eigen::Matrix4d offPose(const Eigen::Matrix4d& truth) {
  Eigen::Matrix4d m = truth;
  m.topLeftCorner<3, 3>() =
      Eigen::AngleAxisd(10 * M_PI / 180, Eigen::Vector3d(1, 2, 0.5).normalized()).matrix() *
      truth.topLeftCorner<3, 3>();
  m.topRightCorner<3, 1>() += Eigen::Vector3d(0.007, -0.007, 0);
  return m;
}

std::string replay(const fs::path& path, const nlohmann::json& actions) {
  std::ofstream(path) << nlohmann::json{{"version", 1}, {"actions", actions}}.dump();
  return path.string();
}

std::vector<PosedObject> saved(const Scene& s) {
  return io::readScenePoses(io::scenePosePath(io::GraspNetLayout(s.root), 0, "kinect"));
}

double metres(const Eigen::Matrix4d& a, const Eigen::Matrix4d& b) {
  return (a.topRightCorner<3, 1>() - b.topRightCorner<3, 1>()).norm();
}

TEST(AnnotateSceneWindow, SpaceSnapsUndoRedoAndCtrlSWritesTheScene) {
  const Scene s = scene("annotate_window_keys");
  const Eigen::Matrix4d truth = s.truth[0].pose();
  const std::string shot = (s.dir / "window.png").string();
  const auto r = runCli(
      {"annotate-scene", s.root, "--scene", "0", "--camera", "kinect", "--hidden", "--replay",
       replay(s.dir / "keys.json",
              {{{"add", {{"model", s.truth[0].objId}, {"pose", pose(offPose(truth))}}}},
               {{"wait", 2}},
               {{"key", "snap"}},
               {{"wait", 2}},
               {{"key", "undo"}},
               {{"key", "redo"}},
               {{"wait", 2}},
               {{"screenshot", shot}},
               {{"key", "write_scene"}},
               {{"wait", 2}},
               {{"quit", true}}})},
      kXvfb);
  ASSERT_EQ(r.exitCode, 0) << r.output;
  const auto objects = saved(s);
  ASSERT_EQ(objects.size(), 1u);
  EXPECT_LT(metres(objects[0].toCamera0, truth), 0.002) << r.output;  // snapped, redone
  EXPECT_TRUE(fs::exists(shot));
  const io::GraspNetLayout l(s.root);
  ASSERT_TRUE(fs::exists(l.annotationPath(0, "kinect", 0))) << r.output;
  EXPECT_TRUE(fs::exists(l.labelPath(0, "kinect", 0)));
}

TEST(AnnotateSceneWindow, ADragSlidesTheObjectOnTheTableAsOneUndoStep) {
  const Scene s = scene("annotate_window_drag");
  const Eigen::Matrix4d truth = s.truth[1].pose();
  const Eigen::Vector3d c = truth.topRightCorner<3, 1>();
  // The window opens in the sensor's own view at the capture's size: pixels are the sensor's.
  const double u = s.k.fx * c.x() / c.z() + s.k.cx, v = s.k.fy * c.y() / c.z() + s.k.cy;
  const auto run = [&](bool undo) {
    nlohmann::json actions = {{{"add", {{"model", s.truth[1].objId}, {"pose", pose(truth)}}}},
                              {{"wait", 2}},
                              {{"drag", {{"from", {u, v}}, {"to", {u + 60, v}}, {"steps", 6}}}},
                              {{"wait", 2}}};
    if (undo) actions.push_back({{"key", "undo"}});
    actions.push_back({{"wait", 2}});
    actions.push_back({{"quit", true}});
    fs::remove(io::scenePosePath(io::GraspNetLayout(s.root), 0, "kinect"));
    return runCli({"annotate-scene", s.root, "--scene", "0", "--camera", "kinect", "--width",
                   "1280", "--height", "720", "--hidden", "--replay",
                   replay(s.dir / (undo ? "undo.json" : "drag.json"), actions)},
                  kXvfb);
  };
  auto r = run(false);
  ASSERT_EQ(r.exitCode, 0) << r.output;
  auto objects = saved(s);
  ASSERT_EQ(objects.size(), 1u);
  const Eigen::Matrix4d camToTable =
      io::readSceneCamera(io::GraspNetLayout(s.root), 0, "kinect").cam0ToTable;
  const Eigen::Vector4d moved = camToTable * objects[0].toCamera0.col(3),
                        before = camToTable * truth.col(3);
  EXPECT_GT((moved - before).head<2>().norm(), 0.02) << "the drag did not slide it";
  EXPECT_NEAR(moved.z(), before.z(), 1e-6) << "a slide stays on the table";
  const Eigen::Matrix3d turned = objects[0].toCamera0.topLeftCorner<3, 3>();
  EXPECT_TRUE(turned.isApprox(truth.topLeftCorner<3, 3>(), 1e-9)) << "a slide does not turn it";
  r = run(true);  // the whole drag is one step: one undo puts it back
  ASSERT_EQ(r.exitCode, 0) << r.output;
  objects = saved(s);
  ASSERT_EQ(objects.size(), 1u);
  EXPECT_LT(metres(objects[0].toCamera0, truth), 1e-9);
}

TEST(AnnotateSceneWindow, ShiftDragTurnsAboutTheTableNormalAndCtrlDragTurnsFreely) {
  const Scene s = scene("annotate_window_turns");
  const Eigen::Matrix4d truth = s.truth[1].pose();
  const Eigen::Vector3d c = truth.topRightCorner<3, 1>();
  const double u = s.k.fx * c.x() / c.z() + s.k.cx, v = s.k.fy * c.y() / c.z() + s.k.cy;
  const Eigen::Matrix4d camToTable =
      io::readSceneCamera(io::GraspNetLayout(s.root), 0, "kinect").cam0ToTable;
  for (const char* held : {"shift", "control"}) {
    SCOPED_TRACE(held);
    fs::remove(io::scenePosePath(io::GraspNetLayout(s.root), 0, "kinect"));
    const auto r = runCli(
        {"annotate-scene", s.root, "--scene", "0", "--camera", "kinect", "--width", "1280",
         "--height", "720", "--hidden", "--replay",
         replay(
             s.dir / (std::string(held) + ".json"),
             {{{"add", {{"model", s.truth[1].objId}, {"pose", pose(truth)}}}},
              {{"wait", 2}},
              {{"drag", {{"from", {u, v}}, {"to", {u + 80, v + 40}}, {"steps", 6}, {held, true}}}},
              {{"wait", 2}},
              {{"quit", true}}})},
        kXvfb);
    ASSERT_EQ(r.exitCode, 0) << r.output;
    const auto objects = saved(s);
    ASSERT_EQ(objects.size(), 1u);
    const Eigen::Matrix4d a = camToTable * objects[0].toCamera0, b = camToTable * truth;
    EXPECT_LT((a.col(3) - b.col(3)).norm(), 1e-9) << "a turn keeps the object's centre";
    const Eigen::AngleAxisd turn(
        Eigen::Matrix3d(a.topLeftCorner<3, 3>() * b.topLeftCorner<3, 3>().transpose()));
    EXPECT_GT(turn.angle(), 0.1) << "the drag did not turn it";
    if (std::string(held) == "shift") {  // about the table's normal only
      EXPECT_GT(std::abs(turn.axis().z()), 1 - 1e-9);
    } else {  // a vertical drag tilts it too
      EXPECT_LT(std::abs(turn.axis().z()), 0.999);
    }
  }
}

TEST(AnnotateSceneWindow, APanelClickChoosesAModelAndATableClickDropsIt) {
  const Scene s = scene("annotate_window_drop");
  const std::string layout = (s.dir / "layout.json").string();
  const auto open = [&](const nlohmann::json& actions, const std::string& name) {
    return runCli(
        {"annotate-scene", s.root, "--scene", "0", "--camera", "kinect", "--width", "1280",
         "--height", "720", "--hidden", "--replay", replay(s.dir / name, actions)},
        kXvfb);
  };
  auto r = open({{{"wait", 2}}, {{"save_layout", layout}}, {{"quit", true}}}, "where.json");
  ASSERT_EQ(r.exitCode, 0) << r.output;
  std::ifstream in(layout);
  const nlohmann::json buttons = nlohmann::json::parse(in).at("buttons");
  const std::string row = [&] {
    char b[32];
    std::snprintf(b, sizeof b, "model %d", s.truth[2].objId);
    return std::string(b);
  }();
  ASSERT_TRUE(buttons.contains(row)) << buttons.dump();
  const auto& rect = buttons.at(row);
  const double bx = rect[0].get<double>() + rect[2].get<double>() / 2,
               by = rect[1].get<double>() + rect[3].get<double>() / 2;
  // A table pixel: below the middle of the picture, right of the panel.
  const double u = 900, v = 600;
  r = open({{{"wait", 2}},
            {{"click", {bx, by}}},
            {{"wait", 2}},
            {{"click", {u, v}}},
            {{"wait", 2}},
            {{"quit", true}}},
           "drop.json");
  ASSERT_EQ(r.exitCode, 0) << r.output;
  const auto objects = saved(s);
  ASSERT_EQ(objects.size(), 1u) << r.output;
  EXPECT_EQ(objects[0].modelId, s.truth[2].objId);
  // Where the pixel's ray meets the table (z = 0 of the table frame).
  const Eigen::Matrix4d camToTable =
      io::readSceneCamera(io::GraspNetLayout(s.root), 0, "kinect").cam0ToTable;
  const Eigen::Vector3d dir = camToTable.topLeftCorner<3, 3>() *
                              Eigen::Vector3d((u - s.k.cx) / s.k.fx, (v - s.k.cy) / s.k.fy, 1);
  const Eigen::Vector3d eye = camToTable.topRightCorner<3, 1>();
  const Eigen::Vector3d hit = eye - eye.z() / dir.z() * dir;
  const Eigen::Vector4d placed = camToTable * objects[0].toCamera0.col(3);
  EXPECT_LT((placed.head<2>() - hit.head<2>()).norm(), 0.001);
}

TEST(AnnotateSceneWindow, RealXKeysSnapAndWriteTheScene) {
  ASSERT_EQ(std::system("command -v xdotool > /dev/null"), 0)
      << "xdotool is missing: scripts/setup.sh installs it";
  const Scene s = scene("annotate_window_x_keys");
  const Eigen::Matrix4d truth = s.truth[0].pose();
  const std::string ready = (s.dir / "ready.json").string();
  // The replay only places the object and says it is ready; the keys come from X (XTest).
  const std::string r0 =
      replay(s.dir / "place.json",
             {{{"add", {{"model", s.truth[0].objId}, {"pose", pose(offPose(truth))}}}},
              {{"wait", 2}},
              {{"save_layout", ready}}});
  const std::string script = (s.dir / "x_keys.sh").string();
  std::ofstream(script) << "set -u\n"
                        << "\"$@\" & app=$!\n"
                        << "for i in $(seq 600); do [ -s '" << ready
                        << "' ] && break; sleep 0.1; done\n"
                        << "win=$(xdotool search --sync --name annotate-scene | head -1)\n"
                        << "xdotool windowactivate --sync $win 2>/dev/null || true\n"
                        << "xdotool windowfocus --sync $win 2>/dev/null || true\n"
                        << "xdotool mousemove --window $win 900 600; sleep 0.3\n"
                        << "xdotool key space; sleep 1\n"
                        << "xdotool key ctrl+s; sleep 2\n"
                        << "xdotool key ctrl+q\n"
                        << "for i in $(seq 100); do kill -0 $app 2>/dev/null || break; sleep 0.1; "
                           "done\n"
                        << "kill $app 2>/dev/null; wait $app\n";
  const auto r =
      runCli({"annotate-scene", s.root, "--scene", "0", "--camera", "kinect", "--replay", r0},
             {"xvfb-run", "-a", "-s", "-screen 0 1280x800x24", "bash", script});
  ASSERT_EQ(r.exitCode, 0) << r.output;
  const auto objects = saved(s);
  ASSERT_EQ(objects.size(), 1u) << r.output;
  EXPECT_LT(metres(objects[0].toCamera0, truth), 0.002) << "Space did not snap\n" << r.output;
  EXPECT_TRUE(fs::exists(io::GraspNetLayout(s.root).annotationPath(0, "kinect", 0)))
      << "Ctrl+S did not write the scene\n"
      << r.output;
}

}  // namespace
}  // namespace graspscope
