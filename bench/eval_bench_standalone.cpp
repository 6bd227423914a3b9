// graspscope: bench/eval_bench_standalone.cpp — GraspNet evaluation speed: one frame with 1024
// predicted-like grasps end to end and per stage, then a whole scene through evaluateDump.
//
//   build/bin/bench_eval [DATASET_ROOT]   (default out/default-dataset; generated when missing)
#include <Eigen/Geometry>
#include <cstdio>
#include <filesystem>
#include <random>

#include "bench/bench_timer.h"
#include "engine/core/log.h"
#include "io/dataset_grasps.h"
#include "io/eval_dataset.h"
#include "io/eval_run.h"
#include "io/grasp_files.h"
#include "io/synthetic_dataset.h"

namespace fs = std::filesystem;
using namespace graspscope;

namespace {

/// 1024 grasps like a network's: ground-truth grasps of the frame, moved by ~5 mm and turned
/// by a few degrees, with random scores, so every stage has work (duplicates for NMS, crowded
/// objects for the cap, near misses for collision and force closure).
GraspGroup predictedLike(const io::GraspNetLayout& layout, int frame, std::size_t n) {
  const GraspGroup gt = io::loadFrameGrasps(layout, 0, "kinect", frame, 1.2);
  std::mt19937 rng(7 + frame);
  std::normal_distribution<double> offset(0, 0.005), tilt(0, 0.08);
  std::uniform_real_distribution<double> score(0, 1);
  std::uniform_int_distribution<std::size_t> pick(0, gt.size() - 1);
  GraspGroup out;
  for (std::size_t i = 0; i < n; ++i) {
    Grasp g = gt[pick(rng)];
    g.translation += Eigen::Vector3d(offset(rng), offset(rng), offset(rng));
    const Eigen::Vector3d axis(tilt(rng), tilt(rng), tilt(rng));
    if (axis.norm() > 0)
      g.rotation =
          Eigen::AngleAxisd(axis.norm(), axis.normalized()).toRotationMatrix() * g.rotation;
    g.score = score(rng);
    out.push_back(g);
  }
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  Log::setLevel(LogLevel::Quiet);
  std::string root = argc > 1 ? argv[1] : "out/default-dataset";
  if (!io::GraspNetLayout::looksLikeDataset(root)) {
    root = (fs::temp_directory_path() / "graspscope_bench_eval_dataset").string();
    io::SynthOptions o;
    o.out = root;
    o.scenes = 1;
    o.frames = 8;
    o.minObjects = 6;
    o.maxObjects = 8;
    o.cameras = {"kinect"};
    io::generateSyntheticDataset(o);
  }
  const io::GraspNetLayout layout(root);
  const EvalOptions options;
  std::printf("dataset %s\n", root.c_str());

  bench::printHeader("one frame, 1024 grasps (scene 0, kinect, frame 0)");
  const GraspGroup grasps = predictedLike(layout, 0, 1024);
  std::optional<io::EvalSceneModels> models;
  bench::printRow("scene models (once per scene: PLY voxel sampling, OBJ → Embree)",
                  bench::timeRepeated(5, [&] { models.emplace(layout, 0, "kinect", options); }));
  EvalFrame frame;
  bench::printRow("frame: poses from XML + table grid",
                  bench::timeRepeated(7, [&] { frame = models->frame(0); }));
  std::vector<EvalStageTimes> times;
  FrameEvaluation last;
  const auto total = bench::timeRepeated(9, [&] {
    last = evaluateFrame(grasps, frame, options);
    times.push_back(last.times);
  });
  const auto stage = [&](double EvalStageTimes::*member) {
    std::vector<double> v;
    for (const auto& t : times)
      v.push_back(t.*member);
    return v;
  };
  bench::printRow("  NMS", stage(&EvalStageTimes::nms));
  bench::printRow("  posing models + table", stage(&EvalStageTimes::setup));
  bench::printRow("  object assignment", stage(&EvalStageTimes::assignment));
  bench::printRow("  per-object cap + top-50", stage(&EvalStageTimes::cut));
  bench::printRow("  collision + empty", stage(&EvalStageTimes::collision));
  bench::printRow("  force closure (mesh contacts)", stage(&EvalStageTimes::forceClosure));
  bench::printRow("evaluateFrame total", total);
  std::printf("%zu in, %zu after NMS, %zu after the cap, %zu evaluated; AP %.2f\n", last.input,
              last.afterNms, last.afterCap, last.evaluated, 100 * last.ap);

  const int frames = layout.frameCount(0, "kinect");
  const fs::path dump = fs::temp_directory_path() / "graspscope_bench_eval_dump";
  for (int f = 0; f < frames; ++f)
    io::writeGraspGroup(io::dumpPath(dump.string(), 0, "kinect", f),
                        predictedLike(layout, f, 1024));
  char title[96];
  std::snprintf(title, sizeof title, "whole scene: %d frames x 1024 grasps, frames in parallel",
                frames);
  bench::printHeader(title);
  io::EvalRequest q;
  q.dataset = root;
  q.dump = dump.string();
  q.scenes = {0};
  const auto scene = bench::timeRepeated(3, [&] { io::evaluateDump(q); });
  bench::printRow("evaluateDump (models, read dumps, evaluate, summarise)", scene);
  std::printf("per frame: %.1f ms (median scene time / %d)\n", bench::median(scene) / frames,
              frames);
  return 0;
}
