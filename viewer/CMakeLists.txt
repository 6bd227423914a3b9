# viewer/render: OpenGL only (contexts, backends, the one Renderer).
add_library(graspscope_render STATIC
  render/egl_context.cpp
  render/glfw_context.cpp
  render/shader_program.cpp
  render/gl_backend.cpp
  render/mock_backend.cpp
  render/renderer.cpp
)
target_link_libraries(graspscope_render
  PUBLIC graspscope_engine
  PRIVATE graspscope_shaders OpenGL::OpenGL OpenGL::EGL glfw)
graspscope_warnings(graspscope_render)

# viewer/ui: Dear ImGui only (the legend painter of every picture, the window's panels).
add_library(graspscope_ui STATIC
  ui/overlay_painter.cpp
  ui/ui_helpers.cpp
  ui/viewer_panels.cpp
  ui/grasp_panel.cpp
  ui/annotation_panel.cpp
  ui/pose_annotation_panel.cpp
  ui/inspector_panel.cpp
  ui/landscape_widget.cpp
)
# ImGui's OpenGL3 backend draws the panels; the font atlas's sampling is set through
# viewer/render (its one GL helper the panels use), so ui links render.
target_link_libraries(graspscope_ui PUBLIC graspscope_engine graspscope_annotation graspscope_interaction graspscope_eval
                      PRIVATE graspscope_render PkgConfig::IMGUI ${CMAKE_DL_LIBS})
graspscope_warnings(graspscope_ui)

# viewer: puts render and ui together: headless pictures and the desktop window.
add_library(graspscope_viewer STATIC
  picture_renderer.cpp
  window/imgui_frontend.cpp
  window/viewer_window.cpp
)
target_link_libraries(graspscope_viewer PUBLIC graspscope_render graspscope_ui graspscope_engine
                      PRIVATE PkgConfig::IMGUI glfw)
graspscope_warnings(graspscope_viewer)
