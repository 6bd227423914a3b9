# app: the one thin CLI, build/bin/graspscope, and the composition root where io, engine and
# viewer meet (scene sessions, picture composition, the window's controller).
add_library(graspscope_cli STATIC
  cli_support.cpp
  render_verb.cpp
  render_request.cpp
  info_verb.cpp
  huge_pages.cpp
  grasp_flags.cpp
  grasp_verbs.cpp
  grasp_requests.cpp
  synth_verb.cpp
  sdf_verb.cpp
  graspness_verb.cpp
  landscape_picture.cpp
  scene_session.cpp
  session_annotations.cpp
  picture_composer.cpp
  picture_flags.cpp
  view_verb.cpp
  eval_verb.cpp
  framed_picture.cpp
  report_verb.cpp
  report_page.cpp
  merge_verb.cpp
  gsnet_plugin.cpp
  detect_verb.cpp
  detect_request.cpp
  train_curves.cpp
  train_verb.cpp
  viewer_controller.cpp
  viewer_requests.cpp
  viewer_inspection.cpp
  viewer_annotations.cpp
)
target_link_libraries(graspscope_cli PUBLIC graspscope_io graspscope_io_annotation graspscope_viewer CLI11::CLI11
                      nlohmann_json::nlohmann_json)
graspscope_warnings(graspscope_cli)

# The version and commit that `graspscope --version` prints, refreshed at every build.
set(GRASPSCOPE_VERSION_SOURCE ${CMAKE_BINARY_DIR}/generated/app_version.cpp)
add_custom_target(graspscope_version_source
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DVERSION=${PROJECT_VERSION}
          -DOUT=${GRASPSCOPE_VERSION_SOURCE} -P ${PROJECT_SOURCE_DIR}/cmake/write_version.cmake
  BYPRODUCTS ${GRASPSCOPE_VERSION_SOURCE}
  COMMENT "graspscope version and commit")
add_executable(graspscope main.cpp ${GRASPSCOPE_VERSION_SOURCE})
add_dependencies(graspscope graspscope_version_source)
target_include_directories(graspscope PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(graspscope PRIVATE graspscope_cli)
graspscope_warnings(graspscope)
install(TARGETS graspscope RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT runtime)
# detect, train and --model dlopen the GSNet plugin; build it with the CLI when it exists.
if(TARGET graspscope_gsnet_net)
  add_dependencies(graspscope graspscope_gsnet_net)
endif()
