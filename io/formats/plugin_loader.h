// graspscope: io/formats/plugin_loader.h
#pragma once

#include <string>

namespace graspscope::io {

/// Looks up `symbol` in the graspscope plugin library `library` (e.g. "libgraspscope_ply.so"),
/// loading it on first use. Heavy readers (Open3D for PLY, PCL for PCD) live in plugins so
/// that a render that reads neither format does not pay ~140 ms of dynamic linking for them.
/// Searched in pluginSearchPath() (install_layout.h): relative to the binary, never a path of
/// the build machine.
/// Throws graspscope::Error with the places tried and dlerror().
void* pluginSymbol(const std::string& library, const char* symbol);

}  // namespace graspscope::io
