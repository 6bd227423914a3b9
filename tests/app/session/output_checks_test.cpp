// graspscope: tests/app/session/output_checks_test.cpp — the verbs that write report, eval, detect
// and synth outputs refuse bad output paths up front (exit 1, the path named), never end as an
// internal error, and leave what was there in place.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "io/formats/atomic_file.h"
#include "tests/support/cli_runner.h"
#include "tests/support/shared_dataset.h"
#include "tests/support/test_paths.h"

namespace graspscope {
namespace {
namespace fs = std::filesystem;
using test::expectUserError;
using test::runCli;
using test::says;

TEST(OutputChecks, ReportAndEvalRefuseOutputsTheyCannotWrite) {
  const fs::path dir = test::freshOutputDir("output_checks_eval");
  const std::string ds = test::sharedSyntheticDataset();
  fs::create_directories(dir / "dump");
  const std::vector<std::string> common = {
      ds, "--dump", (dir / "dump").string(), "--missing-as-empty", "--frames", "0"};
  const auto run = [&](std::string verb, std::vector<std::string> extra) {
    std::vector<std::string> args = {verb};
    args.insert(args.end(), common.begin(), common.end());
    args.insert(args.end(), extra.begin(), extra.end());
    return runCli(args);
  };
  expectUserError(run("report", {"-o", "/proc/graspscope-test/report"}), "/proc/graspscope-test");
  io::writeFileAtomic((dir / "afile").string(), "keep");
  expectUserError(run("report", {"-o", (dir / "afile").string()}), "is a file");
  EXPECT_EQ(io::readFileBytes((dir / "afile").string()).size(), 4u);
  fs::create_directories(dir / "folder.json");
  expectUserError(run("eval", {"-o", (dir / "folder.json").string()}), "is a folder");
  expectUserError(run("eval", {"-o", "/proc/graspscope-test/r.json"}), "/proc/graspscope-test");
}

TEST(OutputChecks, DetectRefusesItsOutputsBeforeTheNetworkRuns) {
  const fs::path dir = test::freshOutputDir("output_checks_detect");
  fs::create_directories(dir / "folder.npz");
  expectUserError(runCli({"detect", "builtin:tabletop", "-o", (dir / "folder.npz").string()}),
                  "is a folder");
  expectUserError(runCli({"detect", "builtin:tabletop", "-o", (dir / "b.npz").string(), "--grasps",
                          (dir / "g.txt").string()}),
                  "must be a .npy file");
  expectUserError(runCli({"detect", "builtin:tabletop", "-o", (dir / "b.npz").string(), "--grasps",
                          (dir / "b.npz").string()}),
                  "must be a .npy file");
  EXPECT_FALSE(fs::exists(dir / "b.npz"));
}

TEST(OutputChecks, SynthRefusesAnOutFolderThatIsAFile) {
  const fs::path dir = test::freshOutputDir("output_checks_synth");
  io::writeFileAtomic((dir / "notes.txt").string(), "mine");
  expectUserError(runCli({"synth", "--out", (dir / "notes.txt").string(), "--frames", "1"}),
                  "is a file");
  EXPECT_EQ(io::readFileBytes((dir / "notes.txt").string()).size(), 4u);
}

}  // namespace
}  // namespace graspscope
