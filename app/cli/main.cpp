// graspscope: app/cli/main.cpp — the one thin CLI: `graspscope <verb> ...`.
#include <CLI/CLI.hpp>
#include <algorithm>
#include <cstdio>
#include <cstring>
#include <exception>
#include <filesystem>
#include <string>
#include <vector>

#include "app/cli/cli_support.h"
#include "app/cli/huge_pages.h"
#include "app/cli/verbs.h"
#include "app/cli/version.h"
#include "engine/core/error.h"
#include "engine/core/log.h"
#include "engine/core/parallel.h"

namespace {

/// Edit distance (insertions, deletions, substitutions, adjacent swaps): how far a typed verb is
/// from a real one.
std::size_t editDistance(const std::string& a, const std::string& b) {
  std::vector<std::vector<std::size_t>> d(a.size() + 1, std::vector<std::size_t>(b.size() + 1));
  for (std::size_t i = 0; i <= a.size(); ++i)
    d[i][0] = i;
  for (std::size_t j = 0; j <= b.size(); ++j)
    d[0][j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i)
    for (std::size_t j = 1; j <= b.size(); ++j) {
      d[i][j] = std::min(
          {d[i - 1][j] + 1, d[i][j - 1] + 1, d[i - 1][j - 1] + (a[i - 1] == b[j - 1] ? 0 : 1)});
      if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1])
        d[i][j] = std::min(d[i][j], d[i - 2][j - 2] + 1);
    }
  return d[a.size()][b.size()];
}

/// The first word that is not a global option, when it names no verb: "unknown verb 'rendr';
/// did you mean 'render'?" (CLI11 would only say the argument was not expected).
std::string unknownVerbMessage(const CLI::App& root, int argc, char** argv) {
  const auto verbList = [&] {
    std::string all;
    for (const CLI::App* sub : root.get_subcommands([](const CLI::App*) { return true; }))
      all += (all.empty() ? "" : ", ") + sub->get_name();
    return all;
  };
  bool asksForHelp = false;
  for (int i = 1; i < argc; ++i) {
    const std::string word = argv[i];
    if (word == "-h" || word == "--help" || word == "--help-all" || word == "--version")
      asksForHelp = true;
  }
  for (int i = 1; i < argc; ++i) {
    const std::string word = argv[i];
    if (word == "--threads") {  // the one global option with a value
      ++i;
      continue;
    }
    if (word.empty() || word[0] == '-') continue;
    std::vector<std::string> verbs;
    for (const CLI::App* sub : root.get_subcommands([](const CLI::App*) { return true; }))
      verbs.push_back(sub->get_name());
    if (std::find(verbs.begin(), verbs.end(), word) != verbs.end()) return "";
    std::string best;
    std::size_t bestDistance = 3;  // at most two edits away, and not more than half the word
    for (const std::string& v : verbs) {
      const std::size_t dist = editDistance(word, v);
      if (dist < bestDistance && 2 * dist <= v.size()) bestDistance = dist, best = v;
      if (v.rfind(word, 0) == 0 && word.size() >= 3 && best.empty()) best = v;
    }
    std::string all;
    for (const std::string& v : verbs)
      all += (all.empty() ? "" : ", ") + v;
    return "unknown verb '" + word + "'" + (best.empty() ? "" : "; did you mean '" + best + "'?") +
           " (verbs: " + all + ")";
  }
  if (!asksForHelp) return "no verb given (verbs: " + verbList() + "); see graspscope --help";
  return "";
}

}  // namespace

int main(int argc, char** argv) {
  using namespace graspscope;
  app::reexecWithHugePages(argc, argv);
  CLI::App root{
      "graspscope: see what grasp labels and models say about a scene (GraspNet-1Billion, GSNet).\n"
      "Every verb has --help."};
  root.set_help_all_flag("--help-all", "Print help for every verb");
  root.set_version_flag("--version", std::string("graspscope ") + app::buildVersion(),
                        "Print the version and the commit it was built from");
  root.require_subcommand(1);
  bool quiet = false, verbose = false;
  root.add_flag("-q,--quiet", quiet, "Only print errors and warnings");
  root.add_flag("-v,--verbose", verbose, "Print debug details");
  unsigned threads = 0;
  root.add_option("--threads", threads,
                  "Threads every stage may use, LibTorch's included (default: the CPUs this "
                  "process may run on, as taskset sets them); before or after the verb")
      ->check(CLI::Range(1u, 1024u));
  root.fallthrough();  // `graspscope eval ... --threads 2` reaches the root option
  root.parse_complete_callback([&] {
    Log::setLevel(quiet ? LogLevel::Quiet : verbose ? LogLevel::Debug : LogLevel::Info);
    setThreadLimit(threads);
  });
  app::addRenderVerb(root);
  app::addInfoVerb(root);
  app::addGraspVerbs(root);
  app::addSynthVerb(root);
  app::addSdfVerb(root);
  app::addGraspnessVerb(root);
  app::addViewVerb(root);
  app::addEvalVerb(root);
  app::addReportVerb(root);
  app::addDetectVerb(root);
  app::addTrainVerb(root);
  app::addMergeVerb(root);
  app::addCompareVerb(root);
  app::addExplainVerb(root);
  app::addLabelObjectVerb(root);
  app::addImportCaptureVerb(root);
  app::addAnnotateSceneVerb(root);
  app::addServeVerb(root);

  // Verb help lists only the verb's flags; say that the global ones work there too.
  for (CLI::App* sub : root.get_subcommands([](const CLI::App*) { return true; })) {
    const std::string footer = sub->get_footer();
    sub->footer((footer.empty() ? "" : footer + "\n") +
                "Global options, before or after the verb: -q (errors and warnings only), -v "
                "(debug details), --threads N (threads for every stage; default: the CPUs this "
                "process may run on).\n");
  }
  if (const std::string unknown = unknownVerbMessage(root, argc, argv); !unknown.empty()) {
    std::fprintf(stderr, "graspscope: error: %s\n", unknown.c_str());
    return 1;
  }
  try {
    root.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    // --help and --version end with 0; every usage error is the user's, so exit 1 (CLI11's
    // own codes, 101-115, would read as crashes to a script).
    if (e.get_exit_code() == 0) return root.exit(e);  // --help, --help-all, --version
    std::string verb;
    for (int i = 1; i < argc && verb.empty(); ++i)
      if (std::strcmp(argv[i], "--threads") == 0)
        ++i;  // its value is no verb
      else if (argv[i][0] != '-')
        verb = argv[i];
    std::fprintf(stderr, "graspscope: error: %s\nRun 'graspscope%s%s --help' for the options.\n",
                 e.what(), verb.empty() ? "" : " ", verb.c_str());
    return 1;
  } catch (const Error& e) {
    std::fprintf(stderr, "graspscope: error: %s\n", e.what());
    return 1;
  } catch (const std::filesystem::filesystem_error& e) {
    // A folder that cannot be created or written (report -o into /proc, a read-only mount):
    // the user's to fix, so exit 1 with the path, not "internal error".
    const std::string where = e.path1().empty() ? "" : e.path1().string() + ": ";
    std::fprintf(stderr, "graspscope: error: %s%s\n", where.c_str(), e.code().message().c_str());
    return 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "graspscope: internal error: %s\n", e.what());
    return 3;
  }
  return 0;
}
