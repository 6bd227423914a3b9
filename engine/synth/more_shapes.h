// graspscope: engine/synth/more_shapes.h — random models of the object library's kinds after
// Banana (wedge … L-bracket), each with the rotations it rests in, and the helpers that every
// random model of the library shares. Internal to engine/synth: callers use makeObjectModel.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "engine/core/random.h"
#include "engine/geometry/mesh.h"
#include "engine/synth/shapes.h"

namespace graspscope::synth {

/// Every library model uses the default density; rests that put a lathe facet down rely on it.
inline constexpr Tessellation kLibraryTess{};

/// Uniform in [lo, hi) from one draw of `rng`.
float uniformIn(SplitMix64& rng, float lo, float hi);
/// A rotation that puts outward direction `n` (not +z) straight down.
Eigen::Matrix3f facingDown(const Eigen::Vector3f& n);
/// Half a turn about x: the face that was up faces the table.
Eigen::Matrix3f flipAboutX();
/// Outward normal of the side facet between the first two vertices of every ring of a lathe
/// of kLibraryTess: lying with that facet down puts a flat strip on the table instead of a
/// knife edge.
Eigen::Vector3f firstSideFacet();

/// A random mesh before re-centring and its rests (see ObjectModel::restRotations).
struct RestingShape {
  Mesh mesh;
  std::vector<Eigen::Matrix3f> rests;
};

/// Each builder draws only from `rng` and stays within GraspNet's object sizes (largest extent
/// 2–20 cm, smallest 2–10 cm so a 0.1 m gripper closes on it); every mesh is a union of
/// closed, outward-oriented components.
/// A door-stop wedge: a right-triangle prism, resting on any of its five faces.
RestingShape makeRandomWedge(SplitMix64& rng);
/// A hexagonal prism (pencil box, hex bar), standing on an end or lying on a flat.
RestingShape makeRandomHexPrism(SplitMix64& rng);
/// A soap bar or flat stone: an ellipsoid lying on the pole of its shortest axis.
RestingShape makeRandomEllipsoid(SplitMix64& rng);
/// A thick-walled bowl open at the top, standing on its foot or upside down on its rim.
RestingShape makeRandomBowl(SplitMix64& rng);
/// A hammer: a box head on an oval handle, lying on either side of the head.
RestingShape makeRandomHammer(SplitMix64& rng);
/// A tin, puck or thick plate: a flat disc with a chamfered foot, either face down.
RestingShape makeRandomDisc(SplitMix64& rng);
/// An L-shaped bracket: lying flat on either face or standing on either leg's outer face.
RestingShape makeRandomLBracket(SplitMix64& rng);

}  // namespace graspscope::synth
