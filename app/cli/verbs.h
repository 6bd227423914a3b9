// graspscope: app/cli/verbs.h — each verb registers its subcommand and runs from its callback.
#pragma once

#include <CLI/CLI.hpp>

namespace graspscope::app {

void addRenderVerb(CLI::App& root);
void addInfoVerb(CLI::App& root);
void addGraspVerbs(CLI::App& root);
void addSynthVerb(CLI::App& root);
void addSdfVerb(CLI::App& root);
void addGraspnessVerb(CLI::App& root);
void addViewVerb(CLI::App& root);
void addEvalVerb(CLI::App& root);
void addReportVerb(CLI::App& root);
void addDetectVerb(CLI::App& root);
void addTrainVerb(CLI::App& root);
void addMergeVerb(CLI::App& root);
void addCompareVerb(CLI::App& root);
void addExplainVerb(CLI::App& root);
void addLabelObjectVerb(CLI::App& root);
void addImportCaptureVerb(CLI::App& root);
void addAnnotateSceneVerb(CLI::App& root);
void addServeVerb(CLI::App& root);

}  // namespace graspscope::app
