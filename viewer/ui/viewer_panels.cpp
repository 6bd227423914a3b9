// graspscope: viewer/ui/viewer_panels.cpp — the main panel, the view and colour sections,
// the status line and the brush cursor.
#include "viewer/ui/viewer_panels.h"

#include <imgui.h>

#include <algorithm>
#include <cstdio>
#include <string>

#include "viewer/ui/ui_helpers.h"

namespace graspscope::ui {

namespace {

constexpr float kMargin = 8.f;
/// Height kept free under the left panel for the picture's legends (two at 1x).
constexpr float kLegendRoom = 130.f;
constexpr ImGuiWindowFlags kColumnFlags =
    ImGuiWindowFlags_AlwaysAutoResize | ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize;

/// The two side columns the panels live in: fixed width, as tall as their content, so at
/// 1280×720 every control shows without scrolling and the middle of the picture stays free.
float columnWidth(const ImGuiViewport* vp) {
  return std::clamp(vp->WorkSize.x * 0.28f, 330.f, 400.f);
}

/// Where the picture may put its legends, in framebuffer pixels: under the left panel when
/// two legends fit there, else the bottom of the middle between the columns.
PanelRect legendArea(const ImGuiViewport* vp, float leftBottom, float column) {
  const ImVec2 scale = ImGui::GetIO().DisplayFramebufferScale;
  const float sx = scale.x > 0 ? scale.x : 1.f, sy = scale.y > 0 ? scale.y : 1.f;
  const float x0 = vp->WorkPos.x, y0 = vp->WorkPos.y, w = vp->WorkSize.x, h = vp->WorkSize.y;
  PanelRect r{x0 + kMargin, leftBottom + kMargin,
              column,       y0 + h - kMargin - leftBottom - kMargin,
              "legends",    false};
  if (r.height < kLegendRoom - kMargin) {
    r.x = x0 + column + 2 * kMargin;
    r.width = std::max(100.f, w - 2 * column - 4 * kMargin);
    r.y = y0 + kMargin;
    r.height = h - 2 * kMargin;
  }
  return {r.x * sx, r.y * sy, r.width * sx, r.height * sy, "legends", false};
}

void drawStatusToast(const ViewerModel& m, const ImGuiViewport* vp, float column) {
  // Top middle: the legends own the bottom corners, and a message must not cover them.
  ImGui::SetNextWindowPos(ImVec2(vp->WorkPos.x + vp->WorkSize.x * 0.5f, vp->WorkPos.y + kMargin),
                          ImGuiCond_Always, ImVec2(0.5f, 0.f));
  ImGui::SetNextWindowBgAlpha(0.7f);
  ImGui::SetNextWindowSizeConstraints(
      ImVec2(0, 0),
      ImVec2(std::max(200.f, vp->WorkSize.x - 2 * column - 4 * kMargin), vp->WorkSize.y));
  ImGui::Begin("##status", nullptr,
               ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_AlwaysAutoResize |
                   ImGuiWindowFlags_NoInputs | ImGuiWindowFlags_NoFocusOnAppearing |
                   ImGuiWindowFlags_NoNav);
  ImGui::PushTextWrapPos(std::max(200.f, vp->WorkSize.x - 2 * column - 6 * kMargin));
  ImGui::TextUnformatted(m.status.c_str());
  ImGui::PopTextWrapPos();
  ImGui::End();
}

}  // namespace

void drawViewerPanels(ViewerModel& m) {
  if (m.poses) {
    drawPoseAnnotationPanels(m);
    return;
  }
  const ImGuiViewport* vp = ImGui::GetMainViewport();
  const float column = columnWidth(vp), maxH = vp->WorkSize.y - 2 * kMargin;
  const float top = vp->WorkPos.y + kMargin;
  float leftBottom = top;
  ImGui::SetNextWindowPos(ImVec2(vp->WorkPos.x + kMargin, top), ImGuiCond_Always);
  ImGui::SetNextWindowSizeConstraints(ImVec2(column, 0),
                                      ImVec2(column, std::max(200.f, maxH - kLegendRoom)));
  if (ImGui::Begin("graspscope", nullptr, kColumnFlags)) {
    ImGui::TextWrapped("%s", m.title.c_str());
    ImGui::TextDisabled("%zu points, %zu grasps, %.1f ms/frame", m.points, m.grasps,
                        static_cast<double>(m.frameMs));
    // Said while it happens: a moving frame may draw a subset, the still one never does.
    if (m.pointStride > 1) {
      ImGui::SameLine();
      ImGui::TextDisabled("(moving: 1/%zu)", m.pointStride);
    }
    if (ImGui::CollapsingHeader("View", ImGuiTreeNodeFlags_DefaultOpen)) drawViewSection(m);
    if (ImGui::CollapsingHeader("Colour", ImGuiTreeNodeFlags_DefaultOpen)) drawColourSection(m);
  }
  leftBottom = ImGui::GetWindowPos().y + ImGui::GetWindowSize().y;
  ImGui::End();
  m.legendArea = legendArea(vp, leftBottom, column);
  m.legendTextScale = 1;  // the panels' own font size: ProggyClean at 13 px

  // Right column: grasps and annotation on top, the inspector under them.
  const float right = vp->WorkPos.x + vp->WorkSize.x - kMargin;
  ImGui::SetNextWindowPos(ImVec2(right, top), ImGuiCond_Always, ImVec2(1.f, 0.f));
  // The inspector keeps at least a fifth of the height (its verdict buttons come first).
  ImGui::SetNextWindowSizeConstraints(ImVec2(column, 0), ImVec2(column, maxH * 0.8f));
  float rightBottom = top;
  if (ImGui::Begin("grasps", nullptr, kColumnFlags)) {
    if (ImGui::CollapsingHeader("Grasps", ImGuiTreeNodeFlags_DefaultOpen)) drawGraspSection(m);
    if (ImGui::CollapsingHeader("Annotate", ImGuiTreeNodeFlags_DefaultOpen))
      drawAnnotationSection(m);
  }
  rightBottom = ImGui::GetWindowPos().y + ImGui::GetWindowSize().y;
  ImGui::End();
  const float inspectorTop = rightBottom + kMargin;
  ImGui::SetNextWindowPos(ImVec2(right, inspectorTop), ImGuiCond_Always, ImVec2(1.f, 0.f));
  ImGui::SetNextWindowSizeConstraints(
      ImVec2(column, 0),
      ImVec2(column, std::max(80.f, vp->WorkPos.y + vp->WorkSize.y - kMargin - inspectorTop)));
  drawInspectorWindow(m, kColumnFlags);

  if (!m.status.empty()) drawStatusToast(m, vp, column);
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
  ImGui::SetNextItemWidth(150);
  ImGui::InputText("##viewpath", path, sizeof path);
  ImGui::SameLine();
  if (ImGui::Button("save view JSON")) m.requests.saveViewFile = std::string(path);
  recordItem(m, "save view JSON");
  helpMarker(
      "Camera, colours, grasp filters and the selection: `graspscope render INPUT --view "
      "FILE.json` draws "
      "this picture headless.");
  if (ImGui::Button("screenshot")) m.requests.screenshot = true;
  recordItem(m, "screenshot");

  if (m.dataset) {
    ImGui::Separator();
    int frame = m.frame;
    ImGui::SetNextItemWidth(140);
    if (ImGui::InputInt("frame", &frame, 1, 10, ImGuiInputTextFlags_EnterReturnsTrue) &&
        frame != m.frame)
      m.requests.frame = frame;
    ImGui::SameLine();
    ImGui::TextDisabled("of %d (N/P)", m.frameCount);
    ImGui::TextUnformatted("camera");
    for (const auto& cam : m.cameras) {
      ImGui::SameLine();
      if (ImGui::RadioButton(cam.c_str(), cam == m.camera) && cam != m.camera)
        m.requests.camera = cam;
      recordItem(m, ("camera " + cam).c_str());
    }
  }
}

void drawColourSection(ViewerModel& m) {
  PictureSettings& s = m.settings;
  // Two columns of choices: nine fields in five rows, so the section fits a 720 px window.
  if (ImGui::BeginTable("fields", 2, ImGuiTableFlags_SizingStretchSame)) {
    for (const FieldChoice& f : m.fields) {
      ImGui::TableNextColumn();
      ImGui::BeginDisabled(!f.available);
      if (ImGui::RadioButton(f.label.c_str(), m.resolvedColor == f.name)) s.color = f.name;
      ImGui::EndDisabled();
      if (!f.available && ImGui::IsItemHovered(ImGuiHoveredFlags_AllowWhenDisabled))
        ImGui::SetTooltip("%s", f.why.c_str());
    }
    ImGui::EndTable();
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
  recordItem(m, "legend");
  ImGui::SameLine();
  ImGui::Checkbox("hide background", &s.hideBackground);
}

}  // namespace graspscope::ui
