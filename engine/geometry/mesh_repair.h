// graspscope: engine/geometry/mesh_repair.h — what a user's mesh needs before it is labelled:
// degenerate and repeated triangles out, coincident vertices welded, unused ones dropped, and a
// count of its parts and whether it is closed.
#pragma once

#include <cstddef>

#include "engine/geometry/mesh.h"

namespace graspscope {

/// What repairMesh did and found.
struct MeshRepairReport {
  std::size_t degenerate = 0;  ///< triangles with a repeated vertex or no area, removed
  std::size_t duplicates = 0;  ///< triangles over the same three vertices as another, removed
  std::size_t welded = 0;      ///< vertices merged into an earlier one at the same position
  std::size_t unused = 0;      ///< vertices no triangle uses, removed
  std::size_t components = 0;  ///< edge-connected parts of the repaired mesh
  bool watertight = false;     ///< isWatertight() of the repaired mesh
};

/// Repairs `mesh` in place (vertex order kept for the vertices that stay) and reports it.
MeshRepairReport repairMesh(Mesh& mesh);

/// Edge-connected parts of a mesh (triangles sharing a vertex count as connected).
std::size_t connectedComponents(const Mesh& mesh);

}  // namespace graspscope
