// graspscope: app/cli/compare_verb.cpp — `graspscope compare A.json B.json`: what changed between
// two evaluations of one dataset, scene by scene and by cause, with a bootstrap interval and a
// sign test over the scenes.
#include <stdlib.h>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>

#include "app/cli/cli_support.h"
#include "app/cli/verbs.h"
#include "app/session/compare_pictures.h"
#include "app/session/eval_flags.h"
#include "app/session/request_parsing.h"
#include "engine/core/error.h"
#include "engine/core/log.h"
#include "engine/core/progress.h"
#include "io/dataset/compare_report.h"
#include "io/dataset/report_page.h"
#include "io/dataset/run_comparison.h"
#include "io/formats/atomic_file.h"
#include "io/formats/png_io.h"
#include "viewer/picture_renderer.h"

namespace graspscope::app {
namespace {

struct CompareFlags {
  std::string a, b, json, output;
  EvalFlags eval;  ///< for A or B given as a dump folder: evaluated first
  std::size_t framesShown = 8;
  int width = 560;
  std::size_t resamples = 10000;
  std::uint64_t seed = 0;
  bool noGrasps = false;
  std::string viewer = io::kDefaultViewerUrl;
};

void printTransitions(const io::RunTransitions& t) {
  if (!t.available) {
    std::printf("\ngrasp by grasp: not compared: %s\n", t.missing.c_str());
    return;
  }
  const GraspTransitions& o = t.overall;
  std::printf(
      "\ngrasp by grasp (same object, < 3 cm, < 30 deg): %zu matched, %zu of them changed; "
      "%zu only in A (gone), %zu only in B (new)\n%-18s",
      o.matchedCount(), o.changedCount(), o.goneCount(), o.addedCount(), "A \\ B");
  for (std::size_t u = 0; u < kGraspStateCount; ++u)
    std::printf(" %16s", graspStateName(static_cast<GraspState>(u)));
  std::printf(" %8s\n", "gone");
  for (std::size_t s = 0; s < kGraspStateCount; ++s) {
    std::printf("%-18s", graspStateName(static_cast<GraspState>(s)));
    for (std::size_t u = 0; u < kGraspStateCount; ++u)
      std::printf(" %16zu", o.matched[s][u]);
    std::printf(" %8zu\n", o.gone[s]);
  }
  std::printf("%-18s", "new");
  for (std::size_t u = 0; u < kGraspStateCount; ++u)
    std::printf(" %16zu", o.added[u]);
  std::printf("\n");
}

void printScore(const char* label, const io::ComparedScore& s) {
  std::printf("%-22s %7.2f %7.2f %+7.2f", label, 100 * s.apA, 100 * s.apB, 100 * s.delta);
  for (double d : s.deltaLost)
    std::printf(" %+8.2f", 100 * d);
  std::printf("\n");
}

/// compare -o DIR: comparison.json, the most changed frames' pictures, index.html.
void writeReport(const CompareFlags& o, const io::RunComparison& c, const io::RunFiles& fa,
                 const io::RunFiles& fb) {
  namespace fs = std::filesystem;
  const fs::path dir(o.output);
  fs::create_directories(dir / "frames");
  io::writeFileAtomic((dir / "comparison.json").string(), io::runComparisonJson(c));
  std::vector<io::CompareReportFrame> frames;
  if (c.grasps.available) {
    const std::vector<io::ComparedScore> shown = io::largestChanges(c.frames, o.framesShown);
    PictureRenderer renderer;
    Progress progress("compare pictures", shown.size());
    for (const io::ComparedScore& s : shown) {
      io::CompareReportFrame f;
      f.score = s;
      f.match = io::matchFrameGrasps(fa, fb, s.scene, s.frame, c.topK);
      const ComparedFramePictures p =
          renderComparedFrame(renderer, c.dataset, c.camera, s.scene, s.frame, f.match, o.width);
      const std::string stem = io::reportFrameName(s.scene, c.camera, s.frame);
      const std::string base = fs::path(stem).stem().string();
      f.pictureA = "frames/" + base + "_a.png";
      f.pictureB = "frames/" + base + "_b.png";
      io::writePng((dir / f.pictureA).string(), p.a);
      io::writePng((dir / f.pictureB).string(), p.b);
      frames.push_back(std::move(f));
      progress.advance();
    }
    progress.finish();
  }
  io::writeFileAtomic(
      (dir / "index.html").string(),
      io::compareReportHtml(c, frames, "comparison.json", o.viewer == "none" ? "" : o.viewer));
  std::printf("wrote %s\n", (dir / "index.html").string().c_str());
}

/// A temporary folder removed when it goes out of scope (runs evaluated for one comparison).
struct TemporaryFolder {
  std::filesystem::path path;
  TemporaryFolder() {
    namespace fs = std::filesystem;
    std::string name = (fs::temp_directory_path() / "graspscope_compare_XXXXXX").string();
    if (!::mkdtemp(name.data())) throw Error(name, "cannot create a temporary folder");
    path = name;
  }
  ~TemporaryFolder() {
    std::error_code ec;
    std::filesystem::remove_all(path, ec);
  }
};

/// A or B as a results file: a dump folder is evaluated first (its results and verdicts into
/// `dir`/NAME.json, NAME_verdicts/), as `graspscope eval` would.
std::string resultsOf(const CompareFlags& o, const std::string& input, const std::string& name,
                      const std::filesystem::path& dir) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (!fs::is_directory(input, ec)) return input;
  if (o.eval.dataset.empty())
    throw Error(input, "is a dump folder: --dataset names the dataset to evaluate it on");
  EvalFlags flags = o.eval;
  flags.dump = input;
  const std::string out = (dir / (name + ".json")).string();
  Log::info("compare: evaluating " + input + " into " + out);
  runEvaluation(flags, out, false);
  return out;
}

void runCompare(CompareFlags o) {
  if (!o.json.empty()) checkOutputPath(o.json, {o.a, o.b}, ".json");
  if (!o.output.empty()) {
    namespace fs = std::filesystem;
    std::error_code ec;
    if (fs::exists(o.output, ec) && !fs::is_directory(o.output, ec))
      throw Error(o.output, "is a file; -o names the report folder");
    for (const std::string& in : {o.a, o.b})
      if (sameFile(o.output, in)) throw Error(o.output, "is also an input (" + in + ")");
    if (o.width < 160 || o.width > 2048) throw Error("--width must be between 160 and 2048");
  }
  if (o.resamples < 100) throw Error("--resamples must be at least 100");
  std::error_code ec;
  std::optional<TemporaryFolder> scratch;
  if (std::filesystem::is_directory(o.a, ec) || std::filesystem::is_directory(o.b, ec)) {
    // What can be checked before hours of evaluation: both inputs are there, and a results
    // file given beside a dump folder was evaluated as this one will be.
    for (const std::string& in : {o.a, o.b}) {
      if (!std::filesystem::exists(in, ec)) throw Error(in, "does not exist");
      if (std::filesystem::is_directory(in, ec)) continue;
      const io::EvalRun other = io::readEvalResults(in);
      if (other.camera != o.eval.camera)
        throw Error(in, "was evaluated on " + other.camera + ", the dump folder would be on " +
                            o.eval.camera + " (--camera)");
      if (other.topK != static_cast<std::size_t>(o.eval.top))
        throw Error(in, "was evaluated with top-" + std::to_string(other.topK) +
                            ", the dump folder would be with top-" + std::to_string(o.eval.top) +
                            " (--top)");
    }
    if (o.output.empty()) scratch.emplace();
    const std::filesystem::path dir =
        o.output.empty() ? scratch->path : std::filesystem::path(o.output);
    std::filesystem::create_directories(dir);
    o.a = resultsOf(o, o.a, "a", dir);
    o.b = resultsOf(o, o.b, "b", dir);
    if (scratch)
      Log::info("compare: the evaluations went into " + dir.string() +
                ", removed when compare ends (-o DIR keeps them)");
  }
  const io::EvalRun a = io::readEvalResults(o.a), b = io::readEvalResults(o.b);
  io::RunComparison c = io::compareRuns(a, b, o.a, o.b, o.resamples, o.seed);
  if (o.noGrasps) {
    c.grasps.missing = "--no-grasps was given";
  } else {
    c.grasps = io::compareGrasps(a, io::runFiles(a, o.a), io::runFiles(b, o.b));
    if (!c.grasps.available && !o.output.empty())
      Log::warn("compare: the report will have no pictures: " + c.grasps.missing);
  }
  std::printf(
      "A = %s\nB = %s\n(AP %%, delta = B - A; the cause columns: how much more AP B "
      "lost to each, so delta = -sum of them)\n\n",
      o.a.c_str(), o.b.c_str());
  std::printf("%-22s %7s %7s %7s %8s %8s %8s %8s %8s\n", "", "AP A", "AP B", "delta", "collis.",
              "empty", "no cont.", "no FC", "unfilled");
  for (const io::ComparedScore& s : c.scenes)
    printScore(("scene " + std::to_string(s.scene)).c_str(), s);
  for (const io::ComparedScore& s : c.splits)
    printScore(s.name.c_str(), s);
  printScore("all", c.overall);
  std::printf("\nlargest changes:\n");
  for (const io::ComparedScore& f : io::largestChanges(c.frames, 5))
    printScore(("scene " + std::to_string(f.scene) + " frame " + std::to_string(f.frame)).c_str(),
               f);
  for (const io::ComparedScore& m : io::largestChanges(c.objects, 5))
    printScore(("object " + std::to_string(m.model)).c_str(), m);
  const PairedStatistics& st = c.statistics;
  std::printf(
      "\nover %zu scenes: mean delta %+.2f, paired bootstrap 95%% interval [%+.2f, %+.2f] "
      "(%zu resamples, seed %llu); B better in %zu, worse in %zu, tied in %zu; sign test "
      "p = %.4g\n",
      st.pairs, 100 * st.meanDelta, 100 * st.ci95Low, 100 * st.ci95High, st.resamples,
      static_cast<unsigned long long>(st.seed), st.better, st.worse, st.ties, st.signTestP);
  printTransitions(c.grasps);
  if (!o.json.empty()) {
    io::writeFileAtomic(o.json, io::runComparisonJson(c));
    std::printf("wrote %s\n", o.json.c_str());
  }
  if (!o.output.empty()) writeReport(o, c, io::runFiles(a, o.a), io::runFiles(b, o.b));
}

}  // namespace

void addCompareVerb(CLI::App& root) {
  auto o = std::make_shared<CompareFlags>();
  CLI::App* verb = root.add_subcommand(
      "compare",
      "Compare two eval results of one dataset: AP per scene, split, frame and object, the "
      "change split by cause, a paired bootstrap interval and a sign test over the scenes, and "
      "grasp by grasp what happened to the ranked grasps (success -> collision, new, gone, ...)");
  verb->add_option("A", o->a,
                   "results.json of graspscope eval (the baseline), or a dump folder (with "
                   "--dataset)")
      ->required();
  verb->add_option("B", o->b, "results.json or dump folder of the run compared with A")->required();
  verb->add_option("--json", o->json, "Also write the comparison as JSON");
  verb->add_option("--resamples", o->resamples, "Bootstrap resamples of the scenes")
      ->capture_default_str();
  verb->add_option("--seed", o->seed, "Seed of the bootstrap (the same seed, the same interval)")
      ->capture_default_str();
  verb->add_option("-o,--output", o->output,
                   "Write a report folder: index.html with the tables, the bars by cause and the "
                   "transition matrix, the frames that changed most with A and B side by side "
                   "(grasps coloured by what happened to them), and comparison.json");
  verb->add_option("--viewer", o->viewer,
                   "Where the report's frame links open `graspscope serve` (none: no links)")
      ->capture_default_str();
  verb->add_option("--frames-shown", o->framesShown,
                   "Frames with the largest |delta AP| drawn in the report")
      ->capture_default_str();
  verb->add_option("--width", o->width, "Width of each report picture (pixels)")
      ->capture_default_str();
  verb->add_flag("--no-grasps", o->noGrasps,
                 "Skip the grasp-by-grasp matching (it reads both runs' dumps and verdicts)");
  verb->add_option("--dataset", o->eval.dataset,
                   "With A or B a dump folder: the dataset to evaluate it on first (its results "
                   "and verdicts go into -o DIR, else a temporary folder)");
  verb->add_option("--camera", o->eval.camera, "With dump folders: the camera evaluated")
      ->capture_default_str();
  verb->add_option("--scenes", o->eval.scenes, "With dump folders: scenes to evaluate (A:B)");
  verb->add_option("--frames", o->eval.frames, "With dump folders: frames to evaluate (A:B)");
  verb->add_option("--top", o->eval.top, "With dump folders: K of AP@K")->capture_default_str();
  verb->callback([o] { runCompare(*o); });
}

}  // namespace graspscope::app
