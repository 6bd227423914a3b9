// graspscope: tests/io/formats/sdf_file_test.cpp — textured.sdf: exact round trips, the reference
// fixture, and every malformed file named in its error.
#include <gtest/gtest.h>

#include <cstring>
#include <fstream>
#include <string>

#include "engine/core/error.h"
#include "engine/core/random.h"
#include "engine/geometry/sdf_builder.h"
#include "engine/synth/shapes.h"
#include "io/formats/sdf_file.h"
#include "tests/support/test_paths.h"

namespace graspscope {
namespace {

std::string writeText(const std::string& name, const std::string& text) {
  const std::string path = (test::freshOutputDir("sdf_file_" + name) / "textured.sdf").string();
  std::ofstream(path, std::ios::binary) << text;
  return path;
}

// The error readSdf throws for `text`, which must name the file.
std::string errorFor(const std::string& name, const std::string& text) {
  const std::string path = writeText(name, text);
  try {
    io::readSdf(path);
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
    return e.what();
  }
  ADD_FAILURE() << name << ": no error";
  return "";
}

bool bitwiseEqual(double a, double b) {
  return std::memcmp(&a, &b, sizeof a) == 0;
}

TEST(SdfFile, WriteThenReadIsBitwiseExact) {
  SdfGrid g;
  g.dims = {5, 4, 3};
  g.origin = {-0.029016648818339620, 1.0 / 3.0, -2.5e-17};
  g.resolution = 0.0013143046359930719;
  SplitMix64 r(7);
  for (std::size_t i = 0; i < g.size(); ++i)  // awkward doubles: tiny, huge, negative zero
    g.values.push_back(i == 0   ? -0.0
                       : i == 1 ? 4.9e-324
                                : (r.uniform() - 0.5) * std::pow(10.0, i % 7 - 3.0));
  const std::string path = (test::freshOutputDir("sdf_roundtrip") / "a.sdf").string();
  io::writeSdf(path, g);
  const SdfGrid back = io::readSdf(path);
  EXPECT_EQ(back.dims, g.dims);
  for (int a = 0; a < 3; ++a)
    EXPECT_TRUE(bitwiseEqual(back.origin[a], g.origin[a])) << a;
  EXPECT_TRUE(bitwiseEqual(back.resolution, g.resolution));
  ASSERT_EQ(back.values.size(), g.values.size());
  for (std::size_t i = 0; i < g.values.size(); ++i)
    EXPECT_TRUE(bitwiseEqual(back.values[i], g.values[i])) << i << ": " << g.values[i];
  // And a real grid: a box at dim 30.
  SdfBuildOptions o;
  o.dim = 30;
  const SdfGrid box = buildSdf(makeBox({0.05f, 0.03f, 0.02f}), o);
  io::writeSdf(path, box);
  const SdfGrid boxBack = io::readSdf(path);
  EXPECT_EQ(boxBack.values, box.values);
  EXPECT_TRUE(bitwiseEqual(boxBack.resolution, box.resolution));
}

TEST(SdfFile, TheReferenceFixtureReads) {
  GRASPSCOPE_REQUIRE_FIXTURES();
  const SdfGrid g =
      io::readSdf((test::fixturesDir() / "eval_parity/dataset/models/000/textured.sdf").string());
  EXPECT_EQ(g.dims, Eigen::Vector3i(64, 64, 64));
  EXPECT_EQ(g.values.size(), 64u * 64 * 64);
  EXPECT_DOUBLE_EQ(g.resolution, 0.0013143046359930719);
  EXPECT_DOUBLE_EQ(g.origin.x(), -0.02901664881833962);
  EXPECT_GT(g.at(0, 0, 0), 0);
  double lowest = 0;
  for (double v : g.values)
    lowest = std::min(lowest, v);
  EXPECT_LT(lowest, -2 * g.resolution);  // it has an inside
}

TEST(SdfFile, MalformedFilesAreErrorsThatNameTheFileAndTheProblem) {
  const std::string good = "2 1 1\n0 0 0\n0.5\n1\n-1\n";
  ASSERT_NO_THROW(io::readSdf(writeText("good", good)));
  EXPECT_NE(errorFor("short", "2 1 1\n0 0 0\n0.5\n1\n").find("truncated"), std::string::npos);
  EXPECT_NE(errorFor("long", "2 1 1\n0 0 0\n0.5\n1\n-1\n3\n").find("more values"),
            std::string::npos);
  EXPECT_NE(errorFor("size", "2 1\n0 0 0\n0.5\n1\n-1\n").find("line 1"), std::string::npos);
  EXPECT_NE(errorFor("fraction", "2.5 1 1\n0 0 0\n0.5\n1\n-1\n").find("whole number"),
            std::string::npos);
  EXPECT_NE(errorFor("zero", "0 1 1\n0 0 0\n0.5\n").find("grid size"), std::string::npos);
  EXPECT_NE(errorFor("nan", "2 1 1\n0 0 0\n0.5\n1\nnan\n").find("not finite"), std::string::npos);
  EXPECT_NE(errorFor("text", "2 1 1\n0 0 0\n0.5\n1\nabc\n").find("'abc', not a number"),
            std::string::npos);
  EXPECT_NE(errorFor("cell", "2 1 1\n0 0 0\n-0.5\n1\n-1\n").find("not positive"),
            std::string::npos);
  EXPECT_NE(errorFor("cell0", "2 1 1\n0 0 0\n0\n1\n-1\n").find("not positive"), std::string::npos);
  EXPECT_NE(errorFor("empty", "").find("truncated"), std::string::npos);
  const std::string missing = (test::freshOutputDir("sdf_file_missing") / "none.sdf").string();
  try {
    io::readSdf(missing);
    ADD_FAILURE() << "no error for a missing file";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find(missing), std::string::npos);
  }
}

}  // namespace
}  // namespace graspscope
