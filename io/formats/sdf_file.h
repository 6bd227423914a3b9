// graspscope: io/formats/sdf_file.h — dex-net's textured.sdf (the file GraspNet-1Billion ships per
// model and graspnetAPI's evaluator reads for its contacts).
//
// Text: line 1 "nx ny nz", line 2 the origin "ox oy oz" (metres), line 3 the cell size (metres),
// then nx·ny·nz values, one per line, x fastest, then y, then z; negative inside.
#pragma once

#include <string>

#include "engine/geometry/sdf_grid.h"

namespace graspscope::io {

/// Reads a textured.sdf. Throws graspscope::Error naming the file and the problem: a header
/// that is not three positive sizes / three finite numbers / one positive cell size, a grid
/// over 2^28 cells, fewer or more values than the header promises, a value that is not a
/// finite number (NaN, inf, text).
SdfGrid readSdf(const std::string& path);

/// Writes `grid` in the same format, atomically. Each number is written as the shortest text
/// that reads back to the same double, so readSdf(writeSdf(g)) == g exactly.
void writeSdf(const std::string& path, const SdfGrid& grid);

}  // namespace graspscope::io
