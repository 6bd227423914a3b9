// graspscope: app/cli/report_verb.cpp — `graspscope report`: evaluate a dump, then one headless
// picture per frame (GT graspness + the evaluated grasps coloured by verdict) and index.html.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <memory>

#include "app/cli/cli_support.h"
#include "app/cli/verbs.h"
#include "app/session/eval_flags.h"
#include "app/session/explain_picture.h"
#include "app/session/explain_request.h"
#include "app/session/framed_picture.h"
#include "app/session/picture_composer.h"
#include "app/session/scene_session.h"
#include "engine/core/error.h"
#include "engine/core/log.h"
#include "engine/core/progress.h"
#include "engine/eval/ap_decomposition.h"
#include "io/dataset/eval_dataset.h"
#include "io/dataset/report_page.h"
#include "io/formats/atomic_file.h"
#include "io/formats/grasp_files.h"
#include "io/formats/png_io.h"
#include "io/formats/view_spec_json.h"
#include "viewer/picture_renderer.h"

namespace graspscope::app {
using io::ReportFrame;
using io::reportFrameName;
using io::reportHtml;
using io::ReportPictures;
namespace {
namespace fs = std::filesystem;

struct ReportOptions {
  EvalFlags eval;
  std::string output, show = "evaluated", color = "graspness";
  std::string viewer = io::kDefaultViewerUrl;
  int width = 640;
  std::size_t closeups = 5;  ///< per frame, the worst lost positions drawn as explain does
};

/// The close-ups of a frame's worst lost positions: explain's picture of each, 360 × 270 without
/// legends, under the report's frames/ folder (reportCloseupName). The scene's models load once per
/// scene.
void renderCloseups(PictureRenderer& renderer, const ReportOptions& o, const io::EvalRequest& q,
                    int scene, int frame, const fs::path& dir,
                    std::unique_ptr<SceneExplainer>& explainer, int& explainerScene) {
  // Close-ups of an earlier report into the same folder would be linked as this one's.
  const std::string stem = fs::path(io::reportFrameName(scene, q.camera, frame)).stem().string();
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(dir / "frames", ec))
    if (const std::string name = entry.path().filename().string();
        name.rfind(stem + "_row_", 0) == 0)
      fs::remove(entry.path(), ec);
  if (o.closeups == 0) return;
  const std::string verdicts = io::verdictPath(q.verdictDir, scene, q.camera, frame);
  const std::string dump = io::dumpPath(q.dump, scene, q.camera, frame);
  if (!fs::exists(verdicts) || !fs::exists(dump)) return;  // a frame scored zero without a file
  const std::vector<LostPosition> worst =
      worstLostPositions(io::readVerdicts(verdicts), q.options.topK, o.closeups);
  if (worst.empty()) return;
  if (!explainer || explainerScene != scene) {
    explainer = std::make_unique<SceneExplainer>(q.dataset, q.camera, scene, q.options);
    explainerScene = scene;
  }
  std::vector<std::size_t> rows;
  for (const LostPosition& p : worst)
    rows.push_back(p.row);
  const std::vector<ExplainedGrasp> explained =
      explainer->explain(frame, dump, io::readDump(dump), rows);
  for (const ExplainedGrasp& x : explained)
    io::writePng((dir / io::reportCloseupName(scene, q.camera, frame, x.explanation.row)).string(),
                 renderExplanation(renderer, x, 360, 270, false));
}

std::string rectJson(const PixelRect& r) {
  char buf[128];
  std::snprintf(buf, sizeof buf, "[%.1f, %.1f, %.1f, %.1f]", r.x0, r.y0, r.x1, r.y1);
  return buf;
}

// Beside each picture: its camera (`render --view` takes the "view" object) and its layout.
std::string layoutJson(const FramedPicture& p) {
  std::string legends;
  for (const PixelRect& r : p.legends)
    legends += (legends.empty() ? "" : ", ") + rectJson(r);
  return "{\n\"view\": " + io::viewSpecToJson(p.view) +
         ",\n\"scene_area\": " + rectJson(p.sceneArea) + ",\n\"legends\": [" + legends + "]\n}\n";
}

/// Draws one frame: the dataset frame from its own camera, the dump's grasps that `show`
/// selects, coloured by their verdicts.
void renderFrame(PictureRenderer& renderer, const ReportOptions& o, const io::EvalRequest& q,
                 int scene, int frame, const std::string& png, std::string& color) {
  SessionOptions so;
  so.input.input = q.dataset;
  so.input.scene = scene;
  so.input.frame = frame;
  so.input.camera = q.camera;
  const std::string dump = io::dumpPath(q.dump, scene, q.camera, frame);
  const std::string verdicts = io::verdictPath(q.verdictDir, scene, q.camera, frame);
  if (fs::exists(dump) && fs::exists(verdicts) && !io::readVerdicts(verdicts).empty()) {
    so.grasps = dump;
    so.verdicts = verdicts;
  }
  so.groundTruthGraspness = color == "graspness";
  std::optional<SceneSession> session;
  try {
    session.emplace(so);
  } catch (const Error& e) {
    if (color != "graspness") throw;
    // A dataset without grasp labels can still be evaluated; show its colours instead.
    Log::warn(std::string("report: no ground-truth graspness (") + e.what() +
              "); the pictures show RGB");
    color = "rgb";
    so.groundTruthGraspness = false;
    session.emplace(so);
  }
  PictureSettings s;
  s.color = color;
  s.colormap = color == "graspness" ? "viridis" : defaultColormapFor(color);
  if (color == "graspness") s.range = ValueRange{0.f, 1.f};
  s.top = 0;  // the filter picks the grasps; "evaluated" can exceed top-K with tied scores
  if (!so.verdicts.empty()) {
    s.graspColor = "verdict";
    s.verdictFilter = o.show;
  }
  const io::LoadedInput& in = session->input();
  if (!in.frame) throw Error(q.dataset, "frame " + std::to_string(frame) + " has no camera");
  const ViewSpec full = sensorView(in.frame->intrinsics);
  const int h = static_cast<int>(std::lround(full.height * double(o.width) / full.width));
  PictureComposer composer(*session, io::defaultGripperSpec());
  const FramedPicture picture =
      renderFramedPicture(renderer, *session, composer, s, resizeView(full, o.width, h));
  io::writePng(png, picture.image);
  io::writeFileAtomic(fs::path(png).replace_extension(".json").string(), layoutJson(picture));
}

// Every option that changes a picture: shards of one report must agree on them.
std::map<std::string, std::string> pictureParameters(const ReportOptions& o) {
  return {{"show", o.show},
          {"color", o.color},
          {"width", std::to_string(o.width)},
          {"closeups", std::to_string(o.closeups)},
          {"viewer", o.viewer}};
}

/// One picture per frame of `run` (in its order) under `dir`/frames.
std::vector<ReportFrame> renderFrames(const ReportOptions& o, const io::EvalRequest& q,
                                      const io::EvalRun& run, const fs::path& dir,
                                      std::string& color) {
  std::size_t total = 0;
  for (const auto& s : run.scenes)
    total += s.frames.size();
  std::vector<ReportFrame> frames;
  if (total == 0) return frames;  // an empty shard needs no GL context
  PictureRenderer renderer;
  Progress progress("report pictures", total);
  std::unique_ptr<SceneExplainer> explainer;
  int explainerScene = -1;
  for (const auto& s : run.scenes)
    for (const auto& f : s.frames) {
      const std::string name = reportFrameName(s.scene, q.camera, f.frame);
      renderFrame(renderer, o, q, s.scene, f.frame, (dir / name).string(), color);
      renderCloseups(renderer, o, q, s.scene, f.frame, dir, explainer, explainerScene);
      frames.push_back({s.scene, f, name, {}, {}});
      progress.advance();
    }
  progress.finish();
  return frames;
}

void runReport(const ReportOptions& o) {
  io::EvalRequest q = o.eval.request();
  if (o.width < 64 || o.width > 4096) throw Error("--width must be between 64 and 4096");
  if (!VerdictFilter::parse(o.show)) throw Error("--show: unknown verdict filter " + o.show);
  if (o.closeups > 5) throw Error("--closeups must be between 0 and 5 (the five listed per frame)");
  const fs::path dir(o.output);
  std::error_code ec;
  if (fs::exists(dir, ec) && !fs::is_directory(dir, ec))
    throw Error(o.output, "is a file; -o names the report folder");
  fs::create_directories(dir / "frames");
  q.verdictDir = (dir / "verdicts").string();
  if (o.eval.shardSpec()) {
    // This shard's verdicts and pictures, then its manifest; results.json and index.html are
    // merge's to write.
    const std::string shards = (dir / "shards").string();
    io::ShardManifest m = startEvalShard(q, shards, "report", pictureParameters(o));
    m.run = io::evaluateDump(q);
    std::string color = o.color;
    renderFrames(o, q, m.run, dir, color);
    io::writeShardManifest(shards, m);
    Log::info("shard " + q.shard.text() + ": " + std::to_string(m.items.size()) + " of " +
              std::to_string(m.itemsTotal) + " frames evaluated and drawn; when every shard is " +
              "done, run graspscope merge " + o.output);
    return;
  }
  const io::EvalRun run = io::evaluateDump(q);
  const std::string results = (dir / "results.json").string();
  io::writeEvalResults(results, run);
  printRun(run);
  std::string color = o.color;
  std::vector<ReportFrame> frames = renderFrames(o, q, run, dir, color);
  io::attachWorstLostPositions(frames, q.verdictDir, q.camera, run.topK, 5, dir.string());
  const std::string page = (dir / "index.html").string();
  ReportPictures pictures;
  pictures.color = color;
  pictures.colormap = color == "graspness" ? std::string("viridis") : defaultColormapFor(color);
  pictures.show = o.show;
  pictures.viewer = o.viewer == "none" ? "" : o.viewer;
  pictures.verdicts = "verdicts";  // the page's own folder holds them (q.verdictDir)
  io::writeFileAtomic(page, reportHtml(run, frames, "results.json", pictures));
  Log::info("wrote " + page + " (" + std::to_string(frames.size()) + " frames), " + results +
            " and the verdicts under " + q.verdictDir);
}

}  // namespace

void addReportVerb(CLI::App& root) {
  auto o = std::make_shared<ReportOptions>();
  CLI::App* verb = root.add_subcommand(
      "report",
      "Evaluate a dump and write a CI report: a picture per frame (GT graspness, grasps coloured "
      "by verdict), index.html with the AP tables, results.json and the verdicts");
  o->eval.add(*verb);
  verb->add_option("-o,--output", o->output, "Report folder (created)")->required();
  verb->add_option("--viewer", o->viewer,
                   "Where index.html's frame and grasp links open `graspscope serve` (none: no "
                   "links)")
      ->capture_default_str();
  verb->add_option("--show", o->show,
                   "Which grasps the pictures show (a --verdict-filter of render: evaluated, "
                   "failed, all, ...)")
      ->capture_default_str();
  verb->add_option("--color", o->color, "Point colours (graspness = ground truth, rgb, label)")
      ->capture_default_str();
  verb->add_option("--width", o->width, "Picture width in pixels (height from the camera)")
      ->capture_default_str()
      ->check(positiveInteger());
  verb->add_option("--closeups", o->closeups,
                   "Per frame, draw this many (0-5) of the five ranked grasps that lost the most "
                   "AP, as graspscope explain draws them (0: none)")
      ->capture_default_str();
  verb->callback([o] { runReport(*o); });
}

}  // namespace graspscope::app
