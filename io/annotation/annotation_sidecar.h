// graspscope: io/annotation/annotation_sidecar.h — the annotation sidecar file beside an input,
// its autosave, and its exports.
//
// Sidecar schema (UTF-8 JSON, version 2):
//
//   {
//     "format": "graspscope-annotations",   required, exactly this
//     "version": 2,                          required integer 1 or 2; newer versions are refused
//     "input": "scene/frame",                optional string (default "")
//     "grasps_file": "grasps.npy",           optional string (default "")
//     "point_space": "pixels",               version 2, required: "pixels" (a frame: indices are
//                                            row-major depth pixels, point_count = width × height)
//                                            or "points" (indices into a cloud file's or a
//                                            bundle's points); version 1 files are "points" of
//                                            the cloud shown when they were written
//     "point_count": 500000,                 required integer >= 0
//     "grasps": [                            optional array (default empty), one entry per grasp
//       {"index": 12,                        required integer >= 0, unique: the grasp file row
//        "grasp": [17 numbers],              required: the graspnetAPI row (score, width, height,
//                                            depth, rotation row-major, translation, object_id);
//                                            finite, rotation within kRotationTolerance
//        "verdict": "good",                  required: "unset" | "good" | "bad"
//        "reason": "collides_with_table",    optional (default "none"): badReasonKey names
//        "note": "free text"}                optional string (default "")
//     ],
//     "point_labels": {                      optional; absent or null = nothing painted
//       "encoding": "runs",                  required, exactly this
//       "runs": [[start, length, label]]     integers: length >= 1, label 0..3, runs ascending
//     }                                      and disjoint, start + length <= point_count;
//   }                                        points outside every run are 0 (unlabelled)
//
// Writers emit grasps in index order and only runs of labels other than 0, merged. Unknown
// top-level keys are ignored so that a later version 1 writer may add fields.
#pragma once

#include <cstdint>
#include <optional>
#include <string>

#include "engine/annotation/annotations.h"

namespace graspscope::io {

/// The "format" tag of every sidecar.
inline constexpr const char* kAnnotationFormat = "graspscope-annotations";
/// The newest sidecar version this build reads and the one it writes.
inline constexpr int kAnnotationVersion = 2;

/// The document as sidecar JSON (see the schema above). Throws graspscope::Error when a grasp
/// cannot be stored, before anything is written anywhere.
std::string annotationJson(const AnnotationDocument& document);

/// Parses sidecar JSON. Throws graspscope::Error naming `source` for text that is not JSON, a
/// wrong format tag, a newer version, and any missing or malformed field.
AnnotationDocument parseAnnotationJson(const std::string& text, const std::string& source);

/// Writes the sidecar atomically and durably (temporary file in the same folder, fsync,
/// rename, fsync of the folder): a crash at any moment leaves the old or the new file whole.
/// Afterwards removes temporary files that killed writers left beside `path`.
void saveAnnotations(const std::string& path, const AnnotationDocument& document);

/// Reads a sidecar; throws graspscope::Error naming `path`.
AnnotationDocument loadAnnotations(const std::string& path);

/// A sidecar as found on disk.
struct SidecarRead {
  std::optional<AnnotationDocument> document;  ///< empty when the file was damaged
  std::string keptAs;   ///< where a damaged file's bytes were copied (NAME.corrupt-<time>.json)
  std::string problem;  ///< why it could not be read
};

/// What a reader does with a damaged sidecar's bytes.
enum class DamagedSidecar {
  Leave,      ///< a read-only verb: warn, write nothing (keptAs stays empty)
  CopyAside,  ///< a writer that may save over it later (the window): copy the bytes first
};

/// Reads the sidecar `path`. When its bytes are not a sidecar (empty, truncated, not JSON, a
/// malformed field) no document is returned; with DamagedSidecar::CopyAside they are first
/// copied to `NAME.corrupt-<UTC time>.json` beside it (an identical earlier copy is reused), so
/// that the next save cannot lose them. Throws graspscope::Error when the file cannot be read
/// or the copy not written.
SidecarRead readSidecar(const std::string& path, DamagedSidecar damaged);

/// Saves a session's document whenever it changed since this saver last saved it.
class Autosaver {
 public:
  explicit Autosaver(std::string path) : path_(std::move(path)) {}

  /// Saves when `session`'s revision differs from the last saved one; returns whether it
  /// saved. A failed save throws and is retried by the next call.
  bool saveIfChanged(const AnnotationSession& session);
  /// Records the session as saved as it is (e.g. it was just loaded from path()).
  void markSaved(const AnnotationSession& session) { savedRevision_ = session.revision(); }

  const std::string& path() const { return path_; }
  std::optional<std::uint64_t> savedRevision() const { return savedRevision_; }

 private:
  std::string path_;
  std::optional<std::uint64_t> savedRevision_;
};

/// The grasps judged Good, in grasp-index order, as a GraspGroup .npy ((N, 17) float64).
void exportAcceptedGrasps(const AnnotationDocument& document, const std::string& npyPath);

/// One uint8 label per point (PointLabel values; all 0 when nothing is painted), of shape
/// `shape` (a frame's {height, width}: row-major depth pixels) or, when it is empty,
/// (pointCount,). Throws graspscope::Error when `shape` does not hold pointCount labels.
void exportPointLabels(const AnnotationDocument& document, const std::string& npyPath,
                       const std::vector<std::size_t>& shape = {});

/// Where the sidecar of `input` lives: `<folder>/graspscope_annotations.json` for an existing
/// folder (a frame folder), `<input>.graspscope.json` for anything else (a cloud file).
std::string sidecarPathFor(const std::string& input);

/// The sidecar of one dataset frame:
/// `<root>/scenes/scene_XXXX/<camera>/graspscope_annotations/NNNN.json`.
std::string datasetSidecarPath(const std::string& root, int scene, const std::string& camera,
                               int frame);

}  // namespace graspscope::io
