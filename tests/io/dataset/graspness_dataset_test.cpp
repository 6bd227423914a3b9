// graspscope: tests/io/dataset/graspness_dataset_test.cpp — graspness files of a generated dataset.
#include <gtest/gtest.h>

#include <unistd.h>

#include <algorithm>
#include <filesystem>

#include "engine/core/error.h"
#include "engine/geometry/kd_tree.h"
#include "io/dataset/graspness_files.h"
#include "io/dataset/synthetic_dataset.h"
#include "io/dataset/view_landscape.h"
#include "io/formats/annotation_xml.h"
#include "io/formats/grasp_label_files.h"
#include "io/formats/npy.h"
#include "io/formats/npz.h"
#include "tests/support/test_paths.h"

namespace graspscope {
namespace {
namespace fs = std::filesystem;

class GraspnessDataset : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new fs::path(test::freshOutputDir("graspness_dataset_" + std::to_string(::getpid())));
    io::SynthOptions o;
    o.out = dir_->string();
    o.frames = 2;
    o.cameras = {"kinect"};
    o.minObjects = o.maxObjects = 5;
    o.libraryModels = 9;
    o.labelSpacing = 0.015f;
    o.seed = 11;
    io::generateSyntheticDataset(o);
  }
  static void TearDownTestSuite() { delete dir_; }
  static fs::path* dir_;
};
fs::path* GraspnessDataset::dir_ = nullptr;

TEST_F(GraspnessDataset, FilesAreFloat64ColumnsInMaskedRowMajorOrder) {
  const io::GraspNetLayout layout(dir_->string());
  const io::SceneGraspness scene(layout, 0, {});
  const io::FrameGraspness g = io::computeFrameGraspness(layout, scene, "kinect", 1);
  ASSERT_GT(g.values.size(), 10000u);
  EXPECT_TRUE(
      std::is_sorted(g.pixels.begin(), g.pixels.end()));  // row-major order of the kept mask
  for (std::size_t i = 0; i < g.pixels.size(); ++i)
    ASSERT_TRUE(g.frame.mask[static_cast<std::size_t>(g.pixels[i])]);
  const std::string path = layout.graspnessPath(0, "kinect", 1);
  io::writeGraspnessFile(path, g.values);
  const io::NpyArray a = io::readNpy(path);
  EXPECT_EQ(a.dtype, io::DType::Float64);
  EXPECT_EQ(a.shape, (std::vector<std::size_t>{g.values.size(), 1}));
  EXPECT_EQ(a.toDouble(), g.values);
  EXPECT_DOUBLE_EQ(*std::max_element(g.values.begin(), g.values.end()), 1.0);
  EXPECT_DOUBLE_EQ(*std::min_element(g.values.begin(), g.values.end()), 0.0);

  // Row i is the value of the label point nearest to masked point i (checked by brute force).
  const auto objects = io::readAnnotations(layout.annotationPath(0, "kinect", 1));
  std::vector<Eigen::Vector3f> labelPoints;
  std::vector<double> raw;
  for (std::size_t o = 0; o < objects.size(); ++o)
    for (std::size_t k = 0; k < scene.objects()[o].points.size(); ++k) {
      const Eigen::Matrix4d p = objects[o].pose();
      labelPoints.push_back((p.topLeftCorner<3, 3>() * scene.objects()[o].points[k].cast<double>() +
                             p.topRightCorner<3, 1>())
                                .cast<float>());
      raw.push_back(scene.objects()[o].graspness[k]);
    }
  const auto [lo, hi] = std::minmax_element(raw.begin(), raw.end());
  (void)lo;
  (void)hi;
  for (std::size_t i = 0; i < g.points.size(); i += 997) {
    std::size_t best = 0;
    for (std::size_t k = 1; k < labelPoints.size(); ++k)
      if ((labelPoints[k] - g.points[i]).squaredNorm() <
          (labelPoints[best] - g.points[i]).squaredNorm())
        best = k;
    const double a0 = *std::min_element(raw.begin(), raw.end()),
                 a1 = *std::max_element(raw.begin(), raw.end());
    EXPECT_NEAR(g.values[i], (raw[best] - a0) / (a1 - a0), 1e-12) << i;
  }
}

TEST_F(GraspnessDataset, HighOnGraspableObjectsLowOnTheTableAwayFromThem) {
  const io::GraspNetLayout layout(dir_->string());
  const io::SceneGraspness scene(layout, 0, {});
  const io::FrameGraspness g = io::computeFrameGraspness(layout, scene, "kinect", 0);
  // Points on objects vs table points at least 5 cm from every object pixel's point.
  std::vector<Eigen::Vector3f> objectPoints;
  std::vector<double> onObjects, farTable;
  for (std::size_t i = 0; i < g.pixels.size(); ++i)
    if (g.frame.label[static_cast<std::size_t>(g.pixels[i])] > 0) {
      objectPoints.push_back(g.points[i]);
      onObjects.push_back(g.values[i]);
    }
  const KdTree3 tree(objectPoints);
  for (std::size_t i = 0; i < g.pixels.size(); ++i)
    if (g.frame.label[static_cast<std::size_t>(g.pixels[i])] == 0 &&
        (objectPoints[static_cast<std::size_t>(tree.nearest(g.points[i]))] - g.points[i]).norm() >
            0.05f)
      farTable.push_back(g.values[i]);
  ASSERT_GT(farTable.size(), 100u);
  std::sort(onObjects.begin(), onObjects.end());
  std::sort(farTable.begin(), farTable.end());
  const double objectsP90 = onObjects[onObjects.size() * 9 / 10],
               tableP90 = farTable[farTable.size() * 9 / 10];
  const double tableMedian = farTable[farTable.size() / 2];
  RecordProperty("objects_p90", std::to_string(objectsP90));
  RecordProperty("far_table_p90", std::to_string(tableP90));
  std::printf("objects p90 %.3f, far table median %.3f, p90 %.3f\n", objectsP90, tableMedian,
              tableP90);
  // Like the reference, table points take the value of their nearest label point: the lowest
  // points of the objects, whose grasps mostly hit the table. Low, but not always zero.
  EXPECT_GT(objectsP90, 0.3);
  EXPECT_LT(tableMedian, 0.02);
  EXPECT_LT(tableP90, 0.15);
  EXPECT_GT(objectsP90, 3 * tableP90);
}

TEST_F(GraspnessDataset, HandSetLabelsGiveTheirValuesExactly) {
  // Overwrite the labels: every label point of object 0 gets 720 feasible grasps (0.05), every
  // other object none; no scene collisions. Normalised, object 0's nearest points read 1, the
  // rest 0, exactly.
  const fs::path copy = *dir_ / "../graspness_hand";
  fs::remove_all(copy);
  fs::copy(*dir_, copy, fs::copy_options::recursive);
  const io::GraspNetLayout layout(copy.string());
  const std::vector<int> ids = io::readObjectIdList(layout.objectIdListPath(0));
  io::CollisionLabelWriter collisions(layout.collisionLabelPath(0));
  for (std::size_t i = 0; i < ids.size(); ++i) {
    const io::GraspLabelReader old(layout.graspLabelPath(ids[i]));
    const std::vector<Eigen::Vector3f> points = old.points();
    const std::size_t n = points.size();
    std::vector<float> offsets(n * io::kLabelGraspsPerPoint * 3, 0.05f),
        scores(n * io::kLabelGraspsPerPoint, -1.f);
    std::vector<std::uint8_t> none(n * io::kLabelGraspsPerPoint, 0);
    if (i == 0)
      for (std::size_t p = 0; p < n; ++p)
        for (int k = 0; k < 720; ++k)
          scores[p * io::kLabelGraspsPerPoint + static_cast<std::size_t>(k) * 20] = 0.3f;
    io::GraspLabelWriter w(layout.graspLabelPath(ids[i]), points);
    w.append(n, offsets.data(), none.data(), scores.data());
    w.finish();
    collisions.beginObject(i, n);
    collisions.append(n, none.data());
  }
  collisions.finish();
  const io::SceneGraspness scene(layout, 0, {});
  for (double v : scene.objects()[0].graspness)
    EXPECT_DOUBLE_EQ(v, 0.05);
  for (std::size_t o = 1; o < ids.size(); ++o)
    for (double v : scene.objects()[o].graspness)
      EXPECT_DOUBLE_EQ(v, 0.0);
  const io::FrameGraspness g = io::computeFrameGraspness(layout, scene, "kinect", 0);
  std::size_t ones = 0;
  for (std::size_t i = 0; i < g.values.size(); ++i) {
    ASSERT_TRUE(g.values[i] == 0.0 || g.values[i] == 1.0);
    ones += g.values[i] == 1.0;
  }
  EXPECT_GT(ones, 100u);

  // Object 0's own pixels read 1 (their nearest label points are their object's).
  std::size_t own = 0, ownOne = 0;
  for (std::size_t i = 0; i < g.values.size(); ++i)
    if (g.frame.label[static_cast<std::size_t>(g.pixels[i])] == ids[0] + 1) {
      ++own;
      ownOne += g.values[i] == 1.0;
    }
  if (own) EXPECT_GT(double(ownOne) / double(own), 0.97);
  // The view landscape of an object-0 point: 720 grasps spread one per 20 over 14,400.
  const auto objects = io::readAnnotations(layout.annotationPath(0, "kinect", 0));
  const Eigen::Matrix4d pose = objects[0].pose();
  const Eigen::Vector3f p0 =
      (pose.topLeftCorner<3, 3>() * scene.objects()[0].points[0].cast<double>() +
       pose.topRightCorner<3, 1>())
          .cast<float>();
  const io::ViewLandscape l = io::computeViewLandscape(layout, 0, "kinect", 0, p0);
  EXPECT_EQ(l.objectIndex, 0);
  EXPECT_EQ(l.labelIndex, 0);
  EXPECT_NEAR(l.labelDistance, 0.0, 1e-6);
  EXPECT_GT(l.labelSpacing, 0.0);
  EXPECT_TRUE(l.hasGroundTruth());
  // 30 cm towards the camera, in the air: its nearest label point does not speak for it.
  const io::ViewLandscape far =
      io::computeViewLandscape(layout, 0, "kinect", 0, p0 + Eigen::Vector3f(0.f, 0.f, -0.3f));
  EXPECT_GT(far.labelDistance, far.reach());
  EXPECT_GE(far.reach(), kGroundTruthReach);
  EXPECT_FALSE(far.hasGroundTruth());
  // Grasp k·20 is feasible: views with an angle-0 depth-0 grasp at index multiple of 20 …
  // every view holds 48 grasps, so 2 or 3 of them count: graspness 2/48 or 3/48 before
  // normalising; normalised, the views with 3 read 1 and those with 2 read 0.
  int twos = 0, threes = 0;
  for (int v = 0; v < 300; ++v) {
    int count = 0;
    for (int a = 0; a < 12; ++a)
      for (int d = 0; d < 4; ++d)
        count += l.score(v, a, d) > 0;
    ASSERT_TRUE(count == 2 || count == 3) << v;
    (count == 3 ? threes : twos)++;
    EXPECT_NEAR(l.graspness[v], count == 3 ? 1.0 / (1.0 + 1e-5 * 48) : 0.0, 1e-5) << v;
  }
  EXPECT_GT(twos, 0);
  EXPECT_GT(threes, 0);
}

TEST_F(GraspnessDataset, ConstantFramesBecomeZerosWithAWarning) {
  const fs::path copy = *dir_ / "../graspness_constant";
  fs::remove_all(copy);
  fs::copy(*dir_, copy, fs::copy_options::recursive);
  const io::GraspNetLayout layout(copy.string());
  const io::SceneGraspness scene(
      layout, 0, {0.05, true, GraspnessMeasure::FeasibleRatio});  // below μ = 0.1: none count
  const io::FrameGraspness g = io::computeFrameGraspness(layout, scene, "kinect", 0);
  EXPECT_TRUE(g.constant);
  EXPECT_TRUE(std::all_of(g.values.begin(), g.values.end(), [](double v) { return v == 0.0; }));
  // μ ≤ 0 counts nothing anywhere: it is refused, so it never writes all-zero files.
  EXPECT_THROW(io::SceneGraspness(layout, 0, {0.0, true, GraspnessMeasure::FeasibleRatio}), Error);
  EXPECT_THROW(io::SceneGraspness(layout, 0, {-1.0, true, GraspnessMeasure::FeasibleRatio}), Error);
}

}  // namespace
}  // namespace graspscope
