// graspscope: io/formats/cloud_headers.h
#pragma once

#include <string>

namespace graspscope::io {

/// Checks a .pcd header (fields, sizes, types, counts, point count, data kind) and that the
/// file holds as many bytes as the header promises. PCL 1.13's reader crashes on some
/// malformed files instead of failing, so nothing reaches PCL unchecked.
/// Throws graspscope::Error naming the file and the first problem.
void validatePcdFile(const std::string& path);

/// Checks a .ply header (magic, format, a vertex element with x, y, z) and, for binary files,
/// that the vertex data is all there. Throws graspscope::Error.
void validatePlyFile(const std::string& path);

}  // namespace graspscope::io
