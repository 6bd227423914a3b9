// graspscope: io/dataset/gsnet_training_data.cpp
#include "io/dataset/gsnet_training_data.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <map>

#include "engine/core/error.h"
#include "engine/core/random.h"
#include "engine/graspness/workspace_mask.h"
#include "engine/gsnet/input_pipeline.h"
#include "io/dataset/dataset_frames.h"
#include "io/formats/grasp_label_files.h"
#include "io/formats/npy_stream.h"

namespace graspscope::io {
namespace {

constexpr std::size_t kG = kLabelGraspsPerPoint;

// One object's labels in one scene: the scores carry that scene's collisions, so they cannot be
// shared between scenes even though the label file is per object.
struct ObjectLabels {
  std::vector<Eigen::Vector3f> points;
  std::vector<float> scores, widths;  // Np × 14400
};

// Reads grasp_label/NNN_labels.npz and the scene's arr_<listIndex> in one streamed pass.
std::unique_ptr<ObjectLabels> readObjectLabels(const GraspNetLayout& layout, int scene,
                                               std::size_t listIndex, int modelId) {
  GraspLabelReader reader(layout.graspLabelPath(modelId));
  const std::string collisionPath = layout.collisionLabelPath(scene);
  if (!std::filesystem::exists(collisionPath))
    throw Error(collisionPath, "is missing; GSNet's training scores need the scene collisions");
  const std::string member = "arr_" + std::to_string(listIndex);
  NpzMemberStream collision(collisionPath, member);
  const std::size_t np = reader.points().size();
  const std::vector<std::size_t> grid = {np, 300, 12, 4};
  const bool bytes = collision.dtype() == DType::Bool || collision.dtype() == DType::UInt8;
  if (collision.shape() != grid || !bytes)
    throw Error(collisionPath + "[" + member + "]",
                "is not (" + std::to_string(np) + ", 300, 12, 4) bool, as the " +
                    std::to_string(np) + " label points of model " + std::to_string(modelId) +
                    " need");
  auto out = std::make_unique<ObjectLabels>();
  out->points = reader.points();
  out->scores.reserve(np * kG);
  out->widths.reserve(np * kG);
  std::vector<float> offsets, scores;
  std::vector<std::uint8_t> self, scene_;
  // The file's own self-collision flags are ignored, as GraspNet's loaders do (§1.5).
  while (reader.next(64, offsets, scores, self)) {
    const std::size_t n = scores.size();
    collision.readRows(n / kG, scene_);
    for (std::size_t g = 0; g < n; ++g) {
      out->scores.push_back(scene_[g] ? 0.0f : scores[g]);
      out->widths.push_back(offsets[3 * g + 2]);  // offsets = (angle, depth, width)
    }
  }
  return out;
}

// A stream of draws for one (index, seed): the index is hashed in so that neighbouring indices
// do not share shifted SplitMix64 sequences.
SplitMix64 sampleRng(std::size_t index, std::uint64_t seed) {
  SplitMix64 h(seed);
  SplitMix64 k(h.next() ^ (static_cast<std::uint64_t>(index) * 0xD1B54A32D192ED03ull));
  return SplitMix64(k.next());
}

std::uint32_t draw32(SplitMix64& rng) {
  return static_cast<std::uint32_t>(rng.next() >> 32);
}

}  // namespace

/// What sampling needs of a frame, independent of the draw: the masked cloud, each point's
/// pixel, graspness and label value, and the meta file's objects.
struct GsnetTrainingData::FrameData {
  std::vector<Eigen::Vector3f> points;
  std::vector<std::int32_t> pixels;
  std::vector<float> graspness;
  std::vector<std::int32_t> labels;
  std::vector<int> clsIndexes;
  std::vector<Eigen::Matrix<double, 3, 4>> poses;
  std::size_t bytes() const {
    return points.size() * sizeof(Eigen::Vector3f) +
           points.size() * (sizeof(std::int32_t) * 2 + sizeof(float)) +
           poses.size() * sizeof(poses[0]);
  }
};

struct GsnetTrainingData::SceneCache {
  int id = 0;
  std::vector<int> modelIds;                          // object_id_list.txt order
  std::vector<std::unique_ptr<ObjectLabels>> labels;  // loaded on first use, per list index
  std::unique_ptr<SceneGraspness> graspness;          // only when a graspness file is missing
  std::map<int, std::unique_ptr<FrameData>> frames;   // prepared on first use
};

GsnetTrainingData::GsnetTrainingData(const std::string& datasetRoot, const std::string& camera,
                                     std::vector<int> scenes, GsnetTrainingOptions options)
    : layout_(datasetRoot), camera_(camera), options_(std::move(options)) {
  for (int s : scenes) {
    const int frames = layout_.frameCount(s, camera_);
    if (frames <= 0) throw Error(layout_.cameraDir(s, camera_) + "/depth", "has no frames");
    for (int f = 0; f < frames; ++f)
      samples_.emplace_back(s, f);
  }
}

GsnetTrainingData::~GsnetTrainingData() = default;

std::pair<int, int> GsnetTrainingData::sceneFrame(std::size_t index) const {
  if (index >= samples_.size())
    throw Error("sample " + std::to_string(index) + " is out of range (the set has " +
                std::to_string(samples_.size()) + ")");
  return samples_[index];
}

GsnetTrainingData::SceneCache& GsnetTrainingData::scene(int id) {
  for (auto it = cache_.begin(); it != cache_.end(); ++it)
    if ((*it)->id == id) {
      cache_.splice(cache_.begin(), cache_, it);
      return *cache_.front();
    }
  auto entry = std::make_unique<SceneCache>();
  entry->id = id;
  entry->modelIds = readObjectIdList(layout_.objectIdListPath(id));
  if (entry->modelIds.empty()) throw Error(layout_.objectIdListPath(id), "lists no objects");
  entry->labels.resize(entry->modelIds.size());
  cache_.push_front(std::move(entry));
  return *cache_.front();
}

void GsnetTrainingData::evictBeyondBudget() {
  while (cache_.size() > 1 && cacheBytes() > options_.cacheBytes)
    cache_.pop_back();
}

std::size_t GsnetTrainingData::cacheBytes() const {
  std::size_t bytes = 0;
  for (const auto& s : cache_) {
    for (const auto& l : s->labels)
      if (l)
        bytes += l->points.size() * sizeof(Eigen::Vector3f) +
                 (l->scores.size() + l->widths.size()) * sizeof(float);
    if (s->graspness)
      for (const auto& o : s->graspness->objects())
        bytes += o.points.size() * (sizeof(Eigen::Vector3f) + sizeof(double));
    for (const auto& [f, d] : s->frames)
      bytes += d->bytes();
  }
  return bytes;
}

const GsnetTrainingData::FrameData& GsnetTrainingData::frameData(SceneCache& sc, int f) {
  if (const auto it = sc.frames.find(f); it != sc.frames.end()) return *it->second;
  const int s = sc.id;
  // The masked cloud and its graspness rows (the file, else computed as §5 does). The label
  // image is optional for frame loading but not here: the mask and every label need it.
  const std::string labelPath = layout_.labelPath(s, camera_, f);
  if (!std::filesystem::exists(labelPath)) throw Error(labelPath, "no such file");
  const std::string graspnessPath = layout_.graspnessPath(s, camera_, f);
  FrameGraspness g;
  bool haveValues = false;
  if (std::filesystem::exists(graspnessPath)) {
    g.frame = loadDatasetFrame(layout_, s, camera_, f);
    g.frame.mask = graspnetFrameMask(g.frame, cameraToTable(layout_, s, camera_, f), 0.02);
    BackProjection bp = backProject(g.frame);
    g.values = readGraspnessFile(graspnessPath);
    haveValues = g.values.size() == bp.cloud.size();
    if (!haveValues && !options_.computeMissingGraspness)
      throw Error(graspnessPath, "has " + std::to_string(g.values.size()) +
                                     " rows but the masked cloud " +
                                     std::to_string(bp.cloud.size()) + " points");
    g.pixels = std::move(bp.pixelIndex);
    g.points = std::move(bp.cloud.positions);
  } else if (!options_.computeMissingGraspness) {
    throw Error(graspnessPath, "is missing (generate it, or allow computing it on the fly)");
  }
  if (!haveValues) {
    // One SceneGraspness per scene visit: loadFrameGraspness would rebuild it every frame.
    if (!sc.graspness)
      sc.graspness = std::make_unique<SceneGraspness>(layout_, s, options_.graspness);
    g = computeFrameGraspness(layout_, *sc.graspness, camera_, f);
  }
  const std::string metaPath = layout_.metaPath(s, camera_, f);
  if (g.frame.clsIndexes.empty()) throw Error(metaPath, "lists no objects");
  if (g.frame.poses.size() != g.frame.clsIndexes.size())
    throw Error(metaPath, "has " + std::to_string(g.frame.poses.size()) + " poses for " +
                              std::to_string(g.frame.clsIndexes.size()) + " cls_indexes");
  auto d = std::make_unique<FrameData>();
  d->points = std::move(g.points);
  d->pixels = std::move(g.pixels);
  d->graspness.reserve(g.values.size());
  for (double v : g.values)
    d->graspness.push_back(static_cast<float>(v));
  d->labels.reserve(d->pixels.size());
  for (std::int32_t p : d->pixels)
    d->labels.push_back(g.frame.label[static_cast<std::size_t>(p)]);
  d->clsIndexes = g.frame.clsIndexes;
  for (const auto& pose : g.frame.poses)
    d->poses.push_back(pose);
  return *sc.frames.emplace(f, std::move(d)).first->second;
}

GsnetSample GsnetTrainingData::sample(std::size_t index, std::uint64_t seed, bool augment) {
  const auto [s, f] = sceneFrame(index);
  SceneCache& sc = scene(s);
  const FrameData& d = frameData(sc, f);
  const std::string metaPath = layout_.metaPath(s, camera_, f);

  // Every draw happens whether or not `augment` is set, so both variants share them.
  SplitMix64 rng = sampleRng(index, seed);
  const std::uint32_t pointSeed = draw32(rng);
  const bool mirror = rng.uniform() > 0.5;
  const double angle = rng.uniform() * M_PI / 3 - M_PI / 6;

  // Steps 2 and 5: sampled points with their graspness and objectness.
  GsnetSample out;
  out.scene = s;
  out.frame = f;
  out.cloudRows = gsnet::samplePointIndices(d.points.size(), options_.numPoints, pointSeed);
  std::map<int, int> labelCounts;
  for (int row : out.cloudRows) {
    const auto r = static_cast<std::size_t>(row);
    const int label = d.labels[r];
    out.points.push_back(d.points[r]);
    out.pixels.push_back(d.pixels[r]);
    out.graspness.push_back(d.graspness[r]);
    out.objectness.push_back(label > 0 ? 1 : 0);
    ++labelCounts[label];
  }

  // Step 5: objects with enough sampled points, in cls_indexes order (label value = id + 1).
  for (std::size_t k = 0; k < d.clsIndexes.size(); ++k) {
    const int cls = d.clsIndexes[k];
    const std::uint32_t subsetSeed = draw32(rng);
    if (labelCounts[cls] < options_.minObjectPoints) continue;
    const auto it = std::find(sc.modelIds.begin(), sc.modelIds.end(), cls - 1);
    if (it == sc.modelIds.end())
      throw Error(metaPath, "lists model " + std::to_string(cls - 1) + ", which " +
                                layout_.objectIdListPath(s) + " does not");
    const auto li = static_cast<std::size_t>(it - sc.modelIds.begin());
    if (!sc.labels[li]) sc.labels[li] = readObjectLabels(layout_, s, li, cls - 1);
    const ObjectLabels& l = *sc.labels[li];
    const std::size_t np = l.points.size();
    const std::size_t want = std::max(np / 4, static_cast<std::size_t>(options_.minLabelPoints));
    GsnetObjectSample o;
    o.modelId = cls - 1;
    o.pose = d.poses[k].cast<float>();
    o.labelRows = gsnet::samplePointIndices(np, std::min(want, np), subsetSeed);
    o.scores.resize(o.labelRows.size() * kG);
    o.widths.resize(o.labelRows.size() * kG);
    for (std::size_t i = 0; i < o.labelRows.size(); ++i) {
      const auto r = static_cast<std::size_t>(o.labelRows[i]);
      o.points.push_back(l.points[r]);
      std::memcpy(&o.scores[i * kG], &l.scores[r * kG], kG * sizeof(float));
      std::memcpy(&o.widths[i * kG], &l.widths[r * kG], kG * sizeof(float));
    }
    out.objects.push_back(std::move(o));
  }
  evictBeyondBudget();

  // Step 6: mirror x with p = 0.5, then rotate about the camera x axis. Poses are
  // left-multiplied like the points, so a mirrored pose has det R = −1 (as the reference).
  if (augment) {
    out.mirrored = mirror;
    out.rotationAngle = angle;
    const float c = static_cast<float>(std::cos(angle)), sn = static_cast<float>(std::sin(angle));
    Eigen::Matrix3f rot;
    rot << 1, 0, 0, 0, c, -sn, 0, sn, c;
    const Eigen::Matrix3f flip = Eigen::Vector3f(mirror ? -1.0f : 1.0f, 1, 1).asDiagonal();
    out.augmentation = rot * flip;
    for (auto& p : out.points)
      p = out.augmentation * p;
    for (auto& o : out.objects)
      o.pose = out.augmentation * o.pose;
  }
  return out;
}

std::vector<gsnet::ObjectGraspLabels> GsnetSample::objectLabels() const {
  std::vector<gsnet::ObjectGraspLabels> v;
  for (const auto& o : objects)
    v.push_back({o.pose, o.points, o.scores, o.widths});
  return v;
}

}  // namespace graspscope::io
