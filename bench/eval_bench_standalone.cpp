// graspscope: bench/eval_bench_standalone.cpp — GraspNet evaluation speed: one frame with 1024
// predicted-like grasps end to end and per stage, then a whole scene through evaluateDump.
//
//   build/bin/bench_eval [DATASET_ROOT [EVAL_PARITY_DIR]]
//   (default out/default-dataset, generated when missing; EVAL_PARITY_DIR is
//   ../shared/data/fixtures/eval_parity, whose models all carry textured.sdf)
#include <Eigen/Geometry>
#include <cstdio>
#include <filesystem>
#include <random>

#include "bench/bench_args.h"
#include "bench/bench_timer.h"
#include "engine/core/log.h"
#include "io/dataset/dataset_grasps.h"
#include "io/dataset/eval_dataset.h"
#include "io/dataset/eval_run.h"
#include "io/dataset/synthetic_dataset.h"
#include "io/formats/grasp_files.h"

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

// The force-closure stage per grasp that reached it (collision-free, evaluated).
void printForceClosurePerGrasp(const FrameEvaluation& e, const std::vector<double>& stageMs) {
  std::size_t scored = 0;
  for (const auto& v : e.verdicts)
    scored += v.contactModel != ContactModel::None ? 1 : 0;
  if (scored)
    std::printf("force closure: %zu grasps scored, %.1f us per grasp (median stage time)\n", scored,
                1000 * bench::median(stageMs) / static_cast<double>(scored));
}

/// The eval_parity fixture (every model with textured.sdf): its pert dump of frame 0 grown to
/// 1024 rows by jittered copies, through dex-net's SDF contacts.
void benchParityDataset(const std::string& parity) {
  const io::GraspNetLayout layout(parity + "/dataset");
  const EvalOptions options;
  bench::printHeader("eval_parity fixture (textured.sdf contacts), frame 0, 1024 grasps");
  std::optional<io::EvalSceneModels> models;
  bench::printRow("scene models (PLY voxel sampling, textured.sdf parse)",
                  bench::timeRepeated(3, [&] { models.emplace(layout, 0, "kinect", options); }));
  const GraspGroup base = io::readDump(io::dumpPath(parity + "/dumps/pert", 0, "kinect", 0));
  std::mt19937 rng(11);
  std::normal_distribution<double> offset(0, 0.003);
  std::uniform_real_distribution<double> score(0, 1);
  GraspGroup grasps = base;
  for (std::size_t i = 0; grasps.size() < 1024; ++i) {
    Grasp g = base[i % base.size()];
    g.translation += Eigen::Vector3d(offset(rng), offset(rng), offset(rng));
    g.score = score(rng);
    grasps.push_back(g);
  }
  const EvalFrame frame = models->frame(0);
  std::vector<double> fc;
  FrameEvaluation last;
  const auto total = bench::timeRepeated(9, [&] {
    last = evaluateFrame(grasps, frame, options);
    fc.push_back(last.times.forceClosure);
  });
  bench::printRow("  force closure (dex-net SDF)", fc);
  bench::printRow("evaluateFrame total", total);
  std::printf("%zu in, %zu after NMS, %zu evaluated; AP %.2f\n", last.input, last.afterNms,
              last.evaluated, 100 * last.ap);
  printForceClosurePerGrasp(last, fc);
}

}  // namespace

int main(int argc, char** argv) {
  bench::checkBenchArgs(
      argc, argv,
      "Times eval (AP and verdicts) on a synthetic dataset, and on a parity dataset when given.",
      {{"DATASET_ROOT", bench::BenchArg::Kind::Path,
        "dataset to evaluate (default out/default-dataset, else a new synthetic one)"},
       {"PARITY_ROOT", bench::BenchArg::Kind::Path, "a second dataset, timed on its own"}});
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
  const std::string fcName =
      std::string("  force closure (") + models->contactModels().begin()->second + ")";
  bench::printRow(fcName.c_str(), stage(&EvalStageTimes::forceClosure));
  bench::printRow("evaluateFrame total", total);
  std::printf("%zu in, %zu after NMS, %zu after the cap, %zu evaluated; AP %.2f\n", last.input,
              last.afterNms, last.afterCap, last.evaluated, 100 * last.ap);
  printForceClosurePerGrasp(last, stage(&EvalStageTimes::forceClosure));
  if (argc > 2) benchParityDataset(argv[2]);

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
