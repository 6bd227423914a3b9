// graspscope: tests/engine/gsnet/net/gsnet_checkpoint_test.cpp — graspness_implementation
// checkpoints (torch.save archives) without the fixture: ME's kernel layout, the key map, a round
// trip through torch::pickle_save, and the errors for files that cannot be used.
#include <gtest/gtest.h>
#include <torch/serialize.h>
#include <torch/torch.h>

#include <filesystem>
#include <fstream>
#include <set>

#include "engine/gsnet/net/gsnet_checkpoint.h"
#include "engine/gsnet/net/torch_pickle.h"
#include "tests/support/test_paths.h"

namespace graspscope::gsnet {
namespace {
namespace fs = std::filesystem;

// graspscope's weights in the reference's layout: the inverse of loadReferenceState.
c10::impl::GenericDict referenceStateOf(GsnetNet& net) {
  std::map<std::string, torch::Tensor> ours;
  for (const auto& item : net->named_parameters(true))
    ours[item.key()] = item.value().detach();
  for (const auto& item : net->named_buffers(true))
    ours[item.key()] = item.value().detach();
  c10::impl::GenericDict dict(c10::StringType::get(), c10::TensorType::get());
  for (const KeyMapping& m : referenceKeyMap(net->config())) {
    torch::Tensor t = ours.at(m.graspscope).clone();
    switch (m.conversion) {
      case KeyConversion::MeKernel: {
        const int k = static_cast<int>(std::lround(std::cbrt(static_cast<double>(t.size(0)))));
        const auto perm = torch::tensor(meToGraspscopeOffsets(k), torch::kLong);
        t = torch::zeros_like(t).index_copy_(0, perm, t);
        break;
      }
      case KeyConversion::MeKernel1:
        t = t.squeeze(0);
        break;
      case KeyConversion::MeBias:
        t = t.reshape({1, -1});
        break;
      case KeyConversion::Same:
        break;
    }
    dict.insert(m.reference, t);
  }
  return dict;
}

// A checkpoint as train.py writes it: {'epoch', 'model_state_dict', 'optimizer_state_dict'}.
void writeCheckpoint(const c10::impl::GenericDict& state, const fs::path& path, int epoch = 3) {
  c10::impl::GenericDict root(c10::StringType::get(), c10::AnyType::get());
  root.insert("epoch", epoch);
  root.insert("model_state_dict", state);
  c10::impl::GenericDict optimizer(c10::StringType::get(), c10::AnyType::get());
  optimizer.insert("state", c10::impl::GenericDict(c10::IntType::get(), c10::AnyType::get()));
  optimizer.insert("lr", 1e-3);
  root.insert("optimizer_state_dict", optimizer);
  const std::vector<char> bytes = torch::pickle_save(root);
  std::ofstream f(path, std::ios::binary | std::ios::trunc);
  f.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
}

std::string loadError(const fs::path& path) {
  try {
    loadGsnet(path.string());
  } catch (const GsnetFileError& e) {
    return e.what();
  }
  return "no exception";
}

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

TEST(GsnetCheckpoint, MeKernelOffsetsAreXFastest) {
  // ME: k = ix + K·iy + K²·iz; graspscope: k = (ix·K + iy)·K + iz, same offsets per axis.
  for (int k : {1, 2, 3, 5}) {
    const auto perm = meToGraspscopeOffsets(k);
    const auto offsets = kernelOffsets(k);
    ASSERT_EQ(perm.size(), offsets.size());
    const int lo = offsets[0][0];
    std::set<std::int64_t> seen(perm.begin(), perm.end());
    EXPECT_EQ(seen.size(), perm.size());
    for (std::size_t g = 0; g < perm.size(); ++g) {
      const auto me = perm[g];
      const int ix = static_cast<int>(me % k), iy = static_cast<int>(me / k % k),
                iz = static_cast<int>(me / (k * k));
      EXPECT_EQ(offsets[g][0], lo + ix);
      EXPECT_EQ(offsets[g][1], lo + iy);
      EXPECT_EQ(offsets[g][2], lo + iz);
    }
  }
  // The 3³ offset of ME index 1 is (+1, 0, 0) − 1 per axis = (0, −1, −1): ix = 1, iy = iz = 0.
  const auto perm3 = meToGraspscopeOffsets(3);
  const auto it = std::find(perm3.begin(), perm3.end(), 1);
  const auto g = static_cast<std::size_t>(it - perm3.begin());
  EXPECT_EQ(kernelOffsets(3)[g], (std::array<int, 3>{0, -1, -1}));
}

// out[p] = Σ_k x[p + off_k]·W[k] (cross-correlation): one input voxel at q shows W_me[k] at the
// output voxel q − off_k once an ME kernel is loaded through the key map's conversion.
TEST(GsnetCheckpoint, LoadedMeKernelIsACrossCorrelation) {
  torch::manual_seed(5);
  std::vector<std::int64_t> flat;
  for (int x = -2; x <= 2; ++x)
    for (int y = -2; y <= 2; ++y)
      for (int z = -2; z <= 2; ++z)
        flat.insert(flat.end(), {0, x, y, z});
  const torch::Tensor coords = torch::tensor(flat, torch::kLong).view({-1, 4});
  const std::int64_t n = coords.size(0);
  const std::int64_t centre = (n - 1) / 2;  // (0, 0, 0)
  torch::Tensor feats = torch::zeros({n, 1});
  feats[centre][0] = 1.0f;
  for (int k : {3, 5}) {
    const torch::Tensor me = torch::randn({k * k * k, 1, 1});
    SparseConvolution conv(SparseConvOptions{1, 1, k, 1, false, false});
    {
      torch::NoGradGuard noGrad;
      conv->weight.copy_(me.index_select(0, torch::tensor(meToGraspscopeOffsets(k))));
    }
    const SparseTensor out = conv->forward(makeSparseTensor(coords, feats));
    const int lo = -(k - 1) / 2;
    for (int i = 0; i < k * k * k; ++i) {
      const int ix = i % k, iy = i / k % k, iz = i / (k * k);
      const int px = -(lo + ix), py = -(lo + iy), pz = -(lo + iz);
      const std::int64_t row = ((px + 2) * 5 + (py + 2)) * 5 + (pz + 2);
      EXPECT_FLOAT_EQ(out.feats[row][0].item<float>(), me[i][0][0].item<float>())
          << "k" << k << " ME index " << i;
    }
  }
}

TEST(GsnetCheckpoint, KeyMapCoversEveryParameterOnce) {
  for (const GsnetConfig& cfg : {GsnetConfig::paper(), GsnetConfig::small()}) {
    GsnetNet net(cfg);
    const auto map = referenceKeyMap(cfg);
    std::set<std::string> ours, refs;
    for (const KeyMapping& m : map) {
      EXPECT_TRUE(ours.insert(m.graspscope).second) << m.graspscope;
      EXPECT_TRUE(refs.insert(m.reference).second) << m.reference;
    }
    const auto params = net->named_parameters(true);
    const auto buffers = net->named_buffers(true);
    EXPECT_EQ(ours.size(), params.size() + buffers.size());
    for (const auto& p : params)
      EXPECT_TRUE(ours.count(p.key())) << p.key();
    for (const auto& b : buffers)
      EXPECT_TRUE(ours.count(b.key())) << b.key();
    if (cfg == GsnetConfig::paper()) EXPECT_EQ(map.size(), 216u);  // keys.txt
  }
}

TEST(GsnetCheckpoint, PickleSaveRoundTripGivesIdenticalWeights) {
  torch::manual_seed(11);
  GsnetNet net(GsnetConfig::small());
  {
    torch::NoGradGuard noGrad;  // BN statistics away from their defaults
    for (auto& b : net->named_buffers(true))
      if (b.value().is_floating_point()) b.value().uniform_(0.5, 1.5);
  }
  const fs::path path = test::freshOutputDir("gsnet_checkpoint_roundtrip") / "small.tar";
  writeCheckpoint(referenceStateOf(net), path, 7);
  EXPECT_EQ(weightFileKind(path.string()), WeightFileKind::TorchSave);
  EXPECT_EQ(readGsnetConfig(path.string()), GsnetConfig::small());
  int epoch = 0;
  GsnetNet loaded = loadReferenceCheckpoint(path.string(), &epoch);
  EXPECT_EQ(epoch, 7);
  const auto p1 = net->named_parameters(), p2 = loaded->named_parameters();
  for (const auto& kv : p1)
    EXPECT_TRUE(kv.value().equal(p2[kv.key()])) << kv.key();
  const auto b1 = net->named_buffers(), b2 = loaded->named_buffers();
  for (const auto& kv : b1)
    EXPECT_TRUE(kv.value().equal(b2[kv.key()])) << kv.key();
  // loadGsnet tells the formats apart by content, whatever the extension.
  EXPECT_EQ(loadGsnet(path.string())->config(), GsnetConfig::small());
  const fs::path own = path.parent_path() / "small.pt";
  saveGsnet(net, own.string());
  EXPECT_EQ(weightFileKind(own.string()), WeightFileKind::Graspscope);
}

TEST(GsnetCheckpoint, BadCheckpointsNameTheKey) {
  GsnetNet net(GsnetConfig::small());
  const fs::path dir = test::freshOutputDir("gsnet_checkpoint_bad");
  const c10::impl::GenericDict good = referenceStateOf(net);
  const auto variant = [&](const std::function<void(c10::impl::GenericDict&)>& edit,
                           const char* name) {
    c10::impl::GenericDict d = good.copy();
    edit(d);
    const fs::path p = dir / name;
    writeCheckpoint(d, p);
    return loadError(p);
  };
  std::string e = variant([](auto& d) { (void)d.erase("backbone.block3.0.norm2.bn.running_var"); },
                          "missing.tar");
  EXPECT_TRUE(contains(e, "missing key 'backbone.block3.0.norm2.bn.running_var'")) << e;
  EXPECT_TRUE(contains(e, "missing.tar")) << e;
  e = variant([](auto& d) { d.insert("swad.conv3.weight", torch::zeros({2})); }, "extra.tar");
  EXPECT_TRUE(contains(e, "unexpected key 'swad.conv3.weight'")) << e;
  e = variant(
      [](auto& d) {
        d.insert_or_assign("rotation.conv1.weight", torch::zeros({128, 127, 1}));
      },
      "shape.tar");
  EXPECT_TRUE(
      contains(e, "'rotation.conv1.weight' has shape (128, 127, 1), expected (128, 128, 1)"))
      << e;
  e = variant([](auto& d) { (void)d.erase("backbone.final.kernel"); }, "no_final.tar");
  EXPECT_TRUE(contains(e, "missing key 'backbone.final.kernel'")) << e;
  e = variant(
      [](auto& d) {
        d.insert_or_assign("swad.conv_swad.weight", torch::zeros({95, 64, 1}));
      },
      "swad.tar");
  EXPECT_TRUE(contains(e, "'swad.conv_swad.weight' has shape (95, 64, 1)")) << e;

  // Not a checkpoint dict, a truncated archive, bytes, a legacy pickle.
  {
    c10::impl::GenericDict root(c10::StringType::get(), c10::AnyType::get());
    root.insert("epoch", 1);
    const std::vector<char> bytes = torch::pickle_save(root);
    std::ofstream(dir / "nostate.tar", std::ios::binary).write(bytes.data(), bytes.size());
  }
  e = loadError(dir / "nostate.tar");
  EXPECT_TRUE(contains(e, "no 'model_state_dict'")) << e;
  writeCheckpoint(good, dir / "cut.tar");
  fs::resize_file(dir / "cut.tar", fs::file_size(dir / "cut.tar") / 2);
  e = loadError(dir / "cut.tar");
  EXPECT_TRUE(contains(e, "truncated")) << e;
  EXPECT_TRUE(contains(e, "cut.tar")) << e;
  std::ofstream(dir / "bytes.tar") << "PK\x03\x04 but nothing else";
  e = loadError(dir / "bytes.tar");
  EXPECT_TRUE(contains(e, "bytes.tar")) << e;
  std::ofstream(dir / "legacy.tar", std::ios::binary) << "\x80\x02\x8a\x0a";
  e = loadError(dir / "legacy.tar");
  EXPECT_TRUE(contains(e, "legacy format")) << e;
}

TEST(GsnetCheckpoint, UnpicklerReadsPythonOpcodes) {
  // {'a': [1], 'b': (-3, 2.5, 'x'), 'c': None, 'd': True, 'e': 2**40} as Python's protocol 2
  // pickler writes it (APPEND for the one-element list, LONG1 for the big int).
  const std::vector<unsigned char> bytes = {
      0x80, 0x02, 0x7d, 0x71, 0x00, 0x28, 0x58, 0x01, 0x00, 0x00, 0x00, 0x61, 0x71, 0x01, 0x5d,
      0x71, 0x02, 0x4b, 0x01, 0x61, 0x58, 0x01, 0x00, 0x00, 0x00, 0x62, 0x71, 0x03, 0x4a, 0xfd,
      0xff, 0xff, 0xff, 0x47, 0x40, 0x04, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x58, 0x01, 0x00,
      0x00, 0x00, 0x78, 0x71, 0x04, 0x87, 0x71, 0x05, 0x58, 0x01, 0x00, 0x00, 0x00, 0x63, 0x71,
      0x06, 0x4e, 0x58, 0x01, 0x00, 0x00, 0x00, 0x64, 0x71, 0x07, 0x88, 0x58, 0x01, 0x00, 0x00,
      0x00, 0x65, 0x71, 0x08, 0x8a, 0x06, 0x00, 0x00, 0x00, 0x00, 0x00, 0x01, 0x75, 0x2e};
  const std::string p(bytes.begin(), bytes.end());
  const PyRef v = unpickle(std::vector<char>(p.begin(), p.end()), "test");
  ASSERT_EQ(v->kind, PyValue::Kind::Dict);
  ASSERT_EQ(v->entries.size(), 5u);
  EXPECT_EQ(v->find("a")->items.at(0)->integer, 1);
  EXPECT_EQ(v->find("b")->items.at(0)->integer, -3);
  EXPECT_EQ(v->find("b")->items.at(1)->real, 2.5);
  EXPECT_EQ(v->find("b")->items.at(2)->text, "x");
  EXPECT_EQ(v->find("c")->kind, PyValue::Kind::None);
  EXPECT_TRUE(v->find("d")->boolean);
  EXPECT_EQ(v->find("e")->integer, std::int64_t{1} << 40);
  const std::string cut = p.substr(0, 30);
  EXPECT_THROW(unpickle(std::vector<char>(cut.begin(), cut.end()), "test"), TorchSaveError);
}

}  // namespace
}  // namespace graspscope::gsnet
