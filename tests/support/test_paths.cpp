// graspscope: tests/support/test_paths.cpp
#include "tests/support/test_paths.h"

namespace graspscope::test {
namespace fs = std::filesystem;

fs::path sharedDir() {
  return fs::path(GRASPSCOPE_SHARED_DIR);
}
fs::path realFrameDir() {
  return sharedDir() / "data" / "graspnet-baseline";
}
fs::path realLabelPath() {
  return sharedDir() / "data" / "anygrasp_sdk" / "seg_mask.png";
}
fs::path fixturesDir() {
  return sharedDir() / "data" / "fixtures";
}
bool haveFixtures() {
  return fs::exists(fixturesDir() / "nms_input_2000.npy");
}
fs::path goldenDir() {
  return fs::path(GRASPSCOPE_SOURCE_DIR) / "tests" / "golden";
}
fs::path cliBinary() {
  return fs::path(GRASPSCOPE_CLI_BINARY);
}

fs::path freshOutputDir(const std::string& name) {
  const fs::path dir = fs::path(GRASPSCOPE_TEST_OUTPUT_DIR) / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

bool haveRealFrame() {
  return fs::exists(realFrameDir() / "depth.png") && fs::exists(realFrameDir() / "meta.mat");
}

}  // namespace graspscope::test
