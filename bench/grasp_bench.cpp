// graspscope: bench/grasp_bench.cpp — grasp NMS (spatial hash vs the O(N²) definition, same
// run) and the model-free collision detector on the real frame.
//
// usage: bench_grasps [FIXTURES_DIR] [FRAME_DIR]
#include <Eigen/Geometry>
#include <cstdio>
#include <filesystem>

#include "app/cli/huge_pages.h"
#include "bench/bench_args.h"
#include "bench/bench_timer.h"
#include "engine/core/random.h"
#include "engine/grasp/grasp_nms.h"
#include "engine/grasp/model_free_collision.h"
#include "io/dataset/input.h"
#include "io/formats/grasp_files.h"

using namespace graspscope;
using bench::printRow;
using bench::timeRepeated;

namespace {

// Grasps scattered like a dense prediction over a table top: translations uniform in a
// 0.4 × 0.4 × 0.15 m box, rotations uniform, scores uniform.
GraspGroup sceneLikeGrasps(std::size_t n, std::uint64_t seed) {
  SplitMix64 rng(seed);
  GraspGroup out(n);
  for (auto& g : out) {
    const Eigen::Quaterniond q(rng.uniform() - 0.5, rng.uniform() - 0.5, rng.uniform() - 0.5,
                               rng.uniform() - 0.5);
    g.score = rng.uniform();
    g.rotation = q.normalized().toRotationMatrix();
    g.translation = {0.4 * rng.uniform() - 0.2, 0.4 * rng.uniform() - 0.2,
                     0.5 + 0.15 * rng.uniform()};
  }
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  bench::checkBenchArgs(
      argc, argv,
      "Times grasp NMS and the collision check on the shared fixtures and the real frame.",
      {{"FIXTURES_DIR", bench::BenchArg::Kind::Path, "../shared/data/fixtures"},
       {"FRAME_DIR", bench::BenchArg::Kind::Path, "../shared/data/graspnet-baseline"}});
  app::reexecWithHugePages(argc, argv);
  const std::string fixtures = argc > 1 ? argv[1] : GRASPSCOPE_SHARED_DIR "/data/fixtures";
  const std::string frame = argc > 2 ? argv[2] : GRASPSCOPE_SHARED_DIR "/data/graspnet-baseline";

  bench::printHeader("grasp NMS (0.03 m, 30 deg): O(N^2) definition vs spatial hash, same run");
  for (std::size_t n : {1000u, 10000u, 100000u}) {
    const GraspGroup g = sceneLikeGrasps(n, 42 + n);
    std::vector<std::size_t> a, b;
    const int reps = n >= 100000 ? 1 : (n >= 10000 ? 5 : 21);
    const auto naive = timeRepeated(reps, [&] { a = graspNmsReference(g); });
    const auto fast = timeRepeated(n >= 100000 ? 5 : reps, [&] { b = graspNms(g); });
    printRow("definition, N=" + std::to_string(n) + " (kept " + std::to_string(a.size()) + ")",
             naive);
    printRow("spatial hash, N=" + std::to_string(n) +
                 (a == b ? " (identical output)" : " (OUTPUT DIFFERS)"),
             fast);
    std::printf("| speed-up N=%zu | %.1fx | | | |\n", n,
                bench::median(naive) / bench::median(fast));
  }

  if (!std::filesystem::exists(frame) || !std::filesystem::exists(fixtures)) {
    std::fprintf(stderr, "no real frame or fixtures: skipping the collision benchmark\n");
    return 0;
  }
  bench::printHeader(
      "model-free collision: 1024 grasps vs the real frame (513,688 points), voxel 0.01");
  const io::LoadedInput in = io::loadInput(frame, {});
  std::vector<Eigen::Vector3d> scene;
  for (const auto& p : in.cloud.positions)
    scene.push_back(p.cast<double>());
  const GraspGroup grasps = io::readGraspGroup(fixtures + "/collision_grasps_1024.npy");
  const DetectorGripper gripper = io::defaultGripperSpec().detector;
  std::unique_ptr<ModelFreeCollisionDetector> det;
  printRow("voxel down-sample + index", timeRepeated(9, [&] {
             det = std::make_unique<ModelFreeCollisionDetector>(scene, 0.01, gripper);
           }));
  std::vector<GraspCollision> r;
  printRow("detect 1024 grasps (parallel)", timeRepeated(15, [&] { r = det->detect(grasps); }));
  printRow("detect 1024 grasps (one thread)", timeRepeated(9, [&] {
             for (std::size_t i = 0; i < grasps.size(); ++i)
               r[i] = det->detect(grasps[i]);
           }));
  printRow("whole check (down-sample + detect)", timeRepeated(9, [&] {
             const ModelFreeCollisionDetector d(scene, 0.01, gripper);
             r = d.detect(grasps);
           }));
  std::printf("\nvoxels: %zu; collide: %zd of %zu\n", det->voxelPoints().size(),
              std::count_if(r.begin(), r.end(), [](const auto& c) { return c.collides; }),
              r.size());
  return 0;
}
