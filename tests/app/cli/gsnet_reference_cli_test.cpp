// graspscope: tests/app/cli/gsnet_reference_cli_test.cpp — the verbs with a
// graspness_implementation checkpoint (../shared/data/fixtures/gsnet_reference): detect reproduces
// the reference's decoded grasps, render --model draws with it, and damaged copies of it
// (truncated, a key renamed, a tensor's shape changed) fail with exit 1 and a message naming the
// file and key.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>

#include "io/formats/atomic_file.h"
#include "io/formats/grasp_files.h"
#include "io/formats/npy.h"
#include "io/formats/npz.h"
#include "tests/support/cli_runner.h"
#include "tests/support/test_paths.h"

namespace graspscope {
namespace {
namespace fs = std::filesystem;
using test::runCli;

fs::path referenceDir() {
  return test::fixturesDir() / "gsnet_reference";
}
fs::path referenceTar() {
  return referenceDir() / "gsnet_reference.tar";
}

#define REQUIRE_REFERENCE()                                                                      \
  do {                                                                                           \
    GRASPSCOPE_REQUIRE_FIXTURES();                                                               \
    if (!fs::exists(referenceTar())) GTEST_SKIP() << "no GSNet reference at " << referenceDir(); \
  } while (0)

using test::says;

std::string readAll(const fs::path& p) {
  const auto bytes = io::readFileBytes(p.string());
  return std::string(bytes.begin(), bytes.end());
}

void writeAll(const fs::path& p, const std::string& bytes) {
  std::ofstream f(p, std::ios::binary | std::ios::trunc);
  f.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
}

std::uint32_t crc32(const char* data, std::size_t n) {
  std::uint32_t c = 0xFFFFFFFFu;
  for (std::size_t i = 0; i < n; ++i) {
    c ^= static_cast<unsigned char>(data[i]);
    for (int k = 0; k < 8; ++k)
      c = (c >> 1) ^ (0xEDB88320u & (0u - (c & 1u)));
  }
  return ~c;
}

std::uint32_t le32(const std::string& s, std::size_t at) {
  std::uint32_t v = 0;
  for (int i = 3; i >= 0; --i)
    v = (v << 8) | static_cast<unsigned char>(s[at + static_cast<std::size_t>(i)]);
  return v;
}
std::uint16_t le16(const std::string& s, std::size_t at) {
  return static_cast<std::uint16_t>(static_cast<unsigned char>(s[at]) |
                                    (static_cast<unsigned char>(s[at + 1]) << 8));
}
void put32(std::string& s, std::size_t at, std::uint32_t v) {
  for (int i = 0; i < 4; ++i)
    s[at + static_cast<std::size_t>(i)] = static_cast<char>((v >> (8 * i)) & 0xFF);
}

// Edits the (stored, uncompressed) data.pkl of a torch.save zip in place with `edit`, which
// must keep its length, and fixes its CRC. PyTorch's writer leaves CRC and sizes out of the
// local header (flag bit 3): they are in the central directory and the data descriptor.
std::string editPickle(std::string zip, const std::function<void(std::string&)>& edit) {
  const std::string name = "gsnet_reference/data.pkl";
  const std::size_t central = zip.find(name, zip.find(name) + name.size()) - 46;
  EXPECT_EQ(le32(zip, central), 0x02014b50u);
  EXPECT_EQ(le16(zip, central + 10), 0u);  // stored
  const std::size_t size = le32(zip, central + 24);
  const std::size_t local = le32(zip, central + 42);
  EXPECT_EQ(le32(zip, local), 0x04034b50u);
  const std::size_t data = local + 30 + le16(zip, local + 26) + le16(zip, local + 28);
  std::string pickle = zip.substr(data, size);
  edit(pickle);
  EXPECT_EQ(pickle.size(), size);
  zip.replace(data, size, pickle);
  const std::uint32_t crc = crc32(pickle.data(), pickle.size());
  put32(zip, central + 16, crc);
  if (le32(zip, local + 14) != 0) put32(zip, local + 14, crc);
  if (le16(zip, local + 6) & 8u) {  // data descriptor, with or without its signature
    const std::size_t d = data + size;
    put32(zip, le32(zip, d) == 0x08074b50u ? d + 4 : d, crc);
  }
  return zip;
}

// The pickle bytes of a key: BINUNICODE, 4-byte length, the text.
std::string keyBytes(const std::string& key) {
  std::string b = "X";
  const auto n = static_cast<std::uint32_t>(key.size());
  for (int i = 0; i < 4; ++i)
    b.push_back(static_cast<char>((n >> (8 * i)) & 0xFF));
  return b + key;
}

TEST(GsnetReferenceCli, DetectWithThePublishedCheckpointGivesTheReferenceGrasps) {
  REQUIRE_REFERENCE();
  const fs::path dir = test::freshOutputDir("gsnet_reference_cli_detect");
  const std::string input = (referenceDir() / "input_points.npy").string();
  const auto r = runCli({"detect", input, "--model", referenceTar().string(), "--as-sampled", "-o",
                         (dir / "b.npz").string(), "--grasps", (dir / "g.npy").string()});
  ASSERT_EQ(r.exitCode, 0) << r.output;
  EXPECT_TRUE(says(r, "paper, C = 512, graspness_implementation weights")) << r.output;
  EXPECT_TRUE(says(r, "15000 points in, 13475 graspable, 1024 seeds, 1024 grasps")) << r.output;

  const GraspGroup got = io::readGraspGroup((dir / "g.npy").string());
  const std::vector<float> want =
      io::readNpy((referenceDir() / "expected_grasps.npy").string()).toFloat();
  // Rows whose best (angle, depth) cell leads by < 1e-5 in the reference may pick another cell.
  const std::vector<float> score =
      io::NpzReader((referenceDir() / "expected_end_points.npz").string())
          .read("grasp_score_pred")
          .toFloat();
  ASSERT_EQ(got.size(), 1024u);
  ASSERT_EQ(want.size(), 1024u * 17);
  double worst = 0;
  for (std::size_t s = 0; s < got.size(); ++s) {
    std::array<float, 48> cells;
    std::copy_n(score.begin() + static_cast<long>(48 * s), 48, cells.begin());
    std::partial_sort(cells.begin(), cells.begin() + 2, cells.end(), std::greater<>());
    const bool tossUp = cells[0] - cells[1] < 1e-5f;
    const auto row = got[s].toRow();
    for (int c = 0; c < 17; ++c) {
      if (tossUp && c != 0 && c != 2 && c < 13) continue;
      worst = std::max(worst, std::abs(row[static_cast<std::size_t>(c)] - want[17 * s + c]));
    }
  }
  EXPECT_LE(worst, 1e-4);

  // Every end_point in the bundle holds the reference's values under the reference's key:
  // objectness_score the two raw logits (not [0, obj1 - obj0]), widths as GSNet's 10 x width.
  const io::NpzReader bundle((dir / "b.npz").string());
  const io::NpzReader reference((referenceDir() / "expected_end_points.npz").string());
  int compared = 0;
  for (const std::string& key : bundle.names()) {
    if (key == "grasps" || !reference.has(key)) continue;
    const io::NpyArray a = bundle.read(key), b = reference.read(key);
    ASSERT_EQ(a.shape, b.shape) << key;
    const std::vector<double> x = a.toDouble(), y = b.toDouble();
    double diff = 0;
    for (std::size_t i = 0; i < x.size(); ++i) {
      if (key == "grasp_top_view_inds" && x[i] != y[i]) {
        // A view whose lead over the runner-up is below the reference's float noise may differ.
        const std::vector<float> row = reference.read("view_score").toFloat();
        std::vector<float> r(row.begin() + static_cast<long>(300 * i),
                             row.begin() + static_cast<long>(300 * (i + 1)));
        std::partial_sort(r.begin(), r.begin() + 2, r.end(), std::greater<>());
        if (r[0] - r[1] < 1e-5f) continue;
      }
      diff = std::max(diff, std::abs(x[i] - y[i]));
    }
    EXPECT_LE(diff, 1e-4) << key;
    ++compared;
  }
  EXPECT_TRUE(bundle.has("objectness_score"));
  EXPECT_GE(compared, 7) << "point_clouds, objectness_score, graspness_score, xyz_graspable, "
                            "view_score, grasp_top_view_inds, grasp_score_pred, grasp_width_pred";

  // render --model takes the checkpoint too (the model is read by content, not extension).
  const auto pic = runCli({"render", input, "--model", referenceTar().string(), "--color",
                           "graspness_pred", "-o", (dir / "pred.png").string()});
  ASSERT_EQ(pic.exitCode, 0) << pic.output;
  EXPECT_TRUE(fs::exists(dir / "pred.png"));
}

TEST(GsnetReferenceCli, DamagedCheckpointsFailNamingTheFileAndKey) {
  REQUIRE_REFERENCE();
  const fs::path dir = test::freshOutputDir("gsnet_reference_cli_bad");
  const std::string input = (referenceDir() / "input_points.npy").string();
  const std::string original = readAll(referenceTar());
  const auto detect = [&](const fs::path& model) {
    return runCli({"detect", input, "--model", model.string(), "--as-sampled", "-o",
                   (dir / "b.npz").string()});
  };

  const fs::path cut = dir / "truncated.tar";
  writeAll(cut, original.substr(0, original.size() / 2));
  auto r = detect(cut);
  EXPECT_EQ(r.exitCode, 1) << r.output;
  EXPECT_TRUE(says(r, cut.string())) << r.output;
  EXPECT_TRUE(says(r, "truncated")) << r.output;

  // A key renamed (same length, so the zip stays valid): missing, and the stranger named too.
  const fs::path renamed = dir / "missing_key.tar";
  writeAll(renamed, editPickle(original, [](std::string& p) {
             const std::string from = keyBytes("backbone.block3.0.norm2.bn.running_var");
             const std::size_t at = p.find(from);
             ASSERT_NE(at, std::string::npos);
             p.replace(at, from.size(), keyBytes("backbone.block3.0.norm2.bn.running_vaR"));
           }));
  r = detect(renamed);
  EXPECT_EQ(r.exitCode, 1) << r.output;
  EXPECT_TRUE(says(r, renamed.string())) << r.output;
  EXPECT_TRUE(says(r, "missing key 'backbone.block3.0.norm2.bn.running_var'")) << r.output;
  EXPECT_TRUE(says(r, "unexpected key 'backbone.block3.0.norm2.bn.running_vaR'")) << r.output;

  // graspable.conv_graspable.bias stored as (2,) instead of (3,): its size tuple is
  // BININT1 3, TUPLE1 right after the storage id (BINPERSID) and the offset (BININT1 0).
  const fs::path shape = dir / "wrong_shape.tar";
  writeAll(shape, editPickle(original, [](std::string& p) {
             const std::size_t key = p.find(keyBytes("graspable.conv_graspable.bias"));
             ASSERT_NE(key, std::string::npos);
             const std::string size3 = std::string("QK\x00K\x03\x85", 6);
             const std::size_t at = p.find(size3, key);
             ASSERT_NE(at, std::string::npos);
             p[at + 4] = '\x02';
           }));
  r = detect(shape);
  EXPECT_EQ(r.exitCode, 1) << r.output;
  EXPECT_TRUE(says(r, shape.string())) << r.output;
  EXPECT_TRUE(says(r, "'graspable.conv_graspable.bias' has shape (2,), expected (3,)")) << r.output;
  EXPECT_FALSE(fs::exists(dir / "b.npz"));
  for (const auto& p : {cut, renamed, shape})
    fs::remove(p);
}

}  // namespace
}  // namespace graspscope
