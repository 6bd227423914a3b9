// graspscope: engine/synth/object_library.h — seeded GraspNet-sized object models for
// synthetic scenes, each with the ways it can rest on a table.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

#include "engine/core/random.h"
#include "engine/geometry/mesh.h"

namespace graspscope {

/// The kinds of object the library builds. Mug, Bottle, Banana and Hammer are composites of
/// the primitives in engine/synth/shapes.h; the kinds after Banana are built in
/// engine/synth/more_shapes.cpp. New kinds go at the end, so that existing ids keep their kind.
enum class ShapeKind {
  Box,
  Cylinder,
  Sphere,
  Capsule,
  Cone,
  Torus,
  Mug,
  Bottle,
  Banana,
  Wedge,      ///< right-triangle prism (door stop)
  HexPrism,   ///< hexagonal prism (pencil box, hex bar)
  Ellipsoid,  ///< soap bar, flat stone
  Bowl,       ///< thick-walled, open at the top
  Hammer,     ///< box head on an oval handle
  Disc,       ///< tin, puck or thick plate, wider than the gripper opens
  LBracket,   ///< L-shaped prism
};

/// Number of ShapeKind values (16); makeObjectLibrary cycles through them in declaration order.
inline constexpr int kShapeKindCount = static_cast<int>(ShapeKind::LBracket) + 1;

/// Lower-case name of a kind ("box", …, "hex_prism", …, "l_bracket"), used in model names.
const char* shapeKindName(ShapeKind kind);

/// One object model: a closed mesh in its own frame plus how it may be placed on a table.
struct ObjectModel {
  int id = 0;
  std::string name;  ///< kind and id, e.g. "box_003"
  ShapeKind kind = ShapeKind::Box;
  /// In metres, centred on its bounding box. A model is a union of closed, outward-oriented
  /// components (the mug's handle is a tube whose ends are buried in the body), so it is
  /// isWatertight() but composites may self-intersect where their components overlap.
  Mesh mesh;
  Eigen::Vector3f color = Eigen::Vector3f::Ones();  ///< linear RGB albedo in [0, 1]
  /// Rotations R such that R·mesh rests stably on the plane z = min z of R·mesh; at least one,
  /// and every one passes isStableRest. Only the rotation matters: a scene places the object
  /// by translating it onto its table.
  std::vector<Eigen::Matrix3f> restRotations;
};

/// A model of `kind` with random dimensions within GraspNet's object sizes: every largest
/// extent in 2–20 cm and, for all kinds, some extent small enough (at most 10 cm) for a
/// parallel gripper of 0.1 m opening. Draws only from `rng`, so results repeat exactly.
ObjectModel makeObjectModel(int id, ShapeKind kind, SplitMix64& rng);

/// `count` models with ids 0..count−1; model i has kind i mod kShapeKindCount, so any
/// kShapeKindCount consecutive ids cover every kind. Model i depends only on (seed, i), not on
/// `count`. Throws graspscope::Error for a negative count.
std::vector<ObjectModel> makeObjectLibrary(int count, std::uint64_t seed);

/// Whether `mesh` rotated by `rotation` rests stably on the plane through its lowest vertex.
/// The support set is every vertex within `tolerance` (metres) of the lowest z. The rest is
/// stable when the centre of mass (Mesh::centroid, uniform density) projected onto the table
/// lies inside the support set's 2D convex hull by at least a margin of tolerance / 4. A support
/// set no wider than `tolerance` is a point contact (a sphere's pole): stable when the centre
/// of mass is within `tolerance` of it horizontally. A support set along a line (a box on an
/// edge) is never stable. Assumes a closed mesh; it does not check that the rest is a local
/// minimum of potential energy beyond this static balance test.
bool isStableRest(const Mesh& mesh, const Eigen::Matrix3f& rotation, float tolerance = 1e-3f);

}  // namespace graspscope
