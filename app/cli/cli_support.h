// graspscope: app/cli/cli_support.h — CLI11 checks and flag groups shared by the verbs (the
// parsers behind them, which Python reaches too, are in app/session/request_parsing.h).
#pragma once

#include <CLI/CLI.hpp>
#include <string>

#include "app/session/request_parsing.h"

namespace graspscope::app {

/// A CLI11 check that the option's text is a finite number for which `ok` holds; otherwise
/// the parse fails (exit 1) with "--OPTION: must be RULE, not 'TEXT'", before anything is
/// loaded or written. `integer` also refuses fractions ("2.5") and text after the digits.
CLI::Validator numberCheck(const std::string& rule, bool (*ok)(double), bool integer = false);
/// The common rules, for options that read as counts, ids, sizes and fractions.
CLI::Validator nonNegativeInteger();  ///< 0, 1, 2, ... (ids, counts where 0 means "all")
CLI::Validator positiveInteger();     ///< 1, 2, ...
CLI::Validator positiveNumber();      ///< finite and > 0
CLI::Validator nonNegativeNumber();   ///< finite and >= 0
CLI::Validator finiteNumber();        ///< any finite number
/// kinect or realsense (GraspNet-1Billion's two cameras).
CLI::Validator cameraName();

/// --scenes, --frames, --resume and --shard for the batch mode `mode` (e.g. "--dump"), whose
/// per-frame outputs are `outputs` (e.g. "GraspGroups").
void addFrameBatchFlags(CLI::App& verb, FrameBatchFlags& flags, const std::string& mode,
                        const std::string& outputs);

}  // namespace graspscope::app
