// graspscope: tests/app/server/served_files_test.cpp — what `graspscope serve` may send besides
// its API: the embedded page, the shaders in GLSL ES form, and files inside the dataset only.
#include "app/server/served_files.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "tests/support/test_paths.h"

namespace graspscope::app {
namespace {

namespace fs = std::filesystem;

TEST(WebGlShader, IsTheDesktopShaderWithAnEsHeader) {
  const auto source = webGlShader("points.vert.glsl");
  ASSERT_TRUE(source);
  EXPECT_EQ(source->rfind("#version 300 es\nprecision highp float;", 0), 0u) << *source;
  EXPECT_EQ(source->find("#version 330"), std::string::npos);
  // Everything after the version line is the desktop file's own text.
  EXPECT_NE(source->find("uniform int u_color_mode;"), std::string::npos);
  EXPECT_FALSE(webGlShader("nope.glsl"));
  EXPECT_FALSE(webGlShader("../shaders/points.vert.glsl"));
}

TEST(WebAsset, ThePageAndItsModulesAreEmbedded) {
  for (const char* name :
       {"index.html", "viewer.js", "camera.js", "glscene.js", "picking.js", "frame_loop.js",
        "level_of_detail.js", "inspector.js", "settings_panel.js", "viewer.css"})
    EXPECT_TRUE(webAsset(name)) << name;
  EXPECT_FALSE(webAsset("../CMakeLists.txt"));
  EXPECT_EQ(contentTypeFor("viewer.js"), "text/javascript; charset=utf-8");
  EXPECT_EQ(contentTypeFor("a.npy"), "application/octet-stream");
}

class ServedFolderTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = test::freshOutputDir(
        "served_folder_" +
        std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    root_ = dir_ / "dataset";
    fs::create_directories(root_ / "scenes" / "scene_0000");
    std::ofstream(root_ / "scenes" / "scene_0000" / "a.txt") << "inside";
    std::ofstream(dir_ / "secret.txt") << "outside";
    fs::create_symlink(dir_ / "secret.txt", root_ / "link_out.txt");
    fs::create_directory_symlink(dir_, root_ / "dir_out");
    fs::create_symlink(root_ / "scenes" / "scene_0000" / "a.txt", root_ / "link_in.txt");
  }
  fs::path dir_, root_;
};

TEST_F(ServedFolderTest, ServesFilesInsideTheRoot) {
  ServedFolder f(root_);
  std::string why;
  const auto p = f.resolve("scenes/scene_0000/a.txt", why);
  ASSERT_TRUE(p) << why;
  EXPECT_EQ(*p, fs::canonical(root_ / "scenes" / "scene_0000" / "a.txt"));
  // A symlink that stays inside is fine.
  EXPECT_TRUE(f.resolve("link_in.txt", why)) << why;
}

TEST_F(ServedFolderTest, RefusesEverythingThatLeavesIt) {
  ServedFolder f(root_);
  std::string why;
  EXPECT_FALSE(f.resolve("../secret.txt", why));
  EXPECT_NE(why.find(".."), std::string::npos) << why;
  EXPECT_FALSE(f.resolve("scenes/../../secret.txt", why));
  EXPECT_FALSE(f.resolve((dir_ / "secret.txt").string(), why));
  EXPECT_NE(why.find("relative"), std::string::npos) << why;
  EXPECT_FALSE(f.resolve("/etc/passwd", why));
  EXPECT_FALSE(f.resolve("link_out.txt", why));
  EXPECT_NE(why.find("leads out"), std::string::npos) << why;
  EXPECT_FALSE(f.resolve("dir_out/secret.txt", why));
  EXPECT_FALSE(f.resolve("scenes", why));  // a folder
  EXPECT_FALSE(f.resolve("missing.txt", why));
  EXPECT_FALSE(f.resolve("", why));
  EXPECT_FALSE(f.resolve(std::string("a.txt\0../x", 10), why));
  // A root next to the real one whose name starts the same is not inside it.
  fs::create_directories(dir_ / "dataset2");
  std::ofstream(dir_ / "dataset2" / "b.txt") << "neighbour";
  fs::create_symlink(dir_ / "dataset2" / "b.txt", root_ / "neighbour.txt");
  EXPECT_FALSE(f.resolve("neighbour.txt", why));
}

TEST(ServedFolder, AnEmptyRootServesNothing) {
  ServedFolder f{fs::path()};
  std::string why;
  EXPECT_FALSE(f.resolve("a.txt", why));
  EXPECT_NE(why.find("serves no folder"), std::string::npos);
}

}  // namespace
}  // namespace graspscope::app
