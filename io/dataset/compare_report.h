// graspscope: io/dataset/compare_report.h — `compare -o DIR`'s index.html: the comparison's
// tables (overall, splits, scenes, objects), ΔAP by cause as diverging bars, the transition
// matrix, and the frames that changed most with both runs' pictures side by side and their
// grasps paired up.
#pragma once

#include <string>
#include <vector>

#include "io/dataset/grasp_transitions.h"
#include "io/dataset/run_comparison.h"

namespace graspscope::io {

/// A frame shown with its pictures.
struct CompareReportFrame {
  ComparedScore score;
  std::string pictureA, pictureB;  ///< relative to index.html
  FrameGraspMatch match;
};

/// The page. `jsonFile` is the comparison's JSON beside it (relative).
/// `viewer`: where the frame titles link into `graspscope serve` (empty: no links).
std::string compareReportHtml(const RunComparison& c, const std::vector<CompareReportFrame>& frames,
                              const std::string& jsonFile, const std::string& viewer = "");

}  // namespace graspscope::io
