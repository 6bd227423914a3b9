// graspscope: viewer/ui/overlay_painter.cpp
#include "viewer/ui/overlay_painter.h"

#include <backends/imgui_impl_opengl3.h>
#include <imgui.h>

#include <algorithm>
#include <cstdio>
#include <string>

namespace graspscope::ui {
namespace {

ImU32 toImColor(const Eigen::Vector3f& c) {
  const Rgb8 q = toRgb8(c);
  return IM_COL32(q.r, q.g, q.b, 255);
}

std::string formatValue(float v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.4g", static_cast<double>(v));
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

void OverlayPainter::beginFrame(int width, int height) {
  ImGui::SetCurrentContext(context_);
  ImGuiIO& io = ImGui::GetIO();
  const int scale = std::max(1, (height + 899) / 900);
  if (scale != fontScale_) {
    // ProggyClean is a pixel font: rasterise it at an integer multiple, never blur it.
    io.Fonts->Clear();
    ImFontConfig cfg;
    cfg.SizePixels = 13.f * static_cast<float>(scale);
    io.Fonts->AddFontDefault(&cfg);
    if (fontScale_ != 0) {  // the first NewFrame builds the texture itself
      ImGui_ImplOpenGL3_DestroyFontsTexture();
      ImGui_ImplOpenGL3_CreateFontsTexture();
    }
    fontScale_ = scale;
  }
  io.DisplaySize = ImVec2(static_cast<float>(width), static_cast<float>(height));
  io.DisplayFramebufferScale = ImVec2(1.f, 1.f);
  io.DeltaTime = 1.f / 60.f;  // fixed: the picture must not depend on wall-clock time
  ImGui_ImplOpenGL3_NewFrame();
  ImGui::NewFrame();
}

void OverlayPainter::endFrame() {
  ImGui::Render();
  ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
}

void OverlayPainter::drawLegends(const std::vector<LegendSpec>& legends, int width, int height) {
  if (legends.empty()) return;
  ImGuiContext* previous = ImGui::GetCurrentContext();
  beginFrame(width, height);
  const float pad = 8.f * static_cast<float>(fontScale_);
  float x = pad;
  for (const auto& legend : legends)
    x += drawOne(legend, x, static_cast<float>(height) - pad, width) + pad;
  endFrame();
  ImGui::SetCurrentContext(previous);
}

float OverlayPainter::drawOne(const LegendSpec& legend, float x, float bottom, int width) {
  ImDrawList* dl = ImGui::GetForegroundDrawList();
  const float s = static_cast<float>(fontScale_);
  const float pad = 8.f * s, fontSize = ImGui::GetFontSize(), row = fontSize + 4.f * s,
              swatch = fontSize;
  const ImU32 text = IM_COL32(235, 235, 235, 255), panel = IM_COL32(20, 20, 24, 200);
  const Colormap& map = colormap(legend.colormap);
  float swatchW = 0;
  for (const auto& [label, colour] : legend.swatches)
    swatchW = std::max(swatchW, swatch + pad / 2 + ImGui::CalcTextSize(label.c_str()).x);
  const float swatchH = row * static_cast<float>(legend.swatches.size());

  if (legend.categories.empty()) {
    const float barW = std::clamp(0.3f * static_cast<float>(width), 100.f * s, 260.f * s),
                barH = 10.f * s;
    const float arrow = barH * 0.8f;  // length of the "values beyond the range" arrow ends
    const float panelW = std::max(barW + 2 * arrow, swatchW) + 2 * pad;
    const float panelH = fontSize * 2 + barH + 2 * pad + pad / 4 + swatchH;
    const ImVec2 p0(x, bottom - panelH);
    dl->AddRectFilled(p0, ImVec2(p0.x + panelW, bottom), panel, 4.f * s);
    dl->AddText(ImVec2(p0.x + pad, p0.y + pad / 2), text, legend.title.c_str());
    const float barY = p0.y + pad / 2 + fontSize + pad / 2, barX = p0.x + pad + arrow;
    const int segments = 64;
    for (int i = 0; i < segments; ++i) {
      const float a = static_cast<float>(i) / segments, b = static_cast<float>(i + 1) / segments;
      dl->AddRectFilledMultiColor(ImVec2(barX + a * barW, barY),
                                  ImVec2(barX + b * barW, barY + barH), toImColor(map.sample(a)),
                                  toImColor(map.sample(b)), toImColor(map.sample(b)),
                                  toImColor(map.sample(a)));
    }
    if (legend.clippedLow)
      dl->AddTriangleFilled(ImVec2(barX, barY), ImVec2(barX, barY + barH),
                            ImVec2(barX - arrow, barY + barH / 2), toImColor(map.sample(0.f)));
    if (legend.clippedHigh)
      dl->AddTriangleFilled(ImVec2(barX + barW, barY), ImVec2(barX + barW, barY + barH),
                            ImVec2(barX + barW + arrow, barY + barH / 2),
                            toImColor(map.sample(1.f)));
    const float labelY = barY + barH + pad / 4;
    const std::string lo = formatValue(legend.range.min), hi = formatValue(legend.range.max),
                      mid = formatValue(0.5f * (legend.range.min + legend.range.max));
    dl->AddText(ImVec2(barX, labelY), text, lo.c_str());
    const float midW = ImGui::CalcTextSize(mid.c_str()).x, hiW = ImGui::CalcTextSize(hi.c_str()).x;
    dl->AddText(ImVec2(barX + 0.5f * (barW - midW), labelY), text, mid.c_str());
    dl->AddText(ImVec2(barX + barW - hiW, labelY), text, hi.c_str());
    float y = labelY + fontSize + pad / 2;
    for (const auto& [label, colour] : legend.swatches) {
      dl->AddRectFilled(ImVec2(p0.x + pad, y), ImVec2(p0.x + pad + swatch, y + swatch),
                        toImColor(colour));
      dl->AddText(ImVec2(p0.x + pad + swatch + pad / 2, y), text, label.c_str());
      y += row;
    }
    return panelW;
  }

  const std::size_t shown = std::min<std::size_t>(legend.categories.size(), 16);
  float textW = std::max(ImGui::CalcTextSize(legend.title.c_str()).x, swatchW);
  const bool named = legend.categoryNames.size() == legend.categories.size();
  const auto name = [&](std::size_t i) {
    return named ? legend.categoryNames[i] : std::to_string(legend.categories[i]);
  };
  for (std::size_t i = 0; i < shown; ++i)
    textW = std::max(textW, swatch + pad / 2 + ImGui::CalcTextSize(name(i).c_str()).x);
  const bool more = legend.categories.size() > shown;
  const float panelW = textW + 2 * pad;
  const float panelH = pad + row * static_cast<float>(shown + 1 + (more ? 1 : 0)) + swatchH;
  const ImVec2 p0(x, bottom - panelH);
  dl->AddRectFilled(p0, ImVec2(p0.x + panelW, bottom), panel, 4.f * s);
  dl->AddText(ImVec2(p0.x + pad, p0.y + pad / 2), text, legend.title.c_str());
  float y = p0.y + pad / 2 + row;
  for (std::size_t i = 0; i < shown; ++i, y += row) {
    dl->AddRectFilled(ImVec2(p0.x + pad, y), ImVec2(p0.x + pad + swatch, y + swatch),
                      toImColor(map.category(legend.categories[i])));
    dl->AddText(ImVec2(p0.x + pad + swatch + pad / 2, y), text, name(i).c_str());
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
  return panelW;
}

}  // namespace graspscope::ui
