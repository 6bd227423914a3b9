// graspscope: viewer/ui/inspector_panel.cpp — what is under the cursor, the seed inspector
// and the grasp inspector with its verdict.
#include <imgui.h>

#include <cstring>

#include "engine/grasp/grasp_grid.h"
#include "viewer/ui/ui_helpers.h"
#include "viewer/ui/viewer_panels.h"

namespace graspscope::ui {
namespace {

void drawHover(const ViewerModel& m, bool compact) {
  if (!m.hover) {
    if (!compact) ImGui::TextDisabled("hover a point or a grasp; click to inspect it");
    return;
  }
  const HoverInfo& h = *m.hover;
  if (compact) {  // under a selection: one line, so the selection's buttons stay in view
    if (h.grasp)
      ImGui::TextDisabled("hover: grasp %zu", *h.grasp);
    else if (h.point)
      ImGui::TextDisabled("hover: point %zu", *h.point);
    return;
  }
  if (h.point) {
    ImGui::Text("point %zu  (%.4f, %.4f, %.4f) m", *h.point, static_cast<double>(h.position.x()),
                static_cast<double>(h.position.y()), static_cast<double>(h.position.z()));
    for (const auto& [name, value] : h.values)
      ImGui::BulletText("%s = %s", name.c_str(), formatNumber(value).c_str());
  }
  if (h.grasp) ImGui::Text("grasp row %zu under the cursor", *h.grasp);
}

void drawSeed(ViewerModel& m) {
  const SeedInspection& s = *m.seed;
  ImGui::Text("point %zu at (%.4f, %.4f, %.4f)", s.point, static_cast<double>(s.position.x()),
              static_cast<double>(s.position.y()), static_cast<double>(s.position.z()));
  const float size = 150.f;
  int clicked = -1;
  for (const auto* sphere :
       {s.groundTruth ? &*s.groundTruth : nullptr, s.predicted ? &*s.predicted : nullptr}) {
    if (!sphere) continue;
    ImGui::BeginGroup();
    ImGui::TextUnformatted(sphere->title.c_str());
    const int v = drawLandscapeSphere(*sphere, s.chosenView, m.cameraRotation, size);
    if (v >= 0) clicked = v;
    ImGui::EndGroup();
    ImGui::SameLine();
  }
  ImGui::NewLine();
  ImGui::TextWrapped("GT: %s", s.groundTruthNote.c_str());
  ImGui::TextWrapped("predicted: %s", s.predictedNote.c_str());
  if (clicked >= 0) m.requests.chooseView = clicked;
  int view = s.chosenView;
  ImGui::SetNextItemWidth(120);
  if (ImGui::InputInt("view", &view, 1, 10, ImGuiInputTextFlags_EnterReturnsTrue))
    m.requests.chooseView = view;
  if (s.groundTruth && s.chosenView >= 0 &&
      s.chosenView < static_cast<int>(s.groundTruth->values.size())) {
    ImGui::SameLine();
    ImGui::Text("GT view graspness %.3f",
                static_cast<double>(s.groundTruth->values[static_cast<std::size_t>(s.chosenView)]));
  }
  if (s.groundTruthTable) drawAngleDepthTable(*s.groundTruthTable);
  if (s.predictedTable) drawAngleDepthTable(*s.predictedTable);
}

void drawVerdictEditor(ViewerModel& m) {
  static std::size_t editing = ~std::size_t{0};
  static int reason = 0;
  static char note[512] = "";
  const GraspInspection& g = *m.grasp;
  const auto& current = m.annotation.current;
  if (editing != g.index) {  // a newly inspected grasp: start from its saved annotation
    editing = g.index;
    reason = current ? static_cast<int>(current->reason) : 0;
    std::snprintf(note, sizeof note, "%s", current ? current->note.c_str() : "");
  }
  const auto& reasons = allBadReasons();
  GraspAnnotation a;
  a.note = note;
  if (ImGui::Button("good (G)")) {
    a.verdict = GraspVerdict::Good;
    m.requests.annotateGrasp = a;
  }
  recordItem(m, "good (G)");
  ImGui::SameLine();
  if (ImGui::Button("bad (X)")) {
    a.verdict = GraspVerdict::Bad;
    a.reason = reasons[static_cast<std::size_t>(reason)];
    if (a.reason == BadReason::None) a.reason = BadReason::Other;
    m.requests.annotateGrasp = a;
  }
  recordItem(m, "bad (X)");
  ImGui::SameLine();
  ImGui::BeginDisabled(!current);
  if (ImGui::Button("clear")) m.requests.clearGraspAnnotation = true;
  ImGui::EndDisabled();
  ImGui::SameLine();
  ImGui::Text("verdict: %s", current ? graspVerdictKey(current->verdict) : "none");
  // Reason and note under the buttons: the buttons stay on screen in a short window.
  const char* preview = badReasonName(reasons[static_cast<std::size_t>(reason)]);
  ImGui::SetNextItemWidth(200);
  if (ImGui::BeginCombo("reason", preview)) {
    for (std::size_t i = 0; i < reasons.size(); ++i)
      if (ImGui::Selectable(badReasonName(reasons[i]), static_cast<int>(i) == reason))
        reason = static_cast<int>(i);
    ImGui::EndCombo();
  }
  ImGui::InputTextMultiline("note", note, sizeof note, ImVec2(-1, 40));
}

void drawGrasp(ViewerModel& m) {
  const GraspInspection& g = *m.grasp;
  const Grasp& q = g.grasp;
  // Two short lines instead of one wrapped one: a wrap must never split a value ("depth 40." /
  // "0 mm").
  ImGui::Text("grasp row %zu: score %.4f", g.index, q.score);
  ImGui::Text("width %.1f mm, depth %.1f mm, height %.1f mm", q.width * 1000, q.depth * 1000,
              q.height * 1000);
  // The verdict first: its buttons must be on screen however long the details below are.
  drawVerdictEditor(m);
  ImGui::Separator();
  ImGui::Text("centre (%.4f, %.4f, %.4f), object %d", q.translation.x(), q.translation.y(),
              q.translation.z(), static_cast<int>(q.objectId));
  const Eigen::Vector3d approach = q.rotation.col(0);
  ImGui::Text("approach (%.3f, %.3f, %.3f)", approach.x(), approach.y(), approach.z());
  ImGui::Text("%zu scene voxels between the fingers", g.pointsBetweenFingers.size());
  for (int p = 0; p < kGripperPartCount; ++p)
    ImGui::BulletText("%s: %zu voxels", gripperPartName(static_cast<GripperPart>(p)),
                      g.pointsInParts[static_cast<std::size_t>(p)].size());
  std::string section;
  for (const auto& [what, verdict] : g.verdicts) {
    if (what == "evaluation") {  // the evaluation's lines, under one heading
      if (section != what) {
        ImGui::Separator();
        ImGui::TextUnformatted("GraspNet evaluation (posed meshes)");
      }

      section = what;
      ImGui::TextWrapped("%s", verdict.c_str());
      continue;
    }
    ImGui::TextWrapped("%s: %s", what.c_str(), verdict.c_str());
  }
}

}  // namespace

void drawInspectorWindow(ViewerModel& m, int flags) {
  if (ImGui::Begin("inspector", nullptr, flags)) {
    const bool selected = m.seed || m.grasp;
    // The selection first, so its controls are in view at 1280x720; the hover under it.
    if (selected) {
      if (ImGui::SmallButton("clear selection (Esc)")) m.requests.clearSelection = true;
      ImGui::SameLine();
      drawHover(m, true);
    } else {
      drawHover(m, false);
    }
    if (m.seed) drawSeed(m);
    if (m.grasp) drawGrasp(m);
  }
  ImGui::End();
}

}  // namespace graspscope::ui
