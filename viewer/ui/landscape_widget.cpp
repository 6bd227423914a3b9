// graspscope: viewer/ui/landscape_widget.cpp — the seed inspector's view sphere and its
// 12 × 4 angle × depth table.
#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <numeric>

#include "engine/grasp/grasp_grid.h"
#include "viewer/ui/ui_helpers.h"
#include "viewer/ui/viewer_panels.h"

namespace graspscope::ui {

int drawLandscapeSphere(const LandscapeSphere& s, int chosen, const Eigen::Matrix3d& cameraRotation,
                        float size) {
  const ImVec2 p0 = ImGui::GetCursorScreenPos();
  ImGui::PushID(&s);
  ImGui::InvisibleButton("##sphere", ImVec2(size, size));
  const bool hovered = ImGui::IsItemHovered(), clicked = ImGui::IsItemClicked();
  ImGui::PopID();
  ImDrawList* dl = ImGui::GetWindowDrawList();
  const ImVec2 c(p0.x + size / 2, p0.y + size / 2);
  const float r = size * 0.42f, disc = std::max(2.f, size * 0.028f);
  dl->AddCircleFilled(c, r, IM_COL32(38, 38, 44, 255), 48);
  const Eigen::Matrix3f toCamera = cameraRotation.transpose().cast<float>();
  std::vector<Eigen::Vector3f> q(s.views.size());
  for (std::size_t i = 0; i < s.views.size(); ++i)
    q[i] = toCamera * s.views[i];
  // Far side first, so the near hemisphere (where the gripper would come from, seen from
  // this camera) is drawn on top.
  std::vector<std::size_t> order(q.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::sort(order.begin(), order.end(),
            [&](std::size_t a, std::size_t b) { return q[a].z() > q[b].z(); });
  const Colormap& map = colormap(ColormapId::GraspNet);
  const ImVec2 mouse = ImGui::GetIO().MousePos;
  int under = -1;
  float underD = disc * 1.6f;
  for (std::size_t i : order) {
    const ImVec2 p(c.x + r * q[i].x(), c.y + r * q[i].y());
    const bool front = q[i].z() <= 0.f;
    const float v = i < s.values.size() ? s.values[i] : 0.f;
    dl->AddCircleFilled(p, front ? disc : disc * 0.7f, toImColor(map.sample(v), front ? 1.f : 0.3f),
                        12);
    const int view = static_cast<int>(i);
    if (view == s.best) dl->AddCircle(p, disc + 2.f, IM_COL32(255, 255, 255, 255), 16, 1.5f);
    if (view == chosen) dl->AddCircle(p, disc + 4.f, IM_COL32(255, 220, 0, 255), 16, 2.f);
    const float d = std::hypot(mouse.x - p.x, mouse.y - p.y);
    if (front && d < underD) {
      underD = d;
      under = view;
    }
  }
  if (hovered && under >= 0)
    ImGui::SetTooltip("view %d: graspness %.3f%s", under,
                      static_cast<double>(s.values[static_cast<std::size_t>(under)]),
                      under == s.best ? " (best)" : "");
  return clicked ? under : -1;
}

void drawAngleDepthTable(const AngleDepthTable& t) {
  ImGui::TextUnformatted(t.title.c_str());
  ImGui::PushStyleColor(ImGuiCol_Text, ImGui::GetStyleColorVec4(ImGuiCol_TextDisabled));
  ImGui::TextWrapped(t.scoreIsFriction
                         ? "cells: mu (lower grips better, - = no grasp), width cm; X collides"
                         : "cells: score, width cm; X collides");
  ImGui::PopStyleColor();
  // Compact cells and short headers: the 12 x 4 table fits the inspector's column (330 px at
  // 1280 x 720) instead of being cut at its right edge.
  ImGui::PushStyleVar(ImGuiStyleVar_CellPadding, ImVec2(2.f, 1.f));
  const ImGuiTableFlags flags = ImGuiTableFlags_Borders | ImGuiTableFlags_SizingFixedFit;
  if (!ImGui::BeginTable(t.title.c_str(), kNumDepths + 1, flags)) {
    ImGui::PopStyleVar();
    return;
  }
  ImGui::TableSetupColumn("deg");
  for (int d = 0; d < kNumDepths; ++d) {
    char head[24];
    std::snprintf(head, sizeof head, "%.0f cm deep", depthOfBin(d) * 100);
    ImGui::TableSetupColumn(head);
  }
  ImGui::TableHeadersRow();
  const Colormap& map = colormap(ColormapId::GraspNet);
  for (int a = 0; a < kNumAngles; ++a) {
    ImGui::TableNextRow();
    ImGui::TableNextColumn();
    ImGui::Text("%3.0f", angleOfBin(a) * 180.0 / 3.14159265358979323846);
    for (int d = 0; d < kNumDepths; ++d) {
      ImGui::TableNextColumn();
      const std::size_t k = static_cast<std::size_t>(a * kNumDepths + d);
      const float score = t.score[k], width = t.width[k] * 100.f;
      const bool collides = t.hasCollision && t.collision[k];
      // Friction μ ∈ (0, 1]: 0.1 is the best grasp GraspNet labels, 1.0 the worst.
      const float quality =
          t.scoreIsFriction ? (score > 0 ? std::clamp(1.1f - score, 0.f, 1.f) : -1.f) : score;
      if (collides) {
        ImGui::TableSetBgColor(ImGuiTableBgTarget_CellBg, IM_COL32(90, 30, 30, 255));
      } else if (quality >= 0) {
        ImGui::TableSetBgColor(ImGuiTableBgTarget_CellBg,
                               toImColor(map.sample(std::clamp(quality, 0.f, 1.f)), 0.55f));
      }
      if (t.scoreIsFriction && score <= 0) {
        ImGui::TextDisabled("-");
      } else {
        ImGui::Text("%.2f %s%.1f", static_cast<double>(score), collides ? "X " : "",
                    static_cast<double>(width));
      }
    }
  }
  ImGui::EndTable();
  ImGui::PopStyleVar();
}

}  // namespace graspscope::ui
