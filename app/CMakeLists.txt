# app: the CLI (build/bin/graspscope) and the composition root where io, engine and viewer meet.
# Three rooms (docs/ARCHITECTURE.md): session/ composes typed requests for every caller, with no
# CLI11; controller/ drives the window; cli/ holds the verbs and their flags, the only code that
# includes CLI11. One library per room, so that each links only what it includes: python/
# links graspscope_session and never sees CLI11 (scripts/check_links.py checks the links,
# scripts/check_includes.py the include rules).
add_library(graspscope_session STATIC
  session/detect_request.cpp
  session/eval_flags.cpp
  session/compare_pictures.cpp
  session/explain_picture.cpp
  session/explain_request.cpp
  session/explanation_text.cpp
  session/framed_picture.cpp
  session/grasp_flags.cpp
  session/label_object_request.cpp
  session/import_capture_request.cpp
  session/scene_annotation.cpp
  session/scene_annotation_script.cpp
  session/annotation_picture.cpp
  session/grasp_requests.cpp
  session/gsnet_plugin.cpp
  session/landscape_picture.cpp
  session/picture_composer.cpp
  session/picture_flags.cpp
  session/render_request.cpp
  session/request_parsing.cpp
  session/scene_session.cpp
  session/session_evaluation.cpp
  session/session_annotations.cpp
)
target_link_libraries(graspscope_session PUBLIC graspscope_io graspscope_io_annotation
                      graspscope_viewer nlohmann_json::nlohmann_json)
graspscope_warnings(graspscope_session)

add_library(graspscope_controller STATIC
  controller/viewer_annotations.cpp
  controller/viewer_controller.cpp
  controller/viewer_inspection.cpp
  controller/viewer_requests.cpp
  controller/scene_annotation_controller.cpp
)
target_link_libraries(graspscope_controller PUBLIC graspscope_session)
graspscope_warnings(graspscope_controller)

# server/: `graspscope serve`, a third caller of the same requests (the window's controller as a
# remote panel); the only room that includes cpp-httplib.
add_library(graspscope_server STATIC
  server/http_server.cpp
  server/scene_payload.cpp
  server/served_files.cpp
  server/viewer_api.cpp
  server/viewer_service.cpp
)
target_link_libraries(graspscope_server PUBLIC graspscope_controller graspscope_session
                      nlohmann_json::nlohmann_json Threads::Threads
                      PRIVATE graspscope_shaders graspscope_web PkgConfig::HTTPLIB)
graspscope_warnings(graspscope_server)

add_library(graspscope_cli STATIC
  cli/cli_support.cpp
  cli/compare_verb.cpp
  cli/explain_verb.cpp
  cli/label_object_verb.cpp
  cli/import_capture_verb.cpp
  cli/annotate_scene_verb.cpp
  cli/detect_verb.cpp
  cli/eval_verb.cpp
  cli/grasp_verbs.cpp
  cli/graspness_verb.cpp
  cli/huge_pages.cpp
  cli/info_verb.cpp
  cli/merge_verb.cpp
  cli/picture_flags_cli.cpp
  cli/render_verb.cpp
  cli/report_verb.cpp
  cli/sdf_verb.cpp
  cli/synth_verb.cpp
  cli/train_verb.cpp
  cli/view_verb.cpp
  cli/serve_verb.cpp
)
target_link_libraries(graspscope_cli PUBLIC graspscope_controller graspscope_server graspscope_session CLI11::CLI11
                      nlohmann_json::nlohmann_json)
graspscope_warnings(graspscope_cli)

# The version and commit that `graspscope --version` prints, refreshed at every build.
set(GRASPSCOPE_VERSION_SOURCE ${CMAKE_BINARY_DIR}/generated/app_version.cpp)
add_custom_target(graspscope_version_source
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DVERSION=${PROJECT_VERSION}
          -DOUT=${GRASPSCOPE_VERSION_SOURCE} -P ${PROJECT_SOURCE_DIR}/cmake/write_version.cmake
  BYPRODUCTS ${GRASPSCOPE_VERSION_SOURCE}
  COMMENT "graspscope version and commit")
add_executable(graspscope cli/main.cpp ${GRASPSCOPE_VERSION_SOURCE})
add_dependencies(graspscope graspscope_version_source)
target_include_directories(graspscope PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(graspscope PRIVATE graspscope_cli)
graspscope_warnings(graspscope)
install(TARGETS graspscope RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT runtime)
# detect, train and --model dlopen the GSNet plugin; build it with the CLI when it exists.
if(TARGET graspscope_gsnet_net)
  add_dependencies(graspscope graspscope_gsnet_net)
endif()
