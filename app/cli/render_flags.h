// graspscope: app/cli/render_flags.h — the flags of `graspscope render`, parsed into a
// RenderRequest (app/session/render_request.h).
#pragma once

#include <CLI/CLI.hpp>

#include "app/session/render_request.h"

namespace graspscope::app {

/// Registers every render flag but -o on `verb` (the verb makes -o required, Python does not).
void addRenderOptions(CLI::App& verb, RenderRequest& o);

/// The flags `verb` parsed (each long and short name of an option given at least once), for
/// the requests' GivenFlags.
GivenFlags givenFlags(const CLI::App& verb);

}  // namespace graspscope::app
