// graspscope: bench/synth_bench.cpp — the look-ahead label search on one object of about
// 3,000 label points × 14,400 grasps, plus that object's scene collision labels, and frame
// rendering, on the build machine. Labels are graded on the model's SDF (dim 100, built first
// and timed on its own).
//
// usage: bench_synth [POINTS] [MODEL_ID]
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>

#include "app/cli/huge_pages.h"
#include "bench/bench_args.h"
#include "engine/core/parallel.h"
#include "engine/geometry/mesh_sampling.h"
#include "engine/geometry/sdf_builder.h"
#include "engine/synth/frame_renderer.h"
#include "engine/synth/grasp_labeler.h"
#include "engine/synth/object_library.h"
#include "engine/synth/scene_collision.h"
#include "engine/synth/scene_layout.h"
#include "io/dataset/graspnet_layout.h"
#include "io/formats/grasp_files.h"
#include "io/formats/grasp_label_files.h"

using namespace graspscope;

namespace {
double seconds(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}
std::vector<Eigen::Vector3f> pointsOf(const std::vector<SurfaceSample>& s) {
  std::vector<Eigen::Vector3f> p;
  for (const auto& x : s)
    p.push_back(x.point);
  return p;
}
}  // namespace

int main(int argc, char** argv) {
  bench::checkBenchArgs(
      argc, argv, "Times the look-ahead grasp labeller on one library model.",
      {{"POINTS", bench::BenchArg::Kind::Count, "label points wanted (default 3000)"},
       {"MODEL_ID", bench::BenchArg::Kind::Text, "library model id (default 6)"}});
  app::reexecWithHugePages(argc, argv);
  const std::size_t wantPoints = argc > 1 ? std::strtoul(argv[1], nullptr, 10) : 3000;
  const int modelId = argc > 2 ? std::atoi(argv[2]) : 6;
  const std::vector<ObjectModel> library = makeObjectLibrary(18, 1);
  const ObjectModel& m = library[static_cast<std::size_t>(modelId)];
  // Spacing for about wantPoints points (sampleSurfaceEven keeps ~0.58·area/spacing²).
  const float spacing =
      static_cast<float>(std::sqrt(0.58 * m.mesh.surfaceArea() / static_cast<double>(wantPoints)));
  const auto labelPoints = pointsOf(sampleSurfaceEven(m.mesh, spacing, 11));
  const auto collisionPoints = pointsOf(sampleSurfaceEven(m.mesh, 0.003f, 12));
  GraspLabelOptions options;
  options.gripper = io::defaultGripperSpec().evaluation;
  std::printf("model %s: %zu label points (spacing %.4f m), %zu collision points, %u threads\n",
              m.name.c_str(), labelPoints.size(), spacing, collisionPoints.size(), workerCount());

  auto t0 = std::chrono::steady_clock::now();
  const auto sdf = std::make_shared<const SdfGrid>(buildSdf(m.mesh));
  const double sdfSeconds = seconds(t0);
  t0 = std::chrono::steady_clock::now();
  const GraspLabeler labeler(m.mesh, sdf, collisionPoints, options);
  const std::size_t n = labelPoints.size();
  std::vector<float> offsets(n * kGraspsPerPoint * 3), scores(n * kGraspsPerPoint);
  std::vector<std::uint8_t> collision(n * kGraspsPerPoint);
  parallelFor(
      n,
      [&](std::size_t a, std::size_t b) {
        for (std::size_t i = a; i < b; ++i)
          labeler.label(labelPoints[i], {scores.data() + i * kGraspsPerPoint,
                                         offsets.data() + i * kGraspsPerPoint * 3,
                                         collision.data() + i * kGraspsPerPoint});
      },
      1);
  const double labelSeconds = seconds(t0);
  std::size_t graspable = 0, collided = 0;
  for (std::size_t i = 0; i < scores.size(); ++i) {
    graspable += scores[i] > 0;
    collided += collision[i];
  }

  // Scene collision labels of this object in a cluttered scene with 7 others.
  SplitMix64 rng(5);
  LayoutOptions lo;
  lo.minObjects = lo.maxObjects = 8;
  std::vector<PlacedObject> objects = layoutScene(library, lo, rng);
  int k = -1;
  for (std::size_t i = 0; i < objects.size(); ++i)
    if (objects[i].modelId == modelId) k = static_cast<int>(i);
  if (k < 0) {  // make sure the benchmarked model is in the scene
    objects[0].modelId = modelId;
    k = 0;
  }
  std::vector<std::vector<Eigen::Vector3f>> posed;
  for (const auto& o : objects) {
    auto pts =
        pointsOf(sampleSurfaceEven(library[static_cast<std::size_t>(o.modelId)].mesh, 0.003f, 13));
    for (auto& p : pts)
      p = (o.objectToTable.topLeftCorner<3, 3>() * p.cast<double>() +
           o.objectToTable.topRightCorner<3, 1>())
              .cast<float>();
    posed.push_back(pts);
  }
  t0 = std::chrono::steady_clock::now();
  const SceneCollisionLabeler scene(posed, options.gripper, options.maxWidth);
  std::vector<std::uint8_t> sceneCollision(n * kGraspsPerPoint);
  parallelFor(
      n,
      [&](std::size_t a, std::size_t b) {
        for (std::size_t i = a; i < b; ++i)
          scene.label(k, objects[static_cast<std::size_t>(k)].objectToTable, labelPoints[i],
                      offsets.data() + i * kGraspsPerPoint * 3,
                      collision.data() + i * kGraspsPerPoint,
                      sceneCollision.data() + i * kGraspsPerPoint);
      },
      1);
  const double sceneSeconds = seconds(t0);
  std::size_t sceneCollided = 0;
  for (auto c : sceneCollision)
    sceneCollided += c;

  // Writing both files (streamed, deflate level 1), as `graspscope synth` does.
  t0 = std::chrono::steady_clock::now();
  const std::string dir =
      std::filesystem::temp_directory_path().string() + "/graspscope_bench_synth";
  {
    io::GraspLabelWriter w(dir + "/labels.npz", labelPoints);
    for (std::size_t b = 0; b < n; b += 32) {
      const std::size_t c = std::min<std::size_t>(32, n - b);
      w.append(c, offsets.data() + b * kGraspsPerPoint * 3, collision.data() + b * kGraspsPerPoint,
               scores.data() + b * kGraspsPerPoint);
    }
    w.finish();
    io::CollisionLabelWriter cw(dir + "/collision_labels.npz");
    cw.beginObject(0, n);
    cw.append(n, sceneCollision.data());
    cw.finish();
  }
  const double writeSeconds = seconds(t0);
  const double megabytes =
      static_cast<double>(std::filesystem::file_size(dir + "/labels.npz") +
                          std::filesystem::file_size(dir + "/collision_labels.npz")) /
      1e6;
  std::filesystem::remove_all(dir);

  t0 = std::chrono::steady_clock::now();
  const SyntheticScene synth(library, objects);
  const auto poses = hemisphereTrajectory(4, {});
  for (const auto& p : poses)
    renderFrame(synth, io::graspNetIntrinsics("kinect"), p);
  const double renderSeconds = seconds(t0) / 4;

  const double grasps = static_cast<double>(n) * kGraspsPerPoint;
  std::printf("\n| stage | seconds | per grasp |\n|---|---|---|\n");
  std::printf("| model SDF, %d x %d x %d (buildSdf, dim 100) | %.2f | |\n", sdf->dims.x(),
              sdf->dims.y(), sdf->dims.z(), sdfSeconds);
  std::printf("| object labels: %zu points x 14400 = %.1fM grasps | %.2f | %.2f us |\n", n,
              grasps / 1e6, labelSeconds, labelSeconds / grasps * 1e6);
  std::printf("| scene collision labels of that object (8-object scene) | %.2f | %.2f us |\n",
              sceneSeconds, sceneSeconds / grasps * 1e6);
  std::printf("| write labels.npz + collision_labels.npz (%.0f MB, deflate level 1) | %.2f | |\n",
              megabytes, writeSeconds);
  std::printf("| **total** | **%.2f** | |\n",
              sdfSeconds + labelSeconds + sceneSeconds + writeSeconds);
  std::printf("| render one 1280x720 frame (depth, rgb, label) | %.3f | |\n", renderSeconds);
  std::printf(
      "\nforce-closure within the ladder: %.1f %% of grasps; self-collision %.1f %%; scene "
      "collision %.1f %%\n",
      100.0 * graspable / grasps, 100.0 * collided / grasps, 100.0 * sceneCollided / grasps);
  return 0;
}
