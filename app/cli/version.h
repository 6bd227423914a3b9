// graspscope: app/cli/version.h — what `graspscope --version` prints.
#pragma once

namespace graspscope::app {

/// "0.1.0 (1a2b3c4d5e6f)": the project version and the commit the binary was built from
/// ("with uncommitted changes" after it when the work tree differed, "unknown commit" outside
/// a git checkout). Generated at build time by cmake/write_version.cmake.
const char* buildVersion();

}  // namespace graspscope::app
