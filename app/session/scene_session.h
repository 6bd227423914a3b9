// graspscope: app/session/scene_session.h — what `render` and `view` show: an input loaded with its
// fields (GT graspness, a prediction bundle's fields, their error), its grasps and the dataset
// frame it came from. The composition root of the CLI: io and engine meet here.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "app/session/request_parsing.h"
#include "engine/annotation/annotations.h"
#include "engine/eval/grasp_evaluation.h"
#include "engine/eval/grasp_explanation.h"

#include "engine/grasp/grasp.h"
#include "engine/scene/view_state.h"
#include "io/dataset/input.h"
#include "io/formats/prediction_bundle.h"

namespace graspscope::io {
class GraspNetLayout;
class EvalSceneModels;
}  // namespace graspscope::io

namespace graspscope::app {

struct SessionOptions {
  InputFlags input;
  std::string bundle;  ///< --bundle B.npz (a .npz INPUT is a bundle too)
  std::string model;   ///< --model M.pt: predict the bundle with GSNet on every frame loaded

  int bundleBatch = 0;
  /// --grasps G.npy (belongs to the first frame shown), or a dump folder in graspscope eval's
  /// layout (scene_XXXX/<camera>/NNNN.npy) whose file follows the frame shown.
  std::string grasps;
  /// --verdicts V.npy or a verdicts folder in the same layout: eval's verdicts of those grasps.
  std::string verdicts;
  /// --compare B: a second run's dump (folder or file) to compare with `grasps` (run A), and
  /// --compare-verdicts its verdicts. Verdicts either run lacks are evaluated here, on the
  /// dataset frame's models, as `eval` would.
  std::string compareGrasps, compareVerdicts;
  bool groundTruthGraspness = false;
  std::string annotations;  ///< --annotations FILE.json (for the first frame shown)
  /// True for a caller that edits and saves the sidecar (the window): a damaged sidecar's bytes
  /// are copied aside first. Read-only verbs leave a damaged file alone and only warn.
  bool editsAnnotations = false;
  /// Files the caller reads besides the session's own (a --view or --replay JSON): a sidecar
  /// may be none of them.
  std::vector<std::string> otherInputs;
  /// Set by a caller that holds the input in memory (the Python module's arrays): shown instead
  /// of loading input.input, which then only names it in messages. It has no sidecar unless
  /// `annotations` names one, and no other frames.
  std::shared_ptr<const io::LoadedInput> preloadedInput;
  /// Grasps held in memory (a numpy GraspGroup), used instead of reading `grasps`.
  std::optional<GraspGroup> preloadedGrasps;
  /// Replaces reading --bundle (Python's end_points dict, read by io::readPredictionBundle).
  std::shared_ptr<const io::PredictionBundle> preloadedBundle;
  /// Draw grasps whose centres lie away from the cloud (another scene's file?) with a warning
  /// instead of refusing them (--allow-far-grasps).
  bool allowFarGrasps = false;
};

/// The name of the cloud field that shows painted point labels (PointLabel values).
inline constexpr const char* kAnnotationField = "annotation";

class SceneSession {
 public:
  /// Loads everything; throws graspscope::Error naming the file that is wrong.
  explicit SceneSession(SessionOptions options);

  /// Loads another frame of the same dataset scene (or another camera) in place.
  void loadFrame(int frame, const std::string& camera);
  bool isDataset() const { return dataset_; }
  int frame() const { return options_.input.frame; }
  const std::string& camera() const { return options_.input.camera; }
  int frameCount() const;

  const io::LoadedInput& input() const { return input_; }
  PointCloud& cloud() { return input_.cloud; }
  const PointCloud& cloud() const { return input_.cloud; }
  const std::optional<io::PredictionBundle>& bundle() const { return bundle_; }
  const GraspGroup& grasps() const { return grasps_; }
  /// One evaluation verdict per grasp (empty without --verdicts).
  const std::vector<GraspEvalVerdict>& verdicts() const { return verdicts_; }
  /// With --compare: grasps() holds run A's rows, then run B's from this row on (and verdicts()
  /// both runs' verdicts); npos without --compare.
  std::size_t comparedFrom() const { return comparedFrom_; }
  /// With --compare, per row of grasps(): the GraspChange id of its ranked position (1–6), 0
  /// for a grasp that holds no position of the top 50.
  const std::vector<int>& graspChanges() const { return graspChanges_; }
  /// With --compare, per row: the row of its matched grasp in the other run, or −1.
  const std::vector<long>& comparePartners() const { return comparePartners_; }
  /// Why grasp `row` scored what it did: its run (A's rows or B's) evaluated on the dataset
  /// frame's models, as eval does. nullopt without verdicts or for an input that is no dataset
  /// frame; throws graspscope::Error when the scene's models cannot be read.
  std::optional<GraspExplanation> explainGrasp(std::size_t row);
  /// Why no grasps are shown although --grasps was given (another frame's file, a frame the
  /// dump folder lacks); empty when they are shown.
  const std::string& graspsNotice() const { return graspsNotice_; }
  const SessionOptions& options() const { return options_; }
  /// Grows whenever the cloud is replaced (another frame, ground truth loaded), so a window
  /// knows to upload it again.
  std::uint64_t generation() const { return generation_; }

  /// Makes sure a field exists: "graspness" (ground truth of a dataset frame, computed on
  /// demand), "graspness_pred", "objectness", "error" (pred − GT). False when it cannot.
  bool ensureField(const std::string& name);
  /// 1 for foreground points: label > 0, or objectness ≥ 0.5 when there is no label.
  std::vector<std::uint8_t> foregroundMask() const;
  /// What an orbit view frames: the objects (5 cm around them) when a label field says where
  /// they are, otherwise the whole cloud.
  OrientedBox sceneBox() const;

  /// What annotation indices count here: a frame's depth pixels (a frame shown without a
  /// bundle), else the shown cloud's points (a cloud file, a bundle's points).
  AnnotationPointSpace annotationSpace() const;
  /// width × height for a frame, else the number of points shown.
  std::size_t annotationPointCount() const;
  /// The annotation index (pixel or point) of shown point `point`.
  std::size_t annotationIndexOf(std::size_t point) const;
  /// The sidecar's document bound to this input (an old file converted, a damaged one set
  /// aside and replaced by an empty one), or a new empty one; nullopt without a sidecar path.
  const std::optional<AnnotationDocument>& annotations() const { return annotations_; }
  /// Set when the sidecar was damaged: where its bytes were kept. Empty otherwise.
  const std::string& annotationWarning() const { return annotationWarning_; }

  /// The annotation sidecar of what is shown: --annotations, else beside the bundle (its points
  /// are what is shown), the dataset frame's own, or beside the input file; empty for builtin
  /// inputs, which have nowhere to keep one.
  std::string annotationPath() const;
  /// Every file this session read or will read (the frame's own files, grasps, verdicts,
  /// bundle, fields, label image, model, otherInputs): what no output may replace.
  std::vector<std::string> inputFiles() const;
  /// Shows `labels` (one per annotation index, see annotationSpace(), or empty) as the
  /// categorical field kAnnotationField.
  void setAnnotationField(const std::vector<PointLabel>& labels);

 private:
  void load();
  void loadGrasps();
  void loadRunGrasps();
  /// --compare: run B's grasps appended to run A's, both judged, matched, changes recorded.
  void loadComparedRun();
  /// The scene's evaluation models, loaded on first use (and again for another scene or camera).
  const io::EvalSceneModels& evalModels();
  /// The evaluator's verdicts of `grasps` on the frame shown (its scene's models, loaded once).
  std::vector<GraspEvalVerdict> evaluateHere(const GraspGroup& grasps);
  /// Refuses (or, with allowFarGrasps, warns about) grasps that do not sit on the cloud, and
  /// warns about widths and scores no gripper or legend can show.
  void checkGraspsFitTheCloud(const std::string& graspFile) const;
  /// The file of a --grasps/--verdicts option for the frame shown, or "" (graspsNotice_ says why).
  std::string frameFile(const std::string& option, const char* what);
  bool sameFrame(const FrameRef& frame) const;
  /// Reads the sidecar into annotations_ (see annotations()).
  void loadAnnotationSidecar();
  AnnotationDocument newAnnotationDocument() const;
  /// `doc` in this input's point space: as it is, or a version-1 file converted; throws
  /// graspscope::Error naming `sidecar` for a document of another input.
  AnnotationDocument bindAnnotations(AnnotationDocument doc, const std::string& sidecar) const;
  SessionOptions options_;
  io::LoadedInput input_;
  std::optional<io::PredictionBundle> bundle_;
  std::optional<AnnotationDocument> annotations_;
  std::string annotationWarning_;
  GraspGroup grasps_;
  std::vector<GraspEvalVerdict> verdicts_;
  std::size_t comparedFrom_ = std::string::npos;
  std::vector<int> graspChanges_;
  std::vector<long> comparePartners_;
  std::shared_ptr<const io::GraspNetLayout> evalLayout_;
  std::shared_ptr<const io::EvalSceneModels> evalModels_;
  int evalScene_ = -1;
  std::string evalCamera_;
  std::string graspsNotice_;
  FrameRef graspsFrame_;  ///< the frame a single --grasps file belongs to
  bool dataset_ = false;
  std::uint64_t generation_ = 0;
  int framesLoaded_ = 0;
};

}  // namespace graspscope::app
