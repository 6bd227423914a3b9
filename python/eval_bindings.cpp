// graspscope: python/eval_bindings.cpp — graspness() and evaluate(): `graspscope graspness`
// for one frame and `graspscope eval`, through the same app functions as the verbs.
#include <map>
#include <mutex>

#include "app/session/eval_flags.h"
#include "app/session/explain_picture.h"
#include "app/session/explain_request.h"
#include "app/session/grasp_requests.h"
#include "app/session/import_capture_request.h"
#include "app/session/label_object_request.h"
#include "app/session/request_parsing.h"
#include "app/session/scene_annotation_script.h"
#include "engine/core/error.h"
#include "io/dataset/eval_results.h"
#include "io/dataset/run_comparison.h"
#include "python/bindings.h"

namespace graspscope::python {
namespace {

py::array_t<double> graspness(const std::string& root, int scene, int frame,
                              const std::string& camera, double friction,
                              const std::string& measure, bool objectLevel) {
  io::FrameGraspness g;
  {
    py::gil_scoped_release release;
    const io::GraspnessOptions o = app::graspnessOptions(friction, measure, objectLevel, camera);
    g = app::frameGraspness(root, scene, frame, camera, o);
  }
  const auto n = static_cast<py::ssize_t>(g.values.size());
  return ownedArray(std::move(g.values), {n, 1});  // the (N, 1) float64 the file holds
}

py::tuple evaluate(const std::string& dataset, const std::string& dump, const std::string& camera,
                   const std::string& scenes, const std::string& frames, int top, double maxWidth,
                   bool missingAsEmpty, const std::string& output, bool noVerdicts,
                   const py::object& memory) {
  app::EvalFlags flags;
  flags.dataset = dataset;
  flags.dump = dump;
  flags.camera = camera;
  flags.scenes = scenes;
  flags.frames = frames;
  flags.top = top;
  flags.maxWidth = maxWidth;
  flags.missingAsEmpty = missingAsEmpty;
  if (!memory.is_none()) {
    // {(scene, frame): grasps} checked like dump files, evaluated without writing any.
    auto held = std::make_shared<std::map<std::pair<int, int>, GraspGroup>>();
    for (const auto& [key, value] : memory.cast<py::dict>()) {
      const auto sf = key.cast<std::pair<int, int>>();
      (*held)[sf] = graspsFromArray(
          value, "dump[(" + std::to_string(sf.first) + ", " + std::to_string(sf.second) + ")]");
    }
    flags.memoryDump = std::move(held);
  }
  std::map<std::pair<int, int>, std::vector<double>> verdicts;
  std::mutex mutex;
  io::EvalRun run;
  {
    py::gil_scoped_release release;
    run = app::runEvaluation(flags, output, noVerdicts,
                             [&](int s, int f, const GraspGroup&, const FrameEvaluation& e) {
                               std::lock_guard lock(mutex);
                               verdicts[{s, f}] = io::verdictRows(e.verdicts);
                             });
  }
  std::array<std::size_t, 4> shape{};
  std::vector<double> acc = io::evalAccuracyArray(run, shape);
  py::dict v;
  const auto columns = static_cast<py::ssize_t>(io::verdictColumns().size());
  for (auto& [key, rows] : verdicts) {
    const auto n = static_cast<py::ssize_t>(rows.size()) / columns;
    v[py::make_tuple(key.first, key.second)] = ownedArray(std::move(rows), {n, columns});
  }
  return py::make_tuple(
      io::evalResultsJson(run),
      ownedArray(std::move(acc),
                 {static_cast<py::ssize_t>(shape[0]), static_cast<py::ssize_t>(shape[1]),
                  static_cast<py::ssize_t>(shape[2]), static_cast<py::ssize_t>(shape[3])}),
      v, io::verdictColumns());
}

}  // namespace

void bindEval(py::module_& m) {
  m.def("graspness", &graspness, py::arg("dataset"), py::arg("scene") = 0, py::arg("frame") = 0,
        py::arg("camera") = "kinect", py::arg("friction") = 0.8, py::arg("measure") = "feasible",
        py::arg("object_level") = false,
        R"(Ground-truth point graspness of one dataset frame (`graspscope graspness`): (N, 1)
float64, one value per point of GraspNet's masked cloud (the points of
load_frame(dataset, scene=, frame=, camera=, graspness=True)), min-max normalised. The
values the verb writes to graspness/scene_XXXX/<camera>/NNNN.npy; nothing is written.)");
  m.def(
      "_compare",
      [](const std::string& a, const std::string& nameA, const std::string& b,
         const std::string& nameB, std::size_t resamples, std::uint64_t seed, bool files,
         bool grasps) {
        if (resamples < 100) throw Error("resamples= must be at least 100");
        const io::EvalRun ra = io::parseEvalResults(a, nameA), rb = io::parseEvalResults(b, nameB);
        io::RunComparison c = io::compareRuns(ra, rb, nameA, nameB, resamples, seed);
        if (!grasps) {
          c.grasps.missing = "grasps=False was given";
        } else if (!files) {
          c.grasps.missing =
              "a results dict carries no verdict files: pass the results.json paths that "
              "graspscope eval (or evaluate(output=...)) wrote to compare grasp by grasp";
        } else {
          py::gil_scoped_release release;
          c.grasps = io::compareGrasps(ra, io::runFiles(ra, nameA), io::runFiles(rb, nameB));
        }
        return io::runComparisonJson(c);
      },
      py::arg("a"), py::arg("name_a"), py::arg("b"), py::arg("name_b"), py::arg("resamples"),
      py::arg("seed"), py::arg("files"), py::arg("grasps"),
      "compare() on two results JSON texts (`files`: the names are their paths): the "
      "comparison's JSON text.");
  m.def(
      "_explain",
      [](const std::string& dataset, const std::string& dump, const std::string& camera, int scene,
         int frame, long row, std::size_t top, double maxWidth, const std::string& output,
         int width, int height) {
        app::ExplainRequest q;
        q.dataset = dataset;
        q.dump = dump;
        q.camera = camera;
        q.scene = scene;
        q.frame = frame;
        q.row = row;
        q.top = top;
        q.maxWidth = maxWidth;
        if (!output.empty()) app::checkOutputPath(output, {dataset, dump}, ".png");
        py::gil_scoped_release release;
        const app::ExplainedGrasp x = app::explainDumpGrasp(q);
        if (!output.empty()) app::writeExplanationPicture(x, output, width, height);
        return app::explanationJson(x);
      },
      py::arg("dataset"), py::arg("dump"), py::arg("camera"), py::arg("scene"), py::arg("frame"),
      py::arg("row"), py::arg("top"), py::arg("max_width"), py::arg("output"), py::arg("width"),
      py::arg("height"), "explain(): the explanation's JSON text (and the picture).");
  m.def(
      "_label_object",
      [](const std::string& mesh, const std::string& dataset, int id, double scale, float spacing,
         int sdfDim, const std::string& name) {
        app::LabelObjectRequest q{mesh, dataset, id, scale, spacing, sdfDim, name};
        app::LabelObjectResult r;
        {
          py::gil_scoped_release release;
          r = app::labelObject(q);
        }
        py::dict d;
        d["triangles"] = r.triangles;
        d["label_points"] = r.labelPoints;
        d["extent"] = py::make_tuple(r.extent.x(), r.extent.y(), r.extent.z());
        d["labelled"] = r.labelled;
        d["seconds"] = r.seconds;
        d["repair"] = py::dict(
            py::arg("degenerate") = r.repair.degenerate,
            py::arg("duplicates") = r.repair.duplicates, py::arg("welded") = r.repair.welded,
            py::arg("unused") = r.repair.unused, py::arg("components") = r.repair.components,
            py::arg("watertight") = r.repair.watertight);
        return d;
      },
      py::arg("mesh"), py::arg("dataset"), py::arg("id"), py::arg("scale"), py::arg("spacing"),
      py::arg("sdf_dim"), py::arg("name"), "label_object(): what labelObject did.");
  m.def(
      "_import_capture",
      [](const std::vector<std::string>& colors, const std::vector<std::string>& depths,
         const std::string& intrinsics, std::optional<double> depthScale,
         const std::string& dataset, int scene, const std::string& camera,
         const std::string& cameraPoses, float workspaceHeight) {
        app::ImportCaptureRequest q;
        q.colors = colors;
        q.depths = depths;
        q.intrinsics = intrinsics;
        q.depthScale = depthScale;
        q.dataset = dataset;
        q.scene = scene;
        q.camera = camera;
        q.cameraPoses = cameraPoses;
        q.workspace.above = workspaceHeight;
        app::ImportCaptureResult r;
        {
          py::gil_scoped_release release;
          r = app::importCapture(q);
        }
        const auto& ws = r.firstFrame;
        py::dict d;
        d["camera_dir"] = r.cameraDir;
        d["frames"] = r.frames;
        d["size"] = py::make_tuple(r.width, r.height);
        d["intrinsics"] =
            py::dict(py::arg("fx") = r.intrinsics.fx, py::arg("fy") = r.intrinsics.fy,
                     py::arg("cx") = r.intrinsics.cx, py::arg("cy") = r.intrinsics.cy);
        d["depth_scale"] = r.depthScale;
        d["camera_height"] = ws.cameraHeight;
        d["plane_normal"] =
            py::make_tuple(ws.plane.normal.x(), ws.plane.normal.y(), ws.plane.normal.z());
        d["plane_inliers"] = ws.planeInliers;
        d["table_extent"] = py::make_tuple(ws.boundsMax.x() - ws.boundsMin.x(),
                                           ws.boundsMax.y() - ws.boundsMin.y());
        d["mask_fraction"] = r.meanMaskFraction;
        d["out_of_range"] = r.outOfRange;
        d["warnings"] = r.warnings;
        d["seconds"] = r.seconds;
        return d;
      },
      py::arg("colors"), py::arg("depths"), py::arg("intrinsics"), py::arg("depth_scale"),
      py::arg("dataset"), py::arg("scene"), py::arg("camera"), py::arg("camera_poses"),
      py::arg("workspace_height"), "import_capture(): what importCapture did.");
  m.def(
      "_annotate_scene",
      [](const std::string& dataset, int scene, const std::string& camera,
         const std::string& actionsJson) {
        const nlohmann::json actions = nlohmann::json::parse(actionsJson);
        for (std::size_t i = 0; i < actions.size(); ++i)
          app::checkSceneAction(actions[i], "actions=", i);
        std::vector<std::string> lines;
        py::gil_scoped_release release;
        app::SceneAnnotation annotation({dataset, scene, camera});
        for (std::size_t i = 0; i < actions.size(); ++i) {
          try {
            lines.push_back(app::runSceneAction(annotation, actions[i]));
          } catch (const Error& e) {
            throw Error("actions=", "action " + std::to_string(i) + ": " + e.what());
          }
        }
        return lines;
      },
      py::arg("dataset"), py::arg("scene"), py::arg("camera"), py::arg("actions"),
      "annotate_scene(): one line per action.");
  m.def("_evaluate", &evaluate, py::arg("dataset"), py::arg("dump"), py::arg("camera"),
        py::arg("scenes"), py::arg("frames"), py::arg("top"), py::arg("max_width"),
        py::arg("missing_as_empty"), py::arg("output"), py::arg("no_verdicts"),
        py::arg("memory") = py::none(),
        "evaluate() on a dump folder: (results JSON text, accuracy, {(scene, frame): verdicts}, "
        "verdict columns).");
}

}  // namespace graspscope::python
