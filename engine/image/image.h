// graspscope: engine/image/image.h
#pragma once

#include <cstdint>
#include <vector>

#include "engine/cloud/point_cloud.h"

namespace graspscope {

/// An 8-bit RGBA image, rows top to bottom (the PNG order, not OpenGL's).
struct ImageRgba8 {
  int width = 0, height = 0;
  std::vector<std::uint8_t> pixels;  ///< width·height·4 bytes.

  ImageRgba8() = default;
  ImageRgba8(int w, int h) : width(w), height(h), pixels(static_cast<std::size_t>(w) * h * 4, 0) {}
  const std::uint8_t* at(int x, int y) const {
    return &pixels[(static_cast<std::size_t>(y) * width + x) * 4];
  }
  std::uint8_t* at(int x, int y) { return &pixels[(static_cast<std::size_t>(y) * width + x) * 4]; }
  Rgb8 rgb(int x, int y) const {
    const auto* p = at(x, y);
    return {p[0], p[1], p[2]};
  }
};

}  // namespace graspscope
