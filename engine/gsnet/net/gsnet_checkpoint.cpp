// graspscope: engine/gsnet/net/gsnet_checkpoint.cpp — published GSNet checkpoints.
#include "engine/gsnet/net/gsnet_checkpoint.h"

#include <torch/torch.h>

#include <map>
#include <set>
#include <sstream>

#include "engine/gsnet/gsnet_constants.h"
#include "engine/gsnet/net/torch_pickle.h"

namespace graspscope::gsnet {
namespace {

const char* const kBnEntries[] = {"weight", "bias", "running_mean", "running_var",
                                  "num_batches_tracked"};

std::string shapeText(at::IntArrayRef sizes) {
  std::ostringstream s;
  s << '(';
  for (std::size_t i = 0; i < sizes.size(); ++i)
    s << (i ? ", " : "") << sizes[i];
  s << (sizes.size() == 1 ? ",)" : ")");
  return s.str();
}

[[noreturn]] void fail(const std::string& path, const std::string& what) {
  throw GsnetFileError("gsnet: " + path + ": " + what);
}

// The shape the reference stores for a graspscope tensor of shape `ours`.
std::vector<std::int64_t> referenceShape(at::IntArrayRef ours, KeyConversion c) {
  switch (c) {
    case KeyConversion::MeKernel1:
      return {ours[1], ours[2]};
    case KeyConversion::MeBias:
      return {1, ours[0]};
    case KeyConversion::Same:
    case KeyConversion::MeKernel:
      break;
  }
  return ours.vec();
}

int cubeRoot(std::int64_t volume) {
  int k = 1;
  while (static_cast<std::int64_t>(k) * k * k < volume)
    ++k;
  return k;
}

at::Tensor convert(const at::Tensor& ref, KeyConversion c) {
  switch (c) {
    case KeyConversion::MeKernel: {
      const auto perm = meToGraspscopeOffsets(cubeRoot(ref.size(0)));
      return ref.index_select(0, torch::tensor(perm, torch::kLong));
    }
    case KeyConversion::MeKernel1:
      return ref.unsqueeze(0);
    case KeyConversion::MeBias:
      return ref.reshape({-1});
    case KeyConversion::Same:
      break;
  }
  return ref;
}

const at::Tensor* findKey(const StateDict& state, const std::string& key) {
  for (const auto& [k, t] : state)
    if (k == key) return &t;
  return nullptr;
}

// The tensor of a defining key, checked for its rank (and, with `dim0`, its first size).
const at::Tensor& definingKey(const StateDict& state, const std::string& key, std::size_t rank,
                              const std::string& path, const char* expected) {
  const at::Tensor* t = findKey(state, key);
  if (!t) fail(path, "missing key '" + key + "' in model_state_dict");
  if (t->dim() != static_cast<std::int64_t>(rank))
    fail(path, "'" + key + "' has shape " + shapeText(t->sizes()) + ", expected " + expected);
  return *t;
}

}  // namespace

std::vector<std::int64_t> meToGraspscopeOffsets(int k) {
  std::vector<std::int64_t> perm;
  perm.reserve(static_cast<std::size_t>(k) * k * k);
  for (int ix = 0; ix < k; ++ix)
    for (int iy = 0; iy < k; ++iy)
      for (int iz = 0; iz < k; ++iz)
        perm.push_back(ix + k * iy + k * k * iz);
  return perm;
}

std::vector<KeyMapping> referenceKeyMap(const GsnetConfig& config) {
  std::vector<KeyMapping> map;
  const auto add = [&](std::string ref, std::string ours, KeyConversion c) {
    map.push_back({std::move(ref), std::move(ours), c});
  };
  const auto bn = [&](const std::string& ref, const std::string& ours) {
    for (const char* e : kBnEntries)
      add(ref + ".bn." + e, ours + ".bn." + e, KeyConversion::Same);
  };
  const auto& p = config.backbone.planes;
  const int init = config.backbone.initDim;
  // The backbone in MinkUNetBase.forward order; graspscope names each conv's BN "<conv>_bn".
  const auto convBn = [&](const std::string& conv, const std::string& norm) {
    add("backbone." + conv + ".kernel", "backbone." + conv + ".weight", KeyConversion::MeKernel);
    bn("backbone." + norm, "backbone." + conv + "_bn");
  };
  const int blockIn[8] = {init,        p[0],        p[1],        p[2],
                          p[4] + p[2], p[5] + p[1], p[6] + p[0], p[7] + init};
  const auto block = [&](int i) {
    const std::string ref = "backbone.block" + std::to_string(i) + ".0";
    const std::string ours = "backbone.block" + std::to_string(i);
    for (const char* c : {"1", "2"}) {
      add(ref + ".conv" + c + ".kernel", ours + ".conv" + c + ".weight", KeyConversion::MeKernel);
      bn(ref + ".norm" + c, ours + ".norm" + c);
    }
    if (blockIn[i - 1] != p[static_cast<std::size_t>(i - 1)]) {
      add(ref + ".downsample.0.kernel", ours + ".downsample_conv.weight", KeyConversion::MeKernel1);
      bn(ref + ".downsample.1", ours + ".downsample_norm");
    }
  };
  convBn("conv0p1s1", "bn0");
  convBn("conv1p1s2", "bn1");
  block(1);
  convBn("conv2p2s2", "bn2");
  block(2);
  convBn("conv3p4s2", "bn3");
  block(3);
  convBn("conv4p8s2", "bn4");
  block(4);
  convBn("convtr4p16s2", "bntr4");
  block(5);
  convBn("convtr5p8s2", "bntr5");
  block(6);
  convBn("convtr6p4s2", "bntr6");
  block(7);
  convBn("convtr7p2s2", "bntr7");
  block(8);
  add("backbone.final.kernel", "backbone.final.weight", KeyConversion::MeKernel1);
  add("backbone.final.bias", "backbone.final.bias", KeyConversion::MeBias);
  // The heads are plain torch modules with the same names, except CloudCrop's SharedMLP
  // (layerL.conv / layerL.bn.bn → graspscope's Sequential slots 3L and 3L + 1).
  for (const char* m : {"graspable.conv_graspable", "rotation.conv1", "rotation.conv2"})
    for (const char* e : {"weight", "bias"})
      add(std::string(m) + "." + e, std::string(m) + "." + e, KeyConversion::Same);
  for (int layer = 0; layer < 2; ++layer) {
    const std::string ref = "crop.mlps.layer" + std::to_string(layer);
    add(ref + ".conv.weight", "crop.mlp." + std::to_string(3 * layer) + ".weight",
        KeyConversion::Same);
    for (const char* e : kBnEntries)
      add(ref + ".bn.bn." + e, "crop.mlp." + std::to_string(3 * layer + 1) + "." + e,
          KeyConversion::Same);
  }
  for (const char* m : {"swad.conv1", "swad.conv_swad"})
    for (const char* e : {"weight", "bias"})
      add(std::string(m) + "." + e, std::string(m) + "." + e, KeyConversion::Same);
  return map;
}

GsnetConfig referenceConfig(const StateDict& state, const std::string& path) {
  GsnetConfig c;
  const at::Tensor& conv0 =
      definingKey(state, "backbone.conv0p1s1.kernel", 3, path, "a (125, in, out) kernel");
  if (conv0.size(0) != 125)
    fail(path, "'backbone.conv0p1s1.kernel' has shape " + shapeText(conv0.sizes()) +
                   ", expected a 5x5x5 kernel (125, in, out)");
  c.backbone.inChannels = static_cast<int>(conv0.size(1));
  c.backbone.initDim = static_cast<int>(conv0.size(2));
  for (int i = 0; i < 8; ++i) {
    const std::string key = "backbone.block" + std::to_string(i + 1) + ".0.conv1.kernel";
    c.backbone.planes[static_cast<std::size_t>(i)] =
        static_cast<int>(definingKey(state, key, 3, path, "a (27, in, out) kernel").size(2));
  }
  c.backbone.outChannels = static_cast<int>(
      definingKey(state, "backbone.final.kernel", 2, path, "an (in, out) kernel").size(1));
  const at::Tensor& views =
      definingKey(state, "rotation.conv2.weight", 3, path, "a Conv1d weight (views, C, 1)");
  c.numView = static_cast<int>(views.size(0));
  if (c.numView != kNumViews)
    fail(path, "'rotation.conv2.weight' has shape " + shapeText(views.sizes()) + ": " +
                   std::to_string(c.numView) + " views, graspscope's GSNet has " +
                   std::to_string(kNumViews));
  c.cropDim = static_cast<int>(definingKey(state, "crop.mlps.layer0.conv.weight", 4, path,
                                           "a Conv2d weight (D, 3 + C, 1, 1)")
                                   .size(0));
  const at::Tensor& swad =
      definingKey(state, "swad.conv_swad.weight", 3, path, "a Conv1d weight (96, D, 1)");
  if (swad.size(0) != 2 * kNumAngles * kNumDepths)
    fail(path, "'swad.conv_swad.weight' has shape " + shapeText(swad.sizes()) + ": " +
                   std::to_string(swad.size(0)) + " outputs, graspscope decodes 2 x " +
                   std::to_string(kNumAngles) + " angles x " + std::to_string(kNumDepths) +
                   " depths = " + std::to_string(2 * kNumAngles * kNumDepths));
  c.numAngle = kNumAngles;
  c.numDepth = kNumDepths;
  for (int w : c.backbone.planes)
    if (w < 1) fail(path, "a backbone block has no channels");
  if (c.backbone.inChannels < 1 || c.backbone.initDim < 1 || c.backbone.outChannels < 1 ||
      c.cropDim < 1)
    fail(path, "a layer of the checkpoint has no channels");
  return c;
}

void loadReferenceState(GsnetNet& net, const StateDict& state, const std::string& path) {
  const std::vector<KeyMapping> map = referenceKeyMap(net->config());
  std::map<std::string, at::Tensor> ours;
  for (const auto& item : net->named_parameters(true))
    ours[item.key()] = item.value();
  for (const auto& item : net->named_buffers(true))
    ours[item.key()] = item.value();

  // Missing keys first (a renamed key is both: name the two together), then unexpected ones.
  std::set<std::string> expected, present;
  for (const KeyMapping& m : map)
    expected.insert(m.reference);
  std::vector<std::string> unexpected, missing;
  for (const auto& [key, t] : state) {
    present.insert(key);
    if (!expected.count(key)) unexpected.push_back(key + "' " + shapeText(t.sizes()));
  }
  for (const KeyMapping& m : map)
    if (!present.count(m.reference)) missing.push_back(m.reference);
  const auto more = [](const std::vector<std::string>& v) {
    return v.size() > 1 ? " and " + std::to_string(v.size() - 1) + " more" : std::string();
  };
  if (!missing.empty()) {
    std::string msg = "missing key '" + missing[0] + "'" + more(missing) + " in model_state_dict";
    if (!unexpected.empty())
      msg += " (it has the unexpected key '" + unexpected[0] + more(unexpected) + ")";
    fail(path, msg);
  }
  if (!unexpected.empty()) {
    std::string hint;
    if (unexpected[0].rfind("module.", 0) == 0)
      hint = " (saved from nn.DataParallel? the keys should not start with 'module.')";
    fail(path, "unexpected key '" + unexpected[0] + more(unexpected) +
                   " in model_state_dict: not part of GSNet's GraspNet" + hint);
  }
  std::set<std::string> filled;
  torch::NoGradGuard noGrad;
  for (const KeyMapping& m : map) {
    const at::Tensor* ref = findKey(state, m.reference);
    const auto it = ours.find(m.graspscope);
    if (it == ours.end())
      throw std::logic_error("gsnet: reference key " + m.reference + " maps to no parameter " +
                             m.graspscope);
    at::Tensor& dst = it->second;
    const std::vector<std::int64_t> want = referenceShape(dst.sizes(), m.conversion);
    if (ref->sizes() != at::IntArrayRef(want))
      fail(path, "'" + m.reference + "' has shape " + shapeText(ref->sizes()) + ", expected " +
                     shapeText(want) + " for this network's widths");
    const bool floating = at::isFloatingType(dst.scalar_type());
    if (floating != at::isFloatingType(ref->scalar_type()))
      fail(path, "'" + m.reference + "' holds " + std::string(c10::toString(ref->scalar_type())) +
                     " values, expected " + std::string(c10::toString(dst.scalar_type())));
    const at::Tensor v = convert(*ref, m.conversion).to(dst.scalar_type());
    if (floating && !torch::isfinite(v).all().item<bool>())
      fail(path, "'" + m.reference + "' holds non-finite values");
    dst.copy_(v);
    filled.insert(m.graspscope);
  }
  for (const auto& [name, t] : ours)
    if (!filled.count(name))
      throw std::logic_error("gsnet: parameter " + name + " has no reference key");
}

ReferenceCheckpoint readReferenceCheckpoint(const std::string& path, bool shapesOnly) {
  TorchSaveArchive archive;
  try {
    archive = readTorchSave(path);
  } catch (const TorchSaveError& e) {
    throw GsnetFileError(std::string("gsnet: ") + e.what());
  }
  const PyRef& root = archive.root;
  if (root->kind != PyValue::Kind::Dict)
    fail(path, "the checkpoint holds a " + root->typeName() + ", expected a dict");
  ReferenceCheckpoint out;
  std::shared_ptr<const PyValue> state = root->find("model_state_dict");
  if (!state) {
    // A bare state_dict saved on its own: every value a tensor.
    bool bare = !root->entries.empty();
    for (const auto& [k, v] : root->entries)
      bare = bare && k->kind == PyValue::Kind::String && v->kind == PyValue::Kind::Tensor;
    if (!bare) {
      std::string keys;
      for (const auto& [k, v] : root->entries)
        if (k->kind == PyValue::Kind::String && keys.size() < 120)
          keys += (keys.empty() ? "" : ", ") + k->text;
      fail(path, "no 'model_state_dict' in the checkpoint (its keys: " + keys + ")");
    }
    state = root;
  }
  if (state->kind != PyValue::Kind::Dict)
    fail(path, "'model_state_dict' is a " + state->typeName() + ", expected a dict");
  for (const auto& [k, v] : state->entries) {
    if (k->kind != PyValue::Kind::String) fail(path, "model_state_dict has a non-string key");
    if (v->kind != PyValue::Kind::Tensor)
      fail(path, "model_state_dict['" + k->text + "'] is a " + v->typeName() + ", not a tensor");
    out.state.emplace_back(k->text, shapesOnly ? archive.shape(*v) : archive.tensor(*v));
  }
  if (const auto epoch = root->find("epoch"); epoch && epoch->kind == PyValue::Kind::Int)
    out.epoch = static_cast<int>(epoch->integer);
  return out;
}

GsnetNet loadReferenceCheckpoint(const std::string& path, int* epoch) {
  const ReferenceCheckpoint ckpt = readReferenceCheckpoint(path);
  GsnetNet net(referenceConfig(ckpt.state, path));
  loadReferenceState(net, ckpt.state, path);
  net->eval();
  if (epoch) *epoch = ckpt.epoch;
  return net;
}

}  // namespace graspscope::gsnet
