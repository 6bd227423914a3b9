// graspscope: bench/picking_bench_standalone.cpp — CPU picking for the interactive viewer:
// pickPoint and pointsInBrush over random clouds, pickGrasp over 1024 grasps, 1280×720 view.
//
// usage: bench_picking
#include <sched.h>

#include <Eigen/Geometry>
#include <cstdio>
#include <string>

#include "bench/bench_args.h"
#include "bench/bench_timer.h"
#include "engine/core/parallel.h"
#include "engine/core/random.h"
#include "engine/interaction/camera_controller.h"
#include "engine/interaction/picking.h"

using namespace graspscope;
using bench::printRow;
using bench::timeRepeated;

namespace {

constexpr int kRuns = 50;

std::vector<Eigen::Vector3f> randomBox(std::size_t n, std::uint64_t seed) {
  SplitMix64 rng(seed);
  std::vector<Eigen::Vector3f> points(n);
  for (auto& p : points)
    p = Eigen::Vector3f(rng.uniform() - 0.5, rng.uniform() - 0.5, rng.uniform() - 0.5);
  return points;
}

// Grasps scattered through the same box with uniform random rotations.
GraspGroup randomGrasps(std::size_t n, std::uint64_t seed) {
  SplitMix64 rng(seed);
  GraspGroup out(n);
  for (auto& g : out) {
    const Eigen::Quaterniond q(rng.uniform() - 0.5, rng.uniform() - 0.5, rng.uniform() - 0.5,
                               rng.uniform() - 0.5);
    g.score = rng.uniform();
    g.width = 0.02 + 0.08 * rng.uniform();
    g.depth = 0.01 + 0.03 * rng.uniform();
    g.rotation = q.normalized().toRotationMatrix();
    g.translation = {rng.uniform() - 0.5, rng.uniform() - 0.5, rng.uniform() - 0.5};
  }
  return out;
}

// Runs `body` with this thread (and the threads it starts) restricted to CPU 0, so the
// "one core" rows measure the work itself, not how many cores the machine has.
template <class Body>
void onOneCore(Body body) {
  cpu_set_t saved, one;
  sched_getaffinity(0, sizeof saved, &saved);
  CPU_ZERO(&one);
  CPU_SET(0, &one);
  sched_setaffinity(0, sizeof one, &one);
  body();
  sched_setaffinity(0, sizeof saved, &saved);
}

}  // namespace

int main(int argc, char** argv) {
  bench::checkBenchArgs(
      argc, argv, "Times CPU picking (points, brush, grippers) on a synthetic million-point cloud.",
      {});
  Aabb box;
  box.min = Eigen::Vector3f::Constant(-0.5f);
  box.max = Eigen::Vector3f::Constant(0.5f);
  CameraController camera;
  camera.width = 1280;
  camera.height = 720;
  const ViewSpec view = camera.reset(box).toViewSpec();
  const Eigen::Vector2d centre(639.5, 359.5), corner(5, 5);
  std::printf("view 1280x720 around a 1 m box; %u worker threads\n", workerCount());

  bench::printHeader("pickPoint (radius 4 px) and pointsInBrush (radius 20 px), cursor at centre");
  for (std::size_t n : {20000u, 513688u, 1000000u}) {
    const std::vector<Eigen::Vector3f> points = randomBox(n, 17 + n);
    const std::string size = std::to_string(n) + " points";
    std::optional<PointPick> pick;
    printRow("pickPoint, " + size,
             timeRepeated(kRuns, [&] { pick = pickPoint(points, view, centre); }));
    onOneCore([&] {
      printRow("pickPoint, " + size + ", one core",
               timeRepeated(kRuns, [&] { pick = pickPoint(points, view, centre); }));
    });
    std::vector<std::size_t> painted;
    printRow("pointsInBrush, " + size,
             timeRepeated(kRuns, [&] { painted = pointsInBrush(points, view, centre, 20.0); }));
    if (!pick) std::printf("| (no point under the cursor) | | | | |\n");
    std::printf("| (brush painted %zu points) | | | | |\n", painted.size());
  }

  bench::printHeader("pickGrasp, 1024 grasps (graspnetAPI drawing gripper)");
  const DrawingGripper gripper{0.004, 0.004, 0.04, 0.02};
  const GraspGroup grasps = randomGrasps(1024, 5);
  std::optional<std::size_t> hit;
  printRow("pickGrasp, 1024 grasps, cursor at centre",
           timeRepeated(kRuns, [&] { hit = pickGrasp(grasps, view, centre, 4.0, gripper); }));
  printRow("pickGrasp, 1024 grasps, cursor on empty corner",
           timeRepeated(kRuns, [&] { hit = pickGrasp(grasps, view, corner, 4.0, gripper); }));
  return 0;
}
