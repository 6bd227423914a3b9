// graspscope: io/dataset/object_labels.cpp
#include "io/dataset/object_labels.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>

#include "engine/core/error.h"
#include "engine/core/log.h"
#include "engine/core/parallel.h"
#include "engine/core/progress.h"
#include "engine/geometry/mesh_sampling.h"
#include "io/formats/atomic_file.h"
#include "io/formats/folder_lock.h"
#include "io/formats/grasp_label_files.h"
#include "io/formats/mesh_files.h"
#include "io/formats/sdf_file.h"

namespace graspscope::io {
namespace fs = std::filesystem;

namespace {

constexpr std::size_t kBlockPoints = 64;

std::vector<Eigen::Vector3f> pointsOf(const std::vector<SurfaceSample>& s) {
  std::vector<Eigen::Vector3f> p;
  p.reserve(s.size());
  for (const auto& x : s)
    p.push_back(x.point);
  return p;
}

// Whether `path` holds a complete SDF of the grid that `options` lay over `mesh`: an older run
// with another --sdf-dim or a hand-edited file is rebuilt, not reused for labels.
bool sdfIsCurrent(const std::string& path, const Mesh& mesh, const SdfBuildOptions& options) {
  if (!fs::exists(path)) return false;
  try {
    const SdfGrid want = sdfLayout(mesh, options), have = readSdf(path);
    return have.dims == want.dims && have.origin == want.origin &&
           have.resolution == want.resolution;
  } catch (const Error& e) {
    Log::warn(std::string(e.what()) + "; rebuilding it");
    return false;
  }
}

std::string blockPath(const std::string& parts, std::size_t block) {
  char name[32];
  std::snprintf(name, sizeof name, "block_%05zu.npz", block);
  return (fs::path(parts) / name).string();
}

void labelInBlocks(const GraspLabeler& labeler, const std::vector<Eigen::Vector3f>& labelPoints,
                   const std::string& name, const std::string& target, const std::string& parts,
                   const std::string& fingerprint);

}  // namespace

std::string labelOptionsFingerprint(const GraspLabelOptions& o) {
  char buf[256];
  std::snprintf(buf, sizeof buf,
                "gripper %.9g %.9g %.9g; max width %.9g; margin %.9g; "
                "collision spacing %.9g; crease %.9g; ladder",
                o.gripper.height, o.gripper.fingerWidth, o.gripper.depthBase, o.maxWidth,
                o.widthMargin, double(o.collisionPointSpacing), double(o.creaseAngleDeg));
  std::string s = buf;
  for (double mu : o.frictionLadder) {
    std::snprintf(buf, sizeof buf, " %.9g", mu);
    s += buf;
  }
  return s + "\n";
}

namespace {

std::string readText(const std::string& path) {
  const auto bytes = readFileBytes(path);
  return std::string(bytes.begin(), bytes.end());
}

}  // namespace

int writeModelFiles(const GraspNetLayout& layout, int id, const Mesh& mesh, const std::string& name,
                    const ObjectLabelOptions& o) {
  int written = 0;
  // Shards of one synth job write a shared model at once: they take turns, so that one's stale
  // SDF check never removes labels another is writing.
  const FolderLock lock(layout.modelDir(id));
  // Each file only where it is missing: an existing textured.obj may be the very mesh given.
  if (!fs::exists(layout.modelObjPath(id))) {
    writeObj(layout.modelObjPath(id), mesh, name);
    ++written;
  }
  if (!fs::exists(layout.modelPlyPath(id))) {
    const auto samples = sampleSurfaceEven(mesh, o.modelPointSpacing, o.modelPointSeed);
    std::vector<Eigen::Vector3f> pts, normals;
    for (const auto& s : samples) {
      pts.push_back(s.point);
      normals.push_back(s.normal);
    }
    writeModelPly(layout.modelPlyPath(id), pts, normals);
    ++written;
  }
  // The SDF is built from the mesh as textured.obj stores it (7 significant digits), so
  // `graspscope sdf textured.obj` reproduces the dataset's file byte for byte.
  const std::string sdfPath = layout.modelSdfPath(id);
  const Mesh stored = readObj(layout.modelObjPath(id));
  if (!sdfIsCurrent(sdfPath, stored, o.sdf)) {
    // Labels are graded on this SDF: a label file from before it would disagree with the
    // evaluation, so it goes first and is labelled anew.
    const std::string labels = layout.graspLabelPath(id);
    if (fs::exists(labels)) {
      Log::info(labels + ": removed, its model's SDF is rebuilt; it will be labelled again");
      fs::remove(labels);
    }
    fs::remove_all(labels + ".parts");
    writeSdf(sdfPath, buildSdf(stored, o.sdf));
    ++written;
  }
  return written;
}

void writeObjectGraspLabels(const GraspNetLayout& layout, int id, const Mesh& mesh,
                            const std::string& name, const ObjectLabelOptions& o) {
  const std::string target = layout.graspLabelPath(id), parts = target + ".parts";
  // One labeller of a model at a time: a second process (another shard) waits, then finds the
  // labels published. Without locks (NFS) both label, and the first to publish wins (below).
  const FolderLock lock(layout.modelDir(id));
  if (!lock.locked())
    Log::warn(layout.modelDir(id) +
              ": cannot be locked (a file system without locks): another shard labelling this "
              "model at once may stop with an error, and a rerun resumes it");
  if (fs::exists(target)) {
    std::error_code ec;
    fs::remove_all(parts, ec);
    return;
  }
  const auto labelPoints = pointsOf(sampleSurfaceEven(mesh, o.labelSpacing, o.labelPointSeed));
  if (labelPoints.empty())
    throw Error(layout.modelObjPath(id), "has no surface to put label points on");
  const auto collisionPoints =
      pointsOf(sampleSurfaceEven(mesh, o.labels.collisionPointSpacing, o.collisionPointSeed));
  // Graded on the SDF as written to textured.sdf and read back: exactly the evaluator's grid.
  const auto sdf = std::make_shared<const SdfGrid>(readSdf(layout.modelSdfPath(id)));
  const GraspLabeler labeler(mesh, sdf, collisionPoints, o.labels);
  // Unlocked, shards may label one model at once: the labels are deterministic, so whichever
  // publishes first wins, and the other stops (its blocks may vanish under it).
  try {
    labelInBlocks(labeler, labelPoints, name, target, parts, labelOptionsFingerprint(o.labels));
  } catch (const std::exception&) {  // Error, or a filesystem_error on a vanished block
    std::error_code ec;
    if (!fs::exists(target, ec)) throw;
  }
  // A block written after the winner removed the folder re-creates it (the writer makes its
  // parent): every process's last act, once the labels exist, is to clear the folder, so none
  // is left after the last one stops.
  std::error_code ec;
  if (fs::exists(target, ec)) fs::remove_all(parts, ec);
}

namespace {

void labelInBlocks(const GraspLabeler& labeler, const std::vector<Eigen::Vector3f>& labelPoints,
                   const std::string& name, const std::string& target, const std::string& parts,
                   const std::string& fingerprint) {
  // Blocks of another run (other options: other points, another gripper or ladder) must not
  // be reused: the folder carries the options it was made with, and each block its points.
  const std::string stamp = (fs::path(parts) / "options.txt").string();
  if (fs::exists(parts) && (!fs::exists(stamp) || readText(stamp) != fingerprint)) {
    Log::info(parts + ": made with other options; labelling from the start");
    fs::remove_all(parts);
  }
  fs::create_directories(parts);
  if (!fs::exists(stamp)) writeFileAtomic(stamp, fingerprint);
  const std::size_t blocks = (labelPoints.size() + kBlockPoints - 1) / kBlockPoints;
  std::size_t resumed = 0;
  for (std::size_t b = 0; b < blocks; ++b) {
    const std::string path = blockPath(parts, b);
    if (!fs::exists(path)) continue;
    const std::size_t first = b * kBlockPoints;
    const std::size_t n = std::min(kBlockPoints, labelPoints.size() - first);
    const std::vector<Eigen::Vector3f> want(labelPoints.begin() + static_cast<long>(first),
                                            labelPoints.begin() + static_cast<long>(first + n));
    bool same = false;
    try {
      same = GraspLabelReader(path).points() == want;
    } catch (const Error&) {  // unreadable: labelled again
    }
    if (same) {
      ++resumed;
    } else {
      fs::remove(path);
    }
  }
  if (resumed)
    Log::info(target + ": resuming, " + std::to_string(resumed) + " of " + std::to_string(blocks) +
              " blocks of label points already done");
  Progress progress(
      "grasp labels of " + name + " (" + std::to_string(labelPoints.size()) + " points x 14400)",
      labelPoints.size());
  std::vector<float> offsets(kBlockPoints * kGraspsPerPoint * 3),
      scores(kBlockPoints * kGraspsPerPoint);
  std::vector<std::uint8_t> collision(kBlockPoints * kGraspsPerPoint);
  for (std::size_t b = 0; b < blocks; ++b) {
    const std::size_t first = b * kBlockPoints;
    const std::size_t n = std::min(kBlockPoints, labelPoints.size() - first);
    if (fs::exists(target)) {  // published meanwhile by another process
      std::error_code ec;
      fs::remove_all(parts, ec);
      return;
    }
    if (fs::exists(blockPath(parts, b))) {
      progress.advance(n);
      continue;
    }
    parallelFor(
        n,
        [&](std::size_t i0, std::size_t i1) {
          for (std::size_t i = i0; i < i1; ++i) {
            labeler.label(labelPoints[first + i], {scores.data() + i * kGraspsPerPoint,
                                                   offsets.data() + i * kGraspsPerPoint * 3,
                                                   collision.data() + i * kGraspsPerPoint});
            progress.advance();
          }
        },
        1);
    // Each block is a small labels file of its own, written atomically.
    GraspLabelWriter block(
        blockPath(parts, b),
        std::vector<Eigen::Vector3f>(labelPoints.begin() + static_cast<long>(first),
                                     labelPoints.begin() + static_cast<long>(first + n)));
    block.append(n, offsets.data(), collision.data(), scores.data());
    block.finish();
  }
  progress.finish();
  // The blocks in order into the published file, then the blocks go.
  GraspLabelWriter writer(target, labelPoints);
  for (std::size_t b = 0; b < blocks; ++b) {
    GraspLabelReader block(blockPath(parts, b));
    std::vector<float> off, sc;
    std::vector<std::uint8_t> col;
    while (block.next(kBlockPoints, off, sc, col)) {
      const std::size_t n = sc.size() / kGraspsPerPoint;
      writer.append(n, off.data(), col.data(), sc.data());
    }
  }
  writer.finish();
  std::error_code ec;
  fs::remove_all(parts, ec);
}

}  // namespace

}  // namespace graspscope::io
