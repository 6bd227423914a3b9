// graspscope: tests/app/controller/viewer_fixture.cpp
#include "tests/app/controller/viewer_fixture.h"

#include <random>

#include "engine/core/log.h"
#include "io/dataset/dataset_grasps.h"
#include "io/dataset/input.h"
#include "io/dataset/synthetic_dataset.h"
#include "io/formats/grasp_files.h"
#include "io/formats/prediction_bundle.h"
#include "tests/support/shared_dataset.h"
#include "tests/support/test_paths.h"

namespace graspscope::test {
namespace fs = std::filesystem;

fs::path* ViewerDataset::dir_ = nullptr;
std::string ViewerDataset::grasps_, ViewerDataset::bundle_;

void ViewerDataset::SetUpTestSuite() {
  Log::setLevel(LogLevel::Quiet);
  // ctest runs every test in its own process: they share one dataset, which appears complete
  // or not at all (tests/support/shared_dataset). Each test copies it before writing.
  const std::string ds = sharedSyntheticDataset();
  dir_ = new fs::path(fs::path(ds).parent_path());
  const io::GraspNetLayout layout(ds);
  grasps_ = (*dir_ / "gt.npy").string();
  bundle_ = (*dir_ / "masked_bundle.npz").string();
  if (fs::exists(grasps_) && fs::exists(bundle_)) return;
  io::writeGraspGroup(grasps_, io::loadFrameGrasps(layout, 0, "kinect", 0));

  // A bundle as GSNet would dump it: 4,000 points of the frame's GraspNet-masked cloud (what
  // GSNet samples from), graspness and objectness per point, 64 seeds with view scores and
  // 12 × 4 grasp tables.
  io::InputOptions in;
  in.groundTruthGraspness = true;
  in.scene = 0;
  in.frame = 0;
  in.camera = "kinect";
  const io::LoadedInput frame = io::loadInput(ds, in);
  std::mt19937 rng(3);
  std::uniform_int_distribution<std::size_t> pick(0, frame.cloud.size() - 1);
  io::PredictionBundle b;
  const ScalarField* label = frame.cloud.field("label");
  for (int i = 0; i < 4000; ++i) {
    const std::size_t k = pick(rng);
    b.points.push_back(frame.cloud.positions[k]);
    const bool object = label->values[k] > 0;
    b.objectness.push_back(object ? 0.9f : 0.05f);
    b.graspness.push_back(object ? 0.2f + 0.6f * float(i % 5) / 4.f : 0.f);
    if (object && b.seeds.size() < 64) b.seeds.push_back(frame.cloud.positions[k]);
  }
  for (std::size_t s = 0; s < b.seeds.size(); ++s) {
    for (int v = 0; v < 300; ++v)
      b.viewScores.push_back(float((v * 7 + s) % 300) / 299.f);
    b.topViews.push_back(static_cast<int>((300 - s) % 300));
    for (int k = 0; k < 48; ++k) {
      b.graspScores.push_back(float(k) / 47.f);
      b.graspWidths.push_back(0.01f * float(k % 8));
    }
  }
  io::writePredictionBundle(bundle_, b);
}

void ViewerDataset::TearDownTestSuite() {
  delete dir_;
  dir_ = nullptr;
}

std::string ViewerDataset::freshRoot(const std::string& name) const {
  const fs::path root = fs::path(GRASPSCOPE_TEST_OUTPUT_DIR) / ("viewer_" + name);
  fs::remove_all(root);
  fs::copy(*dir_ / "ds", root, fs::copy_options::recursive);
  return root.string();
}

app::ViewerOptions ViewerDataset::options(const std::string& root) const {
  app::ViewerOptions o;
  o.session.input.input = root;
  o.session.grasps = grasps_;
  o.width = 640;
  o.height = 360;
  o.gripper = io::defaultGripperSpec();
  return o;
}

Eigen::Vector2d pixelOf(const ViewSpec& view, const Eigen::Vector3f& point) {
  const auto p = projectToPixel(view, point.cast<double>());
  EXPECT_TRUE(p.has_value());
  return p.value_or(Eigen::Vector2d::Zero());
}

std::size_t bestObjectPoint(const PointCloud& cloud, const std::string& field) {
  const ScalarField* label = cloud.field("label");
  const ScalarField* f = cloud.field(field);
  std::size_t best = 0;
  float bestValue = -1e30f;
  for (std::size_t i = 0; i < cloud.size(); ++i)
    if (label->values[i] > 0 && f->values[i] > bestValue) {
      bestValue = f->values[i];
      best = i;
    }
  return best;
}

}  // namespace graspscope::test
