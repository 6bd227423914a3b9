// graspscope: app/main.cpp — the one thin CLI: `graspscope <verb> ...`.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <exception>
#include <filesystem>

#include "app/huge_pages.h"
#include "app/verbs.h"
#include "engine/core/error.h"
#include "engine/core/log.h"

int main(int argc, char** argv) {
  using namespace graspscope;
  app::reexecWithHugePages(argc, argv);
  CLI::App root{
      "graspscope: see what grasp labels and models say about a scene (GraspNet-1Billion, GSNet).\n"
      "Every verb has --help."};
  root.set_help_all_flag("--help-all", "Print help for every verb");
  root.require_subcommand(1);
  bool quiet = false, verbose = false;
  root.add_flag("-q,--quiet", quiet, "Only print errors and warnings");
  root.add_flag("-v,--verbose", verbose, "Print debug details");
  root.parse_complete_callback([&] {
    Log::setLevel(quiet ? LogLevel::Quiet : verbose ? LogLevel::Debug : LogLevel::Info);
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

  try {
    root.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return root.exit(e);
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
