// graspscope: viewer/ui/annotation_panel.cpp — brush, undo/redo, sidecar state and exports.
#include <imgui.h>

#include <algorithm>
#include <string>

#include "viewer/ui/ui_helpers.h"
#include "viewer/ui/viewer_panels.h"

namespace graspscope::ui {

void drawAnnotationSection(ViewerModel& m) {
  const AnnotationStatus& a = m.annotation;
  int tool = m.tool == ClickTool::Paint ? 1 : 0;
  ImGui::RadioButton("inspect", &tool, 0);
  ImGui::SameLine();
  ImGui::RadioButton("paint (B)", &tool, 1);
  if ((tool == 1) != (m.tool == ClickTool::Paint)) {
    m.tool = tool ? ClickTool::Paint : ClickTool::Inspect;
    if (m.tool == ClickTool::Paint) m.settings.color = "annotation";  // show what is painted
  }
  if (m.tool == ClickTool::Paint) {
    for (PointLabel l : {PointLabel::Graspable, PointLabel::NotGraspable, PointLabel::Ignore,
                         PointLabel::Unlabelled}) {
      ImGui::PushStyleColor(ImGuiCol_CheckMark, toImColor(labelColour(l)));
      if (ImGui::RadioButton(l == PointLabel::Unlabelled ? "erase" : pointLabelName(l),
                             m.brushLabel == l))
        m.brushLabel = l;
      ImGui::PopStyleColor();
      if (l != PointLabel::Unlabelled) ImGui::SameLine();
    }
    ImGui::SetNextItemWidth(160);
    ImGui::SliderFloat("brush radius", &m.brushRadius, 2.f, 80.f, "%.0f px");
    ImGui::TextDisabled("left drag paints (one undo step per stroke); shift/right drag pans");
  }
  ImGui::BeginDisabled(!a.canUndo);
  if (ImGui::Button("undo (Ctrl+Z)")) m.requests.undo = true;
  ImGui::EndDisabled();
  ImGui::SameLine();
  ImGui::BeginDisabled(!a.canRedo);
  if (ImGui::Button("redo (Ctrl+Y)")) m.requests.redo = true;
  ImGui::EndDisabled();
  ImGui::Text("%zu good, %zu bad grasps; %zu points painted", a.good, a.bad, a.paintedPoints);
  if (!a.sidecar.empty()) {
    // The path's end says which file; its start is elided to fit, never cut at the edge.
    const std::string head = a.saved ? "saved to " : "NOT SAVED: ";
    const float room = ImGui::GetContentRegionAvail().x;
    std::string path = a.sidecar;
    while (path.size() > 8 && ImGui::CalcTextSize((head + "..." + path).c_str()).x > room)
      path.erase(0, std::min<std::size_t>(4, path.size() - 8));
    const std::string line = head + (path.size() < a.sidecar.size() ? "..." : "") + path;
    if (a.saved)
      ImGui::TextDisabled("%s", line.c_str());
    else
      ImGui::TextColored(ImVec4(1.f, 0.45f, 0.4f, 1.f), "%s", line.c_str());
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", a.sidecar.c_str());
  }
  if (!a.lastError.empty()) {
    ImGui::PushStyleColor(ImGuiCol_Text, ImVec4(1.f, 0.45f, 0.4f, 1.f));
    ImGui::TextWrapped("%s", a.lastError.c_str());
    ImGui::PopStyleColor();
  }
  if (ImGui::Button("export accepted grasps")) m.requests.exportGrasps = true;
  ImGui::SameLine();
  if (ImGui::Button("export point labels")) m.requests.exportPointLabels = true;
  recordItem(m, "export point labels");
}

}  // namespace graspscope::ui
