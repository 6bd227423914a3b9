// graspscope: tests/app/cli/import_capture_cli_test.cpp — `graspscope import-capture` end to
// end: a rendered two-frame sequence imports to its own pixels, camera poses and table frame; a
// depth in metres (float .npy) or in quarter millimetres gives the same millimetres; the real
// Kinect frame imports and detect runs on the imported scene; every bad input is refused by
// name, exit 1, with nothing written into the dataset.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <filesystem>
#include <fstream>
#include <set>

#include "engine/core/log.h"
#include "io/dataset/dataset_frames.h"
#include "io/dataset/graspnet_layout.h"
#include "io/dataset/synthetic_dataset.h"
#include "io/formats/atomic_file.h"
#include "io/formats/npy.h"
#include "io/formats/png_io.h"
#include "tests/support/cli_runner.h"
#include "tests/support/test_paths.h"

namespace graspscope {
namespace {
namespace fs = std::filesystem;
using test::runCli;

// A rendered scene of two Kinect frames (no labels: the capture is all import-capture sees).
struct Capture {
  fs::path dir;
  io::GraspNetLayout source{""};
  std::string k;  ///< intrinsics JSON
  std::string color(int f) const { return source.rgbPath(0, "kinect", f); }
  std::string depth(int f) const { return source.depthPath(0, "kinect", f); }
};

// Made per test: ctest runs this file's tests at once, each in its own process.
Capture capture(const std::string& name) {
  {
    Capture c;
    c.dir = test::freshOutputDir(name);
    io::SynthOptions o;
    o.out = (c.dir / "rendered").string();
    o.frames = 2;
    o.minObjects = o.maxObjects = 4;
    o.libraryModels = 4;
    o.cameras = {"kinect"};
    o.labelsWanted = false;
    o.seed = 9;
    Log::setLevel(LogLevel::Quiet);
    io::generateSyntheticDataset(o);
    c.source = io::GraspNetLayout(o.out);
    const PinholeIntrinsics k = io::readCamK(c.source.camKPath(0, "kinect"), 1280, 720);
    c.k = (c.dir / "K.json").string();
    std::ofstream(c.k) << "{\"fx\": " << k.fx << ", \"fy\": " << k.fy << ", \"cx\": " << k.cx
                       << ", \"cy\": " << k.cy << ", \"width\": 1280, \"height\": 720}\n";
    return c;
  }
}

std::set<std::string> filesUnder(const fs::path& root) {
  std::set<std::string> s;
  if (fs::exists(root))
    for (const auto& e : fs::recursive_directory_iterator(root))
      s.insert(e.path().string());
  return s;
}

std::vector<std::string> importArgs(const Capture& c, const fs::path& root, int scene,
                                    const std::vector<int>& frames) {
  std::vector<std::string> a = {"import-capture",      "--intrinsics", c.k,
                                "--dataset",           root.string(),  "--scene",
                                std::to_string(scene), "--camera",     "kinect"};
  for (int f : frames) {
    a.insert(a.end(), {"--color", c.color(f), "--depth", c.depth(f)});
  }
  return a;
}

TEST(ImportCaptureCli, ARenderedSequenceImportsToItsPixelsPosesAndTable) {
  const Capture c = capture("import_capture_sequence");
  const fs::path root = c.dir / "sequence";
  // The user's poses are camera → world, in any world: here the sweep moved by W.
  const auto relative = io::readTransforms(c.source.cameraPosesPath(0, "kinect"));
  Eigen::Matrix4d w = Eigen::Matrix4d::Identity();
  w.topLeftCorner<3, 3>() = Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()).matrix();
  w.topRightCorner<3, 1>() = Eigen::Vector3d(0.3, -1.2, 2.0);
  std::vector<Eigen::Matrix4d> world;
  for (const auto& p : relative)
    world.push_back(w * p);
  const std::string poses = (c.dir / "world_poses.npy").string();
  io::writeTransforms(poses, world);
  auto args = importArgs(c, root, 3, {0, 1});
  args.insert(args.end(), {"--camera-poses", poses});
  const auto r = runCli(args);
  ASSERT_EQ(r.exitCode, 0) << r.output;
  EXPECT_TRUE(test::says(r, "2 frame(s) 1280x720")) << r.output;
  EXPECT_TRUE(test::says(r, "0 warning(s)")) << r.output;

  const io::GraspNetLayout out(root.string());
  for (int f = 0; f < 2; ++f) {
    SCOPED_TRACE("frame " + std::to_string(f));
    EXPECT_EQ(io::readPng(out.depthPath(3, "kinect", f)).data16, io::readPng(c.depth(f)).data16);
    EXPECT_EQ(io::readPng(out.rgbPath(3, "kinect", f)).data8, io::readPng(c.color(f)).data8);
    const RgbdFrame frame = io::loadDatasetFrame(out, 3, "kinect", f, true);
    EXPECT_TRUE(frame.clsIndexes.empty());
    EXPECT_EQ(frame.factorDepth, 1000);
    EXPECT_NEAR(frame.intrinsics.fx, io::readCamK(c.source.camKPath(0, "kinect"), 0, 0).fx, 1e-3);
    ASSERT_EQ(frame.mask.size(), frame.pixelCount());
  }
  const auto back = io::readTransforms(out.cameraPosesPath(3, "kinect"));
  ASSERT_EQ(back.size(), 2u);
  for (std::size_t i = 0; i < 2; ++i)
    EXPECT_TRUE(back[i].isApprox(relative[i], 1e-9)) << i;
  // The table frame found: the rendered table's normal and the camera's height over it.
  const Eigen::Matrix4d found = io::readTransform(out.cam0WrtTablePath(3, "kinect"));
  const Eigen::Matrix4d truth = io::readTransform(c.source.cam0WrtTablePath(0, "kinect"));
  const Eigen::Vector3d nFound = found.inverse().block<3, 1>(0, 2);
  const Eigen::Vector3d nTrue = truth.inverse().block<3, 1>(0, 2);
  EXPECT_GT(nFound.dot(nTrue), std::cos(0.3 * M_PI / 180));
  EXPECT_NEAR(found(2, 3), truth(2, 3), 0.002);

  const auto info =
      runCli({"info", root.string(), "--scene", "3", "--camera", "kinect", "--frame", "1"});
  ASSERT_EQ(info.exitCode, 0) << info.output;
  EXPECT_TRUE(test::says(info, "workspace mask: yes")) << info.output;
}

TEST(ImportCaptureCli, DepthInMetresOrQuarterMillimetresGivesTheSameMillimetres) {
  const Capture c = capture("import_capture_units");
  const io::PngImage mm = io::readPng(c.depth(0));
  std::vector<float> metres;
  std::vector<std::uint16_t> quarters;
  for (std::uint16_t v : mm.data16) {
    metres.push_back(static_cast<float>(v / 1000.0));
    quarters.push_back(static_cast<std::uint16_t>(std::min(65535, 4 * v)));
  }
  ASSERT_LT(*std::max_element(mm.data16.begin(), mm.data16.end()), 16000);
  const std::string npy = (c.dir / "depth_m.npy").string(), png = (c.dir / "depth_q.png").string();
  io::writeNpy(npy, io::DType::Float32,
               {static_cast<std::size_t>(mm.height), static_cast<std::size_t>(mm.width)},
               metres.data());
  io::writePngGray16(png, mm.width, mm.height, quarters);
  for (const auto& [depth, scale] : {std::pair{npy, "1"}, std::pair{png, "4000"}}) {
    SCOPED_TRACE(depth);
    const fs::path root = c.dir / ("scaled_" + std::string(scale));
    const auto r = runCli({"import-capture", "--color", c.color(0), "--depth", depth,
                           "--intrinsics", c.k, "--depth-scale", scale, "--dataset", root.string(),
                           "--scene", "0", "--camera", "kinect"});
    ASSERT_EQ(r.exitCode, 0) << r.output;
    EXPECT_EQ(io::readPng(io::GraspNetLayout(root.string()).depthPath(0, "kinect", 0)).data16,
              mm.data16);
  }
}

TEST(ImportCaptureCli, TheRealKinectFrameImportsAndDetectRunsOnIt) {
  GRASPSCOPE_REQUIRE_REAL_FRAME();
  const fs::path dir = test::freshOutputDir("import_capture_real");
  const fs::path frame = test::realFrameDir();
  const auto r =
      runCli({"import-capture", "--color", (frame / "color.png").string(), "--depth",
              (frame / "depth.png").string(), "--intrinsics", (frame / "meta.mat").string(),
              "--dataset", (dir / "ds").string(), "--scene", "0", "--camera", "kinect"});
  ASSERT_EQ(r.exitCode, 0) << r.output;
  EXPECT_TRUE(test::says(r, "fx 631.5")) << r.output;
  // The sample's table is about 0.46 m from the camera (its depth runs 229-1590 mm).
  EXPECT_TRUE(test::says(r, "support plane 0.46")) << r.output;
  const auto d = runCli({"detect", (dir / "ds").string(), "--scene", "0", "--camera", "kinect",
                         "-o", (dir / "bundle.npz").string()});
  ASSERT_EQ(d.exitCode, 0) << d.output;
  EXPECT_TRUE(fs::exists(dir / "bundle.npz"));
}

TEST(ImportCaptureCli, BadInputIsRefusedByNameAndNothingIsWritten) {
  const Capture c = capture("import_capture_refusals");
  const fs::path root = c.dir / "refusals";
  // A finished import, whose files a second import into the same camera must not touch.
  ASSERT_EQ(runCli(importArgs(c, root, 7, {0})).exitCode, 0);
  const io::GraspNetLayout out(root.string());
  const auto depthBytes = io::readFileBytes(out.depthPath(7, "kinect", 0));
  const auto before = filesUnder(root);

  const fs::path bad = c.dir / "bad";
  fs::create_directories(bad);
  const std::string small = (bad / "small.png").string(), gray8 = (bad / "depth8.png").string();
  io::writePng(small, ImageRgba8(640, 360));
  io::writePngGray8(gray8, 1280, 720, std::vector<std::uint8_t>(1280 * 720, 100));
  const auto writeText = [&](const std::string& name, const std::string& text) {
    const std::string p = (bad / name).string();
    std::ofstream(p) << text;
    return p;
  };
  const std::string vga =
      writeText("vga.json", "{\"fx\": 600, \"fy\": 600, \"cx\": 320, \"cy\": 240}");
  const std::string sized =
      writeText("sized.json",
                "{\"fx\": 631, \"fy\": 631, \"cx\": 640, \"cy\": 360, \"width\": 640, "
                "\"height\": 480}");
  const std::string noFy = writeText("nofy.json", "{\"fx\": 631, \"cx\": 640, \"cy\": 360}");
  const std::string txt = writeText("K.txt", "631 0 640 0 631 360 0 0 1");
  Eigen::Matrix4d scaled = Eigen::Matrix4d::Identity();
  scaled.topLeftCorner<3, 3>() *= 1.1;
  const std::string stretched = (bad / "stretched.npy").string(), one = (bad / "one.npy").string();
  io::writeTransforms(stretched, {Eigen::Matrix4d::Identity(), scaled});
  io::writeTransforms(one, {Eigen::Matrix4d::Identity()});

  const std::string d0 = c.depth(0), c0 = c.color(0), r = root.string();
  const auto args = [&](std::vector<std::string> extra, const std::string& scene = "5") {
    std::vector<std::string> a = {"import-capture", "--dataset", r, "--scene", scene,
                                  "--camera",       "kinect"};
    a.insert(a.end(), extra.begin(), extra.end());
    return a;
  };
  const std::vector<std::pair<std::vector<std::string>, std::string>> cases = {
      {args({"--color", small, "--depth", d0, "--intrinsics", c.k}),
       "colour image is 640x360 but the depth image is 1280x720"},
      {args({"--color", c0, "--depth", d0, "--intrinsics", vga}), "do not fit the 1280x720"},
      {args({"--color", c0, "--depth", d0, "--intrinsics", sized}), "is for 640x480 images"},
      {args({"--color", c0, "--depth", d0, "--intrinsics", noFy}), "has no \"fy\""},
      {args({"--color", c0, "--depth", d0, "--intrinsics", txt}),
       "unknown intrinsics file type '.txt'"},
      {args({"--color", c0, "--depth", d0, "--intrinsics", c.k, "--depth-scale", "0"}),
       "--depth-scale 0: must be a positive number"},
      {args({"--color", c0, "--depth", gray8, "--intrinsics", c.k}),
       "depth image is 8-bit; depth must be a 16-bit PNG"},
      {args({"--color", c0, "--color", c.color(1), "--depth", d0, "--intrinsics", c.k}),
       "--color is given 2 times but --depth 1"},
      {args({"--color", c0, "--color", c.color(1), "--depth", d0, "--depth", c.depth(1),
             "--intrinsics", c.k}),
       "--camera-poses: a sequence of 2 frames needs"},
      {args({"--color", c0, "--color", c.color(1), "--depth", d0, "--depth", c.depth(1),
             "--intrinsics", c.k, "--camera-poses", stretched}),
       "pose 1 is not a rigid transform"},
      {args({"--color", c0, "--color", c.color(1), "--depth", d0, "--depth", c.depth(1),
             "--intrinsics", c.k, "--camera-poses", one}),
       "holds 1 camera poses for 2 frames"},
      {args({"--color", c0, "--depth", (bad / "missing.png").string(), "--intrinsics", c.k}),
       "missing.png: no such file"},
      {args({"--color", c0, "--depth", d0, "--intrinsics", c.k}, "-1"), "--scene -1"},
      {args({"--color", c0, "--depth", d0, "--intrinsics", c.k}, "7"), "exists already"},
  };
  for (const auto& [a, why] : cases) {
    SCOPED_TRACE(why);
    test::expectUserError(runCli(a), why);
    EXPECT_EQ(filesUnder(root), before);
  }
  auto azure = args({"--color", c0, "--depth", d0, "--intrinsics", c.k});
  azure[6] = "azure";
  test::expectUserError(runCli(azure), "--camera azure");
  EXPECT_EQ(filesUnder(root), before);
  EXPECT_EQ(io::readFileBytes(out.depthPath(7, "kinect", 0)), depthBytes);
}

}  // namespace
}  // namespace graspscope
