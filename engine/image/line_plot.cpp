// graspscope: engine/image/line_plot.cpp
#include "engine/image/line_plot.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace graspscope {
namespace {

void put(ImageRgba8& img, int x, int y, const Eigen::Vector3f& c) {
  if (x < 0 || y < 0 || x >= img.width || y >= img.height) return;
  std::uint8_t* p = &img.pixels[(static_cast<std::size_t>(y) * img.width + x) * 4];
  p[0] = static_cast<std::uint8_t>(std::lround(255 * c.x()));
  p[1] = static_cast<std::uint8_t>(std::lround(255 * c.y()));
  p[2] = static_cast<std::uint8_t>(std::lround(255 * c.z()));
  p[3] = 255;
}

// A 2-pixel-wide line by stepping along its longer axis.
void line(ImageRgba8& img, double x0, double y0, double x1, double y1, const Eigen::Vector3f& c) {
  const int n = static_cast<int>(std::ceil(std::max(std::abs(x1 - x0), std::abs(y1 - y0)))) + 1;
  for (int i = 0; i <= n; ++i) {
    const double t = static_cast<double>(i) / n;
    const int x = static_cast<int>(std::lround(x0 + t * (x1 - x0)));
    const int y = static_cast<int>(std::lround(y0 + t * (y1 - y0)));
    put(img, x, y, c);
    put(img, x, y + 1, c);
  }
}

}  // namespace

ImageRgba8 plotLogSeries(const std::vector<PlotSeries>& series, int width, int height) {
  ImageRgba8 img(width, height);
  std::fill(img.pixels.begin(), img.pixels.end(), std::uint8_t{255});
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  std::size_t steps = 1;
  for (const auto& s : series) {
    steps = std::max(steps, s.values.size());
    for (double v : s.values)
      if (std::isfinite(v) && v > 0) {
        lo = std::min(lo, std::log10(v));
        hi = std::max(hi, std::log10(v));
      }
  }
  if (!std::isfinite(lo)) return img;
  lo = std::floor(lo);
  hi = std::max(std::ceil(hi), lo + 1);
  const int margin = 24;
  const double w = width - 2 * margin, h = height - 2 * margin;
  const auto px = [&](std::size_t i) {
    return margin + w * i / std::max<std::size_t>(1, steps - 1);
  };
  const auto py = [&](double v) { return margin + h * (hi - std::log10(v)) / (hi - lo); };
  const Eigen::Vector3f grid(0.85f, 0.85f, 0.85f), axis(0.3f, 0.3f, 0.3f);
  for (double e = lo; e <= hi + 1e-9; e += 1) {
    const double y = margin + h * (hi - e) / (hi - lo);
    line(img, margin, y, width - margin, y, grid);
  }
  line(img, margin, margin, margin, height - margin, axis);
  line(img, margin, height - margin, width - margin, height - margin, axis);
  for (const auto& s : series) {
    bool have = false;
    double x0 = 0, y0 = 0;
    for (std::size_t i = 0; i < s.values.size(); ++i) {
      const double v = s.values[i];
      if (!std::isfinite(v) || v <= 0) {
        have = false;
        continue;
      }
      const double x = px(i), y = py(v);
      if (have) line(img, x0, y0, x, y, s.color);
      x0 = x;
      y0 = y;
      have = true;
    }
  }
  return img;
}

}  // namespace graspscope
