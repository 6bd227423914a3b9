// graspscope: bench/viewer_frames.cpp — interactive frame time of the window: a scripted
// orbit drag (one mouse move per frame) with the panels shown, on the real frame (513,688
// points) and on the network's input size (20,000 points of it in a prediction bundle), with
// and without 50 grasps, and while the colouring switches field every frame. The full frame
// runs twice: with the window's level-of-detail draw while the camera moves, and without it.
//
// usage: xvfb-run -a -s "-screen 0 1400x900x24" bench_viewer_frames [FRAME_DIR] [STEPS] [FILTER]
// (FILTER: run only the cases whose name contains it, e.g. under perf)
#include <cstdio>
#include <filesystem>
#include <random>

#include "app/cli/huge_pages.h"
#include "app/controller/viewer_controller.h"
#include "bench/bench_args.h"
#include "bench/bench_timer.h"
#include "engine/core/log.h"
#include "io/dataset/input.h"
#include "io/formats/grasp_files.h"
#include "io/formats/prediction_bundle.h"
#include "viewer/window/viewer_window.h"

using namespace graspscope;
namespace fs = std::filesystem;

namespace {

// An orbit drag of `steps` mouse moves; with two fields, the colouring alternates between them
// on every frame instead (while the mouse hovers across the picture).
std::string script(int steps, const std::string& fieldA = "", const std::string& fieldB = "",
                   bool panels = true) {
  std::string actions = panels ? "" : "{\"ui\": false},";
  if (fieldA.empty()) {
    // Right of the left panel: replayed input goes through the panels as a person's does.
    actions += "{\"drag\": {\"from\": [450, 400], \"to\": [1050, 330], \"steps\": " +
               std::to_string(steps) + "}},";
  } else {
    for (int i = 0; i < steps; ++i) {
      actions += "{\"set\": {\"color\": \"" + (i % 2 ? fieldA : fieldB) + "\"}},";
      actions += "{\"move\": [" + std::to_string(450 + 600 * i / steps) + ", 360]},";
    }
  }
  return "{\"version\": 1, \"actions\": [" + actions + "{\"quit\": true}]}";
}

// At rest: the mouse hovers across the picture and over the panels, and every tenth step
// clicks a panel's title bar, while the camera and the colouring stay as they are. With
// `dragFirst`, an orbit drag comes first, so the max frame is the exact one after it stops.
std::string restScript(int steps, bool dragFirst) {
  std::string actions =
      dragFirst ? "{\"drag\": {\"from\": [450, 400], \"to\": [1050, 330], \"steps\": 20}}," : "";
  for (int i = 0; i < steps; ++i) {
    actions += "{\"move\": [" + std::to_string(60 + 1160 * i / steps) + ", " +
               std::to_string(200 + (i % 7) * 60) + "]},";
    if (i % 10 == 5) actions += "{\"click\": [150, 12]},";
  }
  return "{\"version\": 1, \"actions\": [" + actions + "{\"quit\": true}]}";
}

WindowStats play(const std::string& name, app::ViewerOptions o, const std::string& script,
                 bool stageTimes, std::size_t* points = nullptr) {
  o.replay = io::parseReplayScript(script, name);
  o.width = 1280;
  o.height = 720;
  app::ViewerController controller(o);
  WindowOptions w;
  w.visible = false;
  w.continuous = true;
  w.stageTimes = stageTimes;
  WindowStats s = runViewerWindow(controller, w);
  if (points) *points = controller.session().cloud().size();
  return s;
}

// Where a frame's time goes: the same replay with the GPU waited for after each stage.
void runStages(const std::string& filter, const std::string& name, const app::ViewerOptions& o,
               const std::string& script) {
  if (name.find(filter) == std::string::npos) return;
  const WindowStats s = play(name, o, script, true);
  std::vector<double> update, scene, panels, swap, total;
  for (std::size_t i = 5; i < s.stages.size(); ++i) {
    const FrameStages& f = s.stages[i];
    update.push_back(f.update);
    scene.push_back(f.scene);
    panels.push_back(f.panels);
    swap.push_back(f.swap);
    total.push_back(f.update + f.scene + f.panels + f.swap);
  }
  std::printf("| %s | %.1f | %.1f | %.1f | %.1f | %.1f |\n", name.c_str(), bench::median(update),
              bench::median(scene), bench::median(panels), bench::median(swap),
              bench::median(total));
  std::fflush(stdout);
}

void run(const std::string& filter, const std::string& name, const app::ViewerOptions& o,
         const std::string& script) {
  if (name.find(filter) == std::string::npos) return;
  std::size_t points = 0;
  const WindowStats s = play(name, o, script, false, &points);
  // The first frames compile shaders, upload and JIT: reported apart.
  const std::vector<double> steady(s.frameMs.begin() + 5, s.frameMs.end());
  std::printf("| %s | %zu | %.1f | %.1f | %.0f | %.1f | %zu |\n", name.c_str(), points,
              s.frameMs.front(), bench::median(steady), 1000.0 / bench::median(steady),
              *std::max_element(steady.begin(), steady.end()), steady.size());
  std::fflush(stdout);
}

}  // namespace

int main(int argc, char** argv) {
  bench::checkBenchArgs(
      argc, argv,
      "Times the window's frames (bench_viewer_frames) on the real frame: still, moving, at rest.",
      {{"FRAME_DIR", bench::BenchArg::Kind::Path, "../shared/data/graspnet-baseline"},
       {"STEPS", bench::BenchArg::Kind::Count, "frames per case (default 150)"},
       {"FILTER", bench::BenchArg::Kind::Text, "run only the cases whose name contains this"}});
  app::reexecWithHugePages(argc, argv);
  Log::setLevel(LogLevel::Quiet);
  const std::string frame = argc > 1 ? argv[1] : GRASPSCOPE_SHARED_DIR "/data/graspnet-baseline";
  const int steps = argc > 2 ? std::atoi(argv[2]) : 150;
  const std::string filter = argc > 3 ? argv[3] : "";
  const fs::path tmp = fs::temp_directory_path() / "graspscope_bench_viewer";
  fs::create_directories(tmp);

  // 20,000 points of the frame (GSNet samples its input from the masked cloud the same way),
  // with smooth made-up predictions and 50 grasps on them.
  const io::LoadedInput in = io::loadInput(frame, {});
  std::mt19937 rng(7);
  io::PredictionBundle b;
  std::uniform_int_distribution<std::size_t> pick(0, in.cloud.size() - 1);
  for (int i = 0; i < 20000; ++i)
    b.points.push_back(in.cloud.positions[pick(rng)]);
  for (const auto& p : b.points) {
    b.graspness.push_back(0.5f + 0.5f * std::sin(40.f * p.x()) * std::cos(40.f * p.y()));
    b.objectness.push_back(p.z() < 0.7f ? 0.9f : 0.1f);
  }
  GraspGroup grasps;
  for (int i = 0; i < 50; ++i) {
    Grasp g;
    g.translation = b.points[static_cast<std::size_t>(i) * 397].cast<double>();
    g.score = 0.02 * i;
    g.width = 0.06;
    grasps.push_back(g);
  }
  const std::string bundlePath = (tmp / "bundle_20k.npz").string(),
                    graspPath = (tmp / "grasps_50.npy").string();
  io::writePredictionBundle(bundlePath, b);
  io::writeGraspGroup(graspPath, grasps);

  std::printf(
      "| scene | points | first frame ms | median ms | fps | max ms | frames "
      "|\n|---|---|---|---|---|---|---|\n");
  app::ViewerOptions full;
  full.session.input.input = frame;
  full.settings.color = "rgb";
  full.gripper = io::defaultGripperSpec();
  run(filter, "real frame, RGB, panels, camera moving (level of detail)", full, script(steps));
  app::ViewerOptions exact = full;
  exact.interactivePointBudget = 0;  // every point in every frame, as before the LOD draw
  run(filter, "real frame, RGB, panels, camera moving, every point", exact, script(steps));
  app::ViewerOptions small = full;
  small.session.bundle = bundlePath;
  small.settings.color = "graspness_pred";
  run(filter, "20k bundle points, predicted graspness, panels", small, script(steps));
  app::ViewerOptions withGrasps = small;
  withGrasps.session.grasps = graspPath;
  run(filter, "20k points + 50 grasps, panels", withGrasps, script(steps));
  app::ViewerOptions everyPoint = withGrasps;
  everyPoint.interactivePointBudget = 0;  // all 20,000 points in every moving frame
  run(filter, "20k points + 50 grasps, panels, every point while moving", everyPoint,
      script(steps));
  run(filter, "20k points, colouring switches every frame", small,
      script(steps, "graspness_pred", "objectness"));
  run(filter, "real frame, colouring switches every frame", full, script(steps, "depth", "height"));
  run(filter, "20k points + 50 grasps, no panels, every point", everyPoint,
      script(steps, "", "", false));
  run(filter, "real frame, RGB, panels, at rest, hovering and clicking panels", full,
      restScript(steps, false));
  app::ViewerOptions uncached = full;
  uncached.cacheSceneAtRest = false;  // every frame draws every point: the window before
  run(filter, "real frame, RGB, panels, at rest, hovering and clicking panels, no cache", uncached,
      restScript(steps, false));
  run(filter, "real frame, RGB, panels, drag then rest (max = the exact frame after it)", full,
      restScript(steps, true));

  std::printf(
      "\nstages (median ms, GPU waited for after each)\n\n| scene | update | scene draw | "
      "panels | swap | sum |\n|---|---|---|---|---|---|\n");
  // Exact draws (every point): the stages of the picture itself, not of a level of detail.
  runStages(filter, "stages: 20k points + 50 grasps, panels", everyPoint, script(steps));
  runStages(filter, "stages: 20k points + 50 grasps, no panels", everyPoint,
            script(steps, "", "", false));
  app::ViewerOptions smallEvery = small;
  smallEvery.interactivePointBudget = 0;
  runStages(filter, "stages: 20k bundle points, panels", smallEvery, script(steps));
  runStages(filter, "stages: real frame, camera moving (level of detail)", full, script(steps));
  return 0;
}
