// graspscope: io/formats/mesh_files.h — object model files of the GraspNet layout.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "engine/geometry/mesh.h"

namespace graspscope::io {

/// Writes a Wavefront OBJ (v and f lines, 1-based indices) atomically.
void writeObj(const std::string& path, const Mesh& mesh, const std::string& comment = "");
/// Reads the v/f lines of an OBJ (polygons are fanned into triangles; texture and normal
/// indices are ignored). Throws graspscope::Error naming the line of a bad record.
Mesh readObj(const std::string& path);

/// Writes models/NNN/nontextured.ply as GraspNet uses it: a point cloud (vertices only, with
/// normals), binary little-endian float32.
void writeModelPly(const std::string& path, const std::vector<Eigen::Vector3f>& points,
                   const std::vector<Eigen::Vector3f>& normals);

}  // namespace graspscope::io
