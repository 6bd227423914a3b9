// graspscope: engine/gsnet/net/gsnet_model.cpp — the whole GSNet network and its weight files.
#include "engine/gsnet/net/gsnet_model.h"

#include <torch/torch.h>

#include <map>
#include <sstream>
#include <vector>

#include "engine/gsnet/net/gsnet_checkpoint.h"
#include "engine/gsnet/net/torch_pickle.h"

namespace graspscope::gsnet {
namespace {

constexpr std::int64_t kFormatMagic = 0x4753'4e45'5431;  // "GSNET1"
constexpr std::int64_t kFormatVersion = 1;

// The config as int64 values (radius in micrometres): stable, readable with any torch tool.
std::vector<std::int64_t> encodeConfig(const GsnetConfig& c) {
  std::vector<std::int64_t> v{c.backbone.inChannels, c.backbone.initDim};
  for (int p : c.backbone.planes)
    v.push_back(p);
  v.insert(v.end(), {c.backbone.outChannels, c.numView, c.cropDim, c.numAngle, c.numDepth,
                     static_cast<std::int64_t>(std::llround(c.cylinderRadius * 1e6))});
  return v;
}

GsnetConfig decodeConfig(const std::vector<std::int64_t>& v, const std::string& path) {
  if (v.size() != 16)
    throw GsnetFileError("gsnet: " + path + ": config header has " + std::to_string(v.size()) +
                         " values, expected 16");
  GsnetConfig c;
  c.backbone.inChannels = static_cast<int>(v[0]);
  c.backbone.initDim = static_cast<int>(v[1]);
  for (int i = 0; i < 8; ++i)
    c.backbone.planes[i] = static_cast<int>(v[2 + i]);
  c.backbone.outChannels = static_cast<int>(v[10]);
  c.numView = static_cast<int>(v[11]);
  c.cropDim = static_cast<int>(v[12]);
  c.numAngle = static_cast<int>(v[13]);
  c.numDepth = static_cast<int>(v[14]);
  c.cylinderRadius = static_cast<double>(v[15]) / 1e6;  // exact for whole micrometres
  return c;
}

// Which reader a weight file needs; a file that cannot be opened or is a damaged zip is an
// error here already.
WeightFileKind kindOf(const std::string& path) {
  try {
    return weightFileKind(path);
  } catch (const TorchSaveError& e) {
    throw GsnetFileError(std::string("gsnet: ") + e.what());
  }
}

// graspscope's archive of a file already classified as `kind` (no second look at the zip).
TorchSaveArchive openArchive(const std::string& path, WeightFileKind kind) {
  switch (kind) {
    case WeightFileKind::Graspscope:
      break;
    case WeightFileKind::TorchSave:
      throw GsnetFileError("gsnet: " + path +
                           ": a torch.save checkpoint, not a graspscope weight file");
    case WeightFileKind::LegacyTorchSave:
      throw GsnetFileError("gsnet: " + path +
                           ": torch.save's legacy format (before torch 1.6) is not supported; "
                           "re-save it with torch >= 1.6");
    case WeightFileKind::Unknown:
      throw GsnetFileError("gsnet: " + path +
                           ": not a GSNet weight file (neither graspscope's format nor a "
                           "torch.save checkpoint)");
  }
  try {
    return readClassifiedGraspscopeArchive(path);
  } catch (const TorchSaveError& e) {
    throw GsnetFileError(std::string("gsnet: ") + e.what());
  }
}

TorchSaveArchive openArchive(const std::string& path) {
  return openArchive(path, kindOf(path));
}

int epochsOf(const TorchSaveArchive& archive, const std::string& path) {
  const auto value = archive.root->find("gsnet_epoch");
  if (!value) return 0;
  const torch::Tensor epoch =
      value->kind == PyValue::Kind::Tensor ? archive.tensor(*value) : torch::Tensor();
  // item() of anything but one integer is a c10::Error, which the CLI would call internal.
  if (!epoch.defined() || epoch.numel() != 1 ||
      !c10::isIntegralType(epoch.scalar_type(), /*includeBool=*/false))
    throw GsnetFileError("gsnet: " + path + ": bad epoch record (" +
                         (epoch.defined() ? std::to_string(epoch.numel()) + " values of " +
                                                std::string(c10::toString(epoch.scalar_type()))
                                          : "a " + value->typeName()) +
                         ")");
  return static_cast<int>(epoch.item<std::int64_t>());
}

torch::Tensor readTensor(const TorchSaveArchive& archive, const std::string& key,
                         const std::string& path) {
  const auto value = archive.root->find(key);
  if (!value || value->kind != PyValue::Kind::Tensor)
    throw GsnetFileError("gsnet: " + path + ": no '" + key +
                         "' record, not a graspscope GSNet weight file");
  return archive.tensor(*value);
}

GsnetConfig readConfig(const TorchSaveArchive& archive, const std::string& path) {
  const torch::Tensor magic = readTensor(archive, "gsnet_format", path);
  if (magic.numel() != 2 || magic.scalar_type() != torch::kLong ||
      magic[0].item<std::int64_t>() != kFormatMagic)
    throw GsnetFileError("gsnet: " + path + ": bad format record, not a GSNet weight file");
  if (magic[1].item<std::int64_t>() != kFormatVersion)
    throw GsnetFileError("gsnet: " + path + ": format version " +
                         std::to_string(magic[1].item<std::int64_t>()) + ", expected " +
                         std::to_string(kFormatVersion));
  const torch::Tensor raw = readTensor(archive, "gsnet_config", path);
  if (!c10::isIntegralType(raw.scalar_type(), /*includeBool=*/false))
    throw GsnetFileError("gsnet: " + path + ": the config record is not integers");
  const torch::Tensor cfg = raw.to(torch::kLong).contiguous();
  const std::int64_t* p = cfg.data_ptr<std::int64_t>();
  return decodeConfig(std::vector<std::int64_t>(p, p + cfg.numel()), path);
}

// The tensors of a module object and its submodules by dotted name, as Module::named_parameters
// and named_buffers name them (torch::nn::Module::save nests a submodule as an attribute).
void flattenModule(const PyValue& module, const std::string& prefix,
                   std::map<std::string, const PyValue*>& out, int depth) {
  if (depth > 64) return;  // a real network nests a few levels; the unpickler refuses cycles
  for (const auto& [key, value] : module.entries) {
    if (key->kind != PyValue::Kind::String) continue;
    if (value->kind == PyValue::Kind::Tensor)
      out.emplace(prefix + key->text, value.get());
    else if (value->kind == PyValue::Kind::Object)
      flattenModule(*value, prefix + key->text + ".", out, depth + 1);
  }
}

// Copies every parameter and buffer of `net` from the file's "model" module; a missing,
// unexpected or differently shaped tensor is an error naming its key.
void loadModuleState(GsnetNet& net, const TorchSaveArchive& archive, const std::string& path) {
  const auto model = archive.root->find("model");
  if (!model || model->kind != PyValue::Kind::Object)
    throw GsnetFileError("gsnet: " + path + ": no 'model' record, not a GSNet weight file");
  std::map<std::string, const PyValue*> file;
  flattenModule(*model, "", file, 0);
  std::vector<std::pair<std::string, torch::Tensor>> wanted;
  for (const auto& p : net->named_parameters(/*recurse=*/true))
    wanted.emplace_back(p.key(), p.value());
  for (const auto& b : net->named_buffers(/*recurse=*/true))
    wanted.emplace_back(b.key(), b.value());
  torch::NoGradGuard noGrad;
  for (auto& [name, target] : wanted) {
    const auto it = file.find(name);
    if (it == file.end())
      throw GsnetFileError("gsnet: " + path + ": the weights have no '" + name + "'");
    const torch::Tensor source = archive.tensor(*it->second);
    if (source.sizes() != target.sizes() || source.scalar_type() != target.scalar_type())
      throw GsnetFileError("gsnet: " + path + ": '" + name + "' is " +
                           std::string(c10::toString(source.scalar_type())) + " " +
                           c10::str(source.sizes()) + ", the network needs " +
                           std::string(c10::toString(target.scalar_type())) + " " +
                           c10::str(target.sizes()));
    target.copy_(source);
    file.erase(it);
  }
  if (!file.empty())
    throw GsnetFileError("gsnet: " + path + ": unexpected weight '" + file.begin()->first +
                         "' (the file has " + std::to_string(file.size()) +
                         " tensors the network does not have)");
}

}  // namespace

std::string GsnetConfig::describeMismatch(const GsnetConfig& other) const {
  static const char* kNames[16] = {"inChannels", "initDim",   "planes[0]",   "planes[1]",
                                   "planes[2]",  "planes[3]", "planes[4]",   "planes[5]",
                                   "planes[6]",  "planes[7]", "outChannels", "numView",
                                   "cropDim",    "numAngle",  "numDepth",    "cylinderRadius(um)"};
  const auto a = encodeConfig(*this), b = encodeConfig(other);
  std::ostringstream s;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (a[i] == b[i]) continue;
    if (s.tellp() > 0) s << "; ";
    s << kNames[i] << ' ' << a[i] << " vs " << b[i];
  }
  return s.str();
}

GsnetNetImpl::GsnetNetImpl(const GsnetConfig& config) : config_(config) {
  const int seed = config_.seedDim();
  backbone = register_module("backbone", MinkUNet14D(config_.backbone));
  graspable = register_module("graspable", GraspableNet(seed));
  rotation = register_module("rotation", ApproachNet(seed, config_.numView));
  crop = register_module("crop", CloudCrop(seed, config_.cropDim, config_.cylinderRadius));
  swad = register_module("swad", SWADNet(config_.cropDim, config_.numAngle, config_.numDepth));
}

PointFeatures GsnetNetImpl::encode(const SparseTensor& input,
                                   const torch::Tensor& quantize2original, std::int64_t batch,
                                   std::int64_t numPoints, bool pointFeatures) {
  if (quantize2original.numel() != batch * numPoints)
    throw std::invalid_argument("gsnet: quantize2original must hold B·N entries");
  const SparseTensor voxels = backbone->forward(input);
  const torch::Tensor q2o = quantize2original.to(torch::kLong);
  PointFeatures out;
  out.voxelFeatures = voxels.feats;
  // Points of one voxel share its feature; (B·N, C) → (B, C, N) as GSNet's view + transpose.
  if (pointFeatures)
    out.features = voxels.feats.index_select(0, q2o).view({batch, numPoints, -1}).transpose(1, 2);
  const torch::Tensor head =  // (B, N, 3)
      graspable->forwardRows(voxels.feats).index_select(0, q2o).view({batch, numPoints, 3});
  out.objectness = head.narrow(2, 0, 2).permute({0, 2, 1});
  out.graspness = head.select(2, 2);
  return out;
}

ApproachOutput GsnetNetImpl::approach(const torch::Tensor& seedFeatures) {
  return rotation->forward(seedFeatures);
}

SwadOutput GsnetNetImpl::grasp(const torch::Tensor& seedXyz, const torch::Tensor& seedFeatures,
                               const torch::Tensor& groupIndices, const torch::Tensor& rotations) {
  return swad->forward(crop->forward(seedXyz, seedFeatures, groupIndices, rotations));
}

void saveGsnet(GsnetNet& net, const std::string& path) {
  torch::serialize::OutputArchive archive;
  archive.write("gsnet_format", torch::tensor({kFormatMagic, kFormatVersion}, torch::kLong));
  const auto cfg = encodeConfig(net->config());
  archive.write("gsnet_config", torch::tensor(cfg, torch::kLong));
  torch::serialize::OutputArchive weights;
  net->save(weights);
  archive.write("model", weights);
  try {
    archive.save_to(path);
  } catch (const std::exception& e) {
    throw GsnetFileError("gsnet: " + path + ": cannot write (" +
                         std::string(e.what()).substr(0, 200) + ")");
  }
}

GsnetConfig readGsnetConfig(const std::string& path) {
  if (kindOf(path) == WeightFileKind::TorchSave)
    return referenceConfig(readReferenceCheckpoint(path, /*shapesOnly=*/true).state, path);
  return readConfig(openArchive(path), path);
}

void loadGsnetWeights(GsnetNet& net, const std::string& path) {
  if (kindOf(path) == WeightFileKind::TorchSave) {
    const ReferenceCheckpoint ckpt = readReferenceCheckpoint(path);
    const std::string mismatch = referenceConfig(ckpt.state, path).describeMismatch(net->config());
    if (!mismatch.empty())
      throw GsnetFileError("gsnet: " + path + ": widths differ (file vs model): " + mismatch);
    loadReferenceState(net, ckpt.state, path);
    return;
  }
  const TorchSaveArchive archive = openArchive(path);
  const GsnetConfig fileConfig = readConfig(archive, path);
  const std::string mismatch = fileConfig.describeMismatch(net->config());
  if (!mismatch.empty())
    throw GsnetFileError("gsnet: " + path + ": widths differ (file vs model): " + mismatch);
  loadModuleState(net, archive, path);
}

int readGsnetEpochs(const std::string& path) {
  return epochsOf(openArchive(path), path);
}

GsnetNet loadGsnet(const std::string& path, int* epochs) {
  const WeightFileKind kind = kindOf(path);
  if (kind == WeightFileKind::TorchSave) return loadReferenceCheckpoint(path, epochs);
  // One read of the archive gives the widths, the weights and the epochs.
  const TorchSaveArchive archive = openArchive(path, kind);
  GsnetNet net(readConfig(archive, path));
  loadModuleState(net, archive, path);
  if (epochs) *epochs = epochsOf(archive, path);
  return net;
}

}  // namespace graspscope::gsnet
