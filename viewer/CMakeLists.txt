# viewer/render: OpenGL only (contexts, backends, the one Renderer).
add_library(graspscope_render STATIC
  render/egl_context.cpp
  render/shader_program.cpp
  render/gl_backend.cpp
  render/mock_backend.cpp
  render/renderer.cpp
  render/glfw_context.cpp
)

target_link_libraries(graspscope_render
  PUBLIC graspscope_engine
  PRIVATE graspscope_shaders OpenGL::OpenGL OpenGL::EGL glfw)

graspscope_warnings(graspscope_render)

# viewer/ui: Dear ImGui only (overlays now, the window's panels later).
add_library(graspscope_ui STATIC
  ui/overlay_painter.cpp
)
target_link_libraries(graspscope_ui PUBLIC graspscope_engine PRIVATE PkgConfig::IMGUI ${CMAKE_DL_LIBS})
graspscope_warnings(graspscope_ui)

# viewer: puts render and ui together (headless pictures now, the window later).
add_library(graspscope_viewer STATIC
  picture_renderer.cpp
)
target_link_libraries(graspscope_viewer PUBLIC graspscope_render graspscope_ui graspscope_engine)
graspscope_warnings(graspscope_viewer)
