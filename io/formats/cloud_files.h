// graspscope: io/formats/cloud_files.h
#pragma once

#include <string>

#include "engine/cloud/point_cloud.h"

namespace graspscope::io {

/// Reads a .ply point cloud through Open3D (binary or ASCII): positions, colours when
/// present, and every other per-vertex scalar property as a field (normals become
/// normal_x/y/z). Throws graspscope::Error naming the file.
PointCloud readPly(const std::string& path);

/// Reads a .pcd point cloud through PCL (ASCII, binary, binary_compressed): x/y/z, packed
/// rgb/rgba when present, and every other single-valued field (intensity, curvature, ...).
PointCloud readPcd(const std::string& path);

/// Reads an (N, 3) float32/float64 .npy array as positions.
PointCloud readNpyCloud(const std::string& path);

/// Writes a binary little-endian PLY with positions and (when present) colours.
void writePly(const std::string& path, const PointCloud& cloud);

}  // namespace graspscope::io
