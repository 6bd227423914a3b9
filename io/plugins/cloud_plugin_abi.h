// graspscope: io/plugins/cloud_plugin_abi.h — the one entry point each reader plugin exports.
#pragma once

#include <string>

#include "engine/cloud/point_cloud.h"

namespace graspscope::io::plugin {

/// Reads `path` into `cloud`; throws graspscope::Error. Plugins are built by the same
/// compiler in the same tree, so C++ types and exceptions cross the boundary safely.
using ReadCloudFn = void (*)(const std::string& path, PointCloud& cloud);

}  // namespace graspscope::io::plugin

#define GRASPSCOPE_PLUGIN_EXPORT extern "C" __attribute__((visibility("default")))
