// graspscope: tests/app/cli/cli_strictness_test.cpp — user errors that used to pass silently, write
// over inputs or end as "internal error": each exits 1 with a message naming the problem, and
// leaves every file as it was.
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <array>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "io/formats/atomic_file.h"
#include "tests/support/cli_runner.h"
#include "tests/support/test_paths.h"

namespace graspscope {
namespace {
namespace fs = std::filesystem;
using test::runCli;

using test::expectUserError;
using test::says;

test::CliResult renderTabletop(const fs::path& out, std::vector<std::string> extra) {
  std::vector<std::string> args = {"render", "builtin:tabletop", "-o", out.string()};
  args.insert(args.end(), extra.begin(), extra.end());
  return runCli(args);
}

TEST(CliStrictness, RefusesSizesThatCannotMakeAPicture) {
  const fs::path dir = test::freshOutputDir("strict_sizes");
  const fs::path out = dir / "o.png";
  expectUserError(renderTabletop(out, {"--point-size", "0"}), "--point-size must be");
  expectUserError(renderTabletop(out, {"--point-size", "-2"}), "--point-size must be");
  expectUserError(renderTabletop(out, {"--width", "0", "--height", "0"}), "--width must be");
  expectUserError(renderTabletop(out, {"--height", "-5"}), "--height must be");
  expectUserError(renderTabletop(out, {"--zoom", "0"}), "--zoom must be");
  expectUserError(renderTabletop(out, {"--zoom", "-1"}), "--zoom must be");
  EXPECT_FALSE(fs::exists(out));
}

TEST(CliStrictness, RefusesViewSpecsWithoutAnUpDirection) {
  const fs::path dir = test::freshOutputDir("strict_view_up");
  const fs::path view = dir / "view.json";
  ASSERT_EQ(renderTabletop(dir / "a.png", {"--save-view", view.string()}).exitCode, 0);
  std::ifstream in(view);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const auto up = text.find("\"up\"");
  ASSERT_NE(up, std::string::npos);
  const auto close = text.find(']', up);
  const std::string zero = text.substr(0, up) + "\"up\": [0, 0, 0" + text.substr(close);
  io::writeFileAtomic((dir / "zero.json").string(), zero);
  expectUserError(renderTabletop(dir / "b.png", {"--view", (dir / "zero.json").string()}),
                  "up is the zero vector");
  // Up along eye → target: read the two points back from the saved view.
  const auto vec = [&](const std::string& key) {
    const auto k = text.find("\"" + key + "\"");
    const auto b = text.find('[', k), e = text.find(']', k);
    std::stringstream s(text.substr(b + 1, e - b - 1));
    double x, y, z;
    char c;
    s >> x >> c >> y >> c >> z;
    return std::array<double, 3>{x, y, z};
  };
  const auto eye = vec("eye"), target = vec("target");
  std::ostringstream along;
  along.precision(17);
  along << "\"up\": [" << target[0] - eye[0] << ", " << target[1] - eye[1] << ", "
        << target[2] - eye[2];
  io::writeFileAtomic((dir / "parallel.json").string(),
                      text.substr(0, up) + along.str() + text.substr(close));
  expectUserError(renderTabletop(dir / "c.png", {"--view", (dir / "parallel.json").string()}),
                  "parallel to the viewing direction");
}

TEST(CliStrictness, NeverWritesOverAnInput) {
  GRASPSCOPE_REQUIRE_REAL_FRAME();
  GRASPSCOPE_REQUIRE_FIXTURES();
  const fs::path dir = test::freshOutputDir("strict_inputs");
  const fs::path frame = dir / "frame";
  fs::copy(test::realFrameDir(), frame, fs::copy_options::recursive);
  const auto before = io::readFileBytes((frame / "color.png").string());
  expectUserError(runCli({"render", frame.string(), "-o", (frame / "color.png").string()}),
                  "is also an input");
  EXPECT_EQ(io::readFileBytes((frame / "color.png").string()), before);
  // nms IN -o IN, also through another spelling of the same path.
  const fs::path grasps = dir / "g.npy";
  fs::copy(test::fixturesDir() / "nms_input_2000.npy", grasps);
  const auto g = io::readFileBytes(grasps.string());
  expectUserError(runCli({"nms", grasps.string(), "-o", grasps.string()}), "is also an input");
  expectUserError(runCli({"nms", grasps.string(), "-o", (dir / "." / "g.npy").string()}),
                  "is also an input");
  EXPECT_EQ(io::readFileBytes(grasps.string()), g);
}

TEST(CliStrictness, RefusesOutputsThatAreNotRegularFilesOrPng) {
  const fs::path dir = test::freshOutputDir("strict_outputs");
  const fs::path fifo = dir / "pipe.png";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  expectUserError(renderTabletop(fifo, {}), "is not a regular file");
  EXPECT_TRUE(fs::is_fifo(fifo));  // still the pipe, not replaced by a picture
  fs::create_directories(dir / "folder.png");
  expectUserError(renderTabletop(dir / "folder.png", {}), "is a folder");
  expectUserError(renderTabletop(dir / "a.jpg", {}), "must be a .png file");
  EXPECT_FALSE(fs::exists(dir / "a.jpg"));
  expectUserError(renderTabletop(dir / "noext", {}), "must be a .png file");
}

TEST(CliStrictness, UnwritableFoldersAreUserErrors) {
  // /proc refuses new folders even to root: a filesystem error, reported with its path.
  const auto r = renderTabletop("/proc/graspscope-test/out.png", {});
  EXPECT_EQ(r.exitCode, 1) << r.output;
  EXPECT_FALSE(says(r, "internal error")) << r.output;
  EXPECT_TRUE(says(r, "/proc/graspscope-test")) << r.output;
}

TEST(CliStrictness, PcdHeadersWithImpossibleCountsAreRefusedBeforeReading) {
  const fs::path dir = test::freshOutputDir("strict_pcd");
  const auto write = [&](const std::string& name, const std::string& count) {
    std::ofstream f(dir / name, std::ios::binary);
    f << "# .PCD v0.7\nVERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 " << count
      << " 1\nWIDTH 2\nHEIGHT 1\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS 2\nDATA ascii\n0 0 0\n1 1 1\n";
    return (dir / name).string();
  };
  expectUserError(runCli({"info", write("huge.pcd", "99999999999")}), "COUNT 99999999999, outside");
  expectUserError(runCli({"info", write("digits.pcd", "9999999999999999999999")}),
                  "bad SIZE/TYPE/COUNT");
  expectUserError(runCli({"info", write("big.pcd", "9999999")}), "COUNT 9999999");
  expectUserError(runCli({"info", write("short.pcd", "4")}), "ASCII data is truncated");
}

}  // namespace
}  // namespace graspscope
