// graspscope: io/dataset/report_decomposition.h — the report's "where the AP went": stacked bars
// of earned and lost AP by cause (overall, per split, scene and object), AP against friction and
// precision against rank, as inline HTML and SVG (the page stays one self-contained file).
#pragma once

#include <string>

#include "io/dataset/eval_results.h"

namespace graspscope::io {

/// The section for `run` (its shares, engine/eval/ap_decomposition.h). Bar colours are those of
/// the verdict palette, so a cause has the colour of its grippers in the pictures.
std::string decompositionHtml(const EvalRun& run);

/// One frame's bar: earned and lost by cause, averaged over the frictions.
std::string frameDecompositionHtml(const FrameScore& frame);

}  // namespace graspscope::io
