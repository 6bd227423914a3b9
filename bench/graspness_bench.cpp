// graspscope: bench/graspness_bench.cpp — ground-truth graspness of a whole 256-frame scene,
// per-scene set-up and per-frame cost, and peak memory.
//
// usage: bench_graspness [DATASET_ROOT]   (default: generate one 256-frame Kinect scene)
#include <sys/resource.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <vector>

#include "app/cli/huge_pages.h"
#include "bench/bench_args.h"
#include "bench/bench_timer.h"
#include "engine/core/log.h"
#include "io/dataset/graspness_files.h"
#include "io/dataset/synthetic_dataset.h"

using namespace graspscope;

int main(int argc, char** argv) {
  bench::checkBenchArgs(
      argc, argv,
      "Times ground-truth graspness over a dataset (default: a new 256-frame synthetic scene).",
      {{"DATASET_ROOT", bench::BenchArg::Kind::Path, "dataset in the GraspNet layout"}});
  app::reexecWithHugePages(argc, argv);
  Log::setLevel(LogLevel::Quiet);
  std::string root = argc > 1 ? argv[1] : "";
  if (root.empty()) {
    root = (std::filesystem::temp_directory_path() / "graspscope_bench_graspness").string();
    io::SynthOptions o;
    o.out = root;
    o.frames = 256;
    o.cameras = {"kinect"};
    o.minObjects = o.maxObjects = 8;
    o.labelSpacing =
        0.008f;  // a few hundred label points per object, like GraspNet's smaller objects
    o.seed = 21;
    const auto t0 = std::chrono::steady_clock::now();
    io::generateSyntheticDataset(o);  // resumable: a second run reuses it
    std::printf("dataset %s ready in %.1f s\n", root.c_str(),
                std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  }
  const io::GraspNetLayout layout(root);
  const int frames = layout.frameCount(0, "kinect");
  auto t0 = std::chrono::steady_clock::now();
  const io::SceneGraspness scene(layout, 0, {});
  const double setup = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::size_t labelPoints = 0;
  for (const auto& o : scene.objects())
    labelPoints += o.points.size();
  std::vector<double> perFrame;
  std::size_t points = 0;
  t0 = std::chrono::steady_clock::now();
  for (int f = 0; f < frames; ++f) {
    const auto f0 = std::chrono::steady_clock::now();
    const io::FrameGraspness g = io::computeFrameGraspness(layout, scene, "kinect", f);
    io::writeGraspnessFile(layout.graspnessPath(0, "kinect", f), g.values);
    perFrame.push_back(
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - f0).count());
    points += g.values.size();
  }
  const double total = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  std::printf("\n| measure | value |\n|---|---|\n");
  std::printf("| scene | 1 scene, %d frames, %zu objects, %zu label points x 14400 grasps |\n",
              frames, scene.objects().size(), labelPoints);
  std::printf("| per-scene label graspness (streams every label file once) | %.2f s |\n", setup);
  std::printf(
      "| per frame, median (load, mask, KD-tree nearest for %.0fk points, write) | %.1f ms |\n",
      static_cast<double>(points) / frames / 1000.0, bench::median(perFrame));
  std::printf("| per frame, max | %.1f ms |\n",
              *std::max_element(perFrame.begin(), perFrame.end()));
  std::printf("| whole scene (%d frames + set-up) | %.1f s = %.3f s/frame |\n", frames,
              total + setup, (total + setup) / frames);
  std::printf("| peak RSS | %.0f MB |\n", usage.ru_maxrss / 1024.0);
  return 0;
}
