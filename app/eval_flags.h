// graspscope: app/eval_flags.h — the flags `eval` and `report` share.
#pragma once

#include <CLI/CLI.hpp>
#include <string>

#include "io/eval_run.h"

namespace graspscope::app {

struct EvalFlags {
  std::string dataset, dump, camera = "kinect", scenes, frames;
  int top = 50;
  double maxWidth = 0.1;
  bool missingAsEmpty = false;

  void add(CLI::App& verb);
  /// Checks the flags against the dataset; throws graspscope::Error.
  io::EvalRequest request() const;
};

/// `graspscope eval` without its printing: checks the flags, evaluates, and when `output` is
/// set writes the results JSON, NAME_accuracy.npy and (unless noVerdicts) NAME_verdicts/
/// beside it. `onFrame` sees every frame's verdicts. Throws graspscope::Error.
io::EvalRun runEvaluation(const EvalFlags& flags, const std::string& output, bool noVerdicts,
                          const io::FrameCallback& onFrame = {});

/// The AP table of a run on stdout.
void printRun(const io::EvalRun& run);

}  // namespace graspscope::app
