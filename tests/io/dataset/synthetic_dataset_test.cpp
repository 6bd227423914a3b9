// graspscope: tests/io/dataset/synthetic_dataset_test.cpp — a generated dataset read back through
// io/ exactly as the GraspNet layout defines it.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <filesystem>
#include <set>

#include <unistd.h>

#include "engine/frame/rgbd_frame.h"
#include "engine/synth/frame_renderer.h"
#include "engine/synth/object_library.h"
#include "engine/synth/scene_layout.h"

#include "engine/geometry/ray_caster.h"
#include "io/dataset/dataset_frames.h"
#include "io/dataset/dataset_grasps.h"
#include "io/dataset/graspnet_layout.h"
#include "io/dataset/synthetic_dataset.h"
#include "io/formats/annotation_xml.h"
#include "io/formats/atomic_file.h"
#include "io/formats/mat_file.h"
#include "io/formats/mesh_files.h"
#include "io/formats/npy.h"
#include "io/formats/npz.h"
#include "io/formats/png_io.h"
#include "tests/support/test_paths.h"

namespace graspscope {
namespace {
namespace fs = std::filesystem;

io::SynthOptions tinyDataset(const fs::path& dir) {
  io::SynthOptions o;
  o.out = dir.string();
  o.frames = 2;
  o.minObjects = o.maxObjects = 5;
  o.libraryModels = 9;
  o.labelSpacing = 0.03f;
  o.seed = 7;
  return o;
}

class SyntheticDataset : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    // ctest runs every test in its own process, possibly at the same time: one folder each.
    dir_ = new fs::path(test::freshOutputDir("synthetic_dataset_" + std::to_string(::getpid())));

    io::generateSyntheticDataset(tinyDataset(*dir_));
  }
  static void TearDownTestSuite() { delete dir_; }
  static fs::path* dir_;
};
fs::path* SyntheticDataset::dir_ = nullptr;

TEST_F(SyntheticDataset, EveryFileHasTheGraspNetDtypesShapesAndIdBases) {
  const io::GraspNetLayout layout(dir_->string());
  ASSERT_EQ(layout.scenes(), (std::vector<int>{0}));
  const std::vector<int> ids = io::readObjectIdList(layout.objectIdListPath(0));
  ASSERT_EQ(ids.size(), 5u);
  for (const std::string camera : {"kinect", "realsense"}) {
    EXPECT_EQ(layout.frameCount(0, camera), 2);
    EXPECT_EQ(io::readTransforms(layout.cameraPosesPath(0, camera)).size(), 2u);
    EXPECT_TRUE(io::readTransforms(layout.cameraPosesPath(0, camera))[0].isIdentity(
        1e-12));  // w.r.t. frame 0
    io::readTransform(layout.cam0WrtTablePath(0, camera));
    const PinholeIntrinsics k = io::readCamK(layout.camKPath(0, camera), 1280, 720);
    EXPECT_EQ(k, io::graspNetIntrinsics(camera));
    for (int f = 0; f < 2; ++f) {
      const io::PngImage depth = io::readPng(layout.depthPath(0, camera, f));
      EXPECT_EQ(depth.bitDepth, 16);
      EXPECT_EQ(depth.channels, 1);
      EXPECT_EQ(depth.width, 1280);
      EXPECT_EQ(depth.height, 720);
      const io::PngImage rgb = io::readPng(layout.rgbPath(0, camera, f));
      EXPECT_EQ(rgb.channels, 3);
      const io::PngImage label = io::readPng(layout.labelPath(0, camera, f));
      std::set<int> values(label.data8.begin(), label.data8.end());
      const io::MatFile meta(layout.metaPath(0, camera, f));
      const io::MatArray cls = meta.get("cls_indexes");
      EXPECT_EQ(meta.get("poses").dims, (std::vector<std::size_t>{3, 4, 5}));
      EXPECT_EQ(meta.get("factor_depth").values, (std::vector<double>{1000.0}));
      for (std::size_t i = 0; i < ids.size(); ++i)
        EXPECT_EQ(cls.values[i], ids[i] + 1);  // 1-based in meta
      for (int v : values)
        if (v)
          EXPECT_NE(std::find(ids.begin(), ids.end(), v - 1), ids.end())
              << "label " << v;  // 1-based in label
      const auto xml = io::readAnnotations(layout.annotationPath(0, camera, f));
      ASSERT_EQ(xml.size(), ids.size());
      for (std::size_t i = 0; i < ids.size(); ++i) {
        EXPECT_EQ(xml[i].objId, ids[i]);  // 0-based in the XML
        Eigen::Matrix4d metaPose = Eigen::Matrix4d::Identity();
        for (int r = 0; r < 3; ++r)
          for (int c = 0; c < 4; ++c)
            metaPose(r, c) = meta.get("poses").at(r, c, i);
        EXPECT_LT((xml[i].pose() - metaPose).cwiseAbs().maxCoeff(), 5e-4);  // XML keeps 4 decimals
      }
    }
  }
  EXPECT_EQ(io::readTransforms(layout.rsWrtKnPath(0)).size(), 2u);
  for (int id : ids) {
    EXPECT_TRUE(isWatertight(io::readObj(layout.modelObjPath(id))));
    const io::NpzReader labels(layout.graspLabelPath(id));
    const io::NpyArray points = labels.read("points");
    ASSERT_EQ(points.shape.size(), 2u);
    const std::size_t np = points.shape[0];
    EXPECT_EQ(points.dtype, io::DType::Float32);
    EXPECT_EQ(labels.read("offsets").shape, (std::vector<std::size_t>{np, 300, 12, 4, 3}));
    EXPECT_EQ(labels.read("scores").shape, (std::vector<std::size_t>{np, 300, 12, 4}));
    EXPECT_EQ(labels.read("collision").dtype, io::DType::Bool);
  }
  const io::NpzReader collision(layout.collisionLabelPath(0));
  for (std::size_t i = 0; i < ids.size(); ++i) {
    const io::NpyArray a = collision.read("arr_" + std::to_string(i));
    EXPECT_EQ(a.dtype, io::DType::Bool);
    EXPECT_EQ(a.shape[0], io::NpzReader(layout.graspLabelPath(ids[i])).read("points").shape[0]);
  }
}

TEST_F(SyntheticDataset, DepthBackProjectsOntoThePosedMeshes) {
  const io::GraspNetLayout layout(dir_->string());
  for (const std::string camera : {"kinect", "realsense"}) {
    const RgbdFrame frame = io::loadDatasetFrame(layout, 0, camera, 1);
    const BackProjection bp = backProject(frame);
    // The meshes posed by the meta's object → camera poses, ray cast from the camera.
    RayCaster caster;
    for (std::size_t i = 0; i < frame.poses.size(); ++i) {
      Mesh m = io::readObj(layout.modelObjPath(frame.clsIndexes[i] - 1));
      m.transform(frame.poses[i].leftCols<3>().cast<float>(), frame.poses[i].col(3).cast<float>());
      caster.addMesh(m);
    }
    caster.commit();
    double sum = 0;
    std::size_t n = 0, wrongId = 0;
    const ScalarField* label = bp.cloud.field("label");
    for (std::size_t i = 0; i < bp.cloud.size(); ++i) {
      if (label->values[i] == 0) continue;  // table
      const Eigen::Vector3f p = bp.cloud.positions[i];
      const RayHit h = caster.cast(Eigen::Vector3f::Zero(), p.normalized());
      if (!h.hit) {
        ++wrongId;
        continue;
      }
      sum += (h.point - p).norm();
      ++n;
      wrongId +=
          frame.clsIndexes[static_cast<std::size_t>(h.mesh)] != static_cast<int>(label->values[i]);
    }
    ASSERT_GT(n, 1000u);
    const double mean = sum / static_cast<double>(n);
    RecordProperty("mean_distance_" + camera, std::to_string(mean));
    EXPECT_LT(mean, 1e-3) << camera;             // millimetre depth quantisation only
    EXPECT_LT(wrongId, n / 1000 + 5) << camera;  // labels name the mesh that was hit
  }
}

TEST_F(SyntheticDataset, GroundTruthGraspsComeOutOfTheLabels) {
  const io::GraspNetLayout layout(dir_->string());
  const GraspGroup g = io::loadFrameGrasps(layout, 0, "kinect", 0, 0.4);
  ASSERT_FALSE(g.empty());
  const std::vector<int> ids = io::readObjectIdList(layout.objectIdListPath(0));
  for (const auto& grasp : g) {
    EXPECT_GE(grasp.score, 0.7 - 1e-6);  // 1.1 − μ with μ ≤ 0.4
    EXPECT_NE(std::find(ids.begin(), ids.end(), static_cast<int>(grasp.objectId)), ids.end());
    EXPECT_GT(grasp.translation.z(), 0.2);  // in front of the camera
    EXPECT_LE(grasp.width, 0.1 + 1e-6);
  }
  EXPECT_LT(io::loadFrameGrasps(layout, 0, "kinect", 0, 0.2).size(), g.size());
}

TEST(SyntheticDatasetRuns, AreDeterministicAndResumable) {
  const fs::path a = test::freshOutputDir("synthetic_a"), b = test::freshOutputDir("synthetic_b");
  io::SynthOptions o = tinyDataset(a);
  o.cameras = {"kinect"};
  o.minObjects = o.maxObjects = 3;
  o.labelSpacing = 0.04f;
  io::generateSyntheticDataset(o);

  // An interrupted run: one frame missing (its annotation last), a stray temporary file.
  io::SynthOptions ob = o;
  ob.out = b.string();
  io::generateSyntheticDataset(ob);
  const io::GraspNetLayout lb(b.string());
  fs::remove(lb.annotationPath(0, "kinect", 1));
  fs::remove(lb.depthPath(0, "kinect", 1));
  io::writeFileAtomic(lb.rgbPath(0, "kinect", 1) + ".tmp.999", std::string("partial"));
  const io::SynthSummary resumed = io::generateSyntheticDataset(ob);
  EXPECT_EQ(resumed.framesWritten, 1);
  EXPECT_EQ(resumed.framesSkipped, 1);
  const io::GraspNetLayout la(a.string());
  for (int f = 0; f < 2; ++f) {
    EXPECT_EQ(io::readFileBytes(la.depthPath(0, "kinect", f)),
              io::readFileBytes(lb.depthPath(0, "kinect", f)));
    EXPECT_EQ(io::readFileBytes(la.rgbPath(0, "kinect", f)),
              io::readFileBytes(lb.rgbPath(0, "kinect", f)));
    EXPECT_EQ(io::readFileBytes(la.metaPath(0, "kinect", f)),
              io::readFileBytes(lb.metaPath(0, "kinect", f)));
  }
  for (int id : io::readObjectIdList(la.objectIdListPath(0)))
    EXPECT_EQ(io::readFileBytes(la.graspLabelPath(id)), io::readFileBytes(lb.graspLabelPath(id)));
  EXPECT_EQ(io::readFileBytes(la.collisionLabelPath(0)),
            io::readFileBytes(lb.collisionLabelPath(0)));

  io::SynthOptions other = o;
  other.out = test::freshOutputDir("synthetic_c").string();
  other.seed = 8;
  io::generateSyntheticDataset(other);
  EXPECT_NE(io::readFileBytes(la.depthPath(0, "kinect", 0)),
            io::readFileBytes(io::GraspNetLayout(other.out).depthPath(0, "kinect", 0)));
}

}  // namespace
}  // namespace graspscope

namespace graspscope {
namespace {

TEST(SyntheticDepthNoise, PerturbsDepthLikeASensorAndDropsGrazingPixels) {
  const std::vector<ObjectModel> library = makeObjectLibrary(9, 3);
  SplitMix64 rng(4);
  LayoutOptions lo;
  lo.minObjects = lo.maxObjects = 4;
  const SyntheticScene scene(library, layoutScene(library, lo, rng));
  const auto pose = hemisphereTrajectory(1, {})[0];
  const PinholeIntrinsics k = kinectIntrinsics();
  const RenderedFrame exact = renderFrame(scene, k, pose);
  DepthNoise noise;
  noise.enabled = true;
  const RenderedFrame noisy = renderFrame(scene, k, pose, noise);
  double sum = 0, sum2 = 0;
  std::size_t both = 0, dropped = 0;
  for (std::size_t i = 0; i < exact.depthMm.size(); ++i) {
    if (!exact.depthMm[i]) continue;
    if (!noisy.depthMm[i]) {
      ++dropped;
      continue;
    }
    const double d = double(noisy.depthMm[i]) - double(exact.depthMm[i]);
    sum += d;
    sum2 += d * d;
    ++both;
  }
  ASSERT_GT(both, 100000u);
  const double mean = sum / double(both), rms = std::sqrt(sum2 / double(both));
  // σ = 2.5 mm at 1 m, growing with depth²: at 0.5–0.8 m about 0.6–1.6 mm, unbiased.
  EXPECT_LT(std::fabs(mean), 0.1);
  EXPECT_GT(rms, 0.4);
  EXPECT_LT(rms, 2.0);
  EXPECT_GT(dropped, 0u);
  EXPECT_LT(dropped, both / 10);
  const RenderedFrame again = renderFrame(scene, k, pose, noise);
  EXPECT_EQ(again.depthMm, noisy.depthMm);  // seeded: the same noise every time
}

}  // namespace
}  // namespace graspscope
