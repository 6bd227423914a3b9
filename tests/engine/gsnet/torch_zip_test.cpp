// graspscope: tests/engine/gsnet/torch_zip_test.cpp — the zip container of PyTorch weight files,
// read without LibTorch: the published checkpoint fixture, archives written here byte by byte
// (ZIP64 included), and the damage LibTorch's own reader leaked or crashed on (issue 15).
#include "engine/gsnet/torch_zip.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "tests/support/test_paths.h"

namespace graspscope::gsnet {
namespace {
namespace fs = std::filesystem;

std::uint32_t crc32(const std::string& s) {
  std::uint32_t c = 0xffffffffu;
  for (unsigned char b : s) {
    c ^= b;
    for (int k = 0; k < 8; ++k)
      c = (c & 1) ? 0xedb88320u ^ (c >> 1) : c >> 1;
  }
  return c ^ 0xffffffffu;
}

void put(std::string& out, std::uint64_t v, int bytes) {
  for (int i = 0; i < bytes; ++i)
    out.push_back(static_cast<char>((v >> (8 * i)) & 0xff));
}

// A zip of stored members written as APPNOTE describes it; with `zip64` the end record and
// every member's offset go through the ZIP64 structures, as a >4 GiB checkpoint's would.
std::string storedZip(const std::vector<std::pair<std::string, std::string>>& members,
                      bool zip64 = false) {
  std::string out, dir;
  for (const auto& [name, data] : members) {
    const std::uint64_t offset = out.size();
    put(out, 0x04034b50, 4);
    put(out, 20, 2);  // version needed
    put(out, 0, 2);   // flags
    put(out, 0, 2);   // stored
    put(out, 0, 4);   // time, date
    put(out, crc32(data), 4);
    put(out, data.size(), 4);
    put(out, data.size(), 4);
    put(out, name.size(), 2);
    put(out, 0, 2);
    out += name + data;
    put(dir, 0x02014b50, 4);
    put(dir, 45, 2);
    put(dir, 45, 2);
    put(dir, 0, 2);
    put(dir, 0, 2);
    put(dir, 0, 4);
    put(dir, crc32(data), 4);
    put(dir, data.size(), 4);
    put(dir, data.size(), 4);
    put(dir, name.size(), 2);
    put(dir, zip64 ? 12 : 0, 2);  // extra: the ZIP64 offset
    put(dir, 0, 2);
    put(dir, 0, 2);
    put(dir, 0, 2);
    put(dir, 0, 4);
    put(dir, zip64 ? 0xffffffffu : offset, 4);
    dir += name;
    if (zip64) {
      put(dir, 0x0001, 2);
      put(dir, 8, 2);
      put(dir, offset, 8);
    }
  }
  const std::uint64_t dirOffset = out.size();
  out += dir;
  if (zip64) {
    const std::uint64_t z = out.size();
    put(out, 0x06064b50, 4);
    put(out, 44, 8);
    put(out, 45, 2);
    put(out, 45, 2);
    put(out, 0, 4);
    put(out, 0, 4);
    put(out, members.size(), 8);
    put(out, members.size(), 8);
    put(out, dir.size(), 8);
    put(out, dirOffset, 8);
    put(out, 0x07064b50, 4);
    put(out, 0, 4);
    put(out, z, 8);
    put(out, 1, 4);
  }
  put(out, 0x06054b50, 4);
  put(out, 0, 4);
  put(out, zip64 ? 0xffff : members.size(), 2);
  put(out, zip64 ? 0xffff : members.size(), 2);
  put(out, zip64 ? 0xffffffffu : dir.size(), 4);
  put(out, zip64 ? 0xffffffffu : dirOffset, 4);
  put(out, 0, 2);
  return out;
}

std::string writeFile(const std::string& name, const std::string& bytes) {
  const fs::path path = test::freshOutputDir("torch_zip_" + name) / name;
  std::ofstream(path, std::ios::binary) << bytes;
  return path.string();
}

std::string errorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const TorchSaveError& e) {
    return e.what();
  }
  return "no exception";
}

TEST(TorchZip, ReadsThePublishedCheckpointFixture) {
  if (!test::haveFixtures()) GTEST_SKIP() << "no fixtures at " << test::fixturesDir();
  const std::string path = (test::fixturesDir() / "gsnet_reference/gsnet_reference.tar").string();
  const TorchZipArchive zip(path);
  EXPECT_EQ(zip.folder(), "gsnet_reference");
  EXPECT_GT(zip.members().size(), 100u);
  EXPECT_TRUE(zip.has("data.pkl"));
  EXPECT_FALSE(zip.has("constants.pkl"));
  const std::vector<char> version = zip.read("version");
  EXPECT_EQ(std::string(version.begin(), version.end()), "3\n");
  EXPECT_EQ(zip.read("data/0").size(), 48000u);
  EXPECT_NO_THROW(zip.checkLibTorchCanOpen());
}

TEST(TorchZip, Zip64DirectoryAndOffsetsAreRead) {
  const std::vector<std::pair<std::string, std::string>> members = {
      {"a/data.pkl", "pickle"}, {"a/version", "3\n"}, {"a/data/0", std::string(70, 'x')}};
  for (bool zip64 : {false, true}) {
    const std::string path = writeFile(zip64 ? "zip64.pt" : "zip32.pt", storedZip(members, zip64));
    const TorchZipArchive zip(path);
    ASSERT_EQ(zip.members().size(), 3u) << zip64;
    EXPECT_EQ(zip.folder(), "a");
    const std::vector<char> data = zip.read("data/0");
    EXPECT_EQ(std::string(data.begin(), data.end()), std::string(70, 'x')) << zip64;
    EXPECT_NO_THROW(zip.checkLibTorchCanOpen());
  }
}

TEST(TorchZip, DamageIsAnErrorNamingTheFile) {
  const std::string good = storedZip({{"a/data.pkl", "pickle"}, {"a/version", "3\n"}});
  const std::string cut = writeFile("cut.pt", good.substr(0, good.size() - 30));
  EXPECT_NE(errorOf([&] { TorchZipArchive{cut}; }).find("cut.pt: not a complete zip archive"),
            std::string::npos);
  std::string flipped = good;
  flipped[flipped.find("pickle")] = 'P';  // the CRC-32 in both headers stays the old one
  const std::string crc = writeFile("crc.pt", flipped);
  EXPECT_NE(errorOf([&] { (void)TorchZipArchive(crc).read("data.pkl"); }).find("CRC-32 mismatch"),
            std::string::npos);
  EXPECT_NE(errorOf([&] {
              TorchZipArchive{writeFile("none.pt", "PK\x03\x04 not a zip")};
            }).find("none.pt: not a complete zip archive"),
            std::string::npos);
}

TEST(TorchZip, LibTorchsConstructorConditionsAreCheckedFirst) {
  // Each of these made LibTorch's PyTorchStreamReader throw from its constructor after it had
  // allocated its zip state, which it then leaked (LeakSanitizer in fuzz_weights).
  const std::vector<std::pair<std::string, std::vector<std::pair<std::string, std::string>>>>
      cases = {{"no version record", {{"a/data.pkl", "p"}}},
               {"version 0", {{"a/data.pkl", "p"}, {"a/version", "0\n"}}},
               {"version 11", {{"a/data.pkl", "p"}, {"a/version", "11\n"}}},
               {"a sign", {{"a/data.pkl", "p"}, {"a/version", "-3\n"}}},
               {"not in a folder", {{"data.pkl", "p"}, {"version", "3\n"}}}};
  for (const auto& [what, members] : cases) {
    const std::string path = writeFile("case.pt", storedZip(members));
    const std::string e = errorOf([&] { TorchZipArchive(path).checkLibTorchCanOpen(); });
    EXPECT_NE(e.find("case.pt: "), std::string::npos) << what << ": " << e;
  }
  const std::string ok =
      writeFile("ok.pt", storedZip({{"a/.data/version", "3"}, {"a/version", "x"}}));
  EXPECT_NO_THROW(TorchZipArchive(ok).checkLibTorchCanOpen()) << ".data/version comes first";
}

}  // namespace
}  // namespace graspscope::gsnet
