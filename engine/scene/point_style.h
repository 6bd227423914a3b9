// graspscope: engine/scene/point_style.h
#pragma once

#include <Eigen/Core>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "engine/cloud/point_cloud.h"
#include "engine/color/colormap.h"

namespace graspscope {

/// Where point colours come from.
enum class ColorSource { Rgb, Field, Uniform };

/// How a cloud is drawn. Plain data: the window edits it, the CLI fills it from flags, and the
/// renderer turns it into uniforms (never into re-uploaded geometry).
struct PointStyle {
  ColorSource source = ColorSource::Rgb;
  std::string field;  ///< With ColorSource::Field.
  ColormapId colormap = ColormapId::Viridis;
  std::optional<ValueRange> range;  ///< Fixed range; automatic (data min–max) when empty.
  float pointSize = 2.f;            ///< Sprite diameter in pixels.
  Rgb8 uniformColor{200, 200, 200};
  /// 0..1: every colour pushed towards light grey (mutedColor), so that grippers coloured by
  /// verdict stand out from the points under them. The legend shows the muted colours too.
  float muted = 0.f;
  /// Categorical colouring: points of id 0 (unlabelled) show their RGB as shaded grey instead
  /// of the palette's flat grey, so the objects stay visible around painted labels.
  bool zeroAsContext = false;
  /// The automatic range is ±max|value| instead of min–max, so 0 sits at the colormap's centre
  /// (signed differences on a diverging map). Last, so brace-initialised styles keep working.
  bool centredAtZero = false;
};

/// Where a picture's legends go: side by side from the bottom-left corner, or stacked down the
/// right edge from the top (a report frames its scene left of that column).
enum class LegendPlacement { BottomRow, RightColumn };

/// A rectangle in pixels, x right and y down from the top-left corner of the picture.
struct PixelRect {
  float x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  bool overlaps(const PixelRect& o) const {
    return x0 < o.x1 && o.x0 < x1 && y0 < o.y1 && o.y0 < y1;
  }
};

/// What a picture shows besides the geometry.
/// Where and how large a picture's legends are drawn.
struct LegendLayout {
  LegendPlacement placement = LegendPlacement::BottomRow;
  /// The window: the free part of the picture beside its panels. Legends stack upwards from
  /// its bottom-left corner, one per row, and their colour bars fill its width. Unset in
  /// headless pictures (the whole image is theirs).
  std::optional<PixelRect> area;
  /// Text scale (1, 2, ...); 0 derives it from the picture height (1x up to 900 px, ...). The
  /// window uses its UI's scale, so legends match the panels' text.
  int textScale = 0;
};

struct PictureStyle {
  PointStyle points;
  bool legend = true;  ///< Colour bar whenever points are coloured by a field.
  LegendPlacement legendPlacement = LegendPlacement::BottomRow;
  std::optional<PixelRect> legendArea;  ///< See LegendLayout::area.
  int legendTextScale = 0;              ///< See LegendLayout::textScale.
  Eigen::Vector3f background{0.11f, 0.11f, 0.13f};
};

/// The colour bar of a picture: field name, the colormap and its range, or the categories
/// present for categorical fields.
struct LegendSpec {
  std::string title;
  ColormapId colormap = ColormapId::Viridis;
  ValueRange range;
  std::vector<int> categories;  ///< Sorted ids present (categorical fields only).

  bool clippedLow = false;   ///< Some values lie below range.min (drawn as an arrow end).
  bool clippedHigh = false;  ///< Some values lie above range.max.
  /// Extra named colours shown under the bar ("collides" grippers, ...).
  std::vector<std::pair<std::string, Eigen::Vector3f>> swatches;
  std::vector<std::string> categoryNames;  ///< Shown instead of the ids when one per id.
  float muted = 0.f;  ///< The points' PointStyle::muted: swatches and bar drawn the same way.
  std::string unit;   ///< Of the values ("m"), written after the title; empty: none.
};

/// A style checked against a cloud: the field exists, the range is known.
struct ResolvedPointStyle {
  PointStyle style;
  const ScalarField* field = nullptr;  ///< Non-null with ColorSource::Field.
  ValueRange range;
  std::optional<LegendSpec> legend;  ///< Set when a legend applies (and is wanted).
};

/// A sprite size (pixels) that closes the gaps between n points spread over a
/// width×height picture: 2 for a full sensor frame, 3–4 for a sparse scene, at most 6.
float autoPointSize(std::size_t n, int width, int height);

/// Checks `style` against `cloud` and fills in the automatic parts. Throws graspscope::Error
/// (naming `source`) for an unknown field or RGB colouring of a cloud without colours.
ResolvedPointStyle resolvePointStyle(const PointCloud& cloud, const PictureStyle& style,
                                     const std::string& source);

}  // namespace graspscope
