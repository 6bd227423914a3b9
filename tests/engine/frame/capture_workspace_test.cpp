// graspscope: tests/engine/frame/capture_workspace_test.cpp — the support plane of a capture:
// on rendered synthetic frames, whose table is known, the table frame found puts the table at
// z = 0 with the true normal and camera height, and the workspace mask keeps every object
// pixel; a frame without a plane is refused naming it.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>

#include "engine/core/error.h"
#include "engine/core/random.h"
#include "engine/frame/capture_workspace.h"
#include "engine/synth/frame_renderer.h"
#include "engine/synth/object_library.h"
#include "engine/synth/scene_layout.h"

namespace graspscope {
namespace {

RgbdFrame asFrame(const RenderedFrame& r, const PinholeIntrinsics& k) {
  RgbdFrame f;
  f.source = "rendered";
  f.width = r.width;
  f.height = r.height;
  f.depth = r.depthMm;
  f.intrinsics = k;
  f.label.assign(r.label.begin(), r.label.end());
  return f;
}

double degreesBetween(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return std::acos(std::clamp(a.normalized().dot(b.normalized()), -1.0, 1.0)) * 180 / M_PI;
}

TEST(CaptureWorkspace, FindsTheTableOfRenderedFramesAndKeepsTheirObjects) {
  const auto library = makeObjectLibrary(6, 3);
  SplitMix64 rng(11);
  const SyntheticScene scene(library, layoutScene(library, {}, rng));
  PinholeIntrinsics k = kinectIntrinsics();
  k.width = 640;  // a quarter of the pixels keeps the test quick; the geometry is the same
  k.height = 360;
  k.fx /= 2, k.fy /= 2, k.cx /= 2, k.cy /= 2;
  const auto cameras = hemisphereTrajectory(4, {});
  for (std::size_t c = 0; c < cameras.size(); ++c) {
    SCOPED_TRACE("camera " + std::to_string(c));
    const RgbdFrame f = asFrame(renderFrame(scene, k, cameras[c]), k);
    const CaptureWorkspace ws = findCaptureWorkspace(f);
    // The true table normal in the camera frame, and the camera's height over the table.
    const Eigen::Matrix4d tableToCamera = cameras[c].inverse();
    const Eigen::Vector3d trueNormal = tableToCamera.block<3, 1>(0, 2);
    EXPECT_LT(degreesBetween(ws.plane.normal.cast<double>(), trueNormal), 0.3);
    EXPECT_NEAR(ws.cameraHeight, cameras[c](2, 3), 0.002);
    // Table pixels land at z = 0 of the table frame found; object pixels above it, all kept.
    std::size_t objects = 0, kept = 0;
    for (std::size_t i = 0; i < f.pixelCount(); ++i) {
      if (!f.depth[i]) continue;
      const double z = f.depth[i] / 1000.0;
      const double u = double(i % f.width), v = double(i / f.width);
      const Eigen::Vector4d p((u - k.cx) * z / k.fx, (v - k.cy) * z / k.fy, z, 1);
      const Eigen::Vector4d t = ws.cameraToTable * p;
      if (f.label[i] == 0) {
        EXPECT_NEAR(t.z(), 0, 0.003) << "table pixel " << i;
        if (std::abs(t.z()) > 0.003) break;
      } else {
        ++objects;
        kept += ws.mask[i] ? 1 : 0;
      }
    }
    ASSERT_GT(objects, 1000u);
    EXPECT_GE(double(kept), 0.999 * double(objects));
    EXPECT_GT(ws.maskPixels, objects);
    // The frame is right-handed and rigid.
    const Eigen::Matrix3d r = ws.cameraToTable.topLeftCorner<3, 3>();
    EXPECT_TRUE((r.transpose() * r).isIdentity(1e-9));
    EXPECT_NEAR(r.determinant(), 1, 1e-9);
  }
}

TEST(CaptureWorkspace, AFrameWithoutASupportPlaneIsRefusedNamingIt) {
  RgbdFrame f;
  f.source = "capture/depth.png";
  f.width = 320;
  f.height = 240;
  f.intrinsics = {300, 300, 160, 120, 320, 240};
  SplitMix64 rng(3);
  for (int i = 0; i < f.width * f.height; ++i)
    f.depth.push_back(static_cast<std::uint16_t>(300 + rng.next() % 1500));  // no plane: noise
  try {
    findCaptureWorkspace(f);
    FAIL() << "a frame of noise has no support plane";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("capture/depth.png: no support plane"), std::string::npos)
        << e.what();
  }
  f.depth.assign(f.depth.size(), 0);
  EXPECT_THROW(findCaptureWorkspace(f), Error);
}

}  // namespace
}  // namespace graspscope
