// graspscope: tests/engine/gsnet/net/weight_file_damage_test.cpp — weight files damaged in the ways
// the hardening work (issue 15: AddressSanitizer, LeakSanitizer, tests/fuzz/weights_fuzz.cpp) found
// to escape as something other than a clear error: a pickle container that holds itself (a
// reference cycle, never freed), a storage size whose byte count wraps around, and an epoch
// record that is not one integer (a c10::Error the CLI would call internal); then, from the GCC
// fuzz_weights run, an archive without a version record (LibTorch's reader leaked its zip state)
// and a member renamed in the directory (LibTorch's TorchScript importer crashed): graspscope's
// own files are now read by engine/gsnet/torch_zip and the unpickler, never by TorchScript.
#include <caffe2/serialize/inline_container.h>
#include <gtest/gtest.h>
#include <torch/torch.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "engine/gsnet/net/gsnet_model.h"
#include "engine/gsnet/net/gsnet_training.h"
#include "engine/gsnet/net/torch_pickle.h"
#include "engine/gsnet/torch_zip.h"
#include "tests/support/test_paths.h"

namespace graspscope::gsnet {
namespace {

std::string unpickleError(const std::string& pickle) {
  try {
    (void)unpickle(std::vector<char>(pickle.begin(), pickle.end()), "cycle.pkl");
  } catch (const TorchSaveError& e) {
    return e.what();
  }
  return "no exception";
}

TEST(WeightFileDamage, ContainerThatHoldsItselfIsRefused) {
  // EMPTY_LIST, BINPUT 0, BINGET 0, APPEND: l = []; l.append(l).
  std::string e =
      unpickleError(std::string("\x80\x02]q\x00h\x00"
                                "a.",
                                9));
  EXPECT_NE(e.find("list that holds itself"), std::string::npos) << e;
  EXPECT_NE(e.find("cycle.pkl"), std::string::npos) << e;
  // EMPTY_DICT, BINPUT 0, BININT1 1, BINGET 0, SETITEM: d = {}; d[1] = d.
  e = unpickleError(std::string("\x80\x02}q\x00K\x01h\x00s.", 11));
  EXPECT_NE(e.find("dict that holds itself"), std::string::npos) << e;
  // Sharing without a cycle stays legal: [x, x] with x = [].
  const std::string shared(
      "\x80\x02](]q\x00h\x00"
      "e.",
      11);
  const PyRef v = unpickle(std::vector<char>(shared.begin(), shared.end()), "shared");
  ASSERT_EQ(v->items.size(), 2u);
  EXPECT_EQ(v->items[0], v->items[1]);
}

TEST(WeightFileDamage, StorageSizeThatWrapsAroundIsRefused) {
  // {'w': FloatStorage of 2^62 + 1 elements}: × 4 bytes wraps to the record's 4 bytes, so the
  // old size check passed and at::empty was asked for 16 EiB.
  const auto text = [](const std::string& s) {
    return "X" + std::string(1, static_cast<char>(s.size())) + std::string(3, '\0') + s;
  };
  std::string numel = "\x8a\x08" + std::string("\x01\x00\x00\x00\x00\x00\x00\x40", 8);
  std::string pickle = "\x80\x02}(" + text("w") + "ctorch._utils\n_rebuild_tensor_v2\n(" + "(" +
                       text("storage") + "ctorch\nFloatStorage\n" + text("0") + text("cpu") +
                       numel + "tQ" + std::string("K\x00", 2) + "(K\x01tq\x01(K\x01t\x89" +
                       "ccollections\nOrderedDict\n)R" + "tR" + "u.";
  const std::string path = (test::freshOutputDir("weight_file_damage") / "wrap.tar").string();
  {
    caffe2::serialize::PyTorchStreamWriter zip(path);
    zip.writeRecord("data.pkl", pickle.data(), pickle.size());
    const float one = 1.0f;
    zip.writeRecord("data/0", &one, sizeof one);
    zip.writeEndOfFile();
  }
  try {
    (void)readTorchSave(path);
    ADD_FAILURE() << "no exception";
  } catch (const TorchSaveError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("4611686018427387905 elements of 4 bytes"), std::string::npos) << what;
    EXPECT_NE(what.find("wrap.tar"), std::string::npos) << what;
  }
}

TEST(WeightFileDamage, EpochRecordThatIsNotOneIntegerIsRefused) {
  const GsnetConfig c = GsnetConfig::small();
  std::vector<std::int64_t> cfg{c.backbone.inChannels, c.backbone.initDim};
  for (int p : c.backbone.planes)
    cfg.push_back(p);
  cfg.insert(cfg.end(),
             {c.backbone.outChannels, c.numView, c.cropDim, c.numAngle, c.numDepth, 50'000});
  const auto dir = test::freshOutputDir("weight_file_damage");
  for (const torch::Tensor& epoch :
       {torch::zeros({0}, torch::kLong), torch::ones({2}, torch::kLong),
        torch::ones({1}, torch::kFloat)}) {
    torch::serialize::OutputArchive archive, model;
    archive.write("gsnet_format",
                  torch::tensor({std::int64_t{0x4753'4e45'5431}, std::int64_t{1}}, torch::kLong));
    archive.write("gsnet_config", torch::tensor(cfg, torch::kLong));
    archive.write("gsnet_epoch", epoch);
    archive.write("model", model);
    const std::string path = (dir / "epoch.pt").string();
    archive.save_to(path);
    try {
      (void)describeGsnetFile(path);
      ADD_FAILURE() << "no exception for an epoch of " << epoch.sizes();
    } catch (const GsnetFileError& e) {
      EXPECT_NE(std::string(e.what()).find("epoch.pt: bad epoch record"), std::string::npos)
          << e.what();
    }
  }
}

TEST(WeightFileDamage, FuzzedWeightFilesAreRefusedNamingTheFile) {
  const std::filesystem::path dir =
      std::filesystem::path(GRASPSCOPE_SOURCE_DIR) / "tests/fuzz/regressions";
  for (const char* name : {"weights_no_version_record.tar", "weights_member_renamed.pt"}) {
    const std::string path = (dir / name).string();
    for (int reader = 0; reader < 2; ++reader) {
      try {
        if (reader == 0)
          (void)describeGsnetFile(path);
        else
          (void)loadGsnet(path);
        ADD_FAILURE() << name << ": no exception";
      } catch (const GsnetFileError& e) {
        EXPECT_NE(std::string(e.what()).find(name), std::string::npos) << e.what();
      } catch (const TorchSaveError& e) {
        EXPECT_NE(std::string(e.what()).find(name), std::string::npos) << e.what();
      }
    }
  }
}

TEST(WeightFileDamage, OwnFilesLoadWithoutTheirTorchScriptCode) {
  // The TorchScript class sources in code/ are what LibTorch's importer crashed on; graspscope
  // does not need them: with every code/ member renamed the weights still load, identically.
  GsnetNet net(GsnetConfig::small());
  const auto dir = test::freshOutputDir("weight_file_damage_code");
  const std::string path = (dir / "model.pt").string();
  saveGsnet(net, path);
  std::ifstream in(path, std::ios::binary);
  std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  int renamed = 0;
  for (auto at = bytes.find("/code/"); at != std::string::npos; at = bytes.find("/code/", at)) {
    bytes.replace(at, 6, "/kode/");
    ++renamed;
  }
  ASSERT_GE(renamed, 2) << "saveGsnet writes TorchScript sources under code/";
  const std::string stripped = (dir / "stripped.pt").string();
  std::ofstream(stripped, std::ios::binary) << bytes;
  GsnetNet loaded = loadGsnet(stripped);
  const auto a = net->named_parameters(), b = loaded->named_parameters();
  ASSERT_EQ(a.size(), b.size());
  for (const auto& p : a)
    EXPECT_TRUE(torch::equal(p.value(), b[p.key()])) << p.key();
  const auto ab = net->named_buffers(), bb = loaded->named_buffers();
  for (const auto& p : ab)
    EXPECT_TRUE(torch::equal(p.value(), bb[p.key()])) << p.key();
}

// Flips one byte in the middle of the largest data/ member's bytes (its CRC-32 then fails).
std::string damageLargestStorage(const std::string& path, const std::string& out) {
  const TorchZipArchive zip(path);
  const ZipMember* largest = nullptr;
  for (const ZipMember& m : zip.members())
    if (m.name.find("/data/") != std::string::npos && (!largest || m.size > largest->size))
      largest = &m;
  if (!largest) return "";
  std::ifstream in(path, std::ios::binary);
  std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::size_t header = largest->localHeaderOffset;
  const auto u16 = [&](std::size_t at) {
    return static_cast<std::size_t>(static_cast<unsigned char>(bytes[at])) |
           static_cast<std::size_t>(static_cast<unsigned char>(bytes[at + 1])) << 8;
  };
  const std::size_t data = header + 30 + u16(header + 26) + u16(header + 28);
  bytes[data + largest->size / 2] ^= 0x5a;
  std::ofstream(out, std::ios::binary) << bytes;
  return largest->name;
}

TEST(WeightFileDamage, AHeaderReadTouchesOnlyItsBytesAndALoadChecksEveryWeight) {
  // Tensors are read lazily: the widths of a file whose largest weight is damaged still read
  // (readGsnetConfig needs the config record only), while loading it fails naming the file.
  GsnetNet net(GsnetConfig::small());
  const auto dir = test::freshOutputDir("weight_file_lazy");
  const std::string path = (dir / "model.pt").string(), bad = (dir / "bad.pt").string();
  saveGsnet(net, path);
  ASSERT_FALSE(damageLargestStorage(path, bad).empty());
  EXPECT_TRUE(readGsnetConfig(bad).describeMismatch(GsnetConfig::small()).empty());
  try {
    (void)loadGsnet(bad);
    ADD_FAILURE() << "a damaged weight loaded";
  } catch (const std::exception& e) {
    EXPECT_NE(std::string(e.what()).find("bad.pt"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("CRC"), std::string::npos) << e.what();
  }
  // A published checkpoint's widths come from its tensors' shapes, without their data.
  const std::string reference =
      (test::sharedDir() / "data/fixtures/gsnet_reference/gsnet_reference.tar").string();
  if (!std::filesystem::exists(reference)) GTEST_SKIP() << reference << " is not here";
  const std::string badReference = (dir / "bad_reference.tar").string();
  ASSERT_FALSE(damageLargestStorage(reference, badReference).empty());
  EXPECT_EQ(readGsnetConfig(badReference).backbone.outChannels, 512);
  EXPECT_THROW((void)loadGsnet(badReference), std::exception);
}

}  // namespace
}  // namespace graspscope::gsnet
