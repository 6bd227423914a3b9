// graspscope: viewer/ui/ui_helpers.cpp
#include "viewer/ui/ui_helpers.h"

#include <backends/imgui_impl_opengl3.h>

#include <algorithm>
#include <cstdint>
#include <cstdio>

#include "viewer/render/gl_context.h"

namespace graspscope::ui {

void newOpenGlFrame(unsigned& nearestAtlas) {
  ImGui_ImplOpenGL3_NewFrame();
  const auto atlas =
      static_cast<unsigned>(reinterpret_cast<std::uintptr_t>(ImGui::GetIO().Fonts->TexID));
  if (atlas != nearestAtlas) {
    render::useNearestSampling(atlas);
    nearestAtlas = atlas;
  }
}

void recordItem(ViewerModel& model, const char* name) {
  const ImVec2 a = ImGui::GetItemRectMin(), b = ImGui::GetItemRectMax();
  model.buttons[name] = PanelRect{a.x, a.y, b.x - a.x, b.y - a.y, name, false};
}

void helpMarker(const char* text) {
  ImGui::SameLine();
  ImGui::TextDisabled("(?)");
  if (ImGui::IsItemHovered()) {
    ImGui::BeginTooltip();
    ImGui::PushTextWrapPos(ImGui::GetFontSize() * 30.f);
    ImGui::TextUnformatted(text);
    ImGui::PopTextWrapPos();
    ImGui::EndTooltip();
  }
}

std::string formatNumber(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%.4g", v);
  return text;
}

void drawHistogram(const Histogram& h, const std::string& colormapName) {
  if (h.counts.empty()) return;
  const Colormap& map = colormap(colormapFromName(colormapName).value_or(ColormapId::Viridis));
  const float width = std::max(120.f, ImGui::GetContentRegionAvail().x), height = 60.f;
  const ImVec2 p0 = ImGui::GetCursorScreenPos();
  ImGui::InvisibleButton("##histogram", ImVec2(width, height));
  ImDrawList* dl = ImGui::GetWindowDrawList();
  dl->AddRectFilled(p0, ImVec2(p0.x + width, p0.y + height), IM_COL32(30, 30, 34, 255));
  const std::uint32_t peak =
      std::max<std::uint32_t>(1, *std::max_element(h.counts.begin(), h.counts.end()));
  const float bar = width / static_cast<float>(h.counts.size());
  for (std::size_t i = 0; i < h.counts.size(); ++i) {
    // Square-root heights: a few huge bins (the table at graspness 0) would flatten the rest.
    const float t = std::sqrt(static_cast<float>(h.counts[i]) / static_cast<float>(peak));
    const float x = p0.x + bar * static_cast<float>(i);
    const float centre = (static_cast<float>(i) + 0.5f) / static_cast<float>(h.counts.size());
    dl->AddRectFilled(ImVec2(x, p0.y + height * (1.f - t)), ImVec2(x + bar - 1.f, p0.y + height),
                      toImColor(map.sample(centre)));
  }
  if (ImGui::IsItemHovered()) {
    const float u = (ImGui::GetIO().MousePos.x - p0.x) / width;
    const std::size_t i =
        std::min(h.counts.size() - 1, static_cast<std::size_t>(std::max(0.f, u) * h.counts.size()));
    const double span = double(h.range.max) - h.range.min,
                 lo = h.range.min + span * double(i) / h.counts.size();
    ImGui::SetTooltip("[%s, %s): %u points", formatNumber(lo).c_str(),
                      formatNumber(lo + span / h.counts.size()).c_str(), h.counts[i]);
  }
  ImGui::Text("%s", formatNumber(h.range.min).c_str());
  ImGui::SameLine(width - ImGui::CalcTextSize(formatNumber(h.range.max).c_str()).x);
  ImGui::Text("%s", formatNumber(h.range.max).c_str());
  if (h.below || h.above) ImGui::TextDisabled("%u below, %u above the range", h.below, h.above);
}

}  // namespace graspscope::ui
