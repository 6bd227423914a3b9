// graspscope: viewer/window/imgui_frontend.cpp
#include "viewer/window/imgui_frontend.h"

#include <GLFW/glfw3.h>
#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_opengl3.h>
#include <imgui.h>
#include <imgui_internal.h>

#include <cstdint>

#include "viewer/ui/ui_helpers.h"

namespace graspscope::ui {

ImGuiFrontend::ImGuiFrontend(GLFWwindow* window) : window_(window) {
  context_ = ImGui::CreateContext();
  ImGui::SetCurrentContext(context_);
  ImGuiIO& io = ImGui::GetIO();
  io.IniFilename = nullptr;  // panel layout is not state worth a file in the user's folder
  io.ConfigFlags |= ImGuiConfigFlags_NavEnableKeyboard;
  ImGui::StyleColorsDark();
  ImGui::GetStyle().WindowRounding = 4.f;
  // Anti-aliased lines as geometry, not from the atlas: the atlas is sampled nearest.
  ImGui::GetStyle().AntiAliasedLinesUseTex = false;
  ImGui_ImplGlfw_InitForOpenGL(window, true);
  ImGui_ImplOpenGL3_Init("#version 330 core");
}

ImGuiFrontend::~ImGuiFrontend() {
  ImGui::SetCurrentContext(context_);
  ImGui_ImplOpenGL3_Shutdown();
  ImGui_ImplGlfw_Shutdown();
  ImGui::DestroyContext(context_);
}

void ImGuiFrontend::beginFrame() {
  ImGui::SetCurrentContext(context_);
  newOpenGlFrame(nearestAtlas_);
  ImGui_ImplGlfw_NewFrame();
  if (scripted_) {
    ImGuiIO& io = ImGui::GetIO();
    io.MousePos = ImVec2(static_cast<float>(scriptX_), static_cast<float>(scriptY_));
    for (std::size_t b = 0; b < scriptDown_.size(); ++b)
      io.MouseDown[b] = io.MouseDown[b] || scriptDown_[b];
  }
  ImGui::NewFrame();
}

void ImGuiFrontend::endFrame() {
  ImGui::SetCurrentContext(context_);
  ImGui::Render();
  // Where the panels are, for the window's input routing and the picture's legend layout.
  // After Render: it retires ImGui's unused implicit "Debug" window. Tooltips and the status
  // toast have NoInputs: the scene under them stays reachable.
  panels_.clear();
  for (const ImGuiWindow* w : GImGui->Windows)
    if (w->Active && !w->Hidden && !(w->Flags & ImGuiWindowFlags_NoInputs))
      panels_.push_back({w->Pos.x, w->Pos.y, w->Size.x, w->Size.y, w->Name, w->ScrollMax.y > 0.5f});
  ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
}

bool ImGuiFrontend::coversPoint(double x, double y) const {
  for (const PanelRect& r : panels_)
    if (r.contains(static_cast<float>(x), static_cast<float>(y))) return true;
  return false;
}

bool ImGuiFrontend::widgetActive() const {
  ImGui::SetCurrentContext(context_);
  return ImGui::IsAnyItemActive();
}

void ImGuiFrontend::scriptCursor(double x, double y) {
  scripted_ = true;
  scriptX_ = x;
  scriptY_ = y;
}

void ImGuiFrontend::scriptButton(int button, int action, int mods) {
  scripted_ = true;
  ImGui::SetCurrentContext(context_);
  if (button >= 0 && button < static_cast<int>(scriptDown_.size()))
    scriptDown_[static_cast<std::size_t>(button)] = action == GLFW_PRESS;
  ImGui_ImplGlfw_MouseButtonCallback(window_, button, action, mods);
}

void ImGuiFrontend::scriptScroll(double dy) {
  ImGui::SetCurrentContext(context_);
  ImGui_ImplGlfw_ScrollCallback(window_, 0.0, dy);
}

void ImGuiFrontend::scriptKey(int key, int action, int mods) {
  ImGui::SetCurrentContext(context_);
  ImGui_ImplGlfw_KeyCallback(window_, key, 0, action, mods);
}

bool ImGuiFrontend::wantsMouse() const {
  ImGui::SetCurrentContext(context_);
  return ImGui::GetIO().WantCaptureMouse;
}

bool ImGuiFrontend::wantsKeyboard() const {
  ImGui::SetCurrentContext(context_);
  // Only a text field being edited keeps the keys. WantCaptureKeyboard is also true whenever a
  // panel has keyboard focus (after any click on it, and at start-up with keyboard navigation),
  // which silently swallowed every shortcut ("click a row, then G" did nothing).
  return ImGui::GetIO().WantTextInput;
}

}  // namespace graspscope::ui
