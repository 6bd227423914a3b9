// graspscope: io/annotation/annotation_sidecar.cpp — saving, loading, autosave and exports.
#include "io/annotation/annotation_sidecar.h"

#include <signal.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <ctime>
#include <filesystem>

#include "engine/core/error.h"
#include "io/dataset/graspnet_layout.h"
#include "io/formats/atomic_file.h"
#include "io/formats/grasp_files.h"
#include "io/formats/npy.h"

namespace graspscope::io {
namespace fs = std::filesystem;

namespace {

// writeFileAtomic names its temporary "<path>.tmp.<pid>". A writer killed mid-save leaves one
// behind; it never affects loading (only <path> is read), but the viewer is killed often enough
// in practice that they would pile up beside the user's data. Removes those of dead processes.
void removeStaleTemporaries(const std::string& path) {
  const fs::path target(path);
  const fs::path dir = target.has_parent_path() ? target.parent_path() : fs::path(".");
  const std::string prefix = target.filename().string() + ".tmp.";
  std::error_code ec;
  for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
    const std::string name = it->path().filename().string();
    if (name.size() <= prefix.size() || name.compare(0, prefix.size(), prefix) != 0) continue;
    const std::string digits = name.substr(prefix.size());
    if (digits.size() > 9 || digits.find_first_not_of("0123456789") != std::string::npos) continue;
    const pid_t pid = static_cast<pid_t>(std::stol(digits));
    // A live process (or one we may not signal) may be mid-save: leave its file alone.
    if (pid <= 0 || pid == ::getpid() || ::kill(pid, 0) == 0 || errno != ESRCH) continue;
    std::error_code ignored;
    fs::remove(it->path(), ignored);
  }
}

}  // namespace

void saveAnnotations(const std::string& path, const AnnotationDocument& document) {
  std::string text;
  try {
    text = annotationJson(document);
  } catch (const Error& e) {
    throw Error(path, std::string("annotations not saved: ") + e.what());
  }
  writeFileAtomic(path, text);
  removeStaleTemporaries(path);
}

AnnotationDocument loadAnnotations(const std::string& path) {
  const std::vector<std::uint8_t> bytes = readFileBytes(path);
  return parseAnnotationJson(std::string(bytes.begin(), bytes.end()), path);
}

namespace {

std::string utcStamp() {
  const std::time_t now = std::time(nullptr);
  std::tm tm{};
  gmtime_r(&now, &tm);
  char text[32];
  std::strftime(text, sizeof text, "%Y%m%d-%H%M%S", &tm);
  return text;
}

/// Copies `bytes` beside `path` as NAME.corrupt-<time>.json, or finds an identical earlier copy.
std::string keepDamagedBytes(const std::string& path, const std::vector<std::uint8_t>& bytes) {
  const fs::path p(path);
  const std::string stem = p.stem().string() + ".corrupt-";
  std::error_code ec;
  for (const auto& entry :
       fs::directory_iterator(p.parent_path().empty() ? "." : p.parent_path(), ec)) {
    const std::string name = entry.path().filename().string();
    if (name.rfind(stem, 0) == 0 && entry.is_regular_file(ec) &&
        entry.file_size(ec) == bytes.size() && readFileBytes(entry.path().string()) == bytes)
      return entry.path().string();
  }
  const std::string base = (p.parent_path() / (stem + utcStamp())).string();
  std::string copy = base + ".json";
  for (int k = 2; fs::exists(copy, ec); ++k)  // never over another copy
    copy = base + "-" + std::to_string(k) + ".json";
  writeFileAtomic(copy, bytes);
  return copy;
}

}  // namespace

SidecarRead readSidecar(const std::string& path, DamagedSidecar damaged) {
  const std::vector<std::uint8_t> bytes = readFileBytes(path);
  SidecarRead r;
  try {
    r.document = parseAnnotationJson(std::string(bytes.begin(), bytes.end()), path);
  } catch (const Error& e) {
    r.problem = bytes.empty() ? "the file is empty" : e.what();
    if (damaged == DamagedSidecar::CopyAside) r.keptAs = keepDamagedBytes(path, bytes);
  }
  return r;
}

bool Autosaver::saveIfChanged(const AnnotationSession& session) {
  const std::uint64_t revision = session.revision();
  if (savedRevision_ && *savedRevision_ == revision) return false;
  saveAnnotations(path_, session.document());
  savedRevision_ = revision;
  return true;
}

void exportAcceptedGrasps(const AnnotationDocument& document, const std::string& npyPath) {
  GraspGroup accepted;
  for (const auto& [index, a] : document.grasps)
    if (a.verdict == GraspVerdict::Good) accepted.push_back(a.grasp);
  writeGraspGroup(npyPath, accepted);
}

void exportPointLabels(const AnnotationDocument& document, const std::string& npyPath,
                       const std::vector<std::size_t>& shape) {
  std::size_t cells = 1;
  for (std::size_t d : shape)
    cells *= d;
  if (!shape.empty() && cells != document.pointCount)
    throw Error(npyPath, "a label image of " + std::to_string(cells) + " pixels cannot hold " +
                             std::to_string(document.pointCount) + " point labels");
  if (!document.pointLabels.empty() && document.pointLabels.size() != document.pointCount)
    throw Error(npyPath, "annotation document has " + std::to_string(document.pointLabels.size()) +
                             " point labels for " + std::to_string(document.pointCount) +
                             " points");
  std::vector<std::uint8_t> labels(document.pointCount, 0);
  for (std::size_t i = 0; i < document.pointLabels.size(); ++i)
    labels[i] = static_cast<std::uint8_t>(document.pointLabels[i]);
  writeNpy(npyPath, DType::UInt8, shape.empty() ? std::vector<std::size_t>{labels.size()} : shape,
           labels.data());
}

std::string sidecarPathFor(const std::string& input) {
  std::error_code ec;
  if (fs::is_directory(input, ec))
    return (fs::path(input) / "graspscope_annotations.json").string();
  return input + ".graspscope.json";
}

std::string datasetSidecarPath(const std::string& root, int scene, const std::string& camera,
                               int frame) {
  if (scene < 0 || frame < 0)
    throw Error(root, "scene " + std::to_string(scene) + " frame " + std::to_string(frame) +
                          ": scene and frame ids are never negative");
  char name[32];
  std::snprintf(name, sizeof name, "%04d.json", frame);
  return GraspNetLayout(root).cameraDir(scene, camera) + "/graspscope_annotations/" + name;
}

}  // namespace graspscope::io
