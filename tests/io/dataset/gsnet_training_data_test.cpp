// graspscope: tests/io/dataset/gsnet_training_data_test.cpp — GSNet's training samples (reference
// §6.2) on the viewer tests' synthetic dataset (one scene, two kinect frames, five objects).
#include "io/dataset/gsnet_training_data.h"

#include <gtest/gtest.h>

#include <Eigen/LU>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>

#include "engine/core/error.h"
#include "engine/core/log.h"
#include "engine/geometry/kd_tree.h"
#include "io/dataset/dataset_frames.h"
#include "io/dataset/synthetic_dataset.h"
#include "io/formats/grasp_label_files.h"
#include "io/formats/npz.h"
#include "tests/support/shared_dataset.h"

namespace graspscope::io {
namespace {
namespace fs = std::filesystem;
constexpr std::size_t kG = kLabelGraspsPerPoint;

// The dataset the viewer and eval suites share.
const std::string& datasetRoot() {
  static const std::string root = [] {
    Log::setLevel(LogLevel::Quiet);
    return test::sharedSyntheticDataset();
  }();
  return root;
}

// A copy of the dataset made of symlinks (cheap), in which a test may delete or replace files:
// removing a link leaves the shared dataset alone.
std::string linkedRoot(const std::string& name) {
  const fs::path dst = fs::path(GRASPSCOPE_TEST_OUTPUT_DIR) / ("gsnet_training_" + name);
  fs::remove_all(dst);
  const fs::path src = fs::absolute(datasetRoot());
  for (const auto& e : fs::recursive_directory_iterator(src)) {
    const fs::path to = dst / fs::relative(e.path(), src);
    if (e.is_directory())
      fs::create_directories(to);
    else
      fs::create_symlink(e.path(), to);
  }
  return dst.string();
}

// Runs `f` and returns the graspscope::Error's message ("" when nothing was thrown).
template <class F>
std::string errorOf(F&& f) {
  try {
    f();
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

GsnetTrainingData data(const std::string& root = datasetRoot(), GsnetTrainingOptions o = {}) {
  return GsnetTrainingData(root, "kinect", {0}, o);
}

TEST(GsnetTrainingData, SizesFollowTheReference) {
  GsnetTrainingData d = data();
  ASSERT_EQ(d.size(), 2u);
  EXPECT_EQ(d.sceneFrame(1), std::make_pair(0, 1));
  const GsnetSample s = d.sample(1, 3, true);
  EXPECT_EQ(s.points.size(), 15000u);
  EXPECT_EQ(s.graspness.size(), 15000u);
  EXPECT_EQ(s.objectness.size(), 15000u);
  ASSERT_FALSE(s.objects.empty());
  const GraspNetLayout layout(datasetRoot());
  for (const auto& o : s.objects) {
    const std::size_t np = GraspLabelReader(layout.graspLabelPath(o.modelId)).points().size();
    EXPECT_EQ(o.points.size(), std::min(std::max<std::size_t>(np / 4, 300), np)) << o.modelId;
    EXPECT_EQ(o.scores.size(), o.points.size() * kG);
    EXPECT_EQ(o.widths.size(), o.points.size() * kG);
    std::vector<int> rows = o.labelRows;
    std::sort(rows.begin(), rows.end());
    EXPECT_EQ(std::adjacent_find(rows.begin(), rows.end()), rows.end()) << "drawn twice";
  }
  EXPECT_THROW(d.sample(2, 0, false), Error);
}

TEST(GsnetTrainingData, DeterministicForIndexAndSeed) {
  GsnetTrainingData d = data();
  const GsnetSample a = d.sample(0, 11, true), b = d.sample(0, 11, true), c = d.sample(0, 12, true);
  EXPECT_EQ(a.cloudRows, b.cloudRows);
  EXPECT_EQ(a.points, b.points);
  EXPECT_EQ(a.graspness, b.graspness);
  ASSERT_EQ(a.objects.size(), b.objects.size());
  for (std::size_t i = 0; i < a.objects.size(); ++i) {
    EXPECT_EQ(a.objects[i].labelRows, b.objects[i].labelRows);
    EXPECT_EQ(a.objects[i].pose, b.objects[i].pose);
    EXPECT_EQ(a.objects[i].scores, b.objects[i].scores);
  }
  EXPECT_NE(a.cloudRows, c.cloudRows);
  // A fresh loader (cold cache) gives the same sample.
  EXPECT_EQ(data().sample(0, 11, true).points, a.points);
}

TEST(GsnetTrainingData, PointsGraspnessAndObjectnessMatchTheFrame) {
  GsnetTrainingData d = data();
  const GsnetSample s = d.sample(0, 5, false);
  const FrameGraspness g = loadFrameGraspness(GraspNetLayout(datasetRoot()), 0, "kinect", 0, {});
  std::map<int, int> counts;
  for (std::size_t i = 0; i < s.points.size(); ++i) {
    const auto r = static_cast<std::size_t>(s.cloudRows[i]);
    ASSERT_EQ(s.points[i], g.points[r]);
    ASSERT_EQ(s.pixels[i], g.pixels[r]);
    ASSERT_EQ(s.graspness[i], static_cast<float>(g.values[r]));
    const int label = g.frame.label[static_cast<std::size_t>(s.pixels[i])];
    ASSERT_EQ(s.objectness[i], label > 0 ? 1 : 0);
    ++counts[label];
  }
  std::vector<int> want;
  for (int cls : g.frame.clsIndexes)
    if (counts[cls] >= 50) want.push_back(cls - 1);
  std::vector<int> got;
  for (const auto& o : s.objects)
    got.push_back(o.modelId);
  EXPECT_EQ(got, want);
  ASSERT_FALSE(got.empty());
  // The objects feed the label code as they are.
  const std::vector<Eigen::Vector3f> seeds(s.points.begin(), s.points.begin() + 1024);
  const auto objects = s.objectLabels();
  EXPECT_EQ(gsnet::assignSeedLabels(objects, seeds).object.size(), 1024u);
}

TEST(GsnetTrainingData, ScoresZeroSceneCollisionsAndWidthsAreOffsetWidths) {
  GsnetTrainingData d = data();
  const GsnetSample s = d.sample(0, 9, false);
  const GraspNetLayout layout(datasetRoot());
  const std::vector<int> ids = readObjectIdList(layout.objectIdListPath(0));
  std::size_t zeroed = 0, minusOne = 0;
  for (const auto& o : s.objects) {
    const auto li = std::find(ids.begin(), ids.end(), o.modelId) - ids.begin();
    GraspLabelReader reader(layout.graspLabelPath(o.modelId));
    NpzMemberStream collision(layout.collisionLabelPath(0), "arr_" + std::to_string(li));
    std::vector<float> offsets, scores, allOffsets, allScores;
    std::vector<std::uint8_t> self, coll, allColl;
    while (reader.next(64, offsets, scores, self)) {
      collision.readRows(scores.size() / kG, coll);
      allOffsets.insert(allOffsets.end(), offsets.begin(), offsets.end());
      allScores.insert(allScores.end(), scores.begin(), scores.end());
      allColl.insert(allColl.end(), coll.begin(), coll.end());
    }
    for (std::size_t i = 0; i < o.labelRows.size(); ++i) {
      const std::size_t r = static_cast<std::size_t>(o.labelRows[i]);
      EXPECT_EQ(o.points[i], reader.points()[r]);
      for (std::size_t k = 0; k < kG; ++k) {
        const std::size_t src = r * kG + k, dst = i * kG + k;
        ASSERT_EQ(o.scores[dst], allColl[src] ? 0.0f : allScores[src]);
        ASSERT_EQ(o.widths[dst], allOffsets[3 * src + 2]);
        zeroed += allColl[src] && allScores[src] != 0.0f;
        minusOne += o.scores[dst] == -1.0f;
      }
    }
  }
  EXPECT_GT(zeroed, 0u) << "the dataset should have scene collisions on force-closure grasps";
  EXPECT_GT(minusOne, 0u) << "μ = −1 stays as the file has it";
}

// Posed label points of each object, and the distance of each to the nearest sampled point.
std::vector<float> labelToCloudDistances(const GsnetSample& s) {
  const KdTree3 tree(s.points);
  std::vector<float> out;
  for (const auto& o : s.objects)
    for (const auto& p : o.points) {
      const Eigen::Vector3f q = o.pose.leftCols<3>() * p + o.pose.col(3);
      out.push_back((s.points[static_cast<std::size_t>(tree.nearest(q))] - q).norm());
    }
  return out;
}

TEST(GsnetTrainingData, AugmentationMovesPointsAndPosesTogether) {
  GsnetTrainingData d = data();
  for (std::uint64_t seed : {1, 2, 3, 4}) {
    const GsnetSample plain = d.sample(0, seed, false), aug = d.sample(0, seed, true);
    EXPECT_LE(std::abs(aug.rotationAngle), M_PI / 6);
    ASSERT_EQ(plain.cloudRows, aug.cloudRows);
    for (std::size_t i = 0; i < plain.points.size(); i += 97)
      ASSERT_LT((aug.augmentation * plain.points[i] - aug.points[i]).norm(), 1e-6f);
    const std::vector<float> a = labelToCloudDistances(plain), b = labelToCloudDistances(aug);
    ASSERT_EQ(a.size(), b.size());
    std::size_t near = 0;
    for (std::size_t i = 0; i < a.size(); ++i) {
      ASSERT_NEAR(a[i], b[i], 1e-5f);
      near += b[i] < 0.005f;
    }
    // Label points cover the whole model, the camera sees about half of it.
    EXPECT_GT(near, a.size() / 4) << near << " of " << a.size() << " within 5 mm";
  }
}

TEST(GsnetTrainingData, MirrorFlipsPoseHandedness) {
  GsnetTrainingData d = data();
  bool sawMirror = false, sawPlain = false;
  for (std::uint64_t seed = 0; seed < 16 && !(sawMirror && sawPlain); ++seed) {
    const GsnetSample s = d.sample(1, seed, true);
    const float det = s.objects.at(0).pose.leftCols<3>().determinant();
    EXPECT_NEAR(det, s.mirrored ? -1.0f : 1.0f, 1e-4f);
    (s.mirrored ? sawMirror : sawPlain) = true;
  }
  EXPECT_TRUE(sawMirror && sawPlain);
}

TEST(GsnetTrainingData, GraspnessFileRowsAreUsedAndChecked) {
  const std::string root = linkedRoot("graspness");
  const GraspNetLayout layout(root);
  const std::size_t n = loadFrameGraspness(layout, 0, "kinect", 0, {}).points.size();
  std::vector<double> rows(n);
  for (std::size_t i = 0; i < n; ++i)
    rows[i] = static_cast<double>(i) / static_cast<double>(n);
  fs::create_directories(fs::path(layout.graspnessPath(0, "kinect", 0)).parent_path());
  writeGraspnessFile(layout.graspnessPath(0, "kinect", 0), rows);
  GsnetTrainingOptions strict;
  strict.computeMissingGraspness = false;
  GsnetTrainingData d = data(root, strict);
  const GsnetSample s = d.sample(0, 1, false);
  for (std::size_t i = 0; i < s.points.size(); ++i)
    ASSERT_EQ(s.graspness[i], static_cast<float>(rows[static_cast<std::size_t>(s.cloudRows[i])]));
  EXPECT_NE(errorOf([&] { d.sample(1, 1, false); }).find(layout.graspnessPath(0, "kinect", 1)),
            std::string::npos);
  writeGraspnessFile(layout.graspnessPath(0, "kinect", 0), std::vector<double>(n - 1, 0.5));
  // The loader keeps the frame it prepared; a new one reads the damaged file and refuses it.
  EXPECT_NO_THROW(d.sample(0, 2, false));
  EXPECT_NE(errorOf([&] { data(root, strict).sample(0, 1, false); }).find("rows"),
            std::string::npos);
}

TEST(GsnetTrainingData, AFrameIsReadOnceAndThenDrawnFromMemory) {
  const std::string root = linkedRoot("cached");
  const GraspNetLayout layout(root);
  GsnetTrainingData d = data(root);
  const GsnetSample first = d.sample(0, 1, false);
  const std::size_t bytes = d.cacheBytes();
  // Without its depth image the frame can no longer be read, but it need not be: the next
  // draws of it come from memory, and equal what a loader reading the files gives.
  const std::string depth = layout.depthPath(0, "kinect", 0);
  const std::string aside = depth + ".aside";
  fs::rename(depth, aside);
  const GsnetSample again = d.sample(0, 1, false);
  EXPECT_EQ(again.cloudRows, first.cloudRows);
  EXPECT_EQ(again.graspness, first.graspness);
  EXPECT_EQ(d.sample(0, 7, true).points.size(), first.points.size());
  EXPECT_EQ(d.cacheBytes(), bytes);
  EXPECT_FALSE(errorOf([&] { data(root).sample(0, 1, false); }).empty());
  fs::rename(aside, depth);
  // A budget of nothing still keeps the scene being drawn.
  GsnetTrainingOptions tiny;
  tiny.cacheBytes = 0;
  EXPECT_EQ(data(root, tiny).sample(0, 1, false).cloudRows, first.cloudRows);
}

TEST(GsnetTrainingData, BadInputsNameTheFile) {
  const std::string root = linkedRoot("bad");
  const GraspNetLayout layout(root);
  const int model = data().sample(0, 1, false).objects.at(0).modelId;
  // A graspness file for frame 0, so that its label files are read by the loader itself.
  const FrameGraspness g = loadFrameGraspness(layout, 0, "kinect", 0, {});
  fs::create_directories(fs::path(layout.graspnessPath(0, "kinect", 0)).parent_path());
  writeGraspnessFile(layout.graspnessPath(0, "kinect", 0), g.values);
  const std::string labelImage = layout.labelPath(0, "kinect", 1);
  fs::remove(labelImage);
  EXPECT_NE(errorOf([&] { data(root).sample(1, 1, false); }).find(labelImage), std::string::npos);
  fs::create_symlink(fs::absolute(GraspNetLayout(datasetRoot()).labelPath(0, "kinect", 1)),
                     labelImage);
  const std::string metaPath = layout.metaPath(0, "kinect", 1);
  fs::remove(metaPath);
  EXPECT_NE(errorOf([&] { data(root).sample(1, 1, false); }).find(metaPath), std::string::npos);
  const std::string label = layout.graspLabelPath(model);
  fs::remove(label);
  EXPECT_NE(errorOf([&] { data(root).sample(0, 1, false); }).find(label), std::string::npos);
  fs::create_symlink(fs::absolute(GraspNetLayout(datasetRoot()).graspLabelPath(model)), label);
  // Collision labels of one point per object: the wrong shape.
  const std::string collision = layout.collisionLabelPath(0);
  const std::string ids = layout.objectIdListPath(0);
  const std::size_t objects = readObjectIdList(ids).size();
  fs::remove(collision);
  std::vector<std::uint8_t> one(kG, 0);
  std::vector<NpzMember> members;
  for (std::size_t i = 0; i < objects; ++i)
    members.push_back({"arr_" + std::to_string(i), DType::Bool, {1, 300, 12, 4}, one.data()});
  writeNpz(collision, members);
  const std::string shape = errorOf([&] { data(root).sample(0, 1, false); });
  EXPECT_NE(shape.find(collision + "[arr_"), std::string::npos) << shape;
  EXPECT_NE(shape.find("300, 12, 4"), std::string::npos) << shape;
  fs::remove(collision);
  EXPECT_NE(errorOf([&] { data(root).sample(0, 1, false); }).find(collision), std::string::npos);
  fs::remove(ids);
  writeObjectIdList(ids, {});
  EXPECT_NE(errorOf([&] { data(root).sample(0, 1, false); }).find(ids), std::string::npos);
  EXPECT_THROW(GsnetTrainingData(root, "realsense", {0}), Error);
}

TEST(GsnetTrainingData, Timing) {
  GsnetTrainingData d = data();
  using Clock = std::chrono::steady_clock;
  const auto t0 = Clock::now();
  d.sample(0, 1, true);
  const auto t1 = Clock::now();
  d.sample(1, 1, true);
  const auto t2 = Clock::now();
  const auto ms = [](auto a, auto b) {
    return std::chrono::duration<double, std::milli>(b - a).count();
  };
  std::printf("first visit %.1f ms, cached scene %.1f ms, cache %.1f MB\n", ms(t0, t1), ms(t1, t2),
              static_cast<double>(d.cacheBytes()) / 1e6);
  EXPECT_GT(d.cacheBytes(), 0u);
}

}  // namespace
}  // namespace graspscope::io
