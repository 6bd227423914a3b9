// graspscope: engine/annotation/annotations.h — what a user says about grasps and points.
//
// Pure data plus its undo history: no files here (io/annotation/annotation_sidecar.h keeps a
// document on disk). The viewer edits an AnnotationSession and autosaves its document.
#pragma once

#include <cstddef>
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "engine/grasp/grasp.h"

namespace graspscope {

/// A person's judgement of one grasp.
enum class GraspVerdict { Unset, Good, Bad };

/// Why a grasp was judged bad.
enum class BadReason {
  None,
  CollidesWithTable,
  CollidesWithObject,
  Empty,
  Slips,
  WrongObject,
  Unreachable,
  Other
};

/// What a painted point is. The values are the uint8 written by exportPointLabels.
enum class PointLabel : std::uint8_t {
  Unlabelled = 0,
  Graspable = 1,
  NotGraspable = 2,
  Ignore = 3
};

/// Largest PointLabel value.
inline constexpr std::uint8_t kMaxPointLabel = 3;

/// Human-readable reason ("collides with table"), for the UI.
const char* badReasonName(BadReason reason);
/// Stable machine name ("collides_with_table"), for files. Never renamed once released.
const char* badReasonKey(BadReason reason);
/// The reason with machine name `key`, or nullopt.
std::optional<BadReason> parseBadReason(std::string_view key);
/// Every reason, in enum order (for menus and tests).
const std::vector<BadReason>& allBadReasons();

/// Stable machine name: "unset", "good" or "bad".
const char* graspVerdictKey(GraspVerdict verdict);
/// The verdict with machine name `key`, or nullopt.
std::optional<GraspVerdict> parseGraspVerdict(std::string_view key);

/// Human-readable label ("not graspable"), for the UI.
const char* pointLabelName(PointLabel label);

/// One annotated grasp. The grasp row is stored with the verdict so that exports and
/// re-identification keep working when the grasp file is regenerated or reordered.
struct GraspAnnotation {
  std::size_t graspIndex = 0;  ///< Row of the input grasp file when it was annotated.
  Grasp grasp;
  GraspVerdict verdict = GraspVerdict::Unset;
  BadReason reason = BadReason::None;
  std::string note;
};

/// What a document's point indices count. Frames are annotated per depth pixel (row major,
/// pointCount = width × height), so a label stays on its pixel whichever subset of the frame a
/// colouring shows (every depth pixel in RGB, GraspNet's masked cloud for graspness).
enum class AnnotationPointSpace {
  CloudPoints,  ///< indices into the input's points (cloud files, bundles; all version-1 files)
  FramePixels,  ///< row-major pixels of the frame's depth image
};

/// Everything annotated for one input (a cloud file or a frame).
struct AnnotationDocument {
  int version = 2;  ///< of the file it was read from (1: indices of the cloud shown then)
  AnnotationPointSpace pointSpace = AnnotationPointSpace::CloudPoints;
  std::string input;       ///< The annotated cloud or frame, as the user named it.
  std::string graspsFile;  ///< The grasp file whose rows graspIndex refers to (may be empty).
  std::size_t pointCount = 0;
  std::map<std::size_t, GraspAnnotation> grasps;  ///< Keyed by graspIndex.
  std::vector<PointLabel> pointLabels;            ///< Empty (nothing painted) or pointCount long.
};

/// Exact equality (grasp rows bit for bit); used to detect no-op edits and in tests.
bool operator==(const GraspAnnotation& a, const GraspAnnotation& b);
bool operator==(const AnnotationDocument& a, const AnnotationDocument& b);

/// Why `grasp` cannot be stored in an annotation (a non-finite value, or a rotation that is not
/// one within kRotationTolerance), or empty when it can. Documents hold only storable grasps,
/// so that every saved sidecar loads again.
std::string graspStorageProblem(const Grasp& grasp);

/// A document being edited, with unbounded undo/redo. Every edit is one undoable step; an edit
/// that would change nothing is not recorded and returns false.
class AnnotationSession {
 public:
  /// Throws graspscope::Error when pointLabels is neither empty nor pointCount long, or a
  /// grasp cannot be stored.
  explicit AnnotationSession(AnnotationDocument document = {});

  const AnnotationDocument& document() const { return doc_; }

  /// Changes whenever the document does (edit, undo, redo) and never repeats, not even across
  /// sessions of one process, so an autosaver cannot mistake a new session for a saved one.
  std::uint64_t revision() const { return revision_; }

  /// Sets (or replaces) the annotation of grasp row `index`. Throws graspscope::Error when the
  /// grasp cannot be stored (see graspStorageProblem).
  bool setGraspVerdict(std::size_t index, const Grasp& grasp, GraspVerdict verdict,
                       BadReason reason = BadReason::None, std::string note = {});
  /// Removes the annotation of grasp row `index`, if any.
  bool clearGrasp(std::size_t index);
  /// One brush stroke: gives every point in `indices` (repeats allowed) the label `label`.
  /// Throws graspscope::Error for an index >= pointCount, leaving the document unchanged.
  bool paintPoints(const std::vector<std::size_t>& indices, PointLabel label);

  bool canUndo() const { return !undo_.empty(); }
  bool canRedo() const { return !redo_.empty(); }
  /// Reverts the latest step; false when there is none.
  bool undo();
  /// Re-applies the latest undone step; false when there is none. Any new edit drops the
  /// redo history.
  bool redo();
  std::size_t undoDepth() const { return undo_.size(); }
  std::size_t redoDepth() const { return redo_.size(); }

 private:
  // Whole before/after states: one grasp annotation is small.
  struct GraspEdit {
    std::size_t index = 0;
    std::optional<GraspAnnotation> before, after;
  };
  // Only the points whose label changed, with their previous labels, so a stroke over a
  // 500k-point cloud costs what it touched, not a copy of the label vector.
  struct PaintStroke {
    PointLabel label = PointLabel::Unlabelled;
    std::vector<std::size_t> points;
    std::vector<PointLabel> before;
    bool allocatedLabels = false;  ///< The stroke created pointLabels (it was empty).
  };
  using Command = std::variant<GraspEdit, PaintStroke>;

  void apply(const Command& command, bool forward);
  void record(Command command);
  void bumpRevision();

  AnnotationDocument doc_;
  std::vector<Command> undo_, redo_;
  std::uint64_t revision_ = 0;
};

}  // namespace graspscope
