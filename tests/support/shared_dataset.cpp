// graspscope: tests/support/shared_dataset.cpp
#include "tests/support/shared_dataset.h"

#include <unistd.h>

#include <filesystem>
#include <system_error>

#include "io/dataset/synthetic_dataset.h"
#include "tests/support/test_paths.h"

namespace graspscope::test {
namespace fs = std::filesystem;

std::string sharedSyntheticDataset() {
  const fs::path base = fs::path(GRASPSCOPE_TEST_OUTPUT_DIR) / "viewer_dataset_seed5";
  const fs::path done = base / "ds";
  if (fs::exists(done / "splits.json")) return done.string();
  fs::create_directories(base);
  const fs::path mine = base / ("ds.building." + std::to_string(getpid()));
  fs::remove_all(mine);
  io::SynthOptions o;
  o.out = mine.string();
  o.frames = 2;
  o.cameras = {"kinect"};
  o.minObjects = o.maxObjects = 5;
  o.libraryModels = 9;
  o.labelSpacing = 0.02f;
  o.seed = 5;
  io::generateSyntheticDataset(o);
  std::error_code ec;
  fs::rename(mine, done, ec);  // fails when another process got there first: use theirs
  if (ec) fs::remove_all(mine);
  return done.string();
}

std::string sharedSyntheticDatasetCopy(const std::string& name) {
  const std::filesystem::path dir = freshOutputDir(name);
  std::filesystem::copy(sharedSyntheticDataset(), dir / "ds",
                        std::filesystem::copy_options::recursive);
  return (dir / "ds").string();
}

}  // namespace graspscope::test
