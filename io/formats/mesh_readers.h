// graspscope: io/formats/mesh_readers.h — a user's object meshes as they come: OBJ, PLY (ASCII
// or binary, with faces) and STL (ASCII or binary), read into one Mesh.
#pragma once

#include <string>

#include "engine/geometry/mesh.h"

namespace graspscope::io {

/// Reads an .obj, .ply or .stl mesh (by extension, any case). Polygons are fanned into
/// triangles; STL's repeated corners are welded into shared vertices. Throws graspscope::Error
/// naming the file and the problem (an unknown extension, a PLY without faces, a truncated
/// file, an index out of range, a non-finite coordinate).
Mesh readMeshFile(const std::string& path);

/// PLY with a `face` element (vertex_indices or vertex_index lists); vertex x, y, z of any
/// numeric type. ASCII, binary little- and big-endian.
Mesh readPlyMesh(const std::string& path);
/// STL, ASCII ("solid … facet … vertex …") or binary (80-byte header, count, 50-byte facets).
Mesh readStl(const std::string& path);

}  // namespace graspscope::io
