// graspscope: viewer/ui/pose_annotation_panel.cpp — annotate-scene's panel: the searchable
// model list, the posed objects, snap, undo/redo, refine and "write scene".
#include <imgui.h>

#include <algorithm>
#include <string>

#include "viewer/ui/ui_helpers.h"
#include "viewer/ui/viewer_panels.h"

namespace graspscope::ui {

void drawPoseAnnotationPanels(ViewerModel& m) {
  PoseAnnotationModel& p = *m.poses;
  const ImGuiViewport* vp = ImGui::GetMainViewport();
  const float column = std::clamp(vp->WorkSize.x * 0.28f, 330.f, 400.f), margin = 8.f;
  ImGui::SetNextWindowPos(ImVec2(vp->WorkPos.x + margin, vp->WorkPos.y + margin), ImGuiCond_Always);
  ImGui::SetNextWindowSizeConstraints(ImVec2(column, 0),
                                      ImVec2(column, vp->WorkSize.y - 2 * margin));
  if (ImGui::Begin("annotate scene", nullptr,
                   ImGuiWindowFlags_AlwaysAutoResize | ImGuiWindowFlags_NoMove |
                       ImGuiWindowFlags_NoResize)) {
    ImGui::TextWrapped("%s", m.title.c_str());
    ImGui::TextDisabled("frame %d of %d (N/P)", m.frame, m.frameCount);
    ImGui::Separator();
    ImGui::TextUnformatted("Add a model");
    char filter[128] = {};
    p.filter.copy(filter, sizeof filter - 1);
    ImGui::SetNextItemWidth(-1);
    if (ImGui::InputTextWithHint("##filter", "search models by name or id", filter, sizeof filter))
      p.filter = filter;
    recordItem(m, "model filter");
    if (ImGui::BeginListBox("##models", ImVec2(-1, 6 * ImGui::GetTextLineHeightWithSpacing()))) {
      for (const auto& [id, name] : p.models) {
        char label[160];
        std::snprintf(label, sizeof label, "%03d  %s", id, name.c_str());
        if (ImGui::Selectable(label, p.chosenModel == id)) p.choose = p.chosenModel == id ? -1 : id;
        recordItem(m, ("model " + std::to_string(id)).c_str());
      }
      ImGui::EndListBox();
    }
    ImGui::TextDisabled(p.chosenModel >= 0 ? "click the table to drop model %03d"
                                           : "choose a model, then click the table",
                        p.chosenModel);
    ImGui::Separator();
    ImGui::TextUnformatted("Objects");
    for (int i = 0; i < static_cast<int>(p.objects.size()); ++i) {
      if (ImGui::Selectable(p.objects[static_cast<std::size_t>(i)].c_str(), p.selected == i))
        p.select = i;
      recordItem(m, ("object " + std::to_string(i)).c_str());
    }
    if (p.objects.empty()) ImGui::TextDisabled("none yet");
    ImGui::PushStyleColor(ImGuiCol_Text, ImGui::GetStyleColorVec4(ImGuiCol_TextDisabled));
    ImGui::TextWrapped(
        "drag: slide on the table; Shift+drag: turn about its normal; Ctrl+drag: turn "
        "freely; right drag: orbit; "
        "wheel: zoom; Tab: next object; R: the camera's own view");
    ImGui::PopStyleColor();
    ImGui::BeginDisabled(p.selected < 0);
    if (ImGui::Button("snap (Space)")) p.snap = true;
    recordItem(m, "snap");
    ImGui::SameLine();
    if (ImGui::Button("remove (Del)")) p.remove = true;
    recordItem(m, "remove");
    ImGui::EndDisabled();
    if (!p.lastSnap.empty()) ImGui::TextWrapped("%s", p.lastSnap.c_str());
    ImGui::BeginDisabled(!p.canUndo);
    if (ImGui::Button("undo (Ctrl+Z)")) p.undo = true;
    recordItem(m, "undo");
    ImGui::EndDisabled();
    ImGui::SameLine();
    ImGui::BeginDisabled(!p.canRedo);
    if (ImGui::Button("redo (Ctrl+Y)")) p.redo = true;
    recordItem(m, "redo");
    ImGui::EndDisabled();
    bool refine = p.refineFrame;
    if (ImGui::Checkbox("edits refine this frame only", &refine)) p.setRefineFrame = refine;
    recordItem(m, "refine frame");
    if (!p.issues.empty()) {
      ImGui::Separator();
      ImGui::TextUnformatted("Flagged");
      for (const auto& issue : p.issues)
        ImGui::TextColored(ImVec4(1.f, 0.55f, 0.3f, 1.f), "%s", issue.c_str());
    }
    ImGui::Separator();
    if (ImGui::Button("write scene (Ctrl+S)")) p.writeScene = true;
    recordItem(m, "write scene");
    ImGui::PushStyleColor(ImGuiCol_Text, ImGui::GetStyleColorVec4(ImGuiCol_TextDisabled));
    ImGui::TextWrapped("autosaved to %s", p.document.c_str());
    ImGui::PopStyleColor();
  }
  ImGui::End();
  if (!m.status.empty()) {
    ImGui::SetNextWindowPos(ImVec2(vp->WorkPos.x + vp->WorkSize.x * 0.5f, vp->WorkPos.y + margin),
                            ImGuiCond_Always, ImVec2(0.5f, 0.f));
    ImGui::SetNextWindowBgAlpha(0.7f);
    ImGui::Begin("##status", nullptr,
                 ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_AlwaysAutoResize |
                     ImGuiWindowFlags_NoInputs | ImGuiWindowFlags_NoFocusOnAppearing |
                     ImGuiWindowFlags_NoNav);
    ImGui::PushTextWrapPos(std::max(200.f, vp->WorkSize.x - 2 * column - 6 * margin));
    ImGui::TextUnformatted(m.status.c_str());
    ImGui::PopTextWrapPos();
    ImGui::End();
  }
}

}  // namespace graspscope::ui
