// graspscope: io/formats/install_layout.h — where an installed or built graspscope finds its
// plugins and data, relative to the running binary: no path of the build machine is compiled in.
#pragma once

#include <string>
#include <vector>

namespace graspscope::io {

/// Folders that may hold graspscope's plugins, in search order: $GRASPSCOPE_PLUGIN_DIR, then
/// for the executable and for the shared object holding this code (the Python module) each of
/// its ancestors A (up to five levels) as A/lib/graspscope and A/lib. That covers the build tree
/// (build/bin → build/lib), `cmake --install` and the .deb (P/bin → P/lib/graspscope), Debian's
/// dist-packages (P/lib/python3/dist-packages/graspscope → P/lib/graspscope) and a pip wheel
/// (site-packages/graspscope → site-packages/graspscope/lib/graspscope).
std::vector<std::string> pluginSearchPath();

/// The first existing `relative` file (e.g. "models/gsnet_small.pt") under $GRASPSCOPE_DATA_DIR
/// or an ancestor's share/graspscope (same ancestors as pluginSearchPath), or "" with the
/// places tried in `tried` (for the message).
std::string findDataFile(const std::string& relative, std::string* tried = nullptr);

}  // namespace graspscope::io
