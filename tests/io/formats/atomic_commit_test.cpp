// graspscope: tests/io/formats/atomic_commit_test.cpp — every writer ends in io::commitFile: the
// new file appears whole, a folder in its place is refused, and no temporary file is left behind.
#include <gtest/gtest.h>

#include <filesystem>
#include <functional>

#include "engine/core/error.h"

#include "io/formats/atomic_file.h"
#include "io/formats/mat_file.h"
#include "io/formats/npy_stream.h"
#include "io/formats/npz.h"
#include "tests/support/test_paths.h"

namespace graspscope {
namespace {
namespace fs = std::filesystem;

std::size_t temporaryFilesIn(const fs::path& dir) {
  std::size_t n = 0;
  for (const auto& e : fs::directory_iterator(dir))
    n += e.path().filename().string().find(".tmp.") != std::string::npos ? 1 : 0;
  return n;
}

// Each writer, once to a fresh path and once where a folder stands.
void checkWriter(const fs::path& dir, const std::string& name,
                 const std::function<void(const std::string&)>& write) {
  const std::string good = (dir / name).string();
  write(good);
  EXPECT_TRUE(fs::is_regular_file(good)) << name;
  EXPECT_GT(fs::file_size(good), 0u) << name;
  const fs::path folder = dir / ("folder_" + name);
  fs::create_directories(folder / "inside");
  EXPECT_THROW(write(folder.string()), Error) << name;
  EXPECT_TRUE(fs::is_directory(folder / "inside")) << name << ": the folder was replaced";
  EXPECT_EQ(temporaryFilesIn(dir), 0u) << name << " left a temporary file";
}

TEST(AtomicCommit, EveryWriterCommitsWholeFilesAndLeavesNoTemporary) {
  const fs::path dir = test::freshOutputDir("atomic_commit");
  const float values[6] = {1, 2, 3, 4, 5, 6};
  checkWriter(dir, "bytes.bin", [](const std::string& p) { io::writeFileAtomic(p, "abc"); });
  checkWriter(dir, "a.npz", [&](const std::string& p) {
    io::writeNpz(p, {{"x", io::DType::Float32, {2, 3}, values}}, true);
  });
  const std::string member = (dir / "member.npy").string();
  {
    io::NpyFileWriter w(member, io::DType::Float32, {6});
    w.append(values, sizeof values);
    w.finish();
  }
  checkWriter(dir, "b.npz", [&](const std::string& p) {
    io::writeNpzFromFiles(p, {{"x", member}});
  });
  checkWriter(dir, "c.mat", [](const std::string& p) {
    io::MatArray a;
    a.dims = {2, 1};
    a.values = {1.5, 2.5};
    io::writeMat(p, {{"v", a}});
  });
}

TEST(AtomicCommit, ACommitOfAMissingTemporaryNamesTheTarget) {
  const fs::path dir = test::freshOutputDir("atomic_commit_missing");
  try {
    io::commitFile((dir / "gone.tmp.1").string(), (dir / "x.npy").string());
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("x.npy"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(fs::exists(dir / "x.npy"));
}

}  // namespace
}  // namespace graspscope
