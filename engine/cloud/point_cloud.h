// graspscope: engine/cloud/point_cloud.h
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "engine/geometry/oriented_box.h"
#include "engine/geometry/plane_fit.h"

namespace graspscope {

/// An 8-bit sRGB colour.
struct Rgb8 {
  std::uint8_t r = 0, g = 0, b = 0;
  friend bool operator==(const Rgb8&, const Rgb8&) = default;
};

/// A named value per point. Categorical fields (object ids, labels) are drawn with a discrete
/// palette instead of a continuous colormap.
struct ScalarField {
  std::string name;
  std::vector<float> values;
  bool categorical = false;
};

/// Axis-aligned bounds of a set of points.
struct Aabb {
  Eigen::Vector3f min = Eigen::Vector3f::Constant(0.f);
  Eigen::Vector3f max = Eigen::Vector3f::Constant(0.f);
  Eigen::Vector3f center() const { return 0.5f * (min + max); }
  Eigen::Vector3f extent() const { return max - min; }
};

/// How a cloud's own frame is oriented, so that views and "height" make sense without guessing.
struct CloudFrame {
  Eigen::Vector3f up{0.f, 0.f, 1.f};      ///< Direction that points away from the table/floor.
  Eigen::Vector3f front{0.f, -1.f, 0.f};  ///< Direction from the scene toward a natural viewer.
  std::optional<Plane> support;           ///< The table the scene stands on, when known.
  /// Camera frame of an RGB-D sensor (x right, y down, z forward): up is -y, the viewer at -z.
  static CloudFrame camera() { return {{0.f, -1.f, 0.f}, {0.f, 0.f, -1.f}, std::nullopt}; }
};

/// A point cloud as plain data: positions, optional colours and any number of scalar fields.
/// The engine's algorithms take this type; file formats convert to it in io/.
class PointCloud {
 public:
  std::vector<Eigen::Vector3f> positions;
  std::vector<Rgb8> colors;  ///< Empty, or one per position.
  CloudFrame frame;

  std::size_t size() const { return positions.size(); }
  bool empty() const { return positions.empty(); }
  bool hasColors() const { return !colors.empty(); }

  /// The field called `name`, or nullptr.
  const ScalarField* field(std::string_view name) const;
  /// Adds or replaces a field; throws graspscope::Error when its length is not size().
  void setField(ScalarField field);
  const std::vector<ScalarField>& fields() const { return fields_; }
  /// Names of all fields, in insertion order.
  std::vector<std::string> fieldNames() const;

  /// Tight bounds of all positions (zero box for an empty cloud).
  Aabb bounds() const;
  /// Bounds of the [lo, hi] quantiles per axis: frames far-away outliers out of a view.
  Aabb robustBounds(float lo = 0.01f, float hi = 0.99f) const;

  /// Bounds of the [lo, hi] quantiles along the frame's own axes (side, front, up): a box that
  /// sits flat on the table and ignores far-away outliers, for framing views.
  OrientedBox frameAlignedBounds(float lo = 0.01f, float hi = 0.99f) const;

  /// Keeps the points whose flag is true, in order, with their colours and fields.
  PointCloud select(const std::vector<bool>& keep) const;

 private:
  std::vector<ScalarField> fields_;
};

/// Index of the first point with a NaN or infinite coordinate, if any.
std::optional<std::size_t> firstNonFinitePoint(const PointCloud& cloud);

/// Throws graspscope::Error naming `source` when the cloud has non-finite coordinates.
void requireFinite(const PointCloud& cloud, const std::string& source);

/// Removes points with non-finite coordinates; returns how many were removed.
std::size_t dropNonFinite(PointCloud& cloud);

/// Adds the "height" field: signed distance above frame.support when the cloud has one,
/// else the distance along frame.up above the lowest point.
void addHeightField(PointCloud& cloud);

/// Finds the dominant plane of a sensor cloud (the table) and orients the frame by it: up =
/// plane normal toward the sensor, front = toward the sensor along the table. Leaves the frame
/// alone when there is no dominant plane. Returns whether a plane was found.
bool alignFrameToSupportPlane(PointCloud& cloud);

}  // namespace graspscope
