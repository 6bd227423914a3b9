// graspscope: tests/io/dataset/eval_test_dataset.h — a small synthetic dataset (the viewer tests'
// fixture: one scene, two kinect frames, five objects) with two dumps in graspnetAPI's layout:
// the frames' ground-truth grasps and seeded random grasps around the objects.
#pragma once

#include <Eigen/Geometry>
#include <filesystem>
#include <string>
#include <vector>

#include "engine/core/log.h"
#include "engine/core/random.h"
#include "io/dataset/dataset_grasps.h"
#include "io/dataset/eval_dataset.h"
#include "io/dataset/synthetic_dataset.h"
#include "io/formats/grasp_files.h"
#include "io/formats/npy.h"
#include "tests/support/shared_dataset.h"

namespace graspscope::test {

struct EvalTestDataset {
  std::string root, gtDump, randomDump;
  int frames = 2;
};

/// A GraspGroup as GSNet dumps it: (N, 17) float32.
inline void writeFloat32Dump(const std::string& path, const GraspGroup& g) {
  std::vector<float> rows;
  rows.reserve(g.size() * kGraspRowLength);
  for (const Grasp& x : g)
    for (double v : x.toRow())
      rows.push_back(static_cast<float>(v));
  io::writeNpy(path, io::DType::Float32, {g.size(), static_cast<std::size_t>(kGraspRowLength)},
               rows.data());
}

/// `n` grasps with uniformly random rotations, widths, depths and scores, their points uniform
/// in the frame's objects' box grown by 2 cm.
inline GraspGroup randomFrameGrasps(const EvalFrame& f, std::size_t n, std::uint64_t seed) {
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(1e9), hi = -lo;
  for (std::size_t i = 0; i < f.objects.size(); ++i)
    for (const auto& p : f.objects[i]->sampledPoints) {
      const Eigen::Vector3d q =
          f.poses[i].topLeftCorner<3, 3>() * p + f.poses[i].topRightCorner<3, 1>();
      lo = lo.cwiseMin(q);
      hi = hi.cwiseMax(q);
    }
  lo.array() -= 0.02;
  hi.array() += 0.02;
  SplitMix64 rng(seed);
  GraspGroup g;
  for (std::size_t i = 0; i < n; ++i) {
    // Gaussian quaternion (Box–Muller) → uniform rotation.
    double q[4];
    for (double& c : q)
      c = std::sqrt(-2 * std::log(1 - rng.uniform())) * std::cos(2 * M_PI * rng.uniform());
    Grasp x;
    x.rotation = Eigen::Quaterniond(q[0], q[1], q[2], q[3]).normalized().toRotationMatrix();
    for (int k = 0; k < 3; ++k)
      x.translation[k] = lo[k] + (hi[k] - lo[k]) * rng.uniform();
    x.width = 0.01 + 0.09 * rng.uniform();
    x.depth = 0.01 * static_cast<double>(1 + rng.below(4));
    x.score = rng.uniform();
    g.push_back(x);
  }
  return g;
}

/// Generates (or finds) the dataset and both dumps; deterministic, so processes that race on
/// it write the same bytes (every file lands atomically).
inline const EvalTestDataset& evalTestDataset() {
  static const EvalTestDataset d = [] {
    namespace fs = std::filesystem;
    Log::setLevel(LogLevel::Quiet);
    EvalTestDataset s;
    s.root = sharedSyntheticDataset();  // the viewer suite's dataset: 2 frames
    const fs::path dumps = fs::path(GRASPSCOPE_TEST_OUTPUT_DIR) / "eval_dumps_seed5";
    s.gtDump = (dumps / "gt").string();
    s.randomDump = (dumps / "random").string();
    const io::GraspNetLayout layout(s.root);
    const io::EvalSceneModels models(layout, 0, "kinect", EvalOptions{});
    for (int f = 0; f < s.frames; ++f) {
      const std::string gt = io::dumpPath(s.gtDump, 0, "kinect", f);
      if (!fs::exists(gt)) writeFloat32Dump(gt, io::loadFrameGrasps(layout, 0, "kinect", f));
      const std::string rnd = io::dumpPath(s.randomDump, 0, "kinect", f);
      if (!fs::exists(rnd))
        io::writeGraspGroup(rnd, randomFrameGrasps(models.frame(f), 500, 100 + f));
    }
    return s;
  }();
  return d;
}

}  // namespace graspscope::test
