// graspscope: engine/scene/overlay_style.h — overlays drawn over a scene: a view landscape's
// discs (coloured point sprites) and a single-coloured mesh (the best-view arrow).
#pragma once

#include <Eigen/Core>
#include <optional>
#include <vector>

#include "engine/geometry/mesh.h"
#include "engine/scene/point_style.h"

namespace graspscope {

/// Points with one scalar each, drawn as sprites through a colormap.
struct OverlayPoints {
  std::vector<Eigen::Vector3f> positions;
  std::vector<float> values;
};

/// An overlay mesh in its own colour (an explanation's contacts, normals and cones).
struct OverlayMesh {
  Mesh mesh;
  Eigen::Vector3f color{0.9f, 0.9f, 0.9f};
};

/// How overlays look. With the categorical colormap, values are palette ids.

struct ResolvedOverlayStyle {
  ColormapId colormap = ColormapId::Turbo;
  ValueRange range{0.f, 1.f};
  float pointSize = 10.f;
  Eigen::Vector3f meshColor{0.95f, 0.95f, 0.95f};
  std::optional<LegendSpec> legend;
};

/// An arrow from `tail` to `tip` as a closed mesh: a shaft of `radius` and a cone head.
Mesh makeArrowMesh(const Eigen::Vector3f& tail, const Eigen::Vector3f& tip, float radius,
                   int segments = 24);

/// A cone with its apex at `apex`, opening along `axis` (any length; normalised) to a base of
/// `halfAngle` radians at `height` metres: a friction cone.
Mesh makeConeMesh(const Eigen::Vector3f& apex, const Eigen::Vector3f& axis, float halfAngle,
                  float height, int segments = 32);
/// A sphere of `radius` around `center` (a contact point).
Mesh makeSphereMesh(const Eigen::Vector3f& center, float radius, int rings = 10, int segments = 16);

}  // namespace graspscope
