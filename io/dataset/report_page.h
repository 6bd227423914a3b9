// graspscope: io/dataset/report_page.h — the summary page of `graspscope report`: AP tables and
// one picture per frame, as a self-contained index.html (relative image links, inline CSS).
#pragma once

#include <string>
#include <vector>

#include "io/dataset/eval_results.h"

namespace graspscope::io {

/// One frame of the report: its score and the picture beside the page.
struct ReportFrame {
  int scene = 0;
  FrameScore score;
  std::string image;                ///< relative to the page
  std::vector<LostPosition> worst;  ///< its grasps that lost the most AP (from its verdicts)
  /// Per entry of `worst`: its close-up picture (relative to the page), or empty for none.
  std::vector<std::string> closeups;
};

/// Fills each frame's `worst` (at most `count`) from its verdict file under `verdictDir`
/// (frames without one keep an empty list), and with `reportDir` each one's close-up where
/// reportCloseupName's file exists there.
void attachWorstLostPositions(std::vector<ReportFrame>& frames, const std::string& verdictDir,
                              const std::string& camera, std::size_t topK, std::size_t count = 5,
                              const std::string& reportDir = "");

/// "frames/scene_XXXX_<camera>_NNNN_row_R.png": the close-up of dump row R (explain's picture).
std::string reportCloseupName(int scene, const std::string& camera, int frame, std::size_t row);

/// `s` with <, >, & and " written as entities (text and attribute values of the page).
std::string htmlEscape(const std::string& s);

/// "frames/scene_XXXX_<camera>_NNNN.png": where a frame's picture goes, relative to the page.
std::string reportFrameName(int scene, const std::string& camera, int frame);

/// Where `graspscope serve` listens by default, as a tunnelled browser reaches it.
inline constexpr const char* kDefaultViewerUrl = "http://localhost:8765/";

/// A link into the served viewer: VIEWER#scene=S&frame=F&camera=C, with &grasp=ROW for a row
/// (>= 0) of the frame's grasps. Empty when `viewer` is.
std::string servedViewerLink(const std::string& viewer, int scene, int frame,
                             const std::string& camera, long row = -1);

/// The paragraph that says how the links open: the serve command for this dataset and dump,
/// the SSH tunnel, the printed URL once. Empty when `viewer` is.
std::string servedViewerHelp(const std::string& viewer, const std::string& serveCommand);

/// What the pictures show, as the run drew them: the captions say this, never a fixed text.
struct ReportPictures {
  std::string color = "graspness";  ///< the colouring drawn (after any fallback to rgb)
  std::string colormap = "viridis";
  std::string show = "evaluated";  ///< the verdict filter of the grippers
  /// The served viewer (graspscope serve) the frames and grasps link to; empty: no links.
  std::string viewer = std::string(kDefaultViewerUrl);
  /// The verdicts folder the served viewer reads, relative to the page ("verdicts"); empty: none.
  std::string verdicts;
};

/// The page: overall and split APs, per-scene APs, then per frame the picture, AP, AP0.8,
/// AP0.4, the stage counts and how the evaluated grasps ended, and the verdict colours. The
/// contact models named are those of `run`'s scenes.
std::string reportHtml(const EvalRun& run, const std::vector<ReportFrame>& frames,
                       const std::string& resultsFile, const ReportPictures& pictures);

}  // namespace graspscope::io
