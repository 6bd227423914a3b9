# app: the one thin CLI, build/bin/graspscope, and the composition root where io, engine and
# viewer meet (scene sessions, picture composition, the window's controller).
add_library(graspscope_cli STATIC
  cli_support.cpp
  render_verb.cpp
  info_verb.cpp
  huge_pages.cpp
  grasp_flags.cpp
  grasp_verbs.cpp
  synth_verb.cpp
  graspness_verb.cpp
  landscape_picture.cpp
  scene_session.cpp
  picture_composer.cpp
  picture_flags.cpp
  view_verb.cpp
  eval_verb.cpp
  report_verb.cpp
  report_page.cpp
  viewer_controller.cpp
  viewer_requests.cpp
  viewer_inspection.cpp
  viewer_annotations.cpp
)
target_link_libraries(graspscope_cli PUBLIC graspscope_io graspscope_io_annotation graspscope_viewer CLI11::CLI11
                      nlohmann_json::nlohmann_json)
graspscope_warnings(graspscope_cli)

add_executable(graspscope main.cpp)
target_link_libraries(graspscope PRIVATE graspscope_cli)
graspscope_warnings(graspscope)
