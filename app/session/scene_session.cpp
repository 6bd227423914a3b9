// graspscope: app/session/scene_session.cpp
#include "app/session/scene_session.h"

#include <cmath>
#include <cstdio>
#include <filesystem>

#include "app/session/gsnet_plugin.h"
#include "engine/core/error.h"
#include "engine/core/log.h"
#include "engine/geometry/cloud_distance.h"
#include "engine/geometry/kd_tree.h"
#include "io/annotation/annotation_sidecar.h"
#include "io/dataset/eval_dataset.h"
#include "io/dataset/eval_results.h"

#include "io/formats/grasp_files.h"

#include "io/dataset/graspnet_layout.h"

namespace graspscope::app {
namespace fs = std::filesystem;

namespace {

std::string millimetres(double metres) {
  char text[32];
  if (metres < 1e-4)  // float rounding of a sampled point: micrometres say more than "0.0 mm"
    std::snprintf(text, sizeof text, "%.2f um", metres * 1e6);
  else
    std::snprintf(text, sizeof text, "%.1f mm", metres * 1000.0);
  return text;
}

std::string describeFrame(const InputFlags& in, bool dataset) {
  if (!dataset) return in.input;
  return in.input + " (scene " + std::to_string(in.scene) + ", " + in.camera + ", frame " +
         std::to_string(in.frame) + ")";
}

/// A bundle's points (and seeds) are samples of its frame's cloud; anything else would make
/// `error` subtract unrelated clouds, so it is refused with how far off it is.
void requireBundleOfFrame(const std::string& bundlePath, const io::PredictionBundle& bundle,
                          const KdTree3& frameTree, const std::vector<int>& nearestToPoints,
                          const std::string& frameName, const std::string& cloudNote) {
  std::vector<Eigen::Vector3f> queries = bundle.points;
  std::vector<int> nearest = nearestToPoints;
  const std::vector<int> nearestSeeds = frameTree.nearest(bundle.seeds);
  queries.insert(queries.end(), bundle.seeds.begin(), bundle.seeds.end());
  nearest.insert(nearest.end(), nearestSeeds.begin(), nearestSeeds.end());
  const CloudDistance d =
      summariseNearestDistances(queries, frameTree.points(), nearest, kSampledPointTolerance);
  if (d.count == 0) return;
  char share[32];
  std::snprintf(share, sizeof share, "%.1f %%", 100.0 * d.withinTolerance);
  const std::string how = std::string(share) + " of its " + std::to_string(d.count) +
                          " points lie within " + millimetres(kSampledPointTolerance) +
                          " of the frame's cloud (median distance " + millimetres(d.median) +
                          ", max " + millimetres(d.max) + ")";
  if (looksSampledFrom(d)) {
    Log::info(bundlePath + ": " + how);
    return;
  }
  throw Error(bundlePath, "its points are not those of " + frameName + ": only " + how +
                              "; a bundle of another frame, camera or cloud?" + cloudNote);
}

}  // namespace

SceneSession::SceneSession(SessionOptions options) : options_(std::move(options)) {
  load();
}

void SceneSession::load() {
  const std::string& path = options_.input.input;
  const bool preloaded = options_.preloadedInput != nullptr;
  dataset_ = !preloaded && io::GraspNetLayout::looksLikeDataset(path);
  const bool bundleInput = !preloaded && fs::path(path).extension() == ".npz";
  const std::string bundlePath = bundleInput                ? path
                                 : options_.preloadedBundle ? options_.preloadedBundle->source
                                                            : options_.bundle;
  if (options_.preloadedBundle && !bundleInput)
    bundle_ = *options_.preloadedBundle;
  else if (!bundlePath.empty())
    bundle_ = io::readPredictionBundle(bundlePath, options_.bundleBatch);
  if (bundleInput) {
    input_ = {};
    input_.source = path;
    input_.cloud.positions = bundle_->points;
    if (input_.cloud.empty()) throw Error(path, "the bundle has no point_clouds to show");
    addHeightField(input_.cloud);
  } else if (preloaded) {
    input_ = *options_.preloadedInput;
  } else {
    io::InputOptions o = options_.input.options();
    o.groundTruthGraspness = options_.groundTruthGraspness && dataset_;
    input_ = io::loadInput(path, o);
  }
  if (!options_.model.empty() && !bundleInput) {
    if (!bundlePath.empty())
      throw Error(options_.model, "--model and --bundle both give predictions; pass one");
    // The network sees what it saw in training: a dataset frame's GraspNet-masked cloud.
    bundle_ = predictBundle(resolveModelPath(options_.model), networkInput(input_, options_.input),
                            gsnet::InferenceOptions{});
  }
  if (bundle_ && !bundleInput) {
    // Show the network's input points, with the frame's colours and fields carried over from
    // the nearest frame point (the bundle samples them from the same masked cloud).
    const PointCloud frameCloud = input_.cloud;
    const KdTree3 tree(frameCloud.positions);
    const std::vector<int> nearest = tree.nearest(bundle_->points);
    if (options_.model.empty())
      requireBundleOfFrame(bundlePath, *bundle_, tree, nearest,
                           describeFrame(options_.input, dataset_),
                           options_.groundTruthGraspness && dataset_
                               ? " (with ground-truth graspness the frame's cloud is GraspNet's "
                                 "masked cloud, the one GSNet samples from)"
                               : "");
    PointCloud c;
    c.positions = bundle_->points;
    c.frame = frameCloud.frame;
    if (frameCloud.hasColors())
      for (int i : nearest)
        c.colors.push_back(frameCloud.colors[static_cast<std::size_t>(i)]);
    for (const auto& f : frameCloud.fields()) {
      ScalarField g{f.name, {}, f.categorical};
      for (int i : nearest)
        g.values.push_back(f.values[static_cast<std::size_t>(i)]);
      c.setField(std::move(g));
    }
    input_.cloud = std::move(c);
    input_.pixelIndex.clear();
  }
  if (bundle_) {
    if (bundle_->graspness.size() == input_.cloud.size())
      input_.cloud.setField({"graspness_pred", bundle_->graspness, false});
    if (bundle_->objectness.size() == input_.cloud.size())
      input_.cloud.setField({"objectness", bundle_->objectness, false});
  }
  loadGrasps();
  if (input_.cloud.field("graspness") && input_.cloud.field("graspness_pred")) ensureField("error");
  // Painted labels show as a field, so `render --color annotation` draws what the window did.
  loadAnnotationSidecar();
  ++generation_;
}

std::string SceneSession::frameFile(const std::string& option, const char* what) {
  const auto& in = options_.input;
  if (fs::is_directory(option)) {
    if (!dataset_)
      throw Error(option, std::string("is a folder: ") + what +
                              " folders (scene_XXXX/<camera>/NNNN.npy) need a dataset root input");
    const std::string file = io::dumpPath(option, in.scene, in.camera, in.frame);
    if (fs::exists(file)) return file;
    graspsNotice_ = std::string("no ") + what + " for this frame: " + file + " does not exist";
    return "";
  }
  // A single file belongs to the frame it was opened with; another frame never shows it.
  if (!dataset_ || sameFrame(graspsFrame_)) return option;
  graspsNotice_ = std::string(what) + " of " + option + " belong to frame " +
                  std::to_string(graspsFrame_.frame) + " (" + graspsFrame_.camera +
                  "): not shown on frame " + std::to_string(in.frame) + " (" + in.camera +
                  "); pass a dump folder to follow the frame";
  return "";
}

bool SceneSession::sameFrame(const FrameRef& f) const {
  const auto& in = options_.input;
  return f == FrameRef{in.scene, in.frame, in.camera};
}

void SceneSession::loadGrasps() {
  loadRunGrasps();
  loadComparedRun();
}

void SceneSession::loadRunGrasps() {
  grasps_.clear();
  verdicts_.clear();
  graspsNotice_.clear();
  const auto& in = options_.input;
  if (framesLoaded_ == 0) graspsFrame_ = FrameRef{in.scene, in.frame, in.camera};
  std::string graspFile;
  if (options_.preloadedGrasps) {
    grasps_ = *options_.preloadedGrasps;
    graspFile = "the grasps given";
  } else if (!options_.grasps.empty()) {
    graspFile = frameFile(options_.grasps, "grasps");
    if (graspFile.empty()) return;
    grasps_ =
        fs::is_directory(options_.grasps) ? io::readDump(graspFile) : io::readGraspGroup(graspFile);
  } else if (bundle_ && !bundle_->grasps.empty()) {
    grasps_ = bundle_->grasps;
  }
  if (!graspFile.empty() && !grasps_.empty()) checkGraspsFitTheCloud(graspFile);
  if (options_.verdicts.empty()) return;
  if (grasps_.empty()) {
    if (options_.preloadedGrasps || options_.grasps.empty() || !fs::is_directory(options_.grasps))
      throw Error(options_.verdicts,
                  "verdicts need the grasps they judge (--grasps DUMP.npy, the file that was "
                  "evaluated)");
    return;  // an empty dump file: nothing to judge
  }
  const std::string verdictFile = frameFile(options_.verdicts, "verdicts");
  if (verdictFile.empty()) {  // grasps coloured by verdicts they lack would mislead: show none
    grasps_.clear();
    return;
  }
  verdicts_ = io::readVerdicts(verdictFile);
  if (verdicts_.size() != grasps_.size())
    throw Error(verdictFile, "holds " + std::to_string(verdicts_.size()) + " verdicts but " +
                                 graspFile + " has " + std::to_string(grasps_.size()) +
                                 " grasps (verdicts of another frame or dump?)");
}

void SceneSession::checkGraspsFitTheCloud(const std::string& graspFile) const {
  std::size_t badWidth = 0, badScore = 0;
  for (const Grasp& g : grasps_) {
    badWidth += !(g.width > 0 && g.width <= kMaxPlausibleGraspWidth) ? 1 : 0;
    badScore += !std::isfinite(g.score) ? 1 : 0;
  }
  if (badWidth)
    Log::warn(graspFile + ": " + std::to_string(badWidth) + " of " +
              std::to_string(grasps_.size()) +
              " grasps have a width outside (0, 0.2] m; they are drawn at that width");
  if (badScore)
    Log::warn(graspFile + ": " + std::to_string(badScore) + " of " +
              std::to_string(grasps_.size()) + " grasps have a score that is not a number");
  if (input_.cloud.empty()) return;
  std::vector<Eigen::Vector3f> centres;
  centres.reserve(grasps_.size());
  for (const Grasp& g : grasps_)
    centres.push_back(g.translation.cast<float>());
  CloudDistance d =
      summariseDistances(distancesWithin(centres, input_.cloud.positions, kGraspCentreTolerance),
                         kGraspCentreTolerance);
  if (d.withinTolerance < kGraspCentreWarnFraction) {
    // The median may lie beyond the radius: measure every centre to say how far off they are.
    const KdTree3 tree(input_.cloud.positions);
    d = summariseNearestDistances(centres, tree.points(), tree.nearest(centres),
                                  kGraspCentreTolerance);
  }
  char share[32];
  std::snprintf(share, sizeof share, "%.1f %%", 100.0 * d.withinTolerance);
  Log::debug(graspFile + ": " + share + " of the grasp centres within " +
             millimetres(kGraspCentreTolerance) + " of the cloud, median " + millimetres(d.median));
  if (looksPlacedOn(d)) {
    if (d.withinTolerance < kGraspCentreWarnFraction)
      Log::warn(graspFile + ": only " + share + " of its grasp centres lie within " +
                millimetres(kGraspCentreTolerance) + " of the cloud (median distance " +
                millimetres(d.median) + "); are these grasps of this scene and camera?");
    return;
  }
  const std::string how = "only " + std::string(share) + " of its " + std::to_string(d.count) +
                          " grasp centres lie within " + millimetres(kGraspCentreTolerance) +
                          " of the cloud (median distance " + millimetres(d.median) + ")";
  const std::string shown = describeFrame(options_.input, dataset_);
  // A dump folder (or a report's per-frame files with their verdicts) names the frame each file
  // belongs to, and a random baseline's grasps float by design: only a lone file is refused.
  // A file at scene_XXXX/<camera>/NNNN.npy of the frame shown is that frame's dump file.
  const auto& in = options_.input;
  const fs::path rel = io::dumpPath("", in.scene, in.camera, in.frame), file = graspFile;
  const bool dumpFileOfThisFrame =
      dataset_ && file.filename() == rel.filename() &&
      file.parent_path().filename() == rel.parent_path().filename() &&
      file.parent_path().parent_path().filename() == rel.parent_path().parent_path().filename();
  const bool namedForTheFrame =
      fs::is_directory(options_.grasps) || !options_.verdicts.empty() || dumpFileOfThisFrame;
  if (!options_.allowFarGrasps && !namedForTheFrame)
    throw Error(graspFile, "its grasps do not sit on " + shown + ": " + how +
                               "; grasps of another scene or frame? (--allow-far-grasps draws "
                               "them anyway)");
  Log::warn("WARNING: " + graspFile + " does not sit on " + shown + ": " + how + "; drawn anyway" +
            (namedForTheFrame ? " (the dump names it for this frame)" : " (--allow-far-grasps)"));
}

std::string SceneSession::annotationPath() const {
  const auto& in = options_.input;
  if (!options_.annotations.empty() && framesLoaded_ == 0) return options_.annotations;
  if (options_.preloadedInput) return "";  // arrays have no file to keep labels beside
  if (!options_.bundle.empty()) return io::sidecarPathFor(options_.bundle);
  if (dataset_) return io::datasetSidecarPath(in.input, in.scene, in.camera, in.frame);
  if (in.input.rfind("builtin:", 0) == 0) return "";
  return io::sidecarPathFor(in.input);
}

OrientedBox SceneSession::sceneBox() const {
  const PointCloud& cloud = input_.cloud;
  if (const ScalarField* label = cloud.field("label")) {
    std::vector<bool> keep(cloud.size());
    std::size_t n = 0;
    for (std::size_t i = 0; i < cloud.size(); ++i)
      n += (keep[i] = label->values[i] > 0) ? 1 : 0;
    if (n > 100) {
      OrientedBox box = cloud.select(keep).frameAlignedBounds(0.002f, 0.998f);
      box.halfExtent += Eigen::Vector3f::Constant(0.05f);
      return box;
    }
  }
  return cloud.frameAlignedBounds();
}

void SceneSession::loadFrame(int frame, const std::string& camera) {
  if (!dataset_) throw Error(options_.input.input, "is not a dataset: there are no other frames");
  const SessionOptions before = options_;
  options_.input.frame = frame;
  options_.input.camera = camera;
  ++framesLoaded_;
  try {
    load();
  } catch (...) {
    options_ = before;
    --framesLoaded_;
    load();  // the frame shown before, as it was
    throw;
  }
}

int SceneSession::frameCount() const {
  return dataset_ ? io::GraspNetLayout(options_.input.input)
                        .frameCount(options_.input.scene, options_.input.camera)
                  : 1;
}

bool SceneSession::ensureField(const std::string& name) {
  if (input_.cloud.field(name)) return true;
  if (name == "graspness") {
    if (!dataset_) return false;
    options_.groundTruthGraspness = true;
    load();
    return input_.cloud.field("graspness") != nullptr;
  }
  if (name == "error") {
    const ScalarField *gt = input_.cloud.field("graspness"),
                      *pred = input_.cloud.field("graspness_pred");
    if (!gt || !pred) return false;
    ScalarField e{"error", std::vector<float>(gt->values.size()), false};
    for (std::size_t i = 0; i < e.values.size(); ++i)
      e.values[i] = pred->values[i] - gt->values[i];
    input_.cloud.setField(std::move(e));
    return true;
  }
  return false;
}

std::vector<std::uint8_t> SceneSession::foregroundMask() const {
  std::vector<std::uint8_t> m(input_.cloud.size(), 1);
  if (const ScalarField* label = input_.cloud.field("label")) {
    for (std::size_t i = 0; i < m.size(); ++i)
      m[i] = label->values[i] > 0 ? 1 : 0;
  } else if (const ScalarField* obj = input_.cloud.field("objectness")) {
    for (std::size_t i = 0; i < m.size(); ++i)
      m[i] = obj->values[i] >= 0.5f ? 1 : 0;
  }
  return m;
}

}  // namespace graspscope::app
