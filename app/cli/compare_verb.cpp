// graspscope: app/cli/compare_verb.cpp — `graspscope compare A.json B.json`: what changed between
// two evaluations of one dataset, scene by scene and by cause, with a bootstrap interval and a
// sign test over the scenes.
#include <cstdio>
#include <memory>

#include "app/cli/cli_support.h"
#include "app/cli/verbs.h"
#include "app/session/request_parsing.h"
#include "engine/core/error.h"
#include "io/dataset/run_comparison.h"
#include "io/formats/atomic_file.h"

namespace graspscope::app {
namespace {

struct CompareFlags {
  std::string a, b, json;
  std::size_t resamples = 10000;
  std::uint64_t seed = 0;
  bool noGrasps = false;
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

void runCompare(const CompareFlags& o) {
  if (!o.json.empty()) checkOutputPath(o.json, {o.a, o.b}, ".json");
  if (o.resamples < 100) throw Error("--resamples must be at least 100");
  const io::EvalRun a = io::readEvalResults(o.a), b = io::readEvalResults(o.b);
  io::RunComparison c = io::compareRuns(a, b, o.a, o.b, o.resamples, o.seed);
  if (o.noGrasps) {
    c.grasps.missing = "--no-grasps was given";
  } else {
    c.grasps = io::compareGrasps(a, io::runFiles(a, o.a), io::runFiles(b, o.b));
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
}

}  // namespace

void addCompareVerb(CLI::App& root) {
  auto o = std::make_shared<CompareFlags>();
  CLI::App* verb = root.add_subcommand(
      "compare",
      "Compare two eval results of one dataset: AP per scene, split, frame and object, the "
      "change split by cause, a paired bootstrap interval and a sign test over the scenes, and "
      "grasp by grasp what happened to the ranked grasps (success -> collision, new, gone, ...)");
  verb->add_option("A", o->a, "results.json of graspscope eval (the baseline)")->required();
  verb->add_option("B", o->b, "results.json of graspscope eval (the run compared with A)")
      ->required();
  verb->add_option("--json", o->json, "Also write the comparison as JSON");
  verb->add_option("--resamples", o->resamples, "Bootstrap resamples of the scenes")
      ->capture_default_str();
  verb->add_option("--seed", o->seed, "Seed of the bootstrap (the same seed, the same interval)")
      ->capture_default_str();
  verb->add_flag("--no-grasps", o->noGrasps,
                 "Skip the grasp-by-grasp matching (it reads both runs' dumps and verdicts)");
  verb->callback([o] { runCompare(*o); });
}

}  // namespace graspscope::app
