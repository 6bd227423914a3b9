// graspscope: viewer/ui/grasp_panel.cpp — grasp filters and the list of shown grasps.
#include <imgui.h>

#include "engine/eval/grasp_matching.h"
#include "engine/eval/verdict_category.h"
#include "viewer/ui/ui_helpers.h"
#include "viewer/ui/viewer_panels.h"

namespace graspscope::ui {
namespace {

/// Colour by score or verdict, and which verdicts to show ("failed because ...").
void drawVerdictControls(PictureSettings& s) {
  bool byVerdict = s.graspColor == "verdict";
  if (ImGui::Checkbox("colour by evaluation verdict", &byVerdict))
    s.graspColor = byVerdict ? "verdict" : "score";
  const auto& names = VerdictFilter::names();
  const std::string current = s.verdictFilter.empty() ? "evaluated" : s.verdictFilter;
  ImGui::SetNextItemWidth(200);
  if (ImGui::BeginCombo("show", current.c_str())) {
    for (const std::string& n : names)
      if (ImGui::Selectable(n.c_str(), n == current)) s.verdictFilter = n;
    ImGui::EndCombo();
  }
  helpMarker(
      "Which grasps of the evaluation to show: evaluated = the frame's top-50 that AP counts; "
      "failed, collision, empty, no-contact, no-force-closure = evaluated grasps that failed "
      "so; removed, nms, object-cap, top-k = grasps the evaluation dropped before judging");
}

/// With --compare: which run to draw, and colour by what happened between them.
void drawCompareControls(PictureSettings& s) {
  ImGui::TextUnformatted("runs:");
  for (const auto& [label, value] :
       {std::pair{"A", "a"}, std::pair{"B", "b"}, std::pair{"both", "both"}}) {
    ImGui::SameLine();
    if (ImGui::RadioButton(label, s.compareRun == value)) s.compareRun = value;
  }
  ImGui::SameLine();
  bool byChange = s.graspColor == "transition";
  if (ImGui::Checkbox("colour by what happened", &byChange))
    s.graspColor = byChange ? "transition" : "verdict";
  helpMarker(
      "A = --grasps, B = --compare. Each run's top-50 grasps are matched with the other's "
      "(same object, < 3 cm, < 30 deg): green succeeds in both, teal fixed (fails in A, "
      "succeeds in B), red broken, grey fails in both, orange only in A, blue only in B.");
}

}  // namespace

void drawGraspSection(ViewerModel& m) {
  if (!m.graspsNotice.empty()) {
    ImGui::PushStyleColor(ImGuiCol_Text, ImVec4(1.f, 0.75f, 0.3f, 1.f));
    ImGui::TextWrapped("%s", m.graspsNotice.c_str());
    ImGui::PopStyleColor();
  }
  if (m.grasps == 0) {
    if (m.graspsNotice.empty()) {
      ImGui::PushStyleColor(ImGuiCol_Text, ImGui::GetStyleColorVec4(ImGuiCol_TextDisabled));
      ImGui::TextWrapped("no grasps (--grasps G.npy or DUMP_DIR, or a bundle with grasps)");
      ImGui::PopStyleColor();
    }
    return;
  }
  PictureSettings& s = m.settings;
  // Only the steps that are on, each with its count.
  std::string steps = std::to_string(m.graspsInput) + " grasps";
  if (s.nms) steps += " -> " + std::to_string(m.graspsAfterNms) + " after NMS";
  if (s.collision && !s.showCollided)
    steps += " -> " + std::to_string(m.graspsAfterCollision) + " after the collision filter";
  steps += " -> " + std::to_string(m.graspList.size()) + " shown";
  ImGui::TextWrapped("%s", steps.c_str());
  ImGui::Checkbox("NMS", &s.nms);
  helpMarker("graspnetAPI grasp NMS: 0.03 m translation, 30 degrees rotation");
  ImGui::SameLine();
  ImGui::Checkbox("collision filter", &s.collision);
  ImGui::Checkbox("show collided", &s.showCollided);
  recordItem(m, "show collided");
  ImGui::SameLine();
  int top = static_cast<int>(s.top);
  ImGui::SetNextItemWidth(120);
  if (ImGui::SliderInt("top K", &top, 0, 200, top == 0 ? "all" : "%d"))
    s.top = static_cast<std::size_t>(top);
  bool threshold = s.minScore.has_value();
  if (ImGui::Checkbox("min score", &threshold))
    s.minScore = threshold ? std::optional(0.0) : std::nullopt;
  if (s.minScore) {
    float v = static_cast<float>(*s.minScore);
    ImGui::SameLine();
    ImGui::SetNextItemWidth(100);
    if (ImGui::SliderFloat("##minscore", &v, 0.f, 1.f, "%.2f")) s.minScore = v;
  }
  if (m.hasVerdicts) drawVerdictControls(s);
  if (m.comparing) drawCompareControls(s);
  const ImGuiTableFlags flags = ImGuiTableFlags_RowBg | ImGuiTableFlags_ScrollY |
                                ImGuiTableFlags_BordersInnerV | ImGuiTableFlags_SizingFixedFit;
  // Comparing, the annotation column gives way to the other run's verdict and the change (grasp
  // verdicts are not kept while two runs are shown).
  const int columns = (m.hasVerdicts ? 7 : 6) + (m.comparing ? 1 : 0);
  if (ImGui::BeginTable("grasps", columns, flags, ImVec2(0, 150))) {
    ImGui::TableSetupScrollFreeze(0, 1);
    for (const char* c : {"#", "row", "score", "width", "obj"})
      ImGui::TableSetupColumn(c);
    if (!m.comparing) ImGui::TableSetupColumn("verdict");
    if (m.hasVerdicts) ImGui::TableSetupColumn(m.comparing ? "this run" : "evaluation");
    if (m.comparing) {
      ImGui::TableSetupColumn("other run");
      ImGui::TableSetupColumn("change");
    }
    ImGui::TableHeadersRow();
    for (std::size_t k = 0; k < m.graspList.size(); ++k) {
      const GraspListEntry& e = m.graspList[k];
      ImGui::TableNextRow();
      ImGui::TableNextColumn();
      const bool selected = m.grasp && m.grasp->index == e.index;
      char label[32];
      std::snprintf(label, sizeof label, "%zu", k + 1);
      if (ImGui::Selectable(label, selected, ImGuiSelectableFlags_SpanAllColumns))
        m.requests.inspectGrasp = e.index;
      ImGui::TableNextColumn();
      if (e.run)
        ImGui::Text("%c %zu", e.run, e.runRow);
      else
        ImGui::Text("%zu", e.index);
      ImGui::TableNextColumn();
      ImGui::Text("%.3f", static_cast<double>(e.score));
      ImGui::TableNextColumn();
      ImGui::Text("%.1f cm", static_cast<double>(e.width) * 100);
      ImGui::TableNextColumn();
      ImGui::Text("%d", e.objectId);
      if (!m.comparing) {
        ImGui::TableNextColumn();
        if (e.flagged) ImGui::TextColored(ImVec4(1.f, 0.84f, 0.f, 1.f), "collides ");
        if (e.flagged && e.verdict != GraspVerdict::Unset) ImGui::SameLine();
        if (e.verdict == GraspVerdict::Good)
          ImGui::TextColored(ImVec4(0.4f, 0.9f, 0.4f, 1.f), "good");
        if (e.verdict == GraspVerdict::Bad)
          ImGui::TextColored(ImVec4(0.95f, 0.4f, 0.4f, 1.f), "bad");
      }
      if (m.hasVerdicts) {
        ImGui::TableNextColumn();
        const Eigen::Vector3f c = colormap(ColormapId::Verdict).category(e.evalCategory);
        ImGui::TextColored(ImVec4(c.x(), c.y(), c.z(), 1.f), "%s", e.evalName.c_str());
      }
      if (m.comparing) {
        ImGui::TableNextColumn();
        if (e.partnerCategory >= 0) {
          const Eigen::Vector3f c = colormap(ColormapId::Verdict).category(e.partnerCategory);
          ImGui::TextColored(ImVec4(c.x(), c.y(), c.z(), 1.f), "%s", e.partnerName.c_str());
        } else {
          ImGui::TextDisabled("%s", e.change ? "no match" : "");
        }
        ImGui::TableNextColumn();
        if (e.change) {
          const Eigen::Vector3f c = colormap(ColormapId::Transition).category(e.change);
          ImGui::TextColored(ImVec4(c.x(), c.y(), c.z(), 1.f), "%s",
                             graspChangeShortName(static_cast<GraspChange>(e.change)));
        }
      }
    }
    ImGui::EndTable();
  }
}

}  // namespace graspscope::ui
