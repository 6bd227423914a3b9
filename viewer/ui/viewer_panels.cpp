// graspscope: viewer/ui/viewer_panels.cpp — the main panel, the view and colour sections,
// the status line and the brush cursor.
#include "viewer/ui/viewer_panels.h"

#include <imgui.h>

#include <cstdio>
#include <string>

#include "viewer/ui/ui_helpers.h"

namespace graspscope::ui {

void drawViewerPanels(ViewerModel& m) {
  const ImGuiViewport* vp = ImGui::GetMainViewport();
  ImGui::SetNextWindowPos(ImVec2(vp->WorkPos.x + 8, vp->WorkPos.y + 8), ImGuiCond_FirstUseEver);
  // Leave the bottom-left corner free: the picture's legends live there.
  ImGui::SetNextWindowSize(ImVec2(360, vp->WorkSize.y - 140.f), ImGuiCond_FirstUseEver);
  if (ImGui::Begin("graspscope")) {
    ImGui::TextWrapped("%s", m.title.c_str());
    ImGui::TextDisabled("%zu points, %zu grasps, %.1f ms/frame", m.points, m.grasps,
                        static_cast<double>(m.frameMs));
    if (ImGui::CollapsingHeader("View", ImGuiTreeNodeFlags_DefaultOpen)) drawViewSection(m);
    if (ImGui::CollapsingHeader("Colour", ImGuiTreeNodeFlags_DefaultOpen)) drawColourSection(m);
    if (ImGui::CollapsingHeader("Grasps", ImGuiTreeNodeFlags_DefaultOpen)) drawGraspSection(m);
    if (ImGui::CollapsingHeader("Annotate")) drawAnnotationSection(m);
  }
  ImGui::End();
  drawInspectorWindow(m);

  if (!m.status.empty()) {
    ImGui::SetNextWindowPos(
        ImVec2(vp->WorkPos.x + vp->WorkSize.x * 0.5f, vp->WorkPos.y + vp->WorkSize.y - 8),
        ImGuiCond_Always, ImVec2(0.5f, 1.f));
    ImGui::SetNextWindowBgAlpha(0.7f);
    ImGui::Begin("##status", nullptr,
                 ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_AlwaysAutoResize |
                     ImGuiWindowFlags_NoInputs | ImGuiWindowFlags_NoFocusOnAppearing |
                     ImGuiWindowFlags_NoNav);
    ImGui::TextUnformatted(m.status.c_str());
    ImGui::End();
  }
  if (m.tool == ClickTool::Paint && m.cursor && !ImGui::GetIO().WantCaptureMouse) {
    const Eigen::Vector3f c = labelColour(m.brushLabel);
    const float scale = ImGui::GetIO().DisplayFramebufferScale.x > 0
                            ? ImGui::GetIO().DisplayFramebufferScale.x
                            : 1.f;
    ImGui::GetForegroundDrawList()->AddCircle(ImVec2(static_cast<float>(m.cursor->x()) / scale,
                                                     static_cast<float>(m.cursor->y()) / scale),
                                              m.brushRadius / scale, toImColor(c), 48, 2.f);
  }
}

void drawViewSection(ViewerModel& m) {
  int nav = m.navigation == NavigationStyle::Arcball ? 1 : 0;
  ImGui::RadioButton("turntable", &nav, 0);
  ImGui::SameLine();
  ImGui::RadioButton("arcball", &nav, 1);
  m.navigation = nav ? NavigationStyle::Arcball : NavigationStyle::Turntable;
  ImGui::SameLine();
  if (ImGui::Checkbox("Z up", &m.zUp)) m.requests.orbitView = true;
  if (ImGui::Button("reset (R)")) m.requests.resetCamera = true;
  recordItem(m, "reset (R)");
  ImGui::SameLine();
  if (ImGui::Button("sensor (S)")) m.requests.sensorView = true;
  ImGui::SameLine();
  if (ImGui::Button("orbit")) m.requests.orbitView = true;
  ImGui::SameLine();
  if (ImGui::Button("bookmark")) m.requests.saveView = true;
  for (const auto& [name, view] : m.savedViews.views) {
    ImGui::SameLine();
    if (ImGui::SmallButton(name.c_str())) m.requests.restoreView = name;
  }
  static char path[512] = "view.json";
  ImGui::SetNextItemWidth(180);
  ImGui::InputText("##viewpath", path, sizeof path);
  ImGui::SameLine();
  if (ImGui::Button("save view JSON")) m.requests.saveViewFile = std::string(path);
  recordItem(m, "save view JSON");
  helpMarker(
      "Camera, colours, grasp filters and the selection: `graspscope render INPUT --view "
      "FILE.json` draws "
      "this picture headless.");
  ImGui::SameLine();
  if (ImGui::Button("screenshot")) m.requests.screenshot = true;

  if (m.dataset) {
    ImGui::Separator();
    int frame = m.frame;
    ImGui::SetNextItemWidth(140);
    if (ImGui::InputInt("frame", &frame, 1, 10, ImGuiInputTextFlags_EnterReturnsTrue) &&
        frame != m.frame)
      m.requests.frame = frame;
    ImGui::SameLine();
    ImGui::TextDisabled("of %d (N/P)", m.frameCount);
    for (const auto& cam : m.cameras) {
      ImGui::SameLine();
      if (ImGui::RadioButton(cam.c_str(), cam == m.camera) && cam != m.camera)
        m.requests.camera = cam;
    }
  }
}

void drawColourSection(ViewerModel& m) {
  PictureSettings& s = m.settings;
  for (const FieldChoice& f : m.fields) {
    ImGui::BeginDisabled(!f.available);
    if (ImGui::RadioButton(f.label.c_str(), m.resolvedColor == f.name)) s.color = f.name;
    ImGui::EndDisabled();
    if (!f.available && ImGui::IsItemHovered(ImGuiHoveredFlags_AllowWhenDisabled))
      ImGui::SetTooltip("%s", f.why.c_str());
  }
  if (m.resolvedColor == "rgb") {
    ImGui::Checkbox("hide background", &s.hideBackground);
    return;
  }
  static const char* maps[] = {"viridis", "turbo", "graspnet", "coolwarm", "gray", "categorical"};
  int current = 0;
  for (int i = 0; i < 6; ++i)
    if (s.colormap == maps[i]) current = i;
  ImGui::SetNextItemWidth(140);
  if (ImGui::Combo("colormap", &current, maps, 6)) s.colormap = maps[current];
  bool automatic = !s.range.has_value();
  if (ImGui::Checkbox("auto range", &automatic))
    s.range = automatic ? std::nullopt : std::optional(m.resolvedRange);
  if (s.range) {
    float r[2] = {s.range->min, s.range->max};
    const float span = m.dataRange ? std::max(1e-6f, m.dataRange->max - m.dataRange->min) : 1.f;
    ImGui::SetNextItemWidth(200);
    if (ImGui::DragFloat2("range", r, span / 400.f, 0, 0, "%.4g")) s.range = ValueRange{r[0], r[1]};
  }
  if (m.histogram) drawHistogram(*m.histogram, s.colormap);
  float size = s.pointSize;
  ImGui::SetNextItemWidth(140);
  if (ImGui::SliderFloat("point size", &size, 0.f, 12.f, size == 0 ? "auto" : "%.0f px"))
    s.pointSize = size;
  ImGui::Checkbox("legend", &s.legend);
  ImGui::SameLine();
  ImGui::Checkbox("hide background", &s.hideBackground);
}

}  // namespace graspscope::ui
