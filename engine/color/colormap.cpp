// graspscope: engine/color/colormap.cpp
#include "engine/color/colormap.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace graspscope {
namespace {

using Table = std::array<Eigen::Vector3f, Colormap::kSize>;

// Polynomial fits of viridis (matplotlib's map; fit by Matt Zucker, CC0) and turbo (Google's
// published approximation): coefficients are numbers, evaluated into a table once.
Eigen::Vector3f viridisAt(double t) {
  static const double c[7][3] = {{0.2777273272234177, 0.005407344544966578, 0.3340998053353061},
                                 {0.1050930431085774, 1.404613529898575, 1.384590162594685},
                                 {-0.3308618287255563, 0.214847559468213, 0.09509516302823659},
                                 {-4.634230498983486, -5.799100973351585, -19.33244095627987},
                                 {6.228269936347081, 14.17993336680509, 56.69055260068105},
                                 {4.776384997670288, -13.74514537774601, -65.35303263337234},
                                 {-5.435455855934631, 4.645852612178535, 26.3124352495832}};
  Eigen::Vector3f out;
  for (int ch = 0; ch < 3; ++ch) {
    double v = 0;
    for (int k = 6; k >= 0; --k)
      v = v * t + c[k][ch];
    out[ch] = static_cast<float>(v);
  }
  return out;
}

Eigen::Vector3f turboAt(double t) {
  const double r =
      0.13572138 +
      t * (4.61539260 +
           t * (-42.66032258 + t * (132.13108234 + t * (-152.94239396 + t * 59.28637943))));
  const double g =
      0.09140261 +
      t * (2.19418839 + t * (4.84296658 + t * (-14.18503333 + t * (4.27729857 + t * 2.82956604))));
  const double b =
      0.10667330 +
      t * (12.64194608 +
           t * (-60.58204836 + t * (110.36276771 + t * (-89.90310912 + t * 27.34824973))));
  return {static_cast<float>(r), static_cast<float>(g), static_cast<float>(b)};
}

Eigen::Vector3f coolwarmAt(double t) {
  // Three anchors of Moreland's diverging map, interpolated linearly: blue, light grey, red.
  const Eigen::Vector3f lo(0.230f, 0.299f, 0.754f), mid(0.865f, 0.865f, 0.865f),
      hi(0.706f, 0.016f, 0.150f);
  const float s = static_cast<float>(t);
  return s < 0.5f ? lo + (mid - lo) * (2 * s) : mid + (hi - mid) * (2 * s - 1);
}

Eigen::Vector3f hsvToRgb(float h, float s, float v) {
  const float c = v * s, hp = h * 6.f, x = c * (1 - std::fabs(std::fmod(hp, 2.f) - 1));
  Eigen::Vector3f rgb = Eigen::Vector3f::Zero();
  const int sector = static_cast<int>(hp) % 6;
  const float table[6][3] = {{c, x, 0}, {x, c, 0}, {0, c, x}, {0, x, c}, {x, 0, c}, {c, 0, x}};
  for (int i = 0; i < 3; ++i)
    rgb[i] = table[sector][i] + (v - c);
  return rgb;
}

template <class F>
Table tabulate(F f) {
  Table t;
  for (int i = 0; i < Colormap::kSize; ++i) {
    t[i] = f(i / double(Colormap::kSize - 1)).cwiseMax(0.f).cwiseMin(1.f);
  }
  return t;
}

Table categoricalTable() {
  // Golden-ratio hue steps with alternating saturation/value give neighbouring ids distinct
  // colours; id 0 is background and stays grey.
  Table t;
  t[0] = Eigen::Vector3f(0.55f, 0.55f, 0.55f);
  for (int i = 1; i < Colormap::kSize; ++i) {
    const float h = std::fmod(0.05f + 0.61803398875f * static_cast<float>(i), 1.f);
    const float s = (i % 3 == 0) ? 0.55f : 0.80f;
    const float v = (i % 2 == 0) ? 0.80f : 0.95f;
    t[i] = hsvToRgb(h, s, v);
  }
  return t;
}

Table verdictTable() {
  Table t;
  t.fill(Eigen::Vector3f(0.6f, 0.6f, 0.6f));
  t[0] = {0.62f, 0.62f, 0.62f};  // removed: below top-K
  t[1] = {0.10f, 0.72f, 0.20f};  // force closure, mu <= 0.4
  t[2] = {0.62f, 0.86f, 0.12f};  // force closure, mu 0.6-0.8
  t[3] = {1.00f, 0.76f, 0.00f};  // force closure, mu 1.0-1.2
  t[4] = {0.90f, 0.08f, 0.08f};  // collision
  t[5] = {0.35f, 0.70f, 1.00f};  // empty
  t[6] = {0.60f, 0.30f, 0.85f};  // no contact
  t[7] = {1.00f, 0.35f, 0.72f};  // no force closure
  t[8] = {0.36f, 0.36f, 0.36f};  // removed: NMS
  t[9] = {0.58f, 0.46f, 0.34f};  // removed: per-object cap
  return t;
}

// What happened to a ranked grasp between two runs (GraspChange): green kept, teal fixed, red
// broken, grey failing in both, orange gone, blue new.
Table transitionTable() {
  Table t;
  t.fill(Eigen::Vector3f(0.6f, 0.6f, 0.6f));
  t[1] = {0.10f, 0.72f, 0.20f};  // success in both
  t[2] = {0.00f, 0.85f, 0.80f};  // fixed: a failure in A, a success in B
  t[3] = {0.90f, 0.08f, 0.08f};  // broken: a success in A, a failure in B
  t[4] = {0.50f, 0.50f, 0.54f};  // a failure in both
  t[5] = {1.00f, 0.58f, 0.08f};  // only in A (gone)
  t[6] = {0.30f, 0.50f, 1.00f};  // only in B (new)
  return t;
}

struct Entry {
  ColormapId id;
  std::string_view name;
};
constexpr Entry kEntries[] = {{ColormapId::Viridis, "viridis"},
                              {ColormapId::Turbo, "turbo"},
                              {ColormapId::GraspNet, "graspnet"},
                              {ColormapId::Coolwarm, "coolwarm"},
                              {ColormapId::Gray, "gray"},
                              {ColormapId::Categorical, "categorical"},
                              {ColormapId::Verdict, "verdict"},
                              {ColormapId::Friction, "friction"},
                              {ColormapId::Transition, "transition"}};

}  // namespace

Eigen::Vector3f Colormap::sample(float t) const {
  if (!(t >= 0.f)) t = 0.f;  // also catches NaN
  t = std::min(t, 1.f);
  const float x = t * (kSize - 1);
  const int i = std::min(static_cast<int>(x), kSize - 2);
  const float a = x - static_cast<float>(i);
  return table_[i] * (1.f - a) + table_[i + 1] * a;
}

Eigen::Vector3f Colormap::category(int value) const {
  const int i = ((value % kSize) + kSize) % kSize;
  return table_[i];
}

const Colormap& colormap(ColormapId id) {
  static const Colormap maps[] = {
      {ColormapId::Viridis, "viridis", tabulate(viridisAt)},
      {ColormapId::Turbo, "turbo", tabulate(turboAt)},
      {ColormapId::GraspNet, "graspnet",
       tabulate([](double s) { return Eigen::Vector3f(float(s), 0.f, float(1 - s)); })},
      {ColormapId::Coolwarm, "coolwarm", tabulate(coolwarmAt)},
      {ColormapId::Gray, "gray",
       tabulate([](double s) { return Eigen::Vector3f::Constant(float(s)); })},
      {ColormapId::Categorical, "categorical", categoricalTable()},
      {ColormapId::Verdict, "verdict", verdictTable()},
      {ColormapId::Friction, "friction",
       tabulate([](double s) { return Eigen::Vector3f(float(1 - s), 0.f, float(s)); })},
      {ColormapId::Transition, "transition", transitionTable()},
  };
  return maps[static_cast<int>(id)];
}

std::optional<ColormapId> colormapFromName(std::string_view name) {
  for (const auto& e : kEntries)
    if (e.name == name) return e.id;
  if (name == "graspnet-rb" || name == "red-blue") return ColormapId::GraspNet;
  if (name == "grey") return ColormapId::Gray;
  return std::nullopt;
}

std::vector<std::string_view> colormapNames() {
  std::vector<std::string_view> names;
  for (const auto& e : kEntries)
    names.push_back(e.name);
  return names;
}

Rgb8 toRgb8(const Eigen::Vector3f& c) {
  const auto q = [](float v) {
    return static_cast<std::uint8_t>(std::lround(std::clamp(v, 0.f, 1.f) * 255.f));
  };
  return {q(c.x()), q(c.y()), q(c.z())};
}

Eigen::Vector3f mutedColor(const Eigen::Vector3f& c, float amount) {
  const float a = std::clamp(amount, 0.f, 1.f);
  // Rec. 601 luma, then a lift towards white: grey-ish and lighter, brightness order kept.
  const float luma = 0.299f * c.x() + 0.587f * c.y() + 0.114f * c.z();
  const Eigen::Vector3f grey = c + a * (Eigen::Vector3f::Constant(luma) - c);
  return grey + (0.45f * a) * (Eigen::Vector3f::Ones() - grey);
}

ValueRange finiteRange(const std::vector<float>& values) {
  float lo = std::numeric_limits<float>::infinity(), hi = -lo;
  for (float v : values) {
    if (!std::isfinite(v)) continue;
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
  if (!(lo <= hi)) return {0.f, 1.f};
  return {lo, hi};
}

}  // namespace graspscope
