// graspscope: engine/color/colormap.h
#pragma once

#include <Eigen/Core>
#include <array>
#include <optional>
#include <string_view>
#include <vector>

#include "engine/cloud/point_cloud.h"

namespace graspscope {

/// The colormaps graspscope ships. `GraspNet` is graspnetAPI's score colouring (s, 0, 1−s):
/// red = good, blue = bad. `Categorical` is a discrete palette for ids (0 = grey background).
/// `Verdict` is a discrete palette with fixed meanings: the ids of VerdictCategory
/// (engine/eval/verdict_category.h), greens for force closure, warm colours for failures.
/// `Friction` is GraspNet's colouring for friction mu (1−t, 0, t): red where little friction
/// closes a grasp (mu 0.1, the best), blue where it takes 1.0.
enum class ColormapId {
  Viridis,
  Turbo,
  GraspNet,
  Coolwarm,
  Gray,
  Categorical,
  Verdict,
  Friction,
  Transition  ///< ids of engine/eval/grasp_matching.h's GraspChange (compare's pictures)
};

/// A colormap as a 256-entry lookup table. The same table is uploaded to the GPU as a texture
/// and sampled here on the CPU for legends and tests, so the two cannot drift apart.
class Colormap {
 public:
  static constexpr int kSize = 256;

  ColormapId id() const { return id_; }
  std::string_view name() const { return name_; }
  bool categorical() const {
    return id_ == ColormapId::Categorical || id_ == ColormapId::Verdict ||
           id_ == ColormapId::Transition;
  }

  const std::array<Eigen::Vector3f, kSize>& table() const { return table_; }

  /// Continuous maps: t in [0, 1] (clamped), linear between table entries exactly like the
  /// GPU's GL_LINEAR fetch at texture coordinate (t·255 + 0.5) / 256.
  Eigen::Vector3f sample(float t) const;
  /// Categorical maps: the colour of integer id `value` (wraps around the table).
  Eigen::Vector3f category(int value) const;

  Colormap(ColormapId id, std::string_view name, const std::array<Eigen::Vector3f, kSize>& table)
      : id_(id), name_(name), table_(table) {}

 private:
  ColormapId id_;
  std::string_view name_;
  std::array<Eigen::Vector3f, kSize> table_;
};

/// The shared instance of a colormap.
const Colormap& colormap(ColormapId id);
/// Parses a name ("viridis", "turbo", "graspnet", "coolwarm", "gray", "categorical").
std::optional<ColormapId> colormapFromName(std::string_view name);
/// All names, for --help and error messages.
std::vector<std::string_view> colormapNames();

/// Rounds a linear [0, 1] colour to 8 bits the way the GPU writes an RGBA8 target.
Rgb8 toRgb8(const Eigen::Vector3f& c);

/// A colour pushed towards a light grey by `amount` (0 = unchanged, 1 = its light grey): the
/// points under verdict-coloured grippers are drawn muted so that the few verdict colours
/// stand out. Keeps the colour's brightness order, so a muted colormap still reads. The point
/// shader applies the same formula (shaders/points.vert.glsl), and the legend uses this one.
Eigen::Vector3f mutedColor(const Eigen::Vector3f& c, float amount);

/// Closed range of values a colormap spans.
struct ValueRange {
  float min = 0.f, max = 1.f;
  friend bool operator==(const ValueRange&, const ValueRange&) = default;
};

/// Min and max of the finite values ({0, 1} when there are none).
ValueRange finiteRange(const std::vector<float>& values);

}  // namespace graspscope
