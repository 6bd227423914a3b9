// graspscope: viewer/ui/overlay_painter.cpp
#include "viewer/ui/overlay_painter.h"

#include <backends/imgui_impl_opengl3.h>
#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <string>

#include "viewer/ui/ui_helpers.h"

namespace graspscope::ui {
namespace {

/// The title with the values' unit: "height (m)".
std::string titleOf(const LegendSpec& legend) {
  return legend.unit.empty() ? legend.title : legend.title + " (" + legend.unit + ")";
}

/// A tick label rounded to the decimals the range's span needs (a quarter of the span shows),
/// so the three ticks read alike ("0.00 0.04 0.08", not "-0.0005928 0.03967 0.07932"); a value
/// that rounds to zero is written "0", never "-0.00".
std::string formatTick(float value, float span) {
  const double s = std::abs(static_cast<double>(span));
  const int decimals =
      s > 0 && std::isfinite(s) ? std::clamp(int(std::ceil(-std::log10(s / 4.0))), 0, 6) : 3;
  double v = value;
  if (std::abs(v) < 0.5 * std::pow(10.0, -decimals)) v = 0.0;
  char buf[48];
  if (std::abs(v) >= 1e6)
    std::snprintf(buf, sizeof buf, "%.3g", v);
  else
    std::snprintf(buf, sizeof buf, "%.*f", v == 0.0 ? 0 : decimals, v);
  return buf;
}

}  // namespace

OverlayPainter::OverlayPainter() {
  ImGuiContext* previous = ImGui::GetCurrentContext();
  context_ = ImGui::CreateContext();
  ImGui::SetCurrentContext(context_);
  ImGuiIO& io = ImGui::GetIO();
  io.IniFilename = nullptr;  // headless pictures must not depend on (or write) imgui.ini
  io.LogFilename = nullptr;
  ImGui::StyleColorsDark();
  ImGui::GetStyle().AntiAliasedLinesUseTex =
      false;  // as in the window: the atlas is sampled nearest
  ImGui_ImplOpenGL3_Init("#version 330 core");
  ImGui::SetCurrentContext(previous ? previous : context_);
}

OverlayPainter::~OverlayPainter() {
  ImGuiContext* previous = ImGui::GetCurrentContext();
  ImGui::SetCurrentContext(context_);
  ImGui_ImplOpenGL3_Shutdown();
  ImGui::DestroyContext(context_);
  if (previous != context_) ImGui::SetCurrentContext(previous);
}

void OverlayPainter::beginFrame(int width, int height, int textScale) {
  ImGui::SetCurrentContext(context_);
  ImGuiIO& io = ImGui::GetIO();
  const int scale = textScale > 0 ? textScale : std::max(1, (height + 899) / 900);
  if (scale != fontScale_) {
    // ProggyClean is a pixel font: rasterise it at an integer multiple, never blur it.
    io.Fonts->Clear();
    ImFontConfig cfg;
    cfg.SizePixels = 13.f * static_cast<float>(scale);
    io.Fonts->AddFontDefault(&cfg);
    if (fontScale_ != 0) {  // the first NewFrame builds the texture itself
      ImGui_ImplOpenGL3_DestroyFontsTexture();
      ImGui_ImplOpenGL3_CreateFontsTexture();
      nearestAtlas_ = 0;  // a new texture, even when GL hands out the old name again
    }
    fontScale_ = scale;
  }
  io.DisplaySize = ImVec2(static_cast<float>(width), static_cast<float>(height));
  io.DisplayFramebufferScale = ImVec2(1.f, 1.f);
  io.DeltaTime = 1.f / 60.f;      // fixed: the picture must not depend on wall-clock time
  newOpenGlFrame(nearestAtlas_);  // the window's panels sample the atlas the same way
  ImGui::NewFrame();
}

void OverlayPainter::endFrame() {
  ImGui::Render();
  ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
}

std::vector<PixelRect> OverlayPainter::layoutLegends(const std::vector<LegendSpec>& legends,
                                                     int width, int height,
                                                     const LegendLayout& layout) {
  if (legends.empty()) return {};
  ImGuiContext* previous = ImGui::GetCurrentContext();
  beginFrame(width, height, layout.textScale);
  std::vector<PixelRect> rects = place(legends, width, height, layout);
  ImGui::EndFrame();
  ImGui::SetCurrentContext(previous);
  return rects;
}

std::vector<PixelRect> OverlayPainter::drawLegends(const std::vector<LegendSpec>& legends,
                                                   int width, int height,
                                                   const LegendLayout& layout) {
  if (legends.empty()) return {};
  ImGuiContext* previous = ImGui::GetCurrentContext();
  beginFrame(width, height, layout.textScale);
  std::vector<PixelRect> rects = place(legends, width, height, layout);
  for (std::size_t i = 0; i < legends.size(); ++i)
    drawOne(legends[i], rects[i]);
  endFrame();
  ImGui::SetCurrentContext(previous);
  return rects;
}

std::vector<PixelRect> OverlayPainter::place(const std::vector<LegendSpec>& legends, int width,
                                             int height, const LegendLayout& layout) {
  const float s = static_cast<float>(fontScale_), pad = 8.f * s;
  // The bar: 30 % of the picture, or (in an area) the area's width less the panel's margins.
  const float span = layout.area ? layout.area->x1 - layout.area->x0 - 4 * pad - 2 * 8.f * s
                                 : 0.3f * static_cast<float>(width);
  barWidth_ = std::clamp(span, 100.f * s, 260.f * s);
  std::vector<PixelRect> rects;
  std::vector<ImVec2> sizes;
  float columnW = 0;  // a column's panels share one width: a tidy edge on both sides
  for (const auto& legend : legends) {
    sizes.push_back(panelSize(legend));
    columnW = std::max(columnW, sizes.back().x);
  }
  if (layout.area) {  // upwards from the area's bottom-left corner, a new column when full
    const PixelRect& a = *layout.area;
    float x = a.x0, y1 = a.y1;
    for (const ImVec2& size : sizes) {
      if (y1 - size.y < a.y0 && y1 < a.y1) {
        x += columnW + pad;
        y1 = a.y1;
      }
      rects.push_back({x, y1 - size.y, x + columnW, y1});
      y1 -= size.y + pad;
    }
    return rects;
  }
  float x = pad, y = pad;
  for (const ImVec2& size : sizes) {
    if (layout.placement == LegendPlacement::RightColumn) {
      const float x1 = static_cast<float>(width) - pad;
      rects.push_back({x1 - columnW, y, x1, y + size.y});
      y += size.y + pad;
    } else {
      const float y1 = static_cast<float>(height) - pad;
      rects.push_back({x, y1 - size.y, x + size.x, y1});
      x += size.x + pad;
    }
  }
  return rects;
}

namespace {

// Sizes shared by measuring and drawing, so a measured panel is the drawn one.
struct LegendMetrics {
  float s, pad, fontSize, row, swatch, barW, barH, arrow;
  LegendMetrics(int fontScale, float barWidth) {
    s = static_cast<float>(fontScale);
    pad = 8.f * s;
    fontSize = ImGui::GetFontSize();
    row = fontSize + 4.f * s;
    swatch = fontSize;
    barW = barWidth;
    barH = 10.f * s;
    arrow = barH * 0.8f;  // length of the "values beyond the range" arrow ends
  }
};

std::string categoryLabel(const LegendSpec& legend, std::size_t i) {
  return legend.categoryNames.size() == legend.categories.size()
             ? legend.categoryNames[i]
             : std::to_string(legend.categories[i]);
}

constexpr std::size_t kMaxCategoryRows = 16;

}  // namespace

ImVec2 OverlayPainter::panelSize(const LegendSpec& legend) const {
  const LegendMetrics m(fontScale_, barWidth_);
  float swatchW = 0;
  for (const auto& [label, colour] : legend.swatches)
    swatchW = std::max(swatchW, m.swatch + m.pad / 2 + ImGui::CalcTextSize(label.c_str()).x);
  const float swatchH = m.row * static_cast<float>(legend.swatches.size());
  const float titleW = ImGui::CalcTextSize(titleOf(legend).c_str()).x;
  if (legend.categories.empty())
    return ImVec2(std::max({m.barW + 2 * m.arrow, swatchW, titleW}) + 2 * m.pad,
                  m.fontSize * 2 + m.barH + 2 * m.pad + m.pad / 4 + swatchH);
  const std::size_t shown = std::min(legend.categories.size(), kMaxCategoryRows);
  float textW = std::max(titleW, swatchW);
  for (std::size_t i = 0; i < shown; ++i)
    textW = std::max(
        textW, m.swatch + m.pad / 2 + ImGui::CalcTextSize(categoryLabel(legend, i).c_str()).x);
  const bool more = legend.categories.size() > shown;
  return ImVec2(textW + 2 * m.pad,
                m.pad + m.row * static_cast<float>(shown + 1 + (more ? 1 : 0)) + swatchH);
}

void OverlayPainter::drawOne(const LegendSpec& legend, const PixelRect& rect) {
  ImDrawList* dl = ImGui::GetForegroundDrawList();
  const LegendMetrics m(fontScale_, barWidth_);
  const float s = m.s, pad = m.pad, fontSize = m.fontSize, row = m.row, swatch = m.swatch;
  const ImU32 text = IM_COL32(235, 235, 235, 255), panel = IM_COL32(20, 20, 24, 200);
  const Colormap& map = colormap(legend.colormap);
  // The legend shows the colours the points are drawn in, muted ones included.
  const auto shade = [&](const Eigen::Vector3f& c) {
    return toImColor(legend.muted > 0 ? mutedColor(c, legend.muted) : c);
  };
  const ImVec2 p0(rect.x0, rect.y0);
  const float bottom = rect.y1;
  dl->AddRectFilled(p0, ImVec2(rect.x1, bottom), panel, 4.f * s);
  dl->AddText(ImVec2(p0.x + pad, p0.y + pad / 2), text, titleOf(legend).c_str());

  if (legend.categories.empty()) {
    const float barW = m.barW, barH = m.barH, arrow = m.arrow;
    const float barY = p0.y + pad / 2 + fontSize + pad / 2, barX = p0.x + pad + arrow;
    const int segments = 64;
    for (int i = 0; i < segments; ++i) {
      const float a = static_cast<float>(i) / segments, b = static_cast<float>(i + 1) / segments;
      dl->AddRectFilledMultiColor(ImVec2(barX + a * barW, barY),
                                  ImVec2(barX + b * barW, barY + barH), shade(map.sample(a)),
                                  shade(map.sample(b)), shade(map.sample(b)), shade(map.sample(a)));
    }
    if (legend.clippedLow)
      dl->AddTriangleFilled(ImVec2(barX, barY), ImVec2(barX, barY + barH),
                            ImVec2(barX - arrow, barY + barH / 2), shade(map.sample(0.f)));
    if (legend.clippedHigh)
      dl->AddTriangleFilled(ImVec2(barX + barW, barY), ImVec2(barX + barW, barY + barH),
                            ImVec2(barX + barW + arrow, barY + barH / 2), shade(map.sample(1.f)));
    const float labelY = barY + barH + pad / 4;
    const float span = legend.range.max - legend.range.min;
    const std::string lo = formatTick(legend.range.min, span),
                      hi = formatTick(legend.range.max, span),
                      mid = formatTick(0.5f * (legend.range.min + legend.range.max), span);
    const float loW = ImGui::CalcTextSize(lo.c_str()).x, midW = ImGui::CalcTextSize(mid.c_str()).x,
                hiW = ImGui::CalcTextSize(hi.c_str()).x, gap = pad;
    dl->AddText(ImVec2(barX, labelY), text, lo.c_str());
    // Ticks never overlap: the middle one goes first when the bar is too short for three.
    const float midX = barX + 0.5f * (barW - midW);
    if (barX + loW + gap <= midX && midX + midW + gap <= barX + barW - hiW)
      dl->AddText(ImVec2(midX, labelY), text, mid.c_str());
    if (barX + loW + gap <= barX + barW - hiW)
      dl->AddText(ImVec2(barX + barW - hiW, labelY), text, hi.c_str());
    float y = labelY + fontSize + pad / 2;
    for (const auto& [label, colour] : legend.swatches) {
      dl->AddRectFilled(ImVec2(p0.x + pad, y), ImVec2(p0.x + pad + swatch, y + swatch),
                        toImColor(colour));
      dl->AddText(ImVec2(p0.x + pad + swatch + pad / 2, y), text, label.c_str());
      y += row;
    }
    return;
  }

  const std::size_t shown = std::min(legend.categories.size(), kMaxCategoryRows);
  const bool more = legend.categories.size() > shown;
  float y = p0.y + pad / 2 + row;
  for (std::size_t i = 0; i < shown; ++i, y += row) {
    dl->AddRectFilled(ImVec2(p0.x + pad, y), ImVec2(p0.x + pad + swatch, y + swatch),
                      shade(map.category(legend.categories[i])));
    dl->AddText(ImVec2(p0.x + pad + swatch + pad / 2, y), text, categoryLabel(legend, i).c_str());
  }
  if (more) {
    const std::string rest = "+" + std::to_string(legend.categories.size() - shown) + " more";
    dl->AddText(ImVec2(p0.x + pad, y), text, rest.c_str());
    y += row;
  }
  for (const auto& [label, colour] : legend.swatches) {
    dl->AddRectFilled(ImVec2(p0.x + pad, y), ImVec2(p0.x + pad + swatch, y + swatch),
                      toImColor(colour));
    dl->AddText(ImVec2(p0.x + pad + swatch + pad / 2, y), text, label.c_str());
    y += row;
  }
}

}  // namespace graspscope::ui
